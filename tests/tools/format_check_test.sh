#!/usr/bin/env bash
# tools/check_format.sh: passes on the tree, and fails naming the file on a tree with one file that
# is not formatted as .clang-format says.
set -euo pipefail
src=${PPC_SOURCE_DIR:?}
bash "$src/tools/check_format.sh" "$src"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/core"
cp "$src/.clang-format" "$tmp/"
printf 'int  f( int a ){return a;}\n' > "$tmp/core/bad.cc"
printf 'int f(int a) { return a; }\n' > "$tmp/core/good.cc"
if bash "$src/tools/check_format.sh" "$tmp" 2> "$tmp/err"; then
  echo "FAIL: check_format passed a badly formatted file"; exit 1
fi
grep -q "core/bad.cc" "$tmp/err"
! grep -q "core/good.cc" "$tmp/err"
echo "ok: the unformatted file was named"
