#!/usr/bin/env bash
# The command-line conventions of docs/cli.md, checked on the real executables: --version, --help
# with defaults, exit codes 0 / 1 / 2, results and one-line summaries on stdout, logs, warnings and
# progress on stderr, an in-place progress bar on a terminal and plain lines otherwise.
# Usage: executables_test.sh BUILD_DIR
set -uo pipefail
build=$1
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
datagen=$build/datagen/ppc_datagen train=$build/train/ppc_train eval=$build/eval/ppc_eval
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# run NAME EXPECTED_RC CMD...: runs CMD with stdout and stderr in $work/NAME.{out,err}.
run() {
  local name=$1 want=$2; shift 2
  "$@" >"$work/$name.out" 2>"$work/$name.err"
  local rc=$?
  [[ $rc == "$want" ]] || fail "$name: exit $rc, expected $want: $* (stderr: $(head -c 400 "$work/$name.err"))"
}
has() { grep -qF -- "$2" "$work/$1" || fail "$1 lacks '$2'"; }
lines() { local n; n=$(wc -l <"$work/$1"); [[ $n == "$2" ]] || fail "$1 has $n lines, expected $2"; }

for tool in "$datagen" "$train" "$eval"; do
  name=$(basename "$tool")
  run "$name.version" 0 "$tool" --version
  head -n 1 "$work/$name.version.out" | grep -qE "^$name [0-9a-g]" || fail "$name --version: first line $(head -n 1 "$work/$name.version.out")"
  for lib in libtorch OpenCV GL; do has "$name.version.out" "$lib "; done
  run "$name.unknown" 2 "$tool" --no-such-flag
  has "$name.unknown.err" "$name: usage error:"
  run "$name.help" 0 "$tool" --help
  has "$name.help.out" "--version"
done
# Missing required flags are usage errors; so are out-of-range values the tool checks itself.
run datagen.missing 2 "$datagen" --config x.yaml
has datagen.missing.err "--dataset"
run train.missing 2 "$train" --config x.yaml --dataset d --obj 1 --shards s
run eval.nosub 2 "$eval"
run perturb.range 2 "$eval" perturb --dataset d --out o.csv --depth-frac 2
has perturb.range.err "--depth-frac must be in [0, 1)"
run refine.time 2 "$eval" refine --dataset d --proposals p.csv --critics oracle --out o.csv --time sometimes
# Defaults are shown in --help.
run refine.help 0 "$eval" refine --help
grep -E -- "--batch-frames[^ ]* INT=1|--batch-frames INT \[1\]" "$work/refine.help.out" >/dev/null ||
  fail "refine --help does not show --batch-frames' default 1: $(grep -- --batch-frames "$work/refine.help.out")"
run datagen.help 0 "$datagen" --help
grep -E -- "--format.*hdf5" "$work/datagen.help.out" >/dev/null || fail "datagen --help does not show --format's default"
# A runtime error (a file that is not there) exits 1 and names the file.
run datagen.noconfig 1 "$datagen" --config "$work/none.yaml" --dataset "$work" --obj 1 --out "$work/o"
has datagen.noconfig.err "ppc_datagen: error:"
has datagen.noconfig.err "none.yaml"

# One small BOP split: the summary is one line on stdout, progress and logs go to stderr.
mkdir -p "$work/ds"
ln -s "$src/tools/demo_assets/models" "$work/ds/models"
run datagen.bop 0 "$datagen" --config "$src/configs/datagen/demo.yaml" --dataset "$work/ds" --obj 1 \
  --out "$work/ds/test" --format bop --frames 2 --seed 5
lines datagen.bop.out 1
has datagen.bop.out "ppc_datagen: 2 frames"
has datagen.bop.err "datagen frames: 2 in"
# ppc_datagen objects: a models/ folder, one summary line, same seed same bytes, refusals.
run objects 0 "$datagen" objects --out "$work/objs" --count 4 --seed 3
lines objects.out 1
has objects.out "ppc_datagen objects: 4 objects"
has objects.err "objects: 4 in"
run objects.again 0 "$datagen" objects --out "$work/objs2" --count 4 --seed 3
for f in models_info.json objects.json obj_000004.ply; do
  cmp -s "$work/objs/models/$f" "$work/objs2/models/$f" || fail "objects: same seed, different $f"
