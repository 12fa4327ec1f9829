"""The FMI 3.0 FMUs' three platforms, each binary run where users run it,
through fmu/guidance/tests/c/cases3.c (a C importer on the official FMI 3.0
headers):

* x86_64-linux: built for glibc 2.17 (the same binary as 2.0's linux64), run
  inside the glibc 2.17 runtime;
* aarch64-linux: built here by zig for glibc 2.17, run under qemu-user with
  Debian's ARM glibc (libc6-arm64-cross);
* x86_64-windows: imports only system DLLs, run under Wine.

Each runs the paper's three cases, a state resumed in a fresh process, the
misuse sequence and the closed system; the numbers are compared with the
x86_64 run on this machine. Without the cross tools these tests are skipped,
unless ROCKET_CROSS=required (the README's test command sets it).
"""
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from test_platforms import (CROSS, GLIBC, MINGW, STUB_C, SYSTEM_DLLS, THRUSTS, ZIG_PYTHON, check, dll_imports,
                            highest_glibc, need, read, relative_difference, windows_path, within_rounding)
from test_fmi3 import header_functions

ROOT = Path(__file__).resolve().parent.parent
FMI3 = ROOT / "target" / "fmu" / "fmi3"
UNITS = [FMI3 / "RocketGuidance.fmu", FMI3 / "RocketPlant.fmu"]
HEADERS = ROOT / "third_party" / "fmi3-headers"
CASES3 = ROOT / "fmu" / "guidance" / "tests" / "c" / "cases3.c"
ARM_GLIBC = Path("/usr/aarch64-linux-gnu")
SUFFIX = {"x86_64-linux": ".so", "aarch64-linux": ".so", "x86_64-windows": ".dll"}


def token(fmu):
    with zipfile.ZipFile(fmu) as z:
        return re.search(r'instantiationToken="([^"]+)"', z.read("modelDescription.xml").decode()).group(1)


def unpack(fmu, folder, tmp):
    """The FMU extracted under tmp; its binary for `folder` and resources."""
    d = tmp / fmu.stem
    with zipfile.ZipFile(fmu) as z:
        name = f"binaries/{folder}/{fmu.stem}{SUFFIX[folder]}"
        need(name in z.namelist(), f"{fmu.name} has no {name}")
        z.extractall(d)
    return d / name, d / "resources"


def zig(target, out, work):
    need(ZIG_PYTHON.exists(), "zig")
    check(subprocess.run([str(ZIG_PYTHON), "-m", "ziglang", "cc", "-target", target, "-std=c11", "-Wall",
                          "-Wextra", "-Werror", "-O1", "-I", str(HEADERS), str(CASES3), "-ldl", "-o", str(out)],
                         capture_output=True, text=True), f"zig cc {target}")
    return out


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("fmi3-platforms")


def runner(prefix, exe, lib, res, fmu):
    """The command line of cases3 for one unit's binary, as a function of
    the mode's arguments."""
    base = prefix + [str(exe), str(lib), token(fmu), str(res) + os.sep]
    return lambda *args: subprocess.run(base + list(args), capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def platforms(work):
    """For each platform: how to run cases3 on RocketGuidance's binary (and
    RocketPlant's, for the system)."""
    out = {}
    host_exe = work / "cases3-host"
    check(subprocess.run(["cc", "-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-I", str(HEADERS), str(CASES3),
                          "-ldl", "-o", str(host_exe)], capture_output=True, text=True), "cc")
    lib, res = unpack(UNITS[0], "x86_64-linux", work / "host")
    plant = unpack(UNITS[1], "x86_64-linux", work / "host")
    out["host"] = dict(run=runner([], host_exe, lib, res, UNITS[0]), plant=plant, path=lambda p: str(p))
    if ZIG_PYTHON.exists() and (GLIBC / "ld-linux-x86-64.so.2").exists():
        exe = zig("x86_64-linux-gnu.2.17", work / "cases3-glibc217", work)
        loader = [str(GLIBC / "ld-linux-x86-64.so.2"), "--library-path", str(GLIBC)]
        out["glibc 2.17"] = dict(run=runner(loader, exe, lib, res, UNITS[0]), plant=plant, path=lambda p: str(p))
    if ZIG_PYTHON.exists() and shutil.which("qemu-aarch64") and (ARM_GLIBC / "lib" / "ld-linux-aarch64.so.1").exists():
        exe = zig("aarch64-linux-gnu.2.17", work / "cases3-aarch64", work)
        lib_a, res_a = unpack(UNITS[0], "aarch64-linux", work / "aarch64")
        out["aarch64 (qemu)"] = dict(run=runner(["qemu-aarch64", "-L", str(ARM_GLIBC)], exe, lib_a, res_a, UNITS[0]),
                                     plant=unpack(UNITS[1], "aarch64-linux", work / "aarch64"),
                                     path=lambda p: str(p))
    if shutil.which(MINGW) and shutil.which("wine"):
        d = work / "wine"
        d.mkdir()
        for args in [["-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-I", str(HEADERS), str(CASES3),
                      "-o", str(d / "cases3.exe")],
                     ["-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-shared", str(STUB_C), "-ladvapi32",
                      "-o", str(d / "bcryptprimitives.dll")]]:
            check(subprocess.run([MINGW] + args, capture_output=True, text=True), "mingw")
        lib_w, res_w = unpack(UNITS[0], "x86_64-windows", work / "windows")
        env = dict(os.environ, WINEPREFIX=str(CROSS / "wine"), WINEDEBUG="-all")
        base = ["wine", str(d / "cases3.exe"), windows_path(lib_w), token(UNITS[0]), windows_path(res_w) + "\\"]
        out["Wine"] = dict(run=lambda *a: subprocess.run(base + list(a), capture_output=True, text=True, env=env,
                                                         timeout=900),
                           plant=unpack(UNITS[1], "x86_64-windows", work / "windows"), path=windows_path)
    return out


def on(platforms, name):
    need(name in platforms, f"the tools for {name}")
    return platforms[name]


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_the_binaries_are_what_their_folders_say(fmu, work):
    """Linux binaries for glibc 2.17 at most, the ARM one an aarch64 ELF,
    the DLL importing only system DLLs; each exports the 75 functions."""
    functions = header_functions()
    for folder in SUFFIX:
        lib, _ = unpack(fmu, folder, work / "check" / folder)
        if folder == "x86_64-windows":
            imports, dump = dll_imports(lib)
            assert {d.lower() for d in imports} <= SYSTEM_DLLS, imports
            names = set(re.findall(r"\]\s+(fmi3\w+)", dump[dump.index("[Ordinal/Name Pointer] Table"):]))
        else:
            header = subprocess.run(["readelf", "-h", str(lib)], capture_output=True, text=True, check=True).stdout
            machine = re.search(r"Machine:\s+(.*)", header).group(1)
            assert ("AArch64" in machine) == (folder == "aarch64-linux"), machine
            v = highest_glibc(lib)
            print(f"\n{fmu.name} binaries/{folder}: {machine}, highest GLIBC_ {'.'.join(map(str, v))}")
            assert v <= (2, 17), v
            nm = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True, text=True,
                                check=True).stdout
            names = {line.split()[-1] for line in nm.splitlines() if line.strip()}
        missing = [f for f in functions if f not in names]
        assert not missing, (folder, missing)


