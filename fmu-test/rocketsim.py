"""Co-simulation helpers for RocketGuidance and RocketPlant: a Python master
loop on fmpy, an SSP package, libcosimpy, and the FMI cross-check package.

The closed loop: RocketGuidance.beta -> RocketPlant.beta and, with
stateSource = measured, RocketPlant.x/V -> RocketGuidance.x_in/V_in.
Every master here is a fixed-step Jacobi scheme: at each communication point
the outputs are read, the connections applied, then both units step over H
with their inputs held (RocketPlant holds beta constant over the step).
"""
import os
import shutil
import tempfile
import threading
import zipfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

ROOT = Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "target" / "fmu"
GUIDANCE = FMU_DIR / "RocketGuidance.fmu"
PLANT = FMU_DIR / "RocketPlant.fmu"
# The same units as FMI 3.0 Co-Simulation FMUs (the same binaries).
GUIDANCE3 = FMU_DIR / "fmi3" / "RocketGuidance.fmu"
PLANT3 = FMU_DIR / "fmi3" / "RocketPlant.fmu"


# fmpy's FMU2Slave and FMU3Slave change the process's working directory while
# they load the shared library (to the library's folder, and back), and do not
# change it back if the load fails. The working directory is the process's, not
# a thread's: two threads loading at once can leave it in one unit's extracted
# folder, which close() then deletes, and every later os.getcwd() fails. Units
# are therefore loaded one at a time, and the working directory is put back
# whatever the load did; instantiation and stepping are not locked.
_LOAD = threading.Lock()


