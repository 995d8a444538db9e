"""The docs name the code as it is: docs/architecture.md's module tree against the files."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORE = ROOT / "crates" / "qvm-core" / "src"


def _tree():
    """The modules docs/architecture.md's tree names, as paths under the core's src/."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    block = re.search(r"```\nqvm-core/src/\n(.*?)```", text, re.DOTALL).group(1)
    names, parents = [], []
    for line in block.splitlines():
        depth = (len(line) - len(line.lstrip(" "))) // 2 - 1
        name = line.split()[0]
        parents = parents[:depth]
        names.append("/".join([*parents, name.rstrip("/")]))
        if name.endswith("/"):
            parents.append(name.rstrip("/"))
    return names


def _module(path):
    return CORE / f"{path}.rs" if (CORE / f"{path}.rs").exists() else CORE / path / "mod.rs"


def test_every_module_the_architecture_names_exists():
    missing = [n for n in _tree() if not _module(n).exists()]
    assert not missing, f"docs/architecture.md names modules that do not exist: {missing}"


def test_the_architecture_names_every_module_of_the_core():
    named = set(_tree())
    files = [p.relative_to(CORE).with_suffix("").as_posix() for p in CORE.rglob("*.rs")]
    modules = {f.removesuffix("/mod") for f in files if f != "lib"}
    assert not modules - named, f"docs/architecture.md leaves out {sorted(modules - named)}"


def test_the_binding_files_the_architecture_names_are_the_binding_crate():
    text = (ROOT / "docs" / "architecture.md").read_text()
    listed = re.search(r"The binding crate has one file per concern \((.*?)\)", text, re.DOTALL).group(1)
    named = set(re.findall(r"`(\w+)`", listed)) | {"lib"}
    src = ROOT / "crates" / "qvm-py" / "src"
    # A module is a file, or a folder of files with its mod.rs (`roads/`).
    files = {p.stem for p in src.glob("*.rs")} | {p.parent.name for p in src.glob("*/mod.rs")}
    assert named == files, (sorted(named - files), sorted(files - named))


def test_the_sites_api_page_lists_every_public_name():
    import qvm_rs
    import qvm_rs.explore

    text = (ROOT / "docs" / "api.md").read_text()
    listed = set(re.findall(r"^   (\w+)$", text, re.MULTILINE))
    public = set(qvm_rs.__all__) | set(qvm_rs.explore.__all__)
    assert listed == public, f"docs/api.md leaves out {sorted(public - listed)}, names {sorted(listed - public)}"


def test_the_site_lists_every_page():
    index = (ROOT / "docs" / "index.md").read_text()
    pages = {p.stem for p in (ROOT / "docs").glob("*.md")} - {"index"}
    missing = [p for p in sorted(pages) if not re.search(rf"^{re.escape(p)}$", index, re.MULTILINE)]
    assert not missing, f"docs/index.md's toctrees leave out {missing}"
