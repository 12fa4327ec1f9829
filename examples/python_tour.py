# %% [markdown]
# # rocket_guidance from Python
#
# The command law of the paper's canard rocket, three ways: the solver
# (`rocket_guidance.simulate`), the FMU through fmpy (`rocket_guidance.fmu_path`),
# and a dispersion study on a local Dask cluster (`run_cases`). Runs as a
# script (`python examples/python_tour.py [OUT_DIR]`) and cell by cell in
# Jupyter or VS Code. Needs the package's wheel (not on PyPI: `bash
# python/build-wheel.sh` writes it to target/wheels/, and the release bundle
# of `cargo xtask dist` carries it) and matplotlib, fmpy and Dask:
# `pip install target/wheels/rocket_guidance-*.whl matplotlib fmpy "dask[distributed]"`.

# %%
import sys
from pathlib import Path

import matplotlib
import numpy as np

if not hasattr(sys, "ps1") and "ipykernel" not in sys.modules:
    matplotlib.use("Agg")  # a script: draw into files
import matplotlib.pyplot as plt

import rocket_guidance as rg

out = Path(sys.argv[1]) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else Path(".")
out.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## The command beta(t) for three thrusts
# SI units and radians, the FMU variables' names; `help(rg.simulate)` lists
# every parameter with its unit and default.

# %%
fig, ax = plt.subplots(figsize=(7, 4))
for thrust in [23e3, 50e3, 100e3]:
    r = rg.simulate(T0=thrust)
    ax.plot(r["t"], np.degrees(r["beta"]), label=f"T0 = {thrust / 1e3:.0f} kN")
ax.set(xlabel="t [s]", ylabel="beta [deg]", title="Canard deflection that keeps the rocket on its line")
ax.legend()
ax.grid(True)
fig.savefig(out / "beta.png", dpi=100)
print(f"beta at 25 s, 50 kN: {np.degrees(rg.simulate(T0=50e3)['beta'][-1]):.4f} deg; wrote {out / 'beta.png'}")

# %% [markdown]
# ## The same unit as an FMU, through fmpy
# The package carries RocketGuidance.fmu and RocketPlant.fmu (FMI 2.0
# Co-Simulation, Linux and Windows binaries).

# %%
from fmpy import simulate_fmu

fmu = rg.fmu_path("RocketGuidance")
res = simulate_fmu(fmu, start_values={"T0": 50e3}, stop_time=25.0, output_interval=1e-3, output=["beta"])
lib = rg.simulate(T0=50e3)
print(f"{Path(fmu).name}: beta(25 s) = {res['beta'][-1]:.15f} rad, the solver: {lib['beta'][-1]:.15f} rad")

# %% [markdown]
# ## A 1 000-case dispersion study on a local cluster
# `run_cases` releases the interpreter, so a threaded cluster computes in
# parallel; the numbers are those of `rocket-guidance sweep` for the same cases.

# %%
from dask.distributed import Client, LocalCluster

samples = rg.sample(1000)  # the default study: thrust, burn time, mass, aerodynamics, launch
blocks = [{k: v[i:i + 100] for k, v in samples.items()} for i in range(0, 1000, 100)]
with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster, \
        Client(cluster) as client:
    parts = client.gather(client.map(rg.run_cases, blocks))
cases = {k: np.concatenate([p[k] for p in parts]) for k in ["case", "max_beta", "valid"]}
ok = cases["valid"]
print(f"{len(cases['case'])} cases, {np.count_nonzero(~ok)} infeasible; "
      f"max |beta| median {np.degrees(np.median(cases['max_beta'][ok])):.3f} deg, "
      f"p99 {np.degrees(np.percentile(cases['max_beta'][ok], 99)):.3f} deg")
