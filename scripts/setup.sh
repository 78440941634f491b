#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root, or with sudo available):
#   scripts/setup.sh example   install what is missing, build (Release), run the bundled design
#   scripts/setup.sh test      same set-up, then the whole test suite
#   scripts/setup.sh sanitize  ASan + UBSan build (build-asan/): the unit tests, then the
#                              malformed-config test against the sanitized executable
#   scripts/setup.sh fuzz      clang libFuzzer build (build-fuzz/): each config reader's target
#                              for FUZZ_RUNS executions (default 1000000); docs/robustness.md
#   scripts/setup.sh build     set-up and build only
#   scripts/setup.sh packages  install the missing Debian packages only (never removes any)
# Fast when nothing changed: packages are only installed when missing and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake g++ make libeigen3-dev libgsl-dev nlohmann-json3-dev libgtest-dev libcli11-dev
          libnlopt-dev libnlopt-cxx-dev libomp-dev gnuplot-nox libopenmpi-dev openmpi-bin
          libqhull-dev)

# A package of PACKAGES counts as present when it or one of its ALTERNATIVES is ("|"
# separated; "command:TOOL>=V" is a TOOL of at least version V on the PATH); only then is
# nothing installed, else the package itself is. The set-up must never remove anything
# (issue 15), and apt removes a package to install one that conflicts with it:
#   - gnuplot-nox conflicts with gnuplot-qt and gnuplot-x11 (the "gnuplot" metapackage
#     pulls in gnuplot-qt): any gnuplot is enough for the plots;
#   - libomp-dev depends on libomp-14-dev, which conflicts with every other
#     libomp-X-dev (apt.llvm.org's): any of them is enough;
#   - cmake: a cmake >= 3.20 on the PATH (Kitware's installer, pip) is enough, Debian's
#     is not added beside it.
# The others have no conflicting alternative in Debian 12. Whatever is installed, apt
# first simulates the installation and the set-up refuses if anything would be removed;
# the installation itself runs with --no-remove as well. A new package is one more word
# in PACKAGES (and an entry here only if Debian has a conflicting alternative).
declare -A ALTERNATIVES=(
  [cmake]="command:cmake>=3.20"
  [libomp-dev]="libomp-*-dev"
  [gnuplot-nox]="gnuplot|gnuplot-qt|gnuplot-x11"
)
REQUIREMENTS=()
for p in "${PACKAGES[@]}"; do REQUIREMENTS+=("$p${ALTERNATIVES[$p]:+|${ALTERNATIVES[$p]}}"); done

INSTALLED=()  # every installed package that could satisfy a requirement (see installed_packages)

installed_packages() {  # one dpkg-query for every alternative of every requirement
  local pats=() req alt alts
  for req in "${REQUIREMENTS[@]}"; do
    IFS='|' read -r -a alts <<< "$req"
    for alt in "${alts[@]}"; do [[ $alt == command:* ]] || pats+=("$alt"); done
  done
  # dpkg-query fails when a pattern matches no package; the others are still listed.
  mapfile -t INSTALLED < <(dpkg-query -W -f='${Status} ${Package}\n' "${pats[@]}" 2>/dev/null |
                           sed -n 's/^install ok installed //p' || true)
}

installed() {  # installed PACKAGE-OR-GLOB: true when some matching package is installed
  local p
  for p in "${INSTALLED[@]}"; do
    # shellcheck disable=SC2053  # $1 is a glob on purpose (libomp-*-dev)
    [[ $p == $1 ]] && return 0
  done
  return 1
}

version_at_least() {  # version_at_least HAVE NEED
  [[ "$(printf '%s\n%s\n' "$2" "$1" | sort -V | head -n 1)" == "$2" ]]
}

satisfied() {  # satisfied "alt1|alt2|...": true when any alternative is present
  local alt tool need have alts
  IFS='|' read -r -a alts <<< "$1"
  for alt in "${alts[@]}"; do
    if [[ $alt == command:* ]]; then
      tool=${alt#command:}; need=${tool#*>=}; tool=${tool%%>=*}
      have=$("$tool" --version 2>/dev/null | head -n 1 | grep -o '[0-9][0-9.]*' | head -n 1) || true
      [[ -n $have ]] && version_at_least "$have" "$need" && return 0
    elif installed "$alt"; then
      return 0
    fi
  done
  return 1
}

install_missing() {
  local missing=() req removals
  installed_packages
  for req in "${REQUIREMENTS[@]}"; do
    satisfied "$req" || missing+=("${req%%|*}")
  done
  ((${#missing[@]})) || return 0
  echo "setup: installing ${missing[*]}"
  local SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  # A conflict nobody foresaw would make apt remove a package: find out first, change nothing.
  if ! removals=$(DEBIAN_FRONTEND=noninteractive apt-get install -s --no-install-recommends "${missing[@]}"); then
    echo "setup: apt cannot install ${missing[*]} (see above); nothing was changed" >&2
    exit 1
  fi
  removals=$(sed -n 's/^Remv \([^ ]*\).*/\1/p' <<< "$removals" | tr '\n' ' ')
  if [[ -n $removals ]]; then
    echo "setup: installing ${missing[*]} would remove ${removals% }; nothing was changed." >&2
    echo "setup: install what is missing by hand, keeping your packages (the set-up never removes any)." >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends --no-remove "${missing[@]}"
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
[[ $mode == fuzz ]] && REQUIREMENTS+=(clang)  # libFuzzer comes with Debian's clang
install_missing
case "$mode" in
  packages)
    ;;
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
      ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L '^unit$' -LE mpi
    # Sets its own sanitizer options for the runs it spawns (reports are failures).
    ctest --test-dir build-asan --output-on-failure -R '^malformed_configs$' ;;
  fuzz)
    build build-fuzz RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DVOIDSPAN_FUZZ=ON \
      -DVOIDSPAN_BUILD_TESTS=OFF -DVOIDSPAN_BUILD_BENCH=OFF
    mkdir -p build-fuzz/artifacts
    for target in build-fuzz/tests/fuzz/fuzz_*; do
      [[ -x $target && ! -d $target ]] || continue
      name=$(basename "$target")
      echo "setup: $name, ${FUZZ_RUNS:-1000000} executions"
      "$target" -runs="${FUZZ_RUNS:-1000000}" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
        -dict=tests/fuzz/config.dict -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$name-" \
        "build-fuzz/tests/fuzz/corpus_${name#fuzz_}"
    done ;;
  *)
    echo "usage: scripts/setup.sh [example|test|sanitize|fuzz|build|packages]" >&2; exit 2 ;;
esac
