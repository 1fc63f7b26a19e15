#!/usr/bin/env bash
# refine_tune_test.sh BUILD_DIR SOURCE_DIR: tools/refine_tune.sh on a 2-frame tuning split with the
# shipped generic critic: bad variants fail before any work; the table has the proposals, config
# and variant rows; each variant's overrides reach its refinement (iterations in its summary; a
# list value survives the word splitting even where files named like its glob exist); the split
# is kept by a second run.
set -euo pipefail
build=$1 source=$2
rm -rf work_tune && mkdir work_tune && cd work_tune
touch 0 2  # "[0,2]" would glob to these if the script let the shell expand it
tune() { PPC_BUILD_DIR=$build PPC_TUNE_CRITICS=generic PPC_TUNE_ENSEMBLE= PPC_TUNE_FRAMES=2 PPC_TUNE_OBJECTS=1,2 \
  bash "$source/tools/refine_tune.sh" "$@"; }
for bad in "few" "proposals=refine.iterations=3" "9x=refine.iterations=3"; do
  if tune bad "$bad" >args.log 2>&1; then echo "refine_tune.sh accepted variant '$bad'"; exit 1; fi
  grep -q "error: variant" args.log || { echo "variant '$bad':"; cat args.log; exit 1; }
done
if tune t "few=refine.iterations=3" "few=refine.iterations=4" >args.log 2>&1; then echo "two variants 'few' accepted"; exit 1; fi
[[ ! -e bad && ! -e t ]] || { echo "refine_tune.sh made its OUT after a usage error"; exit 1; }

variants=("few=refine.iterations=3"
          "lat=refine.iterations=3 refine.lateral.schedule.iterations=[0,2] refine.lateral.schedule.multipliers=[1.0,0.1]")
tune t "${variants[@]}" >run1.log 2>&1 || { tail -30 run1.log; exit 1; }
/usr/bin/python3 - t <<'PY'
import json, sys
out = sys.argv[1]
rows = [l.split("|")[1].strip() for l in open(f"{out}/tune_table.md") if l.startswith("| ") and not l.startswith("| row")]
assert rows == ["proposals", "config", "few", "lat"], rows
for name, its in [("config", 40), ("few", 3), ("lat", 3)]:
    s = json.load(open(f"{out}/refined/{name}.summary.json"))
    assert s["iterations"] == its, (name, s["iterations"])
    assert s["rows"] > 0
few, lat = open(f"{out}/refined/few.csv").read(), open(f"{out}/refined/lat.csv").read()
assert few != lat, "the lateral schedule of 'lat' did not reach its refinement"
scores = json.load(open(f"{out}/scores.json"))
assert set(scores) == {"proposals", "config", "few", "lat"}, list(scores)
PY
sum1=$(md5sum t/dataset/test/000000/scene_gt.json)
tune t "few=refine.iterations=3" >run2.log 2>&1 || { tail -30 run2.log; exit 1; }
[[ $(md5sum t/dataset/test/000000/scene_gt.json) == "$sum1" ]] || { echo "the split changed on a rerun"; exit 1; }
grep -q "^| few " t/tune_table.md && ! grep -q "^| lat " t/tune_table.md || { cat t/tune_table.md; exit 1; }
echo "refine_tune_test: ok"
