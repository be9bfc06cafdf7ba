#!/bin/bash
# A hallway sweep as a Slurm job array: task K of N runs shard K/N; a dependent job merges.
#   sbatch --array=1-8 tools/slurm/sweep.sbatch SCENARIO.yaml OUT_DIR --set KEY=V1,V2,... [more sweep options]
#   sbatch --dependency=afterok:<array job id> --wrap \
#     "build/harness/hallway merge OUT_DIR/shard-*-of-8.json --out OUT_DIR/sweep.json --figure OUT_DIR/sweep.png"
# Each task runs on one node with the cores Slurm gives it (--jobs); the merged JSON, table and
# figure are byte-identical to the unsharded sweep's, whatever the number of tasks.
#SBATCH --job-name=hallway-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=hallway-sweep-%A_%a.log
set -euo pipefail
scenario=$1
out=$2
shift 2
hallway=${HALLWAY:-build/harness/hallway}
mkdir -p "$out"
"$hallway" sweep "$scenario" "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
  --out "$out/shard-${SLURM_ARRAY_TASK_ID}-of-${SLURM_ARRAY_TASK_COUNT}.json"
