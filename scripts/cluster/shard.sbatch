#!/usr/bin/env bash
#SBATCH --job-name=soildem-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=soildem-shard-%A_%a.out
# One shard of a journalled soildem command (calibrate, diagnose, sensitivity) per task of a job array:
#   sbatch --array=0-$((N-1)) scripts/cluster/shard.sbatch PATH/TO/soildem COMMAND [ARGS...]
# The tasks share the command's run journal (its --out folder must be on a file system every node sees and
# that supports flock: NFSv4, Lustre mounted with flock, a local disk on one node). Each makes its part, then any
# run no other task is making, so the array ends with every run; a task that dies is taken over by the others
# or by the merge's resubmission.
set -euo pipefail
soildem="$1"
shift
exec "$soildem" "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "${SLURM_ARRAY_TASK_ID:?not a job array task}/${SLURM_ARRAY_TASK_COUNT:?}"
