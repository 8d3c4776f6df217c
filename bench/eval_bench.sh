#!/usr/bin/env bash
# Evaluation throughput: eval.launch with 100 trials x 3 seeds of pointmass (per seed 100
# episodes on training tasks + 100 on the held-out task: 600 episodes, 30000 steps), once
# with the one-shot policy and once with the random policy (sim + ROS alone), wall time of
# each. Without a checkpoint, collects a small dataset (30 demos per task), splits it
# (task 9 held out) and trains a short teacher of config/pointmass.yaml: throughput does
# not depend on how well the policy was trained.
# A third run, the one-shot policy again with rollout videos (videos:=VIDEOS per group and
# outcome, default 2), prints the time the videos add, as a ratio to the first run.
# Usage: [LABELS=file] [VIDEOS=n] bench/eval_bench.sh [work_dir] [checkpoint dataset_dir]
# (LABELS: the labels file of the checkpoint's split; default <dataset_dir>/labels.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/ssosil_eval_bench}
checkpoint=${2:-}
dataset=${3:-$work/pm30}
trials=${TRIALS:-100}
seeds=${SEEDS:-0,1,2}
labels=${LABELS:-}
videos=${VIDEOS:-2}
export PATH="/usr/bin:$PATH"
devel=${DEVEL:-devel}
set +u; source "$devel/setup.bash"; set -u
mkdir -p "$work"
if [ -z "$checkpoint" ]; then
  if [ ! -f "$dataset/labels.yaml" ]; then
    rm -rf "$dataset"
    roslaunch ssosil collect.launch env:=pointmass episodes_per_task:=30 out:="$dataset" \
      >"$work/collect.log" 2>&1
    "$devel/lib/ssosil_learning/make_split" --dataset "$dataset" --fraction 1 --held-out 9 \
      --out "$dataset/labels.yaml" >/dev/null
  fi
  checkpoint="$work/run"
  "$devel/lib/ssosil_learning/train" --config src/ssosil_learning/config/pointmass.yaml \
    --dataset "$dataset" --labels "$dataset/labels.yaml" --run-dir "$checkpoint" --steps 50 \
    --set resume=false --set plot_script=none >"$work/train.log" 2>&1
fi
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for run in checkpoint random videos; do
  policy=$run
  extra=()
  if [ "$run" = videos ]; then policy=checkpoint; extra=(videos:="$videos"); fi
  rm -rf "$work/eval_$run"
  start=$(date +%s.%N)
  roslaunch ssosil eval.launch env:=pointmass policy:="$policy" checkpoint:="$checkpoint" \
    dataset:="$dataset" ${labels:+labels:="$labels"} trials:="$trials" seeds:="$seeds" \
    out:="$work/eval_$run" "${extra[@]}" \
    >"$work/eval_$run.log" 2>&1 || true
  end=$(date +%s.%N)
  /usr/bin/python3 - "$work/eval_$run/results.json" "$run" "$start" "$end" <<'PY'
import json, sys
path, run, start, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
r = json.load(open(path))
wall = end - start
n = len(r["trials"])
print(f"eval_bench run={run} episodes={n} steps={r['steps']:.0f} launch_wall={wall:.1f}s "
      f"evaluation={r['compute_seconds']:.1f}s steps_per_s={r['steps'] / r['compute_seconds']:.0f} "
      f"train={r['summary']['train']['mean']:.2f} videos={len(r.get('videos', []))} "
      f"(goal: 100 trials x 3 seeds < 300 s)")
PY
done
/usr/bin/python3 - "$work/eval_checkpoint/results.json" "$work/eval_videos/results.json" <<'PY'
import json, sys
plain, videos = (json.load(open(p))["compute_seconds"] for p in sys.argv[1:])
print(f"eval_bench videos: {videos:.1f} s with videos vs {plain:.1f} s without, ratio "
      f"{videos / plain:.3f} (goal <= 1.20)")
PY
