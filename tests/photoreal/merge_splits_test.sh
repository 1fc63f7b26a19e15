#!/usr/bin/env bash
# merge_splits_test.sh DATASET TOOLS: tools/photoreal/merge_splits.py merges the shipped split with
# itself into four scenes that pass check_split.py, with twice the targets, scenes 3-4 the same
# files as 1-2 and merge.json mapping them back; a root whose models differ is refused, naming the
# file, and so is a target of a missing scene; neither leaves output.
set -euo pipefail
dataset=$1 tools=$2
rm -rf merged merged.tmp other refused refused.tmp
/usr/bin/python3 "$tools/merge_splits.py" --in "$dataset" --in "$dataset" --split test_photoreal --out merged
/usr/bin/python3 "$tools/check_split.py" --dataset merged --split test_photoreal >/dev/null
diff -r "$dataset/test_photoreal/000001" merged/test_photoreal/000003
diff -r "$dataset/test_photoreal/000002" merged/test_photoreal/000004
/usr/bin/python3 - "$dataset" merged <<'PY'
import json, os, sys
src = json.load(open(os.path.join(sys.argv[1], "test_targets_bop19.json")))
out = json.load(open(os.path.join(sys.argv[2], "test_targets_bop19.json")))
shifted = sorted((t["scene_id"] + 2, t["im_id"], t["obj_id"]) for t in src)
assert len(out) == 2 * len(src), (len(out), len(src))
assert sorted((t["scene_id"], t["im_id"], t["obj_id"]) for t in out if t["scene_id"] > 2) == shifted
m = json.load(open(os.path.join(sys.argv[2], "merge.json")))
assert [(s["scene_id"], s["source_scene_id"]) for s in m["scenes"]] == [(1, 1), (2, 2), (3, 1), (4, 2)], m
PY
mkdir other && cp -r "$dataset/models" "$dataset/camera.json" "$dataset/test_targets_bop19.json" other/
ln -s "$dataset/test_photoreal" other/test_photoreal
printf ' ' >> other/models/obj_000005.ply
if /usr/bin/python3 "$tools/merge_splits.py" --in "$dataset" --in other --split test_photoreal --out refused 2>err.txt; then
  echo "merge_splits accepted roots with different models" >&2; exit 1
fi
grep -q "obj_000005.ply: differs" err.txt
test ! -e refused && test ! -e refused.tmp
# A target of a scene the root does not have: refused with its record, nothing left behind.
rm -rf other/models && cp -r "$dataset/models" other/
/usr/bin/python3 -c 'import json,sys; t=json.load(open(sys.argv[1])); t[3]["scene_id"]=9; json.dump(t,open(sys.argv[1],"w"))' other/test_targets_bop19.json
if /usr/bin/python3 "$tools/merge_splits.py" --in "$dataset" --in other --split test_photoreal --out refused 2>err.txt; then
  echo "merge_splits accepted a target of a missing scene" >&2; exit 1
fi
grep -q "record 3: field scene_id 9" err.txt
test ! -e refused && test ! -e refused.tmp
echo "merge_splits: OK"
