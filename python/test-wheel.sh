#!/usr/bin/env bash
# The Python package as a user gets it: builds the wheel (build-wheel.sh),
# installs it into a fresh venv (target/wheel-venv) with the test tools
# pinned in fmu-test/requirements.txt (libcosimpy among them: the SSP test), and runs python/tests/ against the
# installed package from outside the source tree.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
wheel="$(bash python/build-wheel.sh)"
venv="$root/target/wheel-venv"
rm -rf "$venv"
python3 -m venv "$venv"
pins=$(grep -E '^(numpy|pytest|fmpy|libcosimpy|dask\[distributed\]|matplotlib|nbclient|nbformat|ipykernel)==' fmu-test/requirements.txt)
# shellcheck disable=SC2086
"$venv/bin/pip" install -q "$wheel" $pins -c fmu-test/constraints.txt
echo "installed $(basename "$wheel") ($(du -h "$wheel" | cut -f1)) into $venv"
cd "$venv"
ROCKET_ROOT="$root" "$venv/bin/python" -m pytest "$root/python/tests" -q -p no:cacheprovider --rootdir "$root/python/tests" "$@"
