#!/usr/bin/env bash
# Closed-loop screen of one training configuration: trains it for a fixed number of steps,
# evaluates it closed loop, and prints success, training time and the final imitation loss
# on one line (also appended to OUT/../screen.csv). Options are chosen by closed-loop
# success, never by open-loop loss alone.
# Usage: scripts/screen.sh --dataset DIR [--name NAME] [--config FILE] [--labels FILE]
#          [--steps N] [--seed S] [--threads N] [--trials N] [--oracle] [--out DIR]
#          [--set key=value ...]
#   --labels   default: DIR/labels_100_seed<S>.yaml, made with make_split (all labelled,
#              10 % of each training task's demos kept for validation, the last task held out)
#   --oracle   the oracle baseline: the same network conditioned on the true task id
#   --set      training config overrides, as for the train tool (repeatable)
#   --out      default data/screen/NAME; the table is data/screen/screen.csv
# Needs a built workspace (scripts/build.sh). One thread by default.
set -euo pipefail
cd "$(dirname "$0")/.."
ws=$PWD

dataset=""
name=""
config=src/ssosil_learning/config/pointmass.yaml
labels=""
steps=4000
seed=0
threads=1
trials=100
oracle=0
out=""
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --dataset) dataset=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --config) config=$2; shift 2 ;;
    --labels) labels=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --trials) trials=$2; shift 2 ;;
    --oracle) oracle=1; shift ;;
    --out) out=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "screen: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$dataset" ] || { echo "screen: --dataset is required" >&2; exit 2; }
[ -d "$dataset" ] || { echo "screen: dataset $dataset is not a directory" >&2; exit 2; }
[ -f "$config" ] || { echo "screen: config $config not found" >&2; exit 2; }
dataset=$(cd "$dataset" && pwd)
env_name=$(sed -n 's/^env: *\([a-z]*\).*/\1/p' "$config" | head -1)
[ -n "$name" ] || name="$(basename "$config" .yaml)_s${steps}_seed${seed}$([ $oracle = 1 ] && echo _oracle || true)"
[ -n "$out" ] || out="$ws/data/screen/$name"
mkdir -p "$out"
out=$(cd "$out" && pwd)
table="$(dirname "$out")/screen.csv"
if [ $oracle = 1 ]; then
  sets+=(--set loss.contrastive_weight=0 --set model.conditioning=task)
fi

set +u; source devel/setup.bash; set -u
if [ -z "$labels" ]; then
  if [ "$env_name" = pinpad ]; then held_out=29; else held_out=9; fi
  labels="$dataset/labels_100_seed${seed}.yaml"
  [ -f "$labels" ] || devel/lib/ssosil_learning/make_split --dataset "$dataset" --fraction 1 \
    --seed "$seed" --held-out "$held_out" --validation 0.1 --out "$labels" >/dev/null
fi

echo "[screen] $name: training $steps steps ($threads thread(s)) -> $out/run"
t0=$(date +%s)
devel/lib/ssosil_learning/train --config "$config" --dataset "$dataset" --labels "$labels" \
  --run-dir "$out/run" --steps "$steps" --seed "$seed" --set threads="$threads" \
  --set plot_script=none ${sets[@]+"${sets[@]}"} >"$out/train.log" 2>&1 ||
  { tail -20 "$out/train.log"; echo "[screen] training failed, see $out/train.log" >&2; exit 1; }
t1=$(date +%s)
echo "[screen] $name: closed-loop evaluation, $trials trials per task group"
# A master of its own, so screens side by side do not share node names.
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
ROS_MASTER_URI=http://localhost:$port roslaunch -p "$port" ssosil eval.launch env:="$env_name" \
  checkpoint:="$out/run" dataset:="$dataset" labels:="$labels" trials:="$trials" seeds:=0 \
  threads:=1 out:="$out/eval" >"$out/eval.log" 2>&1 || true
[ -f "$out/eval/summary.csv" ] ||
  { tail -20 "$out/eval.log"; echo "[screen] evaluation failed, see $out/eval.log" >&2; exit 1; }
t2=$(date +%s)

/usr/bin/python3 - "$out" "$name" "$steps" "$seed" "$oracle" "$((t1 - t0))" "$((t2 - t1))" \
  "$table" "${sets[*]+${sets[*]}}" <<'EOF'
import csv, os, sys
out, name, steps, seed, oracle, train_s, eval_s, table, sets = sys.argv[1:]
rows = list(csv.DictReader(open(os.path.join(out, "run", "metrics.csv"))))
# Training compute time as the trainer recorded it (survives a resumed or re-evaluated run).
meta = open(os.path.join(out, "run", "latest", "meta.yaml")).read()
train_s = "%.0f" % float(meta.split("compute_seconds:")[1].split()[0])
tail = rows[-max(1, len(rows) // 10):]
imit = sum(float(r["imitation"]) for r in tail) / len(tail)
seed_row = next(r for r in csv.DictReader(open(os.path.join(out, "eval", "summary.csv")))
                if r["row"] == "seed")
def rate(group, key):
    n = int(seed_row[group + "_trials"] or 0)
    return float(seed_row[group + "_" + key]) / n if n else float("nan")
row = {
    "name": name, "steps": steps, "seed": seed, "oracle": oracle,
    "train_seconds": train_s, "eval_seconds": eval_s,
    "imitation_loss_last10pct": "%.4f" % imit,
    "train_success": "%.2f" % float(seed_row["train_success"]),
    "held_out_success": "%.2f" % float(seed_row["held_out_success"] or "nan"),
    "train_ends_on_target": "%.2f" % rate("train", "ends_on_target"),
    "train_ever_within": "%.2f" % rate("train", "ever_within"),
    "overrides": sets, "git_commit": seed_row["git_commit"],
}
new = not os.path.exists(table)
with open(table, "a", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(row))
    if new:
        w.writeheader()
    w.writerow(row)
print("[screen] %s: success train %s held-out %s (ends on target %s, ever within %s) | "
      "training %s s, %s steps, imitation loss %s | evaluation %s s | %s"
      % (name, row["train_success"], row["held_out_success"], row["train_ends_on_target"],
         row["train_ever_within"], train_s, steps, row["imitation_loss_last10pct"], eval_s, table))
EOF
