#!/usr/bin/env bash
# The domain gap of ppc's refiner (issue 12 part 2): the same proposals refined on a BOP split
# (e.g. the photorealistic tests/photoreal/data test_photoreal) and on its Phong twin (the same
# frames, cameras and poses rendered by ppc_datagen --like), by one or more critics and by the oracle.
#   tools/domain_gap.sh DATASET SPLIT [CRITICS ...] OUT
#   CRITICS: [NAME=]SOURCE, SOURCE as ppc_eval refine --critics takes it (a folder of obj_XXXXXX/
#   critics, 'generic', a checkpoint file); NAME (default 'critics', so unnamed only when there is
#   one) names its row, e.g. narrow=demo_out/critics wide=demo_wide/critics zero_shot=generic
#   1. the Phong twin DATASET/SPLIT_phong (ppc_datagen --format bop --like; finished scenes are kept)
#   2. proposals by ppc_eval perturb with one seed on both splits; they must be the same file
#      (scene_gt is identical), else the script stops
#   3. ppc_eval refine with each CRITICS (an object without a critic in some folder is left out of
#      every row, with a note: every row scores the same instances) and with the oracle, on both splits
#   4. ppc_eval score of each split (its own targets file) and one Markdown table of both
#   5. for each CRITICS on both splits: refinement montages (OUT/SPLIT/montages_NAME/) and
#      error-function sweeps of the first scored instance of the first images (OUT/SPLIT/sweeps_NAME/)
# Without CRITICS only proposals and oracle are compared. Environment:
# PPC_BUILD_DIR (build), PPC_GAP_DATAGEN_CONFIG (configs/datagen/demo.yaml), PPC_GAP_EVAL_CONFIG
# (configs/eval/demo.yaml), PPC_GAP_EVAL_SET ("key=value ...", --set of every refinement and sweep,
# e.g. "second_opinion.critics=generic"; ensemble.* keys, e.g. "ensemble.critics=DIR", are left out
# of the oracle's), PPC_GAP_TWIN_SEED (1), PPC_GAP_PROPOSAL_SEED (3), PPC_GAP_SWEEPS (3
# images, 0: none), PPC_GAP_MONTAGES (4).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() { echo "usage: $0 DATASET SPLIT [[NAME=]CRITICS ...] OUT" >&2; exit 2; }
[[ $# -ge 3 ]] || usage
dataset=$1 split=$2 out=${!#}
sources=("${@:3:$#-3}")
names=() critic_sources=()
for c in "${sources[@]}"; do
  [[ $c == - || -z $c ]] && continue   # the old "no critics" placeholder
  if [[ $c == *=* ]]; then name=${c%%=*} src=${c#*=}; else name=critics src=$c; fi
  [[ $name =~ ^[A-Za-z][A-Za-z0-9_]*$ && $name != proposals && $name != oracle ]] || {
    echo "error: critics name '$name' (of '$c'): letters, digits and '_', not 'proposals' or 'oracle'" >&2; exit 2; }
  for n in "${names[@]}"; do [[ $n != "$name" ]] || { echo "error: two critics named '$name': give each NAME=SOURCE" >&2; exit 2; }; done
  names+=("$name") critic_sources+=("$src")
done
build=${PPC_BUILD_DIR:-$root/build}
datagen_config=${PPC_GAP_DATAGEN_CONFIG:-$root/configs/datagen/demo.yaml}
eval_config=${PPC_GAP_EVAL_CONFIG:-$root/configs/eval/demo.yaml}
eval_set=()   # PPC_GAP_EVAL_SET="key=value ...": --set overrides of every refinement and sweep
oracle_set=() # the same without ensemble.* (the oracle is exact: no critic is averaged into it)
for kv in ${PPC_GAP_EVAL_SET:-}; do
  eval_set+=(--set "$kv")
  [[ $kv == ensemble.* ]] || oracle_set+=(--set "$kv")
done
twin_seed=${PPC_GAP_TWIN_SEED:-1}
proposal_seed=${PPC_GAP_PROPOSAL_SEED:-3}
sweeps=${PPC_GAP_SWEEPS:-3}       # images whose first scored instance gets error-function sweeps
montages=${PPC_GAP_MONTAGES:-4}   # refinement montages per critics row and split
datagen=$build/datagen/ppc_datagen
eval=$build/eval/ppc_eval
py=/usr/bin/python3
for exe in "$datagen" "$eval"; do
  [[ -x $exe ]] || { echo "error: no $exe; build it: cmake --build $build --target ppc_datagen ppc_eval" >&2; exit 1; }
done
[[ -d $dataset/$split ]] || { echo "error: no split folder $dataset/$split; are DATASET and SPLIT right?" >&2; exit 1; }
for src in "${critic_sources[@]}"; do
  [[ $src == generic || -e $src ]] || { echo "error: critics $src is neither a folder, a checkpoint nor 'generic'" >&2; exit 1; }
done
twin=${split}_phong
mkdir -p "$out"
rm -f "$out/note.txt"
step() { printf '\n== %s\n' "$*" >&2; }

# The targets file of a split as ppc looks for it (core/io/bop/dataset.h FindTargetsPath), else
# DATASET/test_targets_bop19.json when there is no split "test" (bop_twin.cc); none: every instance.
targets_of() {
  local s=$1
  for f in "$dataset/${s}_targets_bop19.json" "$dataset/$s/test_targets_bop19.json"; do
    [[ -f $f ]] && { echo "$f"; return; }
  done
  [[ -f $dataset/test_targets_bop19.json && ! -d $dataset/test && $s == "$split" ]] && echo "$dataset/test_targets_bop19.json"
  return 0
}

step "Phong twin $dataset/$twin of $dataset/$split (seed $twin_seed, $datagen_config)"
"$datagen" --config "$datagen_config" --dataset "$dataset" --format bop --like "$dataset/$split" \
  --out "$dataset/$twin" --seed "$twin_seed"

# Objects: every obj_id of the split's ground truth; with critics only those that have one.
all_ids=$("$py" - "$dataset/$split" <<'EOF'
import json, pathlib, sys
ids = {g["obj_id"] for f in pathlib.Path(sys.argv[1]).glob("*/scene_gt.json")
       for gts in json.load(open(f)).values() for g in gts}
print(",".join(str(i) for i in sorted(ids)))
EOF
)
ids=$all_ids
for src in "${critic_sources[@]}"; do
  [[ -d $src ]] || continue   # 'generic' or one checkpoint: a critic for every object
  have=() missing=()
  for id in ${ids//,/ }; do
    d=$src/$(printf 'obj_%06d' "$id")
    if compgen -G "$d/*.pt" >/dev/null || compgen -G "$d/checkpoints/*.pt" >/dev/null; then have+=("$id"); else missing+=("$id"); fi
  done
  [[ ${#have[@]} -gt 0 ]] || { echo "error: no critic in $src for any of objects $ids (expected $src/obj_XXXXXX/critic.pt)" >&2; exit 1; }
  ids=$(IFS=,; echo "${have[*]}")
  [[ ${#missing[@]} -eq 0 ]] || echo "note: no critic in $src for object(s) $(IFS=,; echo "${missing[*]}"): left out of every row (proposals, critics, oracle); scored objects: $ids" | tee -a "$out/note.txt" >&2
done

for s in "$split" "$twin"; do
  mkdir -p "$out/$s"
  step "$s: proposals (ppc_eval perturb --seed $proposal_seed, objects $ids)"
  "$eval" perturb --dataset "$dataset" --split "$s" --obj "$ids" --seed "$proposal_seed" --out "$out/$s/proposals.csv"
done
cmp -s "$out/$split/proposals.csv" "$out/$twin/proposals.csv" || {
  echo "error: the proposals of $split and $twin differ ($out/*/proposals.csv); is scene_gt.json of the twin the source's?" >&2; exit 1; }
echo "the proposals of $split and $twin are the same file ($(($(wc -l < "$out/$split/proposals.csv") - 1)) rows)" >&2

# The frames of the sweeps (paper fig. 1): the first scored instance of each of the first
# PPC_GAP_SWEEPS images of the split (the same on the twin).
sweep_frames=$("$py" - "$dataset/$split" "$ids" "$sweeps" <<'EOF'
import json, pathlib, sys
ids, n = {int(i) for i in sys.argv[2].split(",")}, int(sys.argv[3])
rows = []
for f in sorted(pathlib.Path(sys.argv[1]).glob("*/scene_gt.json")):
    gt = json.load(open(f))
    for im in sorted(gt, key=int):
        hit = [g["obj_id"] for g in gt[im] if g["obj_id"] in ids]
        if hit and len(rows) < n:
            rows.append(f"{int(f.parent.name)}:{int(im)}:{hit[0]}")
print(",".join(rows))
EOF
)
methods=("${names[@]}" oracle)
for s in "$split" "$twin"; do
  results=(--results "$out/$s/proposals.csv")
  for i in "${!methods[@]}"; do
    m=${methods[$i]} source_dir=oracle
    [[ $m == oracle ]] || source_dir=${critic_sources[$i]}
    step "$s: refine with $m ($source_dir)"
    montage=() row_set=("${oracle_set[@]}")
    [[ $m == oracle ]] || montage=(--montage-dir "$out/$s/montages_$m" --montage-count "$montages") row_set=("${eval_set[@]}")
    "$eval" refine --config "$eval_config" "${row_set[@]}" --dataset "$dataset" --split "$s" --proposals "$out/$s/proposals.csv" \
      --critics "$source_dir" --out "$out/$s/$m.csv" "${montage[@]}"
    results+=(--results "$out/$s/$m.csv")
    if [[ $m != oracle && -n $sweep_frames ]]; then
      step "$s: error-function sweeps of $m ($sweep_frames)"
      "$eval" sweep --config "$eval_config" "${eval_set[@]}" --dataset "$dataset" --split "$s" --critics "$source_dir" \
        --frames "$sweep_frames" --out "$out/$s/sweeps_$m" > /dev/null
    fi
  done
  targets=$(targets_of "$s")
  step "$s: score (targets: ${targets:-every instance})"
  "$eval" score --dataset "$dataset" --split "$s" --obj "$ids" "${results[@]}" ${targets:+--targets "$targets"} \
    --json "$out/$s/scores.json" --out "$out/$s/scores" > "$out/$s/score.txt"
  cat "$out/$s/score.txt" >&2
done

"$py" - "$out/$split/scores.json" "$out/$twin/scores.json" "$split" "$twin" "${methods[@]}" <<'EOF' | tee "$out/domain_gap.md"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
names, methods = sys.argv[3:5], ["proposals"] + sys.argv[5:]
metrics = [("add_s_0.1d", "ADD(-S)"), ("reproj_s_5px", "reproj-s-5px"), ("cm5_deg5_s", "5cm/5deg-s"), ("ar", "AR")]
cell = lambda v: "-" if v is None else f"{v:.1f}"
head = [f"{title} {n}" for _, title in metrics for n in names]
print(f"| method | {' | '.join(head)} |")
print("|---" * (len(head) + 1) + "|")
for m in methods:
    row = [cell(s[m]["mean"].get(key)) for key, _ in metrics for s in (a, b)]
    print(f"| {m} | {' | '.join(row)} |")
print(f"\nPassing before (proposals), failing after, of {a['proposals']['mean']['instances']} instances:\n")
head = [f"{title} {n}" for _, title in metrics[:3] for n in names]
print(f"| method | {' | '.join(head)} |")
print("|---" * (len(head) + 1) + "|")
for m in methods[1:]:
    row = []
    for key, _ in metrics[:3]:
        for s in (a, b):
            r = s[m]["regressions_vs_proposals"][key]
            row.append(f"{r['failed_after']} of {r['passed_before']}")
    print(f"| {m} | {' | '.join(row)} |")
EOF
