#!/usr/bin/env bash
# The render farm on a real Slurm: a single-node cluster started on this machine
# (contrib/slurm/local-cluster.sh: munged, slurmctld and slurmd, state in a temporary
# folder, free ports), then quatray-farm's jobs checked against a single-machine run.
#
#   slurm_farm_test.sh QUATRAY SOURCE_DIR
#
# 1. A 4-task array for a small animation: every frame written exactly once (each
#    task's log names the frames it rendered), the frames equal `quatray animate` of
#    the same scene pixel for pixel, the assembly job started after the last task ended
#    and made a GIF and an MP4 of every frame.
# 2. One task of a slower animation cancelled mid-way (scancel: SIGTERM, as on
#    pre-emption or a time limit): its finished frames stay, nothing partial is left,
#    Slurm cancels the assembly; the same submission again renders exactly the missing
#    frames (the finished ones are not touched) and assembles.
# The daemons are stopped by pid at the end, whatever happened.
# Needs root and Debian's slurm-wlm, munge and ffmpeg (scripts/install-deps.sh --tests).
set -euo pipefail

quatray=$(realpath "$1")
source_dir=$(realpath "$2")
farm=$source_dir/contrib/slurm/quatray-farm
cluster_script=$source_dir/contrib/slurm/local-cluster.sh
timeout_s=${QUATRAY_FARM_TIMEOUT:-300}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
say() { echo "--- [$SECONDS s] $*"; }

if [ "$(id -u)" -ne 0 ]; then
  if sudo -n true 2>/dev/null; then exec sudo -n "$0" "$@"; fi
  echo "SKIP: needs root (or password-less sudo) to run slurmd" >&2
  exit 77
fi
for tool in munged slurmctld slurmd sbatch scontrol ffprobe; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found: run scripts/install-deps.sh --tests (slurm-wlm, munge, ffmpeg)"
done

work=$(mktemp -d /tmp/quatray-farm-test.XXXXXX)
chmod 755 "$work" # munged wants every folder above its socket open to all
cleanup() {
  local status=$?
  "$cluster_script" stop "$work/cluster" || true
  if [ "$status" -eq 0 ]; then
    rm -rf "$work"
  else
    echo "the cluster's logs and the jobs' output are kept in $work" >&2
  fi
}
trap cleanup EXIT
say "starting a single-node Slurm cluster in $work/cluster"
cluster_environment=$("$cluster_script" start "$work/cluster")
eval "$cluster_environment"
export SLURM_CONF
cd "$work"
cp "$source_dir/scenes/solar-system.yaml" scene.yaml

# Polls until the jobs have left the queue; fails after timeout_s.
wait_for_jobs() {
  local jobs=$1 waited=0
  while squeue --noheader --jobs="$jobs" 2>/dev/null | grep -q .; do
    [ "$waited" -lt $((timeout_s * 10)) ] ||
      { squeue --jobs="$jobs" >&2; fail "jobs $jobs still queued after $timeout_s s"; }
    sleep 0.1
    waited=$((waited + 1))
  done
}

# The state Slurm gives a job, e.g. COMPLETED; one line per array task.
job_states() { scontrol show job "$1" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }

# The frames the render logs of job $1 say were rendered ("animate: frame N (...)").
rendered_frames() { cat "$2"/render_"$1"_*.log | sed -n 's/^animate: frame \([0-9]*\) (.*/\1/p' | sort -n; }

# Every frame of $1 equals the same frame in $2, pixel for pixel.
same_pixels() {
  local frame name
  for frame in "$1"/f_*.png; do
    name=$(basename "$frame")
    "$quatray" compare "$2/$name" "$frame" --fail 0 --hard-fail 0 --fail-percent 0 >/dev/null ||
      fail "$frame differs from the single-machine $2/$name"
  done
}

no_temporaries() {
  ! find "$1" -name '.*.tmp-*' | grep -q . || fail "temporary files left in $1: $(find "$1" -name '.*.tmp-*')"
}

frame_count() { find "$1" -name 'f_*.png' | wc -l; }

# --- 1. A 4-task array, then the assembly --------------------------------------------
small=(-o small/f_####.png --frames 0-23 --width 160 --height 90 --samples 4)
say "single-machine reference: quatray animate"
"$quatray" animate scene.yaml "${small[@]/small/reference-small}" 2>/dev/null
say "quatray-farm submit --tasks 4"
ids=$("$farm" submit scene.yaml --tasks 4 --quatray "$quatray" --logs logs-small --parsable "${small[@]}")
read -r render_job assemble_job <<<"$ids"
[ -n "$assemble_job" ] || fail "quatray-farm printed no assemble job id: $ids"
wait_for_jobs "$render_job,$assemble_job"
[ "$(job_states "$render_job" | sort -u)" = COMPLETED ] ||
  fail "array $render_job: $(job_states "$render_job" | tr '\n' ' ')"
[ "$(job_states "$render_job" | wc -l)" -eq 4 ] || fail "array $render_job did not have 4 tasks"
[ "$(job_states "$assemble_job")" = COMPLETED ] || fail "assembly job $assemble_job: $(job_states "$assemble_job")"

[ "$(rendered_frames "$render_job" logs-small)" = "$(seq 0 23)" ] ||
  fail "the tasks did not render frames 0-23 exactly once each: $(rendered_frames "$render_job" logs-small | tr '\n' ' ')"
[ "$(frame_count small)" -eq 24 ] || fail "expected 24 frame files, found $(frame_count small)"
same_pixels small reference-small
no_temporaries small
for task in 0 1 2 3; do
  grep -q "task $task/4 of job $render_job: finished at .*, exit status 0" \
    "logs-small/render_${render_job}_$task.log" || fail "task $task's log has no successful end"
done
last_task_end=$(cat logs-small/render_"$render_job"_*.log | sed -n 's/.* finished at \([0-9.]*\),.*/\1/p' | sort -n | tail -1)
assembly_start=$(sed -n 's/.* started at \([0-9.]*\) on .*/\1/p' "logs-small/assemble_$assemble_job.log")
awk -v a="$assembly_start" -v b="$last_task_end" 'BEGIN { exit !(a >= b) }' ||
  fail "the assembly started at $assembly_start, before the last task ended ($last_task_end)"
[ -s small/scene.gif ] && [ "$(head -c 6 small/scene.gif)" = GIF89a ] || fail "no GIF: $(cat "logs-small/assemble_$assemble_job.log")"
mp4_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 small/scene.mp4)
[ "$mp4_frames" = 24 ] || fail "the MP4 has $mp4_frames frames, not 24"
say "array of 4: every frame once, same pixels as one machine; assembly after the last task (GIF, MP4 of 24 frames)"

