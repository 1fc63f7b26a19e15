#!/usr/bin/env bash
# Installs every Debian package ppc needs to build, test and run the demo.
# Idempotent: quiet and fast when everything is present; runs `apt-get update` first otherwise.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libtorch-dev libgloo-dev  # Gloo headers: multi-process training (train/distributed.h)
  libopencv-dev
  libeigen3-dev
  libassimp-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libepoxy-dev
  libyaml-cpp-dev
  libhdf5-dev
  libcli11-dev
  catch2
  nlohmann-json3-dev
  libspdlog-dev libfmt-dev
  git
  clang-format  # tools/check_format.sh and its test: the C++ files as .clang-format says
  # The test suite's independent checks: h5py opens the shards, torch writes a FlowNet2-S-shaped
  # checkpoint for the converter round trip, numpy recomputes the metrics.
  python3 python3-numpy python3-h5py python3-torch
)
# Optional: Blender 3.4 (Cycles) for the photorealistic test split (tools/make_photoreal.sh);
# installed with --with-blender. The shipped split's tests do not need it.
BLENDER_PACKAGES=(blender)
# Optional: what a bop_toolkit checkout needs for tools/verify_with_bop_toolkit.py (not a test of the
# suite: it needs that external checkout; docs/bop_conformance.md); installed with --with-bop-toolkit.
BOP_TOOLKIT_PACKAGES=(python3-scipy python3-png python3-imageio python3-opencv python3-vispy python3-opengl)
# Optional: clang 14 with libFuzzer and the sanitizer runtimes for the fuzz targets (tools/fuzz.sh,
# docs/testing.md); installed with --with-fuzz. The normal build and tools/sanitize.sh use g++.
FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev libfuzzer-14-dev)

want=("${PACKAGES[@]}")
for arg in "$@"; do
  case $arg in
    --with-python) ;;  # accepted for older scripts: the Python packages are in the default list now
    --with-blender) want+=("${BLENDER_PACKAGES[@]}") ;;
    --with-bop-toolkit) want+=("${BOP_TOOLKIT_PACKAGES[@]}") ;;
    --with-fuzz) want+=("${FUZZ_PACKAGES[@]}") ;;
    *) echo "install_deps: unknown option $arg (--with-blender, --with-bop-toolkit, --with-fuzz)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install_deps: installing ${#missing[@]} package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
