#!/usr/bin/env bash
# Two hosts on one machine: two network namespaces joined by a veth pair (10.77.0.1 and
# 10.77.0.2, nothing else reachable), made and removed by this script (needs root for
# `ip netns`; where it does not work the script says so and exits 0). Three checks, each
# bounded in time:
#   1. parallel collection: the master and worker 0's sim/expert/recorder/collector group in
#      host A, worker 1's group in host B, one output directory; the bags must be
#      byte-identical to those of one worker on one host;
#   2. data-parallel training: `train --workers 2`, rank 0 in A (serving the store), rank 1
#      in B, over Gloo on the veth pair;
#   3. a host cut off mid-run: B's link goes down after the first checkpoint; both workers
#      must stop with the relaunch message within the store timeout, the checkpoint intact;
#      with the link up again the same commands resume from it and finish.
#
#   scripts/two_hosts.sh [WORK_DIR]     (default: a fresh directory under /tmp, removed after)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u

tag=$$
A=ssosil_a_$tag B=ssosil_b_$tag
IF_A=vsa$tag IF_B=vsb$tag
IP_A=10.77.0.1 IP_B=10.77.0.2
ROS_PORT=11311 STORE_PORT=29500
STORE_TIMEOUT=10

if [ "$(id -u)" != 0 ] || ! ip netns add "$A" 2>/dev/null; then
  echo "two_hosts.sh: skipped: 'ip netns' does not work here (needs root and network namespaces)"
  exit 0
fi
work="${1:-$(mktemp -d /tmp/ssosil_two_hosts_XXXXXX)}"
keep_work="${1:+yes}"
mkdir -p "$work"

cleanup() {
  for ns in "$A" "$B"; do
    pids=$(ip netns pids "$ns" 2>/dev/null || true)
    [ -n "$pids" ] && kill -9 $pids 2>/dev/null || true
    wait 2>/dev/null || true
    ip netns del "$ns" 2>/dev/null || true
  done
  [ -z "$keep_work" ] && [ "${failed:-0}" = 0 ] && rm -rf "$work"
  return 0
}
trap cleanup EXIT

ip netns add "$B"
ip link add "$IF_A" type veth peer name "$IF_B"
ip link set "$IF_A" netns "$A"
ip link set "$IF_B" netns "$B"
ip -n "$A" addr add "$IP_A/24" dev "$IF_A"
ip -n "$B" addr add "$IP_B/24" dev "$IF_B"
for ns in "$A" "$B"; do ip -n "$ns" link set lo up; done
ip -n "$A" link set "$IF_A" up
ip -n "$B" link set "$IF_B" up

failed=0
fail() {
  echo "two_hosts.sh: FAILED: $*"
  failed=1
  echo "two_hosts.sh: logs in $work"
  exit 1
}

# on HOST IP IFACE LOG cmd...: runs cmd in HOST's namespace with its ROS and Gloo addresses.
on() {
  local ns="$1" ip="$2" iface="$3" log="$4"
  shift 4
  ip netns exec "$ns" env ROS_MASTER_URI="http://$IP_A:$ROS_PORT" ROS_IP="$ip" \
    ROS_HOME="$work/ros_$ns" GLOO_SOCKET_IFNAME="$iface" "$@" >"$log" 2>&1
}

echo "two_hosts.sh: host A $IP_A ($A), host B $IP_B ($B), work $work"

# --- 1. Parallel collection across the hosts ----------------------------------------------
collect_args=(env:=pinpad tasks:=0,1 episodes_per_task:=8 seed:=0 compression:=lz4 ns:=sim)
on "$A" "$IP_A" "$IF_A" "$work/roscore.log" timeout 600 roscore -p "$ROS_PORT" 2>/dev/null &
disown $!  # ended by cleanup
for _ in $(seq 100); do
  on "$A" "$IP_A" "$IF_A" /dev/null timeout 5 rosparam get /run_id && break
  sleep 0.2
done
on "$A" "$IP_A" "$IF_A" /dev/null timeout 5 rosparam get /run_id || fail "no master in A"
on "$B" "$IP_B" "$IF_B" /dev/null timeout 5 rosparam get /run_id || fail "B does not reach A's master"
start=$(date +%s%N)
on "$A" "$IP_A" "$IF_A" "$work/collect_a.log" timeout 180 roslaunch ssosil collect_worker.launch \
  worker:=0 workers:=2 last:=true "${collect_args[@]}" out:="$work/demos_two_hosts" &
pid_a=$!
on "$B" "$IP_B" "$IF_B" "$work/collect_b.log" timeout 180 roslaunch ssosil collect_worker.launch \
  worker:=1 workers:=2 last:=true "${collect_args[@]}" out:="$work/demos_two_hosts" &
pid_b=$!
wait $pid_a || fail "collection in A (collect_a.log)"
wait $pid_b || fail "collection in B (collect_b.log)"
collect_s=$((($(date +%s%N) - start) / 1000000000))
# The reference: one worker, one host (A, its own master on another port).
ip netns exec "$A" env ROS_IP="$IP_A" ROS_HOME="$work/ros_ref" timeout 180 roslaunch -p 11411 \
  ssosil collect.launch "${collect_args[@]}" out:="$work/demos_one_host" >"$work/collect_ref.log" 2>&1 \
  || fail "reference collection (collect_ref.log)"
