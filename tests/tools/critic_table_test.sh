#!/usr/bin/env bash
# critic_table_test.sh BUILD_DIR SOURCE_DIR: tools/critic_table.sh (issue 13 part 5's table) on a
# small held-out object 5 set with the generic row only (no training): bad settings fail before any
# work; the table has the proposals, generic and oracle rows, the oracle at 100 on every recall,
# validation.json of the generic row has its near range by kind, a second run reuses the
# shards and the split and writes the same table, and an interrupted row is resumed, not reused.
set -euo pipefail
build=$1 source=$2
rm -rf work && mkdir work
expect_error() {  # expect_error MESSAGE VAR=VALUE...: the script fails, saying MESSAGE
  local want=$1; shift
  if env PPC_BUILD_DIR="$build" "$@" bash "$source/tools/critic_table.sh" work/bad >work/args.log 2>&1; then
    echo "critic_table.sh with $* succeeded; expected: $want"; exit 1; fi
  grep -q "$want" work/args.log || { echo "critic_table.sh with $*: expected '$want', got:"; cat work/args.log; exit 1; }
}
expect_error "unknown row 'best'" PPC_TABLE_ROWS="generic best"
expect_error "PPC_TABLE_OBJ 'five'" PPC_TABLE_OBJ=five
expect_error "PPC_TABLE_GENERIC work/none.pt" PPC_TABLE_GENERIC=work/none.pt
if PPC_BUILD_DIR=$build bash "$source/tools/critic_table.sh" >/dev/null 2>&1; then echo "no OUT accepted"; exit 1; fi
[[ ! -e work/bad ]] || { echo "critic_table.sh made work/bad after a usage error"; exit 1; }

run() {
  PPC_BUILD_DIR=$build PPC_TABLE_ROWS=generic PPC_TABLE_FRAMES=3 PPC_TABLE_SHARD_FRAMES=20 \
    PPC_TABLE_VAL_SAMPLES=24 bash "$source/tools/critic_table.sh" work/t >work/run$1.log 2>&1 || {
    tail -30 work/run$1.log; exit 1; }
}
run 1
/usr/bin/python3 - work/t <<'PY'
import json, sys
out = sys.argv[1]
lines = [l for l in open(f"{out}/critic_table.md") if l.startswith("| ")]
rows = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]] for l in lines[1:]}
assert set(rows) == {"proposals", "generic", "oracle"}, rows
head = [c.strip() for c in lines[0].split("|")[2:-1]]
oracle = dict(zip(head, rows["oracle"]))
for k in ("ADD(-S)", "reproj-s-5px", "5cm/5deg-s"):
    assert oracle[k] == "100.0", (k, oracle)
generic = dict(zip(head, rows["generic"]))
v = json.load(open(f"{out}/val/generic/validation.json"))
assert v["count"] == 24, v
assert generic["Spearman"] == f"{v['val_spearman']:.3f}", (generic, v)
assert sum(k["count"] for k in v["near_by_kind"].values()) == v["count_near"], v
assert -1 <= v["val_spearman"] <= 1
scores = json.load(open(f"{out}/scores.json"))
assert scores["proposals"]["mean"]["instances"] == 3, scores["proposals"]["mean"]
PY
cp work/t/critic_table.md work/first.md
run 2
grep -q "0 frames (0 occluded) in 0 shards built" work/run2.log || { echo "the second run rebuilt the shards"; exit 1; }
cmp work/first.md work/t/critic_table.md || { echo "the second run's table differs"; exit 1; }

# A row's run that was interrupted (summary.json written with completed false, no critic.pt) is
# resumed to the end of its schedule, not reused as if finished; a finished one is reused.
short="train.epochs=2 train.batches_per_epoch=2 train.batch_size=4 data.val_samples=8"
scratch=work/t/critics/scratch/obj_000005
sets=(); for kv in $short; do sets+=(--set "$kv"); done
"$build/train/ppc_train" --config "$source/configs/train/demo.yaml" --dataset work/t/data --obj 5 \
  --shards work/t/shards --out "$scratch" "${sets[@]}" --stop-after-minutes 0.00001 >work/stop.log 2>&1 && rc=0 || rc=$?
