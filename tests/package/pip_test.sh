#!/bin/bash
# pip install from a source tree: a copy of versor's source (no build
# folders, no .git, as a release tarball has it) installed with
# `pip install --no-build-isolation --no-index --target SITE`, so Debian's
# setuptools and wheel build it offline through setup.py, which runs CMake.
# Then the installed tree: the distribution's version is CMakeLists.txt's, the
# pytest plugin's entry point is registered when the package has the plugin,
# and imported from SITE alone the module renders the bytes `versor render`
# writes (python_module_test.py). Prints how long pip took.
# CMAKE_ARGS are this build's own compiler launcher and options, so the copy's
# build (in its build-python/, as deep as build/) hits ccache where this
# build's objects are cached.
# usage: pip_test.sh SOURCE SCRATCH PYTHON VERSOR CMAKE_ARGS
set -euo pipefail
source=$1 scratch=$2 python=$3 versor=$4 cmake_args=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "pip test: FAILED: $*" >&2; exit 1; }
"$python" -m pip --version >/dev/null 2>&1 || fail "no pip for $python (Debian: python3-pip, scripts/deps/packaging.txt)"
rm -rf "$scratch"
mkdir -p "$scratch/src"
tar -C "$source" --exclude=./build --exclude='./build-*' --exclude=./.git --exclude=./out -cf - . | tar -C "$scratch/src" -xf -
start=$(date +%s)
CMAKE_ARGS="$cmake_args" "$python" -m pip install --no-build-isolation --no-index --no-deps --target "$scratch/site" \
    "$scratch/src" >"$scratch/pip.log" 2>&1 || fail "pip install: $(tail -30 "$scratch/pip.log")"
seconds=$(( $(date +%s) - start ))
site="$scratch/site"
version=$(sed -n 's/^project(versor VERSION \([0-9.]*\).*/\1/p' "$source/CMakeLists.txt")
[ -n "$version" ] || fail "no version in CMakeLists.txt"
info="$site/versor-$version.dist-info"
[ -f "$info/METADATA" ] || fail "pip installed no versor-$version.dist-info: $(ls "$site")"
grep -qx "Version: $version" "$info/METADATA" || fail "METADATA's version is not $version"
grep -qx "Requires-Dist: numpy" "$info/METADATA" || fail "METADATA does not require numpy"
[ -z "$(find "$scratch/src" -name '*.egg-info' -not -path '*/build-python/*')" ] || fail "setuptools wrote egg-info into the source tree"
PYTHONPATH="$site" "$python" "$here/python_module_test.py" "$site" "$versor" "$source/scenes/two-turns.toml" \
    "$scratch/src/python/versor" "$scratch/render" || fail "the module pip installed"
echo "pip test: pip install --no-build-isolation took ${seconds} s"
