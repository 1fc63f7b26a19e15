#!/usr/bin/env bash
# The main job on the embedded default: the whole ppc pipeline on the demo objects
# (tools/demo_assets), on a fresh Debian machine with 2 cores and no GPU.
#   1. install missing Debian packages, build ppc_datagen / ppc_train / ppc_eval
#   2. generate training shards and an occluded BOP test split (different seeds)
#   3. fine-tune one critic per demo object from the shipped generic critic (configs/critics/generic)
#      on half the CPU profile's schedule (6 epochs, seed 1), rendering the proposal at 128 px
#      (PPC_DEMO_INIT=none trains from scratch instead, at the profile's 64 px; PPC_DEMO_RENDER_SIZE
#      overrides either size; PPC_DEMO_ENSEMBLE=2 trains a second one, seed 2, the demo of sessions
#      14-18; PPC_DEMO_ENSEMBLE=1 one critic on the full schedule, the demo until session 14)
#   4. make proposals by perturbing the test ground truth (8 deg, 3 % lateral, 6 % depth)
#   5. refine them with the generic critic alone (zero-shot), with the per-object critics (on the
#      mean of each fine-tune's estimate and the generic critic's: config ensemble.critics; with
#      PPC_DEMO_ENSEMBLE=2 of the two fine-tunes') and with the oracle (the method's upper bound)
#   6. score proposals vs zero-shot vs refined vs oracle and print the table; write pictures
# Rerunning reuses what is already built, generated and trained (PPC_DEMO_FORCE=1 redoes the
# refinement and scoring). Outputs: PPC_DEMO_OUT (default demo_out/).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${PPC_DEMO_OUT:-$root/demo_out}
build=${PPC_BUILD_DIR:-$root/build}
objects=${PPC_DEMO_OBJECTS:-1,2,3,4}
test_frames=${PPC_DEMO_TEST_FRAMES:-40}
init=${PPC_DEMO_INIT:-generic}   # what each per-object critic starts from: generic, none, or a critic file
# the side the proposal is rendered at before the resize to the 128-px input (model.render_size;
# 0 = the profile's, input/2): a fine-tune may change it, the generic critic was pretrained at 64, then 128
render_size=${PPC_DEMO_RENDER_SIZE:-$([[ $init == none ]] && echo 0 || echo 128)}
[[ $render_size =~ ^[0-9]+$ ]] || { echo "error: PPC_DEMO_RENDER_SIZE '$render_size': a size in px (0 = the profile's)" >&2; exit 2; }
# the randomisation of the training shards (and of the online frames, which take the shards'):
# e.g. configs/datagen/demo_wide.yaml; the test split is always configs/datagen/demo.yaml's
train_datagen=${PPC_DEMO_DATAGEN_CONFIG:-$root/configs/datagen/demo.yaml}
case $init in none) init_flag=() want_init="" ;; *) init_flag=(--init "$init") want_init=$init ;; esac
# critics per object: generic (default) = one half schedule (epochs 6, lr step 3, seed 1), refined
# on the mean of its estimate and the shipped generic critic's (the generic critic keeps the
# fine-tune from walking poses away on images unlike its shards: docs/photoreal.md "The fine-tune
# beside the generic critic"); 2 = two half schedules (seeds 1 and 2) whose mean estimate
# refinement minimises; 1 = one critic on configs/train/demo.yaml's whole schedule, alone
ensemble=${PPC_DEMO_ENSEMBLE:-generic}
half=(--set train.epochs=6 --set train.lr_step_epochs=3)
case $ensemble in
  generic) members=(critics) member_seeds=(1) schedule=("${half[@]}") want_epochs=6 ;;
  1) members=(critics) member_seeds=(1) schedule=() want_epochs=12 ;;
  2) members=(critics critics_2) member_seeds=(1 2) schedule=("${half[@]}") want_epochs=6 ;;
  *) echo "error: PPC_DEMO_ENSEMBLE '$ensemble': generic, 1 or 2 (critics per object)" >&2; exit 2 ;;
esac
start=$(date +%s)

step() { printf '\n== [%4ds] %s\n' $(( $(date +%s) - start )) "$*"; }
# newer OUT IN...: true when OUT exists and is newer than every IN
newer() { local o=$1; shift; [[ -e $o ]] || return 1; for i in "$@"; do [[ $o -nt $i ]] || return 1; done; }

step "dependencies and build"
bash "$root/tools/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" --target ppc_datagen ppc_train ppc_eval
datagen=$build/datagen/ppc_datagen
train=$build/train/ppc_train
eval=$build/eval/ppc_eval

dataset=$out/dataset
mkdir -p "$dataset"
ln -sfn "$root/tools/demo_assets/models" "$dataset/models"

step "training shards (seed 1, $(basename "$train_datagen")) for objects $objects"
"$datagen" --config "$train_datagen" --dataset "$dataset" --obj "$objects" \
  --out "$out/shards" --seed 1

