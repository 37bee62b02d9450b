#!/bin/bash
# make demo on a fresh machine: it installs scripts/deps/build.txt alone, and
# its configure succeeds with every package outside that list out of reach
# (doctest, Google Benchmark, Python, pybind11: CMAKE_DISABLE_FIND_PACKAGE_<name>), so
# the test, fuzzing, packaging and benchmark lists are not needed to draw the
# demo. The commands are the ones the Makefile runs (make -n), not a copy.
# usage: demo_deps_test.sh SOURCE_DIR SCRATCH
set -euo pipefail
source=$1 scratch=$2
fail() { echo "demo deps test: FAILED: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
plan=$(make -s -n -C "$source" --no-print-directory demo DEMO_BUILD="$scratch/build-demo" DEMO_OUT="$scratch/out" JOBS=1)

# Which lists it installs: exactly build.
installs=$(grep -E '^scripts/install-deps( |$)' <<<"$plan") || fail "make demo runs no scripts/install-deps: $plan"
[ "$installs" = "scripts/install-deps build" ] || fail "make demo installs more than the build list: $installs"
for other in tests fuzzing packaging bench; do
  [ -s "$source/scripts/deps/$other.txt" ] || fail "no scripts/deps/$other.txt"
done

# Its configure, with the packages of the other lists that CMake looks for made unfindable.
configure=$(grep -E '^cmake -S \. -B ' <<<"$plan") || fail "make demo configures nothing: $plan"
configure=${configure% >/dev/null}
(cd "$source" && eval "$configure -DCMAKE_DISABLE_FIND_PACKAGE_doctest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Python3=ON -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON") >"$scratch/configure.log" 2>&1 ||
  fail "make demo's configure needs a package outside scripts/deps/build.txt: $(tail -15 "$scratch/configure.log")"

# It builds the command and its plugin alone, and says where the frames went.
grep -qE -- '--target versor versor_imaging_plugin$' <<<"$plan" || fail "make demo builds more than versor and its plugin: $plan"
grep -q "frames are in $scratch/out/" <<<"$plan" || fail "make demo does not print where the frames went: $plan"

# scripts/install-deps: a purpose that has no list is bad input (exit 2), naming the list.
status=0
message=$("$source/scripts/install-deps" no-such-purpose 2>&1) || status=$?
[ "$status" = 2 ] || fail "install-deps no-such-purpose exited $status, not 2"
grep -q 'no package list .*/scripts/deps/no-such-purpose.txt' <<<"$message" || fail "install-deps does not name the missing list: $message"
status=0
"$source/scripts/install-deps" >/dev/null 2>&1 || status=$?
[ "$status" = 2 ] || fail "install-deps with no purpose exited $status, not 2"
rm -rf "$scratch"
echo "demo deps test: passed"
