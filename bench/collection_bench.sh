#!/usr/bin/env bash
# Collection throughput: records a pointmass demo dataset with collect.launch (default 800
# demos per task = 8000 bags, the paper's dataset size) and prints wall time, bags/s and
# bytes per frame on disk (lz4) beside the raw pixel bytes per frame.
# Usage: bench/collection_bench.sh [episodes_per_task] [out_dir]
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=${1:-800}
out=${2:-/tmp/ssosil_collection_bench}
export PATH="/usr/bin:$PATH"
set +u; source devel/setup.bash; set -u
rm -rf "$out"
start=$(date +%s.%N)
roslaunch ssosil collect.launch env:=pointmass episodes_per_task:="$episodes" out:="$out" \
  >"$out.log" 2>&1 || true
end=$(date +%s.%N)
grep -o 'collector: [0-9]* episodes.*steps/s' "$out.log" | tail -1 || true
/usr/bin/python3 - "$out" "$start" "$end" <<'PY'
import csv, os, sys
out, start, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
rows = list(csv.DictReader(open(os.path.join(out, "index.csv"))))
bags = [f for f in os.listdir(out) if f.endswith(".bag")]
frames = sum(int(r["steps"]) + 1 for r in rows)
size = sum(os.path.getsize(os.path.join(out, f)) for f in bags)
raw = frames * int(rows[0]["image_width"]) * int(rows[0]["image_height"]) * 3
wall = end - start
print(f"collection_bench bags={len(bags)} index_rows={len(rows)} wall={wall:.1f}s "
      f"bags_per_s={len(bags) / wall:.1f} bytes={size} frames={frames} "
      f"bytes_per_frame={size / frames:.0f} raw_bytes_per_frame={raw / frames:.0f} "
      f"ratio_disk/raw={size / raw:.3f} (goal: 8000 bags in < 600 s)")
PY
