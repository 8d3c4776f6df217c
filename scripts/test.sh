#!/usr/bin/env bash
# Installs the Debian packages ssosil needs, builds the workspace and runs every gtest and
# rostest. Exits non-zero when anything fails; the verdict comes from catkin_test_results.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
export PATH="/usr/bin:$PATH"
scripts/build.sh
scripts/build.sh tests
rm -rf build/test_results
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
# One test at a time: rostests time their nodes and the machine has two cores.
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  run_tests -j1 || true
catkin_test_results build/test_results