[[ $rc == 3 ]] || { echo "a run stopped before its schedule's end exited $rc, not 3"; cat work/stop.log; exit 1; }
grep -qs '"completed": false' "$scratch/summary.json" || { echo "the stopped run is not marked incomplete"; cat "$scratch/summary.json"; exit 1; }
[[ ! -f $scratch/critic.pt ]] || { echo "a stopped run wrote critic.pt"; exit 1; }
run_rows() {
  PPC_BUILD_DIR=$build PPC_TABLE_ROWS="generic scratch" PPC_TABLE_FRAMES=3 PPC_TABLE_SHARD_FRAMES=20 \
    PPC_TABLE_VAL_SAMPLES=24 PPC_TABLE_TRAIN_SET="$short" bash "$source/tools/critic_table.sh" work/t >work/run$1.log 2>&1 || {
    tail -30 work/run$1.log; exit 1; }
}
run_rows 3
grep -q "$scratch was interrupted: resuming it" work/run3.log || { echo "the interrupted run was not resumed:"; cat work/run3.log; exit 1; }
grep -qs '"completed": true' "$scratch/summary.json" || { echo "the resumed run did not finish"; cat "$scratch/summary.json"; exit 1; }
[[ $(grep -c '^[0-9]' "$scratch/epochs.csv") == 2 ]] || { echo "epochs lost or repeated:"; cat "$scratch/epochs.csv"; exit 1; }
grep -q '^| scratch |' work/t/critic_table.md || { echo "no scratch row"; cat work/t/critic_table.md; exit 1; }
run_rows 4
grep -q "reusing $scratch" work/run4.log || { echo "the finished run was not reused"; exit 1; }
# The pair row (tools/demo.sh's default): two critics, seeds 1 and 2, refined on their mean: its
# refinement is that of --critics pair --set ensemble.critics=pair_2, not of pair alone.
PPC_BUILD_DIR=$build PPC_TABLE_ROWS="pair" PPC_TABLE_FRAMES=3 PPC_TABLE_SHARD_FRAMES=20 PPC_TABLE_VAL_SAMPLES=24 \
  PPC_TABLE_TRAIN_SET="$short" bash "$source/tools/critic_table.sh" work/t >work/run5.log 2>&1 || { tail -30 work/run5.log; exit 1; }
for m in pair:1 pair_2:2; do
  seed=$(sed -n '/^train:/,/^[a-z]/s/^  seed: *//p' "work/t/critics/${m%%:*}/obj_000005/resolved_config.yaml")
  [[ $seed == "${m#*:}" ]] || { echo "critic ${m%%:*} has seed '$seed', not ${m#*:}"; exit 1; }
done
grep -q '^| pair | *| *| *| *|' work/t/critic_table.md || { echo "no pair row without validation:"; cat work/t/critic_table.md; exit 1; }
refine() {
  "$build/eval/ppc_eval" refine --config "$source/configs/eval/demo.yaml" --dataset work/t/data --split test \
    --proposals work/t/refined/proposals.csv --critics work/t/critics/pair "$@" >work/refine.log 2>&1 || { cat work/refine.log; exit 1; }
}
poses() { cut -d, -f1-6 "$1"; }  # the time column is measured, the poses are seeded
refine --set ensemble.critics=work/t/critics/pair_2 --out work/pair_by_hand.csv
cmp <(poses work/pair_by_hand.csv) <(poses work/t/refined/pair.csv) || { echo "the pair row is not the ensemble's refinement"; exit 1; }
refine --out work/pair_alone.csv
if cmp -s <(poses work/pair_alone.csv) <(poses work/t/refined/pair.csv); then echo "the pair row refined as its first critic alone"; exit 1; fi
echo "critic_table.sh: errors before work, oracle 100, generic validated, rerun reuses and agrees, interrupted rows resume, the pair row is the ensemble"
