#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` in the build tree makes quatray_<version>_amd64.deb
# with the program, the module, scenes, man page and completion under /usr, and Depends
# from dpkg-shlibdeps (run-time libraries, no -dev package).
#   deb_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
command -v dpkg-shlibdeps >/dev/null || { echo "deb_test: dpkg-dev is not installed" >&2; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work" >"$work/cpack.log") || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/quatray_*_amd64.deb)
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/quatray ./usr/bin/quatray-farm ./usr/lib/quatray/libquatray_oiio.so \
  ./usr/share/quatray/scenes/showcase.yaml ./usr/share/man/man1/quatray.1 \
  ./usr/share/bash-completion/completions/quatray ./usr/share/doc/quatray/LICENSE; do
  grep -q " $f\$" <<<"$contents" || { echo "deb_test: $f is not in $(basename "$deb")" >&2; exit 1; }
done
# The Python module, when this build made it (configure says whether it did).
if [ -d "$build/python/quatray" ]; then
  for f in ./usr/lib/python3/dist-packages/quatray/__init__.py \
    "./usr/lib/python3/dist-packages/quatray/$(cd "$build/python/quatray" && ls _quatray*.so)"; do
    grep -q " $f\$" <<<"$contents" || { echo "deb_test: $f is not in $(basename "$deb")" >&2; exit 1; }
  done
  dpkg-deb -f "$deb" Recommends | grep -q python3-numpy ||
    { echo "deb_test: Recommends lacks python3-numpy" >&2; exit 1; }
fi
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libembree3-3 libopenimageio2.4 libtbb12 libyaml-0-2 libpango-1.0-0 fonts-dejavu-extra; do
  grep -q "$lib" <<<"$depends" || { echo "deb_test: Depends lacks $lib" >&2; exit 1; }
done
! grep -q -- "-dev" <<<"$depends" || { echo "deb_test: Depends names a -dev package" >&2; exit 1; }
echo "deb_test: $(basename "$deb") is complete"
