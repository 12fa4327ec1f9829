"""fmpy figures for the benchmark (benches/figures.rs runs this): µs per step of
a raw FMU2Slave loop (doStep + getReal of three outputs) for RocketGuidance and
NullUnit (the floor), and simulate_fmu for the whole example. Prints JSON."""
import json
import shutil
import statistics
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

FMU_DIR = Path(__file__).resolve().parent.parent / "target" / "fmu"


def raw_loop(path, outputs, steps=25000, h=1e-3, split=False):
    md = read_model_description(str(path))
    d = extract(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    refs = [vr[n] for n in outputs]
    f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    t0 = time.perf_counter()
    if split:
        # Two half steps per iteration: the second runs right after the
        # first, with warm caches, so that the difference to the plain loop
        # is the cost of a doStep that follows fmpy's own work directly.
        for k in range(steps):
            f.doStep(currentCommunicationPoint=k * h, communicationStepSize=h / 2)
            f.doStep(currentCommunicationPoint=k * h + h / 2, communicationStepSize=h / 2)
            f.getReal(refs)
    else:
        for k in range(steps):
            f.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            f.getReal(refs)
    el = time.perf_counter() - t0
    f.terminate()
    f.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
    return el / steps * 1e6


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    # Interleaved, so that a change in the machine's load falls on both alike.
    guidance, null = [], []
    for _ in range(reps):
        guidance.append(raw_loop(FMU_DIR / "RocketGuidance.fmu", ["alpha", "beta", "V"]))
        null.append(raw_loop(FMU_DIR / "NullUnit.fmu", ["y", "y", "y"]))
    # The same with two half steps per iteration (see raw_loop).
    guidance2, null2 = [], []
    for _ in range(max(3, reps // 2)):
        guidance2.append(raw_loop(FMU_DIR / "RocketGuidance.fmu", ["alpha", "beta", "V"], split=True))
        null2.append(raw_loop(FMU_DIR / "NullUnit.fmu", ["y", "y", "y"], split=True))
    sims = []
    for _ in range(reps):
        t0 = time.perf_counter()
        simulate_fmu(str(FMU_DIR / "RocketGuidance.fmu"), stop_time=25.0, output_interval=1e-3,
                     output=["alpha", "beta", "V"])
        sims.append(time.perf_counter() - t0)
    print(json.dumps({
        "guidance_us_per_step": statistics.median(guidance),
        "null_us_per_step": statistics.median(null),
        "guidance_split_us_per_step": statistics.median(guidance2),
        "null_split_us_per_step": statistics.median(null2),
        "simulate_fmu_s": statistics.median(sims),
        "reps": reps,
    }))


if __name__ == "__main__":
    main()
