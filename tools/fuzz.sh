#!/usr/bin/env bash
# Runs one libFuzzer target of fuzz/ (docs/testing.md "Fuzzing").
#   tools/fuzz.sh TARGET SECONDS [--update-corpus]   fuzz TARGET for SECONDS (or `all`: each in turn)
#   tools/fuzz.sh --seed                             rebuild fuzz/corpus/* from fuzz/make_seeds.py
#   tools/fuzz.sh --merge TARGET                     merge build-fuzz/fuzz-work/TARGET/corpus into fuzz/corpus/TARGET
#   tools/fuzz.sh --list                             the targets
# Builds build-fuzz/ (PPC_FUZZ_BUILD_DIR) with clang-14 and -fsanitize=fuzzer,address,undefined,
# fuzzes at nice 15 starting from fuzz/corpus/TARGET into build-fuzz/fuzz-work/TARGET/, and prints
# the executions, coverage and findings. A crash, leak, timeout (> 10 s per input) or out-of-memory
# (> 2 GB) stops the run and leaves the input in build-fuzz/fuzz-work/TARGET/artifacts/.
# --update-corpus: afterwards, merge (-merge=1, minimising) what the run found into fuzz/corpus/TARGET.
# Needs `tools/install_deps.sh --with-fuzz` (clang-14, libFuzzer).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PPC_FUZZ_BUILD_DIR:-$root/build-fuzz}
targets=(bop_scene_gt bop_scene_gt_info bop_scene_camera bop_camera bop_models_info bop_targets
         results_csv ply_mesh yaml_config)
# Leaks count as findings, except the one of assimp's that tools/sanitizers/lsan.supp explains.
# Inputs are written to TMPDIR (RAM, /dev/shm, where there is one).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tools/sanitizers/lsan.supp:print_suppressions=0}
[[ -d /dev/shm && -w /dev/shm ]] && export TMPDIR=${TMPDIR:-/dev/shm}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

usage() { sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }

build_fuzzers() {
  if ! command -v clang++-14 >/dev/null; then
    echo "fuzz.sh: clang++-14 not found; run tools/install_deps.sh --with-fuzz" >&2
    exit 2
  fi
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_COMPILER=clang++-14 -DPPC_FUZZ=ON -DPPC_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
  nice -n 10 cmake --build "$build" -j "${PPC_JOBS:-2}" --target "$@" >/dev/null
}

# merge_into DEST TARGET SRC...: DEST becomes the minimised union of SRC: libFuzzer's -merge=1 on edge
# coverage alone (-use_counters=0: hit counts are not features), which keeps the committed corpora
# small (tens of KB per target) at the same edges; the full corpus of a run stays in fuzz-work/.
merge_into() {
  local dest=$1 target=$2; shift 2
  local tmp="$build/fuzz-work/$target/merged"
  rm -rf "$tmp" && mkdir -p "$tmp"
  "$build/fuzz/fuzz_$target" -merge=1 -use_counters=0 -timeout=10 -rss_limit_mb=2048 "$tmp" "$@" \
    >"$build/fuzz-work/$target/merge.log" 2>&1
  rm -rf "$dest" && mkdir -p "$dest"
  # Content-named files (libFuzzer's sha1 names): the same input never lands twice.
  cp "$tmp"/* "$dest"/
  echo "fuzz.sh: $target corpus: $(ls "$dest" | wc -l) files, $(du -sk "$dest" | cut -f1) KB"
}

# All in a function: bash reads a script as it runs, and the corpus merge may run long after an
# edit of this file.
main() {
  if [[ ${1:-} == --list ]]; then printf '%s\n' "${targets[@]}"; return 0; fi
  if [[ ${1:-} == --seed ]]; then
    build_fuzzers ppc_fuzzers
    seeds=$(mktemp -d)
    trap 'rm -rf "$seeds"' EXIT
    /usr/bin/python3 "$root/fuzz/make_seeds.py" "$seeds"
    for t in "${targets[@]}"; do
      mkdir -p "$build/fuzz-work/$t"
      merge_into "$root/fuzz/corpus/$t" "$t" "$seeds/$t"
    done
    exit 0
  fi
  if [[ ${1:-} == --merge && $# -eq 2 ]]; then
    build_fuzzers "fuzz_$2"
    merge_into "$root/fuzz/corpus/$2" "$2" "$root/fuzz/corpus/$2" "$build/fuzz-work/$2/corpus"
    exit 0
  fi
  [[ $# -ge 2 ]] || usage
  target=$1 seconds=$2 update=${3:-}
  [[ $seconds =~ ^[0-9]+$ ]] || usage
  if [[ $target == all ]]; then
    for t in "${targets[@]}"; do "${BASH_SOURCE[0]}" "$t" "$seconds" $update; done
    exit 0
  fi
  [[ " ${targets[*]} " == *" $target "* ]] || { echo "fuzz.sh: no target '$target' (--list)" >&2; exit 2; }

  build_fuzzers "fuzz_$target"
  work="$build/fuzz-work/$target"
  rm -rf "$work/artifacts"
  mkdir -p "$work/corpus" "$work/artifacts"
  log="$work/fuzz.log"
  echo "fuzz.sh: fuzzing $target for $seconds s (log: $log)"
  # Past findings (fuzz/regressions/TARGET) seed the run too.
  regressions=()
  [[ -d $root/fuzz/regressions/$target ]] && regressions=("$root/fuzz/regressions/$target")
  start=$(date +%s)
  set +e
  (cd "$work" && nice -n 15 "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$root/fuzz/corpus/$target" \
    "${regressions[@]}") >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' || true)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\) ft: \([0-9]*\) corp: \([0-9]*\/[0-9a-zA-Z]*\).*/cov \1, ft \2, corpus \3/p' <<<"$last")
  findings=$(ls "$work/artifacts" | wc -l)
  echo "fuzz.sh: $target: exit $rc, ${elapsed} s, ${execs:-?} executions, ${cov:-no coverage line}, $findings artifact(s) in $work/artifacts"
  if [[ $rc -ne 0 ]]; then
    grep -E 'ERROR|SUMMARY|runtime error|terminate|what\(\)' "$log" | head -20 >&2 || true
    exit 1
  fi
  if [[ $update == --update-corpus ]]; then
    merge_into "$root/fuzz/corpus/$target" "$target" "$root/fuzz/corpus/$target" "$work/corpus"
  fi
}

main "$@"
