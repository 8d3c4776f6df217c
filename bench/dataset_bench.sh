#!/usr/bin/env bash
# Dataset loading: DemoDataset::load of a pointmass demo directory (default the collection
# benchmark's 8000 bags) beside a plain read of the same files, rosbag's own sequential read
# of the images, and one write of the raw pixel bytes into fresh memory; once with the page
# cache warm and once cold (dropped before each reader; needs root, skipped otherwise).
# Prints seconds, the ratios (goal: load >= 0.5x the plain read's speed) and resident memory
# against the raw pixel bytes (goal <= 1.3x).
# Usage: bench/dataset_bench.sh [dataset_dir] [threads]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-/tmp/ssosil_collection_bench}
threads=${2:-$(nproc)}
export PATH="/usr/bin:$PATH"
devel=${DEVEL:-devel}
bin="$devel/lib/ssosil_learning/bench_dataset_load"
[ -x "$bin" ] || { echo "build first: $bin missing"; exit 1; }
[ -d "$dir" ] || { echo "no dataset at $dir (bench/collection_bench.sh records one)"; exit 1; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
"$bin" "$dir" --threads "$threads"
if [ "$(id -u)" = 0 ]; then
  "$bin" "$dir" --threads "$threads" --cold
else
  echo "cold page cache: skipped (dropping the cache needs root)"
fi
