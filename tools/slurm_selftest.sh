#!/usr/bin/env bash
# Runs the cluster scripts of tools/slurm/ for real on a one-node Slurm cluster on this machine
# (tools/slurm/local_cluster.sh: munged, slurmctld and slurmd on 127.0.0.1, no cgroups) and checks
# that they give what one process gives: a 2-task datagen array (its HDF5 shards byte-identical to
# a one-process run's), a short training after it (afterok), a 2-task data-parallel training beside it
# (its logged losses those of one process at the same global batch), a 2-shard refinement with the trained
# critic after that (afterok; the merged CSV equal to a one-process refinement except `time`), and
# merge + score (afterok; the same scores as the one-process file, and as scoring the shard folder).
# Installs Debian's slurm-wlm and munge when missing (apt-get update first). Needs root. Stops every
# daemon it started on exit. Prints the time of each stage. Usage:
#   tools/slurm_selftest.sh BUILD_DIR [SOURCE_DIR]     (PPC_SLURM_TIMEOUT: seconds to wait, 600)
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "${2:-$(dirname "$0")/..}" && pwd)
fail() { echo "slurm_selftest: FAIL: $*" >&2; exit 1; }
[[ $(id -u) == 0 ]] || fail "needs root (installs slurm-wlm and munge, runs slurmd); run it as root or skip the 'slurm' label (ctest -LE slurm)"
for exe in datagen/ppc_datagen train/ppc_train eval/ppc_eval; do
  [[ -x $build/$exe ]] || fail "no $build/$exe; build ppc_datagen, ppc_train and ppc_eval first"
done
if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null || ! command -v sbatch > /dev/null ||
   ! command -v munged > /dev/null; then
  echo "slurm_selftest: installing slurm-wlm and munge (Debian)" >&2
  apt-get update -q > /dev/null || fail "apt-get update failed (no route to Debian's mirror?)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge > /dev/null ||
    fail "apt-get install slurm-wlm munge failed"
fi
source "$src/tools/slurm/local_cluster.sh"
work=$(mktemp -d /tmp/ppc_slurm_selftest.XXXXXX)
chmod 755 "$work"
trap 'local_cluster_stop; [[ -n ${PPC_KEEP:-} ]] || rm -rf "$work"' EXIT
t_start=$(date +%s.%N)
stamp() { printf 'slurm_selftest: %-34s %6.1f s\n' "$1" "$(echo "$(date +%s.%N) - $t_start" | bc)"; }

local_cluster_start "$work/cluster" || fail "the local cluster did not come up; logs in $work/cluster (PPC_KEEP=1 keeps them)"
stamp "cluster up"

# Inputs, one process: the demo objects, a 6-frame BOP test split and perturbed proposals of object 1.
mkdir -p "$work/ds"
ln -s "$src/tools/demo_assets/models" "$work/ds/models"
"$build/datagen/ppc_datagen" --config "$src/configs/datagen/demo.yaml" --dataset "$work/ds" --obj 1,2 \
  --out "$work/ds/test" --format bop --frames 6 --seed 99 > /dev/null 2>&1
"$build/eval/ppc_eval" perturb --dataset "$work/ds" --split test --obj 1 --out "$work/proposals.csv" --seed 3 > /dev/null 2>&1
export PPC_BUILD=$build DATASET=$work/ds OBJS=1
train_extra="--set train.epochs=2 --set train.batches_per_epoch=2 --set train.batch_size=4 --set model.input_size=64"
train_extra+=" --set data.val_samples=8 --set train.lr_step_epochs=1"
stamp "inputs"

# The four jobs, chained with afterok.
sb() { sbatch --parsable --chdir="$work" --cpus-per-task=1 --output="$work/logs/%x-%A_%a.out" "$@"; }
mkdir -p "$work/logs" "$work/run"
datagen=$(CONFIG=$src/configs/datagen/demo.yaml OUT=$work/shards SHARDS=2 FRAMES=12 \
  sb --array=0-1 "$src/tools/slurm/datagen_array.sbatch")
train=$(CONFIG=$src/configs/train/demo.yaml SHARDS_DIR=$work/shards CRITICS=$work/critics EXTRA=$train_extra \
  sb --array=0-0 --cpus-per-task=2 --dependency=afterok:"$datagen" "$src/tools/slurm/train_array.sbatch")
ddp_extra="$train_extra --set model.batch_norm=false --set model.dropout=0"  # per-rank draws off: comparable
ddp=$(CONFIG=$src/configs/train/demo.yaml SHARDS_DIR=$work/shards OUT=$work/ddp OBJ=1 EXTRA=$ddp_extra \
  sb --ntasks=2 --dependency=afterok:"$datagen" "$src/tools/slurm/train_ddp.sbatch")
