#!/usr/bin/env bash
# Every benchmark of bench/ at a few steps on a tiny dataset, so none can fall behind the
# code: each must run to its end (exit 0) and print its result line. The figures of a smoke
# run mean nothing and are not checked; bench/RESULTS.md holds the measured ones.
# Usage: scripts/bench_smoke.sh [work_dir]   (default: a fresh temp dir, removed on success)
# Needs a built workspace (scripts/build.sh).
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
keep=1
work=${1:-}
if [ -z "$work" ]; then
  work=$(mktemp -d /tmp/ssosil_bench_smoke.XXXXXX)
  keep=0
fi
mkdir -p "$work"
bin=devel/lib/ssosil_learning
failed=()

# run NAME EXPECTED_TEXT COMMAND...: the command must exit 0 and print EXPECTED_TEXT.
run() {
  local name=$1 expect=$2 t0=$SECONDS
  shift 2
  if "$@" >"$work/$name.log" 2>&1 && grep -q -- "$expect" "$work/$name.log"; then
    echo "bench smoke: $name ok ($((SECONDS - t0)) s)"
  else
    echo "bench smoke: $name FAILED ($((SECONDS - t0)) s; no '$expect' or a non-zero exit):"
    tail -n 20 "$work/$name.log" | sed 's/^/  | /'
    failed+=("$name")
  fi
}

# The tiny dataset the data-dependent benches share: 5 pointmass demos per task, all
# labelled but task 9 (held out), and a 50 % split with unlabelled demos for the relabel.
data=$work/demos
run collection_bench "identical_to_first=50/50" bench/collection_bench.sh 5 "$data" 1 2
"$bin/make_split" --dataset "$data" --fraction 1 --held-out 9 --out "$data/labels.yaml" \
  >"$work/split.log" 2>&1 || { cat "$work/split.log"; exit 1; }
"$bin/make_split" --dataset "$data" --fraction 0.5 --held-out 9 --out "$work/labels_50.yaml" \
  >>"$work/split.log" 2>&1 || { cat "$work/split.log"; exit 1; }
teacher=$work/pipeline/teacher
"$bin/pipeline" --config src/ssosil_learning/config/pointmass.yaml --dataset "$data" \
  --labels "$work/labels_50.yaml" --out "$work/pipeline" --rounds 0 --teacher-steps 5 \
  --set threads=1 >"$work/pipeline.log" 2>&1 || { tail -20 "$work/pipeline.log"; exit 1; }

run train_bench "bf16/fp32\|bf16: not measured" bench/train_bench.sh all 2 1
run policy_bench "bare forward" bench/policy_bench.sh 20
run robot_latency "node (arrival -> command)" bench/robot_latency.sh 20
run sim_bench "ratio node/raw" bench/sim_bench.sh pointmass 1
run sim_bench_scene "ratio node/raw" bench/sim_bench.sh src/ssosil_sim/scenes/reacher.yaml 1
run dataset_bench "speed ratio" bench/dataset_bench.sh "$data" 2
run relabel_bench "(b2)" env EPISODES=200 N=5000 K=20 QUERIES=50 LIKE="$teacher/embeddings.csv" \
  bench/relabel_bench.sh all
run sharded_relabel_bench "sharded_relabel_bench" env N=5000 IVF_LISTS=16 \
  bench/sharded_relabel_bench.sh "$teacher" "$data" "$work/labels_50.yaml"
run distributed_train_bench "two_workers_1_thread" bench/distributed_train_bench.sh 12 "$data"
run eval_bench "eval_bench videos:" env TRIALS=2 SEEDS=0 VIDEOS=1 LABELS="$data/labels.yaml" \
  bench/eval_bench.sh "$work/eval" "$teacher" "$data"
run compare_builds "this/base" env ROUNDS=1 ENVS=pinpad STEPS=2 POLICY_STEPS=20 EPISODES=200 K=20 \
  bench/compare_builds.sh devel devel
run label_page_bench "label_page_bench demos=50" /usr/bin/python3 bench/label_page_bench.py \
  "$data" "$work/label_page"
mkdir -p "$work/results/pinpad"
cp -r results/pinpad/main_job "$work/results/pinpad/"
run report_page_bench "report_page_bench runs=1" /usr/bin/python3 bench/report_page_bench.py \
  "$work/results"

if [ ${#failed[@]} -gt 0 ]; then
  echo "bench smoke: FAILED: ${failed[*]} (logs in $work)"
  exit 1
fi
echo "bench smoke: all benchmarks ran"
[ "$keep" = 1 ] || rm -rf "$work"
