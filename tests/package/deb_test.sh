#!/bin/bash
# The .deb: CPack builds versor_<version>_amd64.deb from this build, its
# Depends name the shared libraries versor and its image plugin link and the GL
# libraries it opens, and the package unpacked
# into a scratch root runs: `versor --version`, then a frame rendered.
# BACKENDS is the build's GL backends ("egl;osmesa", "egl", ...): the package
# depends on each one's libraries and on no other's (a build for Mesa 25.1
# and later, with EGL alone, must not ask for an OSMesa that is gone).
# PYTHON is the python3 the build's module is for, or "" in a build without it:
# the module is then in usr/lib/python3/dist-packages, where Debian's python3
# finds it, and imported from the unpacked root alone it renders
# (python_module_test.py); without it the package has no Python files.
# usage: deb_test.sh BUILD_DIR VERSION SCRATCH BACKENDS PYTHON
set -euo pipefail
build=$1 version=$2 scratch=$3 backends=";$4;" python=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "deb test: FAILED: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch" >"$scratch/cpack.log" 2>&1 || fail "cpack: $(tail -20 "$scratch/cpack.log")"
deb="$scratch/versor_${version}_amd64.deb"
[ -f "$deb" ] || fail "no $deb: $(ls "$scratch")"
depends=$(dpkg-deb -f "$deb" Depends)
has() { case ", $depends," in *", $1 "* | *", $1,"*) return 0 ;; *) return 1 ;; esac; }
wanted=(libopenimageio2.4 libxxhash0 libc6) unwanted=()
case "$backends" in *";egl;"*) wanted+=(libegl1 libegl-mesa0 libgl1-mesa-dri) ;; *) unwanted+=(libegl1) ;; esac
case "$backends" in *";osmesa;"*) wanted+=(libosmesa6) ;; *) unwanted+=(libosmesa6) ;; esac
for library in "${wanted[@]}"; do has "$library" || fail "Depends lacks $library: $depends"; done
for library in "${unwanted[@]}"; do ! has "$library" || fail "Depends names $library, a backend this build lacks: $depends"; done
contents=$(dpkg-deb -c "$deb")
grep -q '\./usr/lib/cmake/versor/versorConfig.cmake$' <<<"$contents" || fail "the package lacks the CMake package"
grep -q '\./usr/lib/versor/versor-imaging.so$' <<<"$contents" || fail "the package lacks the image plugin"
dpkg -x "$deb" "$scratch/root"
"$scratch/root/usr/bin/versor" --version | grep -qx "versor $version" || fail "the unpacked versor does not say its version"
"$scratch/root/usr/bin/versor" render --demo --frame 0 --size 32x24 -q -o "$scratch/frames" || fail "the unpacked versor cannot render"
[ -s "$scratch/frames/frame_0000.png" ] || fail "the unpacked versor wrote no frame"
for recipe in slurm/versor-render.sbatch kubernetes/Containerfile kubernetes/versor-render-job.yaml github-action/action.yml; do
    grep -q "\./usr/share/versor/$recipe$" <<<"$contents" || fail "the package lacks usr/share/versor/$recipe"
done
site=usr/lib/python3/dist-packages
if [ -n "$python" ]; then
    grep -q "\./$site/versor/_versor\.cpython-[0-9]*-.*\.so$" <<<"$contents" || fail "the package lacks the compiled Python module"
    grep -q "\./$site/versor/__init__\.py$" <<<"$contents" || fail "the package lacks versor/__init__.py"
    recommends=$(dpkg-deb -f "$deb" Recommends)
    minor=$("$python" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
    grep -q "python3 (>= $minor)" <<<"$recommends" || fail "Recommends lacks python3 (>= $minor): $recommends"
    PYTHONPATH="$scratch/root/$site" "$python" "$here/python_module_test.py" "$scratch/root/$site" \
        "$scratch/root/usr/bin/versor" "$here/../../scenes/two-turns.toml" "$here/../../python/versor" "$scratch/python" ||
        fail "the unpacked Python module"
else
    ! grep -q "python3" <<<"$contents" || fail "a build without the Python module packaged Python files"
fi
echo "deb test: $(basename "$deb") unpacked runs; Depends: $depends"
