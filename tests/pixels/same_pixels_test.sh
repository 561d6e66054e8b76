#!/usr/bin/env bash
# The renderer's lane loops have a baseline and an AVX-512 copy (src/render/wide_lanes.hpp),
# and the program picks one by the machine it runs on. Both must make the same pixels:
# every shipped scene, plus motion blur and alpha, rendered by `quatray` and by
# `quatray_baseline` (baseline copy only) must give byte-identical PNGs.
#   same_pixels_test.sh QUATRAY QUATRAY_BASELINE SOURCE_DIR
set -euo pipefail
wide=$1 baseline=$2 source=$3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
if ! grep -qw avx512f /proc/cpuinfo; then
  echo "no AVX-512 here: both programs run the baseline copy (checked anyway)"
fi
cat > "$work/blur.yaml" <<'SCENE'
output: {width: 160, height: 90, samples: 4}
animation: {duration: 1, fps: 24}
camera: {position: [0, 2, 6], look_at: [0, 0.5, 0], fov: 45, shutter: 0.5}
lights: [{type: directional, direction: [-1, -2, -1]}, {type: point, position: [2, 4, 2], intensity: 20}]
materials:
  check: {color: [0.9, 0.5, 0.2], color2: [0.2, 0.3, 0.8], pattern: checker, scale: 4, specular: 0.4}
  mirror: {color: [0.8, 0.8, 0.8], reflect: 0.5}
shapes: {ring: {type: torus, major: 1, minor: 0.25, segments: [48, 24]}}
nodes:
  - {name: floor, shape: plane, material: mirror, scale: 6}
  - name: spinner
    shape: ring
    material: check
    translate: [0, 1, 0]
    animate: {spin: {axis: [1, 1, 0], speed: 3600}}
SCENE
compare() {  # name, render options...
  local name=$1; shift
  "$wide" render "$@" -o "$work/$name.wide.png" 2>/dev/null
  "$baseline" render "$@" -o "$work/$name.baseline.png" 2>/dev/null
  if ! cmp -s "$work/$name.wide.png" "$work/$name.baseline.png"; then
    echo "FAIL $name: the two copies of the lane loops made different pixels" >&2
    "$wide" compare "$work/$name.wide.png" "$work/$name.baseline.png" --fail 0 >&2 || true
    return 1
  fi
  echo "same $name"
}
status=0
for scene in "$source"/scenes/*.yaml "$source"/scenes/lectures/*.yaml; do
  name=$(basename "$(dirname "$scene")")-$(basename "$scene" .yaml)
  compare "$name" "$scene" --width 240 --height 136 --samples 4 || status=1
done
compare blur "$work/blur.yaml" --frame 3 || status=1
compare blur-alpha "$work/blur.yaml" --frame 3 --alpha || status=1
exit $status
