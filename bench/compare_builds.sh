#!/usr/bin/env bash
# Two builds on the same benchmarks, side by side: bench/train_bench.sh all, bench/relabel_bench.sh a
# and bench/policy_bench.sh, each run with the baseline build's devel space and with this one's
# in the order A B B A (drifting load hits both alike). Prints the headline figures of both,
# best of the two runs each, and the ratio this build / baseline (> 1: this build is faster).
# The baseline is any earlier commit built in its own workspace, e.g.
#   git worktree add /tmp/base <commit> && (cd /tmp/base && catkin_make -DCMAKE_BUILD_TYPE=Release \
#     ssosil_learning_bench_train ssosil_learning_bench_relabel ssosil_learning_policy_bench)
# Usage: bench/compare_builds.sh BASE_DEVEL [DEVEL]   (env: STEPS, train steps, default 30;
#        ENVS, train_bench.sh's pointmass, pinpad or all (the default);
#        POLICY_STEPS, default 2000; THREADS, train threads, default 2; relabel_bench.sh's
#        EPISODES and K pass through; ROUNDS=1 runs A B once, for a smoke run)
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: $0 BASE_DEVEL [DEVEL]"; exit 2; }
base=$(realpath "$1")
this=$(realpath "${2:-devel}")
for d in "$base" "$this"; do
  for b in bench_train bench_relabel policy_bench; do
    [ -x "$d/lib/ssosil_learning/$b" ] || { echo "missing $d/lib/ssosil_learning/$b"; exit 1; }
  done
done
steps=${STEPS:-30}
policy_steps=${POLICY_STEPS:-2000}
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
echo "base: $base"
echo "this: $this"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

run_all() {  # $1 devel, $2 log prefix
  DEVEL=$1 THREADS=${THREADS:-2} bench/train_bench.sh "${ENVS:-all}" "$steps" 5 >"$2.train" 2>&1
  DEVEL=$1 bench/relabel_bench.sh a >"$2.relabel" 2>&1
  DEVEL=$1 bench/policy_bench.sh "$policy_steps" >"$2.policy" 2>&1
}
run_all "$base" "$logs/base1"
run_all "$this" "$logs/this1"
if [ "${ROUNDS:-2}" = 1 ]; then
  for f in base this; do
    for g in "$logs/${f}1".*; do cp "$g" "$logs/${f}2.${g##*.}"; done
  done
else
  run_all "$this" "$logs/this2"
  run_all "$base" "$logs/base2"
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

# Figures as "name value" lines; higher_is_better decides which run is the best of two.
figures() {  # $1 log prefix
  for c in pointmass pinpad; do
    awk -v c="$c" '$1 == c && $3 ~ /^[0-9.]+$/ && NF > 10 { print "train_" c "_cxx_samples_per_s", $2; exit }' \
      "$1.train"
  done
  sed -n 's/^summary: relabel \([0-9.]*\) s = embed .* (\([0-9]*\) demos\/s).*/relabel_seconds \1\nrelabel_embed_demos_per_s \2/p' \
    "$1.relabel"
  awk '/^policy_bench/ { p = ""; for (i = 1; i <= NF; ++i) { split($i, kv, "="); if (kv[1] == "model_image") m = kv[2]; if (kv[1] == "threads") t = kv[2]; if (kv[1] == "precision" && kv[2] != "fp32") p = "_" kv[2] } }
       /act \(image->action\)/ { print "policy_" m "px_" t "t" p "_act_p50_ms", $4; print "policy_" m "px_" t "t" p "_act_p99_ms", $7 }
       /overhead act\/forward/ { print "policy_" m "px_" t "t" p "_overhead_p99", $6 }' "$1.policy" |
    sed 's/x$//'
}
best() {  # $1 name, files...: the better of the runs
  local name=$1; shift
  cat "$@" | awk -v n="$name" '$1 == n { v[++k] = $2 } END {
    lower = (n ~ /seconds|_ms$|overhead/); b = v[1]
    for (i = 2; i <= k; ++i) if ((lower && v[i] < b) || (!lower && v[i] > b)) b = v[i]
    print b }'
}
for p in base1 base2 this1 this2; do figures "$logs/$p" >"$logs/$p.fig"; done
printf '\n%-34s %12s %12s %14s\n' figure base this "this/base"
for name in $(cut -d' ' -f1 "$logs/base1.fig"); do
  b=$(best "$name" "$logs/base1.fig" "$logs/base2.fig")
  t=$(best "$name" "$logs/this1.fig" "$logs/this2.fig")
  # A speed ratio: > 1 means this build is faster, whichever way the figure points.
  r=$(awk -v n="$name" -v b="$b" -v t="$t" 'BEGIN {
    if (b == "" || t == "" || b == 0 || t == 0) { print "-"; exit }
    lower = (n ~ /seconds|_ms$|overhead/); printf "%.3f", lower ? b / t : t / b }')
  printf '%-34s %12s %12s %13sx\n' "$name" "$b" "$t" "$r"
done
if grep -q "WARNING: the machine was busy" "$logs"/*.train; then
  echo "(train_bench warned that the machine was busy in at least one run)"
fi