(cd "$work/demos_one_host" && sha256sum ./*.bag) >"$work/one_host.sha"
(cd "$work/demos_two_hosts" && sha256sum ./*.bag) >"$work/two_hosts.sha"
cmp -s "$work/one_host.sha" "$work/two_hosts.sha" || fail "the two hosts' bags differ from one host's"
diff <(tail -n +2 "$work/demos_one_host/index.csv" | sort) \
  <(tail -n +2 "$work/demos_two_hosts/index.csv" | sort) >/dev/null || fail "index.csv differs"
grep -q "worker 1/2: .* episodes recorded" "$work/collect_b.log" || fail "worker 1 recorded nothing in B"
bags=$(wc -l <"$work/two_hosts.sha")
echo "two_hosts.sh: collection: $bags bags from two hosts in $collect_s s, byte-identical to one host's"

# --- 2. Data-parallel training across the hosts -------------------------------------------
rosrun ssosil_learning make_split --dataset "$work/demos_two_hosts" --fraction 1 --validation 0 \
  --held-out "$(seq -s, 2 29)" --out "$work/labels.yaml" >"$work/split.log" 2>&1 || fail "make_split (split.log)"
# train RUN_DIR STEPS RANK: one worker's command (the same on both hosts but for --rank).
train() {
  local run="$1" steps="$2" rank="$3"
  local ns="$A" ip="$IP_A" iface="$IF_A"
  [ "$rank" = 1 ] && ns="$B" ip="$IP_B" iface="$IF_B"
  on "$ns" "$ip" "$iface" "$work/$(basename "$run")_rank$rank.log" timeout 300 \
    rosrun ssosil_learning train --config src/ssosil/test/tiny_pinpad.yaml \
    --dataset "$work/demos_two_hosts" --labels "$work/labels.yaml" --run-dir "$run" \
    --steps "$steps" --set checkpoint_every=20 --set resume=true --workers 2 --rank "$rank" \
    --store "$IP_A:$STORE_PORT" --store-timeout "$STORE_TIMEOUT"
}
start=$(date +%s%N)
train "$work/run_dp" 60 0 &
pid_a=$!
train "$work/run_dp" 60 1 &
pid_b=$!
wait $pid_a || fail "training rank 0 in A (run_dp_rank0.log)"
wait $pid_b || fail "training rank 1 in B (run_dp_rank1.log)"
train_s=$((($(date +%s%N) - start) / 1000000000))
[ -d "$work/run_dp/ckpt_000060" ] || fail "no final checkpoint in run_dp"
echo "two_hosts.sh: training: 60 steps on two hosts in $train_s s"

# --- 3. Host B cut off mid-run, then the relaunch resumes ---------------------------------
run="$work/run_cut"
steps=100000  # far more than can finish before the cut
train "$run" $steps 0 &
pid_a=$!
train "$run" $steps 1 &
pid_b=$!
for _ in $(seq 600); do [ -e "$run/latest" ] && break; sleep 0.1; done
[ -e "$run/latest" ] || fail "no checkpoint before the cut"
ip -n "$B" link set "$IF_B" down
cut=$(date +%s%N)
rc_a=0 rc_b=0
wait $pid_a || rc_a=$?
wait $pid_b || rc_b=$?
stop_s=$((($(date +%s%N) - cut) / 1000000000))
[ $rc_a != 0 ] && [ $rc_b != 0 ] || fail "a worker finished despite the cut ($rc_a, $rc_b)"
[ $rc_a != 124 ] && [ $rc_b != 124 ] || fail "a worker hung after the cut"
grep -q "relaunch all workers to resume" "$work/run_cut_rank0.log" \
  || fail "rank 0 stopped without the relaunch message (run_cut_rank0.log)"
grep -q "relaunch all workers to resume" "$work/run_cut_rank1.log" \
  || fail "rank 1 stopped without the relaunch message (run_cut_rank1.log)"
saved=$(basename "$(readlink -f "$run/latest")")
echo "two_hosts.sh: cut: both workers stopped $stop_s s after B went down (store timeout" \
  "$STORE_TIMEOUT s), $saved intact"
ip -n "$B" link set "$IF_B" up
resume_steps=$((10#${saved#ckpt_} + 20))
for r in 0 1; do mv "$work/run_cut_rank$r.log" "$work/run_cut_rank$r.first.log"; done
train "$run" $resume_steps 0 &
pid_a=$!
train "$run" $resume_steps 1 &
pid_b=$!
wait $pid_a || fail "the relaunch of rank 0 (run_cut_rank0.log)"
wait $pid_b || fail "the relaunch of rank 1 (run_cut_rank1.log)"
grep -q "resumed from .*$saved at step $((10#${saved#ckpt_}))" "$work/run_cut_rank0.log" \
  || fail "the relaunch did not resume from $saved (run_cut_rank0.log)"
printf -v final "ckpt_%06d" $resume_steps
[ -d "$run/$final" ] || fail "no $final after the relaunch"
echo "two_hosts.sh: relaunch: resumed from $saved and reached $final"
echo "two_hosts.sh: OK"
