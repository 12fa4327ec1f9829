"""The dispersion study's throughput, side by side in one run: the native
sweep on one thread, Dask on the wheel (run_cases blocks), Dask on fmpy (the
FMU), on a local cluster of 2 single-threaded workers, the same sample set.
Cases per second per core; the cluster's start-up is not counted.

    target/wheel-venv/bin/python fmu-test/bench_cluster.py [--cases 10000] [--fmpy-cases 200]

(target/wheel-venv: made by python/test-wheel.sh.) Prints a Markdown table."""
import argparse
import importlib.util
import re
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CLI = ROOT / "target" / "release" / "rocket-guidance"
spec = importlib.util.spec_from_file_location("dask_sweep", ROOT / "fmu-test" / "dask_sweep.py")
dask_sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dask_sweep)


def native(n, out, threads):
    started = time.perf_counter()
    subprocess.run([str(CLI), "sweep", "--samples", str(n), "--out", str(out), "--threads", str(threads)],
                   check=True, capture_output=True)
    wall = time.perf_counter() - started
    text = (out / "summary.md").read_text()
    rate = float(re.search(r"s: ([0-9.]+) cases/s", text).group(1))
    return rate, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", type=int, default=10000)
    ap.add_argument("--fmpy-cases", type=int, default=200)
    a = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="rg-bench-"))
    rows = []
    rate, _ = native(a.cases, tmp / "native1", 1)
    rows.append(("native sweep, 1 thread", a.cases, 1, rate))
    rate2, _ = native(a.cases, tmp / "native2", 2)
    rows.append(("native sweep, 2 threads", a.cases, 2, rate2))
    samples = tmp / "native1" / "samples.csv"
    f = dask_sweep.run(samples, tmp / "wheel.csv", workers=2, quiet=True, engine="wheel")
    rows.append(("Dask on the wheel (run_cases, blocks of 250)", a.cases, f["workers"], f["cases_per_s"]))
    head = tmp / "fmpy_samples.csv"
    head.write_text("\n".join(samples.read_text().splitlines()[:a.fmpy_cases + 1]) + "\n")
    g = dask_sweep.run(head, tmp / "fmpy.csv", workers=2, quiet=True, engine="fmpy")
    rows.append(("Dask on fmpy (the FMU, blocks of 4)", a.fmpy_cases, g["workers"], g["cases_per_s"]))
    base = rows[0][3]
    print("| engine | cases | cores | cases/s | cases/s per core | per core vs native |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, n, cores, r in rows:
        print(f"| {name} | {n} | {cores} | {r:.1f} | {r / cores:.1f} | {r / cores / base:.1%} |")


if __name__ == "__main__":
    main()
