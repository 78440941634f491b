#!/usr/bin/env bash
# Peer benchmark (never part of ctest): voidspan vs LAMMPS on the same settled bed of
# 10,000 spheres (bench/lammps/lammps_packed.in <-> data/examples/bench_packed_10000.json,
# identical physics), on 1 and 2 threads/ranks; then voidspan alone on a settled bed of
# 10,000 two-sphere clusters (20,000 spheres, same contact law and steps). Prints the
# machine, particle-steps/s, the voidspan/LAMMPS ratio, a physics agreement check
# (contacts, kinetic energy after the run) and voidspan's stage costs.
#
#   [ROUNDS=3] bench/bench_dem_vs_lammps.sh [BUILD_DIR]     (default build/; needs a Release build)
#
# About 45 s a round on the 2-core development VM, plus the cluster runs.
#
# The cluster bed is prepared, untimed, and cached (bench/cluster_bed.sh).
#
# Installs lammps, openmpi-bin and jq with apt-get when they are missing (needs root).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build}
VOIDSPAN=$BUILD/cli/voidspan
WORK=$(mktemp -d /tmp/voidspan_bench.XXXXXX)
STEPS=5000
N_SPHERES=10000

# Physics agreement tolerances: the contact count of a settled bed is robust (2 %);
# the residual kinetic energy of an almost static bed is a small, noisy number, so only
# its order of magnitude is compared (factor 2).
CONTACT_TOL=0.02
KE_FACTOR=2.0

