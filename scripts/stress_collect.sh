#!/usr/bin/env bash
# Collection under CPU load loses no episode and writes the same bags. Collects the same
# episodes twice: once on an idle machine (one launch, one worker: the reference) and once
# with busy processes on every core (stress-ng), split over several launches so that the
# start-up connections, where lost or repeated messages happened, recur, with two parallel
# workers each. Prints, for the loaded run, the episodes lost and retried, the messages
# delivered twice that the expert and the recorder absorbed, the sim's rejected actions,
# and how many bags are byte-identical to the reference; exits non-zero when an episode is
# missing or a bag differs.
# Usage: scripts/stress_collect.sh [--env pinpad|pointmass] [--episodes-per-task N]
#        [--launches L] [--hogs H] [--work DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
env=pinpad
episodes=17
launches=10
hogs=$(nproc)
work=/tmp/ssosil_stress_collect
while [ $# -gt 0 ]; do
  case "$1" in
    --env) env=$2; shift 2 ;;
    --episodes-per-task) episodes=$2; shift 2 ;;
    --launches) launches=$2; shift 2 ;;
    --hogs) hogs=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    *) echo "stress_collect: unknown argument $1" >&2; exit 2 ;;
  esac
done
case "$env" in
  pinpad) tasks=30 ;;
  pointmass) tasks=10 ;;
  *) echo "stress_collect: --env must be pinpad or pointmass" >&2; exit 2 ;;
esac
command -v stress-ng >/dev/null || { echo "stress_collect: needs stress-ng (scripts/install_deps.sh)" >&2; exit 2; }
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
# A master of its own, so the runs never meet another ROS graph on this machine.
export ROS_MASTER_URI=http://localhost:11497
rm -rf "$work"; mkdir -p "$work"

collect() {  # out log tasks seed workers
  timeout -k 5 900 roslaunch -p 11497 ssosil collect.launch env:="$env" out:="$1" \
    tasks:="$3" seed:="$4" workers:="$5" episodes_per_task:="$episodes" >>"$2" 2>&1 || true
}

echo "stress_collect: $env, $((tasks * episodes)) episodes; reference run on an idle machine"
t0=$(date +%s.%N)
collect "$work/reference" "$work/reference.log" "$(seq -s, 0 $((tasks - 1)))" 0 1
t1=$(date +%s.%N)

echo "stress_collect: loaded run: $hogs CPU hogs, $launches launches of 2 workers"
stress-ng --cpu "$hogs" --timeout 3600 --quiet &
hog_pid=$!
trap 'kill $hog_pid 2>/dev/null || true' EXIT
per=$(( (tasks + launches - 1) / launches ))
for ((first = 0; first < tasks; first += per)); do
  last=$(( first + per - 1 < tasks - 1 ? first + per - 1 : tasks - 1 ))
  # Task t's episodes have seeds t*episodes ... in the reference's task-major order.
  collect "$work/loaded" "$work/loaded.log" "$(seq -s, "$first" "$last")" \
    $((first * episodes)) 2
done
t2=$(date +%s.%N)
kill "$hog_pid" 2>/dev/null || true
wait "$hog_pid" 2>/dev/null || true

/usr/bin/python3 - "$work" "$((tasks * episodes))" "$t0" "$t1" "$t2" <<'PY'
import csv, os, re, sys
work, expected, t0, t1, t2 = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:])
def bags(d):
    return {f: open(os.path.join(d, f), "rb").read() for f in os.listdir(d) if f.endswith(".bag")}
log = open(os.path.join(work, "loaded.log")).read()
def count(pattern):  # summed over the collectors' summary lines
    return sum(int(m) for m in re.findall(pattern, log))
ref, loaded = bags(os.path.join(work, "reference")), bags(os.path.join(work, "loaded"))
rows = list(csv.DictReader(open(os.path.join(work, "loaded", "index.csv"))))
same = sum(1 for f, b in loaded.items() if ref.get(f) == b)
missing = sorted(set(ref) - set(loaded))
figures = {
    "episodes expected": expected,
    "reference bags": len(ref),
    "loaded bags": len(loaded),
    "loaded index rows": len(rows),
    "lost (missing bags)": len(missing),
    "collector: failed": count(r"\d+ retried, (\d+) failed"),
    "collector: retried": count(r"(\d+) retried, \d+ failed"),
    "expert: states delivered twice, answered once": log.count("delivered again, not answered"),
    "recorder: repeated messages not recorded again": log.count("not recorded again"),
    "recorder: episodes dropped incomplete": log.count("incomplete after"),
    "sim: 'action rejected' warnings (throttled)": log.count("action rejected"),
    "bags byte-identical to the reference": same,
}
for k, v in figures.items():
    print(f"  {k:48s} {v}")
print(f"  {'wall s: reference (idle) / loaded':48s} {t1 - t0:.1f} / {t2 - t1:.1f}"
      f" ({(t2 - t1) / (t1 - t0):.2f}x)")
ok = len(ref) == expected and len(loaded) == expected and same == expected and len(rows) == expected
print("stress_collect:", "PASS" if ok else "FAIL", ("missing: " + ", ".join(missing[:10])) if missing else "")
sys.exit(0 if ok else 1)
PY
