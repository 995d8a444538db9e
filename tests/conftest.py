"""Shared fixtures: a headless Chromium (Debian's chromium and chromium-driver, through Selenium)
for the tests that check the explorer and the documentation site in a real browser."""

from __future__ import annotations

import os
import shutil

import pytest


def _browser_or_reason() -> tuple[str, str] | str:
    """The paths of Chromium and its driver, or why there are none."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install '.[test]')"
    chromium = os.environ.get("QVM_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    driver = os.environ.get("QVM_CHROMEDRIVER") or shutil.which("chromedriver")
    if not chromium or not driver:
        return "no Chromium and chromedriver here (Debian: apt-get install chromium chromium-driver; .ci/run does)"
    return chromium, driver


@pytest.fixture(scope="session")
def browser():
    """A headless Chromium at a 1400 x 1000 window, or a skip that says why there is none."""
    found = _browser_or_reason()
    if isinstance(found, str):
        pytest.skip(found)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    chromium, driver = found
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})  # the page's console, for the tests
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                "--window-size=1400,1000"):
        opts.add_argument(arg)
    d = webdriver.Chrome(service=Service(driver), options=opts)
    d.set_page_load_timeout(60)
    yield d
    d.quit()
