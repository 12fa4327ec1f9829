"""Checks the release bundle of `cargo xtask dist` as a user who downloaded it
would: the checksums, every file named by its README, the FMUs valid (fmpy) and
carrying their licences, the wheel installing into a fresh venv and running,
the command line running (the Windows one under Wine, if there is one), the SSP
package flying its closed loop in libcosim, the SBOMs naming the crates.

Usage: fmu-test/.venv/bin/python scripts/check_dist.py target/dist/rocket-guidance-VERSION
Exits 1 with the list of what failed."""
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(bundle):
    bundle = Path(bundle).resolve()
    version = bundle.name.removeprefix("rocket-guidance-")
    problems = []

    def need(ok, what):
        if not ok:
            problems.append(what)
        return ok

    files = sorted(str(p.relative_to(bundle)) for p in bundle.rglob("*") if p.is_file())
    # The checksums: every file but SHA256SUMS, each right.
    sums = {}
    for line in (bundle / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split("  ", 1)
        sums[name] = digest
    for f in files:
        if f == "SHA256SUMS":
            continue
        if need(f in sums, f"{f} is not in SHA256SUMS"):
            need(hashlib.sha256((bundle / f).read_bytes()).hexdigest() == sums[f], f"{f}: wrong checksum")
    need(set(sums) <= set(files), f"SHA256SUMS names missing files: {sorted(set(sums) - set(files))}")
    # The README names every file.
    readme = (bundle / "README.md").read_text()
    for f in files:
        if f not in ("README.md", "SHA256SUMS"):
            need(f in readme, f"README.md does not name {f}")
    need(f"# rocket-guidance {version}" in readme, "README.md's title has not the version")
    for f in ["LICENSE-MIT", "LICENSE-APACHE", "CHANGELOG.md"]:
        need((bundle / f).read_bytes() == (ROOT / f).read_bytes(), f"{f} differs from the repository's")
    need(f"## {version} " in (bundle / "CHANGELOG.md").read_text(), "CHANGELOG.md has no section for the version")

    # The FMUs: valid, of the bundle's version, with their licences.
    from fmpy import read_model_description, simulate_fmu
    from fmpy.validation import validate_fmu
    fmus = [f for f in files if f.endswith(".fmu")]
    need(len(fmus) == 4, f"4 FMUs expected: {fmus}")
    for f in fmus:
        path = str(bundle / f)
        need(validate_fmu(path) == [], f"{f}: fmpy finds problems: {validate_fmu(path)}")
        md = read_model_description(path)
        need(md.version == version, f"{f}: version {md.version}")
        need(md.fmiVersion == ("3.0" if "/fmi3/" in f else "2.0"), f"{f}: fmiVersion {md.fmiVersion}")
        with zipfile.ZipFile(path) as z:
            for lic in ["LICENSE-MIT", "LICENSE-APACHE", "THIRD-PARTY-NOTICES.txt"]:
                need(f"documentation/licenses/{lic}" in z.namelist(), f"{f} has no {lic}")
        if "RocketGuidance" in f:
            r = simulate_fmu(path, start_values={"T0": 50000.0}, stop_time=1.0, output_interval=1e-3,
                             output=["beta"])
            need(abs(r["beta"][-1]) < 0.2, f"{f}: beta(1 s) = {r['beta'][-1]}")

    # The wheel: installs into a fresh venv and runs, its FMUs inside.
    wheels = [f for f in files if f.endswith(".whl")]
    if need(len(wheels) == 1, f"one wheel expected: {wheels}"):
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([sys.executable, "-m", "venv", d], check=True)
            pins = [l for l in (ROOT / "fmu-test/requirements.txt").read_text().splitlines()
                    if l.startswith("numpy==")]
            r = subprocess.run([f"{d}/bin/pip", "install", "-q", str(bundle / wheels[0]), *pins],
                               capture_output=True, text=True)
            if need(r.returncode == 0, f"the wheel does not install: {r.stderr[-500:]}"):
                code = ("import rocket_guidance as rg; r = rg.simulate(t_final=1.0); "
                        "print(rg.__version__, len(r['t']), rg.fmu_path('RocketPlant', fmi_version='3.0'))")
                r = subprocess.run([f"{d}/bin/python", "-c", code], capture_output=True, text=True, cwd=d)
                need(r.returncode == 0 and r.stdout.startswith(f"{version} 1001 "),
                     f"the installed package does not run: {r.stdout} {r.stderr[-500:]}")

    # The command line: Linux for glibc 2.17, Windows under Wine.
    linux = bundle / "cli/x86_64-linux/rocket-guidance"
    if need(linux.is_file(), "no Linux command line"):
        r = subprocess.run([str(linux), "--version"], capture_output=True, text=True)
        need(r.stdout.strip() == f"rocket-guidance {version}", f"{linux.name} --version: {r.stdout} {r.stderr}")
        syms = subprocess.run(["objdump", "-T", str(linux)], capture_output=True, text=True).stdout
        glibc = [tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", syms)]
        need(glibc and max(glibc) <= (2, 17), f"the Linux command line needs glibc {max(glibc, default=None)}")
    exe = bundle / "cli/x86_64-windows/rocket-guidance.exe"
    mingw = shutil.which("x86_64-w64-mingw32-gcc")
    if need(exe.is_file(), "no Windows command line") and shutil.which("wine") and mingw:
        # Wine 8 lacks bcryptprimitives.dll (Rust's std imports ProcessPrng
        # from it): the platform tests' stand-in goes beside the copy run here.
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([mingw, "-O1", "-shared", str(ROOT / "fmu-test/wine/bcryptprimitives.c"), "-ladvapi32",
                            "-o", f"{d}/bcryptprimitives.dll"], check=True)
            shutil.copy(exe, d)
            env = {**os.environ, "WINEDEBUG": "-all", "WINEPREFIX": str(ROOT / ".cross" / "wine")}
            r = subprocess.run(["wine", f"{d}/rocket-guidance.exe", "--version"], capture_output=True, text=True,
                               env=env, timeout=600)
        need(r.stdout.strip() == f"rocket-guidance {version}",
             f"rocket-guidance.exe --version under Wine: {r.stdout} {r.stderr[-300:]}")

    # The SSP package: the closed loop with the loop on, in libcosim.
    ssp = bundle / "ssp/RocketLoop.ssp"
    if need(ssp.is_file(), "no SSP package"):
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimObserver import CosimObserver
        ex = CosimExecution.from_ssp_file(str(ssp), step_size=10_000_000)
        obs = CosimObserver.create_last_value()
        ex.add_observer(obs)
        plant = ex.slave_index_from_instance_name("plant")
        with zipfile.ZipFile(ssp) as z:
            with tempfile.TemporaryDirectory() as d:
                z.extract("resources/RocketPlant.fmu", d)
                vr = {v.name: v.valueReference
                      for v in read_model_description(f"{d}/resources/RocketPlant.fmu").modelVariables}
        worst = 0.0
        for _ in range(200):
            ex.step()
            worst = max(worst, abs(obs.last_real_values(plant, [vr["deviation"]])[0]))
        need(worst < 1e-3, f"the SSP's closed loop leaves the line by {worst} m in 2 s")

    # The SBOMs: CycloneDX JSON naming the crates the binaries link.
    for name in ["rocket-guidance-fmu", "rocket-plant-fmu", "rocket-guidance-cli"]:
        p = bundle / "sbom" / f"{name}.cdx.json"
        if need(p.is_file(), f"no SBOM {p.name}"):
            bom = json.loads(p.read_text())
            names = {c.get("name") for c in bom.get("components", [])}
            need(bom.get("bomFormat") == "CycloneDX" and {"serde", "postcard"} <= names,
                 f"{p.name}: not a CycloneDX BOM of the units' crates ({sorted(names)[:5]} ...)")

    for p in problems:
        print(f"check_dist: {p}")
    print(f"check_dist: {bundle.name}: {len(files)} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
