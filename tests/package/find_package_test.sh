#!/bin/bash
# find_package(versor) from a staged install: `cmake --install` of this build
# into a scratch prefix, then tests/package/downstream configured against it
# alone, built and run; then tests/package/downstream-quat, which asks for
# COMPONENTS quat with every package but GLM made unfindable; then
# tests/package/parent, which includes versor's source with add_subdirectory
# and checks that versor leaves the parent's build type, tests and install
# rules alone.
# usage: find_package_test.sh BUILD_DIR DOWNSTREAM_SOURCE SCRATCH [FLAGS]
# FLAGS are compiler and linker flags for the downstream project: the
# sanitizers', when the installed libraries were built with them.
set -euo pipefail
build=$1 source=$2 scratch=$3 flags=${4:-}
fail() { echo "find_package test: FAILED: $*" >&2; exit 1; }
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/stage" >/dev/null || fail "cmake --install failed"
[ -x "$scratch/stage/bin/versor" ] || fail "no versor binary installed"
"$scratch/stage/bin/versor" --version | grep -q '^versor ' || fail "the installed versor does not run"
cmake -S "$source" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/stage" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$scratch/configure.log" 2>&1 ||
    fail "configuring the downstream project: $(tail -20 "$scratch/configure.log")"
cmake --build "$scratch/build" >"$scratch/build.log" 2>&1 || fail "building the downstream project: $(tail -30 "$scratch/build.log")"
out=$("$scratch/build/downstream")
[ "$out" = "i*i.w=-1 frames=7 hash=32 fail=1" ] || fail "the downstream program printed '$out'"
echo "find_package test: a project built against the staged install prints: $out"

# The quaternion core alone needs GLM alone.
quat_source=$(dirname "$source")/downstream-quat
no_other=""
for package in tomlplusplus simdjson tinyobjloader TinyGLTF nlohmann_json PkgConfig Threads; do
    no_other+=" -DCMAKE_DISABLE_FIND_PACKAGE_$package=ON"
done
# shellcheck disable=SC2086
cmake -S "$quat_source" -B "$scratch/build-quat" -DCMAKE_PREFIX_PATH="$scratch/stage" -DCMAKE_BUILD_TYPE=Release \
    $no_other >"$scratch/configure-quat.log" 2>&1 ||
    fail "configuring a project that asks for COMPONENTS quat alone: $(tail -20 "$scratch/configure-quat.log")"
cmake --build "$scratch/build-quat" >"$scratch/build-quat.log" 2>&1 || fail "building the quat-only project: $(tail -30 "$scratch/build-quat.log")"
out=$("$scratch/build-quat/downstream_quat")
[ "$out" = "x turned a quarter about z: 0 1 0" ] || fail "the quat-only program printed '$out'"
echo "find_package test: COMPONENTS quat needs GLM alone and prints: $out"

# versor inside another project's tree: configure only (the parent checks
# what versor left in its scope), then no install rule of versor's.
parent_source=$(dirname "$source")/parent
versor_source=$(cd "$(dirname "$source")/../.." && pwd)
cmake -S "$parent_source" -B "$scratch/build-parent" -DVERSOR_SOURCE="$versor_source" >"$scratch/configure-parent.log" 2>&1 ||
    fail "versor as a subproject: $(grep -A3 'CMake Error' "$scratch/configure-parent.log" | head -20)"
if grep -q "versor" "$scratch/build-parent/versor/cmake_install.cmake" 2>/dev/null &&
   grep -q "bin/versor\|lib/versor\|versorTargets" "$scratch/build-parent/versor/cmake_install.cmake"; then
    fail "versor added install rules to the parent project"
fi
[ -z "$(ctest --test-dir "$scratch/build-parent" -N | grep -E '^ *Test +#')" ] || fail "versor added tests to the parent project"
echo "find_package test: as a subproject versor leaves the build type, tests and install rules to its parent"
