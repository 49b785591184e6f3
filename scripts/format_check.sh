#!/usr/bin/env bash
# Checks that every tracked C++ file follows .clang-format (clang-format 14, Debian 12's). Prints the
# files that do not and exits 1; `make format` fixes them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format >/dev/null || { echo "format-check: clang-format not found (scripts/deps.sh installs it)" >&2; exit 2; }
bad=()
while IFS= read -r f; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    bad+=("$f")
  fi
done < <(git ls-files '*.cpp' '*.hpp')
if ((${#bad[@]})); then
  echo "format-check: ${#bad[@]} file(s) differ from .clang-format (run 'make format'):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "format-check: $(git ls-files '*.cpp' '*.hpp' | wc -l) C++ files follow .clang-format"
