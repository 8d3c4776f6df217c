#!/usr/bin/python3
"""A page in a real browser: Debian's chromium, headless, driven by python3-selenium through
chromedriver. As a program it loads one page and prints, as JSON, whether each picture and
video on it loaded (the system tests of the C++ side use it):

  scripts/tests/browser.py PAGE.html   ->  {"images": [...], "videos": [...], "missing": [...]}"""

import json
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By


def chromium():
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--autoplay-policy=no-user-gesture-required"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_page_load_timeout(60)
    return driver


def media_state(driver, timeout=20.0):
    """{"images": [{src, loaded}], "videos": [{src, duration, error}], "missing": [text]},
    waiting up to timeout s for every video's metadata (or its error)."""
    script = ("return [...document.querySelectorAll('video')].every("
              "v => v.readyState >= 1 || v.error)")
    end = time.time() + timeout
    while time.time() < end and not driver.execute_script(script):
        time.sleep(0.1)
    images = [{"src": i.get_attribute("src"), "loaded": driver.execute_script(
        "return arguments[0].complete && arguments[0].naturalWidth > 0", i)}
        for i in driver.find_elements(By.TAG_NAME, "img")]
    videos = driver.execute_script(
        "return [...document.querySelectorAll('video')].map(v => ({src: v.currentSrc, "
        "duration: isFinite(v.duration) ? v.duration : 0, "
        "error: v.error ? v.error.code : null}))")
    missing = [m.text for m in driver.find_elements(By.CLASS_NAME, "missing")]
    return {"images": images, "videos": videos, "missing": missing}


def main(argv):
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    driver = chromium()
    try:
        driver.get("file://" + argv[0])
        print(json.dumps(media_state(driver)))
    finally:
        driver.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
