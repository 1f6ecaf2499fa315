#!/usr/bin/env bash
# Prints a Python >= 3.11 interpreter: 3.12 preferred (the container's), then any 3.11+.
set -euo pipefail
candidates=()
if command -v pyenv >/dev/null 2>&1; then
  v=$(pyenv versions --bare 2>/dev/null | grep -E '^3\.12(\.|$)' | tail -n 1 || true)
  [ -n "$v" ] && candidates+=("$(pyenv prefix "$v")/bin/python3.12")
fi
candidates+=(python3.12 python3.13 python3.11 python3)
for py in "${candidates[@]}"; do
  if command -v "$py" >/dev/null 2>&1 && "$py" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
    command -v "$py"
    exit 0
  fi
done
echo "find-python: no Python >= 3.11 found" >&2
exit 1
