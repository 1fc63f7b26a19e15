#!/bin/bash
# ppc_train as an array job, one critic per task: task t trains object OBJS[t] into
# CRITICS/obj_XXXXXX (docs/scaling.md). Submit after the datagen array (--dependency=afterok:JOB).
# --resume continues from CRITICS/obj_XXXXXX/checkpoints/last.pt, so a requeued task (preemption,
# node failure) ends where an uninterrupted run would.
#   OBJS="1 5 6" sbatch --array=0-2 --dependency=afterok:$DATAGEN_JOB tools/slurm/train_array.sbatch
# Environment: PPC_BUILD, CONFIG, DATASET, SHARDS_DIR (datagen's OUT), CRITICS, OBJS; optional
# REAL_SPLIT and REAL_LISTS (a folder of obj_XXXXXX.txt image lists), EXTRA (more flags).
#SBATCH --job-name=ppc-train
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --output=ppc-train-%A_%a.out
set -euo pipefail
: "${PPC_BUILD:?set PPC_BUILD to the build folder}" "${CONFIG:?}" "${DATASET:?}" "${SHARDS_DIR:?}" "${CRITICS:?}" "${OBJS:?}"
t=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-N}
read -ra objs <<< "$OBJS"
read -ra extra <<< "${EXTRA:-}"
(( t < ${#objs[@]} )) || { echo "task $t: only ${#objs[@]} objects" >&2; exit 2; }
obj=${objs[t]}
o6=$(printf %06d "$obj")
args=(--config "$CONFIG" --dataset "$DATASET" --obj "$obj" --shards "$SHARDS_DIR" --out "$CRITICS/obj_$o6" --resume)
[[ -n ${REAL_SPLIT:-} ]] && args+=(--real-split "$REAL_SPLIT" --real-list "${REAL_LISTS:?}/obj_$o6.txt")
exec "$PPC_BUILD/train/ppc_train" "${args[@]}" "${extra[@]}"
