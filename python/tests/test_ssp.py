"""parameterize_fmu and write_ssp: the copies fly their start values in fmpy,
and the SSP package runs through libcosim (which reads no Enumeration: the
copies carry them) and fmpy's SSP master, against closed_loop."""
import math
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import rocket_guidance as rg
from conftest import ROOT
from fmpy_units import Unit

WIND = ROOT / "data" / "wind.csv"


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_parameterized_copy_flies_its_start_values(tmp_path, version):
    """T0 = 50 kN, a wind table (copied into the FMU) and the curved path by
    name: the copy alone, with nothing set, gives simulate's beta."""
    copy = rg.parameterize_fmu("RocketGuidance", tmp_path / "g.fmu", fmi_version=version, T0=50000.0,
                               windTable=WIND, stateSource="internal")
    assert validate_fmu(copy) == []
    with zipfile.ZipFile(copy) as z:
        text = z.read("resources/startValues.txt").decode()
        assert z.read("resources/files/wind.csv") == WIND.read_bytes()
    assert "T0 = 50000.0\n" in text and "windTable = files/wind.csv\n" in text and "stateSource = 1\n" in text
    r = simulate_fmu(copy, stop_time=5.0, output_interval=1e-3, output=["beta", "alpha"])
    lib = rg.simulate(T0=50000.0, windTable=WIND, t_final=5.0)
    assert np.max(np.abs(r["beta"] - lib["beta"])) < 1e-12
    still = rg.simulate(T0=50000.0, t_final=5.0)
    assert np.max(np.abs(r["alpha"] - still["alpha"])) > 1e-4  # the wind was flown


def test_a_copy_of_a_copy_keeps_the_first_ones_values(tmp_path):
    a = rg.parameterize_fmu("RocketPlant", tmp_path / "a.fmu", T0=40000.0, thrustScale=0.9)
    b = rg.parameterize_fmu(a, tmp_path / "b.fmu", thrustScale=1.05)
    with zipfile.ZipFile(b) as z:
        text = z.read("resources/startValues.txt").decode()
    assert "T0 = 40000.0\n" in text and "thrustScale = 1.05\n" in text and "0.9" not in text


def test_parameterize_refuses_by_name(tmp_path):
    cases = [({"T": 1.0}, "RocketGuidance has no variable 'T'"),
             ({"x_in": 1.0}, "is an input of RocketGuidance"),
             ({"beta": 1.0}, "is an output"),
             ({"lineFeedback": "maybe"}, "expected one of off, on"),
             ({"lineFeedback": 7}, "expected one of off, on"),
             ({"T0": "big"}, "expected a number"),
             ({"windTable": "/no/such/wind.csv"}, "no such file")]
    for values, words in cases:
        with pytest.raises(rg.ParameterError) as e:
            rg.parameterize_fmu("RocketGuidance", tmp_path / "x.fmu", **values)
        assert words in str(e.value) and e.value.parameter == next(iter(values)), str(e.value)
    assert not (tmp_path / "x.fmu").exists()


def real_rocket():
    return dict(plant={"thrustScale": 0.98, "gammaError0": 0.003, "servoFrequency": 15.0, "windTable": WIND},
                lineBandwidth=3.0, canardLimit=0.25, T0=40000.0)


def test_the_ssp_runs_in_libcosim_with_the_loop_on_as_closed_loop_does(tmp_path):
    """libcosim ignores Enumeration variables, so before the copies it could
    not switch the measured state and the loop on; with them the SSP's
    system is closed_loop's, to the last bits (libcosim transfers the
    connections at each communication point, then steps every unit)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from fmpy import read_model_description
    H, stop = 0.01, 10.0
    ssp = rg.write_ssp(tmp_path / "loop.ssp", H=H, t_final=stop, **real_rocket())
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(H * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    plant = ex.slave_index_from_instance_name("plant")
    vr = {v.name: v.valueReference for v in read_model_description(rg.fmu_path("RocketPlant")).modelVariables}
    dev = []
    for k in range(int(round(stop / H)) + 1):
        if k:
            ex.step()
        dev.append(obs.last_real_values(plant, [vr["deviation"]])[0])
    ref = rg.closed_loop(H=H, t_final=stop, **real_rocket())
    d = np.max(np.abs(np.array(dev) - ref["deviation"]))
    print(f"libcosim SSP vs closed_loop: {d:.2e} m, max |deviation| {np.max(np.abs(ref['deviation'])):.3f} m")
    assert d < 1e-9
    # Without the loop (the defaults libcosim used to fly) the rocket leaves.
    off = rg.closed_loop(H=H, t_final=stop, line_feedback=False, **real_rocket())
    assert np.max(np.abs(off["deviation"])) > 10 * np.max(np.abs(ref["deviation"]))


def fmpy_ssp_master(version, H, stop, guidance, plant):
    """fmpy's SSP semantics (every connector 0 before the first step, all
    units step, then the connections), on the wheel's FMUs."""
    g, p = Unit("RocketGuidance", version, guidance), Unit("RocketPlant", version, plant)
    beta, dev = 0.0, []
    for k in range(int(round(stop / H))):
        p.set("beta", beta)
        g.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        p.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        beta = g.get("beta_hold")
        dev.append(p.get("deviation"))
    g.close()
    p.close()
    return np.array(dev)


def test_the_ssp_runs_in_fmpys_ssp_master_on_the_internal_state(tmp_path):
    """fmpy's SSP master reads the copies' start values too (it ignores the
    bindings); it starts every connector at 0, so the plant flies the first
    step with beta = 0 (a master of the same semantics agrees to rounding)
    and the measured state gets V_in = 0 (refused: the troubleshooting page)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.fmi1 import FMICallException
    H, stop = 0.01, 5.0
    ssp = rg.write_ssp(tmp_path / "internal.ssp", H=H, t_final=stop, state_source="internal", line_feedback=False,
                       T0=50000.0, plant={"thrustScale": 1.02})
    r = simulate_ssp(str(ssp), stop_time=stop, step_size=H)
    same = fmpy_ssp_master("2.0", H, stop, {"T0": 50000.0}, {"T0": 50000.0, "thrustScale": 1.02})
    n = len(same)
    assert np.max(np.abs(r["plant.deviation"][:n] - same)) < 1e-9
    # The copies' values were flown: the 2 % thrust error, with no loop,
    # leaves the line by decimetres in 5 s.
    nominal = fmpy_ssp_master("2.0", H, stop, {"T0": 50000.0}, {"T0": 50000.0})
    assert np.max(np.abs(same - nominal)) > 0.3
    with pytest.raises(FMICallException, match="discard"):
        simulate_ssp(str(rg.write_ssp(tmp_path / "measured.ssp", H=H, t_final=H)), stop_time=H, step_size=H)


def test_write_ssp_checks_the_parameters_first_by_name(tmp_path):
    with pytest.raises(rg.ParameterError, match="RocketPlant has no variable 'thrust'"):
        rg.write_ssp(tmp_path / "x.ssp", plant={"thrust": 1.0})
    with pytest.raises(rg.ParameterError, match="'aeroTable'"):
        rg.write_ssp(tmp_path / "x.ssp", aero="x.csv")
    assert not (tmp_path / "x.ssp").exists()
    ssd = zipfile.ZipFile(rg.write_ssp(tmp_path / "ok.ssp", T0=30000.0)).read("SystemStructure.ssd").decode()
    assert 'version="1.0"' in ssd and 'startConnector="beta_hold"' in ssd and "H = 0.01 s" in ssd
    assert ssd.count('<ssv:Parameter name="T0"><ssv:Real value="30000.0"/>') == 2  # both units
