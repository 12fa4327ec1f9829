"""The dispersion study on Dask: the sample set written by `rocket-guidance
sweep` (samples.csv), run in blocks on a dask.distributed cluster, by one of
two engines:

* `wheel` (default): each block is one call of `rocket_guidance.run_cases`
  (the Python package, python/), the native sweep's own computation with the
  interpreter released: the workers need only the wheel, and the per-case
  numbers are the native sweep's, bit for bit.
* `fmpy`: each case an fmpy simulation of RocketGuidance.fmu, the cross-check
  through the FMI layer: the FMU's default dt = 1 ms and H = 1 ms, so the grids
  agree with the native sweep's up to rounding; a dispersed burn time
  stretches the mass table over the new burn, as the native sweep does.

    PYTHON fmu-test/dask_sweep.py results/sweep/samples.csv \\
        --out results/sweep/dask_cases.csv [--engine wheel|fmpy] [--spec SPEC.toml] \\
        [--workers 2 | --scheduler tcp://host:8786] [--batch N]

PYTHON: one with the wheel installed (python/test-wheel.sh makes
target/wheel-venv) for `wheel`, fmu-test/.venv for `fmpy`. By default a local
cluster on this machine (one single-threaded worker process per core); with
--scheduler, any running scheduler. A worker that dies takes its block with
it; Dask runs the block again elsewhere, and the output has every case once.
"""
import argparse
import csv
import os
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
FMU = ROOT / "target" / "fmu" / "RocketGuidance.fmu"
MASS = ROOT / "data" / "mass.csv"
T_A_NOMINAL = 3.0
T_FINAL = 25.0


def stretched_mass_table(t_a, directory):
    """The bundled mass table stretched from 3 s to a burn of t_a seconds."""
    path = Path(directory) / f"mass_{t_a!r}.csv"
    if not path.exists():
        out = []
        for line in MASS.read_text().splitlines():
            if line.startswith("#") or line.startswith("t,"):
                out.append(line)
                continue
            cells = line.split(",")
            t = float(cells[0])
            cells[0] = repr(t_a if t == T_A_NOMINAL else t * (t_a / T_A_NOMINAL))
            out.append(",".join(cells))
        path.write_text("\n".join(out) + "\n")
    return str(path)


def run_batch(batch, fmu=str(FMU)):
    """Runs a list of (index, {name: value}) cases; returns result rows and the
    compute time spent inside (for the overhead figure)."""
    from fmpy import simulate_fmu
    started = time.perf_counter()
    tmp = tempfile.mkdtemp(prefix="rg-dask-")
    rows = []
    for index, values in batch:
        start = dict(values)
        if "t_a" in start:
            start["massTable"] = stretched_mass_table(start["t_a"], tmp)
        try:
            r = simulate_fmu(fmu, start_values=start, stop_time=T_FINAL, output_interval=1e-3,
                             output=["alpha", "beta", "V"])
            t, b = r["time"], r["beta"]
            rows.append((index, float(np.max(np.abs(r["alpha"]))), float(np.max(np.abs(b))),
                         float(np.max(np.abs(np.diff(b) / np.diff(t)))), float(r["V"][-1]), 1, ""))
        except Exception as e:  # a failed case is a result
            rows.append((index, float("nan"), float("nan"), float("nan"), float("nan"), 0, str(e).replace('"', "'")))
    return rows, time.perf_counter() - started


def run_block(block, spec=None, die_once=None):
    """Runs a block of cases, {"case": [...], name: [...], ...}, through
    rocket_guidance.run_cases; returns result rows and the compute time.
    die_once = (marker file): the worker process exits the first time it runs
    this block (the resilience test's fault; never set otherwise)."""
    import rocket_guidance
    if die_once is not None and not os.path.exists(die_once):
        Path(die_once).touch()
        os._exit(1)
    started = time.perf_counter()
    # One thread: Dask runs a block per worker thread already.
    r = rocket_guidance.run_cases(block, spec, threads=1, progress=False)
    rows = [(int(r["case"][k]), float(r["max_alpha"][k]), float(r["max_beta"][k]), float(r["max_beta_rate"][k]),
             float(r["final_V"][k]), int(r["valid"][k]), r["reason"][k].replace('"', "'").replace("\n", "'"))
            for k in range(len(r["case"]))]
    return rows, time.perf_counter() - started


def read_samples(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        names = header[1:]
        return names, [(int(r[0]), {n: float(v) for n, v in zip(names, r[1:])}) for r in reader]


def run(samples, out, workers=None, scheduler=None, batch=None, quiet=False, engine="wheel", spec=None,
        die_once=None):
    """Runs the study; returns its figures. engine: "wheel" or "fmpy"; batch:
    cases per task (default 250 for the wheel, 4 for fmpy); spec: TOML text
    for the wheel (None: the default study's); die_once: (block, marker) for
    the resilience test."""
    from dask.distributed import Client, LocalCluster, progress
    names, cases = read_samples(samples)
    batch = batch or (250 if engine == "wheel" else 4)
    started = time.perf_counter()
    if scheduler:
        client, cluster = Client(scheduler), None
    else:
        cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    n_workers = len(client.scheduler_info()["workers"])
    ready = time.perf_counter()
    batches = [cases[i:i + batch] for i in range(0, len(cases), batch)]
    if engine == "wheel":
        blocks = [{"case": [i for i, _ in b], **{n: [v[n] for _, v in b] for n in names}} for b in batches]
        futures = [client.submit(run_block, block, spec, die_once[1] if die_once and k == die_once[0] else None,
                                 pure=False) for k, block in enumerate(blocks)]
    elif engine == "fmpy":
        futures = client.map(run_batch, batches, pure=False)
    else:
        raise ValueError(f"engine = {engine!r}: expected wheel or fmpy")
    if not quiet:
        progress(futures)
    results = client.gather(futures)
    done = time.perf_counter()
    client.close()
    if cluster:
        cluster.close()
    rows = sorted(r for rs, _ in results for r in rs)
    compute = sum(c for _, c in results)
    by_index = {i: v for i, v in cases}
    with open(out, "w") as f:
        f.write("case," + ",".join(names) + ",max_alpha,max_beta,max_beta_rate,final_V,valid,reason\n")
        for r in rows:
            vals = ",".join(repr(by_index[r[0]][n]) for n in names)
            f.write(f"{r[0]},{vals},{r[1]!r},{r[2]!r},{r[3]!r},{r[4]!r},{r[5]},\"{r[6]}\"\n")
    n = len(cases)
    figures = {
        "engine": engine, "cases": n, "workers": n_workers, "cluster_start_s": round(ready - started, 2),
        "wall_s": round(done - ready, 2), "cases_per_s": round(n / (done - ready), 2),
        "compute_per_case_ms": round(1e3 * compute / n, 2),
        "overhead_per_case_ms": round(1e3 * ((done - ready) * n_workers - compute) / n, 2),
    }
    if not quiet:
        print(figures)
    return figures


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("samples")
    ap.add_argument("--out", required=True)
    ap.add_argument("--workers", type=int)
    ap.add_argument("--scheduler")
    ap.add_argument("--batch", type=int, help="cases per task (default: 250 for the wheel, 4 for fmpy)")
    ap.add_argument("--engine", choices=["wheel", "fmpy"], default="wheel")
    ap.add_argument("--spec", help="the study's spec (TOML file) for the wheel engine; default: the default study")
    a = ap.parse_args()
    run(a.samples, a.out, a.workers, a.scheduler, a.batch, engine=a.engine,
        spec=Path(a.spec).read_text() if a.spec else None)
