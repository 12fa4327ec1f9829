"""The closed loop RocketGuidance -> RocketPlant (and, measured, back), three
ways: a Python master on fmpy, the SSP package, libcosimpy."""
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import rocketsim

STOP = 3.0


@pytest.fixture(scope="module")
def master():
    return {m: rocketsim.closed_loop_fmpy(stop_time=STOP, measured=m) for m in (False, True)}


def test_libcosimpy_agrees_with_the_python_master(master):
    """Both are fixed-step Jacobi masters that apply the connections before
    each step: on the guidance's own state they agree to rounding (5e-12 m);
    we allow 1e-9 m."""
    c = rocketsim.closed_loop_cosim(stop_time=STOP)
    diff = np.max(np.abs(c["deviation"] - master[False]["deviation"]))
    assert diff < 1e-9, f"{diff:.2e} m"


def test_ssp_through_libcosimpy_agrees_with_the_python_master(master):
    c = rocketsim.closed_loop_ssp_cosim(stop_time=STOP)
    diff = np.max(np.abs(c["deviation"] - master[False]["deviation"]))
    assert diff < 1e-9, f"{diff:.2e} m"


def test_libcosimpy_cannot_set_the_enumerations():
    """libcosim 0.0.6 ignores Enumeration variables (it says so in its log):
    setting stateSource or lineFeedback is refused, so on libcosim the units
    run with their defaults (internal state, no line feedback). When it
    learns them, this test fails and the measured and feedback loops can be
    tested there too."""
    with pytest.raises(AssertionError):
        rocketsim.closed_loop_cosim(stop_time=0.01, measured=True)
    with pytest.raises(AssertionError):
        rocketsim.closed_loop_cosim(stop_time=0.01, feedback=True)


def test_ssp_through_fmpy_agrees_with_a_master_of_the_same_semantics():
    """fmpy's SSP master starts every connector at 0 and applies connections
    after the step, so the plant flies the first step with beta = 0 (and its
    rows are labelled with the step's start time). The Python master with the
    same first-step input agrees to rounding."""
    ssp = rocketsim.closed_loop_ssp(stop_time=STOP)
    same = rocketsim.closed_loop_fmpy(stop_time=STOP, zero_first_input=True)
    n = len(same["time"]) - 1
    diff = np.max(np.abs(ssp["plant.deviation"][:n] - same["deviation"][1:]))
    assert diff < 1e-9, f"{diff:.2e} m"
    # That one zero-beta step alone costs centimetres.
    assert np.max(np.abs(same["deviation"])) > 3 * np.max(np.abs(rocketsim.closed_loop_fmpy(stop_time=STOP)["deviation"]))


def test_fmpy_ssp_cannot_run_the_measured_loop():
    """With its connectors at 0, fmpy's SSP master hands the guidance V_in = 0
    at the first step; the guidance refuses a non-positive measured speed with
    fmi2Discard (as it must), and fmpy stops."""
    with pytest.raises(FMICallException, match="discard"):
        rocketsim.closed_loop_ssp(stop_time=0.01, measured=True)


def test_the_loop_stays_near_the_line_and_a_thrust_error_does_not(master):
    """Open loop at H = 1 ms: the plant holds beta over each step, which lags
    the command by half a step on average: millimetres. A 5 % thrust error
    leaves the line by metres, because the paper's law is a feed-forward command."""
    assert np.max(np.abs(master[False]["deviation"])) < 0.02
    off = rocketsim.closed_loop_fmpy(stop_time=STOP, thrust_factor=1.05)
    assert np.max(np.abs(off["deviation"])) > 10 * np.max(np.abs(master[False]["deviation"]))


def test_the_loop_flies_the_curved_path():
    """Both units on the bundled example path (pathTable = path.csv, a
    pitch-over from 25 to 15 deg over 8 km): the plant's deviation is the
    normal distance from the path, and at H = 1 ms it stays at centimetres.
    The held beta lags the command by half a step, as on the line, but beta
    changes faster on the pitch-over (from +2.3 to -4 deg in 4 s): measured
    18.5 mm against the line's 3.8 mm over these 3 s. Flown with the mean of
    the command over each step it is 1.3e-5 m (fmu/plant/tests/plant.rs):
    the lag, not the law, is what the closed-loop issue removes."""
    curved = rocketsim.closed_loop_fmpy(stop_time=STOP, path_table="path.csv")
    line = rocketsim.closed_loop_fmpy(stop_time=STOP)
    worst = np.max(np.abs(curved["deviation"]))
    assert worst < 0.05, worst
    assert worst > np.max(np.abs(line["deviation"]))
    # It flew a different path: x along it differs from the line's.
    assert np.max(np.abs(curved["alpha"] - line["alpha"])) > 1e-3


@pytest.mark.parametrize("thrust", [23000.0, 50000.0, 100000.0])
def test_beta_hold_keeps_the_plant_on_the_line(thrust):
    """For masters that hold inputs over a step (this one, fmpy's, libcosim):
    connecting RocketGuidance's beta_hold instead of beta. Over 25 s, perfect
    model: targets 1e-4 m at H = 1 ms and 1e-3 m at 10 ms (measured 2.0e-5,
    4.0e-5, 8.6e-5 m at 1 ms and 2.0e-5, 4.0e-5, 9.0e-5 m at 10 ms); beta held
    instead misses both (3.3e-2 m and 0.33 m at 23 kN)."""
    for step, bound in [(1e-3, 1e-4), (1e-2, 1e-3)]:
        held = rocketsim.closed_loop_fmpy(thrust=thrust, step=step, hold=True)
        plain = rocketsim.closed_loop_fmpy(thrust=thrust, step=step)
        assert np.max(np.abs(held["deviation"])) <= bound, (step, np.max(np.abs(held["deviation"])))
        assert np.max(np.abs(plain["deviation"])) > bound, (step, np.max(np.abs(plain["deviation"])))


