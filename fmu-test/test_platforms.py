"""The FMUs' two platforms, each binary run where users run it.

linux64 is built for glibc 2.17: its highest GLIBC_ symbol version is checked,
and it runs the paper's three cases inside a glibc 2.17 runtime (the sysroot
scripts/cross-tools.sh installs, through its own dynamic loader). win64 must
import only system DLLs, and runs the same cases under Wine. Both runs go
through fmu/guidance/tests/c/cases.c, a C importer on the official FMI 2.0
headers, compiled by zig for glibc 2.17 and by mingw-w64 for Windows.

Without the cross tools these tests are skipped, unless ROCKET_CROSS=required
(the README's test command sets it), when they fail.
"""
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

import rocketsim

ROOT = Path(__file__).resolve().parent.parent
CROSS = ROOT / ".cross"
GLIBC = CROSS / "glibc-2.17" / "lib"
ZIG_PYTHON = CROSS / "venv" / "bin" / "python"
HEADERS = ROOT / "third_party" / "fmi2-headers"
CASES_C = ROOT / "fmu" / "guidance" / "tests" / "c" / "cases.c"
STUB_C = ROOT / "fmu-test" / "wine" / "bcryptprimitives.c"
MINGW = "x86_64-w64-mingw32-gcc"
UNITS = [rocketsim.GUIDANCE, rocketsim.PLANT]
THRUSTS = ["23000", "50000", "100000"]
COLUMNS = ["alpha", "beta", "V", "x", "q"]
# The DLLs every Windows 10 and later has; nothing from mingw (libgcc_s_seh-1,
# libwinpthread-1, libstdc++-6) may be among the imports.
SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
               "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll"}


def need(ok, what):
    if ok:
        return
    if os.environ.get("ROCKET_CROSS") == "required":
        pytest.fail(f"{what} (ROCKET_CROSS=required; scripts/cross-tools.sh installs it)")
    pytest.skip(f"{what}: scripts/cross-tools.sh installs it")


def binary(fmu, folder, tmp):
    """The unit's binary for `folder`, extracted from the packaged FMU."""
    suffix = {"linux64": ".so", "win64": ".dll"}[folder]
    name = f"binaries/{folder}/{fmu.stem}{suffix}"
    with zipfile.ZipFile(fmu) as z:
        need(name in z.namelist(), f"{fmu.name} has no {name}")
        z.extract(name, tmp)
    return tmp / name


def guid(fmu):
    with zipfile.ZipFile(fmu) as z:
        return re.search(r'guid="([^"]+)"', z.read("modelDescription.xml").decode()).group(1)


def read(path):
    """A cases.c CSV: %.17g round-trips, so the floats are the binary's bits."""
    return np.loadtxt(path, delimiter=",", skiprows=1)


def relative_difference(a, b):
    """The largest difference of each column over the column's range."""
    assert a.shape == b.shape
    return {name: float(np.max(np.abs(a[:, i + 1] - b[:, i + 1])) / np.max(np.abs(b[:, i + 1])))
            for i, name in enumerate(COLUMNS)}


def within_rounding(worst):
    """Last-bit differences of libm carried along the trajectory, not a
    different computation: 1e-11 of the range of alpha, beta, V and x; q is
    (alpha(t) - alpha(t - dt)) / dt in effect, so its rounding noise is larger
    by the ratio of alpha to q dt: 1e-9 of its range."""
    return all(v < (1e-9 if k == "q" else 1e-11) for k, v in worst.items())


def check(r, what):
    assert r.returncode == 0, f"{what}: exit {r.returncode}\n{r.stdout}\n{r.stderr[-4000:]}"
    return r.stdout


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("platforms")


@pytest.fixture(scope="module")
def resources(work):
    d = work / "unpacked"
    with zipfile.ZipFile(rocketsim.GUIDANCE) as z:
        z.extractall(d)
    return d / "resources"


# ---- linux64 ----------------------------------------------------------------

def highest_glibc(so):
    out = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True).stdout
    versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", out)}
    return max(versions)


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_linux64_needs_glibc_2_17_at_most(fmu, work):
    so = binary(fmu, "linux64", work / fmu.stem)
    v = highest_glibc(so)
    print(f"\n{fmu.name} binaries/linux64: highest GLIBC_ symbol version {'.'.join(map(str, v))}")
    assert v <= (2, 17), f"{so} needs GLIBC_{'.'.join(map(str, v))}"


