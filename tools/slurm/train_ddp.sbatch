#!/bin/bash
# ppc_train as one data-parallel job over Slurm tasks (issue 17; docs/scaling.md): srun starts one
# process per task, each reads its rank and the world size from SLURM_PROCID / SLURM_NTASKS, builds
# its share of every global batch (train.batch_size must be a multiple of the task count), and the
# gradients are averaged through Gloo (TCP to task 0 at MASTER_ADDR:MASTER_PORT). Task 0 writes OUT.
# --resume continues from OUT/checkpoints/last.pt, so a requeued job ends where an uninterrupted
# run would.
#   OBJ=5 sbatch --ntasks=4 --dependency=afterok:$DATAGEN_JOB tools/slurm/train_ddp.sbatch
#   (a pool instead of one object: POOL="1-1150" VAL_POOL="1151-1200", no SHARDS_DIR)
# Environment: PPC_BUILD, CONFIG, DATASET, OUT, OBJ and SHARDS_DIR (or POOL and VAL_POOL); optional
# MASTER_ADDR (default: the first node of the job), MASTER_PORT (default 20000 + job id mod 20000),
# EXTRA (more flags).
#SBATCH --job-name=ppc-train-ddp
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --output=ppc-train-ddp-%j.out
set -euo pipefail
: "${PPC_BUILD:?set PPC_BUILD to the build folder}" "${CONFIG:?}" "${DATASET:?}" "${OUT:?}"
read -ra extra <<< "${EXTRA:-}"
args=(--config "$CONFIG" --dataset "$DATASET" --out "$OUT" --resume)
if [[ -n ${POOL:-} ]]; then
  args+=(--objects "$POOL" --val-objects "${VAL_POOL:?set VAL_POOL with POOL}")
else
  args+=(--obj "${OBJ:?set OBJ (or POOL)}" --shards "${SHARDS_DIR:?}")
fi
export MASTER_ADDR=${MASTER_ADDR:-$(scontrol show hostnames "${SLURM_JOB_NODELIST:?}" | head -n 1)}
export MASTER_PORT=${MASTER_PORT:-$((20000 + ${SLURM_JOB_ID:?} % 20000))}
[[ $MASTER_ADDR == "$(hostname)" || $MASTER_ADDR == localhost ]] && [[ ${SLURM_JOB_NUM_NODES:-1} == 1 ]] && MASTER_ADDR=127.0.0.1
exec srun --kill-on-bad-exit=1 "$PPC_BUILD/train/ppc_train" "${args[@]}" "${extra[@]}"
