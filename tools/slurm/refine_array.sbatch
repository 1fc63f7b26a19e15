#!/bin/bash
# ppc_eval refine as an array job: task t refines shard t of NUM_SHARDS (frame k of the sorted
# (scene_id, im_id) frames goes to shard k mod N) into OUT/shard_TTT.csv + .shard.json
# (docs/scaling.md). A rerun of a task whose shard is complete is skipped, so resubmitting the whole
# array after a failure refines only the failed shards (or resubmit just those: --array=3,17; that
# is why NUM_SHARDS is given, not taken from the array's size).
#   NUM_SHARDS=16 sbatch --array=0-15 --dependency=afterok:$TRAIN_JOB tools/slurm/refine_array.sbatch
# Environment: PPC_BUILD, DATASET, PROPOSALS, CRITICS (folder or "oracle"), OUT, NUM_SHARDS;
# optional CONFIG, SPLIT (test), EXTRA (more flags, e.g. --set ...).
#SBATCH --job-name=ppc-refine
#SBATCH --cpus-per-task=4
#SBATCH --time=12:00:00
#SBATCH --requeue
#SBATCH --output=ppc-refine-%A_%a.out
set -euo pipefail
: "${PPC_BUILD:?set PPC_BUILD to the build folder}" "${DATASET:?}" "${PROPOSALS:?}" "${CRITICS:?}" "${OUT:?}"
t=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-N}
n=${NUM_SHARDS:?set NUM_SHARDS (the shard count of the whole run)}
(( t < n )) || { echo "task $t: NUM_SHARDS is $n" >&2; exit 2; }
read -ra extra <<< "${EXTRA:-}"
args=(--dataset "$DATASET" --split "${SPLIT:-test}" --proposals "$PROPOSALS" --critics "$CRITICS"
      --num-shards "$n" --shard-index "$t" --out "$OUT/shard_$(printf %03d "$t").csv")
[[ -n ${CONFIG:-} ]] && args+=(--config "$CONFIG")
exec "$PPC_BUILD/eval/ppc_eval" refine "${args[@]}" "${extra[@]}"
