#!/usr/bin/env bash
# Builds the catkin workspace (Release, -j2). Extra arguments go to catkin_make.
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian's Python has catkin_pkg, rospy and ament_package; a Python earlier on PATH may not.
export PATH="/usr/bin:$PATH"
set +u
# shellcheck disable=SC1091
[ -f devel/setup.bash ] && source devel/setup.bash
set -u
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_BUILD_TYPE=Release -j2 "$@"
