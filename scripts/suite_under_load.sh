#!/usr/bin/env bash
# Runs the whole suite (scripts/test.sh) several times in a row beside busy processes
# (stress-ng), to show that no test passes by luck of an idle machine: a test that
# synchronizes by sleeping, or times a node, fails here first. Prints one line per run
# (exit code, minutes, tests, failures; the log) and exits non-zero if any run failed.
# Each run's log is kept in the work directory; a failed run's test results too.
#
#   scripts/suite_under_load.sh [--runs N] [--hogs K] [WORK_DIR]
#     --runs N   suite runs in a row (default 5)
#     --hogs K   busy processes beside the suite (stress-ng --cpu K; default 1). 0 when the
#                load is something else already running (say what in the figures).
#     WORK_DIR   where the logs go (default /tmp/ssosil_suite_under_load)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=5
hogs=1
work=/tmp/ssosil_suite_under_load
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --hogs) hogs="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "suite_under_load: unknown option $1" >&2; exit 2 ;;
    *) work="$1"; shift ;;
  esac
done
mkdir -p "$work"
hog_pid=""
cleanup() { [ -z "$hog_pid" ] || kill "$hog_pid" 2>/dev/null || true; }
trap cleanup EXIT
if [ "$hogs" -gt 0 ]; then
  command -v stress-ng >/dev/null ||
    { echo "suite_under_load: needs stress-ng (scripts/install_deps.sh)" >&2; exit 2; }
  stress-ng --cpu "$hogs" --quiet &
  hog_pid=$!
fi
echo "suite_under_load: $runs runs of scripts/test.sh beside $hogs CPU hogs; commit" \
  "$(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (with local changes)')"
failed=0
for i in $(seq 1 "$runs"); do
  log="$work/run_$i.log"
  start=$(date +%s)
  rc=0
  scripts/test.sh > "$log" 2>&1 || rc=$?
  minutes=$(awk -v s=$(( $(date +%s) - start )) 'BEGIN { printf "%.1f", s / 60 }')
  # catkin_test_results' summary line: "Summary: N tests, E errors, F failures, S skipped".
  summary=$(grep -E '^Summary: [0-9]+ tests' "$log" | tail -n 1 || true)
  if [ "$rc" -ne 0 ]; then
    failed=$((failed + 1))
    rm -rf "$work/test_results_$i"
    cp -r build/test_results "$work/test_results_$i" 2>/dev/null || true
  fi
  echo "run $i: exit $rc, $minutes min, ${summary:-no test summary}; $log"
done
echo "suite_under_load: $((runs - failed)) of $runs runs passed"
[ "$failed" -eq 0 ]
