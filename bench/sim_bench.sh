#!/usr/bin/env bash
# Sim throughput: the raw core loop (reset + expert + step + render, no ROS) beside the sim
# node in lockstep driven through ROS by the expert node, in one run. Prints both rates and
# the ratio. Usage: bench/sim_bench.sh [pointmass|pinpad|TASK_FILE.yaml] [episodes_per_task]
# (a task file: that scene env).
set -euo pipefail
cd "$(dirname "$0")/.."
env_name=${1:-pointmass}
episodes=${2:-20}
export PATH="/usr/bin:$PATH"
export LP_NUM_THREADS=0  # as sim.launch sets for the node
set +u; source devel/setup.bash; set -u

scene=""
case "$env_name" in *.yaml) scene=$(realpath "$env_name"); env_name=scene ;; esac

raw=$(devel/lib/ssosil_sim/raw_loop_bench --env "$env_name" --scene "$scene" --steps 20000 --seed 0)
echo "$raw"
raw_rate=$(echo "$raw" | sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p')

log=$(mktemp)
roslaunch bench/sim_node_rate.launch env:="$env_name" scene:="$scene" episodes_per_task:="$episodes" >"$log" 2>&1 || true
line=$(grep -o 'collector: .*steps/s' "$log" | tail -1)
[ -n "$line" ] || { echo "node run failed, log: $log"; exit 1; }
echo "node_lockstep $line"
node_rate=$(echo "$line" | sed -n 's/.* \([0-9.]*\) steps\/s/\1/p')
rm -f "$log"
env_label=$(echo "$raw" | sed -n 's/.*env=\([^ ]*\).*/\1/p')
/usr/bin/python3 - "$env_label" "$raw_rate" "$node_rate" <<'PY'
import sys
env, raw, node = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
print(f"sim_bench env={env} raw_loop={raw:.0f} steps/s node_lockstep={node:.0f} steps/s "
      f"ratio node/raw={node / raw:.2f} (goal >= 0.8)")
PY