@pytest.fixture(scope="module")
def linux_runs(work, resources):
    """cases.c built for glibc 2.17, run against the packaged linux64 binary in
    the glibc 2.17 runtime and on this machine's glibc; and the same importer
    against the native build (target/release) on this machine."""
    need(ZIG_PYTHON.exists() and (GLIBC / "ld-linux-x86-64.so.2").exists(), "zig and a glibc 2.17 runtime")
    so = binary(rocketsim.GUIDANCE, "linux64", work / "linux")
    exe = work / "cases-glibc217"
    check(subprocess.run([str(ZIG_PYTHON), "-m", "ziglang", "cc", "-target", "x86_64-linux-gnu.2.17",
                          "-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-I", str(HEADERS), str(CASES_C),
                          "-ldl", "-o", str(exe)], capture_output=True, text=True), "zig cc")
    loader = [str(GLIBC / "ld-linux-x86-64.so.2"), "--library-path", str(GLIBC)]
    uri = "file://" + str(resources)
    native_so = ROOT / "target" / "release" / "librocket_guidance_fmu.so"
    runs = {}
    for name, prefix, lib in [("glibc 2.17", loader, so), ("host", [], so), ("native build", [], native_so)]:
        out = work / name.replace(" ", "-")
        out.mkdir()
        base = prefix + [str(exe), str(lib), guid(rocketsim.GUIDANCE), uri]
        runs[name] = {"dir": out, "base": base,
                      "stdout": check(subprocess.run(base + ["run", str(out)], capture_output=True, text=True),
                                      f"{name}: run")}
    return runs


def test_the_glibc_2_17_runtime_is_glibc_2_17():
    need((GLIBC / "libc.so.6").exists(), "a glibc 2.17 runtime")
    out = subprocess.run([str(GLIBC / "ld-linux-x86-64.so.2"), "--library-path", str(GLIBC),
                          str(GLIBC / "libc.so.6")], capture_output=True, text=True).stdout
    assert "release version 2.17" in out.splitlines()[0], out


