"""The real rocket's findings: what each disturbance does to RocketGuidance
flying RocketPlant, and which settings answer it. Writes docs/real/findings.md
(the table) and a plot per disturbance (deviation and beta over time, with
and without the answer), on the Python master on fmpy: measured state,
beta_hold, H = 10 ms, 25 s. The bounds are tests (test_real_flight.py).
Then the closed-loop dispersion of all of it (`rocket-guidance loop-sweep
--spec data/real_flight.toml`, 1000 cases, the loop at 3 rad/s, and once
more with the flight-path launch error's sigma at 0.1 deg): writes
docs/real/dispersion.md and its plot.

Run after `cargo xtask fmu` and `cargo build --release`:
    fmu-test/.venv/bin/python fmu-test/real_flight.py
"""
import csv
import subprocess
import tempfile
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import rocketsim  # noqa: E402
from test_real_flight import H, LAUNCH, LOOP, SERVO, WIND, gust  # noqa: E402

OUT = rocketsim.ROOT / "docs" / "real"
THRUSTS = (23000.0, 100000.0)
KNOWN_SERVO = {"servoFrequency": SERVO["servoFrequency"], "servoDamping": SERVO["servoDamping"]}

# (file, disturbance, the plant's settings and inputs, [(label, the guidance's
# settings, loop on)] without and with the answer)
CASES = [
    ("wind", "the example wind shear (resources/wind.csv), known to the law",
     dict(plant_start=WIND),
     [("law in still air", {}, False), ("windTable in both units", WIND, False)]),
    ("gust", "the wind shear and a 15 m/s vertical 1-cos gust at 8 s, unknown to the law",
     dict(plant_start=WIND, plant_inputs=gust),
     [("loop off", {}, False), ("loop on, 2 rad/s", {}, True), ("loop on, 3 rad/s", LOOP, True)]),
    ("servo", "a 15-Hz canard servo (zeta 0.7, 300 deg/s, 15 deg)",
     dict(plant_start=SERVO),
     [("law without the servo", {}, False), ("servo fed forward", KNOWN_SERVO, False),
      ("loop on, 3 rad/s, servo unknown", LOOP, True)]),
    ("launch", "launch errors: flight path +0.5 deg, tip-off 0.05 rad/s",
     dict(plant_start=LAUNCH),
     [("loop off", {}, False), ("loop on, 2 rad/s", {}, True), ("loop on, 3 rad/s", LOOP, True)]),
]


def fly(thrust, guidance, feedback, plant_start=None, plant_inputs=None):
    return rocketsim.closed_loop_fmpy(thrust=thrust, step=H, measured=True, hold=True, feedback=feedback,
                                      plant_start=plant_start, guidance_start=guidance,
                                      plant_inputs=plant_inputs)


def study(spec_text, n, out):
    """loop-sweep on `spec_text`: the cases' rows and the summary."""
    out.mkdir(parents=True, exist_ok=True)
    spec = out / "spec.toml"
    spec.write_text(spec_text)
    cli = rocketsim.ROOT / "target" / "release" / "rocket-guidance"
    subprocess.run([str(cli), "loop-sweep", "--spec", str(spec), "--samples", str(n), "--bandwidth", "3",
                    "--step", str(H), "--out", str(out)], check=True, capture_output=True)
    return list(csv.DictReader(open(out / "cases.csv"))), (out / "summary.md").read_text()


