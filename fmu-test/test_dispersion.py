"""A small dispersion study through both paths: the native sweep (the CLI,
rayon) and the FMU on a local Dask cluster, on the same sample set."""
import csv
import subprocess

import numpy as np
import pytest

import dask_sweep
from conftest import CLI


def read(path):
    with open(path) as f:
        return {int(r["case"]): r for r in csv.DictReader(f)}


def test_native_and_dask_paths_agree(tmp_path):
    """Both run the same cases (the native sweep writes samples.csv, Dask reads
    it), both take their metrics at every 1 ms, and both step the solver on the
    same internal grid (steps of at most 1 ms between the output points, split
    at the breakpoints: the native sweep steps the library to each output point
    as fmpy steps the FMU). The numbers agree to the bit (measured: 0 difference
    on 40 cases); we allow rounding-level differences, 1e-9 relative, and 1e-7
    for max |beta rate|, a difference quotient."""
    out = tmp_path / "sweep"
    subprocess.run([str(CLI), "sweep", "--samples", "12", "--out", str(out)], check=True, capture_output=True)
    figures = dask_sweep.run(out / "samples.csv", tmp_path / "dask_cases.csv", workers=2, batch=3, quiet=True,
                             engine="fmpy")
    assert figures["cases"] == 12 and figures["workers"] == 2
    native, dask = read(out / "cases.csv"), read(tmp_path / "dask_cases.csv")
    assert native.keys() == dask.keys()
    for k in native:
        a, b = native[k], dask[k]
        assert a["valid"] == b["valid"], (k, a["reason"], b["reason"])
        for name, tol in [("max_alpha", 1e-9), ("max_beta", 1e-9), ("final_V", 1e-9), ("max_beta_rate", 1e-7)]:
            x, y = float(a[name]), float(b[name])
            assert abs(x - y) <= tol * abs(x), f"case {k} {name}: {x} vs {y}"


def stretched_mass_table(tmp_path, t_a, t_a_nominal=3.0):
    """data/mass.csv with its times stretched to a burn of t_a seconds, as
    the closed-loop study stretches it (dispersion::stretch_mass_table)."""
    import rocketsim
    k = t_a / t_a_nominal
    out = []
    for line in (rocketsim.ROOT / "data" / "mass.csv").read_text().splitlines():
        if line.startswith("#") or line.startswith("t,") or not line.strip():
            out.append(line)
            continue
        t, rest = line.split(",", 1)
        t = float(t)
        out.append(f"{t_a if t == t_a_nominal else t * k!r},{rest}")
    mass = tmp_path / "mass.csv"
    mass.write_text("\n".join(out) + "\n")
    return mass


def test_the_closed_loop_sweep_is_the_fmus_under_a_jacobi_master(tmp_path):
    """`rocket-guidance loop-sweep` runs the loop in Rust (the same library
    calls as the two FMUs); here a dispersed case of it is flown by the FMUs
    themselves on the Python master (fmpy), RocketPlant with the case's values
    and the stretched mass table, RocketGuidance nominal with lineFeedback =
    on, measured state and holdStep = H: the same max and final deviation,
    to rounding."""
    import csv
    import subprocess
    import rocketsim
    exe = CLI
    out = tmp_path / "loop"
    subprocess.run([str(exe), "loop-sweep", "--samples", "3", "--step", "0.01", "--out", str(out)],
                   check=True, capture_output=True)
    rows = list(csv.DictReader(open(out / "cases.csv")))
    case = rows[2]
    names = [k for k in case if k not in ("case", "max_deviation", "final_deviation", "max_beta", "saturated",
                                          "valid", "reason")]
    values = {k: float(case[k]) for k in names if k not in ("theta", "h0")}
    # The mass table stretched to the case's burn time (as the study does).
    mass = stretched_mass_table(tmp_path, values["t_a"])
    o = rocketsim.closed_loop_fmpy(step=0.01, measured=True, hold=True, feedback=True,
                                   plant_start={**values, "massTable": str(mass)}, guidance_start={"holdStep": 0.01})
    dev = o["deviation"]
    # The same calls in the same order; the step end times differ in the
    # last bit now and then (the FMI layer ends a step at its own time plus
    # the master's end minus it, the Rust loop at k H + H), and through the
    # measured flight-path angle that reaches beta at 1e-14 (first at 5.73 s
    # in this case): measured 8.7e-13 m at the end.
    assert float(case["max_deviation"]) == pytest.approx(np.max(np.abs(dev)), rel=1e-9)
    assert float(case["final_deviation"]) == pytest.approx(dev[-1], rel=1e-6, abs=1e-9)
    assert float(case["max_deviation"]) > 1e-3  # a dispersed case, not the nominal one


