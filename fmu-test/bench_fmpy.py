"""fmpy figures for the benchmark (benches/figures.rs runs this): µs per step of
a raw FMU2Slave loop (doStep + getReal of three outputs) for RocketGuidance and
NullUnit (the floor), and simulate_fmu for the whole example. Prints JSON.
`bench_fmpy.py fmi3`: the same raw loop through FMU2Slave and FMU3Slave (the
FMI 2.0 and 3.0 FMUs of the same binaries), interleaved."""
import json
import shutil
import statistics
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

FMU_DIR = Path(__file__).resolve().parent.parent / "target" / "fmu"


def raw_loop(path, outputs, steps=25000, h=1e-3, split=False):
    md = read_model_description(str(path))
    d = extract(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    refs = [vr[n] for n in outputs]
    three = md.fmiVersion.startswith("3")
    slave = FMU3Slave if three else FMU2Slave
    f = slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    f.instantiate()
    if three:
        f.enterInitializationMode(startTime=0.0)
        f.getReal = f.getFloat64
    else:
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


def loop_step(feedback, steps=5000, h=1e-2):
    """µs per step of RocketGuidance as a closed loop drives it: the inputs
    (x_in, V_in, deviation_in, gamma_in) set, doStep, beta_hold read; measured
    state, lineFeedback off or on (on: the look-ahead cannot be reused, the
    command changes at every step)."""
    path = FMU_DIR / "RocketGuidance.fmu"
    md = read_model_description(str(path))
    d = extract(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    f.setInteger([vr["stateSource"], vr["lineFeedback"]], [2, 2 if feedback else 1])
    f.enterInitializationMode()
    f.exitInitializationMode()
    inputs = [vr["x_in"], vr["V_in"], vr["deviation_in"], vr["gamma_in"]]
    out = [vr["x"], vr["V"], vr["beta_hold"], vr["gamma"]]
    t0 = time.perf_counter()
    for k in range(steps):
        x, v, _, gamma = f.getReal(out)
        f.setReal(inputs, [x, v, 1e-3, gamma])
        f.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
    el = time.perf_counter() - t0
    f.terminate()
    f.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
    return el / steps * 1e6


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "fmi3":
        runs = {k: [] for k in ["guidance2", "guidance3", "null2", "null3"]}
        for _ in range(7):
            runs["guidance2"].append(raw_loop(FMU_DIR / "RocketGuidance.fmu", ["alpha", "beta", "V"]))
            runs["guidance3"].append(raw_loop(FMU_DIR / "fmi3" / "RocketGuidance.fmu", ["alpha", "beta", "V"]))
            runs["null2"].append(raw_loop(FMU_DIR / "NullUnit.fmu", ["y", "y", "y"]))
            runs["null3"].append(raw_loop(FMU_DIR / "fmi3" / "NullUnit.fmu", ["y", "y", "y"]))
        med = {k: statistics.median(v) for k, v in runs.items()}
        med["guidance_ratio_3_to_2"] = med["guidance3"] / med["guidance2"]
        med["null_ratio_3_to_2"] = med["null3"] / med["null2"]
        print(json.dumps(med))
        return
    if len(sys.argv) > 1 and sys.argv[1] == "loop":
        off, on = [], []
        for _ in range(7):
            off.append(loop_step(False))
            on.append(loop_step(True))
        print(json.dumps({"loop_step_us_feedback_off": statistics.median(off),
                          "loop_step_us_feedback_on": statistics.median(on),
                          "ratio": statistics.median(on) / statistics.median(off)}))
        return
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