def test_linux64_runs_the_cases_in_glibc_2_17(linux_runs):
    """The three cases, in-process replay from a saved state (cases.c checks
    the bits), a serialized state resumed in a fresh process, and the misuse
    sequences, all inside glibc 2.17.

    On this machine's glibc the packaged binary gives the native build's bits:
    its exp, log and pow bind to their GLIBC_2.2.5 versions, which a glibc of
    2.29 or later serves with the same code as the 2.29 ones (the old
    versions differ only in how they report overflow), and sin, cos, sincos
    have one version. A glibc 2.17 host runs its own, older libm (the
    correctly rounded IBM routines), whose results differ from the newer ones
    in the last bit now and then; the method carries those differences along
    the trajectory. Measured here: alpha 4e-13, beta 2.4e-12, V 2e-16, x 3e-16
    and q 2.7e-10 of each column's range (q is a difference quotient over
    1 ms, the rest agree to 11 significant digits or more)."""
    old = linux_runs["glibc 2.17"]
    print("\n" + old["stdout"].strip())
    worst = {}
    for t in THRUSTS:
        a = read(old["dir"] / f"T{t}.csv")
        assert a.shape == (25001, 6)
        host = read(linux_runs["host"]["dir"] / f"T{t}.csv")
        native = read(linux_runs["native build"]["dir"] / f"T{t}.csv")
        assert np.array_equal(host, native), f"T0 = {t}: {relative_difference(host, native)}"
        assert np.array_equal(a[:, 0], host[:, 0])
        for name, r in relative_difference(a, host).items():
            worst[name] = max(worst.get(name, 0.0), r)
    print("the packaged binary on this machine's glibc and the native build: the same bits, 3 x 25001 points")
    print("in glibc 2.17 vs this machine's glibc, largest difference over each column's range: "
          + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    assert within_rounding(worst), worst
    resumed = check(subprocess.run(old["base"] + ["resume", str(old["dir"] / "T50000.state")],
                                   capture_output=True, text=True), "resume")
    last = (old["dir"] / "T50000.csv").read_text().splitlines()[-1]
    assert resumed.strip() == last, (resumed, last)
    misuse = check(subprocess.run(old["base"] + ["misuse"], capture_output=True, text=True), "misuse")
    assert "misuse:" in misuse


# ---- win64 ------------------------------------------------------------------

def dll_imports(dll):
    out = subprocess.run(["objdump", "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    return sorted(re.findall(r"DLL Name: (\S+)", out)), out


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_win64_imports_only_system_dlls_and_exports_the_34_functions(fmu, work):
    from test_fmu import FUNCTIONS
    dll = binary(fmu, "win64", work / fmu.stem)
    imports, dump = dll_imports(dll)
    print(f"\n{fmu.name} binaries/win64 imports: {' '.join(imports)}")
    assert imports and {d.lower() for d in imports} <= SYSTEM_DLLS, imports
    exports = dump[dump.index("[Ordinal/Name Pointer] Table"):]
    named = set(re.findall(r"\]\s+(fmi2\w+)", exports))
    missing = [f for f in FUNCTIONS if f not in named]
    assert not missing, missing


def windows_path(p):
    """The path Wine shows a Unix path as: drive Z: is /."""
    return "Z:" + str(p).replace("/", "\\")


@pytest.fixture(scope="module")
def wine(work):
    need(shutil.which(MINGW) and shutil.which("wine"), "mingw-w64 and wine")
    d = work / "wine"
    d.mkdir()
    for args in [["-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-I", str(HEADERS), str(CASES_C),
                  "-o", str(d / "cases.exe")],
                 ["-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-shared", str(STUB_C),
                  "-ladvapi32", "-o", str(d / "bcryptprimitives.dll")]]:
        check(subprocess.run([MINGW] + args, capture_output=True, text=True), "mingw")
    env = dict(os.environ, WINEPREFIX=str(CROSS / "wine"), WINEDEBUG="-all")

    def run(*args):
        return subprocess.run(["wine", str(d / "cases.exe"), *args], capture_output=True, text=True,
                              env=env, timeout=600)
    return run


@pytest.fixture(scope="module")
def wine_run(wine, work, resources):
    dll = binary(rocketsim.GUIDANCE, "win64", work / "win64")
    uri = "file:///" + windows_path(resources).replace("\\", "/")
    base = [windows_path(dll), guid(rocketsim.GUIDANCE), uri]
    out = work / "wine-run"
    out.mkdir()
    stdout = check(wine(*base, "run", windows_path(out)), "wine run")
    return {"base": base, "dir": out, "stdout": stdout}


def test_win64_runs_the_cases_under_wine(wine, wine_run, linux_runs):
    """The DLL flies the three cases, replays from a saved state, resumes a
    serialized state in a fresh process and survives the misuse sequences.
    Its numbers are not linux64's bits: the DLL takes sin, cos, exp, log and
    pow from msvcrt.dll (here Wine's own, on Windows Microsoft's), which round
    differently in the last bit now and then, and the method carries such
    differences along the trajectory, as a glibc 2.17 host does with its older
    libm. Measured here: alpha 3.7e-13, beta 2.3e-12, V 2.1e-16, x 3.9e-16 and
    q 2.3e-10 of each column's range, as between glibc 2.17 and this
    machine's glibc; the bounds are those of within_rounding."""
    print("\n" + wine_run["stdout"].strip())
    worst = {}
    for t in THRUSTS:
        a = read(wine_run["dir"] / f"T{t}.csv")
        b = read(linux_runs["host"]["dir"] / f"T{t}.csv")
        assert np.array_equal(a[:, 0], b[:, 0])
        for name, r in relative_difference(a, b).items():
            worst[name] = max(worst.get(name, 0.0), r)
    print("Wine vs linux64, largest difference over each column's range: "
          + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    assert within_rounding(worst), worst
    base = wine_run["base"]
    resumed = check(wine(*base, "resume", windows_path(wine_run["dir"] / "T50000.state")), "wine resume")
    last = (wine_run["dir"] / "T50000.csv").read_text().splitlines()[-1]
    assert resumed.strip() == last, (resumed, last)
    assert "misuse:" in check(wine(*base, "misuse"), "wine misuse")


def test_win64_reads_a_crlf_table_at_a_backslash_path(wine, wine_run, work):
    """aeroTable as a Windows path with backslashes, the file written with
    \\r\\n line ends (as an editor on Windows saves it): the same bits as the
    bundled table through the resource URI."""
    text = (ROOT / "data" / "aero.csv").read_text()
    crlf = work / "windows table" / "aero.csv"
    crlf.parent.mkdir()
    crlf.write_bytes(text.replace("\n", "\r\n").encode())
    assert b"\r\n" in crlf.read_bytes()
    out = work / "wine-crlf"
    out.mkdir()
    check(wine(*wine_run["base"], "run", windows_path(out), windows_path(crlf)), "wine run with the CRLF table")
    for t in THRUSTS:
        assert np.array_equal(read(out / f"T{t}.csv"), read(wine_run["dir"] / f"T{t}.csv")), t


def test_the_system_flies_its_line_on_both_platforms(wine, linux_runs, work):
    """RocketGuidance and RocketPlant, each from its own binary, coupled by the
    C importer as a Jacobi master couples them (the plant's beta held at the
    guidance's beta_hold over each 1-ms step), 25 s at 50 kN: inside glibc 2.17
    and under Wine. The rocket stays within a millimetre of its line on both,
    and the two deviations agree to rounding (measured: 4.0e-5 m at 25 s on
    both, 2.3e-12 m apart)."""
    runs = {}
    for folder in ["linux64", "win64"]:
        units = {}
        for fmu in UNITS:
            d = work / "system" / folder / fmu.stem
            with zipfile.ZipFile(fmu) as z:
                z.extractall(d)
            suffix = {"linux64": ".so", "win64": ".dll"}[folder]
            units[fmu.stem] = (d / "binaries" / folder / f"{fmu.stem}{suffix}", guid(fmu), d / "resources")
        runs[folder] = units
    out = {}
    g, p = runs["linux64"]["RocketGuidance"], runs["linux64"]["RocketPlant"]
    csv = work / "system" / "linux64.csv"
    check(subprocess.run(linux_runs["glibc 2.17"]["base"][:4] + [str(g[0]), g[1], "file://" + str(g[2]), "system",
                                                                  str(p[0]), p[1], "file://" + str(p[2]), str(csv)],
                         capture_output=True, text=True), "system in glibc 2.17")
    out["linux64"] = read(csv)
    g, p = runs["win64"]["RocketGuidance"], runs["win64"]["RocketPlant"]
    csv = work / "system" / "win64.csv"
    uri = lambda d: "file:///" + windows_path(d).replace("\\", "/")
    check(wine(windows_path(g[0]), g[1], uri(g[2]), "system", windows_path(p[0]), p[1], uri(p[2]),
               windows_path(csv)), "system under Wine")
    out["win64"] = read(csv)
    a, b = out["linux64"], out["win64"]
    assert a.shape == b.shape == (25000, 4)
    for name, x in out.items():
        assert np.max(np.abs(x[:, 1])) < 1e-3, f"{name}: the rocket left its line by {np.max(np.abs(x[:, 1]))} m"
    gap = float(np.max(np.abs(a[:, 1] - b[:, 1])))
    print(f"\nthe system at 25 s: deviation {a[-1, 1]:.3e} m (glibc 2.17), {b[-1, 1]:.3e} m (Wine); "
          f"largest difference {gap:.1e} m")
    assert gap < 1e-9


# ---- without the cross tools --------------------------------------------------

def test_without_the_cross_tools_the_fmus_carry_a_working_native_linux64(tmp_path):
    """`cargo xtask fmu` where neither the zig tools nor Debian's Windows
    toolchain are found (both looked for in folders that do not exist): it
    says what it skipped and why, and packages the native linux64 binary,
    which validates and flies the paper's example to the two-platform FMU's
    bits on this machine."""
    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu
    env = dict(os.environ, ROCKET_CROSS="auto", ROCKET_CROSS_TOOLS=str(tmp_path / "no-tools"),
               ROCKET_WIN64_PREFIX=str(tmp_path / "no-prefix"))
    r = subprocess.run(["cargo", "xtask", "fmu", "--out", str(tmp_path)], cwd=ROOT, env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-4000:]
    said = [line for line in r.stderr.splitlines() if line.startswith("xtask:")]
    print("\n" + "\n".join(said))
    assert any("glibc 2.17 build of linux64 skipped" in s and "cargo-zigbuild is missing" in s for s in said)
    assert any("win64 skipped" in s and "rustc-web" in s and "gcc-mingw-w64-x86-64" in s for s in said)
    assert any("aarch64-linux (FMI 3.0 only) skipped" in s for s in said)
    assert any("scripts/cross-tools.sh" in s for s in said)
    fmu = tmp_path / "RocketGuidance.fmu"
    with zipfile.ZipFile(fmu) as z:
        assert [n for n in z.namelist() if n.startswith("binaries/")] == ["binaries/linux64/RocketGuidance.so"]
    assert validate_fmu(str(fmu)) == []
    fmu3 = tmp_path / "fmi3" / "RocketGuidance.fmu"
    with zipfile.ZipFile(fmu3) as z:
        assert [n for n in z.namelist() if n.startswith("binaries/")] == ["binaries/x86_64-linux/RocketGuidance.so"]
    assert validate_fmu(str(fmu3)) == []
    # Asked for both platforms, the same build fails and says why.
    env["ROCKET_CROSS"] = "required"
    r = subprocess.run(["cargo", "xtask", "fmu", "--out", str(tmp_path / "required")], cwd=ROOT, env=env,
                       capture_output=True, text=True)
    assert r.returncode != 0 and "cargo-zigbuild is missing (ROCKET_CROSS=required" in r.stderr, r.stderr[-2000:]
    assert not (tmp_path / "required").exists()
    run = dict(start_values={"T0": 50000.0}, stop_time=2.0, output_interval=1e-3, output=COLUMNS)
    a = simulate_fmu(str(fmu), **run)
    b = simulate_fmu(str(rocketsim.GUIDANCE), **run)
    for name in COLUMNS:
        assert np.array_equal(a[name], b[name]), name