def test_a_real_flight_case_of_the_sweep_is_the_fmus_under_a_jacobi_master(tmp_path):
    """The same for the real rocket's spec (data/real_flight.toml): a case
    with a thrust scale, launch errors, a misaligned thrust, a servo, the
    example wind scaled and a vertical gust, flown by the FMUs on fmpy:
    RocketPlant with the case's parameters, the scaled wind as its windTable
    and the gust into its w_z at each communication point; the guidance
    nominal, the loop on at 3 rad/s. The same max deviation to 1e-9."""
    import csv
    import math
    import subprocess
    import rocketsim
    out = tmp_path / "real"
    spec = rocketsim.ROOT / "data" / "real_flight.toml"
    subprocess.run([str(CLI), "loop-sweep", "--spec", str(spec), "--samples", "2", "--bandwidth", "3",
                    "--out", str(out)], check=True, capture_output=True)
    case = list(csv.DictReader(open(out / "cases.csv")))[1]
    skip = ("case", "max_deviation", "final_deviation", "max_beta", "saturated", "valid", "reason", "theta", "h0")
    values = {k: float(v) for k, v in case.items() if k not in skip}
    nominal = {"servoDamping": 0.7, "servoRateLimit": 5.235987755982989, "canardLimit": 0.2617993877991494,
               "nozzleArm": 1.5}
    wind_scale = values.pop("windScale")
    gust = [values.pop(k) for k in ("gustAmplitude", "gustTime", "gustLength")]
    # The example wind scaled, as the study scales it.
    rows = (rocketsim.ROOT / "data" / "wind.csv").read_text().splitlines()
    scaled = [rows[0]] + [",".join([r.split(",")[0]] + [repr(float(x) * wind_scale) for x in r.split(",")[1:]])
                          for r in rows[1:] if r.strip()]
    wind = tmp_path / "wind.csv"
    wind.write_text("\n".join(scaled) + "\n")
    mass = stretched_mass_table(tmp_path, values["t_a"])

    def w_z(t):
        a, start, length = gust
        on = start <= t <= start + length
        return {"w_z": 0.5 * a * (1.0 - math.cos(2.0 * math.pi * (t - start) / length)) if on else 0.0}

    o = rocketsim.closed_loop_fmpy(step=0.01, measured=True, hold=True, feedback=True,
                                   plant_start={**values, **nominal, "massTable": str(mass), "windTable": str(wind)},
                                   guidance_start={"holdStep": 0.01, "lineBandwidth": 3.0}, plant_inputs=w_z)
    dev = o["deviation"]
    assert float(case["max_deviation"]) == pytest.approx(np.max(np.abs(dev)), rel=1e-9)
    assert float(case["max_deviation"]) > 0.05  # a real rocket, not the nominal one


def test_the_closed_loop_dispersion_holds_the_line(tmp_path):
    """The issue's study: 1000 cases of the default spec (the rocket
    dispersed, the line not), H = 10 ms, loop on: none fails, and the 99th
    percentile of max |deviation| stays under 1 m (measured 0.79 m; median
    0.15 m, max |beta| 9.7 deg). The same rockets without the loop (200 of
    them) leave the line by a median of 170 m."""
    import csv
    import subprocess

    def study(n, feedback):
        out = tmp_path / feedback
        subprocess.run([str(CLI), "loop-sweep", "--samples", str(n), "--feedback", feedback, "--out", str(out)],
                       check=True, capture_output=True)
        rows = list(csv.DictReader(open(out / "cases.csv")))
        assert all(r["valid"] == "1" for r in rows), [r["reason"] for r in rows if r["valid"] != "1"][:3]
        return np.array([float(r["max_deviation"]) for r in rows])

    on = study(1000, "on")
    assert np.percentile(on, 99) < 1.0, np.percentile(on, 99)
    off = study(200, "off")
    assert np.median(off) > 10.0, np.median(off)
