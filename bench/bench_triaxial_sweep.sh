#!/usr/bin/env bash
# The triaxial's run time against error (issue 11 §4; never part of ctest): the speed case
# bench_triaxial_1500.json (two-sphere clusters, frictionless compaction, 10 kPa, shear to
# 8 %) with one setting changed per row:
#   1. the sample size (COUNTS clusters),
#   2. the inertial number of the shear (INERTIALS),
#   3. the time-step safety factor (FACTORS, the share of the stable limit),
# each row on the same packing seeds 1..K (common random numbers: a row's difference to
# the reference row is less noisy than either), printing per output the mean and the
# seed standard deviation, the steps and the CPU seconds per triaxial.
# Tables in docs/triaxial.md ("Run time against error").
#
#   [THREADS=2] bench/bench_triaxial_sweep.sh [BUILD_DIR]   (needs a Release build, jq)
#
# About 40 CPU-minutes on the 2-core development VM (the 8000-cluster rows are half).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build}
VOIDSPAN=$BUILD/cli/voidspan
WORK=$(mktemp -d /tmp/voidspan_triaxial_sweep.XXXXXX)
THREADS=${THREADS:-2}
COUNTS=${COUNTS:-500:4,1000:4,1500:4,3000:3,8000:2}   # clusters:seeds
INERTIALS=${INERTIALS:-1e-3,5e-3,1e-2}                # beside the base 2.5e-3
FACTORS=${FACTORS:-0.1,0.4}                           # beside the base 0.2
BASE_SEEDS=${BASE_SEEDS:-4}
BASE=$ROOT/data/examples/bench_triaxial_1500.json

[[ -x $VOIDSPAN ]] || { echo "no executable $VOIDSPAN (build the project first)" >&2; exit 2; }
command -v jq >/dev/null || { apt-get update -qq && apt-get install -y -qq jq >/dev/null; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
echo "machine: $(nproc) cores, ${cpu:-unknown CPU}, load $(cut -d' ' -f1-3 /proc/loadavg); voidspan $($VOIDSPAN --version)"
echo "base: $BASE; seeds run side by side, $THREADS threads in all"

# row NAME SEEDS JQ_EDIT: the base config edited by JQ_EDIT, run on seeds 1..SEEDS.
row() {
  local name=$1 seeds=$2 edit=$3 cfg=$WORK/$1.json
  jq "$edit | .threads = $THREADS" "$BASE" > "$cfg"
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$WORK/$name.time" "$VOIDSPAN" triaxial "$cfg" --seeds "$seeds" --json \
    --out "$WORK/$name" > "$WORK/$name.out" 2> "$WORK/$name.err" || { echo "$name: failed (see $WORK/$name.err)"; return; }
  t1=$(date +%s.%N)
  local cpu_s
  cpu_s=$(awk '{print $1+$2}' "$WORK/$name.time")
  jq -r --arg name "$name" --arg cpu "$cpu_s" --arg wall "$(echo "$t1 - $t0" | bc)" --argjson k "$seeds" '
    def ms(f): if .statistics then "\(.statistics[f].mean | . * 1000 | round / 1000) ± \(.statistics[f].std | . * 1000 | round / 1000)" else "\(.[f])" end;
    def m(f): if .statistics then .statistics[f].mean else .[f] end;
    "| \($name) | \($k) | \(ms("phi_peak_deg")) | \(ms("phi_residual_deg")) | \((m("E50_Pa") / 1e6 * 100 | round / 100)) ± \(if .statistics then (.statistics.E50_Pa.std / 1e6 * 100 | round / 100) else 0 end) MPa | \(ms("poisson_ratio")) | \(ms("axial_strain_at_peak")) | \(ms("porosity_after_consolidation")) | \(m("steps") | round) | \(m("time_step_s")) | \(($cpu | tonumber) / $k | . * 10 | round / 10) | \($wall | tonumber | round) |"' \
    "$WORK/$name.out"
}

echo
echo "| row | seeds | φ_peak [°] | φ_res [°] | E50 | ν | ε_a at peak | n after consolidation | steps | dt [s] | CPU s / test | wall s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
IFS=, read -ra counts <<< "$COUNTS"
for c in "${counts[@]}"; do
  row "count_${c%%:*}" "${c##*:}" ".sample.count = ${c%%:*}"
done
IFS=, read -ra inertials <<< "$INERTIALS"
for i in "${inertials[@]}"; do
  row "I_$i" "$BASE_SEEDS" ".shear.inertial_number = $i"
done
IFS=, read -ra factors <<< "$FACTORS"
for f in "${factors[@]}"; do
  row "safety_$f" "$BASE_SEEDS" ".time_step = {\"safety_factor\": $f}"
done
echo
echo "work files: $WORK"
