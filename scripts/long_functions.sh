#!/usr/bin/env bash
# Lists the non-test functions longer than 80 lines (lizard, from .venv) and fails when one is not
# in scripts/long_functions.allow, where each exception says why it stays long.
#   scripts/long_functions.sh          check (CI)
#   scripts/long_functions.sh --list   every function over 80 lines, allowed or not
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
LIZARD="${ROOT}/.venv/bin/lizard"
[[ -x "$LIZARD" ]] || { echo "long-functions: $LIZARD not found (scripts/deps.sh installs it)" >&2; exit 2; }
MAX_LINES=80
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' | grep -v -E '^(tests|bench)/')
# -C 1000: report on length only (lizard also warns on cyclomatic complexity by default).
long=$("$LIZARD" -l cpp -L "$MAX_LINES" -C 1000 -w "${files[@]}" 2>/dev/null |
       sed -E 's/^([^:]+):([0-9]+):.*warning: ([^ ]+) has .* ([0-9]+) length.*/\1 \3 \4/' || true)
if [[ "${1:-}" == "--list" ]]; then
  echo "${long:-(none)}"
  exit 0
fi
bad=0
while read -r file func length; do
  [[ -z "${file:-}" ]] && continue
  if ! grep -q -E "^${file//./\\.} ${func//./\\.}( |$)" scripts/long_functions.allow 2>/dev/null; then
    echo "long-functions: ${file}: ${func} is ${length} lines (limit ${MAX_LINES}); split it by stage," \
         "or add it with the reason to scripts/long_functions.allow" >&2
    bad=1
  fi
done <<< "$long"
n=$(grep -c . <<< "${long}" || true)
if ((bad)); then exit 1; fi
echo "long-functions: $n function(s) over ${MAX_LINES} lines outside tests, all listed in scripts/long_functions.allow"
