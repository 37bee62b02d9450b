#!/bin/bash
# find_package(versor) from a staged install: `cmake --install` of this build
# into a scratch prefix (with share/versor/'s recipes, byte for byte, and the
# Python module, which must import and render from there alone), then
# tests/package/downstream configured against it
# alone, built and run; then tests/package/downstream-quat, which asks for
# COMPONENTS quat with every package but GLM made unfindable; then
# tests/package/parent, which includes versor's source with add_subdirectory
# and checks that versor leaves the parent's build type, tests and install
# rules alone.
# usage: find_package_test.sh BUILD_DIR DOWNSTREAM_SOURCE SCRATCH [FLAGS [PYTHON]]
# FLAGS are compiler and linker flags for the downstream project: the
# sanitizers', when the installed libraries were built with them. PYTHON is the
# python3 the build's module is for ("" in a build without it): the staged
# lib/python3/dist-packages, named by PYTHONPATH, must then import and render.
set -euo pipefail
build=$1 source=$2 scratch=$3 flags=${4:-} python=${5:-}
fail() { echo "find_package test: FAILED: $*" >&2; exit 1; }
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/stage" >/dev/null || fail "cmake --install failed"
[ -x "$scratch/stage/bin/versor" ] || fail "no versor binary installed"
"$scratch/stage/bin/versor" --version | grep -q '^versor ' || fail "the installed versor does not run"
versor_source=$(cd "$(dirname "$source")/../.." && pwd)
for recipe in slurm/versor-render.sbatch:deploy/slurm/versor-render.sbatch \
              kubernetes/Containerfile:deploy/kubernetes/Containerfile \
              kubernetes/versor-render-job.yaml:deploy/kubernetes/versor-render-job.yaml \
              github-action/action.yml:action.yml; do
    cmp -s "$scratch/stage/share/versor/${recipe%%:*}" "$versor_source/${recipe#*:}" ||
        fail "share/versor/${recipe%%:*} is not ${recipe#*:}"
done
[ -x "$scratch/stage/share/versor/slurm/versor-render.sbatch" ] || fail "the installed Slurm script is not executable"
if [ -n "$python" ]; then
    site="$scratch/stage/lib/python3/dist-packages"
    here=$(dirname "$source")
    PYTHONPATH="$site" "$python" "$here/python_module_test.py" "$site" "$scratch/stage/bin/versor" \
        "$here/../../scenes/two-turns.toml" "$here/../../python/versor" "$scratch/python" || fail "the staged Python module"
fi
cmake -S "$source" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/stage" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$scratch/configure.log" 2>&1 ||
    fail "configuring the downstream project: $(tail -20 "$scratch/configure.log")"
cmake --build "$scratch/build" >"$scratch/build.log" 2>&1 || fail "building the downstream project: $(tail -30 "$scratch/build.log")"
out=$("$scratch/build/downstream")
[ "$out" = "i*i.w=-1 frames=7 hash=32 fail=1" ] || fail "the downstream program printed '$out'"
echo "find_package test: a project built against the staged install prints: $out"

# The quaternion core alone needs GLM alone: CMake searches no system folder
# and no package registry, only the staged install and a prefix holding GLM's
# package alone, and every other package is disabled by name too.
quat_source=$(dirname "$source")/downstream-quat
glm_config=$(dirname "$(dpkg -L libglm-dev | grep '/glmConfig\.cmake$' | head -1)")
[ -f "$glm_config/glmConfig.cmake" ] || fail "no glmConfig.cmake from libglm-dev"
glm_only="$scratch/glm-only"
mkdir -p "$glm_only/share/cmake" "$glm_only/include"
cp -r "$glm_config" "$glm_only/share/cmake/glm"
ln -s /usr/include/glm "$glm_only/include/glm"
only_glm=(-DCMAKE_PREFIX_PATH="$scratch/stage;$glm_only" -DCMAKE_FIND_USE_CMAKE_SYSTEM_PATH=OFF
          -DCMAKE_FIND_USE_SYSTEM_ENVIRONMENT_PATH=OFF -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
          -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
          # The tools themselves, which CMake would otherwise look for in the system folders too.
          -DCMAKE_MAKE_PROGRAM="$(command -v make)" -DCMAKE_CXX_COMPILER="$(command -v c++)")
for package in tomlplusplus simdjson tinyobjloader TinyGLTF nlohmann_json PkgConfig Threads; do
    only_glm+=("-DCMAKE_DISABLE_FIND_PACKAGE_$package=ON")
done
# The check can fail: the whole package, asked for the same way, cannot be found there.
if cmake -S "$source" -B "$scratch/build-all-only-glm" -DCMAKE_BUILD_TYPE=Release "${only_glm[@]}" \
    >"$scratch/configure-all-only-glm.log" 2>&1; then
    fail "find_package(versor) with every component found its dependencies where only GLM is visible"
fi
grep -q 'versorConfig\.cmake:[0-9]* (find_dependency)' "$scratch/configure-all-only-glm.log" ||
    fail "find_package(versor) failed where only GLM is visible, but not for want of its dependencies: $(tail -20 "$scratch/configure-all-only-glm.log")"
cmake -S "$quat_source" -B "$scratch/build-quat" -DCMAKE_BUILD_TYPE=Release "${only_glm[@]}" \
    >"$scratch/configure-quat.log" 2>&1 ||
    fail "configuring a project that asks for COMPONENTS quat alone: $(tail -20 "$scratch/configure-quat.log")"
cmake --build "$scratch/build-quat" >"$scratch/build-quat.log" 2>&1 || fail "building the quat-only project: $(tail -30 "$scratch/build-quat.log")"
out=$("$scratch/build-quat/downstream_quat")
[ "$out" = "x turned a quarter about z: 0 1 0" ] || fail "the quat-only program printed '$out'"
echo "find_package test: COMPONENTS quat needs GLM alone and prints: $out"

# versor inside another project's tree: configure only (the parent checks
# what versor left in its scope), then no install rule of versor's.
parent_source=$(dirname "$source")/parent
cmake -S "$parent_source" -B "$scratch/build-parent" -DVERSOR_SOURCE="$versor_source" >"$scratch/configure-parent.log" 2>&1 ||
    fail "versor as a subproject: $(grep -A3 'CMake Error' "$scratch/configure-parent.log" | head -20)"
if grep -q "versor" "$scratch/build-parent/versor/cmake_install.cmake" 2>/dev/null &&
   grep -q "bin/versor\|lib/versor\|versorTargets" "$scratch/build-parent/versor/cmake_install.cmake"; then
    fail "versor added install rules to the parent project"
fi
[ -z "$(ctest --test-dir "$scratch/build-parent" -N | grep -E '^ *Test +#')" ] || fail "versor added tests to the parent project"
echo "find_package test: as a subproject versor leaves the build type, tests and install rules to its parent"
