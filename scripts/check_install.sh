#!/usr/bin/env bash
# Checks the install space: `catkin_make install`, then, with only install/setup.bash
# sourced (no devel space, no source tree on any path): a pinpad collection through
# `roslaunch ssosil collect.launch`, and a package of a second workspace
# (scripts/overlay_check) that builds against ssosil_learning and ssosil_sim and reads that
# collection. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
scripts/build.sh install >"$root/build/check_install.log" 2>&1 ||
  { tail -40 "$root/build/check_install.log"; exit 1; }
work=$(mktemp -d /tmp/ssosil_check_install_XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/overlay/src"
cp -r scripts/overlay_check "$work/overlay/src/"
# A clean environment: only what install/setup.bash sets up.
env -i HOME="$HOME" PATH=/usr/bin:/bin ROOT="$root" WORK="$work" bash -euo pipefail -c '
  set +u; source "$ROOT/install/setup.bash"; set -u
  export ROS_MASTER_URI=http://localhost:11397 ROS_LOG_DIR="$WORK/log"
  echo "[check_install] roslaunch from the install space: $(rospack find ssosil)"
  timeout -k 5 120 roslaunch -p 11397 ssosil collect.launch env:=pinpad tasks:=3,8 \
    episodes_per_task:=1 out:="$WORK/demos" >"$WORK/collect.log" 2>&1 ||
    { tail -30 "$WORK/collect.log"; exit 1; }
  cd "$WORK/overlay"
  catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 >"$WORK/overlay.log" 2>&1 ||
    { tail -30 "$WORK/overlay.log"; exit 1; }
  ./devel/lib/ssosil_overlay_check/overlay_check "$WORK/demos"
'
echo "[check_install] ok"
