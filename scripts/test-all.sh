#!/usr/bin/env bash
# Runs every check of the project, installing what it needs: the Python side
# goes into fmu-test/.venv (pinned, see fmu-test/requirements.txt).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== data: the bundled tables are what data/derive_tables.py derives"
python3 data/derive_tables.py --check
python3 data/derive_path.py --check

echo "== format, lints and docs"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet

echo "== Rust tests (unit, integration, doc; the FMU's C ABI in-process and through dlopen)"
cargo test --workspace

echo "== valgrind memcheck: 2000 instantiate/initialize/step/snapshot/free cycles per unit, through FMI 2.0 and 3.0"
bash scripts/valgrind.sh 2000

echo "== package the FMUs (FMI 2.0: linux64 for glibc 2.17, win64; FMI 3.0: x86_64-linux, aarch64-linux, x86_64-windows) and build the release CLI"
bash scripts/cross-tools.sh
export ROCKET_CROSS=required
cargo xtask fmu
cargo build --release --bin rocket-guidance

venv="$(bash fmu-test/setup-venv.sh)"
echo "== platforms: the glibc check, the run in glibc 2.17, the DLL's imports, the run under Wine, the ARM binary under qemu"
"$venv/bin/python" -m pytest fmu-test/test_platforms.py fmu-test/test_fmi3_platforms.py -v -s

echo "== the Python package: the wheel built, installed into a fresh venv, tested there (python/tests)"
bash python/test-wheel.sh

echo "== fmu-test: the FMU through fmpy (Python venv with pinned packages)"
"$venv/bin/python" -m pytest fmu-test -q --ignore=fmu-test/test_platforms.py --ignore=fmu-test/test_fmi3_platforms.py
