"""The documentation site as its readers meet it: every internal link of the built pages lands on
a page and an anchor that exist, and in a real browser the gallery's first figure and the API
page of ``qvm_rs.simulate`` render.

The site is the one ``.ci/run`` builds (``$QVM_SITE``, else ``docs/_build/html``); where none is
built, it is built here (sphinx-build, as the README says)."""

from __future__ import annotations

import os
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    built = Path(os.environ.get("QVM_SITE", ROOT / "docs" / "_build" / "html"))
    if (built / "docs" / "index.html").exists():
        return built
    pytest.importorskip("sphinx", reason="the site needs the docs extra: pip install '.[docs]'")
    out = tmp_path_factory.mktemp("site")
    subprocess.run([sys.executable, "-m", "sphinx", "-q", "-W", "--keep-going", "-b", "html", "-c", "docs", ".",
                    str(out)], cwd=ROOT, check=True, env={**os.environ, "MPLBACKEND": "Agg"})
    return out


class _Links(HTMLParser):
    """The ids a page defines and the links it makes."""

    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.ids.add(a[key])
        for key in ("href", "src"):
            if a.get(key) and tag in ("a", "img", "link", "script"):
                self.links.append(a[key])


def _parsed(page: Path) -> _Links:
    p = _Links()
    p.feed(page.read_text(encoding="utf-8"))
    return p


def test_every_internal_link_of_the_site_lands_on_a_page_and_an_anchor(site):
    pages = {p.resolve(): _parsed(p) for p in site.rglob("*.html")}
    assert len(pages) > 30
    broken = []
    for page, parsed in pages.items():
        for link in parsed.links:
            parts = urlsplit(link)
            if parts.scheme or parts.netloc or link.startswith("mailto:"):
                continue  # external: not the site's to check
            target = (page.parent / unquote(parts.path)).resolve() if parts.path else page
            if not target.exists():
                broken.append(f"{page.relative_to(site)}: {link} (no {parts.path})")
            elif parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else _parsed(target).ids
                if unquote(parts.fragment) not in ids:
                    broken.append(f"{page.relative_to(site)}: {link} (no #{parts.fragment})")
    assert not broken, "\n".join(sorted(set(broken)))


def _rendered_images(browser):
    """The page's images that loaded, with their drawn size."""
    return browser.execute_script(
        "return Array.from(document.images).map(i => [i.getAttribute('src'), i.complete && i.naturalWidth > 0,"
        " i.getBoundingClientRect().width, i.className]);")


def test_in_a_browser_the_gallerys_first_figure_renders(browser, site, tmp_path):
    browser.get((site / "docs" / "gallery" / "index.html").as_uri())
    first = browser.find_element("css selector", ".sphx-glr-thumbcontainer a, .sphx-glr-thumbcontainer")
    href = first.get_attribute("href") or first.find_element("tag name", "a").get_attribute("href")
    browser.get(href)
    figures = [i for i in _rendered_images(browser) if "sphx-glr" in (i[3] or "") and "thumb" not in i[0]]
    assert figures, f"no gallery figure on {href}"
    src, loaded, width, _ = figures[0]
    assert loaded and width > 300, f"the first figure {src} did not render ({width} px)"
    browser.save_screenshot(str(tmp_path / "gallery.png"))


def test_in_a_browser_the_api_page_of_simulate_renders(browser, site):
    browser.get((site / "docs" / "generated" / "qvm_rs.simulate.html").as_uri())
    signature = browser.find_element("id", "qvm_rs.simulate")
    assert signature.is_displayed() and "simulate(" in signature.text.replace(" ", "")
    body = browser.find_element("tag name", "body").text
    for words in ("Parameters", "system", "Returns", "SimulationResult", "Examples"):
        assert words in body
