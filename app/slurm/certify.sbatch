#!/bin/bash
# certify.sbatch: one Slurm array task per shard of a part library, every shard writing
# into one shared folder (docs/reports.md, "A Slurm cluster").
#
#   sbatch --export=ALL,LIBRARY=parts,OUT=out/library,SHARDS=16 --array=0-15 certify.sbatch
#
# LIBRARY  the folder of case files (spell it the same in every task: the index's title
#          names it)
# OUT      the shared output folder
# SHARDS   N, the number of shards; --array must run the tasks 0 to N-1. It is given,
#          not taken from the array's size, so that one task resubmitted alone
#          (sbatch --array=5 ...) still does shard 5 of N.
# PUSHCERT the program (default: pushcert on the PATH)
#SBATCH --job-name=pushcert-shard
#SBATCH --array=0-15
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
set -euo pipefail
: "${LIBRARY:?set LIBRARY, the folder of case files}"
: "${OUT:?set OUT, the shared output folder}"
SHARDS=${SHARDS:-16}
PUSHCERT=${PUSHCERT:-pushcert}
srun "$PUSHCERT" batch "$LIBRARY" -o "$OUT" --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
