#!/usr/bin/env bash
# Renders the lecture gallery (scenes/lectures) into out/gallery: a PNG still of each
# scene at its own size and quality, and an animated GIF of each scene that moves.
#
#   scripts/render-gallery.sh            full size (960x540; GIFs at 8 samples), into out/gallery/
#   scripts/render-gallery.sh --docs     the small versions docs/gallery.md shows,
#                                        into docs/images/ (PNG 640 wide, GIF 480 wide)
#
# Needs a build (cmake --preset release && cmake --build --preset release).
set -euo pipefail
cd "$(dirname "$0")/.."
quatray=${QUATRAY:-build/release/src/quatray}
[ -x "$quatray" ] || { echo "render-gallery: no $quatray; build first" >&2; exit 1; }

out=out/gallery still_size=() gif_size=(--samples 8)
if [ "${1:-}" = "--docs" ]; then
  out=docs/images still_size=(--width 640 --height 360) gif_size=(--width 480 --height 270 --samples 6)
fi
mkdir -p "$out"

start=$SECONDS
for scene in scenes/lectures/*.yaml; do
  name=$(basename "$scene" .yaml)
  "$quatray" render "$scene" -o "$out/$name.png" "${still_size[@]}"
  if grep -q '^animation:' "$scene"; then
    "$quatray" animate "$scene" -o "$out/$name.gif" "${gif_size[@]}"
  fi
done
echo "render-gallery: $(ls "$out"/*.png | wc -l) stills and $(ls "$out"/*.gif 2>/dev/null | wc -l)" \
     "animations in $out/ ($((SECONDS - start)) s)"
