#!/usr/bin/env bash
# voidspan compare's run time against error (issue 13 §4; never part of ctest): one case
# (default: the small trapdoor, data/examples/trapdoor_small_compare.json) with one
# setting changed per row:
#   1. the particle scale: the cluster count of the same fill (COUNTS; a count gives
#      scaled clusters, physics.md decision 1),
#   2. the sheet's element size (ELEMENTS, m),
#   3. the time-step safety factor (FACTORS),
#   4. the cloud's seed at the base settings (SEEDS): the noise the rows are read against.
# Prints the fill's porosity (its control volume), the numerical sag, maximum strain,
# T_max, surface settlement, the whole layer's porosity,
# dt, the preparation and collapse wall times and the CPU seconds of each run.
# Table in docs/compare.md ("Run time against error").
#
#   [BASE=...json] [THREADS=1] bench/bench_compare_sweep.sh [BUILD_DIR]   (Release build, jq)
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build}
VOIDSPAN=$BUILD/cli/voidspan
WORK=$(mktemp -d /tmp/voidspan_compare_sweep.XXXXXX)
BASE=${BASE:-$ROOT/data/examples/trapdoor_small_compare.json}
BASE_DIR=$(cd "$(dirname "$BASE")" && pwd)
cp "$BASE" "$WORK/base_config.json"  # the rows read this copy: an edit of the base mid-sweep does not reach them
BASE=$WORK/base_config.json
THREADS=${THREADS:-1}
COUNTS=${COUNTS-150,600,1200}   # empty: no row of that kind
ELEMENTS=${ELEMENTS-0.05,0.0125}
FACTORS=${FACTORS-0.1,0.4}
SEEDS=${SEEDS-4,5,6}
BASE_ROW=${BASE_ROW:-1}   # 0: leave the base row out (already measured)

[[ -x $VOIDSPAN ]] || { echo "no executable $VOIDSPAN (build the project first)" >&2; exit 2; }
command -v jq >/dev/null || { apt-get update -qq && apt-get install -y -qq jq >/dev/null; }
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
echo "machine: $(nproc) cores, ${cpu:-unknown CPU}, load $(cut -d' ' -f1-3 /proc/loadavg); voidspan $($VOIDSPAN --version)"
echo "base: $BASE ($(jq -r '.numerical.particles.count // "gradation"' "$BASE") clusters, element $(jq -r '.numerical.sheet_element_size_m // 0.05' "$BASE") m); $THREADS thread(s) per run"

# row NAME JQ_EDIT: the base config edited by JQ_EDIT, its relative file paths made
# absolute first (the edited copy lives in $WORK, not beside the base).
row() {
  local name=$1 edit=$2 cfg=$WORK/$1.json
  jq --arg dir "$BASE_DIR" '(.numerical.micro_parameters.calibration_file? // empty) |= (if startswith("/") then . else $dir + "/" + . end)
    | (.numerical.prepared_from? // empty) |= (if startswith("/") then . else $dir + "/" + . end)' "$BASE" | jq "$edit" > "$cfg"
  /usr/bin/time -f "%U %S" -o "$WORK/$name.time" "$VOIDSPAN" compare "$cfg" --json --threads "$THREADS" \
    --out "$WORK/$name" > "$WORK/$name.out" 2> "$WORK/$name.err" || { echo "| $name | failed (see $WORK/$name.err) |"; return; }
  jq -r --arg name "$name" --arg cpu "$(awk '{print $1+$2}' "$WORK/$name.time")" '.numerical as $n |
    def r(x; k): x * k | round / k;
    "| \($name) | \($n.clusters) | \(r($n.fill_porosity; 1000)) | \(r($n.sag_m * 1000; 100)) | \(r($n.strain_max * 100; 1000)) | \(r($n.T_max_kN_per_m; 1000)) | \(r($n.surface_settlement_m * 1000; 100)) | \(r($n.porosity; 1000)) | \($n.dt_s | . * 1e8 | round / 1e8) | \(r($n.preparation_wall_time_s; 10)) | \(r($n.collapse_wall_time_s; 10)) | \($cpu) |"' \
    "$WORK/$name.out"
}

echo
echo "| row | clusters | fill porosity (control volume) | sag [mm] | strain max [%] | T_max [kN/m] | settlement [mm] | porosity | dt [s] | preparation [s] | collapse [s] | CPU [s] |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
[[ $BASE_ROW == 0 ]] || row base '.'
IFS=, read -ra seeds <<< "$SEEDS"
for s in "${seeds[@]}"; do row "seed_$s" ".numerical.particles.seed = $s"; done
IFS=, read -ra counts <<< "$COUNTS"
for c in "${counts[@]}"; do row "count_$c" ".numerical.particles.count = $c"; done
IFS=, read -ra elements <<< "$ELEMENTS"
for e in "${elements[@]}"; do row "element_$e" ".numerical.sheet_element_size_m = $e"; done
IFS=, read -ra factors <<< "$FACTORS"
for f in "${factors[@]}"; do row "safety_$f" ".numerical.time_step_safety_factor = $f"; done
echo
echo "work files: $WORK"
