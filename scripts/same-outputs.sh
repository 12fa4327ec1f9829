#!/usr/bin/env bash
# Proves that a change left every number the project prints unchanged: builds
# BASE (default: ebd86ab, the commit before the workspace redesign) in a
# separate worktree and the working tree here, runs the same commands on both,
# and compares.
#
#   bash scripts/same-outputs.sh [BASE]
#
# Compared to the bit (byte-identical files): the CLI's CSVs for the three
# example thrusts, `simulate --atmosphere isa76 --thrust 40000 --t-final 20`,
# the dispersion study's samples.csv and cases.csv (default spec and seed, 40
# cases), and the FMUs' outputs through fmpy at H = 1 ms
# (scripts/same_outputs_fmu.py: RocketGuidance alone for four cases, and
# coupled to RocketPlant with the internal and the measured state).
# Compared within 2 %: the instructions of one 25-s run of the example
# (valgrind callgrind on the one_run example, whole process).
set -euo pipefail
cd "$(dirname "$0")/.."
here="$(pwd)"
base="${1:-ebd86ab}"
work="$here/target/same-outputs"
tree="$work/base-tree"
mkdir -p "$work"

if [ ! -d "$tree" ]; then
    git worktree add --detach "$tree" "$base" >/dev/null
else
    git -C "$tree" checkout --quiet --detach "$base"
fi
venv="$(bash fmu-test/setup-venv.sh)"

outputs() { # TREE OUT
    local t="$1" out="$2"
    rm -rf "$out"
    mkdir -p "$out"
    (
        cd "$t"
        export CARGO_TARGET_DIR="$t/target"
        cargo build --quiet --release --bin rocket-guidance
        cargo build --quiet --release --package rocket-guidance --example one_run
        cargo xtask fmu >/dev/null
    )
    local bin="$t/target/release/rocket-guidance"
    "$bin" example --out "$out/example" >/dev/null
    "$bin" simulate --atmosphere isa76 --thrust 40000 --t-final 20 --out "$out/isa76_T40000.csv"
    "$bin" sweep --samples 40 --threads 2 --out "$out/sweep" >/dev/null 2>&1
    "$venv/bin/python" scripts/same_outputs_fmu.py "$t/target/fmu" "$out/fmu"
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$t/target/release/examples/one_run" 2>&1 |
        sed -n 's/.*Collected : \([0-9]*\).*/\1/p' > "$out/instructions"
}

echo "== base $base"
outputs "$tree" "$work/base"
echo "== head (working tree)"
outputs "$here" "$work/head"

fail=0
files=$(cd "$work/base" && find . -name '*.csv' | sort)
n=0
for f in $files; do
    n=$((n + 1))
    if ! cmp -s "$work/base/$f" "$work/head/$f"; then
        echo "DIFFERENT: $f"
        fail=1
    fi
done
echo "$n CSV files compared byte for byte"
ib=$(cat "$work/base/instructions")
ih=$(cat "$work/head/instructions")
python3 - "$ib" "$ih" <<'PY' || fail=1
import sys
b, h = int(sys.argv[1]), int(sys.argv[2])
r = h / b - 1
print(f"instructions of one 25-s run: base {b}, head {h}: {r:+.3%} ({(h - b) / 25000:+.1f} per step)")
sys.exit(0 if abs(r) <= 0.02 else 1)
PY
if [ "$fail" = 0 ]; then echo "same outputs"; else echo "OUTPUTS DIFFER"; exit 1; fi
