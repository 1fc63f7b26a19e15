#!/usr/bin/env bash
# End-to-end test of the whole pipeline with the real executables on the demo objects, sized to run
# in well under a minute: ppc_datagen (shards + an occluded BOP split) -> ppc_train (a few steps) ->
# ppc_eval perturb -> refine (trained critic and oracle) -> score. Checks the files each stage
# promises, one refined row per proposal, and that the oracle refinement improves the proposals.
# Usage: pipeline_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

mkdir -p "$work/ds"
ln -s "$src/tools/demo_assets/models" "$work/ds/models"
"$build/datagen/ppc_datagen" --config "$src/configs/datagen/demo.yaml" --dataset "$work/ds" --obj 1,2 \
  --out "$work/shards" --frames 12 --seed 1 --set output.frames_per_shard=6
"$build/datagen/ppc_datagen" --config "$src/configs/datagen/demo.yaml" --dataset "$work/ds" --obj 1,2 \
  --out "$work/ds/test" --format bop --frames 4 --seed 99
[[ -f $work/ds/test_targets_bop19.json ]] || fail "no targets file at the dataset root"
[[ -f $work/ds/camera.json ]] || fail "no camera.json at the dataset root"
[[ -f $work/ds/test/000000/depth/000000.png ]] || fail "no depth image in the BOP split"
[[ ! -e $work/ds/test/test_targets_bop19.json ]] || fail "a targets file inside the split"
[[ -z $(find "$work/shards" -name '*.lock') ]] || fail "a lock file left in the shards"
/usr/bin/python3 "$src/tools/check_bop_gt_info.py" --dataset "$work/ds" --split test

"$build/train/ppc_train" --config "$src/configs/train/demo.yaml" --dataset "$work/ds" --obj 1 \
  --shards "$work/shards" --out "$work/critics/obj_000001" \
  --set train.epochs=2 --set train.batches_per_epoch=2 --set train.batch_size=4 \
  --set model.input_size=64 --set data.val_samples=8 --set train.lr_step_epochs=1
for f in summary.json critic.pt training_curves.png resolved_config.yaml train_log.csv; do
  [[ -f $work/critics/obj_000001/$f ]] || fail "ppc_train wrote no $f"
done

"$build/eval/ppc_eval" perturb --dataset "$work/ds" --split test --obj 1 --out "$work/proposals.csv" --seed 3
rows=$(($(wc -l < "$work/proposals.csv") - 1))
(( rows > 0 )) || fail "no proposals"
"$build/eval/ppc_eval" refine --config "$src/configs/eval/demo.yaml" --set refine.iterations=3 \
  --dataset "$work/ds" --split test --proposals "$work/proposals.csv" --critics "$work/critics" \
  --out "$work/refined.csv"
"$build/eval/ppc_eval" refine --config "$src/configs/eval/demo.yaml" --dataset "$work/ds" --split test \
  --proposals "$work/proposals.csv" --critics oracle --out "$work/oracle.csv"
for f in refined oracle; do
  [[ $(($(wc -l < "$work/$f.csv") - 1)) == "$rows" ]] || fail "$f.csv does not have one row per proposal"
done

"$build/eval/ppc_eval" score --dataset "$work/ds" --split test --obj 1 --results "$work/proposals.csv" \
  --results "$work/refined.csv" --results "$work/oracle.csv" --json "$work/scores.json" --table md
python3 - "$work/scores.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
prop, oracle = s["proposals"]["mean"], s["oracle"]["mean"]
assert oracle["reproj_5px"] > prop["reproj_5px"], (prop, oracle)
assert oracle["cm5_deg5"] >= 90.0, oracle
print("e2e: proposals reproj", prop["reproj_5px"], "-> oracle", oracle["reproj_5px"])
PY
# Only the targets, from the file at the dataset root (BOP's place): object 1 in 2 of the 4 frames.
"$build/eval/ppc_eval" score --dataset "$work/ds" --split test --objects 1 \
  --targets "$work/ds/test_targets_bop19.json" --results "$work/proposals.csv" --json "$work/targets.json" > /dev/null
python3 - "$work/targets.json" "$work/ds/test_targets_bop19.json" <<'PY'
import json, sys
s, t = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
want = sum(x["inst_count"] for x in t if x["obj_id"] == 1)
assert s["mean"]["instances"] == want, (s["mean"]["instances"], want)
PY
echo "pipeline e2e: OK"
