"""The closed-loop findings: does a rocket flown by RocketGuidance in a
co-simulation stay on its line? Reproduces the tables of docs/loop/findings.md
and the plots beside it:

1. perfect model, H = 1 to 20 ms: beta held (the plain command), beta_hold, and
   beta with its derivatives (fmi2GetRealOutputDerivatives ->
   fmi2SetRealInputDerivatives), on the Python master on fmpy; beta_hold on
   libcosimpy and on the SSP package through libcosimpy;
2. model errors of the plant (thrust, C_D0, C_L^alpha, C_m^beta, J) with the
   loop on the measured deviation on and off, at H = 1 and 10 ms;
3. the closed-loop dispersion (rocket-guidance loop-sweep, 1000 cases);
4. the loop's linearisation (rocket-guidance loop-design).

Run after `cargo xtask fmu` and `cargo build --release`:
    fmu-test/.venv/bin/python fmu-test/findings.py
Every bound quoted here is a test (fmu-test/test_system.py,
test_dispersion.py, core/tests/feedback.rs, src/cli/loop_design.rs).
"""
import contextlib
import os
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import rocketsim  # noqa: E402

ROOT = rocketsim.ROOT
OUT = ROOT / "docs" / "loop"
CLI = ROOT / "target" / "release" / "rocket-guidance"
THRUSTS = (23000.0, 50000.0, 100000.0)
STEPS = (1e-3, 2e-3, 5e-3, 1e-2, 2e-2)
ERRORS = [
    ("thrustFactor 0.95", 0.95, {}),
    ("thrustFactor 1.05", 1.05, {}),
    ("cd0Factor 1.10", 1.0, {"cd0Factor": 1.10}),
    ("claFactor 0.95", 1.0, {"claFactor": 0.95}),
    ("cmbFactor 0.90", 1.0, {"cmbFactor": 0.90}),
    ("JFactor 1.05", 1.0, {"JFactor": 1.05}),
]


@contextlib.contextmanager
def quiet():
    """libcosim logs every call on the process's stdout and stderr."""
    saved = os.dup(1), os.dup(2)
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)
    try:
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(null)


def worst(o):
    return float(np.max(np.abs(o["deviation"])))


