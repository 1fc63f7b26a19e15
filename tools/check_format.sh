#!/usr/bin/env bash
# Checks that every C++ file of the tree is formatted as .clang-format says (clang-format 14, Debian
# 12's); exit 1 naming the files that are not, with the command that formats them.
#   tools/check_format.sh [ROOT]        (default: this checkout)
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cf=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z $cf ]]; then
  echo "check_format: clang-format not found (tools/install_deps.sh installs it)" >&2
  exit 2
fi
cd "$root"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cc' '*.h')
else
  mapfile -t files < <(find core datagen train eval tests fuzz -name '*.cc' -o -name '*.h' 2> /dev/null | sort)
fi
bad=()
for f in "${files[@]}"; do
  [[ -f $f ]] || continue
  "$cf" --style=file --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if (( ${#bad[@]} )); then
  echo "check_format: ${#bad[@]} of ${#files[@]} file(s) differ from .clang-format:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "format them with: $cf -i --style=file ${bad[*]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted as .clang-format says ($("$cf" --version | sed 's/.*version //'))"
