#!/usr/bin/env bash
# Builds the Python package's wheel into target/wheels/: an abi3 wheel for
# CPython >= 3.9, manylinux2014 (maturin linking with zig against glibc 2.17),
# with the FMUs of target/fmu/ inside (rocket_guidance/fmus/, FMI 2.0, and
# rocket_guidance/fmus/fmi3/). Needs the cross
# tools (scripts/cross-tools.sh: maturin and zig in .cross/venv) and the FMUs
# (cargo xtask fmu). Prints the wheel's path.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
for unit in RocketGuidance RocketPlant fmi3/RocketGuidance fmi3/RocketPlant; do
    [ -f "target/fmu/$unit.fmu" ] || { echo "target/fmu/$unit.fmu missing: run cargo xtask fmu" >&2; exit 1; }
done
[ -x .cross/venv/bin/maturin ] || { echo "maturin missing: run scripts/cross-tools.sh" >&2; exit 1; }
rm -rf python/rocket_guidance/fmus target/wheels
mkdir -p python/rocket_guidance/fmus/fmi3
cp target/fmu/RocketGuidance.fmu target/fmu/RocketPlant.fmu python/rocket_guidance/fmus/
cp target/fmu/fmi3/RocketGuidance.fmu target/fmu/fmi3/RocketPlant.fmu python/rocket_guidance/fmus/fmi3/
(cd python && PATH="$root/.cross/venv/bin:$PATH" maturin build --release --zig -o "$root/target/wheels" >&2)
ls "$root"/target/wheels/rocket_guidance-*.whl
