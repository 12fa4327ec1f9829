"""One FMU instance of the wheel through fmpy, FMI 2.0 or 3.0: the calls an
FMI master makes, written here and not in the package under test."""
import shutil

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

import rocket_guidance as rg

ITEMS = {"stateSource": {"internal": 1, "measured": 2}, "lineFeedback": {"off": 1, "on": 2}}


class Unit:
    """One FMU instance through fmpy, FMI 2.0 or 3.0."""

    def __init__(self, name, version, start, path=None):
        path = path or rg.fmu_path(name, fmi_version=version)
        md = read_model_description(path)
        self.v2 = version == "2.0"
        self.dir = extract(path)
        self.vars = {v.name: v for v in md.modelVariables}
        slave = FMU2Slave if self.v2 else FMU3Slave
        self.fmu = slave(guid=md.guid, unzipDirectory=self.dir, modelIdentifier=name, instanceName=name)
        self.fmu.instantiate()
        for k, v in start.items():
            self.set(k, v)
        if self.v2:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        v = self.vars[name]
        vr = [v.valueReference]
        if v.type == "Enumeration":
            x = ITEMS[name][value] if isinstance(value, str) else int(value)
            (self.fmu.setInteger if self.v2 else self.fmu.setInt64)(vr, [x])
        elif v.type == "String":
            self.fmu.setString(vr, [str(value)])
        else:
            (self.fmu.setReal if self.v2 else self.fmu.setFloat64)(vr, [float(value)])

    def get(self, name):
        vr = [self.vars[name].valueReference]
        if self.vars[name].type == "Boolean":
            return bool(self.fmu.getBoolean(vr)[0])
        return (self.fmu.getReal if self.v2 else self.fmu.getFloat64)(vr)[0]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


