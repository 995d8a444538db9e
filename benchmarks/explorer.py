"""The explorer's update time in a real browser, against its bars: from a slider's move to the
figures drawn, at most 100 ms for the quarter car and 200 ms for the half car.

Starts ``python -m qvm_rs.explore`` on a free port, drives Debian's headless Chromium through
Selenium, moves each law slider with the arrow key (one update at a time, as a user's key
presses come) and reads the times the page measures itself (``performance.now()``): the total,
the request's share (server, transfer, JSON) and the drawing's. Prints a markdown table.

    python benchmarks/explorer.py [--moves 40] [--screenshot docs/explorer.png]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select

BARS = {"quarter-car": 100.0, "half-car": 200.0, "full-car": float("nan")}  # no bar set for the full car
CASES = [("quarter-car", "active", "skyhook", "param-bs"), ("quarter-car", "semi-active", "skyhook-clipped", "param-bs"),
         ("half-car", "active", "skyhook", "param-bs"), ("half-car", "semi-active", "skyhook-clipped", "param-bs"),
         ("full-car", "active", "skyhook", "param-bs"), ("full-car", "semi-active", "skyhook-clipped", "param-bs")]


def _wait(cond, timeout=60.0):
    end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > end:
            raise TimeoutError("the page did not update")
        time.sleep(0.005)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--moves", type=int, default=40)
    ap.add_argument("--screenshot", help="save the page, half car semi-active, as this PNG at the end")
    a = ap.parse_args()
    proc = subprocess.Popen([sys.executable, "-m", "qvm_rs.explore", "--port", "0"], stdout=subprocess.PIPE, text=True)
    url = proc.stdout.readline().split()[3]
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu", "--window-size=1400,1000"):
        opts.add_argument(arg)
    d = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    body = lambda: d.find_element("tag name", "body")
    updates = lambda: int(body().get_attribute("data-updates"))
    try:
        d.get(url)
        _wait(lambda: updates() >= 1)
        print("| model | system, law | moves | total median (ms) | p90 | max | request median | drawing median |"
              " server median | bar |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for model, system, law, slider in CASES:
            for sel, value in (("model", model), ("system", system), ("law", law)):
                if Select(d.find_element("id", sel)).first_selected_option.get_attribute("value") != value:
                    before = updates()
                    Select(d.find_element("id", sel)).select_by_value(value)
                    _wait(lambda before=before: updates() > before)
            time.sleep(4.0)  # the bound and the front arrive first: they are not a slider's work
            rows = []
            for i in range(a.moves):
                before = updates()
                d.find_element("id", slider).send_keys(Keys.ARROW_RIGHT if i % 20 < 10 else Keys.ARROW_LEFT)
                _wait(lambda before=before: updates() > before)
                b = body()
                server = float(d.find_element("id", "compute-ms").text.split()[0])
                rows.append([float(b.get_attribute(f"data-last-{k}-ms")) for k in ("update", "fetch", "panels", "front")]
                            + [server])
                time.sleep(0.05)
            total = sorted(r[0] for r in rows)
            med = [statistics.median(r[k] for r in rows) for k in range(5)]
            p90 = total[int(0.9 * (len(total) - 1))]
            print(f"| {model} | {system}, {law} | {len(rows)} | {med[0]:.0f} | {p90:.0f} | {total[-1]:.0f} | "
                  f"{med[1]:.0f} | {med[2] + med[3]:.0f} | {med[4]:.1f} | {BARS[model]:.0f} |")
        if a.screenshot:
            time.sleep(4.0)  # the last front arrives
            d.save_screenshot(a.screenshot)
    finally:
        d.quit()
        proc.terminate()


if __name__ == "__main__":
    main()
