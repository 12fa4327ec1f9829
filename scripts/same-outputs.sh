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
# A CSV whose header gained columns (the curved path's gamma, kappa,
# downrange, pathDistance) is compared on the base's columns, by name, each
# cell byte for byte, and the added columns are listed.
# FMU_TOLERANCE (a fraction; default: none, byte for byte): the FMU CSVs
# (./fmu/) compared cell by cell, on the base's columns by name, within it
# of each column's largest magnitude, each file's largest deviation printed (a change that moves the
# FMUs' last bits on purpose, such as the anchor rule of the step's time).
# Compared within 2 % (or INSTRUCTIONS_TOLERANCE, a fraction, when a change
# adds work on purpose): the instructions of one 25-s run of the example
# (valgrind callgrind on the one_run example, whole process).
set -euo pipefail
cd "$(dirname "$0")/.."
here="$(pwd)"
base="${1:-ebd86ab}"
# Resolved here: in the base tree, HEAD would be that tree's own.
base="$(git rev-parse --verify "$base^{commit}")"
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
    if [ -n "${FMU_TOLERANCE:-}" ] && [[ "$f" == ./fmu/* ]]; then
        if ! python3 - "$work/base/$f" "$work/head/$f" "$FMU_TOLERANCE" <<'PY'; then
import sys
base, head = (open(p).read().splitlines() for p in sys.argv[1:3])
tol = float(sys.argv[3])
bh, hh = base[0].split(","), head[0].split(",")
if len(base) != len(head) or not set(bh) <= set(hh):
    sys.exit(1)
rows = [[list(map(float, l.split(","))) for l in f[1:]] for f in (base, head)]
worst = (0.0, "")
for j, name in enumerate(bh):
    k = hh.index(name)
    scale = max(abs(r[j]) for r in rows[0]) or 1.0
    d = max(abs(a[j] - b[k]) for a, b in zip(*rows)) / scale
    if d > worst[0]:
        worst = (d, name)
added = ",".join(c for c in hh if c not in bh)
print(f"within {tol:g}: {sys.argv[1].split('/base/')[-1]}: largest deviation {worst[0]:.2e} of the column's range ({worst[1] or 'none'})" + (f" (added: {added})" if added else ""))
sys.exit(0 if worst[0] <= tol else 1)
PY
            echo "DIFFERENT: $f"
            fail=1
        fi
        continue
    fi
    if ! python3 - "$work/base/$f" "$work/head/$f" <<'PY'; then
import sys
base, head = (open(p).read().splitlines() for p in sys.argv[1:3])
if base == head:
    sys.exit(0)
if len(base) != len(head) or not base:
    sys.exit(1)
bh, hh = base[0].split(","), head[0].split(",")
if not set(bh) <= set(hh):
    sys.exit(1)
cols = [hh.index(c) for c in bh]
for b, h in zip(base[1:], head[1:]):
    h = h.split(",")
    if b != ",".join(h[i] for i in cols):
        sys.exit(1)
added = ",".join(c for c in hh if c not in bh)
print(f"same on the base's columns: {sys.argv[1].split('/base/')[-1]} (added: {added})")
PY
        echo "DIFFERENT: $f"
        fail=1
    fi
done
echo "$n CSV files compared${FMU_TOLERANCE:+ (the FMU CSVs within $FMU_TOLERANCE)}, the others byte for byte"
ib=$(cat "$work/base/instructions")
ih=$(cat "$work/head/instructions")
python3 - "$ib" "$ih" "${INSTRUCTIONS_TOLERANCE:-0.02}" <<'PY' || fail=1
import sys
b, h, tol = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
r = h / b - 1
print(f"instructions of one 25-s run: base {b}, head {h}: {r:+.3%} ({(h - b) / 25000:+.1f} per step; tolerance {tol:.1%})")
sys.exit(0 if abs(r) <= tol else 1)
PY
if [ "$fail" = 0 ]; then echo "same outputs"; else echo "OUTPUTS DIFFER"; exit 1; fi
