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
#      (b1) teacher-shaped: one Gaussian per task with the mean and covariance of a trained
#      teacher's embeddings (bench_ivf --like; LIKE=embeddings.csv, default the largest
#      pointmass teacher embeddings.csv under data/; skipped when there is none);
#      (b2) the hard case: clusters of 100 isotropic points, half the k = 200 neighbours of
#      an item in other clusters at nearly equal distances.
# Usage: [DEVEL=devel] [LIKE=file] bench/relabel_bench.sh [a|b|b1|b2|all] (default all).
#   Smaller runs (scripts/bench_smoke.sh): EPISODES (a, default 8000), N (b, default
#   1000000), K (default 200), QUERIES (b, default 1000).
# Timings are noisy on shared cores: the load average is printed beside them.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
devel=$(realpath "${DEVEL:-devel}")
set +u; source "$devel/setup.bash"; set -u
which=${1:-all}
episodes=${EPISODES:-8000} n=${N:-1000000} k=${K:-200} queries=${QUERIES:-1000}
dir=$devel/lib/ssosil_learning
like=${LIKE:-$(ls -S data/*/pointmass/*/pipeline/teacher/embeddings.csv 2>/dev/null | head -1 ||
               true)}
[[ -n $like && -f $like ]] && like=$(realpath "$like")
cd src/ssosil_learning  # config/pointmass.yaml
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ $which == a || $which == all ]]; then
  dataset=/tmp/ssosil_collection_bench
  if [[ -f $dataset/index.csv ]] && (( $(ls "$dataset"/*.bag | wc -l) >= episodes )); then
    "$dir/bench_relabel" --dataset "$dataset" --k "$k"
  else
    "$dir/bench_relabel" --episodes "$episodes" --frames 51 --size 64 --k "$k"
  fi
  echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
if [[ $which == b || $which == b1 || $which == all ]]; then
  if [[ -n $like && -f $like ]]; then
    echo "(b1) teacher-shaped embeddings like $like (sha256 $(sha256sum "$like" | cut -c1-16))"
    "$dir/bench_ivf" --n "$n" --dim 128 --k "$k" --queries "$queries" --like "$like" \
      --probes 8,16,32,64 --hnsw-ef 256,512
    echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
  else
    echo "(b1) skipped: no teacher embeddings.csv (set LIKE=..., or run the pipeline first)"
  fi
fi
if [[ $which == b || $which == b2 || $which == all ]]; then
  echo "(b2) hard case: clusters of 100 isotropic points"
  "$dir/bench_ivf" --n "$n" --dim 128 --k "$k" --queries "$queries" --per-cluster 100 \
    --probes 32,128,512 --hnsw-ef 256,512,1024
  echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
