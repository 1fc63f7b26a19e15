#!/usr/bin/env bash
# domain_gap_test.sh BUILD_DIR DATASET SOURCE_DIR: tools/domain_gap.sh on a copy of the shipped
# photoreal split without critics. The Phong twin must pass the independent geometry check
# (check_split.py: rasterised models vs its masks and depth, gt_info recomputed), the proposals
# must be one file for both splits (the script checks it), and the table must show the same
# proposal recalls on both splits and the oracle at 100. Bad critics arguments fail first.
set -euo pipefail
build=$1 dataset=$2 source=$3
rm -rf work && mkdir work && cp -r "$dataset" work/ds
# Named critics rows: a name twice, a reserved or malformed name, a source that is not there
# are usage errors before any work.
expect_error() {  # expect_error MESSAGE ARGS...: the script fails, saying MESSAGE
  local want=$1; shift
  if PPC_BUILD_DIR=$build bash "$source/tools/domain_gap.sh" "$@" >work/args.log 2>&1; then
    echo "domain_gap.sh $* succeeded; expected: $want"; exit 1; fi
  grep -q "$want" work/args.log || { echo "domain_gap.sh $*: expected '$want', got:"; cat work/args.log; exit 1; }
}
expect_error "two critics named 'a'" work/ds test_photoreal a=generic a=generic work/x
expect_error "critics name 'oracle'" work/ds test_photoreal oracle=generic work/x
expect_error "critics name '1st'" work/ds test_photoreal 1st=generic work/x
expect_error "is neither a folder" work/ds test_photoreal a=work/nowhere work/x
[[ ! -e work/x/domain_gap.md ]] || { echo "domain_gap.sh wrote a table after a usage error"; exit 1; }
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
