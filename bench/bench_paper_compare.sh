#!/bin/sh
# The paper's case through `voidspan compare` (minutes on 2 cores; not in the test suite):
#   bench/bench_paper_compare.sh [BUILD_DIR] [OUT_DIR] [THREADS]
# Prints the --json object's differences and wall times; the full outputs (report.md,
# plots, sheet_profile.csv, the scene's frames) are in OUT_DIR.
set -eu
build=${1:-build}
out=${2:-out/paper_compare}
threads=${3:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$(dirname "$out")"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
"$build/cli/voidspan" compare "$root/data/examples/paper_sinkhole_compare.json" --out "$out" --threads "$threads" --json \
  > "$out.json"
python3 - "$out.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for k, v in d["differences"].items():
    print(f"{k:28s} analytical {v['analytical']:.6g}  numerical {v['numerical']:.6g}  relative {v.get('relative') or float('nan'):+.3f}")
n = d["numerical"]
print("preparation", n["preparation_wall_time_s"], "s, collapse", n["collapse_wall_time_s"], "s")
PY
