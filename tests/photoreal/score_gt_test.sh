#!/usr/bin/env bash
# score_gt_test.sh PPC_EVAL DATASET TOOLS: the shipped photoreal split's ground truth, written as a
# BOP results CSV by check_split.py, must score 100 on every recall with `ppc_eval score`, with the
# split's test_targets_bop19.json, and cover every instance.
set -euo pipefail
eval_bin=$1 dataset=$2 tools=$3
/usr/bin/python3 "$tools/check_split.py" --dataset "$dataset" --split test_photoreal \
  --write-gt-csv gt.csv >/dev/null
"$eval_bin" score --dataset "$dataset" --split test_photoreal --results gt.csv \
  --targets "$dataset/test_targets_bop19.json" --json scores.json >/dev/null
/usr/bin/python3 - scores.json "$dataset" <<'PY'
import glob, json, os, sys
scores = json.load(open(sys.argv[1]))
bad = [(o, k, v) for o, row in scores.items() for k, v in row.items()
       if k not in ("instances", "bop_instances", "symmetric") and v != 100.0]
targets = json.load(open(os.path.join(sys.argv[2], "test_targets_bop19.json")))
n = sum(t["inst_count"] for t in targets)
if bad or scores["mean"]["instances"] != n:
    sys.exit(f"score_gt: recalls below 100: {bad}; instances {scores['mean']['instances']} vs {n}")
print(f"score_gt: {len(scores) - 1} objects, {n} instances, every recall 100")
PY
