#!/usr/bin/env bash
# Runs every check of the project, installing what it needs: the Python side
# goes into fmu-test/.venv (pinned, see fmu-test/requirements.txt).
set -euo pipefail
cd "$(dirname "$0")/.."

# What the machine has left, printed where a shortage would show.
machine() {
    echo "   (machine: $(nproc) cores, $(awk '/MemAvailable/ {printf "%.1f", $2 / 1048576}' /proc/meminfo) GiB memory available," \
        "$(df -h --output=avail . | tail -1 | tr -d ' ') disk free here, $(df -h --output=avail "${TMPDIR:-/tmp}" | tail -1 | tr -d ' ') in ${TMPDIR:-/tmp}," \
        "$(ulimit -n) open files)"
}
machine

echo "== data: the bundled tables are what data/derive_tables.py derives"
python3 data/derive_tables.py --check
python3 data/derive_path.py --check

echo "== format, lints and docs (and every relative link of README.md and docs/); the layout rules"
python3 scripts/check_links.py
python3 scripts/structure.py --self-test
python3 scripts/structure.py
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

echo "== the release bundle (cargo xtask dist), checked as a user who downloaded it would"
bundle="$(cargo xtask dist | sed -n 's/^wrote //p')"
"$venv/bin/python" scripts/check_dist.py "$bundle"

echo "== fmu-test: the FMU through fmpy (Python venv with pinned packages), one process per file"
machine
# One pytest process per file: a crash of a foreign importer (libcosim is
# one) or a leak in one file cannot hide the results of the others.
failed=()
for file in fmu-test/test_*.py; do
    case "$file" in *_platforms.py) continue ;; esac
    "$venv/bin/python" -m pytest "$file" -q -rfE || failed+=("$file")
done
echo "== compatibility: the cross-check layout for both FMI versions, every importer run and checked (target/compatibility/), the table of docs/compatibility.md"
"$venv/bin/python" fmu-test/compatibility.py --check || failed+=(compatibility)
if [ ${#failed[@]} -gt 0 ]; then
    echo "== FAILED: ${failed[*]}"
    exit 1
fi
