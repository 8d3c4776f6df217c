#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# (build_fuzz/, devel_fuzz/; the normal workspace is not touched) and runs each, one after
# another, from its seeds: test/fuzz/inputs/<target>/ of its package, plus the sample bags
# (bag_reader) and the shipped configs and robot files (experiment_config, robot_config).
# An input that crashes, leaks, hangs or breaks a target's promise is copied into the
# target's inputs folder, where the unit tests (test_fuzz_inputs) replay it in every build
# until it is fixed. Prints one line per target and exits non-zero on any find.
#
#   scripts/fuzz.sh [--runs N] [--seconds S] [--seed K] [target ...]
#     --runs N      executions per target (default 10000000)
#     --seconds S   at most S seconds per target (default 3600)
#     --seed K      libFuzzer's random seed (default: a new one per run)
#     targets       bag_reader labels_file experiment_config robot_config action_message
#                   (default: all)
#   scripts/fuzz.sh --smoke   # what scripts/test.sh runs: 10000 executions or 30 s each,
#                             # seed 1 (which inputs it reaches still varies a little
#                             # with the machine's speed; a find is a real find)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"

runs=10000000
seconds=3600
seed=0
smoke=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --smoke) runs=10000; seconds=30; seed=1; smoke=1; shift ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done

declare -A package=(
  [bag_reader]=ssosil_learning [labels_file]=ssosil_learning
  [experiment_config]=ssosil_learning [robot_config]=ssosil_learning
  [action_message]=ssosil_sim)
declare -A extra_seeds=(
  [bag_reader]="bags/pointmass bags/pinpad"
  [experiment_config]="src/ssosil_learning/config"
  [robot_config]="src/ssosil_learning/config")
# rosbag allocates what a record's length field claims (up to 4 GiB) before reading it; the
# read then fails with a clear error and the untouched allocation costs no memory, so the
# bag reader is held to the resident-memory limit alone.
declare -A options=([bag_reader]="-malloc_limit_mb=4608")
all=(bag_reader labels_file experiment_config robot_config action_message)
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
make_targets=()
for t in "${targets[@]}"; do
  [ -n "${package[$t]:-}" ] || { echo "fuzz.sh: unknown target $t (known: ${all[*]})" >&2; exit 2; }
  make_targets+=("${package[$t]}_fuzz_$t")
done

# clang instruments only what it compiles: the workspace's code under test, not rosbag,
# yaml-cpp or MuJoCo (Debian's builds).
mkdir -p build_fuzz
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
catkin_make --build build_fuzz -DCATKIN_DEVEL_PREFIX="$PWD/devel_fuzz" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCATKIN_ENABLE_TESTING=ON -DSSOSIL_FUZZ=ON "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" \
  -j2 "${make_targets[@]}" > build_fuzz/build.log 2>&1 ||
  { tail -n 40 build_fuzz/build.log; echo "fuzz.sh: build failed (build_fuzz/build.log)" >&2; exit 1; }

# Leaks are reported per input (libFuzzer's -detect_leaks); Debian's libraries leak a little
# at exit, which says nothing about an input.
export ASAN_OPTIONS="detect_leaks=1:leak_check_at_exit=0:allocator_may_return_null=0"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# A smoke run starts from the seeds alone, in its own folder: the same start each time, and
# it leaves a long run's corpus and log alone (the two may run at once).
out=build_fuzz
if [ "$smoke" -eq 1 ]; then
  out=build_fuzz/smoke
  rm -rf "$out"
fi
status=0
printf '%-18s %12s %8s %9s %7s %s\n' target executions seconds "exec/s" corpus result
for t in "${targets[@]}"; do
  inputs="src/${package[$t]}/test/fuzz/inputs/$t"
  corpus="$out/corpus/$t"
  artifacts="$out/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  seeds=("$inputs")
  for d in ${extra_seeds[$t]:-}; do seeds+=("$d"); done
  log="$out/$t.log"
  start=$(date +%s)
  rc=0
  "devel_fuzz/lib/${package[$t]}/fuzz_$t" -runs="$runs" -max_total_time="$seconds" -seed="$seed" -timeout=20 \
    -rss_limit_mb=2048 ${options[$t]:-} -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$corpus" "${seeds[@]}" > "$log" 2>&1 || rc=$?
  elapsed=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  found=()
  for f in "$artifacts"/*; do [ -f "$f" ] && found+=("$f"); done
  result="ok"
  if [ "$rc" -ne 0 ] || [ ${#found[@]} -gt 0 ]; then
    status=1
    result="FOUND (exit $rc; $log)"
    for f in "${found[@]}"; do
      cp "$f" "$inputs/"
      result+=" $inputs/$(basename "$f")"
      rm -f "$f"
    done
  fi
  printf '%-18s %12s %8s %9s %7s %s\n' "$t" "${execs:-?}" "$elapsed" \
    "$(( ${execs:-0} / (elapsed > 0 ? elapsed : 1) ))" "$(find "$corpus" -type f | wc -l)" "$result"
done
exit "$status"
