#!/bin/bash
# make demo on a fresh machine: it installs scripts/deps/build.txt alone, and
# its configure succeeds with every package outside that list out of reach
# (doctest, Google Benchmark, Python, pybind11: CMAKE_DISABLE_FIND_PACKAGE_<name>;
# OpenImageIO, of images.txt: a pkg-config that cannot find it), so the image
# plugin's, test, fuzzing, packaging and benchmark lists are not needed to draw
# the demo; while the full build's configure, without OpenImageIO, fails
# naming it. The commands are the ones the Makefile runs (make -n), not a copy.
# usage: demo_deps_test.sh SOURCE_DIR SCRATCH
set -euo pipefail
source=$1 scratch=$2
fail() { echo "demo deps test: FAILED: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
# (A command the Makefile continues over lines with a backslash is joined into one.)
plan=$(make -s -n -C "$source" --no-print-directory demo DEMO_BUILD="$scratch/build-demo" DEMO_OUT="$scratch/out" JOBS=1 |
  sed -e ':joined' -e '/\\$/{N;s/\\\n//;b joined}')

# Which lists it installs: exactly build.
installs=$(grep -E '^scripts/install-deps( |$)' <<<"$plan") || fail "make demo runs no scripts/install-deps: $plan"
[ "$installs" = "scripts/install-deps build" ] || fail "make demo installs more than the build list: $installs"
for other in images tests fuzzing packaging bench; do
  [ -s "$source/scripts/deps/$other.txt" ] || fail "no scripts/deps/$other.txt"
done

# OpenImageIO is in images.txt, which the full build installs, and in no list make demo installs.
package_list() { sed -e 's/#.*//' -e 's/[[:space:]]//g' "$source/scripts/deps/$1.txt" | grep -v '^$'; }
package_list images | grep -qx libopenimageio-dev || fail "scripts/deps/images.txt does not list libopenimageio-dev"
if package_list build | grep -qx libopenimageio-dev; then fail "scripts/deps/build.txt lists libopenimageio-dev"; fi
grep -qE '^	@scripts/install-deps build images tests packaging bench$' "$source/Makefile" ||
  fail "make build does not install images.txt: $(grep -E 'install-deps' "$source/Makefile")"

# A pkg-config that finds everything but OpenImageIO, as on a machine without images.txt.
mkdir -p "$scratch/bin"
cat >"$scratch/bin/pkg-config" <<'WRAPPER'
#!/bin/bash
for argument in "$@"; do [[ $argument == *OpenImageIO* ]] && exit 1; done
exec /usr/bin/pkg-config "$@"
WRAPPER
chmod +x "$scratch/bin/pkg-config"
without_oiio="-DPKG_CONFIG_EXECUTABLE=$scratch/bin/pkg-config"

# Its configure, with the packages of the other lists that CMake looks for made unfindable.
configure=$(grep -E '^cmake -S \. -B ' <<<"$plan") || fail "make demo configures nothing: $plan"
configure=${configure% >/dev/null}
(cd "$source" && eval "$configure -DCMAKE_DISABLE_FIND_PACKAGE_doctest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Python3=ON -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON $without_oiio") >"$scratch/configure.log" 2>&1 ||
  fail "make demo's configure needs a package outside scripts/deps/build.txt: $(tail -15 "$scratch/configure.log")"
if cmake --build "$scratch/build-demo" --target help | grep -q versor_imaging_plugin; then
  fail "make demo's build folder has the image plugin's target"
fi
# It is built from scratch, so CLI11 is precompiled for the command's files.
grep -qs 'cmake_pch.hxx' "$scratch/build-demo/cli/CMakeFiles/versor_command.dir/flags.make" ||
  fail "make demo's build does not precompile CLI11 for the command"

# The full build without OpenImageIO stops at configure, naming it.
status=0
(cd "$source" && cmake -S . -B "$scratch/build-full" -DCMAKE_BUILD_TYPE=Release "$without_oiio") >"$scratch/full.log" 2>&1 ||
  status=$?
[ "$status" != 0 ] || fail "the full build configured without OpenImageIO"
grep -q "OpenImageIO" "$scratch/full.log" || fail "the full build's configure does not name OpenImageIO: $(tail -15 "$scratch/full.log")"

# It builds the command alone, and says where the frames went.
grep -qE -- '--target versor$' <<<"$plan" || fail "make demo builds more than versor: $plan"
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
