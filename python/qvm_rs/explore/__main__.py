"""``python -m qvm_rs.explore``."""

import sys

from .app import main

sys.exit(main())
