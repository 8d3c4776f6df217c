#!/usr/bin/env bash
# Installs the Debian packages ssosil needs, builds the workspace and runs every gtest,
# rostest and the experiment runner's Python tests (scripts/tests). Exits non-zero when
# anything fails; the verdict comes from catkin_test_results.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
export PATH="/usr/bin:$PATH"
# Package manifests and CMakeLists: errors and warnings fail the run (notices do not).
catkin_lint -W1 --strict src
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
# The install space and a second workspace built against it (not a catkin test: it needs
# the whole workspace installed).
install_rc=0
scripts/check_install.sh || install_rc=$?
catkin_test_results build/test_results
exit "$install_rc"
