#!/usr/bin/env bash
# Policy latency, image -> action (PolicyRunner::act: resize to the model's size, frame
# stack, tensor, forward, clip) beside the bare model forward pass, interleaved in one run,
# p50 and p99 over >= 1000 steps of a 64x64 pointmass demo replayed as observations.
# Models: config/pointmass.yaml (64x64 frames) and the same on frames downscaled to 32x32
# (model.image_size=32), each with 1 and 2 torch threads. An untrained checkpoint of each
# config is made first (speed does not depend on the weights); pass a checkpoint to time it.
# Where the CPU has avx512_bf16 or amx_bf16, the 64x64 model on one thread runs again with
# precision bf16 (PolicyRunnerConfig::precision) beside it.
# Usage: bench/policy_bench.sh [steps] [checkpoint]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-2000}
checkpoint=${2:-}
export PATH="/usr/bin:$PATH"
devel=${DEVEL:-devel}
bin="$devel/lib/ssosil_learning/policy_bench"
demo=bags/pointmass/pointmass_task03_seed900003.bag
[ -x "$bin" ] || { echo "build first: $bin missing"; exit 1; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
if [ -n "$checkpoint" ]; then
  for threads in 1 2; do
    "$bin" --checkpoint "$checkpoint" --demo "$demo" --steps "$steps" --threads "$threads"
  done
  exit 0
fi
for size in 64 32; do
  for threads in 1 2; do
    "$bin" --config src/ssosil_learning/config/pointmass.yaml --set model.image_size=$size \
      --demo "$demo" --steps "$steps" --threads "$threads"
  done
done
if grep -qwE 'avx512_bf16|amx_bf16' /proc/cpuinfo; then
  "$bin" --config src/ssosil_learning/config/pointmass.yaml --demo "$demo" --steps "$steps" \
    --threads 1 --precision bf16
fi
