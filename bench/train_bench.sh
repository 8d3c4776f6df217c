#!/usr/bin/env bash
# Training throughput, C++ trainer vs PyTorch: the same model, batch shapes, losses and Adam +
# clipping, timed by bench_train (Trainer::step() on a synthetic in-memory dataset) and by
# bench/train_bench.py (the model mirrored in Debian's python3-torch, same libtorch 1.13),
# run one after the other per config with the same threads, warm-up and step count. The
# parameter lists are compared name by name (the "same model" check) and the FLOPs per step
# of both are counted independently (C++: from the config's layer shapes; Python: forward
# hooks on the actual calls). Then a table: samples/s of both, the ratio C++/PyTorch (goal
# >= 1.2), GFLOP/s of both and their share of the machine's estimated peak.
# The C++ trainer keeps freed heap memory (keepFreedHeapMemory: no page faults for the
# tensor buffers of every step); train_bench.py does the same by default, so the ratio
# compares equal allocators. A third run, "py-dflt", is PyTorch with glibc's default
# settings, as a plain PyTorch script runs; its ratio is printed beside.
# Where the CPU has avx512_bf16 or amx_bf16, both sides also run with precision: bf16 (CPU
# autocast) and a second table gives bf16/fp32 per side (goal for the C++ trainer >= 1.6x).
# Usage: bench/train_bench.sh [pointmass|pinpad|all] [steps] [warmup]
#   env: THREADS (default 2), REPEATS (default 1; alternating order, best run of each kept),
#        BATCH (optim.batch_size override for both), DEVEL (default devel)
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
steps=${2:-100}
warmup=${3:-10}
threads=${THREADS:-2}
repeats=${REPEATS:-1}
batch_args=()
[ -n "${BATCH:-}" ] && batch_args=(--batch "$BATCH")
export PATH="/usr/bin:$PATH"
devel=${DEVEL:-devel}
bin="$devel/lib/ssosil_learning/bench_train"
py=bench/train_bench.py
[ -x "$bin" ] || { echo "build first: $bin missing (make -C build ssosil_learning_bench_train)"; exit 1; }
case "$which" in
  pointmass|pinpad) configs=("$which") ;;
  all) configs=(pointmass pinpad) ;;
  *) echo "usage: $0 [pointmass|pinpad|all] [steps] [warmup]"; exit 2 ;;
esac

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# ---- the machine's peak FP32 GFLOP/s: cores x GHz x FLOPs/cycle
lscpu_field() { lscpu | awk -F: -v k="$1" '$1 == k { gsub(/^[ \t]+/, "", $2); print $2; exit }'; }
flags=$(lscpu_field Flags)
has_flag() { [[ " $flags " == *" $1 "* ]]; }
cores_per_socket=$(lscpu_field "Core(s) per socket")
sockets=$(lscpu_field "Socket(s)")
cores=$(( ${cores_per_socket:-$(nproc)} * ${sockets:-1} ))
vendor=$(lscpu_field "Vendor ID")
family=$(lscpu_field "CPU family")
model_name=$(lscpu_field "Model name")
mhz=$(lscpu_field "CPU max MHz")
mhz_src="lscpu 'CPU max MHz'"
if [ -z "$mhz" ]; then
  mhz=$(awk -F: '/^cpu MHz/ { gsub(/ /, "", $2); print $2; exit }' /proc/cpuinfo)
  mhz_src="/proc/cpuinfo 'cpu MHz' (no max frequency exposed; a boost clock would be higher)"
fi
if [ -z "$mhz" ]; then
  mhz=$(awk "BEGIN { print $(lscpu_field BogoMIPS) / 2 }")
  mhz_src="BogoMIPS / 2"
fi
if has_flag avx512f; then
  lanes=16; units=2; isa="AVX-512 (avx512f)"
  if [ "$vendor" = AuthenticAMD ] && [ "$family" = 25 ]; then
    units=1; isa="AVX-512 (avx512f), Zen 4: 512-bit ops double-pumped on 256-bit units"
  fi
elif has_flag avx2 && has_flag fma; then
  lanes=8; units=2; isa="AVX2 + FMA"
elif has_flag avx; then
  lanes=8; units=1; isa="AVX (no FMA: separate add and mul ports)"
else
  lanes=4; units=1; isa="SSE"
fi
flops_cycle=$(( units * lanes * 2 ))  # FMA = 2 FLOPs per lane per unit
peak=$(awk "BEGIN { printf \"%.1f\", $cores * $mhz / 1000 * $flops_cycle }")
avx2_peak=$(awk "BEGIN { printf \"%.1f\", $cores * $mhz / 1000 * 32 }")
torch_isa=$(/usr/bin/python3 -c "import torch; print(torch.__config__.show())" 2>/dev/null |
  awk -F: '/CPU capability usage/ { gsub(/ /, "", $2); print $2 }')

