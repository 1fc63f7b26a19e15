#!/usr/bin/env bash
# Pretrains the generic critic (issue 13; configs/train/generic.yaml) for at most MINUTES, then
# stops cleanly after the epoch in progress and saves the resumable state in its one fixed place,
# configs/critics/generic/ (replaced each time, never multiplied; git keeps the history). Run it
# again, on this machine or a fresh one, and it continues bit for bit where the saved state ends.
#   tools/pretrain_generic.sh [MINUTES]        (default 60; PPC_GENERIC_RUN: the run folder,
#                                               default generic_run/; PPC_BUILD_DIR as in demo.sh)
# PPC_GENERIC_CONFIG: the training config (default configs/train/generic.yaml, epochs 1-250;
# configs/train/generic_128.yaml continues it, docs/training.md); PPC_GENERIC_RESUME_CHANGED=1
# passes --resume-changed-config, for the first run of a new config (the change is logged).
# 1. builds ppc_datagen / ppc_train if needed (tools/install_deps.sh first)
# 2. makes the object pool, ppc_datagen objects --count 1200 --seed 7 (same seed, same bytes):
#    ids 1-1150 train, 1151-1200 are the held-out validation objects
# 3. restores the saved state into the run folder if the folder has none, trains with --resume
#    --stop-after-minutes MINUTES, copies the state back and appends a line to runs.csv (date,
#    machine, epochs, seconds, samples/s: the total CPU time is the sum of its lines)
# To stop earlier: Ctrl-C or kill -TERM PID (once): the epoch in progress ends and the state is saved.
# Exit status: 0 when the schedule is complete, 3 when it stopped before (MINUTES, a signal) with
# the state saved (run it again), ppc_train's own status after a failure.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
minutes=${1:-60}
build=${PPC_BUILD_DIR:-$root/build}
run=${PPC_GENERIC_RUN:-$root/generic_run}
pool=${PPC_GENERIC_POOL:-$root/generic_pool}
state=$root/configs/critics/generic
config=${PPC_GENERIC_CONFIG:-configs/train/generic.yaml}
changed=()
[[ ${PPC_GENERIC_RESUME_CHANGED:-0} == 1 ]] && changed=(--resume-changed-config)
cd "$root"
[[ -f $config ]] || { echo "error: PPC_GENERIC_CONFIG $config: no such file" >&2; exit 2; }

if [[ ! -x $build/train/ppc_train || ! -x $build/datagen/ppc_datagen ]]; then
  bash "$root/tools/install_deps.sh"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j "$(nproc)" --target ppc_datagen ppc_train
fi
if [[ ! -f $pool/models/models_info.json ]]; then
  "$build/datagen/ppc_datagen" objects --out "$pool" --count 1200 --seed 7
fi

mkdir -p "$run"
if [[ ! -f $run/checkpoints/last.pt && -f $state/checkpoints/last.pt ]]; then
  echo "pretrain_generic: restoring the saved state of $state into $run"
  cp -a "$state/." "$run/"
  rm -f "$run/runs.csv"
fi
first_epoch=$( [[ -f $run/epochs.csv ]] && tail -n +2 "$run/epochs.csv" | wc -l || echo 0)
start=$(date +%s)
# Ctrl-C or SIGTERM to this script (kill PID, a batch system's pre-emption) reaches ppc_train,
# which stops after the epoch in progress; the state is then saved below as after MINUTES.
"$build/train/ppc_train" --config "$config" --dataset "$pool" \
  --objects 1-1150 --val-objects 1151-1200 --out "$run" --resume "${changed[@]}" --stop-after-minutes "$minutes" &
trainer=$!
trap 'echo "pretrain_generic: stop requested; ppc_train stops after the epoch in progress" >&2; kill -TERM "$trainer" 2>/dev/null || true' INT TERM
status=0
while true; do  # wait returns early when a trapped signal arrives; wait again for the trainer's end
  wait "$trainer" && status=0 || status=$?
  kill -0 "$trainer" 2>/dev/null || break
done
trap - INT TERM
seconds=$(( $(date +%s) - start ))
last_epoch=$( [[ -f $run/epochs.csv ]] && tail -n +2 "$run/epochs.csv" | wc -l || echo 0)
if [[ $status != 0 && $status != 3 ]]; then  # 3: stopped cleanly before the schedule's end
  # The epochs finished before a crash are kept: last.pt is the last finished epoch's (atomic
  # rename), epochs.csv may hold one line more, which the next --resume truncates. Saved and counted
  # in the ledger like a clean stop's, with no rate.
  echo "error: ppc_train failed (exit $status) after epoch $last_epoch" >&2
  (( last_epoch > first_epoch )) || { echo "error: no epoch finished; the saved state in $state is unchanged" >&2; exit "$status"; }
fi

mkdir -p "$state/checkpoints"
cp "$run/checkpoints/last.pt" "$state/checkpoints/last.pt.tmp" && mv "$state/checkpoints/last.pt.tmp" "$state/checkpoints/last.pt"
for f in epochs.csv train_log.csv resolved_config.yaml online_datagen_config.yaml summary.json training_curves.png val_scatter.png critic.pt; do
  # unchanged files keep their time: demo.sh and critic_table.sh retrain fine-tunes older than critic.pt
  [[ -f $run/$f ]] && ! cmp -s "$run/$f" "$state/$f" && cp "$run/$f" "$state/$f"
done
[[ -f $state/runs.csv ]] || echo "date,host_cpus,cpu_model,first_epoch,last_epoch,seconds,samples_per_s" > "$state/runs.csv"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//; s/,/ /g')
sps=""  # summary.json is the last clean run's after a crash
[[ $status == 0 || $status == 3 ]] && sps=$(sed -n 's/.*"samples_per_s": *\([0-9.]*\).*/\1/p' "$run/summary.json")
echo "$(date -u +%FT%TZ),$(nproc),$cpu,$first_epoch,$last_epoch,$seconds,$sps" >> "$state/runs.csv"
echo "pretrain_generic: epochs $first_epoch -> $last_epoch in $seconds s; state saved in $state (commit it)"
exit "$status"
