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

echo "== valgrind memcheck: 2000 instantiate/initialize/step/snapshot/free cycles"
bash scripts/valgrind.sh 2000

echo "== package the FMU and build the release CLI"
cargo xtask fmu
cargo build --release --bin rocket-guidance

echo "== fmu-test: the FMU through fmpy (Python venv with pinned packages)"
venv="$(bash fmu-test/setup-venv.sh)"
"$venv/bin/python" -m pytest fmu-test -q
