#!/usr/bin/env bash
# tools/lib_graph.py --check: passes on the tree (datagen/, train/, eval/ side by side above core/)
# and fails, naming the file, on a tree where one executable's library links or includes another's.
set -euo pipefail
src=${PPC_SOURCE_DIR:?}
py=/usr/bin/python3
"$py" "$src/tools/lib_graph.py" --check
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/core/util" "$tmp/datagen" "$tmp/train"
echo 'ppc_add_library(ppc_util SRCS a.cc)' > "$tmp/core/util/CMakeLists.txt"
echo 'ppc_add_library(ppc_train_lib SRCS t.cc PUBLIC_LINK_LIBS ppc_util)' > "$tmp/train/CMakeLists.txt"
echo 'ppc_add_library(ppc_datagen_lib SRCS d.cc PUBLIC_LINK_LIBS ppc_util ppc_train_lib)' > "$tmp/datagen/CMakeLists.txt"
printf '#include "train/trainer.h"\n' > "$tmp/datagen/d.cc"
if "$py" "$src/tools/lib_graph.py" --root "$tmp" --check 2> "$tmp/err"; then
  echo "FAIL: --check passed a tree where datagen links train"; exit 1
fi
grep -q "ppc_datagen_lib (datagen/) links ppc_train_lib (train/)" "$tmp/err"
grep -q "datagen/d.cc: includes train/trainer.h" "$tmp/err"
echo "ok: the violations were named"
