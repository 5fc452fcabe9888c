#!/usr/bin/env bash
# Formats every tracked C++ source (not the CMake templates *.in) with the tree's .clang-format (clang-format 14: Debian 12's
# `clang-format` package; `apt install clang-format`). --check lists the files that would change
# and exits 1 if there are any.
#   bash scripts/format.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "format: clang-format is not installed (apt install clang-format)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' | grep -v '^tests/layout/fixture/')
if [[ "${1:-}" == "--check" ]]; then
  bad=0
  for f in "${files[@]}"; do
    if ! clang-format --style=file "$f" | cmp -s - "$f"; then echo "$f"; bad=1; fi
  done
  exit $bad
fi
clang-format --style=file -i "${files[@]}"
