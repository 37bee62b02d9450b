#!/bin/bash
# A Slurm array job that renders one versor scene on as many nodes as the
# array has tasks, every task one shard, all into one shared output folder.
#
#   sbatch --array=0-7 deploy/slurm/versor-render.sbatch SCENE OUTPUT [render options...]
#   (when every task has finished)  versor verify OUTPUT --scene SCENE
#
# A task that fails is retried (`scontrol requeue JOB_K`, or VERSOR_SHARDS=N
# sbatch --array=K ...): --resume keeps the frames already whole and stamped.
# VERSOR names the versor binary (default: versor on the PATH).
#SBATCH --job-name=versor-render
#SBATCH --cpus-per-task=2
#SBATCH --output=versor-render-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: sbatch --array=0-(N-1) $0 SCENE OUTPUT [versor render options...]" >&2
    exit 2
fi
scene=$1
output=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run this script with sbatch --array}"
# Task K of the array is shard K (arrays from 0). The number of shards is the
# array's size, or VERSOR_SHARDS when a few tasks are submitted again alone
# (VERSOR_SHARDS=8 sbatch --array=5 ... redraws what shard 5 of 8 lacks).
count=${VERSOR_SHARDS:-${SLURM_ARRAY_TASK_COUNT:-$(( SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 ))}}
exec "${VERSOR:-versor}" render "$scene" -o "$output" --shard "$SLURM_ARRAY_TASK_ID/$count" \
    --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume -q "$@"