class Unit:
    """One instance of an FMU through fmpy's FMU2Slave or FMU3Slave (by the
    FMU's fmiVersion); the same calls for both."""

    def __init__(self, path, name, start_values=None, intermediate_update=None):
        """intermediate_update: for FMI 3.0, a Python function called as the
        standard's intermediate-update callback (with the same arguments)."""
        self.md = read_model_description(str(path))
        self.version = int(self.md.fmiVersion[0])
        self.dir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        slave = FMU2Slave if self.version == 2 else FMU3Slave
        with _LOAD:
            here = os.getcwd()
            try:
                self.fmu = slave(guid=self.md.guid, unzipDirectory=self.dir,
                                 modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
            except Exception:
                shutil.rmtree(self.dir, ignore_errors=True)  # no close() will follow
                raise
            finally:
                os.chdir(here)  # fmpy leaves it in binaries/ when the load fails
        if intermediate_update is None:
            self.fmu.instantiate()
        else:
            self.fmu.instantiate(intermediateUpdate=intermediate_update)
        for k, v in (start_values or {}).items():
            self.set(k, v)

    def set(self, name, value):
        t, vr = self.types[name], [self.vr[name]]
        if t in ("Real", "Float64"):
            (self.fmu.setReal if self.version == 2 else self.fmu.setFloat64)(vr, [float(value)])
        elif t == "Integer":
            self.fmu.setInteger(vr, [int(value)])
        elif t == "Int32":
            self.fmu.setInt32(vr, [int(value)])
        elif t == "Enumeration":
            (self.fmu.setInteger if self.version == 2 else self.fmu.setInt64)(vr, [int(value)])
        elif t == "String":
            self.fmu.setString(vr, [str(value)])

    def get(self, *names):
        vrs = [self.vr[n] for n in names]
        return self.fmu.getReal(vrs) if self.version == 2 else self.fmu.getFloat64(vrs)

    def initialize(self, stop_time):
        if self.version == 2:
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop_time)
        self.fmu.exitInitializationMode()

    def step(self, t, h):
        """One doStep; for FMI 3.0, also checks its out-arguments: no event,
        no termination request, no early return, lastSuccessfulTime = t + h."""
        if self.version == 2:
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            return
        event, terminate, early, last = self.fmu.doStep(currentCommunicationPoint=t,
                                                        communicationStepSize=h)
        assert not (event or terminate or early), (event, terminate, early)
        assert last == t + h, (last, t + h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def closed_loop_fmpy(thrust=23000.0, step=1e-3, measured=False, thrust_factor=1.0, stop_time=25.0,
                     zero_first_input=False, path_table="", hold=False, feedback=False, plant_start=None,
                     derivatives=False, guidance_start=None, version=2, plant_inputs=None,
                     guidance_inputs=None):
    """The closed loop on a Python master; returns a dict of arrays over time.
    With zero_first_input, the plant's beta is 0 during the first step, as on
    fmpy's SSP master (whose connectors start at 0 and are applied after each step).
    With hold, the plant is given RocketGuidance's beta_hold (the mean of the
    command over the coming step) instead of beta. With feedback, the guidance
    closes its loop on the plant's deviation, gamma and x (lineFeedback = on).
    plant_start: more start values of the plant (its model errors). With
    derivatives, the master also passes beta's first and second derivatives
    (fmi2GetRealOutputDerivatives -> fmi2SetRealInputDerivatives): the plant
    follows their polynomial over the step. version: 2, or 3 for the FMI 3.0
    units (no input derivatives in 3.0). plant_inputs, guidance_inputs:
    functions of the communication point t giving more inputs to set there
    (a dict of name to value: a gust into w_x, w_z, say), held over the step.
    The result also has the plant's beta_actual (the deflection flown)."""
    shared = {"T0": thrust, "pathTable": path_table}
    assert not (derivatives and version == 3), "FMI 3.0 has no input derivatives"
    guidance, plant = (GUIDANCE, PLANT) if version == 2 else (GUIDANCE3, PLANT3)
    g = Unit(guidance, "guidance", {**shared, "stateSource": 2 if measured else 1,
                                    "lineFeedback": 2 if feedback else 1, **(guidance_start or {})})
    p = Unit(plant, "plant", {**shared, "thrustFactor": thrust_factor, **(plant_start or {})})
    g.initialize(stop_time)
    p.initialize(stop_time)
    n = int(round(stop_time / step))
    out = {k: np.empty(n + 1) for k in ("time", "deviation", "beta", "alpha", "V", "x", "beta_actual")}

    def record(i, t):
        dev, x, v, a, flown = p.get("deviation", "x", "V", "alpha", "beta_actual")
        out["time"][i], out["deviation"][i], out["x"][i], out["V"][i], out["alpha"][i] = t, dev, x, v, a
        out["beta"][i], out["beta_actual"][i] = g.get("beta")[0], flown

    record(0, 0.0)
    for k in range(n):
        t = k * step
        # Connections at the communication point, then both step (Jacobi).
        command = g.get("beta_hold" if hold else "beta")[0]
        p.set("beta", 0.0 if (zero_first_input and k == 0) else command)
        if derivatives:
            rates = g.fmu.getRealOutputDerivatives([g.vr["beta"]] * 2, [1, 2])
            p.fmu.setRealInputDerivatives([p.vr["beta"]] * 2, [1, 2], rates)
        for unit, inputs in ((p, plant_inputs), (g, guidance_inputs)):
            for name, value in (inputs(t) if inputs else {}).items():
                unit.set(name, value)
        if measured or feedback:
            x, v, dev, gamma = p.get("x", "V", "deviation", "gamma")
            g.set("x_in", x)
            g.set("V_in", v)
            g.set("deviation_in", dev)
            g.set("gamma_in", gamma)
        g.step(t, step)
        p.step(t, step)
        record(k + 1, (k + 1) * step)
    g.close()
    p.close()
    return out


SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="RocketLoop">
  <ssd:System name="RocketLoop" description="RocketGuidance commands RocketPlant; {mode}">
    <ssd:Elements>
      <ssd:Component name="guidance" source="resources/RocketGuidance.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="{command}" kind="output"><ssc:Real/></ssd:Connector>
{measured_connectors}        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="guidance">
          <ssv:Parameters>
            <ssv:Parameter name="T0"><ssv:Real value="{thrust}"/></ssv:Parameter>
            <ssv:Parameter name="stateSource"><ssv:Integer value="{state_source}"/></ssv:Parameter>
          </ssv:Parameters>
        </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="plant" source="resources/RocketPlant.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="beta" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="V" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="deviation" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="plant">
          <ssv:Parameters>
            <ssv:Parameter name="T0"><ssv:Real value="{thrust}"/></ssv:Parameter>
            <ssv:Parameter name="thrustFactor"><ssv:Real value="{thrust_factor}"/></ssv:Parameter>
            <ssv:Parameter name="beta"><ssv:Real value="{beta0!r}"/></ssv:Parameter>
          </ssv:Parameters>
        </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="guidance" startConnector="{command}" endElement="plant" endConnector="beta"/>
{measured_connections}    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"""

MEASURED_CONNECTORS = """          <ssd:Connector name="x_in" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="V_in" kind="input"><ssc:Real/></ssd:Connector>
"""

MEASURED = """      <ssd:Connection startElement="plant" startConnector="x" endElement="guidance" endConnector="x_in"/>
      <ssd:Connection startElement="plant" startConnector="V" endElement="guidance" endConnector="V_in"/>
"""


def initial_beta(thrust):
    """beta0 of RocketGuidance for this thrust (its output after initialization)."""
    g = Unit(GUIDANCE, "beta0", {"T0": thrust})
    g.initialize(1.0)
    b = g.get("beta")[0]
    g.close()
    return b


def write_ssp(path, thrust=23000.0, measured=False, thrust_factor=1.0, hold=False):
    """The closed loop as an SSP package (SystemStructure.ssd at its root, the
    two FMUs under resources/). fmpy's SSP master steps all units and then
    applies the connections, so at the first step the plant would see its
    input's start value: the package sets that start value to the guidance's
    beta0, which makes the first step the same as on the other masters."""
    ssd = SSD.format(thrust=thrust, beta0=initial_beta(thrust), state_source=2 if measured else 1, thrust_factor=thrust_factor,
                     command="beta_hold" if hold else "beta",
                     measured_connections=MEASURED if measured else "",
                     measured_connectors=MEASURED_CONNECTORS if measured else "",
                     mode="measured state" if measured else "guidance on its own state")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.write(GUIDANCE, "resources/RocketGuidance.fmu")
        z.write(PLANT, "resources/RocketPlant.fmu")
    return path


def closed_loop_ssp(thrust=23000.0, step=1e-3, measured=False, thrust_factor=1.0, stop_time=25.0):
    """The SSP package through fmpy.ssp. fmpy applies the parameter set given
    to simulate_ssp (not the SSD's ParameterBindings, which other tools read),
    so the same values are passed both ways. Its rows are labelled with the
    start of each step but hold the values at its end."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet
    params = [Parameter(name="guidance.T0", value=thrust), Parameter(name="plant.T0", value=thrust),
              Parameter(name="plant.thrustFactor", value=thrust_factor),
              Parameter(name="guidance.stateSource", value=2 if measured else 1)]
    with tempfile.TemporaryDirectory() as d:
        ssp = write_ssp(Path(d) / "RocketLoop.ssp", thrust, measured, thrust_factor)
        return simulate_ssp(str(ssp), stop_time=stop_time, step_size=step,
                            parameter_set=ParameterSet(parameters=params))


def closed_loop_ssp_cosim(thrust=23000.0, step=1e-3, measured=False, thrust_factor=1.0, stop_time=25.0, hold=False):
    """The same SSP package through libcosimpy (CosimExecution.from_ssp_file,
    which reads the SSD's ParameterBindings, but not those of Enumeration
    variables, which it ignores: stateSource stays internal there)."""
    if measured:
        raise ValueError("libcosim ignores Enumeration variables: it cannot set stateSource = measured")
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    with tempfile.TemporaryDirectory() as d:
        ssp = write_ssp(Path(d) / "RocketLoop.ssp", thrust, measured, thrust_factor, hold)
        ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9)))
        obs = CosimObserver.create_last_value()
        ex.add_observer(obs)
        pi = ex.slave_index_from_instance_name("plant")
        pvr = {v.name: v.valueReference for v in read_model_description(str(PLANT)).modelVariables}
        n = int(round(stop_time / step))
        dev = np.empty(n + 1)
        for k in range(n + 1):
            if k > 0:
                ex.step()
            dev[k] = obs.last_real_values(pi, [pvr["deviation"]])[0]
        return {"time": np.arange(n + 1) * step, "deviation": dev}


