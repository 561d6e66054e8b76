#!/usr/bin/env bash
# quatray against POV-Ray on the same picture: N tori from one CSV of instances,
# whole process, 2 threads. POV-Ray traces about 5 camera rays a pixel (+A0.0 +AM1:
# every pixel plus its corners), quatray 4.
#   bench/povray-compare.sh [N ...]          (default 1000 100000)
# Each command runs REPEAT times (default 3); the line shows the median time and the
# largest peak memory. Needs Debian's povray (apt-get install povray).
set -euo pipefail
build=${BUILD:-build/release}
counts=("$@"); [ ${#counts[@]} -gt 0 ] || counts=(1000 100000)
command -v povray >/dev/null || { echo "povray is not installed (apt-get install povray)" >&2; exit 1; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
repeat=${REPEAT:-3}
timed() {  # label, command...: whole-process wall time (median) and peak memory (largest)
  local label=$1; shift
  : > "$work/times"
  for _ in $(seq "$repeat"); do
    /usr/bin/time -f "%e %M" -o "$work/time" "$@" >/dev/null 2>"$work/log" || { cat "$work/log" >&2; return 1; }
    cat "$work/time" >> "$work/times"
  done
  local seconds kib
  seconds=$(cut -d' ' -f1 "$work/times" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
  kib=$(cut -d' ' -f2 "$work/times" | sort -n | tail -1)
  printf '%-26s %8.2f s %8.0f MiB   (median of %d)\n' "$label" "$seconds" "$((kib / 1024))" "$repeat"
}
for n in "${counts[@]}"; do
  "$build/bench/quatray_bench" --instances "$n" "$work/$n"
  echo "# N = $n"
  timed "quatray (instances CSV)" "$build/src/quatray" render "$work/$n/quatray.yaml" -o "$work/$n/quatray.png"
  for kind in native mesh; do
    timed "povray $kind" povray +W1280 +H720 +A0.0 +AM1 +R1 +WT2 -D +FN "+I$work/$n/$kind.pov" "+O$work/$n/$kind.png"
  done
done
