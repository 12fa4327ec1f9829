"""The real rocket's findings: what each disturbance does to RocketGuidance
flying RocketPlant, and which settings answer it. Writes docs/real/findings.md
(the table) and a plot per disturbance (deviation and beta over time, with
and without the answer), on the Python master on fmpy: measured state,
beta_hold, H = 10 ms, 25 s. The bounds are tests (test_real_flight.py).

Run after `cargo xtask fmu`:
    fmu-test/.venv/bin/python fmu-test/real_flight.py
"""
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
    lines += [""] + [f"![{name}]({name}.png)" for name, *_ in CASES] + [""]
    (OUT / "findings.md").write_text("\n".join(lines))
    print(f"wrote {OUT / 'findings.md'}")


if __name__ == "__main__":
    main()
