#!/usr/bin/env bash
# A Slurm job array over a voxflow batch manifest: each array task renders
# every STRIDE-th job (--index TASK:STRIDE), so an array of STRIDE tasks
# renders the whole manifest once, STRIDE tasks at a time at most as the %
# limit allows. Resubmitting renders only what is missing or failed (the
# summary's "skipped" jobs are untouched).
#
#   sbatch --array=0-9%4 scripts/slurm/batch.sbatch cohort.json renders
#
# Every task rewrites renders/summary.json under a lock, so the summary
# lists every task's jobs. Each task runs --jobs $SLURM_CPUS_PER_TASK jobs at
# once when it has more than one CPU.
#SBATCH --job-name=voxflow-batch
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=01:00:00
#SBATCH --output=voxflow-batch-%A_%a.log
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 MANIFEST OUT_DIR" >&2
  exit 2
fi
manifest="$1"
out="$2"
: "${SLURM_ARRAY_TASK_ID:?submit as an array: sbatch --array=0-9 $0 MANIFEST OUT_DIR}"
# The array's task count is the stride, whatever the first id.
stride="${SLURM_ARRAY_TASK_COUNT:-1}"
task=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "${VOXFLOW:-voxflow}" batch "$manifest" --out "$out" --index "$task:$stride" --jobs "${SLURM_CPUS_PER_TASK:-1}"
