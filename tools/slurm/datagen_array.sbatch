#!/bin/bash
# ppc_datagen as an array job: task t builds HDF5 shard (t mod SHARDS) of object OBJS[t / SHARDS]
# (docs/scaling.md). A shard's frames depend only on (seed, object, frame index), so tasks run in
# any order on any node into one shared OUT; a requeued or resubmitted task skips finished shards.
#   OBJS="1 5 6" SHARDS=30 sbatch --array=0-89 tools/slurm/datagen_array.sbatch
# Environment: PPC_BUILD (build folder), CONFIG, DATASET, OUT, OBJS, SHARDS; optional SEED (1),
# FRAMES (per object; default: the config's), BACKGROUNDS, EXTRA (more flags, split on spaces).
#SBATCH --job-name=ppc-datagen
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=ppc-datagen-%A_%a.out
set -euo pipefail
: "${PPC_BUILD:?set PPC_BUILD to the build folder}" "${CONFIG:?}" "${DATASET:?}" "${OUT:?}" "${OBJS:?}" "${SHARDS:?}"
t=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-N}
read -ra objs <<< "$OBJS"
read -ra extra <<< "${EXTRA:-}"
(( t / SHARDS < ${#objs[@]} )) || { echo "task $t: only ${#objs[@]} objects x $SHARDS shards" >&2; exit 2; }
args=(--config "$CONFIG" --dataset "$DATASET" --obj "${objs[t / SHARDS]}" --out "$OUT" --seed "${SEED:-1}"
      --num-shards "$SHARDS" --shard-index $((t % SHARDS)))
[[ -n ${FRAMES:-} ]] && args+=(--frames "$FRAMES")
[[ -n ${BACKGROUNDS:-} ]] && args+=(--backgrounds "$BACKGROUNDS")
exec "$PPC_BUILD/datagen/ppc_datagen" "${args[@]}" "${extra[@]}"
