"""Tests of the experiment runner (scripts/repro): python3 -m pytest scripts/tests, or
python3 -m unittest discover -s scripts/tests -t scripts."""
