"""Progress of long calls (``compare_laws``, ``sweep``, ``sensitivity``, ``clairvoyant``):
``progress=True`` keeps one line on stderr up to date, a callable ``progress(done, total,
what)`` receives every step, and ``None`` or ``False`` (the default) is silent."""

from __future__ import annotations

import sys
import time
from typing import Any, Callable

Reporter = Callable[[int, int, str], None]


class _Line:
    """One line on stderr: ``what: done/total item (elapsed)``, ended when the work is."""

    def __init__(self, what: str) -> None:
        self.what = what
        self.start = time.monotonic()
        self.width = 0

    def __call__(self, done: int, total: int, item: str) -> None:
        text = f"{self.what}: {done}/{total} {item} ({time.monotonic() - self.start:.0f} s)"
        sys.stderr.write("\r" + text.ljust(self.width))
        self.width = len(text)
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def reporter(progress: Any, what: str) -> Reporter | None:
    """The reporter that ``progress`` asks for, for work described as ``what``."""
    if progress is None or progress is False:
        return None
    if progress is True:
        return _Line(what)
    if callable(progress):
        return progress
    raise TypeError(f"progress must be True, False, None or a callable progress(done, total, what), got "
                    f"{type(progress).__name__} {progress!r}")
