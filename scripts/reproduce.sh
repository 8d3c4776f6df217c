#!/usr/bin/env bash
# Runs the experiment protocol (scripts/reproduce.py, README "Reproducing the results") in the built workspace.
#   scripts/reproduce.sh [--subset cpu] [--scale cpu] [...]    (see --help)
set -eo pipefail
cd "$(dirname "$0")/.."
# Debian's Python has catkin_pkg, rospy and PyYAML; a Python earlier on PATH may not.
export PATH="/usr/bin:$PATH"
if [ ! -f devel/setup.bash ]; then
  echo "reproduce: devel/setup.bash not found: build the workspace first (scripts/build.sh)" >&2
  exit 2
fi
# setup.bash reads the positional arguments (--extend, ...): hand it none.
args=("$@")
set --
# shellcheck disable=SC1091
source devel/setup.bash
exec /usr/bin/python3 scripts/reproduce.py "${args[@]}"
