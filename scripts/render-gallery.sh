#!/usr/bin/env bash
# Renders the lecture gallery (scenes/lectures) into out/gallery, in English and in
# Ukrainian (NAME.png and NAME.uk.png): a PNG still and a PDF page (for slides: the
# labels as vector text) of each scene, and an animated GIF of each scene that moves.
#
#   scripts/render-gallery.sh            stills and PDF pages full size (960x540, 16 samples),
#                                        GIFs 640x360 at 4 samples, into out/gallery/
#   scripts/render-gallery.sh --docs     the small versions docs/gallery.md shows, into
#                                        docs/images/ (PNG and GIF 640 wide, so that the
#                                        labels, 24 px and more at 960, stay 16 px and more;
#                                        no PDFs)
#
# GIFs are 640 wide in both: a GIF's 256 colours gain nothing from more pixels or
# samples, and the animations are most of the time (about 1 200 frames in all).
#
# Needs a build (cmake --preset release && cmake --build --preset release).
set -euo pipefail
cd "$(dirname "$0")/.."
quatray=${QUATRAY:-build/release/src/quatray}
[ -x "$quatray" ] || { echo "render-gallery: no $quatray; build first" >&2; exit 1; }

out=out/gallery still_size=() gif_size=(--width 640 --height 360 --samples 4) pdf=1
if [ "${1:-}" = "--docs" ]; then
  out=docs/images still_size=(--width 640 --height 360) gif_size=(--width 640 --height 360 --samples 3) pdf=0
fi
mkdir -p "$out"

start=$SECONDS
for scene in scenes/lectures/*.yaml; do
  name=$(basename "$scene" .yaml)
  for lang in en uk; do
    suffix=$([ "$lang" = en ] && echo "" || echo ".$lang")
    "$quatray" render "$scene" --lang "$lang" -o "$out/$name$suffix.png" "${still_size[@]}"
    if [ "$pdf" = 1 ]; then
      "$quatray" render "$scene" --lang "$lang" -o "$out/$name$suffix.pdf" "${still_size[@]}"
    fi
    if grep -q '^animation:' "$scene"; then
      "$quatray" animate "$scene" --lang "$lang" -o "$out/$name$suffix.gif" "${gif_size[@]}"
    fi
  done
done
echo "render-gallery: $(ls "$out"/*.png | wc -l) stills, $(ls "$out"/*.gif 2>/dev/null | wc -l)" \
     "animations and $(ls "$out"/*.pdf 2>/dev/null | wc -l) PDF pages in $out/ ($((SECONDS - start)) s)"
