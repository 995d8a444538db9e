"""The documentation site: these markdown pages (MyST), the benchmarks' records and the Python
API from its docstrings. Build from the repository's root:
sphinx-build -W --keep-going -b html -c docs . docs/_build/html"""

project = "qvm"
extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx.ext.autosummary", "sphinx.ext.napoleon"]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "docs/index"
# The pages and the measurements they cite; nothing else of the repository.
include_patterns = ["docs/**", "benchmarks/*.md"]
exclude_patterns = ["docs/_build/**"]
# Links to a page's sections (#the-band) resolve as GitHub's do.
myst_heading_anchors = 3
autosummary_generate = True
napoleon_numpy_docstring = True
napoleon_google_docstring = False
html_title = "qvm"
