#!/usr/bin/env python3
"""Loads the service's browser view in a real headless Chromium (Debian's chromium and chromium-driver,
python3-selenium) and prints what a person would see, as one JSON line: the machine cards (name, state,
progress bar width), the job rows, and whether the 3D view drew the newest job's tool path (pixels of the
feed colour on its canvas). Optionally saves a screenshot.
usage: browser_check.py URL TOKEN EXPECTED_CARDS [SCREENSHOT.png]"""
import json
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By


def main(url, token, expected_cards, screenshot=None):
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1280,900",
                 "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        driver.get(url + "/?token=" + token)
        deadline = time.time() + 20
        # The page redraws every second: read it in one script call, never through stale elements.
        read = """return {
            cards: [...document.querySelectorAll('#machines .card')].map(c => ({
                name: c.querySelector('h3').textContent, state: c.querySelector('.state').textContent,
                bar: c.querySelector('.bar > div').style.width})),
            jobs: [...document.querySelectorAll('#jobs tbody tr')].map(r => r.children[2].textContent)};"""
        seen = driver.execute_script(read)
        while time.time() < deadline and (len(seen["cards"]) < expected_cards or not seen["jobs"]):
            time.sleep(0.2)
            seen = driver.execute_script(read)
        driver.execute_script("const b = document.querySelector('#jobs tbody tr:first-child button'); if (b) b.click();")
        drawn = 0
        while time.time() < deadline and drawn == 0:
            time.sleep(0.3)
            drawn = driver.execute_script("""
                const c = document.querySelector('#view canvas');
                if (!c) return 0;
                const probe = document.createElement('canvas');
                probe.width = c.width; probe.height = c.height;
                const g = probe.getContext('2d');
                g.drawImage(c, 0, 0);
                const d = g.getImageData(0, 0, c.width, c.height).data;
                let n = 0;
                for (let i = 0; i < d.length; i += 4) if (d[i + 2] > 150 && d[i] < 80) ++n;  // the feed's blue
                return n;""")
        time.sleep(1.5)  # a poll after the path came: the marker moves to the block being executed
        state = dict(driver.execute_script(read))
        state["path_pixels"] = drawn
        state["marker_line"] = driver.execute_script("return state.marker_line === undefined ? null : state.marker_line;")
        state["errormap_width"] = driver.execute_script("return document.getElementById('errormap').naturalWidth;")
        state["dryrun"] = driver.execute_script("return document.getElementById('dryrun').textContent;")
        state["address_has_token"] = token in driver.current_url
        if screenshot:
            time.sleep(3)  # a few polls: the cards then show their ETA
            driver.save_screenshot(screenshot)
        print(json.dumps(state), flush=True)
    finally:
        driver.quit()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4] if len(sys.argv) > 4 else None)
