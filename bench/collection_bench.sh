#!/usr/bin/env bash
# Collection throughput: records a pointmass demo dataset with collect.launch (default 800
# demos per task = 8000 bags, the paper's dataset size) once per worker count (default one
# worker, then two), side by side in this run, and prints for each the wall time, bags/s and
# bytes per frame on disk (lz4) beside the raw pixel bytes per frame, its speed-up over the
# first run, and how many of its bags are byte-identical to the first run's. The first run
# writes to out_dir (where the reproduction runner looks for the 800-per-task dataset), the
# others to out_dir_workers_<N>.
# Usage: bench/collection_bench.sh [episodes_per_task] [out_dir] [workers ...]
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=${1:-800}
out=${2:-/tmp/ssosil_collection_bench}
shift $(( $# < 2 ? $# : 2 ))
workers=("$@")
[ ${#workers[@]} -gt 0 ] || workers=(1 2)
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
runs=()
for w in "${workers[@]}"; do
  dir="$out"
  [ ${#runs[@]} -eq 0 ] || dir="${out}_workers_$w"
  rm -rf "$dir" "$dir.log"
  start=$(date +%s.%N)
  roslaunch ssosil collect.launch env:=pointmass episodes_per_task:="$episodes" out:="$dir" \
    workers:="$w" >"$dir.log" 2>&1 || true
  end=$(date +%s.%N)
  grep -o 'collector: .*episodes.*steps/s' "$dir.log" || true
  runs+=("$w" "$dir" "$start" "$end")
done
/usr/bin/python3 - "${runs[@]}" <<'PY'
import csv, filecmp, os, sys
args = sys.argv[1:]
runs = [args[i:i + 4] for i in range(0, len(args), 4)]
base = None
for w, out, start, end in runs:
    rows = list(csv.DictReader(open(os.path.join(out, "index.csv"))))
    bags = sorted(f for f in os.listdir(out) if f.endswith(".bag"))
    frames = sum(int(r["steps"]) + 1 for r in rows)
    size = sum(os.path.getsize(os.path.join(out, f)) for f in bags)
    raw = frames * int(rows[0]["image_width"]) * int(rows[0]["image_height"]) * 3
    wall = float(end) - float(start)
    rate = len(bags) / wall
    if base is None:
        base = (out, bags, rate)
    same = sum(1 for f in bags if f in base[1] and
               filecmp.cmp(os.path.join(out, f), os.path.join(base[0], f), shallow=False))
    print(f"collection_bench workers={w} bags={len(bags)} index_rows={len(rows)} "
          f"wall={wall:.1f}s bags_per_s={rate:.1f} speedup={rate / base[2]:.2f} "
          f"identical_to_first={same}/{len(base[1])} bytes={size} frames={frames} "
          f"bytes_per_frame={size / frames:.0f} raw_bytes_per_frame={raw / frames:.0f} "
          f"ratio_disk/raw={size / raw:.3f} (goal: 8000 bags in < 600 s)")
PY
