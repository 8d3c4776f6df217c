#!/usr/bin/env bash
# Data-parallel training throughput: the train tool on the same pointmass demos and config,
# run three times side by side in this script: 1 process x 2 threads (the default on this
# machine), 2 workers x 1 thread (c10d/Gloo over loopback) and 1 process x 1 thread (the
# per-worker compute). Prints samples/s of each, the ratio 2 workers / 1 process, the time
# per step spent in collectives, the last logged loss of each run (the workers take the
# same steps as one process, so time to the same loss is time to the same step), and a
# strong-scaling table (fixed global batch) extrapolated to 8 and 32 workers with the model
# printed beside it.
# Usage: bench/distributed_train_bench.sh [steps] [dataset_dir]
#   Without dataset_dir, 20 pointmass demos per task are collected (collect.launch workers:=2)
#   into /tmp/ssosil_distributed_bench/demos once.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-60}
data=${2:-}
work=/tmp/ssosil_distributed_bench
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
bin=devel/lib/ssosil_learning
mkdir -p "$work"
if [ -z "$data" ]; then
  data=$work/demos
  if [ ! -f "$data/index.csv" ] || [ "$(wc -l < "$data/index.csv")" -lt 201 ]; then
    rm -rf "$data"
    roslaunch ssosil collect.launch env:=pointmass episodes_per_task:=20 workers:=2 \
      out:="$data" >"$work/collect.log" 2>&1
  fi
fi
labels=$work/labels.yaml
"$bin/make_split" --dataset "$data" --fraction 1.0 --seed 0 --validation 0 --out "$labels" >/dev/null
common=(--config src/ssosil_learning/config/pointmass.yaml --dataset "$data" --labels "$labels"
        --steps "$steps" --seed 0 --set checkpoint_every=0 --set plot_script=none
        --set metrics_every=1)
port=$((29500 + $$ % 1000))
run() {  # name threads [train options]
  local name=$1 threads=$2
  shift 2
  rm -rf "$work/$name"
  "$bin/train" "${common[@]}" --run-dir "$work/$name" --set threads="$threads" "$@" \
    >"$work/$name.out" 2>"$work/$name.err"
  grep -h "done at step" "$work/$name.err" | grep -v "^\[train [1-9]" | tail -1
}
echo "one_process_2_threads $(run one2 2)"
echo "two_workers_1_thread  $(run two1 1 --workers 2 --store 127.0.0.1:$port)"
echo "one_process_1_thread  $(run one1 1)"
/usr/bin/python3 - "$work" "$steps" <<'PY'
import csv, os, re, sys, yaml
work, steps = sys.argv[1], int(sys.argv[2])
cfg = yaml.safe_load(open("src/ssosil_learning/config/pointmass.yaml"))
batch = cfg.get("optim", {}).get("batch_size", 64)
def parse(name):
    err = open(os.path.join(work, name + ".err")).read()
    line = [l for l in err.splitlines() if "done at step" in l and not re.match(r"\[train [1-9]", l)][-1]
    m = re.search(r"(\d+) steps in ([\d.e+-]+) s \(([\d.e+-]+) it/s\), ([\d.e+-]+) s of it", line)
    n, secs, _, comm = int(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4))
    rows = list(csv.DictReader(open(os.path.join(work, name, "metrics.csv"))))
    # Steady state: compute_seconds between the 10th step and the last.
    first = next(r for r in rows if int(r["step"]) >= 10)
    last = rows[-1]
    per_step = (float(last["compute_seconds"]) - float(first["compute_seconds"])) / (
        int(last["step"]) - int(first["step"]))
    return dict(n=n, per_step=per_step, comm=comm / n, loss=float(last["total_loss"]),
                losses=[float(r["total_loss"]) for r in rows])
one2, two1, one1 = parse("one2"), parse("two1"), parse("one1")
print(f"{'run':24s} {'s/step':>8s} {'samples/s':>10s} {'collectives s/step':>19s} {'last loss':>10s}")
for name, r in (("1 process x 2 threads", one2), ("2 workers x 1 thread", two1),
                ("1 process x 1 thread", one1)):
    print(f"{name:24s} {r['per_step']:8.3f} {batch / r['per_step']:10.1f} {r['comm']:19.4f} "
          f"{r['loss']:10.5f}")
# The workers take one process's steps up to float rounding, which training amplifies.
agree = 0
for a, b in zip(one2["losses"], two1["losses"]):
    if abs(a - b) > 1e-5 * max(1.0, abs(a)):
        break
    agree += 1
rel = abs(one2["loss"] - two1["loss"]) / max(1e-12, abs(one2["loss"]))
print(f"distributed_train_bench ratio 2 workers x 1 thread / 1 process x 2 threads = "
      f"{one2['per_step'] / two1['per_step']:.2f} (samples/s); collectives "
      f"{100 * two1['comm'] / two1['per_step']:.1f} % of a step; losses equal to 1e-5 for the "
      f"first {agree} steps, last loss {100 * rel:.3f} % apart")
# Strong scaling, fixed global batch: T(N) = T_serial + T_parallel / N + C(N). From the
# 1-thread process, T1 = T_serial + T_parallel; from 2 workers, T2 - C2 = T_serial +
# T_parallel / 2. Ring all-reduce and all-gather move 2 (N-1)/N of the buffer per worker:
# C(N) = C2 * (2 (N-1) / N) / 1 (bandwidth-bound, loopback's bandwidth; a network is slower).
t1, t2, c2 = one1["per_step"], two1["per_step"], two1["comm"]
t_par = max(0.0, 2 * (t1 - (t2 - c2)))
t_ser = max(0.0, t1 - t_par)
print(f"model: T(N) = {t_ser:.3f} s serial + {t_par:.3f} s / N + C(N), C(N) = {c2:.4f} s x 2(N-1)/N")
print(f"{'workers':>8s} {'s/step':>8s} {'samples/s':>10s} {'speed-up vs 1 x 1 thread':>25s}")
for n in (1, 2, 8, 32):
    c = c2 * (2 * (n - 1) / n) if n > 1 else 0.0
    t = t_ser + t_par / n + c
    print(f"{n:8d} {t:8.3f} {batch / t:10.1f} {t1 / t:25.2f}")
PY
