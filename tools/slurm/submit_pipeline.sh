#!/usr/bin/env bash
# Submits the whole pipeline as four dependent jobs (docs/scaling.md): the datagen array, then the
# per-object training array (afterok), then the refinement array (afterok), then merge + score
# (afterok). Prints the four job ids. Usage:
#   PPC_BUILD=build DATASET=DATA/lm OBJS="1 5" SHARDS=30 DATAGEN_CONFIG=configs/datagen/lmo.yaml \
#   TRAIN_CONFIG=configs/train/lmo.yaml SHARDS_DIR=SHARDS/lmo CRITICS=CRITICS/lmo \
#   PROPOSALS=pvnet.csv OUT=RUNS/lmo REFINE_SHARDS=16 tools/slurm/submit_pipeline.sh [sbatch flags]
# Extra arguments (e.g. --partition=gpu) go to every sbatch. The scripts' environment variables
# are exported to the jobs (sbatch's default --export=ALL).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${OBJS:?}" "${SHARDS:?}" "${REFINE_SHARDS:?}" "${DATAGEN_CONFIG:?}" "${TRAIN_CONFIG:?}" "${OUT:?}"
read -ra objs <<< "$OBJS"
n_obj=${#objs[@]}
datagen=$(CONFIG=$DATAGEN_CONFIG OUT=$SHARDS_DIR sbatch --parsable "$@" --array=0-$((n_obj * SHARDS - 1)) \
  "$here/datagen_array.sbatch")
train=$(CONFIG=$TRAIN_CONFIG sbatch --parsable "$@" --array=0-$((n_obj - 1)) --dependency=afterok:"$datagen" \
  "$here/train_array.sbatch")
mkdir -p "$OUT"
refine=$(CONFIG=${REFINE_CONFIG:-} NUM_SHARDS=$REFINE_SHARDS sbatch --parsable "$@" --array=0-$((REFINE_SHARDS - 1)) \
  --dependency=afterok:"$train" "$here/refine_array.sbatch")
score=$(sbatch --parsable "$@" --dependency=afterok:"$refine" "$here/merge_score.sbatch")
echo "datagen $datagen train $train refine $refine merge+score $score"
