#!/usr/bin/env bash
# Sharded relabelling: the relabel tool on real demos and a trained teacher as 1 process x 2
# threads, 2 workers x 1 thread (each embeds half the demos and searches half the queries of
# an IVF index worker 0 built and broadcast) and 1 process x 1 thread, side by side; the
# pairs of the runs are compared as sets. Then bench_ivf measures, on one thread, the IVF
# build and search at 1,000,000 embeddings shaped like the teacher's, and a table
# extrapolates a 1M-demo relabel to N workers (the model is printed) and names the worker
# count at which it takes <= 60 s.
# Usage: [IVF_LISTS=N] [N=n] bench/sharded_relabel_bench.sh TEACHER_RUN_DIR DATASET_DIR LABELS_FILE
#   IVF_LISTS: inverted lists of the 1M index (default 0: 4 sqrt(n) = 4000); fewer lists
#   build faster and search slower. N: synthetic embeddings of the bench_ivf run (default
#   1000000; fewer for a smoke run).
#   e.g. a pointmass teacher of `pipeline`, its dataset and labels file; the teacher's
#   embeddings.csv shapes the 1M synthetic embeddings.
set -euo pipefail
cd "$(dirname "$0")/.."
teacher=$1 data=$2 labels=$3
work=/tmp/ssosil_sharded_relabel_bench
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
bin=devel/lib/ssosil_learning
rm -rf "$work"; mkdir -p "$work"
common=(--teacher "$teacher" --dataset "$data" --labels "$labels" --k 10 --index ivf)
port=$((29500 + $$ % 1000))
"$bin/relabel" "${common[@]}" --out "$work/one2" --threads 2 >"$work/one2.log" 2>&1
"$bin/relabel" "${common[@]}" --out "$work/two1" --threads 1 --workers 2 \
  --store 127.0.0.1:$port >"$work/two1.log" 2>&1
"$bin/relabel" "${common[@]}" --out "$work/one1" --threads 1 >"$work/one1.log" 2>&1
dim=$(head -1 "$teacher/embeddings.csv" | tr ',' '\n' | grep -c '^z')
"$bin/bench_ivf" --n "${N:-1000000}" --dim "$dim" \
  --k 10 --queries 1000 --like "$teacher/embeddings.csv" --lists "${IVF_LISTS:-0}" --probes 32 \
  --hnsw-ef '' --threads 1 \
  >"$work/ivf.log" 2>&1
/usr/bin/python3 - "$work" "$dim" <<'PY'
import csv, math, os, re, sys
work, dim = sys.argv[1], int(sys.argv[2])
def run(name):
    log = open(os.path.join(work, name + ".log")).read()
    emb, knn = [float(x) for x in re.findall(r"embedding ([\d.]+) s, kNN ([\d.]+) s", log)[0]]
    demos = int(re.search(r"(\d+) demos embedded", log).group(1))
    with open(os.path.join(work, name, "relabel_round_1", "pseudo_pairs.csv")) as f:
        pairs = {tuple(r[:2]) for r in list(csv.reader(f))[1:]}
    return dict(emb=emb, knn=knn, demos=demos, pairs=pairs)
one2, two1, one1 = run("one2"), run("two1"), run("one1")
print(f"{'run':24s} {'embed s':>8s} {'demos/s/worker':>15s} {'kNN s':>7s} {'pairs':>7s}")
for name, r, w in (("1 process x 2 threads", one2, 1), ("2 workers x 1 thread", two1, 2),
                   ("1 process x 1 thread", one1, 1)):
    print(f"{name:24s} {r['emb']:8.3f} {r['demos'] / w / r['emb']:15.0f} {r['knn']:7.3f} "
          f"{len(r['pairs']):7d}")
same = one1["pairs"] == two1["pairs"]
print(f"sharded_relabel_bench 2 workers x 1 thread / 1 process x 2 threads = "
      f"{(one2['emb'] + one2['knn']) / (two1['emb'] + two1['knn']):.2f} (embed + kNN); pairs of "
      f"2 workers {'==' if same else '!='} 1 process (1 thread), "
      f"{len(one1['pairs'] ^ two1['pairs']) // 2} differ")
ivf = open(os.path.join(work, "ivf.log")).read()
for line in ivf.strip().splitlines()[-3:]:
    print("  bench_ivf: " + line)
m = re.search(r"core nearestNeighboursOf.*?build ([\d.]+) s, search ([\d.]+) s for (\d+) queries", ivf)
build, search_s, queries = float(m.group(1)), float(m.group(2)), int(m.group(3))
n = 1_000_000
embed_rate = two1["demos"] / 2 / two1["emb"]  # demos/s of one 1-thread worker
search_rate = queries / search_s                # queries/s, one thread
index_bytes = n * dim * 4                       # the IVF index's flat codes
print(f"model (1M demos, 1-thread workers): T(N) = 1e6 / (N x {embed_rate:.0f} demos/s) "
      f"+ {build:.1f} s IVF build on worker 0 + {index_bytes / 1e9:.2f} GB broadcast at an assumed 1 GB/s "
      f"+ 1e6 / (N x {search_rate:.0f} queries/s)")
print(f"{'workers':>8s} {'T (s)':>8s}")
for w in (1, 2, 8, 32, 64, 128, 256):
    t = n / (w * embed_rate) + build + index_bytes / 1e9 + n / (w * search_rate)
    print(f"{w:8d} {t:8.1f}")
floor = build + index_bytes / 1e9
if floor < 60:
    best = math.ceil((n / embed_rate + n / search_rate) / (60 - floor))
    print(f"relabel of 1M <= 60 s from {best} workers")
else:
    print(f"never <= 60 s: the IVF build on worker 0 alone is {floor:.1f} s (fewer lists "
          f"(IVF_LISTS) or more threads for the build)")
PY
