#!/usr/bin/env bash
# Policy node latency in camera mode (a robot): from a frame's arrival at the node to the
# publication of its geometry_msgs/Twist command (the pointmass Twist robot file), p50 and
# p99 as the node reports them over its last 1000 actions, for N frames of a 64x64 demo
# published at 50 Hz; beside it, in the same run, PolicyRunner::act alone on the same
# checkpoint (policy_bench, 1 thread). An untrained checkpoint of config/pointmass.yaml is
# made first (speed does not depend on the weights); pass one to time it.
# Usage: bench/robot_latency.sh [frames] [checkpoint]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-2000}
checkpoint=${2:-}
export PATH="/usr/bin:$PATH"
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
demo=bags/pointmass/pointmass_task03_seed900003.bag
robot=src/ssosil_learning/config/robot_pointmass_twist.yaml
work=$(mktemp -d /tmp/robot_latency.XXXXXX)
export ROS_MASTER_URI=http://localhost:11599 ROS_HOME=$work
cleanup() { kill "${node_pid:-}" "${core_pid:-}" 2>/dev/null || true; }
trap cleanup EXIT
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
if [ -z "$checkpoint" ]; then
  mkdir -p "$work/data"
  # Each sample bag twice: a split needs two demos of every task.
  for b in bags/pointmass/*.bag; do
    cp "$b" "$work/data/"
    cp "$b" "$work/data/copy_$(basename "$b")"
  done
  make_split_out=$(rosrun ssosil_learning make_split --dataset "$work/data" --fraction 1 \
    --validation 0 --out "$work/data/labels.yaml" 2>&1) || { echo "$make_split_out"; exit 1; }
  rosrun ssosil_learning train --config src/ssosil_learning/config/pointmass.yaml \
    --dataset "$work/data" --labels "$work/data/labels.yaml" --run-dir "$work/run" --steps 1 \
    --set threads=1 --set checkpoint_every=0 --set plot_script=none >"$work/train.log" 2>&1 ||
    { tail "$work/train.log"; exit 1; }
  checkpoint=$work/run
fi
roscore -p 11599 >"$work/roscore.log" 2>&1 &
core_pid=$!
until rostopic list >/dev/null 2>&1; do sleep 0.2; done
rosrun ssosil_learning policy_node _robot:="$(pwd)/$robot" _checkpoint:="$checkpoint" \
  _demo:="$(pwd)/$demo" _threads:=1 >"$work/policy.log" 2>&1 &
node_pid=$!
/usr/bin/python3 - "$frames" "$demo" "$work/node_latency" <<'PY'
import sys, time
import rosbag, rospy
from sensor_msgs.msg import Image
from std_srvs.srv import Trigger
from ssosil_msgs.msg import PolicyStatus
n, demo = int(sys.argv[1]), sys.argv[2]
rospy.init_node("robot_latency", disable_signals=True)
frames = [m for _, m, _ in rosbag.Bag(demo).read_messages(topics=["/image"])]
status = []
rospy.Subscriber("/policy/status", PolicyStatus, status.append)
pub = rospy.Publisher("/camera/image_raw", Image, queue_size=10)
rospy.wait_for_service("/policy/start", timeout=60)
while pub.get_num_connections() == 0:
    time.sleep(0.05)
res = rospy.ServiceProxy("/policy/start", Trigger)()
assert res.success, res.message
rate = rospy.Rate(50)
for i in range(n):
    f = frames[i % len(frames)]
    f.header.stamp = rospy.Time.now()
    pub.publish(f)
    rate.sleep()
time.sleep(1.5)  # the next heartbeat status carries the last actions
rospy.ServiceProxy("/policy/stop", Trigger)()
s = status[-1]
print("policy node, camera mode, Twist: %d frames, %d dropped, %d actions: latency p50 %.3f ms, "
      "p99 %.3f ms" % (s.frames, s.frames_dropped, s.actions, s.latency_ms_p50, s.latency_ms_p99))
with open(sys.argv[3], "w") as f:
    f.write("%f %f\n" % (s.latency_ms_p50, s.latency_ms_p99))
PY
bench=$(devel/lib/ssosil_learning/policy_bench --checkpoint "$checkpoint" --demo "$demo" \
  --steps "$frames" --threads 1)
echo "$bench"
read -r node50 node99 <"$work/node_latency"
act=$(echo "$bench" | sed -n 's/.*act (image->action): p50 \([0-9.]*\) ms  p99 \([0-9.]*\) ms.*/\1 \2/p')
read -r act50 act99 <<<"$act"
awk -v n50="$node50" -v n99="$node99" -v a50="$act50" -v a99="$act99" 'BEGIN {
  printf "node (arrival -> command) / act alone: p50 %.2fx  p99 %.2fx   (goal: node p99 <= 2 ms)\n",
         n50 / a50, n99 / a99 }'
