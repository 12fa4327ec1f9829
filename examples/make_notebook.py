"""Writes examples/closed_loop.ipynb from these cells and executes it with the
installed rocket_guidance (nbclient), so that the committed notebook carries its
outputs; python/tests/test_notebook.py executes it again and compares.
Usage: python examples/make_notebook.py (in a venv with the wheel, matplotlib,
nbclient and ipykernel: target/wheel-venv after python/test-wheel.sh)."""
from pathlib import Path

import nbclient
import nbformat as nbf

nb = nbf.v4.new_notebook()
md, code = nbf.v4.new_markdown_cell, nbf.v4.new_code_cell
nb.cells = [
    md("""# RocketGuidance flying RocketPlant

The closed loop of the two units from Python: the guidance's `beta_hold` into the plant's `beta`,
the plant's `x`, `V`, `deviation` and `gamma` back into the guidance (the measured state and the
loop on the deviation), a fixed communication step of 10 ms. `rg.closed_loop` runs the two units'
own code under that master (the same numbers as the two FMUs under fmpy); `rg.write_ssp` writes
the same system for FMI tools. SI units and radians throughout; degrees only on the plots."""),
    code("""import numpy as np
import matplotlib.pyplot as plt
import rocket_guidance as rg

print("the arrays of a run:", ", ".join(rg.LOOP_COLUMNS))"""),
    md("""## The paper's rocket

The plant is the rocket the law was computed for: the deviation from the line is the step's
rounding."""),
    code("""nominal = rg.closed_loop(H=0.01, t_final=25.0)
print(f"max |deviation| {np.abs(nominal['deviation']).max():.2e} m, "
      f"beta at launch {np.degrees(nominal['beta'][0]):.3f} deg")"""),
    md("""## A real rocket

A canard servo of 15 Hz that the law knows (`servoFrequency` goes to both units), a launch
0.2 deg off the line with a tip-off, a 2 % weaker motor and a vertical 1-cos gust of 10 m/s at 8 s
that only the plant feels. With the loop off, the paper's feed-forward law flies parallel to the
line; with it on (3 rad/s) the rocket comes back."""),
    code("""def gust(t, a=10.0, start=8.0, length=1.0):
    return 0.5 * a * (1 - np.cos(2 * np.pi * (t - start) / length)) if start <= t <= start + length else 0.0

real = dict(plant=dict(gammaError0=np.radians(0.2), tipOffRate=0.02, thrustScale=0.98),
            plant_inputs={"w_z": gust}, servoFrequency=15.0, lineBandwidth=3.0)
off = rg.closed_loop(H=0.01, line_feedback=False, **real)
on = rg.closed_loop(H=0.01, **real)
for name, s in [("loop off", off), ("loop on", on)]:
    print(f"{name}: max |deviation| {np.abs(s['deviation']).max():.3f} m, at 25 s {s['deviation'][-1]:+.4f} m")

fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
a.plot(off["t"], off["deviation"], label="loop off")
a.plot(on["t"], on["deviation"], label="loop on")
a.set_ylabel("deviation [m]"); a.set_yscale("symlog", linthresh=0.1); a.legend(); a.grid(True)
b.plot(on["t"], np.degrees(on["command"]), label="command sent (beta_hold)")
b.plot(on["t"], np.degrees(on["beta_actual"]), label="deflection flown (servo)")
b.set_ylabel("beta [deg]"); b.set_xlabel("t [s]"); b.legend(); b.grid(True)
plt.tight_layout()
plt.show()"""),
    md("""## A small dispersion

Fifty launches with a normal flight-path error (sigma 0.1 deg) and thrust scale (sigma 2 %),
the loop on: the distribution of the largest deviation. (The full study, all departures and
1000 cases, is `rocket-guidance loop-sweep --spec data/real_flight.toml`.)"""),
    code("""rng = np.random.default_rng(20261222)
worst = []
for gamma0, scale in zip(rng.normal(0.0, np.radians(0.1), 50), rng.normal(1.0, 0.02, 50)):
    s = rg.closed_loop(H=0.01, servoFrequency=15.0, lineBandwidth=3.0,
                       plant=dict(gammaError0=gamma0, thrustScale=scale), progress=False)
    worst.append(np.abs(s["deviation"]).max())
worst = np.array(worst)
print(f"max |deviation| over 50 cases: median {np.median(worst):.3f} m, "
      f"p90 {np.percentile(worst, 90):.3f} m, max {worst.max():.3f} m")
plt.hist(worst, bins=15)
plt.xlabel("max |deviation| [m]"); plt.ylabel("cases")
plt.show()"""),
    md("""## The same system for FMI tools

`write_ssp` packs the two FMUs, each with its start values inside, and the five connections."""),
    code("""import re, tempfile, zipfile
from pathlib import Path

with tempfile.TemporaryDirectory() as d:
    ssp = rg.write_ssp(Path(d) / "RocketLoop.ssp", servoFrequency=15.0, lineBandwidth=3.0)
    ssd = zipfile.ZipFile(ssp).read("SystemStructure.ssd").decode()
for a, o, b, i in re.findall(r'startElement="(\\w+)" startConnector="(\\w+)" endElement="(\\w+)" endConnector="(\\w+)"', ssd):
    print(f"{a}.{o} -> {b}.{i}")"""),
]
nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
path = Path(__file__).resolve().parent / "closed_loop.ipynb"
nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
nbf.write(nb, path)
print(f"wrote {path}")
