"""The FMI 3.0 units (target/fmu/fmi3/*.fmu) through fmpy: valid, described
as the FMI 2.0 units are (fmpy's own parser reads both descriptions), the
same outputs to the bit, the same closed loop, and the reliability checks of
the 2.0 units: misuse, states, threads."""
import ctypes
import os
import random
import re
import subprocess
import sys
import threading
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import rocketsim
from conftest import THRUSTS

FMU_DIR = rocketsim.FMU_DIR
UNITS = ["RocketGuidance", "RocketPlant", "NullUnit"]
FMI3 = {u: FMU_DIR / "fmi3" / f"{u}.fmu" for u in UNITS}
FMI2 = {u: FMU_DIR / f"{u}.fmu" for u in UNITS}
HEADER = rocketsim.ROOT / "third_party" / "fmi3-headers" / "fmi3FunctionTypes.h"


def header_functions():
    text = HEADER.read_text()
    names = set()
    for part in text.split("typedef")[1:]:
        head = part.split("(")[0].split()
        if head and head[-1].startswith("fmi3") and head[-1].endswith("TYPE"):
            names.add(head[-1][:-4])
    return sorted(names)


@pytest.mark.parametrize("unit", UNITS)
def test_validation_finds_no_problems(unit):
    assert validate_fmu(str(FMI3[unit])) == []