step "occluded BOP test split, $test_frames frames (seed 1001, never seen in training)"
# the targets file sits at the dataset root (BOP's place); older ppc splits kept it in test/
if [[ ! -f $dataset/test_targets_bop19.json && ! -f $dataset/test/test_targets_bop19.json ]]; then
  "$datagen" --config "$root/configs/datagen/demo.yaml" --dataset "$dataset" --obj "$objects" \
    --out "$dataset/test" --format bop --frames "$test_frames" --seed 1001
else
  echo "reusing $dataset/test"
fi

# the shipped generic critic: its averaged weights once the pretraining is complete, else its state
generic_state=("$root"/configs/critics/generic/critic.pt "$root"/configs/critics/generic/checkpoints/last.pt)
for f in "${generic_state[@]}"; do [[ -f $f ]] && { generic_file=$f; break; }; done
# the file a fine-tune starts from (none from scratch): a critic trained before it changed is stale
case $want_init in "") init_file="" ;; generic) init_file=${generic_file:-} ;; *) init_file=$want_init ;; esac

# train.init of a run folder as resolved_config.yaml records it ("" = from scratch, also for runs
# older than the key)
init_of() { sed -n "s/^  init: *//p" "$1/resolved_config.yaml" | sed "s/^'\(.*\)'\$/\1/; s/^\"\(.*\)\"\$/\1/"; }
# model.render_size of a run folder (0 = input/2, also for runs older than the key)
render_size_of() { local v; v=$(sed -n "s/^  render_size: *//p" "$1/resolved_config.yaml"); echo "${v:-0}"; }
# train.epochs and train.seed of a run folder
train_key_of() { sed -n "/^train:/,/^[a-z]/s/^  $2: *//p" "$1/resolved_config.yaml"; }
# a run that ran its whole schedule (an interrupted one writes summary.json too, with completed false)
finished() { grep -qs '"completed": *true' "$1/summary.json"; }
for m in "${!members[@]}"; do
for id in ${objects//,/ }; do
  seed=${member_seeds[$m]}
  train_flags=(--config "$root/configs/train/demo.yaml" --dataset "$dataset" --shards "$out/shards"
               "${init_flag[@]}" --set model.render_size="$render_size" "${schedule[@]}" --set train.seed="$seed")
  dir=$out/${members[$m]}/$(printf 'obj_%06d' "$id")
  step "critic $(( m + 1 )) of ${#members[@]} for object $id -> $dir (init: ${want_init:-none, from scratch}; render size $render_size; $want_epochs epochs, seed $seed)"
  why=""  # a critic that is not what this run would train is moved aside, not reused
  if [[ -f $dir/resolved_config.yaml && $(init_of "$dir") != "$want_init" ]]; then
    why="started from '$(init_of "$dir")', not '$want_init' (PPC_DEMO_INIT)"
  elif [[ -f $dir/resolved_config.yaml && $(render_size_of "$dir") != "$render_size" ]]; then
    why="renders at $(render_size_of "$dir"), not $render_size (PPC_DEMO_RENDER_SIZE)"
  elif [[ -f $dir/resolved_config.yaml && ( $(train_key_of "$dir" epochs) != "$want_epochs" || $(train_key_of "$dir" seed) != "$seed" ) ]]; then
    why="has $(train_key_of "$dir" epochs) epochs, seed $(train_key_of "$dir" seed), not $want_epochs, $seed (PPC_DEMO_ENSEMBLE)"
  elif [[ -f $dir/resolved_config.yaml && -n $init_file && -f $init_file && $init_file -nt $dir/resolved_config.yaml ]]; then
    why="was fine-tuned from an older $init_file"
  fi
  if [[ -n $why ]]; then
    old=$out/critics_replaced/$(basename "$dir").$(date +%s)
    echo "note: $dir $why: moved to $old, training anew"
    mkdir -p "$out/critics_replaced" && mv "$dir" "$old"
  fi
  rc=0
  if finished "$dir"; then
    echo "reusing $dir"
  elif [[ -f $dir/checkpoints/last.pt ]]; then
    echo "note: $dir was interrupted: resuming it"
    "$train" "${train_flags[@]}" --obj "$id" --out "$dir" --resume || rc=$?
  else
    "$train" "${train_flags[@]}" --obj "$id" --out "$dir" || rc=$?
  fi
  [[ $rc == 0 || $rc == 3 ]] || exit "$rc"
  # exit 3: stopped by a signal before the end of its schedule; the table must not be made from it
  if [[ $rc == 3 ]] || ! finished "$dir"; then
    echo "error: $dir stopped before the end of its schedule; rerun tools/demo.sh to resume it" >&2
    exit 1
  fi
done
done

step "proposals: perturbed ground truth (8 deg, 3 % lateral, 6 % depth)"
# written aside and kept only when it differs, so that a rerun reuses the refinements made from it
"$eval" perturb --dataset "$dataset" --split test --out "$out/proposals.new.csv" --seed 3 \
  --obj "$objects"
if cmp -s "$out/proposals.new.csv" "$out/proposals.csv"; then rm "$out/proposals.new.csv"
else mv "$out/proposals.new.csv" "$out/proposals.csv"; fi

critic_summaries=()
for m in "${members[@]}"; do critic_summaries+=("$out/$m"/obj_*/summary.json); done
# the second critic of each object (the generic one, or the seed-2 fine-tune) enters the objective
# (the mean of both estimates), each critic on configs/eval/demo.yaml's ensemble.test_views (2 of
# the single critic's 4 views: the same forward passes per candidate; docs/demo.md "Test views")
case $ensemble in
  2) ensemble_set=(--set ensemble.critics="$out/${members[1]}") ;;
  generic) ensemble_set=(--set ensemble.critics=generic) && critic_summaries+=(${generic_file:+"$generic_file"}) ;;
  *) ensemble_set=() ;;
