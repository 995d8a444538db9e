"""The documentation site: these markdown pages (MyST), the benchmarks' records and the Python
API from its docstrings. Build from the repository's root:
sphinx-build -W --keep-going -b html -c docs . docs/_build/html"""

project = "qvm"
extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.napoleon",
    "sphinx_gallery.gen_gallery",
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "docs/index"
# The pages and the measurements they cite; nothing else of the repository.
include_patterns = ["docs/**", "benchmarks/*.md"]
exclude_patterns = ["docs/_build/**"]
# The gallery: examples/ run at each build, their figures and their sources as scripts and
# notebooks under docs/gallery (generated).
sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "docs/gallery",
    "filename_pattern": "/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
}
# Links to a page's sections (#the-band) resolve as GitHub's do.
myst_heading_anchors = 3
autosummary_generate = True
napoleon_numpy_docstring = True
napoleon_google_docstring = False
html_title = "qvm"


def _cli_reference(app):
    """docs/generated/cli-reference.md: every subcommand's help as clap prints it, so that the
    reference is the CLI's own and cannot drift (the binary: $QVM_CLI, else target/*/qvm-cli)."""
    import os
    import subprocess
    from pathlib import Path

    root = Path(app.srcdir)
    found = [os.environ.get("QVM_CLI")] + [str(root / "target" / p / "qvm-cli") for p in ("debug", "release")]
    cli = next((c for c in found if c and Path(c).exists()), None)
    if cli is None:
        raise RuntimeError("the CLI reference needs qvm-cli: cargo build -p qvm-cli, or set QVM_CLI")

    def help_of(*args):
        return subprocess.run([cli, *args, "--help"], check=True, capture_output=True, text=True).stdout

    top = help_of()
    commands = []
    listing = top.split("Commands:", 1)[1].split("\n\n", 1)[0]
    for line in listing.splitlines():
        name = line.split()[0] if line.strip() else ""
        if name and name != "help":
            commands.append(name)
    parts = ["# The command line: every subcommand's help", "",
             "Generated from `qvm-cli --help` at each build: the CLI's own text (clap).", "",
             "```text", top.rstrip(), "```", ""]
    for name in commands:
        parts += [f"## `qvm-cli {name}`", "", "```text", help_of(name).rstrip(), "```", ""]
    out = root / "docs" / "generated" / "cli-reference.md"
    out.parent.mkdir(exist_ok=True)
    text = "\n".join(parts)
    if not out.exists() or out.read_text() != text:
        out.write_text(text)


def setup(app):
    app.connect("builder-inited", _cli_reference)
