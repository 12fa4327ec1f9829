"""closed_loop against the wheel's own FMUs flown by fmpy under the same
fixed-step master written here in Python (the calls of an FMI master, not
the package's code), and its rules: what each unit is given, the refusals."""
import math
import warnings

import numpy as np
import pytest

import rocket_guidance as rg
from conftest import ROOT
from fmpy_units import Unit

def fmpy_loop(version, H, t_final, guidance, plant, gust):
    g = Unit("RocketGuidance", version, guidance)
    p = Unit("RocketPlant", version, plant)
    n = int(round(t_final / H))
    out = {k: [] for k in ("deviation", "beta", "beta_actual", "alpha", "V", "saturated")}

    def record():
        for k in ("deviation", "beta_actual", "alpha", "V"):
            out[k].append(p.get(k))
        out["beta"].append(g.get("beta"))
        out["saturated"].append(g.get("saturated"))

    record()
    for k in range(n):
        t = k * H
        p.set("beta", g.get("beta_hold"))
        p.set("w_z", gust(t))
        for to, frm in (("x_in", "x"), ("V_in", "V"), ("deviation_in", "deviation"), ("gamma_in", "gamma")):
            g.set(to, p.get(frm))
        g.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        p.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        record()
    g.close()
    p.close()
    return {k: np.array(v) for k, v in out.items()}


def gust(t, a=8.0, start=4.0, length=1.0):
    return 0.5 * a * (1.0 - math.cos(2.0 * math.pi * (t - start) / length)) if start <= t <= start + length else 0.0


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_closed_loop_is_the_two_fmus_under_fmpy(version):
    """A real rocket (thrust scale, a launch error, a servo with its limits,
    the example wind unknown to the guidance, a vertical gust through w_z),
    the guidance at 40 kN with the loop on at 3 rad/s: the same numbers as
    the FMUs of the wheel under fmpy, to 1e-12 m (measured: bit for bit)."""
    H, t_final = 0.01, 10.0
    wind = str(ROOT / "data" / "wind.csv")
    guidance = {"T0": 40000.0, "lineBandwidth": 3.0, "servoFrequency": 15.0, "canardLimit": 0.25}
    plant = {"thrustScale": 0.98, "gammaError0": 0.003, "tipOffRate": 0.02, "servoRateLimit": 5.0,
             "windTable": wind}
    s = rg.closed_loop(H=H, t_final=t_final, plant=plant, plant_inputs={"w_z": gust}, **guidance)
    # What the package gives each unit: the guidance's shared parameters
    # reach the plant too (T0, the servo, the canards' stop).
    both = {k: v for k, v in guidance.items() if k in ("T0", "servoFrequency", "canardLimit")}
    ref = fmpy_loop(version, H, t_final, {"stateSource": "measured", "lineFeedback": "on", **guidance},
                    {**both, **plant}, gust)
    assert len(s["t"]) == len(ref["deviation"]) == 1001
    assert np.array_equal(s["t"], np.arange(1001) * H)
    for k in ("deviation", "beta", "beta_actual", "alpha", "V"):
        assert np.max(np.abs(s[k] - ref[k])) <= 1e-12, k
    assert np.array_equal(s["saturated"], ref["saturated"])
    assert 0.01 < np.max(np.abs(s["deviation"])) < 1.0  # a real rocket, held near the line


def test_the_loop_holds_the_line_where_the_feed_forward_law_does_not():
    """Launched 0.2 deg off the line: the paper's law alone flies parallel
    to it and leaves it by metres; the loop brings it back."""
    off = rg.closed_loop(H=0.01, t_final=20.0, line_feedback=False, plant={"gammaError0": math.radians(0.2)})
    on = rg.closed_loop(H=0.01, t_final=20.0, plant={"gammaError0": math.radians(0.2)})
    assert abs(off["deviation"][-1]) > 10.0
    assert abs(on["deviation"][-1]) < 0.05 < np.max(np.abs(on["deviation"]))


def test_closed_loop_refusals_name_the_variable():
    with pytest.raises(rg.ParameterError) as e:
        rg.closed_loop(t_final=1.0, T=1.0)
    assert e.value.parameter == "T" and "RocketGuidance has no variable 'T'" in str(e.value)
    with pytest.raises(rg.ParameterError) as e:
        rg.closed_loop(t_final=1.0, plant={"lineBandwidth": 3.0})
    assert e.value.parameter == "lineBandwidth" and "RocketPlant" in str(e.value)
    with pytest.raises(rg.ParameterError) as e:
        rg.closed_loop(t_final=1.0, stateSource="measured")
    assert "state_source=" in str(e.value)
    with pytest.raises(rg.ParameterError, match="expected one of internal, measured"):
        rg.closed_loop(t_final=1.0, state_source="gps")
    with pytest.raises(rg.ParameterError, match="'beta_hold' or 'beta'"):
        rg.closed_loop(t_final=1.0, connect="beta_actual")
    with pytest.raises(rg.ParameterError) as e:
        rg.closed_loop(t_final=1.0, plant={"servoDamping": -1.0})
    assert "RocketPlant" in str(e.value) and "servoDamping" in str(e.value)
    with pytest.raises(rg.ParameterError, match="99 values for 100 steps"):
        rg.closed_loop(t_final=1.0, plant_inputs={"w_z": np.zeros(99)})


def test_a_failed_step_raises_with_the_points_before_it():
    w = np.zeros(100)
    w[50] = np.nan
    with pytest.raises(rg.SolverError) as e:
        rg.closed_loop(t_final=1.0, guidance_inputs={"w_x": w})
    assert e.value.time == 0.5 and "RocketGuidance" in str(e.value)
    assert len(e.value.partial["t"]) == 51


def test_the_units_warnings_are_issued_and_progress_is_reported():
    seen = []
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        rg.closed_loop(t_final=2.0, servoFrequency=15.0, servoRateLimit=0.01,
                       progress=lambda k, n: seen.append((k, n)))
    assert any(str(x.message).startswith("RocketGuidance: ") for x in w), [str(x.message) for x in w]
    assert seen == [(0, 200), (64, 200), (128, 200), (192, 200), (200, 200)]