done
run objects.exists 1 "$datagen" objects --out "$work/objs" --count 4
has objects.exists.err "--overwrite"
run objects.family 2 "$datagen" objects --out "$work/objs3" --families teapot
has objects.family.err "unknown family 'teapot'"
[[ ! -e $work/objs3 ]] || fail "objects: a refused run left $work/objs3"
run objects.montage 0 "$datagen" objects-montage --models "$work/objs/models" --obj 1-3 --out "$work/objs.png" --cell 64
lines objects.montage.out 1
[[ -s $work/objs.png ]] || fail "objects-montage wrote no PNG"
run objects.pool 1 "$datagen" objects-montage --models "$work/objs/models" --obj 2-9 --out "$work/bad.png"
has objects.pool.err "obj_id 5 (from '2-9')"
# perturb: --obj, and the old --objects spelling still works.
run perturb 0 "$eval" perturb --dataset "$work/ds" --split test --obj 1 --out "$work/p.csv" --seed 3
lines perturb.out 1
has perturb.out "ppc_eval perturb:"
run perturb.old 0 "$eval" perturb --dataset "$work/ds" --split test --objects 1 --out "$work/p_old.csv" --seed 3
cmp -s "$work/p.csv" "$work/p_old.csv" || fail "--objects and --obj give different proposals"
# refine: proposals without a time give a warning line on stderr; the summary is one stdout line.
run refine 0 "$eval" refine --dataset "$work/ds" --split test --proposals "$work/p.csv" --critics oracle \
  --out "$work/r.csv" --set refine.iterations=3
lines refine.out 1
has refine.out "ppc_eval refine:"
grep -E "^\[[0-9:]+\] warning: .*time -1" "$work/refine.err" >/dev/null || fail "no 'warning:' line about time -1"
has refine.err "refine frames: "
# Sharded refine (docs/scaling.md): 2 shards, their summaries, merge, the rerun skip, and the errors.
for i in 0 1; do
  run "refine.shard$i" 0 "$eval" refine --dataset "$work/ds" --split test --proposals "$work/p.csv" --critics oracle \
    --out "$work/shards/s$i.csv" --set refine.iterations=3 --num-shards 2 --shard-index "$i"
  lines "refine.shard$i.out" 1
done
run merge 0 "$eval" merge --out "$work/merged.csv" "$work/shards"
has merge.out "ppc_eval merge: "
[[ $(cut -d, -f1-6 "$work/merged.csv") == $(cut -d, -f1-6 "$work/r.csv") ]] || fail "merged shards differ from one refine run"
run refine.rerun 0 "$eval" refine --dataset "$work/ds" --split test --proposals "$work/p.csv" --critics oracle \
  --out "$work/shards/s1.csv" --set refine.iterations=3 --num-shards 2 --shard-index 1
has refine.rerun.out "already complete"
has refine.rerun.err "info: shard 1 of 2:"
run merge.missing 1 "$eval" merge --out "$work/m2.csv" "$work/shards/s0.csv"
has merge.missing.err "ppc_eval: error: shard 1 of 2 is missing"
[[ ! -e $work/m2.csv ]] || fail "a refused merge wrote its output"
run merge.noout 2 "$eval" merge "$work/shards/s0.csv"
run refine.shardrange 2 "$eval" refine --dataset d --proposals p.csv --critics oracle --out o.csv --num-shards 2 --shard-index 2
has refine.shardrange.err "--shard-index 2 is not in [0, --num-shards 2)"
# On a terminal the progress bar is redrawn in place (carriage returns, a bar); `script` gives a pty.
# The bar is redrawn every 0.25 s, so the run must last longer than that: 40 frames (~2 s here at
# ~23 frames/s; 3 frames finished before the first redraw once datagen got faster).
if command -v script >/dev/null; then
  script -qec "$datagen --config $src/configs/datagen/demo.yaml --dataset $work/ds --obj 1 --out $work/tty \
    --frames 40 --seed 5" /dev/null >"$work/tty.log" 2>&1 || fail "datagen under a pty failed"
  grep -q $'\r' "$work/tty.log" || fail "no carriage return on a terminal"
  grep -qE '\[#+\.*\] [0-9]+/40' "$work/tty.log" || fail "no progress bar on a terminal"
else
  fail "script (bsdutils) is missing: cannot check the terminal progress bar"
fi
if ((failures > 0)); then echo "cli executables: $failures failure(s)"; exit 1; fi
echo "cli executables: OK"
