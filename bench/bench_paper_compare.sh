#!/bin/sh
# The paper's case through `voidspan compare` (minutes on 2 cores; not in the test suite):
#   bench/bench_paper_compare.sh [BUILD_DIR] [OUT_DIR] [THREADS] [PREPARED_CHECKPOINT]
# Prints the --json object's differences, the time step's limit and the wall times; the
# full outputs (report.md, plots, sheet_profile.csv, the scene's frames) are in OUT_DIR.
# With PREPARED_CHECKPOINT (e.g. an earlier OUT_DIR/simulation/stage_equilibrium.checkpoint)
# only the collapse runs, from that prepared embankment (numerical.prepared_from).
set -eu
build=${1:-build}
out=${2:-out/paper_compare}
threads=${3:-2}
prepared=${4:-}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$(dirname "$out")"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
config="$root/data/examples/paper_sinkhole_compare.json"
if [ -n "$prepared" ]; then
  config="$out.config.json"
  python3 - "$root/data/examples/paper_sinkhole_compare.json" "$(cd "$(dirname "$prepared")" && pwd)/$(basename "$prepared")" "$config" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["numerical"]["prepared_from"] = sys.argv[2]
json.dump(d, open(sys.argv[3], "w"), indent=1)
PY
fi
"$build/cli/voidspan" compare "$config" --out "$out" --threads "$threads" --json > "$out.json"
python3 - "$out.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for k, v in d["differences"].items():
    print(f"{k:28s} analytical {v['analytical']:.6g}  numerical {v['numerical']:.6g}  relative {v.get('relative') or float('nan'):+.3f}")
n = d["numerical"]
t = n["time_step"]
print("dt", t["dt_s"], "s, limited by", t["limited_by"], t.get("particle_body") or "")
print("fill porosity (control volume)", n["fill_porosity"], ", whole layer", n["porosity"], ", fill height", n["fill_height_m"], "m")
print("fill preparation", json.dumps(n["fill_preparation"]))
for s in n["stages"]:
    print("stage", s["name"], s["steps"], "steps,", s["simulated_time_s"], "s simulated,", s["wall_time_s"], "s wall,", s["stop_reason"])
print("preparation", n["preparation_wall_time_s"], "s, collapse", n["collapse_wall_time_s"], "s")
for w in d["warnings"]:
    print("warning:", w)
PY