# --- 2. One task cancelled mid-way, then the same submission again ----------------------
slow=(-o slow/f_####.png --frames 0-47 --width 320 --height 180 --samples 64)
say "single-machine reference of the slower animation"
"$quatray" animate scene.yaml "${slow[@]/slow/reference-slow}" 2>/dev/null
ids=$("$farm" submit scene.yaml --tasks 4 --quatray "$quatray" --logs logs-slow --parsable "${slow[@]}")
read -r render_job assemble_job <<<"$ids"
victim=1
victim_log=logs-slow/render_${render_job}_$victim.log
waited=0
until [ -f "$victim_log" ] && [ "$(grep -c '^animate: frame' "$victim_log")" -ge 2 ]; do
  [ "$waited" -lt $((timeout_s * 10)) ] || fail "task $victim never got through two frames"
  sleep 0.1
  waited=$((waited + 1))
done
say "cancelling task ${render_job}_$victim after $(grep -c '^animate: frame' "$victim_log") of its 12 frames"
scancel "${render_job}_$victim"
wait_for_jobs "$render_job,$assemble_job"
[ "$(scontrol show job "${render_job}_$victim" | grep -o 'JobState=[A-Z]*')" = JobState=CANCELLED ] ||
  fail "task $victim: $(scontrol show job "${render_job}_$victim" | grep -o 'JobState=[A-Z]*')"
[ "$(job_states "$assemble_job")" = CANCELLED ] ||
  fail "the assembly should be cancelled with its dependency, is $(job_states "$assemble_job")"
[ ! -e "logs-slow/assemble_$assemble_job.log" ] || fail "the assembly ran although a task was cancelled"
grep -q "asked to stop (SIGTERM)" "$victim_log" || fail "task $victim's log does not say it was stopped"
grep -q "exit status 143" "$victim_log" || fail "quatray did not exit 143 on SIGTERM: $(tail -3 "$victim_log")"
no_temporaries slow
kept=$(frame_count slow)
[ "$kept" -lt 48 ] || fail "task $victim finished before it was cancelled: make the animation slower"
find slow -name 'f_*.png' -printf '%f %i %T@\n' | sort >kept-frames.txt
"$quatray" assemble scene.yaml "${slow[@]:0:8}" --check-only --shards 4 2>check.txt && fail "assemble --check-only passed with frames missing"
grep -q "render shards $victim/4 again" check.txt || fail "assemble did not name shard $victim: $(cat check.txt)"

say "resubmitting the same command ($kept of 48 frames are there)"
ids=$("$farm" submit scene.yaml --tasks 4 --quatray "$quatray" --logs logs-slow --parsable "${slow[@]}")
read -r render_job assemble_job <<<"$ids"
wait_for_jobs "$render_job,$assemble_job"
[ "$(job_states "$render_job" | sort -u)" = COMPLETED ] || fail "resumed array: $(job_states "$render_job" | tr '\n' ' ')"
[ "$(job_states "$assemble_job")" = COMPLETED ] || fail "resumed assembly: $(job_states "$assemble_job")"
missing=$(comm -23 <(seq 0 47 | awk '{ printf "f_%04d.png\n", $1 }' | sort) <(cut -d' ' -f1 kept-frames.txt))
[ "$(rendered_frames "$render_job" logs-slow | awk '{ printf "f_%04d.png\n", $1 }' | sort)" = "$missing" ] ||
  fail "the resumed run rendered $(rendered_frames "$render_job" logs-slow | tr '\n' ' ') instead of the missing $(echo "$missing" | tr '\n' ' ')"
while read -r name inode mtime; do
  [ "$(stat -c '%i' "slow/$name")" = "$inode" ] && [ "$(find "slow/$name" -printf '%T@')" = "$mtime" ] ||
    fail "slow/$name was written again although it was finished"
done <kept-frames.txt
[ "$(frame_count slow)" -eq 48 ] || fail "expected 48 frames after resuming, found $(frame_count slow)"
same_pixels slow reference-slow
no_temporaries slow
[ -s slow/scene.gif ] && [ -s slow/scene.mp4 ] || fail "the resumed assembly made no GIF and MP4"
say "cancelled task: $kept frames kept; the resubmission rendered exactly the $(echo "$missing" | wc -l) missing ones and assembled"
echo "PASS"
