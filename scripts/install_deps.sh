#!/usr/bin/env bash
# Installs every Debian package ssosil needs. Idempotent: packages already present are
# skipped, and the package index is refreshed at most once per run.
set -euo pipefail

PACKAGES=(
  # build tools
  build-essential cmake clang-format git catkin-lint
  # ROS 1 from Debian
  catkin ros-message-generation ros-message-runtime ros-core-dev
  libroscpp-dev librosbag-dev libroslz4-dev libtf2-ros-dev libtf2-msgs-dev
  libcv-bridge-dev libimage-transport-dev libmessage-filters-dev libsensor-msgs-dev libstd-msgs-dev
  libstd-srvs-dev python3-std-srvs libgeometry-msgs-dev libros-rosgraph-msgs-dev python3-rosgraph-msgs python3-std-msgs
  python3-rostest python3-rosbag python3-rosservice python3-roslaunch python3-rostopic
  python3-sensor-msgs python3-catkin-pkg rosbash rosout
  # the robot stand-in's driver (src/ssosil/scripts/robot_standin.py)
  python3-rospy python3-rosgraph python3-geometry-msgs
  libgtest-dev googletest
  # teleoperation and viewing: rviz markers, rviz itself, the camera viewer
  libvisualization-msgs-dev python3-visualization-msgs rviz ros-image-view
  # simulation and headless rendering
  libmujoco-dev libqhull-dev libegl-dev libgl-dev libopengl-dev libosmesa6-dev
  libegl-mesa0 libgl1-mesa-dri
  # learning
  libtorch-dev libopenblas0-openmp libfaiss-dev libopencv-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev
  # data-parallel training: the headers of the Gloo backend libtorch carries
  libgloo-dev
  # content digests of demo bags; unpacking their chunks to check their layout
  libxxhash-dev liblz4-dev libbz2-dev
  # plots, t-SNE and the PyTorch baseline of the training benchmark
  python3-matplotlib python3-sklearn python3-torch python3-yaml python3-numpy
  # tests of the experiment runner (scripts/tests, run by catkin's run_tests)
  python3-pytest
  # CPU load for the collection stress test (scripts/stress_collect.sh)
  stress-ng
  # libFuzzer and the sanitizers' runtime for clang (scripts/fuzz.sh)
  clang libclang-rt-14-dev
  # network namespaces and veth pairs for the two-host test (scripts/two_hosts.sh)
  iproute2
  # the browser test of the run report pages (scripts/tests/test_report_page.py)
  chromium chromium-driver python3-selenium
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[install_deps] all ${#PACKAGES[@]} Debian packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "[install_deps] installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
