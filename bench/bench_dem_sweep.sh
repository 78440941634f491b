#!/usr/bin/env bash
# The DEM core's run time against error and its stability limit (never part of ctest):
# bench/bench_dem_sweep (bench_dem_sweep.cpp) on the settled 10,000-sphere bench bed and
# the settled bed of 10,000 two-sphere clusters:
#   1. the time-step safety factor f (dt = f sqrt(m_min/k_max); default 0.2) from 0.05 to
#      past blow-up: energy-ledger residual, contacts, position difference against a run
#      at a tenth of the smallest step, wall and CPU time;
#   2. the Verlet skin and 3. the inner skin fraction at the scene's dt: time, and the
#      position difference against the first value of the list (0 = nothing changed).
# Tables in docs/dem-engine.md ("Time step and skins: run time against error").
#
#   [TIME_S=0.01] [THREADS=1] bench/bench_dem_sweep.sh [BUILD_DIR]   (needs a Release build, jq)
#
# About 10 CPU-minutes on the 2-core development VM.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build}
VOIDSPAN=$BUILD/cli/voidspan
SWEEP=$BUILD/bench/bench_dem_sweep
WORK=$(mktemp -d /tmp/voidspan_sweep.XXXXXX)
TIME_S=${TIME_S:-0.01}
THREADS=${THREADS:-1}
FACTORS=${FACTORS:-0.05,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0,1.2,1.5}
SKINS=${SKINS:-0.005,0.001,0.002,0.01,0.02}          # the bench bed's own skin first
INNERS=${INNERS:-0.1,0,0.05,0.25,0.5,1.0}             # the default first

for exe in "$VOIDSPAN" "$SWEEP"; do
  [[ -x $exe ]] || { echo "no executable $exe (build the project first: cmake --build $BUILD)" >&2; exit 2; }
done
command -v jq >/dev/null || { apt-get update -qq && apt-get install -y -qq jq >/dev/null; }

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
echo "machine: $(nproc) cores, ${cpu:-unknown CPU}, $(uname -sr); voidspan $($VOIDSPAN --version)"
# shellcheck source=bench/cluster_bed.sh
source "$ROOT/bench/cluster_bed.sh"
prepare_cluster_bed
beds=("$ROOT/data/examples/bench_packed_10000.json" "$clusters_scene")

for bed in "${beds[@]}"; do
  echo; echo "== time-step safety factor: $(basename "$bed")"
  "$SWEEP" "$bed" factor "$FACTORS" "$TIME_S" "$THREADS"
done
echo; echo "== Verlet skin: $(basename "${beds[0]}")"
"$SWEEP" "${beds[0]}" skin "$SKINS" "$TIME_S" "$THREADS"
echo; echo "== inner skin fraction: $(basename "${beds[0]}")"
"$SWEEP" "${beds[0]}" inner "$INNERS" "$TIME_S" "$THREADS"
rm -rf "$WORK"
