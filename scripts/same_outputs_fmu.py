"""Runs the FMUs of one build through fmpy and writes every output, exactly
(repr of each double), for scripts/same-outputs.sh.

usage: same_outputs_fmu.py FMU_DIR OUT_DIR

* RocketGuidance alone, H = 1 ms, 25 s, for T0 = 23, 50, 100 kN and for the
  isa76 atmosphere at T0 = 40 kN (outputs at every communication point);
* RocketGuidance coupled to RocketPlant (beta -> beta, fixed-step Jacobi at
  H = 1 ms), stateSource internal and measured (x, V fed back), with
  thrustFactor 1.05 on the plant.
"""
import shutil
import sys
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

H = 1e-3
N = 25000


class Unit:
    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.outputs = [v.name for v in self.md.modelVariables
                        if v.causality == "output" and v.type == "Real"]
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()

    def set(self, name, value):
        if self.types[name] == "Real":
            self.fmu.setReal([self.vr[name]], [float(value)])
        else:
            self.fmu.setInteger([self.vr[name]], [int(value)])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def init(self):
        self.fmu.setupExperiment(startTime=0.0, stopTime=N * H)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def write(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(repr(float(v)) for v in r) + "\n")


def alone(fmus, out, name, start):
    g = Unit(fmus / "RocketGuidance.fmu", "g")
    for k, v in start.items():
        g.set(k, v)
    g.init()
    rows = [[0.0] + g.get(g.outputs)]
    for i in range(N):
        g.fmu.doStep(currentCommunicationPoint=i * H, communicationStepSize=H)
        rows.append([(i + 1) * H] + g.get(g.outputs))
    write(out / name, ["t"] + g.outputs, rows)
    g.close()


def loop(fmus, out, name, measured):
    g = Unit(fmus / "RocketGuidance.fmu", "g")
    p = Unit(fmus / "RocketPlant.fmu", "p")
    p.set("thrustFactor", 1.05)
    if measured:
        g.set("stateSource", 2)
    g.init()
    p.init()
    rows = []
    for i in range(N + 1):
        go, po = g.get(g.outputs), p.get(p.outputs)
        rows.append([i * H] + go + po)
        if i == N:
            break
        p.set("beta", go[g.outputs.index("beta")])
        if measured:
            g.set("x_in", po[p.outputs.index("x")])
            g.set("V_in", po[p.outputs.index("V")])
        g.fmu.doStep(currentCommunicationPoint=i * H, communicationStepSize=H)
        p.fmu.doStep(currentCommunicationPoint=i * H, communicationStepSize=H)
    write(out / name, ["t"] + ["g." + n for n in g.outputs] + ["p." + n for n in p.outputs], rows)
    g.close()
    p.close()


def main():
    fmus, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    for t0 in (23000, 50000, 100000):
        alone(fmus, out, f"guidance_T{t0}.csv", {"T0": t0})
    alone(fmus, out, "guidance_isa76_T40000.csv", {"T0": 40000, "atmosphere": 2})
    loop(fmus, out, "loop_internal.csv", False)
    loop(fmus, out, "loop_measured.csv", True)


if __name__ == "__main__":
    main()
