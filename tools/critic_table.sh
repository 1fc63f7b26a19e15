#!/usr/bin/env bash
# Issue 13 part 5's table for one object: the generic critic zero-shot against per-object critics
# fine-tuned from it and trained from scratch, on one set of validation samples and on an occluded
# BOP split of the object that no critic trained on.
#   tools/critic_table.sh OUT
# Rows (PPC_TABLE_ROWS, default "generic finetuned scratch long"):
#   generic    the shipped generic critic as it is (PPC_TABLE_GENERIC: 'generic' or a checkpoint)
#   finetuned  configs/train/demo.yaml (the demo's 2.5-minute schedule) from the generic critic
#   scratch    the same schedule from random weights (today's demo critic)
#   long       the 12-minute schedule from scratch (docs/training.md: 28 x 120 batches, lr step 11,
#              render size 128)
#   finetuned_long  the 12-minute schedule from the generic critic, at render size 128 like long
#              (the generic critic was pretrained at 64, then at 128 in its phase 2; a fine-tune may render at another size)
#   finetuned128    the demo's schedule from the generic critic at render size 128 (tools/demo.sh's default)
#   finetuned128_wide  the same on shards of the wide randomisation (configs/datagen/demo_wide.yaml,
#              seed 11; the online frames take the shards' randomisation), validated on the same samples
#   pair       tools/demo.sh's default: two fine-tunes from generic at render size 128 on half the
#              demo schedule (epochs 6, lr step 3; seeds 1 and 2: critics/pair, critics/pair_2),
#              refined on the mean of both estimates (ensemble.critics); no validation row (two critics)
# 1. objects: tools/make_demo_objects.py --holdout (PPC_TABLE_OBJ 5: the kettle that no setting of
#    ppc was chosen on), or PPC_TABLE_MODELS, a BOP models/ folder of your own
# 2. demo shards of the object (configs/datagen/demo.yaml, seed 11) and an occluded BOP split of it
#    (PPC_TABLE_FRAMES 120 frames, seed 2001; 30 resolved too little); both kept when present
# 3. the critics of the rows (a finished one, summary.json completed, is kept unless it is a fine-tune older
#    than the generic critic's file; PPC_TABLE_FORCE=1 retrains all)
# 4. ppc_train --validate of every row on the same validation samples (PPC_TABLE_VAL_SAMPLES 1200)
# 5. proposals (ppc_eval perturb --seed 3), refinement by every row and the oracle, ppc_eval score
# 6. OUT/critic_table.md: Spearman, near (< 10 px), near by proposal kind (depth, joint), ADD(-S),
#    reproj-s-5px, 5cm/5deg-s, AR and the passes lost (passed with the proposals, failed after)
# PPC_BUILD_DIR as in tools/demo.sh; PPC_TABLE_SHARD_FRAMES shortens the shards and
# PPC_TABLE_TRAIN_SET ("key=value ...", --set of every row's training) the schedules (tests only).
# A row's run that was interrupted (summary.json with completed false) is resumed, not reused.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ $# -eq 1 ]] || { echo "usage: $0 OUT" >&2; exit 2; }
out=$1
build=${PPC_BUILD_DIR:-$root/build}
obj=${PPC_TABLE_OBJ:-5}
rows=(${PPC_TABLE_ROWS:-generic finetuned scratch long})
generic=${PPC_TABLE_GENERIC:-generic}
frames=${PPC_TABLE_FRAMES:-120}
val_samples=${PPC_TABLE_VAL_SAMPLES:-1200}
py=/usr/bin/python3
datagen=$build/datagen/ppc_datagen train=$build/train/ppc_train eval=$build/eval/ppc_eval
for exe in "$datagen" "$train" "$eval"; do
  [[ -x $exe ]] || { echo "error: no $exe; build it: cmake --build $build --target ppc_datagen ppc_train ppc_eval" >&2; exit 1; }
