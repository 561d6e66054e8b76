#!/usr/bin/env bash
# Server-side latency of quatray serve's /render.png: request to last byte, as curl sees
# it, for a scene at a size and sample count, over N requests each at another moment (a
# drag of the time slider: serve keeps the scene loaded and re-poses it). Prints the
# median, the 90th and the 95th percentile in seconds.
#   bench/serve_latency.sh [QUATRAY] [SCENE] [WIDTH] [HEIGHT] [SAMPLES] [N]
set -euo pipefail
quatray=${1:-build/release/src/quatray}
scene=${2:-scenes/lectures/sandwich.yaml}
width=${3:-640} height=${4:-360} samples=${5:-4} n=${6:-20}
out=$(mktemp)
"$quatray" serve "$scene" --port 0 >"$out" 2>/dev/null &
pid=$!
trap 'kill -TERM $pid 2>/dev/null; wait $pid 2>/dev/null; rm -f "$out"' EXIT
for _ in $(seq 1 300); do [ -s "$out" ] && break; sleep 0.05; done
url=$(head -1 "$out")
curl -s -o /dev/null "${url}render.png?width=$width&height=$height&samples=$samples"  # warm-up
for i in $(seq 1 "$n"); do
  curl -s -o /dev/null -w '%{time_total}\n' \
    "${url}render.png?t=$(awk "BEGIN {print $i / 10}")&width=$width&height=$height&samples=$samples"
done | sort -n | awk -v scene="$scene" -v size="${width}x${height}x${samples}" '
  { t[NR] = $1 }
  END {
    median = NR % 2 ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2
    p90 = t[int(NR * 0.90 + 0.999)]
    p95 = t[int(NR * 0.95 + 0.999)]
    printf "%s %s spp: median %.3f s, p90 %.3f s, p95 %.3f s over %d requests\n", scene, size,
      median, p90, p95, NR
  }'
