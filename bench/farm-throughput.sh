#!/usr/bin/env bash
# Frames per second of one animation rendered on this machine's cores: by one
# `quatray animate` without Slurm, then through quatray-farm as 1 task using every
# core and as arrays of 2, 4 and 8 single-core tasks, on a throw-away single-node
# Slurm cluster (contrib/slurm/local-cluster.sh; needs root, slurm-wlm and munge).
# Then the cost of a task that has nothing left to render (all frames kept): what
# each task pays whatever its share (quatray's start, loading, building), and how
# long Slurm takes from submission to a task's start.
#
#   bench/farm-throughput.sh [QUATRAY] [FRAMES] [WIDTHxHEIGHT] [SAMPLES]
#   (defaults: build/release/src/quatray, 96 frames, 640x360, 16 samples)
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
quatray=$(realpath "${1:-$source_dir/build/release/src/quatray}")
frames=${2:-96}
size=${3:-640x360}
samples=${4:-16}
cores=$(nproc)
farm=$source_dir/contrib/slurm/quatray-farm
cluster=$source_dir/contrib/slurm/local-cluster.sh

work=$(mktemp -d /tmp/quatray-farm-bench.XXXXXX)
chmod 755 "$work"
trap '"$cluster" stop "$work/cluster"; rm -rf "$work"' EXIT
cluster_environment=$("$cluster" start "$work/cluster")
eval "$cluster_environment"
export SLURM_CONF
cd "$work"
cp "$source_dir/scenes/solar-system.yaml" scene.yaml
options=(--frames "0-$((frames - 1))" --width "${size%x*}" --height "${size#*x}" --samples "$samples")

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

wait_for() {
  while squeue --noheader --jobs="$1" 2>/dev/null | grep -q .; do sleep 0.05; done
  [ "$(scontrol show job "$1" | grep -o 'JobState=[A-Z]*' | sort -u)" = JobState=COMPLETED ] ||
    { echo "job $1 failed; logs in $work" >&2; exit 1; }
}

# Prints: seconds from submission to the last task's end, to the first task's start,
# and the mean seconds a task ran (its log's own figure).
farm_run() {
  local tasks=$1 cpus=$2 out=$3 submitted job
  submitted=$(now)
  job=$("$farm" submit scene.yaml --tasks "$tasks" --cpus-per-task "$cpus" --quatray "$quatray" \
    --no-assemble --parsable --logs "logs-$out" -o "$out/f_####.png" "${options[@]}")
  wait_for "$job"
  local starts ends
  starts=$(sed -n 's/.* started at \([0-9.]*\) on .*/\1/p' "logs-$out/render_${job}_"*.log | sort -n)
  ends=$(sed -n 's/.* finished at \([0-9.]*\),.*/\1/p' "logs-$out/render_${job}_"*.log | sort -n)
  echo "$(elapsed "$submitted" "$(tail -1 <<<"$ends")")" \
    "$(elapsed "$submitted" "$(head -1 <<<"$starts")")" \
    "$(sed -n 's/.* exit status 0, \([0-9.]*\) s$/\1/p' "logs-$out/render_${job}_"*.log |
      awk '{ s += $1 } END { printf "%.2f", s / NR }')"
}

printf '%s frames of scenes/solar-system.yaml at %s, %s samples per pixel, %s cores\n\n' \
  "$frames" "$size" "$samples" "$cores"
printf '| run | wall s | frames/s | speed-up | first task started after s | mean task s |\n'
printf '|---|---|---|---|---|---|\n'
start=$(now)
"$quatray" animate scene.yaml -o local/f_####.png "${options[@]}" --threads "$cores" 2>/dev/null
local_s=$(elapsed "$start" "$(now)")
fps() { awk -v n="$frames" -v s="$1" 'BEGIN { printf "%.2f", n / s }'; }
printf '| quatray animate, no Slurm, %s threads | %s | %s | 1.00 | - | - |\n' "$cores" "$local_s" "$(fps "$local_s")"
report() { # NAME WALL FIRST_START TASK_SECONDS
  printf '| %s | %s | %s | %s | %s | %s |\n' "$1" "$2" "$(fps "$2")" \
    "$(awk -v a="$local_s" -v b="$2" 'BEGIN { printf "%.2f", a / b }')" "$3" "$4"
}
# shellcheck disable=SC2046 # farm_run prints the three figures report takes
report "1 task x $cores cores" $(farm_run 1 "$cores" one)
for tasks in 2 4 8; do
  # shellcheck disable=SC2046
  report "$tasks tasks x 1 core" $(farm_run "$tasks" 1 "array$tasks")
done
# Every frame is there: the tasks only start, load, build and keep.
# shellcheck disable=SC2046
report "8 tasks x 1 core, all frames kept" $(farm_run 8 1 array8)
