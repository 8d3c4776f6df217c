#!/usr/bin/env bash
# Relabelling benchmarks (ssosil_learning), each printing its ratios in one run:
#  (a) bench_relabel: the whole relabel of 8000 pointmass demos at k=200 (embedding rate,
#      kNN time, files) beside FAISS's own exact search and a brute-force torch addmm+topk on
#      the same embeddings. Uses the 8000-bag dataset of collection_bench.sh when it exists,
#      else a DemoDataset::fromMemory of 8000 synthetic 51-frame 64x64 episodes (~10 GB RAM at
#      peak). Goal: < 10 s on 2 cores.
#  (b) bench_ivf: 1,000,000 synthetic 128-d unit embeddings with the approximate indexes,
#      IVF (per probe count) and HNSW (per efSearch): build and search time, recall@200
#      against exact search on 1000 sampled queries. Goal: recall >= 0.95.
# Usage: [DEVEL=devel] bench/relabel_bench.sh [a|b|all] (default all). Timings are noisy on
# shared cores: the load average is printed beside them.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
devel=$(realpath "${DEVEL:-devel}")
set +u; source "$devel/setup.bash"; set -u
which=${1:-all}
dir=$devel/lib/ssosil_learning
cd src/ssosil_learning  # config/pointmass.yaml
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ $which == a || $which == all ]]; then
  dataset=/tmp/ssosil_collection_bench
  if [[ -f $dataset/index.csv ]] && (( $(ls "$dataset"/*.bag | wc -l) >= 8000 )); then
    "$dir/bench_relabel" --dataset "$dataset" --k 200
  else
    "$dir/bench_relabel" --episodes 8000 --frames 51 --size 64 --k 200
  fi
  echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
if [[ $which == b || $which == all ]]; then
  "$dir/bench_ivf" --n 1000000 --dim 128 --k 200 --queries 1000 --per-cluster 100 \
    --probes 32,128,512 --hnsw-ef 256,512,1024
  echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