@pytest.fixture(scope="module")
def host_run(platforms, work):
    out = work / "host-run"
    out.mkdir()
    check(platforms["host"]["run"]("run", str(out)), "host run")
    return out


@pytest.mark.parametrize("name", ["glibc 2.17", "aarch64 (qemu)", "Wine"])
def test_each_platform_flies_the_cases_resumes_and_refuses_misuse(name, platforms, host_run, work):
    """The three cases, 25 s at H = 1 ms, against the x86_64 run on this
    machine: bit-identical where the platform's libm is this machine's
    (measured: aarch64 under qemu with Debian's glibc 2.36, the same bits),
    within last-bit rounding carried along the trajectory where it is older
    (glibc 2.17) or another (Wine's msvcrt), as for the FMI 2.0 binaries."""
    p = on(platforms, name)
    out = work / ("run-" + name.split()[0])
    out.mkdir()
    stdout = check(p["run"]("run", p["path"](out)), f"{name}: run")
    print("\n" + stdout.strip())
    worst = {}
    for t in THRUSTS:
        a, b = read(out / f"T{t}.csv"), read(host_run / f"T{t}.csv")
        assert a.shape == (25001, 6) and np.array_equal(a[:, 0], b[:, 0])
        for k, v in relative_difference(a, b).items():
            worst[k] = max(worst.get(k, 0.0), v)
    print(f"{name} vs x86_64 here, largest difference over each column's range: "
          + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    assert within_rounding(worst), worst
    resumed = check(p["run"]("resume", p["path"](out / "T50000.state")), f"{name}: resume")
    assert resumed.strip() == (out / "T50000.csv").read_text().splitlines()[-1]
    assert "misuse:" in check(p["run"]("misuse"), f"{name}: misuse")


@pytest.mark.parametrize("name", ["host", "aarch64 (qemu)", "Wine"])
def test_the_system_flies_its_line_on_each_platform(name, platforms, work):
    """RocketGuidance and RocketPlant, each from its own FMI 3.0 binary, the
    plant's beta held at beta_hold over each 1-ms step, 25 s at 50 kN: within
    a millimetre of the line (measured 4.0e-5 m at 25 s, as with 2.0)."""
    p = on(platforms, name)
    lib, res = p["plant"]
    csv = work / f"system-{name.split()[0]}.csv"
    sep = "\\" if name == "Wine" else os.sep
    check(p["run"]("system", p["path"](lib), token(UNITS[1]), p["path"](res) + sep, p["path"](csv)),
          f"{name}: system")
    x = read(csv)
    assert x.shape == (25000, 4)
    worst = float(np.max(np.abs(x[:, 1])))
    print(f"\n{name}: the system's deviation at 25 s {x[-1, 1]:.3e} m, largest {worst:.3e} m")
    assert worst < 1e-3
