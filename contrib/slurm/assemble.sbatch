#!/usr/bin/env bash
# The job after a quatray render array (sbatch --dependency=afterok:ARRAY_JOB): checks
# that every frame exists and reads back whole, then makes the GIF and, when ffmpeg is
# installed on the node, the MP4 (quatray assemble). It renders nothing: a missing or
# broken frame fails this job and names the shards to render again.
#SBATCH --job-name=quatray-assemble
#SBATCH --cpus-per-task=1
set -uo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --dependency=afterok:JOB $0 SHARDS SCENE [quatray assemble options]" >&2
  exit 2
fi
shards=$1
scene=$2
shift 2
# quatray-farm --setup: loading modules and the like, on the node the job runs on.
if [ -n "${QUATRAY_FARM_SETUP:-}" ]; then
  eval "$QUATRAY_FARM_SETUP" || { echo "quatray-farm: setup failed: $QUATRAY_FARM_SETUP" >&2; exit 1; }
fi
quatray=${QUATRAY:-quatray}
log() { echo "quatray-farm: $(date -u +%FT%TZ) assemble job ${SLURM_JOB_ID:-?}: $*"; }

log "started at $(date +%s.%N) on $(hostname): $quatray assemble $scene --shards $shards $*"
"$quatray" assemble "$scene" --shards "$shards" "$@"
status=$?
log "finished at $(date +%s.%N), exit status $status"
exit "$status"