esac
# The two refinements run side by side (each is mostly one thread): the zero-shot one in the
# background with its own log, printed when it is done.
step "refine with the per-object critics, and beside it with the generic critic alone (zero-shot: no training on these objects)"
zero_shot_pid=
if [[ -z ${generic_file:-} ]]; then
  echo "error: no shipped generic critic in $root/configs/critics/generic (critic.pt or checkpoints/last.pt)" >&2
  exit 1
elif [[ ${PPC_DEMO_FORCE:-0} != 1 ]] && newer "$out/zero_shot.csv" "$out/proposals.csv" "$generic_file"; then
  echo "reusing $out/zero_shot.csv"
else
  "$eval" refine --config "$root/configs/eval/demo.yaml" --dataset "$dataset" --split test \
    --proposals "$out/proposals.csv" --critics generic --out "$out/zero_shot.csv" --batch-frames 8 \
    > "$out/zero_shot.log" 2>&1 &
  zero_shot_pid=$!
fi
# refined.csv is reused only when it was made with this objective (refined.objective says which:
# a demo_out of the pair's default must not pass its table off as this one's)
objective="--critics $out/critics ${ensemble_set[*]}"
if [[ ${PPC_DEMO_FORCE:-0} != 1 ]] && newer "$out/refined.csv" "$out/proposals.csv" "${critic_summaries[@]}" &&
   [[ $(cat "$out/refined.objective" 2>/dev/null) == "$objective" ]]; then
  echo "reusing $out/refined.csv"
else
  rm -f "$out/refined.objective"
  "$eval" refine --config "$root/configs/eval/demo.yaml" --dataset "$dataset" --split test \
    --proposals "$out/proposals.csv" --critics "$out/critics" "${ensemble_set[@]}" --out "$out/refined.csv" \
    --montage-dir "$out/montages" --montage-count 6 --batch-frames 8
  echo "$objective" > "$out/refined.objective"
fi
if [[ -n $zero_shot_pid ]]; then
  if ! wait "$zero_shot_pid"; then
    cat "$out/zero_shot.log" >&2
    echo "error: the zero-shot refinement failed (log above: $out/zero_shot.log)" >&2
    exit 1
  fi
  grep -v '^refine frames' "$out/zero_shot.log" | tail -n 2
fi

step "refine with the oracle critic (true eq. 1 error: the upper bound)"
"$eval" refine --config "$root/configs/eval/demo.yaml" --dataset "$dataset" --split test \
  --proposals "$out/proposals.csv" --critics oracle --out "$out/refined_oracle.csv"

step "error-function sweeps (paper fig. 1)"
first_frames=$(python3 - "$dataset/test" "$objects" <<'PY'
import json, sys, glob, os
objects = {int(o) for o in sys.argv[2].split(",")}
rows = []  # the first three images of the first scene, each with its first instance of a demo object
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*", "scene_gt.json")))[:1]:
    scene = int(os.path.basename(os.path.dirname(path)))
    gt = json.load(open(path))
    for im in sorted(gt, key=int):
        ids = [g["obj_id"] for g in gt[im] if g["obj_id"] in objects]
        if ids and len(rows) < 3:
            rows.append(f"{scene}:{int(im)}:{ids[0]}")
print(",".join(rows))
PY
)
"$eval" sweep --config "$root/configs/eval/demo.yaml" --dataset "$dataset" --split test \
  --critics "$out/critics" "${ensemble_set[@]}" --frames "$first_frames" --out "$out/sweeps"

step "scores: proposals vs zero-shot generic vs refined (per-object critics) vs oracle"
"$eval" score --dataset "$dataset" --split test --results "$out/proposals.csv" \
  --results "$out/zero_shot.csv" --results "$out/refined.csv" --results "$out/refined_oracle.csv" \
  --obj "$objects" --table md --out "$out/scores"

cat <<TXT

Demo finished in $(( $(date +%s) - start )) s. Outputs under $out:
  scores/scores.{md,json,tex,csv}  the table above (proposals | zero_shot: the generic critic alone |
                                   refined: per-object critics, init ${want_init:-none}, ${#members[@]} per object$([[ $ensemble == generic ]] && echo ', beside the generic one') | oracle)
  montages/                        observed vs rendered patches at start, iteration 10, end
  sweeps/                          estimated vs true error along a rotation (paper fig. 1)
  critics*/obj_*/training_curves.png, summary.json  training curves and validation metrics
TXT
