#!/usr/bin/env bash
# The main job on a small built-in default: installs and builds, collects a demo dataset
# with the scripted expert, and prints its summary.
# Usage: scripts/main_job.sh [--env pointmass|pinpad] [--episodes-per-task N] [--out DIR]
#                            [--seed S]
set -euo pipefail
cd "$(dirname "$0")/.."
ws=$PWD

env_name=pointmass
episodes=20
seed=0
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --env) env_name=$2; shift 2 ;;
    --episodes-per-task) episodes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "main_job: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$env_name" in pointmass|pinpad) ;; *)
  echo "main_job: --env must be pointmass or pinpad, got '$env_name'" >&2; exit 2 ;;
esac
[ -n "$out" ] || out="$ws/data/main_job/$env_name"

scripts/install_deps.sh
export PATH="/usr/bin:$PATH"
scripts/build.sh >/tmp/ssosil_build.log 2>&1 || { tail -40 /tmp/ssosil_build.log; exit 1; }
set +u; source devel/setup.bash; set -u

dataset="$out/demos"
if [ -f "$dataset/index.csv" ]; then
  echo "[main_job] dataset $dataset exists, not collecting again"
else
  echo "[main_job] collecting $episodes demos per task of $env_name into $dataset"
  mkdir -p "$out"
  roslaunch ssosil collect.launch env:="$env_name" episodes_per_task:="$episodes" \
    seed:="$seed" out:="$dataset" >"$out/collect.log" 2>&1 || true
  grep -o 'collector: [0-9]* episodes.*' "$out/collect.log" | tail -1 || true
fi
echo "[main_job] dataset summary"
devel/lib/ssosil_learning/dataset_summary "$dataset"
