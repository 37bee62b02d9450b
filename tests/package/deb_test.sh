#!/bin/bash
# The .deb: CPack builds versor_<version>_amd64.deb from this build, its
# Depends name the shared libraries versor and its image plugin link and the GL
# libraries it opens, and the package unpacked
# into a scratch root runs: `versor --version`, then a frame rendered.
# usage: deb_test.sh BUILD_DIR VERSION SCRATCH
set -euo pipefail
build=$1 version=$2 scratch=$3
fail() { echo "deb test: FAILED: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch" >"$scratch/cpack.log" 2>&1 || fail "cpack: $(tail -20 "$scratch/cpack.log")"
deb="$scratch/versor_${version}_amd64.deb"
[ -f "$deb" ] || fail "no $deb: $(ls "$scratch")"
depends=$(dpkg-deb -f "$deb" Depends)
for library in libosmesa6 libopenimageio2.4 libxxhash0 libc6; do
    case ", $depends," in *", $library "* | *", $library,"*) ;; *) fail "Depends lacks $library: $depends" ;; esac
done
contents=$(dpkg-deb -c "$deb")
grep -q '\./usr/lib/cmake/versor/versorConfig.cmake$' <<<"$contents" || fail "the package lacks the CMake package"
grep -q '\./usr/lib/versor/versor-imaging.so$' <<<"$contents" || fail "the package lacks the image plugin"
dpkg -x "$deb" "$scratch/root"
"$scratch/root/usr/bin/versor" --version | grep -qx "versor $version" || fail "the unpacked versor does not say its version"
"$scratch/root/usr/bin/versor" render --demo --frame 0 --size 32x24 -q -o "$scratch/frames" || fail "the unpacked versor cannot render"
[ -s "$scratch/frames/frame_0000.png" ] || fail "the unpacked versor wrote no frame"
echo "deb test: $(basename "$deb") unpacked runs; Depends: $depends"