def dispersion(n=1000):
    text = (rocketsim.ROOT / "data" / "real_flight.toml").read_text()
    tight = text.replace("sigma = 0.004363       # 0.25 deg off the rail", "sigma = 0.001745       # 0.1 deg")
    assert tight != text
    with tempfile.TemporaryDirectory() as d:
        rows, summary = study(text, n, Path(d) / "spec")
        rows_t, _ = study(tight, n, Path(d) / "tight")
    dev = np.array([float(r["max_deviation"]) for r in rows])
    beta = np.degrees([float(r["max_beta"]) for r in rows])
    gamma = np.degrees([float(r["gammaError0"]) for r in rows])
    dev_t = np.array([float(r["max_deviation"]) for r in rows_t])
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(12, 3.8))
    for x, label in ((dev, "the spec (gammaError0 0.25 deg)"), (dev_t, "gammaError0 0.1 deg")):
        a.plot(np.sort(x), np.linspace(0, 1, len(x)), label=label)
    a.set_xlabel("max |deviation|, m")
    a.set_ylabel("fraction of cases")
    a.legend(fontsize=8)
    b.plot(np.sort(beta), np.linspace(0, 1, len(beta)))
    b.axvline(15.0, color="k", lw=0.8, ls="--")
    b.set_xlabel("max |beta| (the command), deg; the stop at 15")
    c.plot(np.abs(gamma), dev, ".", ms=2)
    c.set_xlabel("|gammaError0|, deg")
    c.set_ylabel("max |deviation|, m")
    for ax in (a, b, c):
        ax.grid(alpha=0.3)
    fig.suptitle(f"The real rocket's closed-loop dispersion, {n} cases, loop at 3 rad/s, H = 10 ms")
    fig.tight_layout()
    fig.savefig(OUT / "dispersion.png", dpi=110)
    plt.close(fig)
    sat = sum(r["saturated"] == "1" for r in rows)
    failed = sum(r["valid"] != "1" for r in rows)
    corr = np.corrcoef(np.abs(gamma), dev)[0, 1]
    pct = lambda x: " | ".join(f"{np.percentile(x, p):.3g}" for p in (50, 90, 99, 100))  # noqa: E731
    page = [
        "# The real rocket's closed-loop dispersion", "",
        f"`rocket-guidance loop-sweep --spec data/real_flight.toml --samples {n} --bandwidth 3 --step 0.01`: the "
        "default study's rocket (aerodynamics, mass, thrust, speed; not the line) and the real rocket's departures "
        "(thrust scale, launch errors, misaligned thrust, a 12-18 Hz servo with its rate and position limits, the "
        "example wind scaled by a normal factor of sigma 1 either way, a vertical 1-cos gust of up to 15 m/s at a "
        "random time), flown by the nominal law told of none of it, its loop on at 3 rad/s, measured state, "
        "`beta_hold` (`fmu-test/real_flight.py` writes this page).", "",
        f"Failed: {failed} of {n}; saturated (the command held at the plant beyond the 15-deg stop): {sat} of {n}.",
        "",
        "| | median | p90 | p99 | max |", "| --- | --- | --- | --- | --- |",
        f"| max abs(deviation), m | {pct(dev)} |",
        f"| max abs(beta), deg | {pct(beta)} |",
        f"| max abs(deviation), m, gammaError0 sigma 0.1 deg | {pct(dev_t)} |", "",
        "The flight-path angle's launch error dominates the deviation (correlation of max abs(deviation) with "
        f"abs(gammaError0): {corr:.2f}): the rocket starts at 900 m/s a fraction of a degree off the line, and the "
        "loop needs about a second to turn it back. With the spec's 0.25 deg (1 sigma) the 99th percentile is "
        f"{np.percentile(dev, 99):.2g} m, above the 1 m a range-safety review would ask; a launcher or a handover "
        f"of 0.1 deg brings it to {np.percentile(dev_t, 99):.2g} m. A faster loop trades deviation for deflection "
        "([the guide](../guide.md#flying-the-real-rocket)).", "",
        "![dispersion](dispersion.png)", "",
        "The summary loop-sweep wrote:", "", "```", summary.strip(), "```", "",
    ]
    (OUT / "dispersion.md").write_text("\n".join(page))
    print(f"wrote {OUT / 'dispersion.md'}")


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    lines = ["# The real rocket: what each disturbance does, and what answers it", "",
             "RocketGuidance flying RocketPlant on fmpy's Python master (measured state, `beta_hold`, "
             "H = 10 ms, 25 s); `fmu-test/real_flight.py` writes this page and its plots, "
             "`fmu-test/test_real_flight.py` holds the bounds. Max |deviation| over the flight, m "
             "(at 25 s in parentheses), and max |beta|, rad.", "",
             "| disturbance | settings | " + " | ".join(f"T0 = {t / 1000:.0f} kN" for t in THRUSTS) + " |",
             "| --- | --- | " + " | ".join("---" for _ in THRUSTS) + " |"]
    for name, what, plant, answers in CASES:
        fig, (ax_d, ax_b) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for label, guidance, feedback in answers:
            cells = []
            for thrust in THRUSTS:
                r = fly(thrust, guidance, feedback, **plant)
                d = np.abs(r["deviation"])
                cells.append(f"{d.max():.3g} ({d[-1]:.2g}); {np.abs(r['beta']).max():.3f}")
                if thrust == THRUSTS[0]:
                    ax_d.plot(r["time"], r["deviation"], label=label)
                    ax_b.plot(r["time"], np.degrees(r["beta"]), label=label)
            lines.append(f"| {what} | {label} | " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
        ax_d.set_ylabel("deviation, m")
        ax_d.set_yscale("symlog", linthresh=1e-3)
        ax_d.set_title(f"{what}, T0 = {THRUSTS[0] / 1000:.0f} kN")
        ax_d.legend(fontsize=8)
        ax_b.set_ylabel("beta (the command), deg")
        ax_b.set_xlabel("t, s")
        for ax in (ax_d, ax_b):
            ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(OUT / f"{name}.png", dpi=110)
        plt.close(fig)
    lines += [""] + [f"![{name}]({name}.png)" for name, *_ in CASES]
    lines += ["", "The dispersion of all of it at once: [dispersion.md](dispersion.md).", ""]
    (OUT / "findings.md").write_text("\n".join(lines))
    print(f"wrote {OUT / 'findings.md'}")
    dispersion()


if __name__ == "__main__":
    main()
