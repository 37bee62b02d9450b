#!/bin/bash
# find_package(versor) from a staged install: `cmake --install` of this build
# into a scratch prefix, then tests/package/downstream configured against it
# alone, built and run.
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