def perfect_model(lines):
    lines.append("## 1. Perfect model: what the sampling costs\n")
    lines.append("Max |deviation| over 25 s, m. fmpy: the Python master (a fixed-step Jacobi loop); "
                 "`beta`: the command held over each step; `beta_hold`: RocketGuidance's mean of the "
                 "command over the coming step; derivatives: `beta` with its first and second derivatives, "
                 "which RocketPlant follows as a polynomial over the step.\n")
    lines.append("| T0 [N] | H [ms] | fmpy `beta` | fmpy `beta_hold` | fmpy derivatives | libcosimpy `beta_hold` | SSP (libcosimpy) `beta_hold` |")
    lines.append("|---|---|---|---|---|---|---|")
    curves = {}
    for thrust in THRUSTS:
        for h in STEPS:
            plain = rocketsim.closed_loop_fmpy(thrust=thrust, step=h)
            hold = rocketsim.closed_loop_fmpy(thrust=thrust, step=h, hold=True)
            der = rocketsim.closed_loop_fmpy(thrust=thrust, step=h, derivatives=True)
            with quiet():
                cosim = rocketsim.closed_loop_cosim(thrust=thrust, step=h, hold=True)
                ssp = rocketsim.closed_loop_ssp_cosim(thrust=thrust, step=h, hold=True)
            lines.append(f"| {thrust:.0f} | {h * 1e3:g} | {worst(plain):.2e} | {worst(hold):.2e} | {worst(der):.2e} "
                         f"| {worst(cosim):.2e} | {worst(ssp):.2e} |")
            if thrust == THRUSTS[0] and h == 1e-2:
                curves = {"beta held": plain, "beta_hold": hold, "derivatives": der}
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name, o in curves.items():
        ax.semilogy(o["time"][1:], np.abs(o["deviation"][1:]) + 1e-12, label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|deviation| [m]")
    ax.set_title("Perfect model, T0 = 23 kN, H = 10 ms (fmpy master)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "deviation_modes.png", dpi=110)
    plt.close(fig)
    lines.append("\n![deviation by mode](deviation_modes.png)\n")


def model_errors(lines):
    lines.append("## 2. Model errors: the loop on the measured deviation\n")
    lines.append("RocketPlant flies its own error; RocketGuidance is nominal, with measured x and V and "
                 "`beta_hold` connected. Max |deviation| over 25 s and the deviation at 25 s, m, and max |beta| "
                 "of the command, deg, with `lineFeedback` off and on (default design: bandwidth 2 rad/s, "
                 "damping 0.7, integral 0.667 rad/s). Bounds (tests): 0.1 m for the thrust errors, 0.5 m for the "
                 "aerodynamic ones, 2e-4 m for J (which barely moves the open loop).\n")
    lines.append("| error | T0 [N] | H [ms] | off: max | off: at 25 s | on: max | on: at 25 s | on: max abs(beta) [deg] |")
    lines.append("|---|---|---|---|---|---|---|---|")
    curves = {}
    for name, tf, start in ERRORS:
        for thrust in THRUSTS:
            for h in (1e-3, 1e-2):
                runs = {}
                for fb in (False, True):
                    runs[fb] = rocketsim.closed_loop_fmpy(thrust=thrust, step=h, measured=True, hold=True,
                                                          feedback=fb, thrust_factor=tf, plant_start=start)
                off, on = runs[False], runs[True]
                lines.append(f"| {name} | {thrust:.0f} | {h * 1e3:g} | {worst(off):.3g} | {off['deviation'][-1]:+.3g} "
                             f"| {worst(on):.3g} | {on['deviation'][-1]:+.3g} | {np.degrees(np.max(np.abs(on['beta']))):.3f} |")
                if thrust == THRUSTS[0] and h == 1e-2:
                    curves[name] = (off, on)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for name, (off, on) in curves.items():
        axes[0].plot(off["time"], off["deviation"], label=name)
        axes[1].plot(on["time"], on["deviation"] * 1e3, label=name)
    axes[0].set_title("lineFeedback = off (measured x, V)")
    axes[0].set_ylabel("deviation [m]")
    axes[1].set_title("lineFeedback = on")
    axes[1].set_ylabel("deviation [mm]")
    for ax in axes:
        ax.set_xlabel("t [s]")
        ax.grid(True, alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle("Model errors of the rocket, T0 = 23 kN, H = 10 ms")
    fig.tight_layout()
    fig.savefig(OUT / "deviation_model_errors.png", dpi=110)
    plt.close(fig)
    lines.append("\n![deviation with model errors](deviation_model_errors.png)\n")


def dispersion(lines):
    lines.append("## 3. Closed-loop dispersion\n")
    out = ROOT / "results" / "loop_sweep"
    for fb in ("on", "off"):
        started = time.time()
        subprocess.run([str(CLI), "loop-sweep", "--samples", "1000", "--feedback", fb, "--out", str(out / fb)],
                       check=True, capture_output=True)
        text = (out / fb / "summary.md").read_text().split("\n", 2)[2]
        lines.append(f"`rocket-guidance loop-sweep --feedback {fb}` ({time.time() - started:.1f} s):\n")
        lines.append(text)
    import csv
    rows = list(csv.DictReader(open(out / "on" / "cases.csv")))
    dev = np.sort([float(r["max_deviation"]) for r in rows])
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(dev, np.arange(1, len(dev) + 1) / len(dev))
    ax.set_xlabel("max |deviation| over 25 s [m]")
    ax.set_ylabel("fraction of cases")
    ax.set_title("1000 dispersed rockets, nominal law, lineFeedback = on, H = 10 ms")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(OUT / "dispersion_cdf.png", dpi=110)
    plt.close(fig)
    lines.append("![distribution of max deviation](dispersion_cdf.png)\n")


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    started = time.time()
    lines = ["# Does the rocket stay on its line? The closed-loop findings\n",
             "Reproduced by `fmu-test/.venv/bin/python fmu-test/findings.py` (after `cargo xtask fmu` and "
             "`cargo build --release`). Perfect model: RocketPlant has RocketGuidance's parameters; the units "
             "are connected as in docs/guide.md (\"Connecting the two units\").\n"]
    perfect_model(lines)
    model_errors(lines)
    dispersion(lines)
    lines.append("## 4. The loop, linearised\n")
    lines.append("See [design.md](design.md) (`rocket-guidance loop-design --out docs/loop/design.md`).\n")
    subprocess.run([str(CLI), "loop-design", "--out", str(OUT / "design.md")], check=True, capture_output=True)
    lines.append(f"(All of it in {time.time() - started:.0f} s on this machine.)\n")
    (OUT / "findings.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
