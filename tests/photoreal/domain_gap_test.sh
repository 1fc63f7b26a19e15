#!/usr/bin/env bash
# domain_gap_test.sh BUILD_DIR DATASET SOURCE_DIR: tools/domain_gap.sh on a copy of the shipped
# photoreal split without critics. The Phong twin must pass the independent geometry check
# (check_split.py: rasterised models vs its masks and depth, gt_info recomputed), the proposals
# must be one file for both splits (the script checks it), and the table must show the same
# proposal recalls on both splits and the oracle at 100.
set -euo pipefail
build=$1 dataset=$2 source=$3
rm -rf work && mkdir work && cp -r "$dataset" work/ds
PPC_BUILD_DIR=$build bash "$source/tools/domain_gap.sh" work/ds test_photoreal work/gap 2>work/gap.log >/dev/null || {
  tail -20 work/gap.log; exit 1; }
/usr/bin/python3 "$source/tools/photoreal/check_split.py" --dataset work/ds --split test_photoreal_phong
/usr/bin/python3 - work/gap/domain_gap.md <<'PY'
import sys
rows = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]]
        for l in open(sys.argv[1]).read().split("\n\n")[0].splitlines()[2:]}
p, o = rows["proposals"], rows["oracle"]
pairs = [(p[i], p[i + 1]) for i in range(0, len(p), 2)]
if any(a != b for a, b in pairs) or o[:6] != ["100.0"] * 6 or set(rows) != {"proposals", "oracle"}:
    sys.exit(f"domain_gap: unexpected table {rows}")
print(f"domain_gap: proposals {p}, oracle {o}")
PY
