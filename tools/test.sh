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
# The Slurm self-test (label slurm) starts munged, slurmctld and slurmd, which need a mounted
# /sys/fs/cgroup: not the case in a bare chroot such as ../shared/tools/fresh_debian.sh makes, where
# slurmd fails to start. It runs with PPC_TEST_SLURM=1 (or `ctest -L slurm`; docs/scaling.md).
exclude=()
[[ ${PPC_TEST_SLURM:-0} == 1 ]] || exclude=(-LE slurm)
ctest --output-on-failure -j "$jobs" --timeout 900 "${exclude[@]}" "$@"
