#!/bin/bash
# A Slurm array job that renders one versor scene on as many nodes as the
# array has tasks, every task one shard, all into one shared output folder.
#
#   sbatch --array=0-7 deploy/slurm/versor-render.sbatch SCENE OUTPUT [render options...]
#   (when every task has finished)  versor verify OUTPUT --scene SCENE
#
# A task that fails is retried with the same command (`scontrol requeue`, or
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
# Shards are numbered from the array's first index, whatever it is.
first=${SLURM_ARRAY_TASK_MIN:-0}
count=${SLURM_ARRAY_TASK_COUNT:-$(( SLURM_ARRAY_TASK_MAX - first + 1 ))}
exec "${VERSOR:-versor}" render "$scene" -o "$output" --shard "$(( SLURM_ARRAY_TASK_ID - first ))/$count" \
    --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume -q "$@"