@pytest.mark.parametrize("unit", UNITS)
def test_fmutool_check_is_clean(unit):
    """fmu_manipulation_toolbox's checks, a second validator (its own XML
    schema and semantic rules)."""
    fmutool = os.path.join(os.path.dirname(sys.executable), "fmutool")
    r = subprocess.run([fmutool, "-input", str(FMI3[unit]), "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-3.0" in out and "No semantic error against the FMI-3 standard." in out, out


@pytest.mark.parametrize("unit", UNITS)
def test_every_function_of_the_header_is_exported_and_the_layout_is_3_0(unit, tmp_path):
    functions = header_functions()
    assert len(functions) == 75
    with zipfile.ZipFile(FMI3[unit]) as z:
        names = z.namelist()
    for entry in ["modelDescription.xml", f"binaries/x86_64-linux/{unit}.so", "resources/aero.csv",
                  "documentation/index.html", "documentation/licenses/LICENSE-MIT",
                  "documentation/licenses/LICENSE-APACHE", "documentation/licenses/THIRD-PARTY-NOTICES.txt"] + (["documentation/fig10_beta.png", "terminalsAndIcons/icon.png"]
                                                 if unit != "NullUnit" else []):
        assert entry in names, names
    assert not any(n.startswith(("binaries/linux64", "binaries/win64")) for n in names), names
    d = extract(str(FMI3[unit]), str(tmp_path))
    nm = subprocess.run(["nm", "-D", "--defined-only", os.path.join(d, "binaries", "x86_64-linux", unit + ".so")],
                        capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in nm.splitlines() if line.strip()}
    missing = [f for f in functions if f not in symbols]
    assert not missing, missing


def described(path, leave_out=()):
    """What a description says, version-neutral, as fmpy reads it
    (dependencies on the variables `leave_out` left out)."""
    md = read_model_description(str(path))
    variables = {}
    for v in md.modelVariables:
        variables[v.name] = dict(vr=v.valueReference, causality=v.causality, variability=v.variability,
                                 initial=v.initial, unit=v.unit, display=v.displayUnit,
                                 start=v.start, description=v.description,
                                 declared=v.declaredType.name if v.declaredType else None,
                                 type={"Real": "Float64", "Integer": "Int32"}.get(v.type, v.type))
    units = {u.name: (u.baseUnit.kg, u.baseUnit.m, u.baseUnit.s, u.baseUnit.rad,
                      [(d.name, d.factor) for d in u.displayUnits]) for u in md.unitDefinitions}
    enums = {t.name: [(i.name, int(i.value), i.description) for i in t.items] for t in md.typeDefinitions}
    structure = {
        "outputs": sorted((u.variable.name, sorted(d.name for d in (u.dependencies or [])
                                                   if d.name not in leave_out)) for u in md.outputs),
        "initial": sorted((u.variable.name, sorted(d.name for d in (u.dependencies or [])
                                                   if d.name not in leave_out)) for u in md.initialUnknowns),
    }
    de = md.defaultExperiment
    return dict(md=md, variables=variables, units=units, enums=enums, structure=structure,
                experiment=(de.startTime, de.stopTime, de.stepSize),
                categories=[(c.name, c.description) for c in md.logCategories])


@pytest.mark.parametrize("unit", UNITS)
def test_the_two_descriptions_say_the_same(unit):
    """Same names, value references, causalities, variabilities, initial,
    units, display units, start values, descriptions, enumerations, log
    categories, default experiment, model structure, and the GUID as the
    instantiation token; 3.0 adds only `time` and, for the rocket units, the
    aerodynamic table as arrays (aero.n and the nine aero.* columns, on
    which the initial outputs also depend), and names the types its way
    (Real -> Float64, Integer -> Int32)."""
    arrays = {f"aero.{c}" for c in AERO_COLUMNS} | {"aero.n"} if unit != "NullUnit" else set()
    two, three = described(FMI2[unit]), described(FMI3[unit], leave_out=arrays)
    assert two["md"].fmiVersion == "2.0" and three["md"].fmiVersion == "3.0"
    assert three["md"].instantiationToken == two["md"].guid
    assert set(three["variables"]) == set(two["variables"]) | {"time"} | arrays
    n = three["variables"].get("aero.n")
    assert n is None or (n["causality"], n["type"]) == ("structuralParameter", "UInt64")
    time = three["variables"]["time"]
    assert (time["vr"], time["causality"], time["variability"]) == (0, "independent", "continuous")
    for name, v2 in two["variables"].items():
        assert three["variables"][name] == v2, name
    for key in ["units", "enums", "structure", "experiment", "categories"]:
        assert three[key] == two[key], key
    c2, c3 = two["md"].coSimulation, three["md"].coSimulation
    assert c3.maxOutputDerivativeOrder == c2.maxOutputDerivativeOrder
    assert c3.canGetAndSetFMUstate and c3.canSerializeFMUstate
    assert c3.canHandleVariableCommunicationStepSize
    assert c3.providesIntermediateUpdate == (unit == "RocketPlant") and not c3.mightReturnEarlyFromDoStep
    # fmpy does not read intermediateUpdate: from the XML itself.
    with zipfile.ZipFile(FMI3[unit]) as z:
        xml = z.read("modelDescription.xml").decode()
    flagged = re.findall(r'<Float64 name="([^"]+)"[^>]*intermediateUpdate="true"', xml)
    assert flagged == (["beta"] if unit == "RocketPlant" else [])


OUTPUTS = ["alpha", "beta", "V", "x", "h", "mach", "q", "thrust", "mass", "gamma", "beta_hold", "downrange",
           "iterations", "stage"]


@pytest.mark.parametrize("thrust", THRUSTS)
def test_the_paper_cases_equal_the_fmi2_unit_to_the_bit(thrust):
    """25 s at H = 1 ms, every communication point: the same binary behind
    both interfaces, so equal bits, not a tolerance."""
    run = lambda p: simulate_fmu(str(p), start_values={"T0": thrust}, stop_time=25.0, step_size=1e-3,
                                 output_interval=1e-3, output=OUTPUTS)
    a, b = run(FMI2["RocketGuidance"]), run(FMI3["RocketGuidance"])
    assert len(a) == len(b) == 25001
    for name in ["time"] + OUTPUTS:
        assert np.array_equal(a[name], b[name]), name


@pytest.mark.parametrize("flags", [
    dict(hold=True, step=1e-2),
    dict(measured=True, hold=True, feedback=True, thrust_factor=1.05, step=1e-2),
    dict(path_table="path.csv", measured=True, hold=True, feedback=True, step=1e-2),
], ids=["beta_hold", "feedback-thrust-error", "curved-feedback"])
def test_the_closed_loop_as_fmi3_units_gives_the_same_deviations(flags):
    """The system tests' loop, both units as FMI 3.0 (doStep's out-arguments
    checked at every step by rocketsim.Unit.step): the same deviation, to the
    bit, as with the 2.0 units."""
    two = rocketsim.closed_loop_fmpy(**flags)
    three = rocketsim.closed_loop_fmpy(version=3, **flags)
    for k in ["deviation", "beta", "x", "V"]:
        assert np.array_equal(two[k], three[k]), k
    assert np.max(np.abs(three["deviation"])) < 0.1


def real_outputs(md):
    """The names of a description's Real outputs, in its order."""
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]


def test_output_derivatives_equal_the_fmi2_ones():
    """fmi3GetOutputDerivatives of every Real output (orders 1, 2) against
    fmi2GetRealOutputDerivatives over 2 s of the curved path."""
    start = {"pathTable": "path.csv"}
    g2 = rocketsim.Unit(FMI2["RocketGuidance"], "g2", start)
    g3 = rocketsim.Unit(FMI3["RocketGuidance"], "g3", start)
    for u in (g2, g3):
        u.initialize(3.0)
    names = real_outputs(g2.md)
    assert len(names) == 14 and names == real_outputs(g3.md)
    vrs = [g2.vr[n] for n in names]
    assert vrs == [g3.vr[n] for n in names]
    for k in range(200):
        for u in (g2, g3):
            u.step(k * 0.01, 0.01)
        for order in (1, 2):
            d2 = g2.fmu.getRealOutputDerivatives(vrs, [order] * len(vrs))
            d3 = g3.fmu.getOutputDerivatives(vrs, [order] * len(vrs))
            assert list(d2) == list(d3)
    with pytest.raises(FMICallException):
        g3.fmu.getOutputDerivatives([g3.vr["beta"]], [3])
    g2.close()
    g3.close()


def test_every_continuous_output_has_derivatives_that_match_finite_differences():
    """The checker's trace, fmi3GetOutputDerivatives([kappa, alpha, gamma],
    orders [2, 2, 2]), is served; on the curved path at 1 ms the first and
    second derivatives of the outputs the method does not difference (h,
    mach, gamma, kappa, downrange, x, V) equal central differences of the
    run to 1e-3 of their range, away from the spline's knots, where kappa's
    second derivative jumps (conformance3.rs checks all of them)."""
    g = rocketsim.Unit(FMI3["RocketGuidance"], "fd", {"pathTable": "path.csv"})
    g.initialize(3.0)
    names = ["h", "mach", "gamma", "kappa", "downrange", "x", "V"]
    vrs = [g.vr[n] for n in names]
    h = 1e-3
    y, d1, d2 = [], [], []
    for k in range(1500):
        y.append(g.get(*names))
        d1.append(g.fmu.getOutputDerivatives(vrs, [1] * len(vrs)))
        d2.append(g.fmu.getOutputDerivatives(vrs, [2] * len(vrs)))
        g.step(k * h, h)
    trace = g.fmu.getOutputDerivatives([g.vr["kappa"], g.vr["alpha"], g.vr["gamma"]], [2, 2, 2])
    assert all(np.isfinite(trace)) and trace[0] != 0.0 and trace[2] != 0.0
    g.close()
    y, d1, d2 = np.array(y), np.array(d1), np.array(d2)
    fd1 = (y[2:] - y[:-2]) / (2 * h)
    fd2 = (y[2:] - 2 * y[1:-1] + y[:-2]) / h**2
    rows = (rocketsim.ROOT / "data" / "path.csv").read_text().splitlines()
    knots = np.array([float(r.split(",")[0]) for r in rows if r and r[0].isdigit()])
    x = y[:, names.index("x")]
    near = np.array([np.any((knots >= x[k] - 2.0) & (knots <= x[k + 2] + 2.0)) for k in range(len(x) - 2)])
    inner = np.zeros(len(x) - 2, bool)
    inner[4:-4] = True  # the first points: the differences' start
    inner &= ~near
    assert inner.sum() > 1000
    for j, n in enumerate(names):
        for got, fd in ((d1[1:-1, j], fd1[:, j]), (d2[1:-1, j], fd2[:, j])):
            err = np.max(np.abs(got[inner] - fd[inner]))
            noise = 64 * np.finfo(float).eps * np.max(np.abs(y[:, j])) / h**2
            assert err <= 1e-3 * np.max(np.abs(fd[inner])) + noise, n


def fly(u, t0, t1, h=1e-3):
    n = int(round((t1 - t0) / h))
    for k in range(n):
        u.step(t0 + k * h, h)
    return u.get("alpha", "beta", "V", "x")


def test_states_roll_back_and_resume_in_another_instance():
    """fmi3GetFMUState at 1 s, on to 2 s, back, on to 2 s again: the same
    bits; the serialized state resumed by a second instance: the same bits;
    a 2.0 state is refused by the 3.0 unit with the reason, and so is a
    corrupted one."""
    u = rocketsim.Unit(FMI3["RocketGuidance"], "a")
    u.initialize(3.0)
    fly(u, 0.0, 1.0)
    s = u.fmu.getFMUState()
    first = fly(u, 1.0, 2.0)
    u.fmu.setFMUState(s)
    assert fly(u, 1.0, 2.0) == first
    data = u.fmu.serializeFMUState(s)
    other = rocketsim.Unit(FMI3["RocketGuidance"], "b")
    other.fmu.setFMUState(other.fmu.deserializeFMUState(data))
    assert fly(other, 1.0, 2.0) == first
    for bad in [bytes(data[:-1]), bytes(data[:40]) + bytes([data[40] ^ 1]) + bytes(data[41:])]:
        with pytest.raises(FMICallException):
            other.fmu.deserializeFMUState(bad)
    v2 = rocketsim.Unit(FMI2["RocketGuidance"], "v2")
    v2.initialize(3.0)
    state2 = v2.fmu.serializeFMUState(v2.fmu.getFMUstate())
    assert state2[:8] == b"FMI2SNAP" and bytes(data[:8]) == b"FMI3SNAP"
    with pytest.raises(FMICallException):
        other.fmu.deserializeFMUState(state2)
    assert fly(other, 2.0, 2.1) == fly(u, 2.0, 2.1)
    for x in (u, other, v2):
        x.close()


def raw_do_step(fmu, t, h):
    """fmi3DoStep through ctypes: the status and the four out-arguments
    (fmpy's doStep raises on a discard and drops them)."""
    event, terminate, early, last = (ctypes.c_bool(), ctypes.c_bool(), ctypes.c_bool(), ctypes.c_double())
    status = fmu.dll.fmi3DoStep(ctypes.c_void_p(fmu.component), ctypes.c_double(t), ctypes.c_double(h),
                                ctypes.c_bool(True), ctypes.byref(event), ctypes.byref(terminate),
                                ctypes.byref(early), ctypes.byref(last))
    return status, event.value, terminate.value, early.value, last.value


def test_a_discarded_step_leaves_the_unit_as_before_the_call():
    """FMI 3.0 4.2.1: fmi3Discard "if the FMU is in the same state as before
    the call". The checker's trace: after 0.5 s, a step to 120 s fails where
    the law leaves the incidence range (53.7 s): fmi3Discard with
    lastSuccessfulTime = 0.5 and earlyReturn false, every output (and stage)
    as before, the failure's time in the log; the retry of a smaller step
    from 0.5 s through FMU3Slave is accepted and equals a fresh instance's.
    A NaN deviation with the loop on is the same."""
    names = real_outputs(read_model_description(str(FMI3["RocketGuidance"]))) + ["time"]
    g = rocketsim.Unit(FMI3["RocketGuidance"], "g")
    g.initialize(200.0)
    g.step(0.0, 0.5)
    stage = lambda u: u.fmu.getInt64([u.vr["stage"]])[0]
    before = (g.get(*names), stage(g))
    assert before[1] == 1
    assert raw_do_step(g.fmu, 0.5, 120.0) == (2, False, False, False, 0.5)
    assert (g.get(*names), stage(g)) == before
    with pytest.raises(FMICallException):
        g.fmu.doStep(0.5, 120.0)
    g.step(0.5, 0.01)
    fresh = rocketsim.Unit(FMI3["RocketGuidance"], "fresh")
    fresh.initialize(200.0)
    fresh.step(0.0, 0.5)
    fresh.step(0.5, 0.01)
    assert g.get(*names) == fresh.get(*names)
    for u in (g, fresh):
        u.close()
    # The log says where the law failed.
    r = Raw()
    r.init(stop=200.0)
    assert r.step(0.0, 0.5) == 0 and r.step(0.5, 120.0) == 2
    assert any(s == 2 and "the model failed at t = 53." in m and "back at t = 0.5" in m for s, c, m in r.log), r.log
    r.free()

    g = rocketsim.Unit(FMI3["RocketGuidance"], "g", {"lineFeedback": 2})
    g.initialize(1.0)
    g.step(0.0, 0.01)
    before = g.get(*names)
    g.set("deviation_in", float("nan"))
    assert raw_do_step(g.fmu, 0.01, 0.01) == (2, False, False, False, 0.01)
    assert g.get(*names) == before
    g.set("deviation_in", 0.0)
    g.step(0.01, 0.01)
    g.close()


def test_event_mode_is_refused_at_instantiation():
    """FMI 3.0 2.3: eventModeUsed may be fmi3True only if hasEventMode; the
    units have none, so the instantiation fails with the reason logged:
    through ctypes (the status and the log) and through fmpy's FMU3Slave
    (its instantiate raises, the message reaches its logger)."""
    for unit in UNITS:
        r = Raw(unit, event_mode_used=True)
        assert r.c is None
        assert any("eventModeUsed = fmi3True, but this unit has no Event Mode" in m for m in r.errors()), r.log
        r = Raw(unit, early_return_allowed=True)
        assert r.c is not None
        r.free()
    u = rocketsim.Unit(FMI3["RocketGuidance"], "e")  # loaded and instantiated as the harness does
    log = []
    here = os.getcwd()
    slave = type(u.fmu)(guid=u.md.guid, unzipDirectory=u.dir, modelIdentifier="RocketGuidance", instanceName="e2")
    with pytest.raises(Exception, match="Failed to instantiate"):
        slave.instantiate(eventModeUsed=True, logMessage=lambda env, s, c, m: log.append(m.decode()))
    os.chdir(here)
    assert any("eventModeUsed = fmi3True, but this unit has no Event Mode" in m for m in log), log
    slave.freeLibrary()
    u.initialize(1.0)  # the first instance is unharmed
    u.step(0.0, 0.5)
    u.close()


# ------------------------------------------------------------------ misuse


class Raw:
    """fmi3 calls through ctypes with the statuses returned, not raised, and
    the log collected."""

    def __init__(self, unit="RocketGuidance", token=None, event_mode_used=False, early_return_allowed=False):
        self.md = read_model_description(str(FMI3[unit]))
        self.dir = extract(str(FMI3[unit]))
        self.dll = ctypes.CDLL(os.path.join(self.dir, "binaries", "x86_64-linux", unit + ".so"))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.log = []
        proto = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
        self.callback = proto(lambda env, status, cat, msg: self.log.append((status, cat.decode(), msg.decode())))
        f = self.dll.fmi3InstantiateCoSimulation
        f.restype = ctypes.c_void_p
        self.c = f(b"raw", (token or self.md.instantiationToken).encode(),
                   (os.path.join(self.dir, "resources") + os.sep).encode(), False, True, event_mode_used,
                   early_return_allowed, None,
                   ctypes.c_size_t(0), None, self.callback, None)
        self.c = ctypes.c_void_p(self.c) if self.c else None

    def __call__(self, name, *args):
        return getattr(self.dll, name)(self.c, *args)

    def set(self, name, value):
        vr = (ctypes.c_uint32 * 1)(self.vr[name])
        return self("fmi3SetFloat64", vr, ctypes.c_size_t(1), (ctypes.c_double * 1)(value), ctypes.c_size_t(1))

    def get(self, name, ty="Float64", n_values=1):
        vr = (ctypes.c_uint32 * 1)(self.vr[name])
        c = {"Float64": ctypes.c_double, "Int32": ctypes.c_int32, "Int64": ctypes.c_int64}[ty]
        out = (c * max(n_values, 1))()
        status = self(f"fmi3Get{ty}", vr, ctypes.c_size_t(1), out, ctypes.c_size_t(n_values))
        return status, out[0]

    def init(self, stop=2.0):
        assert self("fmi3EnterInitializationMode", False, ctypes.c_double(0), ctypes.c_double(0), True,
                    ctypes.c_double(stop)) == 0
        assert self("fmi3ExitInitializationMode") == 0

    def step(self, t, h):
        b = [ctypes.c_bool() for _ in range(3)]
        last = ctypes.c_double()
        return self("fmi3DoStep", ctypes.c_double(t), ctypes.c_double(h), True, *map(ctypes.byref, b),
                    ctypes.byref(last))

    def errors(self):
        return [m for s, c, m in self.log if s == 3]

    def free(self):
        self.dll.fmi3FreeInstance(self.c)


def clean_run(n=200):
    r = Raw()
    r.init()
    for k in range(n):
        assert r.step(k * 1e-3, 1e-3) == 0
    out = r.get("beta")[1], r.get("x")[1]
    r.free()
    return out


def test_misuse_is_refused_with_a_reason_and_leaves_the_instance_usable():
    """Each wrong call answers fmi3Error (3) with a message naming what is
    wrong, changes nothing, and the instance then flies to a clean run's
    bits."""
    r = Raw()
    assert r.c
    vr = lambda n: (ctypes.c_uint32 * 1)(r.vr[n])
    one = ctypes.c_size_t(1)
    calls = [
        ("a step before initialization", lambda: r.step(0.0, 1e-3), "not allowed in state instantiated"),
        ("a get before initialization", lambda: r.get("beta")[0], "not allowed in state instantiated"),
        ("setting an output", lambda: r.set("beta", 1.0), "is an output"),
        ("setting time", lambda: r("fmi3SetFloat64", (ctypes.c_uint32 * 1)(0), one, (ctypes.c_double * 1)(1.0),
                                   one), "independent variable"),
        ("an Int32 set on a Float64", lambda: r("fmi3SetInt32", vr("T0"), one, (ctypes.c_int32 * 1)(1), one),
         "a Float64, not a Int32"),
        ("an enumeration item that is none", lambda: r("fmi3SetInt64", vr("atmosphere"), one,
                                                      (ctypes.c_int64 * 1)(7), one), "not an item"),
        ("an enumeration beyond i32", lambda: r("fmi3SetInt64", vr("atmosphere"), one,
                                               (ctypes.c_int64 * 1)(1 << 40), one), "out of range"),
        ("a Boolean set on a Float64", lambda: r("fmi3SetBoolean", vr("T0"), one,
                                                 (ctypes.c_bool * 1)(True), one), "a Float64, not a Boolean"),
        ("a Boolean output set", lambda: r("fmi3SetBoolean", vr("saturated"), one,
                                           (ctypes.c_bool * 1)(True), one), "output and cannot be set"),
        ("nValues that is not nvr", lambda: r("fmi3SetFloat64", vr("T0"), one, (ctypes.c_double * 2)(1, 2),
                                              ctypes.c_size_t(2)), "nValues = 2"),
        ("an unknown value reference", lambda: r("fmi3SetFloat64", (ctypes.c_uint32 * 1)(9999), one,
                                                 (ctypes.c_double * 1)(1.0), one), "9999"),
        ("a NULL array", lambda: r("fmi3SetFloat64", None, one, None, one), "is NULL"),
        ("Model Exchange's fmi3SetTime", lambda: r("fmi3SetTime", ctypes.c_double(1.0)), "Model Exchange"),
        ("event mode", lambda: r("fmi3EnterEventMode"), "no event mode"),
        ("clocks", lambda: r("fmi3GetClock", vr("T0"), one, (ctypes.c_bool * 1)()), "no clocks"),
        ("directional derivatives", lambda: r("fmi3GetDirectionalDerivative", None, 0, None, 0, None, 0, None, 0),
         "providesDirectionalDerivatives"),
        ("reconfiguration from instantiated's exit", lambda: r("fmi3ExitConfigurationMode"),
         "not allowed in state instantiated"),
    ]
    for what, call, needle in calls:
        before = len(r.log)
        assert call() == 3, what
        new = [m for s, c, m in r.log[before:] if s == 3]
        assert new and needle in new[-1], (what, new)
    r.init()
    for what, call, needle in [
        ("a fixed parameter after initialization", lambda: r.set("T0", 1.0), "fixed parameter"),
        ("the wrong time", lambda: r.step(0.5, 1e-3), "expected currentCommunicationPoint = 0"),
        ("a negative step", lambda: r.step(0.0, -1e-3), "must be finite and > 0"),
        ("a step past the stop time", lambda: r.step(0.0, 5.0), "passes the stop time"),
        ("an order beyond maxOutputDerivativeOrder", lambda: r("fmi3GetOutputDerivatives", vr("beta"), one,
                                                              (ctypes.c_int32 * 1)(3), (ctypes.c_double * 1)(),
                                                              one), "orders 1 to 2"),
        ("reconfiguration", lambda: r("fmi3EnterConfigurationMode"), "no tunable structural parameter"),
    ]:
        before = len(r.log)
        assert call() == 3, what
        new = [m for s, c, m in r.log[before:] if s == 3]
        assert new and needle in new[-1], (what, new)
    for k in range(200):
        assert r.step(k * 1e-3, 1e-3) == 0
    assert (r.get("beta")[1], r.get("x")[1]) == clean_run()
    r.free()


def test_instantiation_is_refused_for_a_wrong_token_and_other_interfaces():
    r = Raw(token="{00000000-0000-0000-0000-000000000000}")
    assert r.c is None
    assert any("does not match this binary" in m for m in r.errors()), r.log
    d = extract(str(FMI3["RocketGuidance"]))
    dll = ctypes.CDLL(os.path.join(d, "binaries", "x86_64-linux", "RocketGuidance.so"))
    log = []
    proto = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
    cb = proto(lambda env, s, c, m: log.append(m.decode()))
    dll.fmi3InstantiateModelExchange.restype = ctypes.c_void_p
    token = read_model_description(str(FMI3["RocketGuidance"])).instantiationToken.encode()
    assert not dll.fmi3InstantiateModelExchange(b"me", token, None, False, False, None, cb)
    assert any("Co-Simulation only" in m for m in log), log


def test_a_failed_initialization_goes_to_error_and_reset_recovers():
    r = Raw()
    s = ctypes.c_char_p(b"no-such-table.csv")
    vr = (ctypes.c_uint32 * 1)(r.vr["aeroTable"])
    assert r("fmi3SetString", vr, ctypes.c_size_t(1), (ctypes.c_char_p * 1)(s.value), ctypes.c_size_t(1)) == 0
    assert r("fmi3EnterInitializationMode", False, ctypes.c_double(0), ctypes.c_double(0), True,
             ctypes.c_double(2.0)) == 0
    assert r("fmi3ExitInitializationMode") == 3
    assert any("no-such-table.csv" in m for m in r.errors())
    assert r.step(0.0, 1e-3) == 3  # in the error state
    assert r("fmi3Reset") == 0
    r.init()
    for k in range(200):
        assert r.step(k * 1e-3, 1e-3) == 0
    assert (r.get("beta")[1], r.get("x")[1]) == clean_run()
    r.free()


def test_random_bytes_as_a_serialized_state_are_refused_without_a_crash():
    """10000 mutations of a valid serialized state (bit flips, truncations,
    extensions, random bytes), in a child process so that a crash would show
    as its exit status: each refused or accepted, the instance then flies on
    to the clean bits."""
    code = r"""
import ctypes, random, sys
sys.path.insert(0, sys.argv[1])
from test_fmi3 import Raw, clean_run
r = Raw(); r.init()
for k in range(100):
    r.step(k * 1e-3, 1e-3)
s = ctypes.c_void_p()
assert r("fmi3GetFMUState", ctypes.byref(s)) == 0
n = ctypes.c_size_t()
r("fmi3SerializedFMUStateSize", s, ctypes.byref(n))
good = (ctypes.c_uint8 * n.value)()
r("fmi3SerializeFMUState", s, good, n)
good = bytes(good)
rng = random.Random(7)
refused = accepted = 0
for i in range(10000):
    b = bytearray(good)
    kind = i % 4
    if kind == 0:
        for _ in range(rng.randint(1, 4)):
            p = rng.randrange(len(b)); b[p] ^= 1 << rng.randrange(8)
    elif kind == 1:
        b = b[:rng.randrange(len(b))]
    elif kind == 2:
        b += bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    else:
        b = bytearray(rng.randrange(256) for _ in range(rng.randint(0, 2 * len(good))))
    out = ctypes.c_void_p()
    st = r("fmi3DeserializeFMUState", (ctypes.c_uint8 * len(b)).from_buffer_copy(bytes(b)) if b else None,
           ctypes.c_size_t(len(b)), ctypes.byref(out))
    if st == 0:
        accepted += 1
        r("fmi3FreeFMUState", ctypes.byref(out))
    else:
        refused += 1
assert r("fmi3SetFMUState", s) == 0
for k in range(100, 200):
    assert r.step(k * 1e-3, 1e-3) == 0
assert (r.get("beta")[1], r.get("x")[1]) == clean_run()
print(refused, accepted)
"""
    p = subprocess.run([sys.executable, "-c", code, os.path.dirname(__file__)], capture_output=True, text=True,
                       cwd=os.path.dirname(__file__))
    assert p.returncode == 0, p.stderr[-3000:]
    refused, accepted = map(int, p.stdout.split())
    assert refused == 10000 and accepted == 0


def test_instances_in_threads_match_serial_runs():
    """Eight instances in eight threads at once (ctypes releases the GIL in
    each call), each its own thrust: the same bits as one at a time. (fmpy's
    loading of the library is not thread-safe; rocketsim.Unit serializes it,
    and the units' own calls run concurrently.)"""
    thrusts = [23000.0 + 5000.0 * k for k in range(8)]

    def run(thrust, out, i):
        u = rocketsim.Unit(FMI3["RocketGuidance"], f"t{i}", {"T0": thrust})
        u.initialize(3.0)
        out[i] = fly(u, 0.0, 2.0)
        u.close()

    serial = [None] * 8
    for i, t in enumerate(thrusts):
        run(t, serial, i)
    threaded = [None] * 8
    threads = [threading.Thread(target=run, args=(t, threaded, i)) for i, t in enumerate(thrusts)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert threaded == serial
    assert len({tuple(s) for s in serial}) == 8


# ------------------------------------------------------------------ the aerodynamic table as arrays

AERO_COLUMNS = ["mach", "CD0", "kD", "CDfd", "CLa", "CLb", "Cma", "Cmb", "Cmq"]


def read_aero(path):
    lines = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    assert lines[0].split(",") == AERO_COLUMNS
    rows = [[float(c) for c in l.split(",")] for l in lines[1:]]
    return np.array(rows)


def write_aero(path, rows):
    with open(path, "w") as f:
        f.write(",".join(AERO_COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")


def flight(unit="RocketGuidance", rows=None, table_file=None, configure=False, t1=8.0, h=1e-2):
    """The unit over [0, t1] at H = h with the aerodynamic table from the
    arrays (rows), from a file, or the bundled one; returns the outputs at
    every point."""
    r = Raw(unit)
    if configure:
        assert r("fmi3EnterConfigurationMode") == 0
        n = (ctypes.c_uint64 * 1)(len(rows))
        assert r("fmi3SetUInt64", (ctypes.c_uint32 * 1)(r.vr["aero.n"]), ctypes.c_size_t(1), n,
                 ctypes.c_size_t(1)) == 0, r.errors()
        assert r("fmi3ExitConfigurationMode") == 0
    if rows is not None:
        vrs = (ctypes.c_uint32 * 9)(*[r.vr[f"aero.{c}"] for c in AERO_COLUMNS])
        flat = np.ascontiguousarray(np.asarray(rows, dtype=float).T).ravel()
        assert r("fmi3SetFloat64", vrs, ctypes.c_size_t(9), (ctypes.c_double * len(flat))(*flat),
                 ctypes.c_size_t(len(flat))) == 0, r.errors()
    if table_file is not None:
        vr = (ctypes.c_uint32 * 1)(r.vr["aeroTable"])
        assert r("fmi3SetString", vr, ctypes.c_size_t(1), (ctypes.c_char_p * 1)(str(table_file).encode()),
                 ctypes.c_size_t(1)) == 0
    r.init(stop=t1)
    names = ["alpha", "beta", "V", "x"] if unit == "RocketGuidance" else ["alpha", "V", "x", "deviation"]
    out = []
    for k in range(int(round(t1 / h))):
        assert r.step(k * h, h) == 0, r.errors()
        out.append([r.get(n)[1] for n in names])
    r.free()
    return np.array(out)


@pytest.mark.parametrize("unit", ["RocketGuidance", "RocketPlant"])
def test_the_table_as_arrays_equals_the_same_table_from_a_file(unit, tmp_path):
    """A changed table (canard lift and moment slopes +20 %, drag -10 %),
    given once as a file through aeroTable and once as the nine aero.*
    arrays: the same bits, and not the bundled table's."""
    rows = read_aero(rocketsim.ROOT / "data" / "aero.csv")
    rows[:, AERO_COLUMNS.index("CLb")] *= 1.2
    rows[:, AERO_COLUMNS.index("Cmb")] *= 1.2
    rows[:, AERO_COLUMNS.index("CD0")] *= 0.9
    path = tmp_path / "aero.csv"
    write_aero(path, rows)
    from_file = flight(unit, table_file=path)
    from_arrays = flight(unit, rows=rows)
    assert np.array_equal(from_file, from_arrays)
    assert not np.array_equal(from_file, flight(unit))


def test_a_table_of_another_length_through_configuration_mode(tmp_path):
    """aero.n = 11 (every third Mach row) in configuration mode, then the
    arrays: the same bits as that table from a file."""
    rows = read_aero(rocketsim.ROOT / "data" / "aero.csv")[::3]
    assert len(rows) != len(read_aero(rocketsim.ROOT / "data" / "aero.csv"))
    path = tmp_path / "coarse.csv"
    write_aero(path, rows)
    assert np.array_equal(flight(rows=rows, configure=True), flight(table_file=path))


def test_wrong_arrays_get_errors_naming_the_variable():
    r = Raw()
    n = len(read_aero(rocketsim.ROOT / "data" / "aero.csv"))
    mach = (ctypes.c_uint32 * 1)(r.vr["aero.mach"])
    one = ctypes.c_size_t(1)
    dim = (ctypes.c_uint32 * 1)(r.vr["aero.n"])
    for what, call, needle in [
        ("too few values", lambda: r("fmi3SetFloat64", mach, one, (ctypes.c_double * 3)(0, 1, 2), ctypes.c_size_t(3)),
         f"aero.mach has {n} values (aero.n = {n})"),
        ("too many values", lambda: r("fmi3SetFloat64", mach, one, (ctypes.c_double * (n + 1))(),
                                      ctypes.c_size_t(n + 1)), "aero.mach"),
        ("aero.n outside configuration mode", lambda: r("fmi3SetUInt64", dim, one, (ctypes.c_uint64 * 1)(10), one),
         "only in configuration mode"),
        ("aero.n as an Int32", lambda: r("fmi3SetInt32", dim, one, (ctypes.c_int32 * 1)(10), one),
         "a UInt64, not a Int32"),
        ("an array as an Int64", lambda: r("fmi3SetInt64", mach, one, (ctypes.c_int64 * 1)(), one), "a Float64"),
    ]:
        before = len(r.log)
        assert call() == 3, what
        new = [m for s, c, m in r.log[before:] if s == 3]
        assert new and needle in new[-1], (what, new)
    assert r("fmi3EnterConfigurationMode") == 0
    before = len(r.log)
    assert r("fmi3SetUInt64", dim, one, (ctypes.c_uint64 * 1)(2), one) == 3
    assert "aero.n = 2 is outside [4, 100000]" in r.errors()[-1]
    assert r("fmi3SetUInt64", dim, one, (ctypes.c_uint64 * 1)(5), one) == 0
    assert r("fmi3ExitConfigurationMode") == 0
    out = (ctypes.c_uint64 * 1)()
    assert r("fmi3EnterInitializationMode", False, ctypes.c_double(0), ctypes.c_double(0), False,
             ctypes.c_double(0)) == 0
    assert r("fmi3GetUInt64", dim, one, out, one) == 0 and out[0] == 5
    # Resized and not set: initialization names the first unset array.
    assert r("fmi3ExitInitializationMode") == 3
    assert "aero.mach[0] is not set" in r.errors()[-1], r.errors()
    r.free()
    # A table the file rules refuse (Mach not increasing), as arrays.
    rows = read_aero(rocketsim.ROOT / "data" / "aero.csv")
    rows[[3, 4], 0] = rows[[4, 3], 0]
    r = Raw()
    flat = np.ascontiguousarray(rows.T).ravel()
    vrs = (ctypes.c_uint32 * 9)(*[r.vr[f"aero.{c}"] for c in AERO_COLUMNS])
    assert r("fmi3SetFloat64", vrs, ctypes.c_size_t(9), (ctypes.c_double * len(flat))(*flat),
             ctypes.c_size_t(len(flat))) == 0
    assert r("fmi3EnterInitializationMode", False, ctypes.c_double(0), ctypes.c_double(0), False,
             ctypes.c_double(0)) == 0
    assert r("fmi3ExitInitializationMode") == 3
    assert "the aero.* arrays" in r.errors()[-1] and "mach" in r.errors()[-1], r.errors()
    r.free()


def test_the_arrays_read_back_and_start_as_the_bundled_table():
    r = Raw()
    r.init()
    rows = read_aero(rocketsim.ROOT / "data" / "aero.csv")
    for i, c in enumerate(AERO_COLUMNS):
        st, _ = r.get(f"aero.{c}", n_values=1)
        assert st == 3  # an array takes aero.n values
        vr = (ctypes.c_uint32 * 1)(r.vr[f"aero.{c}"])
        out = (ctypes.c_double * len(rows))()
        assert r("fmi3GetFloat64", vr, ctypes.c_size_t(1), out, ctypes.c_size_t(len(rows))) == 0
        assert list(out) == list(rows[:, i]), c
    md = read_model_description(str(FMI3["RocketGuidance"]))
    starts = {v.name: v.start for v in md.modelVariables}
    assert [float(x) for x in starts["aero.CLb"].split()] == list(rows[:, AERO_COLUMNS.index("CLb")])
    r.free()


# ------------------------------------------------------------------ intermediate update (RocketPlant)


def plant_run(intermediate_update=None, H=1e-2, T=2.0, beta=0.02, holder=None):
    p = rocketsim.Unit(FMI3["RocketPlant"], "p", {"T0": 50000.0}, intermediate_update=intermediate_update)
    if holder is not None:
        holder.append(p)
    p.initialize(T)
    p.set("beta", beta)
    out = []
    for k in range(int(round(T / H))):
        p.step(k * H, H)
        out.append(p.get("x", "V", "alpha", "deviation"))
    return p, np.array(out)


def test_intermediate_updates_that_change_nothing_are_the_held_step():
    """fmpy's FMU3Slave with an intermediate-update callback: RocketPlant
    calls it at each inner substep end (9 per 10-ms step at dt = 1 ms) with
    the time of that point, readable as `time`; a callback that sets nothing
    leaves the bits of the run without one."""
    seen, holder = [], []

    def cb(env, tau, set_requested, get_allowed, step_finished, can_return_early, early_req, early_time):
        seen.append((tau, set_requested, get_allowed, step_finished, can_return_early, holder[0].get("time")[0]))

    p, with_cb = plant_run(cb, holder=holder)
    q, without = plant_run()
    q.close()
    assert np.array_equal(with_cb, without)
    assert len(seen) == 200 * 9
    assert all(s[1] and s[2] and s[3] and not s[4] for s in seen)
    assert all(s[0] == s[5] for s in seen)
    taus = np.array([s[0] for s in seen])
    assert np.all(np.diff(taus) > 0) and np.allclose(taus[:9], np.arange(1, 10) * 1e-3, rtol=0, atol=1e-15)
    p.close()


def test_inside_the_callback_only_the_plants_beta_can_be_set():
    """In intermediateUpdateMode: beta is set (and used for the next
    substeps), a parameter is not, and no step, reset or free is allowed;
    the step then finishes normally. (Raw calls: fmpy raises on an error
    status, which a callback cannot pass on.)"""
    results, holder = {}, []

    def cb(env, tau, *rest):
        if results:
            return
        p = holder[0]
        dll, c = p.fmu.dll, ctypes.c_void_p(p.fmu.component)
        one = ctypes.c_size_t(1)
        set64 = lambda name, x: dll.fmi3SetFloat64(c, (ctypes.c_uint32 * 1)(p.vr[name]), one,
                                                    (ctypes.c_double * 1)(x), one)
        results["beta"] = set64("beta", 0.05)
        results["T0"] = set64("T0", 1.0)
        b = [ctypes.c_bool() for _ in range(3)]
        last = ctypes.c_double()
        results["doStep"] = dll.fmi3DoStep(c, ctypes.c_double(tau), ctypes.c_double(1e-3), True,
                                           *map(ctypes.byref, b), ctypes.byref(last))
        results["reset"] = dll.fmi3Reset(c)
        dll.fmi3FreeInstance(c)
        results["alive"] = p.get("time")[0] == tau

    p = rocketsim.Unit(FMI3["RocketPlant"], "p", {"T0": 50000.0}, intermediate_update=cb)
    holder.append(p)
    p.initialize(1.0)
    p.set("beta", 0.02)
    p.step(0.0, 1e-2)
    assert results == {"beta": 0, "T0": 3, "doStep": 3, "reset": 3, "alive": True}, results
    assert p.get("beta")[0] == 0.05
    p.close()


def test_the_closed_loop_takes_beta_at_the_plants_substeps():
    """The FMI 3.0 form of the closed-loop remedies, measured at H = 10 ms,
    23 kN, 25 s: the master reads beta and its first two derivatives from
    RocketGuidance (fmi3GetOutputDerivatives) at each communication point
    and, in RocketPlant's intermediate-update callback, sets beta to their
    polynomial at the middle of each coming 1-ms substep. The rocket stays
    within 1.7 mm of its line (measured 1.71e-3 m), as with FMI 2.0's input
    derivatives (1.7e-3 m), against 0.33 m with beta held over the step;
    beta_hold, which needs neither, stays the best (2.0e-5 m)."""
    H, T, dt = 1e-2, 25.0, 1e-3

    def loop(update):
        g = rocketsim.Unit(FMI3["RocketGuidance"], "g", {"T0": 23000.0})
        poly = {}

        def cb(env, tau, *rest):
            s = tau - poly["t"] + 0.5 * dt
            p.set("beta", poly["b"] + s * (poly["b1"] + 0.5 * s * poly["b2"]))

        p = rocketsim.Unit(FMI3["RocketPlant"], "p", {"T0": 23000.0}, intermediate_update=cb if update else None)
        g.initialize(T)
        p.initialize(T)
        vr = g.vr["beta"]
        worst = 0.0
        for k in range(int(round(T / H))):
            t = k * H
            b = g.get("beta")[0]
            b1, b2 = g.fmu.getOutputDerivatives([vr, vr], [1, 2])
            poly.update(t=t, b=b, b1=b1, b2=b2)
            s = 0.5 * dt if update else 0.0
            p.set("beta", b + s * (b1 + 0.5 * s * b2))
            g.step(t, H)
            p.step(t, H)
            worst = max(worst, abs(p.get("deviation")[0]))
        g.close()
        p.close()
        return worst

    updated, held = loop(True), loop(False)
    derivatives2 = np.max(np.abs(rocketsim.closed_loop_fmpy(step=H, derivatives=True)["deviation"]))
    hold = np.max(np.abs(rocketsim.closed_loop_fmpy(step=H, hold=True, version=3)["deviation"]))
    print(f"\nH = 10 ms: intermediate update {updated:.3e} m, FMI 2.0 input derivatives {derivatives2:.3e} m, "
          f"held {held:.3e} m, beta_hold {hold:.3e} m")
    assert updated < 2e-3 and updated < 1.1 * derivatives2
    assert held > 100 * updated
    assert hold < updated
