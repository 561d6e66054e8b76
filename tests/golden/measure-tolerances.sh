#!/usr/bin/env bash
# Measures how much renders of the shipped scenes differ between runs, thread
# counts and Embree's instruction sets, at the golden size and at full size.
# Prints one line per comparison; tests/golden/README.md records the results.
#   tests/golden/measure-tolerances.sh [build/release/src/quatray]
set -euo pipefail
quatray=${1:-build/release/src/quatray}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
zero="--fail 0 --warn 0 --hard-fail 1 --fail-percent 100"
summary() { sed -n 's/^\(PASS\|FAIL\)  //p' | sed 's/; see.*//'; }

echo "# golden size (quatray check defaults), reference: default ISA, all threads"
"$quatray" check --golden "$work/ref" --out "$work/o" --update >/dev/null
for variant in "--threads 1" "--threads 2" "--isa avx2" "--isa sse4.2" "--isa sse2"; do
  echo "## $variant"
  "$quatray" check --golden "$work/ref" --out "$work/o" $variant $zero | summary
done

echo "# full size (each scene's output settings), frame 0"
for scene in scenes/*.yaml; do
  name=$(basename "$scene" .yaml)
  "$quatray" render "$scene" -o "$work/$name.ref.png" 2>/dev/null
  for isa in avx2 sse4.2; do
    "$quatray" render "$scene" --isa "$isa" -o "$work/$name.$isa.png" 2>/dev/null
    printf '%s %s: ' "$name" "$isa"
    "$quatray" compare "$work/$name.ref.png" "$work/$name.$isa.png" $zero | grep -E "worst|pixels" | tr -s ' ' | tr '\n' ' '
    echo
  done
done