load_before=$(cut -d' ' -f1 /proc/loadavg)
echo "machine: $model_name, $cores cores, $(nproc) CPUs; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "peak FP32: $cores cores x $(awk "BEGIN { printf \"%.3f\", $mhz / 1000 }") GHz [$mhz_src]" \
  "x $flops_cycle FLOPs/cycle [$isa: $units FMA unit(s) x $lanes fp32 lanes x 2, assumed]" \
  "= $peak GFLOP/s"
echo "  (torch's ATen kernels dispatch at ${torch_isa:-?}; at AVX2 width the same cores peak at" \
  "$avx2_peak GFLOP/s; oneDNN convolutions pick their ISA at run time)"
echo "run: $steps timed steps after $warmup warm-up, $threads threads, best of $repeats"
echo

get() { awk -F= -v k="$2" '$1 == k { print $2; exit }' "$1"; }

run_cxx() {  # config out [extra args]
  "$bin" --config "src/ssosil_learning/config/$1.yaml" --steps "$steps" \
    --warmup "$warmup" --threads "$threads" "${batch_args[@]}" --dump-params "$tmp/$1.params" \
    "${@:3}" >"$2" 2>"$2.log" || { cat "$2.log"; exit 1; }
}
run_py() {  # config out [extra args] (after run_cxx: uses its shapes and parameter list)
  local c="$tmp/$1.cxx.1"
  /usr/bin/python3 "$py" --config "src/ssosil_learning/config/$1.yaml" --steps "$steps" \
    --warmup "$warmup" --threads "$threads" "${batch_args[@]}" --demo-frames "$(get "$c" demo_frames)" \
    --press "$(get "$c" press)" --demos-per-task "$(get "$c" demos_per_task)" \
    --cxx-params "$tmp/$1.params" "${@:3}" >"$2" 2>"$2.log" || { cat "$2.log"; exit 1; }
}
best() {  # config impl -> file of the run with the most samples/s
  local best_file="" best_sps=-1 f sps
  for f in "$tmp/$1.$2".*; do
    [[ "$f" == *.log ]] && continue
    sps=$(get "$f" samples_per_s)
    if awk "BEGIN { exit !($sps > $best_sps) }"; then best_sps=$sps; best_file=$f; fi
  done
  echo "$best_file"
}

# bf16 (precision: bf16, both sides under torch's CPU autocast) beside fp32, where the CPU
# has the instructions.
impls=(cxx py pydflt)
bf16=0
if has_flag avx512_bf16 || has_flag amx_bf16; then bf16=1; impls+=(cxxbf16 pybf16); fi
for c in "${configs[@]}"; do
  for r in $(seq 1 "$repeats"); do
    if (( r % 2 == 1 )); then
      run_cxx "$c" "$tmp/$c.cxx.$r"; run_py "$c" "$tmp/$c.py.$r"
      run_py "$c" "$tmp/$c.pydflt.$r" --default-heap
      if (( bf16 )); then
        run_cxx "$c" "$tmp/$c.cxxbf16.$r" --set precision=bf16
        run_py "$c" "$tmp/$c.pybf16.$r" --set precision=bf16
      fi
    else
      if (( bf16 )); then
        run_py "$c" "$tmp/$c.pybf16.$r" --set precision=bf16
        run_cxx "$c" "$tmp/$c.cxxbf16.$r" --set precision=bf16
      fi
      run_py "$c" "$tmp/$c.pydflt.$r" --default-heap
      run_py "$c" "$tmp/$c.py.$r"; run_cxx "$c" "$tmp/$c.cxx.$r"
    fi
    for impl in "${impls[@]}"; do
      f="$tmp/$c.$impl.$r"
      printf '%-9s %-7s run %d: %7.1f samples/s %6.2f it/s  step median %7.1f ms, min %7.1f ms  %6.2f GFLOP/s  (load %s)\n' \
        "$c" "$impl" "$r" "$(get "$f" samples_per_s)" "$(get "$f" it_per_s)" \
        "$(get "$f" median_step_ms)" "$(get "$f" min_step_ms)" "$(get "$f" gflops)" \
        "$(cut -d' ' -f1 /proc/loadavg)"
    done
  done
  cx=$(best "$c" cxx); pf=$(best "$c" py)
  echo "$c: batch $(get "$cx" batch), ${threads} threads, images $(get "$cx" image_size)px" \
    "x $(get "$cx" frame_stack) frames, demo encoder $(get "$cx" demo_encoder)" \
    "(tokens/demo $(get "$cx" demo_tokens)), CNN images/step: embed $(get "$cx" embed_images)" \
    "+ policy $(get "$cx" policy_images), conv-FiLM $(get "$cx" conv_film)"
  echo "$c: params C++ $(get "$cx" params), PyTorch $(get "$pf" params);" \
    "names and shapes identical: $( [ "$(get "$pf" params_match_cxx)" = 1 ] && echo yes || echo NO)"
  echo "$c: GFLOP per step (fwd+bwd = 3 x fwd) C++ $(awk "BEGIN { printf \"%.3f\", $(get "$cx" flops_step) / 1e9 }")," \
    "PyTorch $(awk "BEGIN { printf \"%.3f\", $(get "$pf" flops_step) / 1e9 }")" \
    "(conv $(awk "BEGIN { printf \"%.0f%%\", 100 * $(get "$cx" macs_fwd_conv) / ($(get "$cx" flops_fwd) / 2) }") of it)"
  for k in batch demo_tokens embed_images policy_images params flops_step; do
    a=$(get "$cx" "$k"); b=$(get "$pf" "$k")
    if ! awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d
                                          exit !(a == b || (a + 0 > 0 && d / a < 1e-6)) }'; then
      echo "$c: WARNING: $k differs: C++ $a, PyTorch $b"
    fi
  done
  echo
