#!/usr/bin/env bash
# quatray installed: `cmake --install BUILD --prefix P` into a temporary prefix, then, with
# the build tree out of the program's reach (a private mount namespace lays an empty
# folder over it), the installed quatray renders a PNG and, through the installed
# OpenImageIO module, an EXR from another directory, and every installed piece is there.
#   install_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/quatray bin/quatray-farm lib/quatray/libquatray_oiio.so \
  share/quatray/scenes/showcase.yaml share/quatray/scenes/lectures/sandwich.yaml \
  share/quatray/scenes/models/arm.gltf share/quatray/slurm/render-shard.sbatch \
  share/quatray/slurm/assemble.sbatch share/doc/quatray/scene-format.md \
  share/doc/quatray/LICENSE share/man/man1/quatray.1 share/bash-completion/completions/quatray; do
  [ -e "$prefix/$f" ] || { echo "install_test: $f was not installed" >&2; exit 1; }
done

# Without the build tree: in a private mount namespace an empty folder is laid over it
# (root may unshare one; others map themselves to root in a user namespace first).
# Where no namespace can be had (a chroot, whose / is no mount point), the same runs
# with the build tree in place, and the module's path that --version reports shows the
# installed one was used.
mkdir -p "$work/empty" "$work/elsewhere"
cat >"$work/run.sh" <<SCRIPT
set -euo pipefail
[ "\${HIDE_BUILD:-0}" = 0 ] || { mount --bind "$work/empty" "$build" && [ -z "\$(ls -A "$build")" ]; }
cd "$work/elsewhere"
export PATH="$prefix/bin:\$PATH"
unset QUATRAY_OIIO_MODULE
quatray --version | tee version.txt
quatray render "$prefix/share/quatray/scenes/showcase.yaml" --width 96 --height 54 --samples 1 -o still.png
quatray render "$prefix/share/quatray/scenes/showcase.yaml" --width 96 --height 54 --samples 1 -o still.exr
[ "\$(head -c 4 still.exr | od -An -tx1 | tr -d ' ')" = 762f3101 ]   # OpenEXR's magic number
quatray compare still.exr still.exr   # read back through the module
quatray-farm submit "$prefix/share/quatray/scenes/showcase.yaml" --tasks 2 --dry-run > farm.txt
grep -q "$prefix/share/quatray/slurm/render-shard.sbatch" farm.txt
man -l "$prefix/share/man/man1/quatray.1" >/dev/null 2>&1 || [ ! -x /usr/bin/man ]
SCRIPT
hide=(unshare --mount)
[ "$(id -u)" -eq 0 ] || hide=(unshare --mount --map-root-user)
if "${hide[@]}" true 2>/dev/null; then
  HIDE_BUILD=1 "${hide[@]}" bash "$work/run.sh"
  how="with the build tree hidden"
else
  bash "$work/run.sh"
  how="(no mount namespace here: the build tree stayed, the module path shows it was not used)"
fi
grep -q "^OpenImageIO: 2\..* (through $(realpath "$prefix")/lib/quatray/libquatray_oiio.so)" \
  "$work/elsewhere/version.txt" || { echo "install_test: the installed module was not the one used" >&2; exit 1; }
echo "install_test: the installed quatray rendered a PNG and an EXR $how"
