#!/usr/bin/python3
"""Runs the experiment protocol (README, "Reproducing the results"); scripts/reproduce.sh
runs this in the built workspace. The runner is the package repro/ beside this file;
`--help` lists the subsets and scales."""

import sys

from repro.cli import main

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