done

echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
load_after=$(cut -d' ' -f1 /proc/loadavg)
if awk -v a="$load_before" -v b="$load_after" -v n="$cores" 'BEGIN { exit !(a > n - 0.5 || b > n - 0.5) }'; then
  echo "WARNING: the machine was busy (load average $load_before before, $load_after after, on" \
    "$cores cores; this run itself adds up to $threads):" \
    "samples/s and their ratio mostly measure the other load; the 'min' column (fastest step" \
    "of each) is the closer estimate of the uncontended ratio"
fi
echo
# C++/Py: samples/s ratio (the goal is >= 1.2); "median" and "min": the same ratio from the
# median and the fastest single step, less sensitive to other load on a shared machine.
printf '%-10s %10s %10s %7s %7s %7s %9s %9s %9s %7s %7s %11s %8s\n' config "C++ smp/s" "Py smp/s" \
  "C++/Py" median min "C++ GF/s" "Py GF/s" "peak GF/s" "C++ %pk" "Py %pk" "Py-dflt s/s" "C++/dflt"
for c in "${configs[@]}"; do
  cx=$(best "$c" cxx); pf=$(best "$c" py); pd=$(best "$c" pydflt)
  awk -v c="$c" -v a="$(get "$cx" samples_per_s)" -v b="$(get "$pf" samples_per_s)" \
      -v d="$(get "$pd" samples_per_s)" \
      -v ma="$(get "$cx" median_step_ms)" -v mb="$(get "$pf" median_step_ms)" \
      -v na="$(get "$cx" min_step_ms)" -v nb="$(get "$pf" min_step_ms)" \
      -v ga="$(get "$cx" gflops)" -v gb="$(get "$pf" gflops)" -v p="$peak" 'BEGIN {
    r = a / b
    printf "%-10s %10.1f %10.1f %6.2fx %6.2fx %6.2fx %9.2f %9.2f %9.1f %6.1f%% %6.1f%% %11.1f %7.2fx  %s\n", c, a, b,
           r, mb / ma, nb / na, ga, gb, p, 100 * ga / p, 100 * gb / p, d, a / d,
           (r >= 1.2 ? "goal met (>= 1.2x)" : "goal not met (< 1.2x) against equal allocators")
  }'
done

echo
if (( ! bf16 )); then
  echo "bf16: not measured (no avx512_bf16 or amx_bf16 among this CPU's flags)"
  exit 0
fi
# bf16/fp32: samples/s of precision: bf16 over fp32, same implementation (the goal is >= 1.6x
# for the C++ trainer); both sides' losses after the same steps beside it.
printf '%-10s %12s %12s %9s %7s %7s %12s %12s %9s\n' config "C++ fp32 s/s" "C++ bf16 s/s" \
  "bf16/fp32" median min "Py fp32 s/s" "Py bf16 s/s" "bf16/fp32"
for c in "${configs[@]}"; do
  cx=$(best "$c" cxx); cb=$(best "$c" cxxbf16); pf=$(best "$c" py); pb=$(best "$c" pybf16)
  awk -v c="$c" -v a="$(get "$cx" samples_per_s)" -v b="$(get "$cb" samples_per_s)" \
      -v ma="$(get "$cx" median_step_ms)" -v mb="$(get "$cb" median_step_ms)" \
      -v na="$(get "$cx" min_step_ms)" -v nb="$(get "$cb" min_step_ms)" \
      -v p="$(get "$pf" samples_per_s)" -v q="$(get "$pb" samples_per_s)" 'BEGIN {
    r = b / a
    printf "%-10s %12.1f %12.1f %8.2fx %6.2fx %6.2fx %12.1f %12.1f %8.2fx  %s\n", c, a, b, r,
           ma / mb, na / nb, p, q, q / p, (r >= 1.6 ? "goal met (>= 1.6x)" : "goal not met (< 1.6x)")
  }'
  echo "$c: last loss after $((warmup + steps)) steps: C++ fp32 $(get "$cx" last_loss), bf16 $(get "$cb" last_loss)"
done
