#!/usr/bin/env bash
# Refinement settings tried on a split of their own, so that the splits they are then measured on
# (the demo's, the held-out kettle's, the photoreal one) had no say in choosing them.
#   tools/refine_tune.sh OUT [NAME="key=value ..."] ...
# 1. a BOP test split of the demo objects (ppc_datagen --format bop, configs/datagen/demo.yaml,
#    PPC_TUNE_FRAMES 80 frames, seed 2002: not the demo's 1001, the kettle's 2001 nor a shard's),
#    kept when present
# 2. proposals as the demo makes them (ppc_eval perturb: 8 deg, 3 %, 6 %), seed 5 (the demo's is 3)
# 3. ppc_eval refine with PPC_TUNE_CRITICS (default demo_out/critics) and ensemble.critics
#    PPC_TUNE_ENSEMBLE (default generic, the demo's second critic since session 19; with
#    PPC_DEMO_ENSEMBLE=2's pair demo_out/critics_2; "" for none; with critics 'oracle' or
#    'generic' none unless given), under
#    the config (row 'config': PPC_TUNE_CONFIG, default configs/eval/demo.yaml, as it is) and under
#    each NAME's --set overrides on top of it
# 4. ppc_eval score of all rows; OUT/tune_table.md: ADD(-S), reproj-s-5px, 5cm/5deg-s, AR, the
#    ADD(-S) passes lost (passed with the proposals, failed after) and the refinement's seconds
# Every row is refined anew (a NAME's overrides may have changed). PPC_TUNE_OBJECTS (1,2,3,4),
# PPC_TUNE_MODELS (tools/demo_assets/models), PPC_BUILD_DIR (build) as in tools/demo.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ $# -ge 1 ]] || { echo "usage: $0 OUT [NAME=\"key=value ...\"] ..." >&2; exit 2; }
out=$1
shift
build=${PPC_BUILD_DIR:-$root/build}
objects=${PPC_TUNE_OBJECTS:-1,2,3,4}
frames=${PPC_TUNE_FRAMES:-80}
models=${PPC_TUNE_MODELS:-$root/tools/demo_assets/models}
config=${PPC_TUNE_CONFIG:-$root/configs/eval/demo.yaml}
critics=${PPC_TUNE_CRITICS:-$root/demo_out/critics}
ensemble=${PPC_TUNE_ENSEMBLE-generic}
[[ ! -v PPC_TUNE_ENSEMBLE && $critics == generic ]] && ensemble=""
[[ $critics == oracle ]] && ensemble=""
datagen=$build/datagen/ppc_datagen
eval=$build/eval/ppc_eval
for exe in "$datagen" "$eval"; do
  [[ -x $exe ]] || { echo "error: no $exe; build it: cmake --build $build --target ppc_datagen ppc_eval" >&2; exit 1; }
done
[[ $critics == oracle || $critics == generic || -e $critics ]] || {
  echo "error: PPC_TUNE_CRITICS $critics is neither 'oracle', 'generic', a folder nor a checkpoint" >&2; exit 1; }
[[ -f $models/models_info.json ]] || { echo "error: no $models/models_info.json (PPC_TUNE_MODELS)" >&2; exit 1; }

names=(config) sets=("")
for arg in "$@"; do
  [[ $arg == *=* ]] || { echo "error: variant '$arg': NAME=\"key=value ...\"" >&2; exit 2; }
  name=${arg%%=*}
  [[ $name =~ ^[A-Za-z][A-Za-z0-9_]*$ && $name != proposals ]] || {
    echo "error: variant name '$name' (of '$arg'): letters, digits and '_', not 'proposals'" >&2; exit 2; }
  for n in "${names[@]}"; do [[ $n != "$name" ]] || { echo "error: two variants named '$name'" >&2; exit 2; }; done
  names+=("$name") sets+=("${arg#*=}")
done

mkdir -p "$out/dataset" "$out/refined"
ln -sfn "$(cd "$models" && pwd)" "$out/dataset/models"
if [[ ! -f $out/dataset/test_targets_bop19.json ]]; then
  rm -rf "$out/dataset/test"
  "$datagen" --config "$root/configs/datagen/demo.yaml" --dataset "$out/dataset" --obj "$objects" \
    --out "$out/dataset/test" --format bop --frames "$frames" --seed 2002 | tail -n 1
fi
"$eval" perturb --dataset "$out/dataset" --split test --out "$out/proposals.csv" --seed 5 --obj "$objects" | tail -n 1

results=(--results "$out/proposals.csv")
for i in "${!names[@]}"; do
  flags=()
  [[ -n $ensemble ]] && flags+=(--set ensemble.critics="$ensemble")
  read -r -a kvs <<< "${sets[$i]}"  # split on blanks, no globbing ("[0,20,40]" stays a list)
  for kv in "${kvs[@]}"; do flags+=(--set "$kv"); done
  echo "== ${names[$i]}: ${sets[$i]:-(the config as it is)}"
  "$eval" refine --config "$config" --dataset "$out/dataset" --split test --proposals "$out/proposals.csv" \
    --critics "$critics" "${flags[@]}" --out "$out/refined/${names[$i]}.csv" 2>&1 | tail -n 1
  results+=(--results "$out/refined/${names[$i]}.csv")
done
"$eval" score --dataset "$out/dataset" --split test --obj "$objects" "${results[@]}" --json "$out/scores.json" \
  > "$out/score.txt"

/usr/bin/python3 - "$out" "$critics" "$ensemble" "${names[@]}" <<'EOF' | tee "$out/tune_table.md"
import json, sys
out, critics, ensemble, names = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
scores = json.load(open(f"{out}/scores.json"))
n = scores["proposals"]["mean"]["instances"]
print(f"Tuning split {out}/dataset ({n} instances), critics {critics}" + (f" + {ensemble}" if ensemble else ""))
print()
print("| row | ADD(-S) | reproj-s-5px | 5cm/5deg-s | AR | ADD(-S) passes lost | refine s |")
print("|---|---:|---:|---:|---:|---:|---:|")
for name in ["proposals"] + names:
    m = scores[name]["mean"]
    lost, secs = "-", "-"
    if name != "proposals":
        r = scores[name]["regressions_vs_proposals"]["add_s_0.1d"]
        lost = f"{r['failed_after']} of {r['passed_before']}"
        secs = f"{json.load(open(f'{out}/refined/{name}.summary.json'))['refine_s']:.0f}"
    print(f"| {name} | {m['add_s_0.1d']:.1f} | {m['reproj_s_5px']:.1f} | {m['cm5_deg5_s']:.1f} | {m['ar']:.1f} | {lost} | {secs} |")
EOF
