#!/usr/bin/env bash
# Creates fmu-test/.venv with the pinned packages, their dependencies
# constrained to constraints.txt (idempotent).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
stamp="$venv/.requirements"
if ! cat "$here/requirements.txt" "$here/constraints.txt" | cmp -s - "$stamp" 2>/dev/null; then
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
        -r "$here/requirements.txt" -c "$here/constraints.txt"
    cat "$here/requirements.txt" "$here/constraints.txt" >"$stamp"
fi
echo "$venv"