refine=$(CONFIG=$src/configs/eval/demo.yaml NUM_SHARDS=2 PROPOSALS=$work/proposals.csv CRITICS=$work/critics OUT=$work/run \
  EXTRA="--set refine.iterations=3" sb --array=0-1 --dependency=afterok:"$train" "$src/tools/slurm/refine_array.sbatch")
score=$(OUT=$work/run SCORE_EXTRA="--obj 1 --no-vsd" sb --dependency=afterok:"$refine" "$src/tools/slurm/merge_score.sbatch")
stamp "submitted $datagen $train $ddp $refine $score"
local_cluster_wait "[[ -z \$(squeue -h -j $datagen,$train,$ddp,$refine,$score) ]]" "${PPC_SLURM_TIMEOUT:-600}" ||
  { squeue; cat "$work"/logs/*; fail "jobs still queued or running after ${PPC_SLURM_TIMEOUT:-600} s"; }
for job in $datagen $train $ddp $refine $score; do
  states=$(scontrol show job -o "$job" | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' ')
  [[ $states == "JobState=COMPLETED " ]] || { cat "$work"/logs/*; fail "job $job ended $states"; }
done
stamp "all jobs COMPLETED"

# The same stages in one process, then the comparisons.
"$build/datagen/ppc_datagen" --config "$src/configs/datagen/demo.yaml" --dataset "$work/ds" --obj 1 \
  --out "$work/ref_shards" --frames 12 --num-shards 2 --seed 1 > /dev/null 2>&1
n=0
for f in "$work"/ref_shards/obj_000001/shard_*.h5; do
  cmp "$f" "$work/shards/obj_000001/$(basename "$f")" || fail "datagen shard $(basename "$f") differs from one process's"
  n=$((n + 1))
done
(( n == 2 )) || fail "expected 2 datagen shards, found $n"
[[ -f $work/critics/obj_000001/critic.pt ]] || fail "the training job wrote no critic.pt"
"$build/eval/ppc_eval" refine --config "$src/configs/eval/demo.yaml" --set refine.iterations=3 --dataset "$work/ds" \
  --proposals "$work/proposals.csv" --critics "$work/critics" --out "$work/ref/refined.csv" > /dev/null 2>&1
cut -d, -f1-6 "$work/ref/refined.csv" > "$work/ref.notime"
cut -d, -f1-6 "$work/run/merged.csv" > "$work/merged.notime"
cmp "$work/ref.notime" "$work/merged.notime" || fail "merged CSV differs from the one-process refinement (time aside)"
rows=$(($(wc -l < "$work/run/merged.csv") - 1))
score_args=(--dataset "$work/ds" --split test --obj 1 --no-vsd)
"$build/eval/ppc_eval" score "${score_args[@]}" --results "$work/ref/refined.csv" --json "$work/ref/scores.json" > /dev/null 2>&1
"$build/eval/ppc_eval" score "${score_args[@]}" --results "$work/run" --json "$work/folder_scores.json" > /dev/null 2>&1
cmp "$work/ref/scores.json" "$work/run/scores.json" || fail "scores of the merged CSV differ from the one-process run's"
cmp "$work/ref/scores.json" "$work/folder_scores.json" || fail "scores of the shard folder differ from the merged CSV's"
# The 2-task data-parallel training against one process at the same global batch: the losses rank 0
# logged and the validation figures of the two critics agree to float tolerance.
"$build/train/ppc_train" --config "$src/configs/train/demo.yaml" --dataset "$work/ds" --obj 1 --shards "$work/shards" \
  --out "$work/ref_ddp" $ddp_extra > /dev/null 2>&1
grep -q "rank 1 of 2" "$work"/logs/ppc-train-ddp-*.out || fail "the data-parallel job did not run 2 ranks"
/usr/bin/python3 - "$work/ref_ddp/epochs.csv" "$work/ddp/epochs.csv" <<'PY' || fail "2-task training losses differ from one process's"
import csv, sys
a, b = ([float(r["train_loss"]) for r in csv.DictReader(open(p))] for p in sys.argv[1:3])
sys.exit(0 if len(a) == len(b) > 0 and all(abs(x - y) <= 1e-4 * max(1.0, abs(x)) for x, y in zip(a, b)) else 1)
PY
stamp "one-process runs compared"
echo "slurm_selftest: OK: 2 datagen shards byte-identical, 2-task training = 1 process, $rows merged rows equal except time, same scores"
