#!/usr/bin/python3
"""Writes the report page of a run directory (its report.html: loss curves, retrieval, the
success tables with 95 % intervals, rollout videos, provenance), or with --index the pages
of every run under a results directory and its index.html.

  scripts/report_page.py RUN_DIR [--out FILE]
  scripts/report_page.py --index RESULTS_DIR"""

import argparse
import sys

from repro.page import write_index, write_page


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", help="a run directory, or with --index a results directory")
    ap.add_argument("--out", help="the page's path (default DIR/report.html)")
    ap.add_argument("--index", action="store_true",
                    help="every run's page under DIR and DIR/index.html")
    a = ap.parse_args(argv)
    try:
        print(write_index(a.dir) if a.index else write_page(a.dir, a.out))
    except OSError as e:
        print("report_page: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
