#!/usr/bin/env bash
# The main job on a small built-in default: installs and builds, collects a demo dataset
# with the scripted expert, labels a fraction of it, trains a teacher, relabels the rest
# with kNN pseudo-pairs, trains a student, evaluates both in closed loop, and prints the
# retrieval and success tables.
# Usage: scripts/main_job.sh [--env pinpad|pointmass] (default pinpad) [--episodes-per-task N] [--out DIR]
#          [--seed S] [--fraction F] [--steps N] [--k K] [--selection S] [--trials N] [--threads N]
# --threads 1 trains with one torch thread: slower on an idle machine, but it does not stall
# when another process takes one of the two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
ws=$PWD

env_name=pinpad
episodes=40
seed=0
out=""
fraction=0.15
steps=3000
k=10
selection=self
trials=50
threads=0  # 0: the config's (2)
while [ $# -gt 0 ]; do
  case "$1" in
    --env) env_name=$2; shift 2 ;;
    --episodes-per-task) episodes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --fraction) fraction=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --k) k=$2; shift 2 ;;
    --selection) selection=$2; shift 2 ;;
    --trials) trials=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "main_job: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$env_name" in pointmass|pinpad) ;; *)
  echo "main_job: --env must be pointmass or pinpad, got '$env_name'" >&2; exit 2 ;;
esac
[ -n "$out" ] || out="$ws/data/main_job/$env_name"
out=$(realpath -m "$out")  # roslaunch runs its nodes in ~/.ros: relative paths would land there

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

# Labelling: a seeded split keeps the task of `fraction` of each training task's demos;
# the last task is held out of training entirely.
if [ "$env_name" = pointmass ]; then held_out=9; else held_out=29; fi
labels="$out/labels.yaml"
[ -f "$labels" ] || devel/lib/ssosil_learning/make_split --dataset "$dataset" \
  --fraction "$fraction" --seed "$seed" --held-out "$held_out" --out "$labels"

echo "[main_job] train.launch: teacher -> relabel (k=$k, selection $selection) -> student, $steps steps each"
roslaunch ssosil train.launch env:="$env_name" dataset:="$dataset" labels:="$labels" \
  run_dir:="$out/pipeline" rounds:=1 k:="$k" selection:="$selection" steps:="$steps" \
  seed:="$seed" threads:="$threads" \
  >"$out/train.log" 2>&1 || true
# roslaunch exits 0 even when its required node failed: the log says whether it completed.
grep -q "learner: pipeline complete" "$out/train.log" ||
  { tail -40 "$out/train.log"; echo "[main_job] training failed, see $out/train.log" >&2; exit 1; }
grep -oE "learner: (teacher|relabel_round_1|student_1): done.*" "$out/train.log" | sort -u || true

for phase in teacher student_1; do
  echo "[main_job] closed-loop evaluation of the $phase ($trials trials per task group)"
  roslaunch ssosil eval.launch env:="$env_name" checkpoint:="$out/pipeline/$phase" \
    dataset:="$dataset" labels:="$labels" trials:="$trials" seeds:="$seed" \
    out:="$out/eval_$phase" videos:=2 >"$out/eval_$phase.log" 2>&1 || true
done

echo
echo "[main_job] retrieval (TR score, $out/pipeline/report/)"
cat "$out"/pipeline/report/*.md 2>/dev/null || echo "(no retrieval report)"
for phase in teacher student_1; do
  echo
  echo "[main_job] closed-loop success of the $phase ($out/eval_$phase/)"
  cat "$out/eval_$phase"/*.md 2>/dev/null || { echo "(evaluation failed, see $out/eval_$phase.log)"; }
done

# The point of the run in one line: few labels, then relabelling.
/usr/bin/python3 - "$out" "$labels" "$selection" "$k" <<'PY'
import csv, os, sys
import yaml
out, labels, selection, k = sys.argv[1:]
def rates(phase):
    """Per group (train, held_out): "80 % (95 % CI 71-87 %)" over the pooled trials."""
    path = os.path.join(out, "eval_" + phase, "summary.csv")
    if not os.path.exists(path):
        return None
    row = next(r for r in csv.DictReader(open(path)) if r["row"] == "pooled")
    def text(g):
        if not row[g + "_success"]:
            return "n/a"
        return "%.0f %% (95 %% CI %.0f-%.0f %%)" % tuple(
            100 * float(row[g + key]) for key in ("_success", "_ci_low", "_ci_high"))
    return [text(g) for g in ("train", "held_out")]
def labelled_share():
    split = yaml.safe_load(open(labels))
    n = {key: len(split.get(key) or []) for key in ("labelled", "unlabelled")}
    total = n["labelled"] + n["unlabelled"]
    return 100.0 * n["labelled"] / total if total else float("nan"), n
teacher, student = rates("teacher"), rates("student_1")
share, n = labelled_share()
pairs = "each unlabelled demo with itself" if selection == "self" else "%s, k %s" % (selection, k)
if teacher and student:
    print("[main_job] %.0f %% of the training demos labelled (%d labelled, %d unlabelled), "
          "pseudo-pairs %s: training-task success teacher %s -> student %s "
          "(held-out task %s -> %s)"
          % (share, n["labelled"], n["unlabelled"], pairs, teacher[0], student[0], teacher[1],
             student[1]))
PY
echo "[main_job] report page: $(/usr/bin/python3 scripts/report_page.py "$out")"
