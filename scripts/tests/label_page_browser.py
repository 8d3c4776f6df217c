#!/usr/bin/python3
"""The labelling page (label_demos) in a real browser, as a user works it: Debian's
chromium, headless, through python3-selenium. Opens PAGE with every demo in view, waits for
each animation to load and show more frames, types the task names NAMES gives (JSON: {"demos":
{file: task}, "clusters": {cluster: task}}), presses save and waits for the download in
DOWNLOADS ("accept_guesses": P first accepts every guessed task at least P % sure). Prints what it saw as JSON (the C++ test of the tool asserts it):

  label_page_browser.py PAGE.html DOWNLOADS NAMES.json
  -> {"demos": n, "proposed": [...], "loaded": n, "played": n, "missing": "...",
      "script_ran": bool, "status": "...", "saved": path or null}"""

import json
import os
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By


def chromium(downloads):
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=2400,6000"):
        options.add_argument(arg)
    options.add_experimental_option("prefs", {"download.default_directory": downloads,
                                              "download.prompt_for_download": False})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_page_load_timeout(60)
    driver.execute_cdp_cmd("Page.setDownloadBehavior",
                           {"behavior": "allow", "downloadPath": downloads})
    return driver


def wait(driver, script, timeout):
    end = time.time() + timeout
    while time.time() < end:
        if driver.execute_script(script):
            return True
        time.sleep(0.1)
    return False


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    page, downloads, names_file = argv
    with open(names_file) as f:
        names = json.load(f)
    driver = chromium(downloads)
    out = {}
    try:
        driver.get("file://" + os.path.abspath(page))
        out["script_ran"] = not driver.find_elements(By.ID, "loading")
        # Cards are made a chunk at a time; the page says when all are there.
        if out["script_ran"]:
            wait(driver, "return document.body.dataset.ready === '1'", 60)
        out["demos"] = len(driver.find_elements(By.CLASS_NAME, "demo"))
        out["proposed"] = [int(e.get_attribute("data-index"))
                           for e in driver.find_elements(By.CSS_SELECTOR, "#proposed .demo")]
        # Every strip loaded or failed, then every loaded one advanced a frame.
        wait(driver, "return [...document.querySelectorAll('.demo')].every("
                     "d => d.dataset.state === 'loaded' || d.dataset.state === 'missing')", 30)
        shown = "return [...document.querySelectorAll('.demo')].map(d => d.dataset.shown || 0)"
        first = driver.execute_script(shown)
        time.sleep(1.0)
        now = driver.execute_script(shown)
        states = driver.execute_script(
            "return [...document.querySelectorAll('.demo')].map(d => d.dataset.state)")
        out["loaded"] = states.count("loaded")
        out["played"] = sum(1 for a, b, s in zip(first, now, states)
                            if s == "loaded" and int(b) > int(a))
        out["missing"] = driver.find_element(By.ID, "missing").text

        for file, task in names.get("demos", {}).items():
            field = driver.find_element(By.CSS_SELECTOR, "input.task[data-file='%s']" % file)
            field.clear()
            field.send_keys(task)
            driver.execute_script(
                "arguments[0].dispatchEvent(new Event('change'))", field)
        for cluster, task in names.get("clusters", {}).items():
            driver.find_element(
                By.CSS_SELECTOR, "input.cluster-task[data-cluster='%s']" % cluster).send_keys(task)
            driver.find_element(
                By.CSS_SELECTOR, "button.cluster-apply[data-cluster='%s']" % cluster).click()
        if "accept_guesses" in names:
            sure = driver.find_element(By.ID, "sure")
            sure.clear()
            sure.send_keys(str(names["accept_guesses"]))
            driver.find_element(By.ID, "accept").click()
        before = set(os.listdir(downloads))
        driver.find_element(By.ID, "save").click()
        out["status"] = driver.find_element(By.ID, "status").text
        saved = None
        end = time.time() + 20
        while saved is None and time.time() < end and out["status"].startswith("saved"):
            done = [f for f in set(os.listdir(downloads)) - before
                    if not f.endswith(".crdownload")]
            saved = os.path.join(downloads, done[0]) if done else None
            time.sleep(0.1)
        out["saved"] = saved
    finally:
        driver.quit()
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
