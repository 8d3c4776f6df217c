#!/usr/bin/python3
"""The labelling page of a large dataset: label_demos' time to write it, beside
dataset_summary reading the same bags (every frame decoded and checked, nothing written);
then the page's time to open in headless chromium (its first screen shown; and until every
demo's card is on the page), beside a page of as many plain <div>s read from disk. Goals: <= 60 s to write the page of
8000 pointmass demos, <= 3 s to open it. Run it on an otherwise idle machine.

  bench/label_page_bench.py DATASET_DIR [OUT_DIR]   (default OUT_DIR /tmp/label_page_bench)"""

import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from tests.browser import chromium  # noqa: E402


def timed(cmd):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def opened(driver, page, cards):
    """Seconds from asking for the page until its first screen is shown (the document
    loaded, demo cards on it), and until all `cards` .demo elements are."""
    t0 = time.perf_counter()
    driver.get("file://" + page)
    first = time.perf_counter() - t0
    while driver.execute_script("return document.querySelectorAll('.demo').length") < cards:
        time.sleep(0.01)
    return first, time.perf_counter() - t0


def main(dataset, out):
    os.makedirs(out, exist_ok=True)
    read_s = timed(["rosrun", "ssosil_learning", "dataset_summary", dataset])
    bags = len([f for f in os.listdir(dataset) if f.endswith(".bag")])
    write_s = timed(["rosrun", "ssosil_learning", "label_demos", "--dataset", dataset,
                     "--out", os.path.join(out, "page"), "--propose", str(min(20, bags // 2))])
    page = os.path.join(out, "page", "index.html")
    with open(page) as f:
        demos = f.read().count('"strip":')
    plain = os.path.join(out, "plain.html")
    with open(plain, "w") as f:
        f.write("<!DOCTYPE html><html><body>")
        f.write("".join('<div class="demo">demo %d</div>' % i for i in range(demos)))
        f.write("</body></html>")
    driver = chromium()
    try:
        open_s, all_s = opened(driver, page, demos)
        plain_s, _ = opened(driver, plain, demos)
    finally:
        driver.quit()
    print("label_page_bench demos=%d write=%.1f s read_bags=%.1f s ratio write/read=%.2f "
          "open=%.2f s (every card: %.2f s) plain_page=%.2f s ratio open/plain=%.1f (goals: "
          "write <= 60 s, open <= 3 s for 8000 demos)" % (
              demos, write_s, read_s, write_s / read_s, open_s, all_s, plain_s,
              open_s / max(plain_s, 1e-9)))


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(os.path.abspath(sys.argv[1]),
         os.path.abspath(sys.argv[2]) if len(sys.argv) == 3 else "/tmp/label_page_bench")
