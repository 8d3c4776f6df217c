#!/usr/bin/python3
"""Report pages: the time to write each run's page (scripts/report_page.py) under a results
directory, beside reading the files the page is made from (every file under the run dir,
two levels down, as bytes), in one run. Goal: <= 10 s per page.

  bench/report_page_bench.py [RESULTS_DIR]   (default results)"""

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from repro.page import run_dirs, write_page  # noqa: E402


def read_all(rdir):
    n = 0
    for top, dirs, files in os.walk(rdir):
        if os.path.relpath(top, rdir).count(os.sep) >= 2:
            dirs[:] = []
        for f in files:
            with open(os.path.join(top, f), "rb") as fh:
                n += len(fh.read())
    return n


def main(results):
    runs = run_dirs(results)
    page_s, read_s, worst = 0.0, 0.0, (0.0, None)
    for rdir in runs:
        t0 = time.perf_counter()
        read_all(rdir)
        t1 = time.perf_counter()
        write_page(rdir)
        t2 = time.perf_counter()
        read_s += t1 - t0
        page_s += t2 - t1
        worst = max(worst, (t2 - t1, rdir))
    n = max(len(runs), 1)
    print("report_page_bench runs=%d page=%.3f s/run read_files=%.3f s/run ratio page/read=%.1f "
          "slowest=%.3f s (%s) (goal <= 10 s per page)" % (
              len(runs), page_s / n, read_s / n, page_s / max(read_s, 1e-9), worst[0],
              os.path.relpath(worst[1] or ".", results)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results")