def test_beta_hold_through_libcosimpy():
    """The same through libcosim (its own fixed-step master, which holds the
    connected value over each step): H = 10 ms, 25 s; measured 2.0e-5 m with
    beta_hold against 0.33 m with beta."""
    held = rocketsim.closed_loop_cosim(step=1e-2, hold=True)
    plain = rocketsim.closed_loop_cosim(step=1e-2)
    assert np.max(np.abs(held["deviation"])) <= 1e-3
    assert np.max(np.abs(plain["deviation"])) > 1e-3


# The model errors of the findings: (name, thrustFactor, plant start values,
# bound on max |deviation| over 25 s with lineFeedback = on). J x 1.05 barely
# moves the open loop (sub-millimetre), so its bound sits below that.
MODEL_ERRORS = [
    ("thrustFactor 0.95", 0.95, {}, 0.1),
    ("thrustFactor 1.05", 1.05, {}, 0.1),
    ("cd0Factor 1.10", 1.0, {"cd0Factor": 1.10}, 0.5),
    ("claFactor 0.95", 1.0, {"claFactor": 0.95}, 0.5),
    ("cmbFactor 0.90", 1.0, {"cmbFactor": 0.90}, 0.5),
    ("JFactor 1.05", 1.0, {"JFactor": 1.05}, 2e-4),
]


@pytest.mark.parametrize("step", [1e-3, 1e-2])
@pytest.mark.parametrize("name,thrust_factor,plant_start,bound", MODEL_ERRORS)
def test_the_loop_holds_the_line_against_model_errors(name, thrust_factor, plant_start, bound, step):
    """The plant flies its own errors; RocketGuidance, nominal, closes the loop
    on the plant's deviation, gamma and x (lineFeedback = on, measured x and V,
    beta_hold). Without the loop (the same otherwise) every case leaves the
    bound; with it, each stays inside, at every thrust of the example."""
    for thrust in (23000.0, 50000.0, 100000.0):
        run = lambda fb: rocketsim.closed_loop_fmpy(thrust=thrust, step=step, measured=True, hold=True, feedback=fb,
                                                    thrust_factor=thrust_factor, plant_start=plant_start)
        on, off = run(True), run(False)
        worst_on, worst_off = np.max(np.abs(on["deviation"])), np.max(np.abs(off["deviation"]))
        assert worst_off > bound, (thrust, worst_off)
        assert worst_on <= bound, (thrust, worst_on)


def test_bad_measurements_are_discarded():
    """A NaN deviation with the loop on: fmi2Discard at the last good point,
    with the reason; the same input with the loop off is ignored."""
    from fmpy.fmi1 import FMICallException
    for feedback in (True, False):
        g = rocketsim.Unit(rocketsim.GUIDANCE, "g", {"lineFeedback": 2 if feedback else 1})
        g.initialize(1.0)
        g.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
        g.set("deviation_in", float("nan"))
        if feedback:
            with pytest.raises(FMICallException, match="discard"):
                g.fmu.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01)
            assert g.fmu.getRealStatus(2) == pytest.approx(0.01)
        else:
            g.fmu.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01)
        g.close()


def test_derivatives_survive_sampling_at_small_steps():
    """beta with its first and second derivatives (fmi2GetRealOutputDerivatives
    -> fmi2SetRealInputDerivatives): RocketPlant follows their polynomial over
    the step. At 1 ms, 23 kN: 3.7e-5 m against 3.3e-2 m held; the
    extrapolation's error grows with H (1.7e-3 m at 10 ms), where beta_hold
    does not. Both units say so in their model descriptions."""
    from fmpy import read_model_description
    assert read_model_description(str(rocketsim.GUIDANCE)).coSimulation.maxOutputDerivativeOrder == 2
    assert read_model_description(str(rocketsim.PLANT)).coSimulation.canInterpolateInputs
    der = rocketsim.closed_loop_fmpy(step=1e-3, derivatives=True)
    plain = rocketsim.closed_loop_fmpy(step=1e-3)
    assert np.max(np.abs(der["deviation"])) < 1e-4
    assert np.max(np.abs(plain["deviation"])) > 100 * np.max(np.abs(der["deviation"]))
    coarse = rocketsim.closed_loop_fmpy(step=1e-2, derivatives=True)
    hold = rocketsim.closed_loop_fmpy(step=1e-2, hold=True)
    assert np.max(np.abs(hold["deviation"])) < np.max(np.abs(coarse["deviation"])) < 1e-2


def test_the_loop_holds_the_curved_path():
    """The bundled pitch-over path, a 5 % thrust error, H = 10 ms: the loop on
    keeps the rocket within 1 cm of the path (measured 6.3 mm), off it leaves
    by 0.2 m; a C_m^beta error of 10 %: 0.40 m against 52 m."""
    for tf, start, bound in [(1.05, {}, 0.02), (1.0, {"cmbFactor": 0.9}, 0.5)]:
        run = lambda fb: rocketsim.closed_loop_fmpy(step=1e-2, path_table="path.csv", measured=True, hold=True,
                                                    feedback=fb, thrust_factor=tf, plant_start=start)
        assert np.max(np.abs(run(True)["deviation"])) <= bound
        assert np.max(np.abs(run(False)["deviation"])) > 10 * bound