done
[[ $obj =~ ^[1-9][0-9]*$ ]] || { echo "error: PPC_TABLE_OBJ '$obj': one object id" >&2; exit 2; }
[[ ${#rows[@]} -gt 0 ]] || { echo "error: PPC_TABLE_ROWS is empty" >&2; exit 2; }
for r in "${rows[@]}"; do
  case $r in generic | finetuned | scratch | long | finetuned_long | finetuned128 | finetuned128_wide | pair) ;;
    *) echo "error: PPC_TABLE_ROWS: unknown row '$r' (generic, finetuned, scratch, long, finetuned_long, finetuned128, finetuned128_wide, pair)" >&2; exit 2 ;;
  esac
done
[[ $generic == generic || -f $generic ]] || { echo "error: PPC_TABLE_GENERIC $generic: 'generic' or a checkpoint file" >&2; exit 1; }
step() { printf '\n== [%s] %s\n' "$(date +%T)" "$*" >&2; }
data=$out/data
mkdir -p "$data" "$out/critics" "$out/val" "$out/refined"

if [[ -n ${PPC_TABLE_MODELS:-} ]]; then
  [[ -f $PPC_TABLE_MODELS/models_info.json ]] || { echo "error: PPC_TABLE_MODELS $PPC_TABLE_MODELS has no models_info.json" >&2; exit 1; }
  ln -sfn "$(cd "$PPC_TABLE_MODELS" && pwd)" "$data/models"
elif [[ ! -f $data/models/models_info.json ]]; then
  step "objects: tools/make_demo_objects.py --holdout"
  "$py" "$root/tools/make_demo_objects.py" --out "$data/models" --holdout
fi

config=$root/configs/datagen/demo.yaml
shard_frames=()   # PPC_TABLE_SHARD_FRAMES: fewer shard frames than the config's 300 (tests)
if [[ -n ${PPC_TABLE_SHARD_FRAMES:-} ]]; then
  n=$PPC_TABLE_SHARD_FRAMES
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "error: PPC_TABLE_SHARD_FRAMES '$n': a positive count" >&2; exit 2; }
  shard_frames=(--set output.frames="$n" --set output.frames_per_shard=$(( n < 100 ? n : 100 )))
fi
step "demo shards of object $obj (seed 11; finished shards are kept)"
"$datagen" --config "$config" --dataset "$data" --obj "$obj" --out "$out/shards" --seed 11 "${shard_frames[@]}"
if [[ " ${rows[*]} " == *" finetuned128_wide "* ]]; then
  step "wide-randomisation shards of object $obj (configs/datagen/demo_wide.yaml, seed 11)"
  "$datagen" --config "$root/configs/datagen/demo_wide.yaml" --dataset "$data" --obj "$obj" --out "$out/shards_wide" \
    --seed 11 "${shard_frames[@]}"
fi
if [[ ! -f $data/test/test_targets_bop19.json && ! -f $data/test_targets_bop19.json ]]; then
  step "occluded BOP test split of object $obj: $frames frames (seed 2001, never trained on)"
  "$datagen" --config "$config" --dataset "$data" --obj "$obj" --out "$data/test" --format bop \
    --frames "$frames" --seed 2001
fi

train_config=$root/configs/train/demo.yaml
generic_file=$generic   # the checkpoint behind 'generic' (core/model/critic_files.h ShippedCriticPath)
if [[ $generic == generic ]]; then
  critics_dir=${PPC_CRITICS_DIR:-$root/configs/critics}
  generic_file=$critics_dir/generic/critic.pt
  [[ -f $generic_file ]] || generic_file=$critics_dir/generic/checkpoints/last.pt
fi
train_set=()   # PPC_TABLE_TRAIN_SET="key=value ...": appended to every row's training flags
for kv in ${PPC_TABLE_TRAIN_SET:-}; do train_set+=(--set "$kv"); done
long_schedule=(--set train.epochs=28 --set train.batches_per_epoch=120 --set train.lr_step_epochs=11)
# a run that ran its whole schedule (an interrupted one writes summary.json too, completed false)
finished() { grep -qs '"completed": *true' "$1/summary.json"; }
critic_of() {  # the critic a row refines with, as --critics and --validate take it
  case $1 in generic) echo "$generic" ;; *) echo "$out/critics/$1" ;; esac
}
half_schedule=(--set train.epochs=6 --set train.lr_step_epochs=3)
trained=()  # the critics to train: each row's own, the pair row's two
for r in "${rows[@]}"; do
  case $r in generic) ;; pair) trained+=(pair pair_2) ;; *) trained+=("$r") ;; esac
done
for r in "${trained[@]}"; do
  dir=$out/critics/$r/$(printf 'obj_%06d' "$obj")
  # A fine-tune is stale once the generic critic it started from has moved on (the pretraining
  # continues between sessions).
  stale=0
  [[ ( $r == finetuned* || $r == pair* ) && -f $dir/resolved_config.yaml && $generic_file -nt $dir/resolved_config.yaml ]] && stale=1
  if finished "$dir" && [[ $stale == 0 && ${PPC_TABLE_FORCE:-0} != 1 ]]; then
    echo "reusing $dir" >&2
    continue
  fi
  resume=()
  if [[ $stale == 1 ]]; then
    echo "note: $generic_file is newer than $dir: fine-tuning anew" >&2
  elif [[ -f $dir/checkpoints/last.pt && ${PPC_TABLE_FORCE:-0} != 1 ]]; then  # not finished: see above
    echo "note: $dir was interrupted: resuming it" >&2
    resume=(--resume)
  fi
  [[ ${#resume[@]} -gt 0 ]] || rm -rf "$dir"
  extra=()
  shards=$out/shards
  case $r in
    finetuned) extra=(--init "$generic") ;;
    long) extra=("${long_schedule[@]}" --set model.render_size=128) ;;
    finetuned_long) extra=(--init "$generic" "${long_schedule[@]}" --set model.render_size=128) ;;
    finetuned128) extra=(--init "$generic" --set model.render_size=128) ;;
    finetuned128_wide) extra=(--init "$generic" --set model.render_size=128) shards=$out/shards_wide ;;
    pair) extra=(--init "$generic" --set model.render_size=128 "${half_schedule[@]}" --set train.seed=1) ;;
    pair_2) extra=(--init "$generic" --set model.render_size=128 "${half_schedule[@]}" --set train.seed=2) ;;
  esac
  step "critic '$r' of object $obj -> $dir"
  rc=0
  "$train" --config "$train_config" --dataset "$data" --obj "$obj" --shards "$shards" --out "$dir" \
    "${extra[@]}" "${train_set[@]}" "${resume[@]}" | tail -n 1 || rc=$?
  [[ $rc == 0 || $rc == 3 ]] || exit "$rc"
  # exit 3: stopped by a signal before the end of its schedule; no row is made from it
  if [[ $rc == 3 ]] || ! finished "$dir"; then
    echo "error: $dir stopped before the end of its schedule; rerun to resume it" >&2
    exit 1
  fi
