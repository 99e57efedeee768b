#!/bin/bash
# One shard of a snakesim atlas, as a task of a Slurm job array (README "Running on a cluster").
# Task I of an array of N (--array=1-N) runs `snakesim atlas ... --shard I/N` into $ATLAS_OUT/shard-I.
# Submit it with submit_atlas.sh, which also queues the merge (merge.sbatch) after every task succeeded.
# Environment (exported by submit_atlas.sh):
#   SNAKESIM        the snakesim executable (default: snakesim on PATH)
#   ATLAS_SCENARIO  the scenario name or file
#   ATLAS_OUT       the study's directory (absolute; on a file system every node sees)
#   ATLAS_ARGS      further atlas options, e.g. "--joints all --times 0,25,50 --seeds 1,2,3"
#SBATCH --job-name=snakesim-atlas
#SBATCH --cpus-per-task=2
#SBATCH --output=snakesim-atlas-%A_%a.out
set -euo pipefail
: "${ATLAS_SCENARIO:?set ATLAS_SCENARIO}" "${ATLAS_OUT:?set ATLAS_OUT}"
I=${SLURM_ARRAY_TASK_ID:?atlas.sbatch runs as a job array: sbatch --array=1-N}
N=${SLURM_ARRAY_TASK_COUNT:?}
# ATLAS_ARGS is split into words on purpose (options and their values, no spaces inside a value).
# shellcheck disable=SC2086
exec "${SNAKESIM:-snakesim}" atlas "$ATLAS_SCENARIO" ${ATLAS_ARGS:-} --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$I/$N" --out "$ATLAS_OUT/shard-$I"
