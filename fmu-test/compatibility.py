"""The compatibility information FMI tools ask of an exporter (in place of the
retired FMI Cross-Check), in the layout of the former cross-check repository:

    OUT/fmus/<2.0|3.0>/cs/<platform>/rocket-guidance/<version>/<Model>/     the cases (cross_check.py)
    OUT/results/<2.0|3.0>/cs/<platform>/<importer>/<importer version>/rocket-guidance/<version>/<Model>/
        passed (or failed)  <Model>_out.csv  <Model>_cc.log  ReadMe.txt

For every FMI version and platform the FMUs carry, each importer tested here
runs each case FMU with the reference's options (1-ms steps, 0 to 25 s, no
inputs); the checker compares the result with `<Model>_ref.csv` (every
variable, every reference point: the largest difference relative to the
variable's range must stay below 1e-6) and writes what it found into
`<Model>_cc.log`. The table of what was tested, and what was not, is written
between the markers of docs/compatibility.md; `--check` fails instead when the
committed table differs (the README's test command runs it so).

    fmu-test/.venv/bin/python fmu-test/compatibility.py [--check] [OUT]   # OUT: target/compatibility
"""
import platform as host
import shutil
import sys
from importlib.metadata import version as installed
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

import cross_check

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "compatibility.md"
BEGIN, END = "<!-- compatibility table: begin (fmu-test/compatibility.py) -->", "<!-- compatibility table: end -->"
TOLERANCE = 1e-6
NAMES = ("time",) + tuple(cross_check.OUTPUTS)

# The platform the importers run on here, per FMI version's folder names.
HERE = {"2.0": "linux64", "3.0": "x86_64-linux"}
# What runs the other platforms' binaries here (no third-party importer).
OWN = {
    "win64": "the project's C importer (cases.c, mingw) under Wine: fmu-test/test_platforms.py",
    "x86_64-windows": "the project's C importer (cases3.c, mingw) under Wine: fmu-test/test_fmi3_platforms.py",
    "aarch64-linux": "the project's C importer (cases3.c) under qemu-aarch64: fmu-test/test_fmi3_platforms.py",
}


def run_fmpy(fmu):
    res = simulate_fmu(str(fmu), stop_time=25.0, step_size=1e-3, output_interval=1e-3, output=cross_check.OUTPUTS)
    return {n: res[n][::10] for n in NAMES}


def run_libcosim(fmu):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    log_output_level(CosimLogLevel.WARNING)
    md = read_model_description(str(fmu))
    vrs = [next(v.valueReference for v in md.modelVariables if v.name == n) for n in cross_check.OUTPUTS]
    ex = CosimExecution.from_step_size(step_size=1_000_000)
    i = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="case"))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    for k in range(25001):
        if k > 0:
            ex.step()
        if k % 10 == 0:
            rows.append([k * 1e-3] + list(obs.last_real_values(i, vrs)))
    a = np.array(rows)
    return {n: a[:, j] for j, n in enumerate(NAMES)}


def run_ecos(fmu):
    """ecos (the Open Simulation Platform's other co-simulation engine,
    through ecospy), in a process of its own: see run_ecos.py."""
    import os
    import subprocess
    env = {**os.environ, "LD_LIBRARY_PATH": str(Path(sys.executable).parent.parent / "lib")}
    r = subprocess.run([sys.executable, str(Path(__file__).parent / "run_ecos.py"), str(fmu), *cross_check.OUTPUTS],
                       capture_output=True, text=True, env=env, check=True)
    lines = [l for l in r.stdout.splitlines() if l and (l[0].isdigit() or l.startswith("time"))]
    a = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    return {n: a[:, j] for j, n in enumerate(NAMES)}


FMI_RS = ROOT / "import" / "fmi-rs"


def fmi_rs_version():
    """The `fmi` crate's version in import/fmi-rs/Cargo.lock."""
    lock = (FMI_RS / "Cargo.lock").read_text().split("[[package]]")
    block = next(b for b in lock if '\nname = "fmi"\n' in b)
    return block.split('version = "')[1].split('"')[0]


def run_fmi_rs(fmu):
    """The `fmi` crate of crates.io (rust-fmi): import/fmi-rs, built here
    (cargo, --locked; its bindgen needs libclang)."""
    import subprocess
    subprocess.run(["cargo", "build", "-q", "--release", "--locked", "--manifest-path", str(FMI_RS / "Cargo.toml")],
                   check=True)
    r = subprocess.run([str(FMI_RS / "target" / "release" / "fmi-rs-run"), str(fmu), *cross_check.OUTPUTS],
                       capture_output=True, text=True, check=True)
    a = np.array([[float(x) for x in l.split(",")] for l in r.stdout.splitlines()[1:]])
    return {n: a[:, j] for j, n in enumerate(NAMES)}