done

for r in "${rows[@]}"; do
  [[ $r == pair ]] && continue  # two critics: no one critic to validate
  critic=$(critic_of "$r")
  [[ $r == generic ]] || critic=$critic/$(printf 'obj_%06d' "$obj")
  step "validation of '$r' on $val_samples samples"
  "$train" --config "$train_config" --dataset "$data" --obj "$obj" --shards "$out/shards" --out "$out/val/$r" \
    --set data.val_samples="$val_samples" --validate "$critic"
done

step "proposals of the test split (ppc_eval perturb --seed 3)"
"$eval" perturb --dataset "$data" --split test --obj "$obj" --seed 3 --out "$out/refined/proposals.csv"
results=(--results "$out/refined/proposals.csv")
for r in "${rows[@]}" oracle; do
  critics=oracle
  [[ $r == oracle ]] || critics=$(critic_of "$r")
  ensemble=()
  [[ $r == pair ]] && ensemble=(--set ensemble.critics="$out/critics/pair_2")
  step "refine with '$r' ($critics${ensemble:+ and the mean with $out/critics/pair_2})"
  "$eval" refine --config "$root/configs/eval/demo.yaml" --dataset "$data" --split test \
    --proposals "$out/refined/proposals.csv" --critics "$critics" "${ensemble[@]}" --out "$out/refined/$r.csv" 2>&1 | tail -n 1 >&2
  results+=(--results "$out/refined/$r.csv")
done
step "score"
"$eval" score --dataset "$data" --split test --obj "$obj" "${results[@]}" --json "$out/scores.json" \
  --out "$out/scores" > "$out/score.txt"

"$py" - "$out" "$obj" "${rows[@]}" <<'EOF' | tee "$out/critic_table.md"
import json, sys
out, obj, rows = sys.argv[1], sys.argv[2], sys.argv[3:]
scores = json.load(open(f"{out}/scores.json"))
metrics = [("add_s_0.1d", "ADD(-S)"), ("reproj_s_5px", "reproj-s-5px"), ("cm5_deg5_s", "5cm/5deg-s"), ("ar", "AR")]
n = scores["proposals"]["mean"]["instances"]
val = {r: json.load(open(f"{out}/val/{r}/validation.json")) for r in rows if r != "pair"}
counts = {r: v["count"] for r, v in val.items()}
if len(set(counts.values())) > 1:
    sys.exit(f"error: the rows were validated on different sample counts {counts}")
print(f"Object {obj}: validation on {next(iter(counts.values()), 0)} samples, refinement of {n} instances "
      "(occluded split, proposals perturb --seed 3). Lost: passed with the proposals, failed after.\n")
print("| critic | Spearman | near | near depth | near joint | " + " | ".join(t for _, t in metrics) +
      " | lost ADD(-S) | lost reproj-s-5px |")
print("|---" * (5 + len(metrics) + 2) + "|")
kind = lambda v, k: f"{v['near_by_kind'][k]['spearman']:.3f}" if k in v.get("near_by_kind", {}) else "-"
cell = lambda v: "-" if v is None else f"{v:.1f}"
def lost(m, key):
    r = scores[m]["regressions_vs_proposals"][key]
    return f"{r['failed_after']} of {r['passed_before']}"
print("| proposals | | | | | " + " | ".join(cell(scores["proposals"]["mean"].get(k)) for k, _ in metrics) + " | | |")
for r in rows + ["oracle"]:
    v = val.get(r)
    head = [f"{v['val_spearman']:.3f}", f"{v['val_spearman_near']:.3f}", kind(v, "depth"), kind(v, "joint")] if v else [""] * 4
    print(f"| {r} | " + " | ".join(head + [cell(scores[r]["mean"].get(k)) for k, _ in metrics] +
                                  [lost(r, "add_s_0.1d"), lost(r, "reproj_s_5px")]) + " |")
EOF
