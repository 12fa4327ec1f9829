"""Writes the FMI cross-check package for RocketGuidance: the paper's three
cases, in the layout of the former FMI cross-check repository,

    OUT/fmus/<2.0|3.0>/cs/<platform>/rocket-guidance/<version>/<Model>/
        <Model>.fmu  <Model>_ref.csv  <Model>_ref.opt  ReadMe.txt

    fmu-test/.venv/bin/python fmu-test/cross_check.py OUT     # after `cargo xtask fmu`

for each FMI version and each platform its FMU carries. The rules allow no
parameter setting, so each case is its own FMU: a copy of RocketGuidance.fmu
whose resources/startValues.txt (read by the unit at instantiation) and
modelDescription start value give T0. The reference result is the unit's own
output at the default experiment (H = 1 ms, 25 s), every 10th point (the 1 MB
limit), computed through fmpy on this machine's platform.
"""
import re
import shutil
import sys
import zipfile
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

import rocketsim

CASES = {"RocketGuidance_T23000": 23000.0, "RocketGuidance_T50000": 50000.0, "RocketGuidance_T100000": 100000.0}
OUTPUTS = ["alpha", "beta", "V", "x", "mach"]


PLATFORMS = {"2.0": ["linux64", "win64"], "3.0": ["x86_64-linux", "aarch64-linux", "x86_64-windows"]}
SOURCE = {"2.0": rocketsim.GUIDANCE, "3.0": rocketsim.GUIDANCE3}
OPTIONS = "StepSize,0.001\nStartTime,0\nStopTime,25\nRelTol,1e-6\n"


def variant(src, dst, thrust):
    """A copy of the FMU (either version) with T0 = thrust as its default."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                text, n = re.subn(r'(name="T0"[^>]*?(?:>\s*<Real[^>]*?)?start=")[^"]*(")', rf"\g<1>{thrust!r}\g<2>", text)
                assert n == 1, "T0's start value not found"
                data = text.encode()
            zout.writestr(item, data)
        zout.writestr("resources/startValues.txt", f"# cross-check case\nT0 = {thrust!r}\n")


def reference(fmu):
    """The unit's own result for a case FMU: every 10th point of 1-ms steps."""
    res = simulate_fmu(str(fmu), stop_time=25.0, output_interval=1e-3, output=OUTPUTS)
    return res[::10]


def save_csv(path, rows):
    names = ("time",) + tuple(OUTPUTS)
    header = ",".join(f'"{n}"' for n in names)
    np.savetxt(path, np.column_stack([rows[n] for n in names]), delimiter=",", header=header,
               comments="", fmt="%.17g")


def write(out, fmi="2.0"):
    """The package of one FMI version, every platform; gives the first
    platform's folder (the one whose binary runs here)."""
    src = SOURCE[fmi]
    version = read_model_description(str(src)).version
    bases = [Path(out) / "fmus" / fmi / "cs" / platform / "rocket-guidance" / version for platform in PLATFORMS[fmi]]
    for model, thrust in CASES.items():
        refs = None
        for base in bases:
            d = base / model
            if d.exists():
                shutil.rmtree(d)
            d.mkdir(parents=True)
            fmu = d / f"{model}.fmu"
            variant(src, fmu, thrust)
            if refs is None:
                refs = reference(fmu)
            save_csv(d / f"{model}_ref.csv", refs)
            (d / f"{model}_ref.opt").write_text(OPTIONS)
            (d / "ReadMe.txt").write_text(
                f"{model}: RocketGuidance (the command law of a canard rocket on a straight line, after A. Codoban)\n"
                f"with T0 = {thrust:.0f} N, the paper's example otherwise, on the bundled notional tables.\n"
                f"FMI {fmi} Co-Simulation. Simulate with a fixed communication step of 1 ms from 0 to 25 s; no inputs.\n"
                f"The reference is the unit's own output at every 10th step, computed on {PLATFORMS[fmi][0]}.\n")
    return bases[0]


if __name__ == "__main__":
    for fmi in PLATFORMS:
        print(write(sys.argv[1] if len(sys.argv) > 1 else "target/cross-check", fmi))
