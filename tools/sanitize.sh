#!/usr/bin/env bash
# Builds ppc with AddressSanitizer + UndefinedBehaviorSanitizer (g++, -DPPC_SANITIZE=address,undefined)
# in build-asan/ and runs the whole suite under it (docs/testing.md "Sanitizers").
# Usage: tools/sanitize.sh [ctest args...]   (PPC_ASAN_BUILD_DIR overrides the build folder,
#        PPC_JOBS the parallelism, PPC_SANITIZE the sanitizer list, PPC_ASAN_OPT the optimisation, -O1)
# Any ASan report (overflow, use after free, leak) or UBSan report fails the test that hit it: the
# runtime options below make both abort with a non-zero exit.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PPC_ASAN_BUILD_DIR:-$root/build-asan}
jobs=${PPC_JOBS:-$(nproc)}
bash "$root/tools/install_deps.sh"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
start=$(date +%s)
# -O1, as the ASan documentation advises: the instrumented -O3 build of the libtorch-including sources
# took hours on a 2-core machine, and -O1 keeps the checks (and stacks) as good.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="${PPC_ASAN_OPT:--O1} -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELEASE="${PPC_ASAN_OPT:--O1} -DNDEBUG" -DPPC_SANITIZE="${PPC_SANITIZE:-address,undefined}" \
  "${launcher[@]}" >/dev/null
nice -n 10 cmake --build "$build" -j "$jobs"
built=$(date +%s)

# The runtime options of every process the tests start (our executables; python3 and bash ignore
# them). tools/sanitizers/ holds the suppressions, each with why it is there.
supp=$root/tools/sanitizers
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1:check_initialization_order=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$supp/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp}

cd "$build"
set +e
ctest --output-on-failure -j "$jobs" --timeout 3600 -LE slurm "$@" 2>&1 | tee "$build/sanitize.log"
rc=${PIPESTATUS[0]}
set -e
end=$(date +%s)
reports=$(grep -cE 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$build/sanitize.log" || true)
echo "sanitize.sh: build $((built - start)) s, tests $((end - built)) s; ctest exit $rc; $reports sanitizer report(s) (log: $build/sanitize.log)"
exit "$rc"
