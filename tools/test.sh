#!/usr/bin/env bash
# Installs what is missing, builds ppc and runs the whole Catch2 suite through ctest.
# Usage: tools/test.sh [ctest args...]     (PPC_BUILD_DIR overrides the build folder, default build/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PPC_BUILD_DIR:-$root/build}
jobs=${PPC_JOBS:-$(nproc)}
bash "$root/tools/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$jobs"
cd "$build"
ctest --output-on-failure -j "$jobs" --timeout 900 "$@"