[[ -x $VOIDSPAN ]] || { echo "no voidspan executable at $VOIDSPAN (build it first: cmake --build $BUILD)" >&2; exit 2; }
need_pkgs=()
command -v lmp >/dev/null || need_pkgs+=(lammps)
command -v mpirun >/dev/null || need_pkgs+=(openmpi-bin)
command -v jq >/dev/null || need_pkgs+=(jq)  # reads voidspan's --json summary
if ((${#need_pkgs[@]})); then
  echo "installing ${need_pkgs[*]} ..." >&2
  apt-get update -qq && apt-get install -y -qq "${need_pkgs[@]}" >/dev/null
fi

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
echo "machine: $(nproc) cores, ${cpu:-unknown CPU}, $(uname -sr); load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "voidspan: $($VOIDSPAN --version)   LAMMPS: $(lmp -h | sed -n 's/^Large-scale Atomic[^-]*- //p' | head -1)"
echo "case: $N_SPHERES spheres, $STEPS steps of 1e-5 s; clusters: data/examples/bench_clusters_10000.json (scratch: $WORK)"

# --- cluster bed (untimed) ---------------------------------------------------------------
# shellcheck source=bench/cluster_bed.sh
source "$ROOT/bench/cluster_bed.sh"
prepare_cluster_bed
echo

# --- LAMMPS ---------------------------------------------------------------------------
mpi_flags=()
[[ $(id -u) == 0 ]] && mpi_flags+=(--allow-run-as-root)
run_lammps() {  # $1 = ranks; prints "loop_seconds ke contacts max_z"
  local ranks=$1 log=$WORK/lammps_$1.log
  (cd "$ROOT/bench/lammps" &&
     if ((ranks == 1)); then
       lmp -in lammps_packed.in -var data scene_packed_10000.lmp -var steps $STEPS -log none
     else
       mpirun "${mpi_flags[@]}" -np "$ranks" lmp -in lammps_packed.in -var data scene_packed_10000.lmp \
         -var steps $STEPS -var px "$ranks" -log none
     fi) >"$log" 2>&1 || { echo "LAMMPS failed, see $log" >&2; exit 1; }
  local loop final
  loop=$(grep -m1 "^Loop time of" "$log" | awk '{print $4}')
  # The line after the "... c_cnsum" header: step atoms ke zmax cnsum (cnsum counts each contact twice).
  final=$(awk '/c_cnsum/{getline; print; exit}' "$log")
  echo "$loop $(echo "$final" | awk '{print $3, $5 / 2, $4}')"
}
# --- timed runs: interleaved rounds ---------------------------------------------------
# This VM's speed drifts by tens of percent within minutes, for both codes, and now and
# then one run of either is slowed by a third (another tenant, a kernel thread). So the
# runs are made in ROUNDS (default 3) rounds; in each round and for each thread count
# every case runs twice, in the order LAMMPS, voidspan, voidspan without ledger, the
# same two again reversed (ABBA: a drift within the round hits both codes alike), and
# the round's ratio compares each code's faster run. The summary is the median over
# rounds of the per-round ratio. Every run is printed.
ROUNDS=${ROUNDS:-3}
run_voidspan() {  # $1 = scene path, $2 = threads, $3 = tag; writes $WORK/$3.json and .err
  "$VOIDSPAN" simulate "$1" --json --threads "$2" --out "$WORK/$3" \
    >"$WORK/$3.json" 2>"$WORK/$3.err" || { echo "voidspan failed, see $WORK/$3.err" >&2; exit 1; }
}
field() { jq -r ".$2" "$WORK/$1.json"; }
spheres_scene=$ROOT/data/examples/bench_packed_10000.json
# LAMMPS keeps no energy ledger; the same scene with output.energy_ledger false does
# exactly the same mechanics without it (absolute packing path: the copy lives in $WORK).
noledger_scene=$WORK/bench_packed_10000_noledger.json
jq --arg p "$ROOT/data/packings/scene_packed_10000.txt" '.output.energy_ledger = false | .sources[0].path = $p' \
  "$spheres_scene" >"$noledger_scene"
pss() { awk -v n="$N_SPHERES" -v s="$STEPS" -v t="$1" 'BEGIN{printf "%.4g", n * s / t}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%.2f", a / b}'; }
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END{print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
row() { printf "%-7s %-34s %7s %9s %18s %10s %12s\n" "$@"; }
row "round" "case" "threads" "wall_s" "particle-steps/s" "contacts" "E_kin_J"
declare -A ratios
faster() { awk -v a="$1" -v b="$2" 'BEGIN{print (b + 0 > a + 0) ? b : a}'; }
for ((r = 1; r <= ROUNDS; ++r)); do
  for t in 1 2; do
    unset best
    declare -A best=()
    for tag in lammps spheres nol nol spheres lammps; do
      if [[ $tag == lammps ]]; then
        read -r loop l_ke l_contacts l_zmax <<<"$(run_lammps $t)"
        [[ $t == 1 ]] && { l1_ke=$l_ke; l1_contacts=$l_contacts; l1_zmax=$l_zmax; }
        speed=$(pss "$loop")
        row "$r" "LAMMPS spheres" "$t rank" "$loop" "$speed" "$l_contacts" "$l_ke"
      else
        scene=$spheres_scene
        [[ $tag == nol ]] && scene=$noledger_scene
        run_voidspan "$scene" $t ${tag}_$t
        name="voidspan spheres"
        [[ $tag == nol ]] && name="voidspan spheres, no ledger"
        speed=$(field ${tag}_$t particle_steps_per_s)
        row "$r" "$name" "$t" "$(printf %.3f "$(field ${tag}_$t wall_time_s)")" \
          "$(printf %.4g "$speed")" "$(field ${tag}_$t contacts)" \
          "$(printf %.4g "$(field ${tag}_$t kinetic_translational_J)")"
      fi
      best[$tag]=$(faster "${best[$tag]:-0}" "$speed")
    done
    for tag in spheres nol; do ratios[${tag}_$t]+="$(ratio "${best[$tag]}" "${best[lammps]}") "; done
  done
done
for t in 1 2; do
  run_voidspan "$clusters_scene" $t clusters_$t
  row "-" "voidspan clusters ($(field clusters_$t particles) sph.)" "$t" "$(printf %.3f "$(field clusters_$t wall_time_s)")" \
    "$(printf %.4g "$(field clusters_$t particle_steps_per_s)")" "$(field clusters_$t contacts)" \
    "$(printf %.4g "$(field clusters_$t kinetic_translational_J)")"
done
echo
for key in spheres_1 spheres_2 nol_1 nol_2; do
  label="ledger on (default)"
  [[ $key == nol_* ]] && label="no ledger (LAMMPS's work)"
  echo "speed ratio voidspan / LAMMPS, ${key#*_} thread(s) vs rank(s), $label: median $(echo "${ratios[$key]}" | median) (rounds: ${ratios[$key]% })"
done
echo "contacts per sphere: spheres $(ratio "$(field spheres_1 contacts)" "$(field spheres_1 particles)"), clusters $(ratio "$(field clusters_1 contacts)" "$(field clusters_1 particles)") (a cluster is 2 spheres)"
echo "voidspan scaling 1 -> 2 threads (last round): spheres x$(ratio "$(field spheres_2 particle_steps_per_s)" "$(field spheres_1 particle_steps_per_s)"), clusters x$(ratio "$(field clusters_2 particle_steps_per_s)" "$(field clusters_1 particle_steps_per_s)")"
echo

# Physics agreement on the sphere bed (LAMMPS 'ke' is translational only: compare like with like).
v_contacts=$(field spheres_1 contacts)
v_ke=$(field spheres_1 kinetic_translational_J)
v_zmax=$(field spheres_1 max_z_m)
verdict=$(awk -v vc="$v_contacts" -v lc="$l1_contacts" -v vk="$v_ke" -v lk="$l1_ke" -v ct="$CONTACT_TOL" -v kf="$KE_FACTOR" 'BEGIN{
  dc = (vc - lc) / lc; rk = vk / lk;
  ok = (dc < ct && dc > -ct && rk < kf && rk > 1 / kf);
  printf "contacts %d vs %d (%+.2f %%, tolerance %.0f %%); E_kin %.4g vs %.4g J (ratio %.2f, tolerance x%.0f): %s",
         vc, lc, 100 * dc, 100 * ct, vk, lk, rk, kf, ok ? "AGREE" : "DISAGREE" }')
echo "physics (voidspan 1 thread vs LAMMPS 1 rank): $verdict"
echo "max z: voidspan $v_zmax m, LAMMPS $l1_zmax m; threads agree: contacts $(field spheres_2 contacts) (2 threads) vs $v_contacts (1 thread)"
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg) (other jobs on the machine slow the 2-thread runs most)"
stage_table() { grep -v -e '^voidspan: ' "$WORK/$1.err" || true; }
for tag in spheres_1 spheres_2 nol_1 nol_2; do
  echo "voidspan stage costs, spheres$([[ $tag == nol_* ]] && echo ", no ledger"), ${tag#*_} thread(s):"
  stage_table $tag
done
echo "voidspan stage costs, clusters, 1 thread:"
stage_table clusters_1