def closed_loop_cosim(thrust=23000.0, step=1e-3, measured=False, thrust_factor=1.0, stop_time=25.0, hold=False,
                      feedback=False, plant_start=None):
    """The closed loop on libcosimpy (the Open Simulation Platform's libcosim);
    hold, feedback and plant_start as in closed_loop_fmpy."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    ns = int(round(step * 1e9))
    ex = CosimExecution.from_step_size(step_size=ns)
    gi = ex.add_local_slave(CosimLocalSlave(fmu_path=str(GUIDANCE), instance_name="guidance"))
    pi = ex.add_local_slave(CosimLocalSlave(fmu_path=str(PLANT), instance_name="plant"))
    gvr = {v.name: v.valueReference for v in read_model_description(str(GUIDANCE)).modelVariables}
    pvr = {v.name: v.valueReference for v in read_model_description(str(PLANT)).modelVariables}
    ex.real_initial_value(gi, gvr["T0"], thrust)
    ex.real_initial_value(pi, pvr["T0"], thrust)
    ex.real_initial_value(pi, pvr["thrustFactor"], thrust_factor)
    if measured or feedback:
        # libcosim (0.0.6, and ecos) ignores Enumeration variables: it cannot
        # set stateSource or lineFeedback (see test_system.py).
        assert ex.integer_initial_value(gi, gvr["stateSource"], 2 if measured else 1)
        assert ex.integer_initial_value(gi, gvr["lineFeedback"], 2 if feedback else 1)
    for name, value in (plant_start or {}).items():
        assert ex.real_initial_value(pi, pvr[name], value)
    assert ex.connect_real_variables(gi, gvr["beta_hold" if hold else "beta"], pi, pvr["beta"]) == 0
    if measured or feedback:
        assert ex.connect_real_variables(pi, pvr["x"], gi, gvr["x_in"]) == 0
        assert ex.connect_real_variables(pi, pvr["V"], gi, gvr["V_in"]) == 0
    if feedback:
        assert ex.connect_real_variables(pi, pvr["deviation"], gi, gvr["deviation_in"]) == 0
        assert ex.connect_real_variables(pi, pvr["gamma"], gi, gvr["gamma_in"]) == 0
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = int(round(stop_time / step))
    out = {k: np.empty(n + 1) for k in ("time", "deviation", "beta")}
    for k in range(n + 1):
        if k > 0:
            ex.step()
        out["time"][k] = k * step
        out["deviation"][k] = obs.last_real_values(pi, [pvr["deviation"]])[0]
        out["beta"][k] = obs.last_real_values(gi, [gvr["beta"]])[0]
    return out


def run_cases_cosim(thrust, stop_time=25.0, step=1e-3, names=("alpha", "beta", "V")):
    """RocketGuidance alone on libcosimpy: the outputs over time."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    ex = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    gi = ex.add_local_slave(CosimLocalSlave(fmu_path=str(GUIDANCE), instance_name="guidance"))
    vr = {v.name: v.valueReference for v in read_model_description(str(GUIDANCE)).modelVariables}
    ex.real_initial_value(gi, vr["T0"], thrust)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = int(round(stop_time / step))
    out = {k: np.empty(n + 1) for k in ("time",) + tuple(names)}
    for k in range(n + 1):
        if k > 0:
            ex.step()
        out["time"][k] = k * step
        vals = obs.last_real_values(gi, [vr[m] for m in names])
        for m, v in zip(names, vals):
            out[m][k] = v
    return out
