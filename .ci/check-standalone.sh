#!/usr/bin/env bash
# The repository must stand on its own: no tracked file outside .ci/ may refer to the notes
# folder beside the checkout (../shared), which users do not have. Lists the offending files
# and exits 1; exits 0 when there are none.
set -euo pipefail
cd "$(dirname "$0")/.."
pattern='../shared'
offenders=()
while IFS= read -r -d '' file; do
  case "$file" in .ci/*) continue ;; esac
  [ -f "$file" ] || continue  # tracked but deleted in the work tree
  if grep -q -I -F -e "$pattern" -- "$file"; then offenders+=("$file"); fi
done < <(git ls-files -z)
if [ "${#offenders[@]}" -gt 0 ]; then
  echo "check-standalone: these tracked files refer to '$pattern', outside the repository:" >&2
  printf '  %s\n' "${offenders[@]}" >&2
  echo "Restate what they need in docs/ and drop the reference." >&2
  exit 1
fi
echo "check-standalone: OK (no tracked file outside .ci/ refers to '$pattern')"
