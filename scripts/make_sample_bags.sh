#!/usr/bin/env bash
# Regenerates bags/: one small demo bag per pointmass task and a few pinpad tasks
# (seeded, so the bags are the same on every run), a few MB in all.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
rm -rf bags/pointmass bags/pinpad
roslaunch ssosil collect.launch env:=pointmass episodes_per_task:=1 seed:=900000 \
  out:="$PWD/bags/pointmass" >/dev/null
roslaunch ssosil collect.launch env:=pinpad episodes_per_task:=1 tasks:=0,7,14,21,29 \
  seed:=900000 out:="$PWD/bags/pinpad" >/dev/null
du -sh bags/pointmass bags/pinpad
