#!/usr/bin/env bash
# A Slurm job array running `gaitkin batch` over a manifest in shards (docs/batch.md):
#
#   sbatch --array=1-8 examples/batch/slurm_batch.sh MANIFEST.csv OUTDIR [gaitkin batch options]
#
# Task I of N (SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT) runs shard I/N into
# OUTDIR/shard_I.sqlite with the CPUs Slurm gave it. When the array has finished:
#
#   gaitkin batch merge OUTDIR/shard_*.sqlite -o results.sqlite
#
# A task that is killed (time limit, preemption) leaves its shard with the trials it finished;
# resubmitting the array finishes the rest. GAITKIN (default: gaitkin on PATH) is the command.
#SBATCH --job-name=gaitkin-batch
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N $0 MANIFEST.csv OUTDIR [gaitkin batch options]" >&2
  exit 2
fi
manifest=$1 outdir=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run this script with sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}
mkdir -p "$outdir"
exec "${GAITKIN:-gaitkin}" batch "$manifest" --shard "$SLURM_ARRAY_TASK_ID/$count" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" -o "$outdir/shard_$SLURM_ARRAY_TASK_ID.sqlite" "$@"
