#!/usr/bin/env bash
# Installs the Debian packages ssosil needs, builds the workspace and runs every gtest,
# rostest and the Python tests (the experiment runner's, scripts/tests; the collection
# faults, src/ssosil/test/faults), then the install-space check, a short run of every fuzz
# target, the two-host test (scripts/two_hosts.sh; it says so where `ip netns` does not
# work) and every benchmark of bench/ at a few steps (scripts/bench_smoke.sh: they run, their
# figures are not checked). Exits non-zero when anything fails; the
# tests' verdict comes from catkin_test_results.
#
#   scripts/test.sh                            # the tests, as CI runs them
#   scripts/test.sh --sanitize address,undefined
#       the whole workspace built with these sanitizers (gcc's -fsanitize=...; `thread` alone)
#       in build_sanitize/ and devel_sanitize/, and every test run on that build; any
#       sanitizer report fails the run and is printed (reports: build_sanitize/sanitizer/)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=""
case "${1:-}" in
  --sanitize) sanitize="${2:?--sanitize needs a list, e.g. address,undefined}" ;;
  "") ;;
  *) echo "test.sh: unknown argument $1 (see the comment at the top)" >&2; exit 2 ;;
esac
# How long each phase took, printed at the end (where the run's time goes).
phase_times=""
phase_start=$SECONDS
phase_done() {
  phase_times+="$(printf '%5d s  %s' $((SECONDS - phase_start)) "$1")"$'\n'
  phase_start=$SECONDS
}
scripts/install_deps.sh
export PATH="/usr/bin:$PATH"
# Package manifests and CMakeLists: errors and warnings fail the run (notices do not).
catkin_lint -W1 --strict src
if [ -n "$sanitize" ]; then
  exec scripts/sanitize.sh "$sanitize"
fi
phase_done "packages, catkin_lint"
scripts/build.sh
phase_done "build"
scripts/build.sh tests
phase_done "build tests"
rm -rf build/test_results
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
# One test at a time: rostests time their nodes and the machine has two cores.
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  run_tests -j1 || true
phase_done "run_tests"
# The install space and a second workspace built against it (not a catkin test: it needs
# the whole workspace installed).
install_rc=0
scripts/check_install.sh || install_rc=$?
phase_done "install check"
# Every fuzz target for a few seconds from its seeds (scripts/fuzz.sh --smoke; seed 1).
fuzz_rc=0
scripts/fuzz.sh --smoke || fuzz_rc=$?
phase_done "fuzz smoke"
# Collection and data-parallel training across two network namespaces, one cut off.
hosts_rc=0
scripts/two_hosts.sh || hosts_rc=$?
phase_done "two hosts"
bench_rc=0
scripts/bench_smoke.sh || bench_rc=$?
phase_done "bench smoke"
printf '[test.sh] time per phase:\n%s' "$phase_times"
catkin_test_results build/test_results
[ "$install_rc" -eq 0 ] || exit "$install_rc"
[ "$hosts_rc" -eq 0 ] || exit "$hosts_rc"
[ "$bench_rc" -eq 0 ] || exit "$bench_rc"
exit "$fuzz_rc"
