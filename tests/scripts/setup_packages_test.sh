#!/usr/bin/env bash
# Tests the package logic of scripts/setup.sh (issue 15 finding 3: it removed the user's
# gnuplot-qt) against fake dpkg-query, apt-get, id and cmake, so that nothing is
# installed or removed on the machine running the test:
#   - a requirement with an alternative already installed installs nothing;
#   - what is missing is installed with --no-remove, after a simulation;
#   - a simulation that would remove a package stops the set-up before any change.
# Usage: setup_packages_test.sh PATH/TO/scripts/setup.sh
set -euo pipefail
SETUP=$1
FAKE=$(mktemp -d)
trap 'rm -rf "$FAKE"' EXIT

# dpkg-query -W -f='${Status} ${Package}\n' PATTERN...: one line per installed package
# (FAKE_INSTALLED, space-separated) matching a pattern; exit 1 when a pattern matches
# none, as dpkg-query does.
cat > "$FAKE/dpkg-query" <<'SH'
#!/usr/bin/env bash
rc=0
for pattern in "$@"; do
  [[ $pattern == -* ]] && continue
  found=0
  for p in $FAKE_INSTALLED; do
    [[ $p == $pattern ]] && { echo "install ok installed $p"; found=1; }
  done
  ((found)) || rc=1
done
exit $rc
SH
# apt-get: logs every call; a simulation (-s) lists what it would install and the
# removals of FAKE_REMOVES.
cat > "$FAKE/apt-get" <<'SH'
#!/usr/bin/env bash
echo "apt-get $*" >> "$FAKE_LOG"
if [[ " $* " == *" -s "* ]]; then
  for a in "$@"; do [[ $a == -* || $a == install ]] || echo "Inst $a (1.0 Debian:12/stable [amd64])"; done
  for r in ${FAKE_REMOVES:-}; do echo "Remv $r [1.0]"; done
fi
exit 0
SH
printf '#!/bin/sh\necho 0\n' > "$FAKE/id"  # root: no sudo
cat > "$FAKE/cmake" <<'SH'
#!/bin/sh
[ -n "${FAKE_CMAKE_VERSION:-}" ] || exit 127
echo "cmake version $FAKE_CMAKE_VERSION"
SH
chmod +x "$FAKE"/*

# Every package of setup.sh's PACKAGES (read from it, so that a new one needs no edit
# here), and libomp-dev's dependency.
ALL="$(sed -n '/^PACKAGES=(/,/)/p' "$SETUP" | sed 's/PACKAGES=//; s/[()]//g' | tr -s ' \n' ' ') libomp-14-dev "
[[ $ALL == *" gnuplot-nox "* && $ALL == *" libomp-dev "* && $ALL == "cmake "* ]] || { echo "cannot read PACKAGES: $ALL"; exit 1; }
failures=0
fail() { echo "FAIL: $case_name: $*"; echo "--- apt-get calls ---"; cat "$FAKE_LOG"; echo "--- output ---"; cat "$FAKE/out"; failures=$((failures + 1)); }

# run NAME INSTALLED [VAR=value ...]: runs `setup.sh packages`; sets rc.
run() {
  case_name=$1; shift
  export FAKE_INSTALLED=$1; shift
  export FAKE_LOG=$FAKE/log
  : > "$FAKE_LOG"
  rc=0
  env PATH="$FAKE:$PATH" FAKE_CMAKE_VERSION= FAKE_REMOVES= "$@" bash "$SETUP" packages > "$FAKE/out" 2>&1 || rc=$?
}
installs() { grep -q -- "^apt-get install -y .*--no-remove.* $1\( \|$\)" "$FAKE_LOG"; }
requested() { grep -q -- "^apt-get install .* $1\( \|$\)" "$FAKE_LOG"; }

run "everything installed" "$ALL"
[[ $rc == 0 ]] || fail "exit $rc"
[[ ! -s $FAKE_LOG ]] || fail "apt-get was called"

run "gnuplot-qt instead of gnuplot-nox" "${ALL/gnuplot-nox/gnuplot-qt}"
[[ $rc == 0 && ! -s $FAKE_LOG ]] || fail "a gnuplot is installed, nothing is to be done"
for g in gnuplot gnuplot-x11; do
  run "$g instead of gnuplot-nox" "${ALL/gnuplot-nox/$g}"
  [[ $rc == 0 && ! -s $FAKE_LOG ]] || fail "a gnuplot is installed, nothing is to be done"
done

run "no gnuplot at all" "${ALL/gnuplot-nox/}"
[[ $rc == 0 ]] || fail "exit $rc"
installs gnuplot-nox || fail "gnuplot-nox not installed with --no-remove"
[[ $(grep -c "install -s" "$FAKE_LOG") == 1 ]] || fail "no simulation before the installation"
grep -q "install -s" <(head -n 2 "$FAKE_LOG") || fail "the simulation must come before the installation"
requested libgsl-dev && fail "an installed package was requested"

run "another libomp" "$(sed "s/ libomp-dev / /; s/ libomp-14-dev / libomp-16-dev /" <<< "$ALL")"
[[ $rc == 0 && ! -s $FAKE_LOG ]] || fail "libomp-16-dev conflicts with libomp-dev's libomp-14-dev: keep it"

run "cmake from elsewhere, recent" "${ALL/cmake /}" FAKE_CMAKE_VERSION=3.27.4
[[ $rc == 0 && ! -s $FAKE_LOG ]] || fail "a cmake >= 3.20 on the PATH is enough"
run "cmake from elsewhere, too old" "${ALL/cmake /}" FAKE_CMAKE_VERSION=3.16.3
[[ $rc == 0 ]] && installs cmake || fail "cmake 3.16 is too old: Debian's cmake is installed"
run "no cmake" "${ALL/cmake /}"
installs cmake || fail "cmake not installed"

run "a removal is refused" "${ALL/gnuplot-nox/}" FAKE_REMOVES=gnuplot-qt
[[ $rc != 0 ]] || fail "the set-up went on although apt would remove gnuplot-qt"
grep -q "would remove gnuplot-qt" "$FAKE/out" || fail "the message does not name what would be removed"
grep -q "install -y" "$FAKE_LOG" && fail "apt-get install ran although it would remove a package"

if ((failures)); then echo "$failures failure(s)"; exit 1; fi
echo "setup.sh package logic: all cases pass"