# (FMI version, importer, its version, run); FMI 3.0 is not in libcosim 0.0.6.
IMPORTERS = [
    ("2.0", "fmpy", installed("fmpy"), run_fmpy),
    ("2.0", "libcosimpy", installed("libcosimpy"), run_libcosim),
    ("2.0", "ecospy", installed("ecospy"), run_ecos),
    ("2.0", "rust-fmi", fmi_rs_version(), run_fmi_rs),
    ("3.0", "fmpy", installed("fmpy"), run_fmpy),
    ("3.0", "ecospy", installed("ecospy"), run_ecos),
]


def compare(out, ref):
    """Per variable: the largest |out - ref| over the reference points,
    relative to the reference's range; libcosim's first row (before
    initialization) is left out for every importer alike."""
    errs = {}
    for n in NAMES[1:]:
        span = max(np.ptp(ref[n]), np.max(np.abs(ref[n])), 1e-300)
        errs[n] = float(np.max(np.abs(out[n][1:] - ref[n][1:])) / span)
    return errs


def read_ref(path):
    a = np.genfromtxt(path, delimiter=",", names=True)
    return {n: a[n] for n in NAMES}


def write(out):
    out = Path(out)
    if out.exists():
        shutil.rmtree(out)
    version = read_model_description(str(cross_check.SOURCE["2.0"])).version
    rows = []
    for fmi in cross_check.PLATFORMS:
        cross_check.write(out, fmi)
        here = HERE[fmi]
        for imp_fmi, importer, imp_version, run in IMPORTERS:
            if imp_fmi != fmi:
                continue
            passed = []
            for model in cross_check.CASES:
                case = out / "fmus" / fmi / "cs" / here / "rocket-guidance" / version / model
                res = out / "results" / fmi / "cs" / here / importer / imp_version / "rocket-guidance" / version / model
                res.mkdir(parents=True)
                result = run(case / f"{model}.fmu")
                cross_check.save_csv(res / f"{model}_out.csv", result)
                errs = compare(result, read_ref(case / f"{model}_ref.csv"))
                ok = len(result["time"]) == 2501 and all(e < TOLERANCE for e in errs.values())
                (res / f"{model}_cc.log").write_text(
                    f"{model} through {importer} {imp_version} on {host.machine()} {host.system()}\n"
                    f"points: {len(result['time'])} (reference: 2501)\n"
                    + "".join(f"{n}: max |out - ref| / range = {e:.3e} (limit {TOLERANCE:g})\n" for n, e in errs.items())
                    + ("passed\n" if ok else "FAILED\n"))
                (res / ("passed" if ok else "failed")).write_text("")
                (res / "ReadMe.txt").write_text(
                    f"Simulated with {importer} {imp_version} (Python {host.python_version()}): fixed step 1 ms, "
                    "0 to 25 s, no inputs, the case FMU's defaults.\n")
                passed.append(ok)
            rows.append((fmi, here, f"{importer} {imp_version}", f"{sum(passed)} of {len(passed)} passed"))
        for platform in cross_check.PLATFORMS[fmi]:
            if platform != here:
                rows.append((fmi, platform, "no third-party importer", "not tested by an importer; runs in " + OWN[platform]))
    return rows


def table(rows):
    lines = [BEGIN, "", "| FMI | platform | importer | the three cases |", "| --- | --- | --- | --- |"]
    lines += [f"| {fmi} | `{p}` | {imp} | {result} |" for fmi, p, imp, result in rows]
    return "\n".join(lines + ["", END])


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    out = Path(args[0]) if args else ROOT / "target" / "compatibility"
    new = table(write(out))
    text = PAGE.read_text()
    i, j = text.index(BEGIN), text.index(END) + len(END)
    if text[i:j] == new:
        print(f"{PAGE.relative_to(ROOT)}: the compatibility table is current ({out})")
        return 0
    if check:
        print(f"{PAGE.relative_to(ROOT)}: the compatibility table differs from this run's:\n{new}")
        return 1
    PAGE.write_text(text[:i] + new + text[j:])
    print(f"wrote {PAGE.relative_to(ROOT)} ({out})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
