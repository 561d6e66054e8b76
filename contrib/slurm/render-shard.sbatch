#!/usr/bin/env bash
# One task of a quatray render array: the frames f with f mod SHARDS = the task's
# index. Submitted by quatray-farm (sbatch --array=0-(SHARDS-1) render-shard.sbatch
# SHARDS SCENE [animate options]); runs in the folder it was submitted from.
#
# Resumable: frames already on disk are kept (--skip-existing), and each frame file
# appears whole or not at all, so a cancelled, pre-empted or failed task loses at most
# the frame it was drawing. Run the same submission again to finish.
#SBATCH --job-name=quatray-render
#SBATCH --cpus-per-task=1
set -uo pipefail

if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=0-(SHARDS-1) $0 SHARDS SCENE [quatray animate options]" >&2
  exit 2
fi
shards=$1
scene=$2
shift 2
# quatray-farm --setup: loading modules and the like, on the node the job runs on.
# (Written out in each job script: Slurm runs a copy from its spool folder, where no
# file kept beside the script can be found.)
if [ -n "${QUATRAY_FARM_SETUP:-}" ]; then
  eval "$QUATRAY_FARM_SETUP" || { echo "quatray-farm: setup failed: $QUATRAY_FARM_SETUP" >&2; exit 1; }
fi
quatray=${QUATRAY:-quatray}
index=$SLURM_ARRAY_TASK_ID
threads=${SLURM_CPUS_PER_TASK:-1}
now() { date +%s.%N; }
log() { echo "quatray-farm: $(date -u +%FT%TZ) task $index/$shards of job ${SLURM_ARRAY_JOB_ID:-?}: $*"; }

# Slurm sends SIGTERM on scancel, pre-emption or the time limit: quatray stops between
# tiles and exits 143 with its finished frames kept. With a trap set, the shell waits
# for quatray to finish before it runs the trap, so the log gets the real exit status.
trap 'log "asked to stop (SIGTERM)"' TERM

started=$(now)
log "started at $started on $(hostname) with $threads thread(s): $quatray animate $scene --shard $index/$shards --skip-existing $*"
"$quatray" animate "$scene" --shard "$index/$shards" --skip-existing --threads "$threads" "$@"
status=$?
finished=$(now)
log "finished at $finished, exit status $status, $(awk -v a="$started" -v b="$finished" 'BEGIN { printf "%.2f", b - a }') s"
exit "$status"
