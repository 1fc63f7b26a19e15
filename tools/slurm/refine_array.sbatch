#!/bin/bash
# ppc_eval refine as an array job: task t refines shard t of the array's task count (frame k of the
# sorted (scene_id, im_id) frames goes to shard k mod N) into OUT/shard_TTT.csv + .shard.json
# (docs/scaling.md). A rerun of a task whose shard is complete is skipped, so resubmitting the whole
# array after a failure refines only the failed shards.
#   sbatch --array=0-15 --dependency=afterok:$TRAIN_JOB tools/slurm/refine_array.sbatch
# Environment: PPC_BUILD, DATASET, PROPOSALS, CRITICS (folder or "oracle"), OUT; optional CONFIG,
# SPLIT (test), NUM_SHARDS (default: the array's task count), EXTRA (more flags, e.g. --set ...).
#SBATCH --job-name=ppc-refine
#SBATCH --cpus-per-task=4
#SBATCH --time=12:00:00
#SBATCH --requeue
#SBATCH --output=ppc-refine-%A_%a.out
set -euo pipefail
: "${PPC_BUILD:?set PPC_BUILD to the build folder}" "${DATASET:?}" "${PROPOSALS:?}" "${CRITICS:?}" "${OUT:?}"
t=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-N}
n=${NUM_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
read -ra extra <<< "${EXTRA:-}"
args=(--dataset "$DATASET" --split "${SPLIT:-test}" --proposals "$PROPOSALS" --critics "$CRITICS"
      --num-shards "$n" --shard-index "$t" --out "$OUT/shard_$(printf %03d "$t").csv")
[[ -n ${CONFIG:-} ]] && args+=(--config "$CONFIG")
exec "$PPC_BUILD/eval/ppc_eval" refine "${args[@]}" "${extra[@]}"
