#!/usr/bin/env bash
# A bad environment must end in a clear message naming the problem and the fix, never in a
# cryptic compiler error. Each case below breaks one thing and checks the message.
# usage: check_setup_errors.sh REPO_ROOT WORKDIR
set -u
root=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
failed=0; passed=0

# expect_failure NAME REGEX CMD...: CMD must exit non-zero and print a line matching REGEX.
expect_failure() {
  local name=$1 regex=$2; shift 2
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [ $rc -ne 0 ] && grep -Eq -- "$regex" <<<"$out"; then
    echo "ok   $name"; echo "$out" | grep -E -- "$regex" | head -n 2 | sed 's/^/       | /'
    passed=$((passed + 1))
  else
    echo "FAIL $name (exit $rc; expected a message matching /$regex/), output:"
    echo "$out" | tail -n 15 | sed 's/^/       | /'
    failed=$((failed + 1))
  fi
}

# 1. apt unavailable while a package is missing
expect_failure "apt unavailable" "missing: liggghts .*|is not available, so lecosim cannot install them" \
  env LECOSIM_PRETEND_MISSING=liggghts LECOSIM_APT_GET=/nonexistent/apt-get "$root/scripts/setup.sh" packages

# 2. missing MPI
expect_failure "missing MPI" "MPI is missing: '/nonexistent/mpirun' was not found" \
  env LECOSIM_MPIRUN=/nonexistent/mpirun "$root/scripts/setup.sh" packages

# 3. OpenFOAM source package of another version than the installed binary
bin=$(dpkg-query -W -f='${source:Version}' openfoam)
fake=$work/deps/openfoam
mkdir -p "$fake"
printf 'Format: 3.0 (quilt)\nSource: openfoam\nVersion: 2006.200710-1\n' > "$fake/openfoam_2006.200710-1.dsc"
: > "$fake/openfoam_2006.200710.orig.tar.bz2"
expect_failure "OpenFOAM source/binary mismatch (setup)" \
  "OpenFOAM source and binary versions differ: .*'2006.200710-1'.*|installed binary package openfoam is version '$bin'" \
  env LECOSIM_DEPS="$work/deps" LECOSIM_APT_GET=/nonexistent/apt-get "$root/scripts/setup.sh" openfoam-headers

# 4. The same mismatch caught by CMake, for headers prepared by hand or left from an older setup
src=$work/ofsrc/src
mkdir -p "$src/finiteVolume/lnInclude" "$src/OpenFOAM/lnInclude"
: > "$src/finiteVolume/lnInclude/fvCFD.H"
echo "2006.200710-1" > "$work/ofsrc/headers.stamp"
expect_failure "OpenFOAM source/binary mismatch (cmake)" \
  "OpenFOAM source and binary versions differ" \
  cmake -S "$(dirname "$0")/cmake_probe" -B "$work/probe" -DLECOSIM_CMAKE_DIR="$root/cmake" -DOPENFOAM_SOURCE_DIR="$src"

# 5. No headers at all: CMake says what to run
expect_failure "OpenFOAM headers missing (cmake)" "OpenFOAM headers not found .*Run ./lecosim setup|Run ./lecosim setup" \
  cmake -S "$(dirname "$0")/cmake_probe" -B "$work/probe2" -DLECOSIM_CMAKE_DIR="$root/cmake" -DOPENFOAM_SOURCE_DIR="$work/nowhere"

# 6. Unknown lecosim command
expect_failure "unknown lecosim command" "unknown command 'frobnicate'; valid: run, test" "$root/lecosim" frobnicate

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
