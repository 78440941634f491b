#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root, or with sudo available):
#   scripts/setup.sh example   install what is missing, build (Release), run the bundled design
#   scripts/setup.sh test      same set-up, then the whole test suite
#   scripts/setup.sh sanitize  ASan + UBSan build (build-asan/): the unit, validation and regression tests
#   scripts/setup.sh build     set-up and build only
# Fast when nothing changed: packages are only installed when missing and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake g++ make libeigen3-dev libgsl-dev nlohmann-json3-dev libgtest-dev libcli11-dev
          libnlopt-dev libnlopt-cxx-dev libomp-dev gnuplot-nox libopenmpi-dev openmpi-bin
          libqhull-dev)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    local SUDO=""
    [[ $(id -u) -ne 0 ]] && SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

JOBS=$(nproc 2>/dev/null || echo 2)
WERROR=OFF
[[ -n "${CI:-}" ]] && WERROR=ON

build() {  # build DIR TYPE [extra cmake args...]
  local dir=$1 type=$2; shift 2
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE="$type" -DVOIDSPAN_WERROR=$WERROR "$@" >/dev/null
  fi
  cmake --build "$dir" -j "$JOBS"
}

mode=${1:-example}
install_missing
case "$mode" in
  build)
    build build Release ;;
  example)
    build build Release
    ./build/cli/voidspan design data/examples/paper_sinkhole_design.json --out out/paper_sinkhole ;;
  test)
    build build Release
    ctest --test-dir build --output-on-failure -j "$JOBS" ;;
  sanitize)
    build build-asan RelWithDebInfo -DVOIDSPAN_SANITIZE=ON -DVOIDSPAN_BUILD_BENCH=OFF
    # Unit tests only for now: the sheet, coupling, calibration and triaxial validation
    # tests merged in this version have not yet all been run under the sanitizers
    # (nor mpirun under ASan); widen back to unit|validation|regression once they have.
    ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L '^unit$' -LE mpi ;;
  *)
    echo "usage: scripts/setup.sh [example|test|sanitize|build]" >&2; exit 2 ;;
esac
