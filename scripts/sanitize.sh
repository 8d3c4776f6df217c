#!/usr/bin/env bash
# The whole workspace built with gcc's sanitizers and every test run on that build
# (`scripts/test.sh --sanitize LIST` runs this after installing the packages):
#   scripts/sanitize.sh address,undefined     # AddressSanitizer, LeakSanitizer, UBSan
#   scripts/sanitize.sh thread                # ThreadSanitizer (alone: it excludes address)
# Build and devel spaces of their own (build_sanitize/, devel_sanitize/), so the normal
# workspace is untouched. Every report of every process (the tests and the nodes rostest
# starts) is written to build_sanitize/sanitizer/; any report fails the run and is printed.
# Reports that are not about this workspace's code (Debian's libraries, which are not
# instrumented) are suppressed by scripts/sanitizers/*.supp, each entry with its reason.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
list="${1:?usage: scripts/sanitize.sh address,undefined | thread}"
root=$PWD
build=build_sanitize
devel="$root/devel_sanitize"
reports="$root/$build/sanitizer"

flags="-fsanitize=$list -fno-omit-frame-pointer -g1"
case ",$list," in *,undefined,*) flags+=" -fno-sanitize-recover=undefined" ;; esac
echo "[sanitize] building the workspace with -fsanitize=$list in $build/"
mkdir -p "$build"
keep="$root/$build/keep_modules.o"
gcc -c -fPIC -o "$keep" scripts/sanitizers/keep_modules.c
catkin_args=(--build "$build" -DCATKIN_DEVEL_PREFIX="$devel"
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$list $keep -Wl,--export-dynamic-symbol=dlclose" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=$list")
catkin_make "${catkin_args[@]}" -j2 > "$build/build.log" 2>&1 ||
  { tail -n 40 "$build/build.log"; echo "[sanitize] build failed ($build/build.log)" >&2; exit 1; }
catkin_make "${catkin_args[@]}" -j2 tests >> "$build/build.log" 2>&1 ||
  { tail -n 40 "$build/build.log"; echo "[sanitize] test build failed ($build/build.log)" >&2; exit 1; }

rm -rf "$reports" "$build/test_results"
mkdir -p "$reports"
supp="$root/scripts/sanitizers"
export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$supp/tsan.supp:second_deadlock_stack=1"
set +u
# shellcheck disable=SC1091
source "$devel/setup.bash"
set -u
echo "[sanitize] running every test on the sanitized build"
catkin_make "${catkin_args[@]}" run_tests -j1 > "$build/tests.log" 2>&1 || true

tests_rc=0
catkin_test_results "$build/test_results" || tests_rc=$?
found=("$reports"/*)
if [ -e "${found[0]}" ]; then
  echo "[sanitize] ${#found[@]} sanitizer report(s) in $reports:"
  for f in "${found[@]}"; do
    echo "== $f"
    head -n 40 "$f"
  done
  exit 1
fi
echo "[sanitize] no sanitizer report (-fsanitize=$list)"
exit "$tests_rc"
