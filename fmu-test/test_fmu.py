"""RocketGuidance.fmu (and RocketPlant.fmu) through real importers, the way
users script them. Where two runs should agree, each test says how closely
and why."""
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

import rocketsim
from conftest import THRUSTS

OUTPUTS = ["alpha", "beta", "V", "x", "h", "mach", "q", "thrust", "mass", "stage", "iterations"]
FUNCTIONS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives
fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus
fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus""".split()
UNITS = [rocketsim.GUIDANCE, rocketsim.PLANT]


def compare(res, cli, rel=1e-10, q_abs=1e-9):
    """fmpy's communication points are its own multiples of H, the library's
    grid is 2.6 k/2600, 3 + 22 k/22000 and so on: the same up to the last bit.
    The backward differences divide by Δt², which turns those rounding-level
    differences into relative differences of about 1e-12 (measured 4e-13 rad
    in β); we allow 1e-10 relative to each quantity's range. q = α̇ is a
    difference of nearly equal α divided by Δt, so its rounding noise is
    absolute, about 1e-13 rad / 1 ms: for it we allow 1e-9 rad/s."""
    for name in ["alpha", "beta", "V", "x", "h", "mach", "q", "thrust", "mass"]:
        diff = np.max(np.abs(res[name] - cli[name]))
        if name == "q":
            assert diff < q_abs, f"q: difference {diff:.2e} rad/s"
        else:
            err = diff / max(np.max(np.abs(cli[name])), 1e-300)
            assert err < rel, f"{name}: relative difference {err:.2e}"


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_validation_finds_no_problems(fmu):
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_fmutool_check_is_clean(fmu):
    fmutool = Path(sys.executable).parent / "fmutool"
    r = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "No semantic error against the FMI-2 standard." in out, out


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_all_34_functions_are_exported_and_zip_names_use_slashes(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
    assert all("\\" not in n for n in names), names
    for entry in ["modelDescription.xml", f"binaries/linux64/{fmu.stem}.so", "resources/aero.csv",
                  "resources/mass.csv", "documentation/index.html", "documentation/fig10_beta.png", "model.png",
                  "documentation/licenses/LICENSE-MIT", "documentation/licenses/LICENSE-APACHE",
                  "documentation/licenses/THIRD-PARTY-NOTICES.txt"]:
        assert entry in names
    d = extract(str(fmu), str(tmp_path))
    nm = subprocess.run(["nm", "-D", "--defined-only", os.path.join(d, "binaries", "linux64", fmu.stem + ".so")],
                        capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in nm.splitlines() if line.strip()}
    missing = [f for f in FUNCTIONS if f not in symbols]
    assert len(FUNCTIONS) == 34 and not missing, missing


@pytest.mark.parametrize("fmu", UNITS, ids=lambda p: p.stem)
def test_each_fmu_carries_the_licences_and_every_linked_crates_notice(fmu):
    """The project's two licences as in the repository, and for each
    third-party crate the binary links its licence files (none missing)."""
    with zipfile.ZipFile(fmu) as z:
        for name in ["LICENSE-MIT", "LICENSE-APACHE"]:
            assert z.read(f"documentation/licenses/{name}") == (rocketsim.ROOT / name).read_bytes()
        notices = z.read("documentation/licenses/THIRD-PARTY-NOTICES.txt").decode()
    listed = [line.split()[0] for line in notices.split("\n\n")[2].splitlines()]
    assert "serde" in listed and "quick-xml" in listed and "sha2" in listed, listed
    for crate in listed:
        section = notices.split(f"\n{crate} ", 1)[1].split("=" * 72 + "\n\n", 1)[1].split("=" * 72)[0]
        assert "--- LICEN" in section or "--- COPYING" in section, crate
    assert "ships no licence file" not in notices


@pytest.mark.parametrize("thrust", THRUSTS)
def test_paper_example_equals_the_cli(fmu_path, cli_run, thrust):
    res = simulate_fmu(fmu_path, start_values={"T0": thrust}, stop_time=25.0,
                       output_interval=1e-3, output=OUTPUTS)
    cli = cli_run(thrust=thrust)
    assert len(res) == len(cli["t"]) == 25001
    assert np.allclose(res["time"], cli["t"], rtol=0, atol=1e-12)
    compare(res, cli)
    assert res["stage"][0] == 1 and res["stage"][-1] == 3
    assert set(np.unique(res["stage"])) == {1, 2, 3}


@pytest.mark.parametrize("start,flags", [
    ({"theta": np.radians(20.0)}, {"theta_deg": 20.0}),
    ({"T0": 40000.0, "V0": 850.0}, {"thrust": 40000.0, "v0": 850.0}),
    ({"h0": 2500.0, "atmosphere": 2}, {"h0": 2500.0, "atmosphere": "isa76"}),
    ({"dt": 0.0025}, {"dt": 0.0025}),
], ids=["theta", "T0-V0", "h0-isa76", "dt"])
def test_changed_parameters_equal_the_cli(fmu_path, cli_run, start, flags):
    """Through start_values, with the CLI given the same flags (same grid when
    output_interval = dt)."""
    h = start.get("dt", 1e-3)
    res = simulate_fmu(fmu_path, start_values=start, stop_time=10.0, output_interval=h, output=OUTPUTS)
    cli = cli_run(t_final=10.0, **flags)
    assert len(res) == len(cli["t"])
    compare(res, cli)


def test_custom_tables_through_aero_and_mass_table(fmu_path, cli_run, tmp_path):
    """A modified aerodynamic table (C_L^β halved) and a copy of the mass table,
    at paths with spaces, given to both the FMU and the CLI."""
    d = tmp_path / "my tables"
    d.mkdir()
    aero, mass = d / "aero half clb.csv", d / "mass copy.csv"
    lines = (Path(__file__).parent.parent / "data" / "aero.csv").read_text().splitlines()
    out = []
    for line in lines:
        if line.startswith("#") or line.startswith("mach"):
            out.append(line)
        else:
            cells = line.split(",")
            cells[5] = repr(float(cells[5]) * 0.5)
            out.append(",".join(cells))
    aero.write_text("\n".join(out) + "\n")
    mass.write_text((Path(__file__).parent.parent / "data" / "mass.csv").read_text())
    res = simulate_fmu(fmu_path, start_values={"aeroTable": str(aero), "massTable": str(mass)},
                       stop_time=10.0, output_interval=1e-3, output=OUTPUTS)
    cli = cli_run(t_final=10.0, aero=str(aero), mass=str(mass))
    compare(res, cli)
    default = cli_run(t_final=10.0)
    assert np.max(np.abs(res["beta"] - default["beta"])) > 1e-3  # the table was really used


def test_curved_path_equals_the_cli_and_a_constant_path_is_the_line(fmu_path, cli_run, tmp_path):
    """pathTable = the bundled path.csv against the CLI's --path data/path.csv;
    and a constant-angle table, with Windows line ends, against no table: the
    same numbers to the bit."""
    names = OUTPUTS + ["gamma", "kappa", "downrange"]
    res = simulate_fmu(fmu_path, start_values={"pathTable": "path.csv"}, stop_time=10.0,
                       output_interval=1e-3, output=names)
    cli = cli_run(t_final=10.0, path=str(Path(__file__).parent.parent / "data" / "path.csv"))
    compare(res, cli)
    for name in ["gamma", "kappa", "downrange"]:
        assert np.max(np.abs(res[name] - cli[name])) <= 1e-10 * np.max(np.abs(cli[name])), name
    assert np.min(res["kappa"]) < -3e-5
    flat = tmp_path / "flat.csv"
    theta = repr(float(np.radians(15.0)))
    flat.write_bytes(("s,theta\r\n" + "".join(f"{s},{theta}\r\n" for s in (0, 10, 20, 40000))).encode())
    a = simulate_fmu(fmu_path, start_values={"pathTable": str(flat)}, stop_time=5.0, output_interval=1e-3,
                     output=names)
    b = simulate_fmu(fmu_path, stop_time=5.0, output_interval=1e-3, output=names)
    for name in names:
        assert np.array_equal(a[name], b[name]), name


def test_communication_steps_of_varying_size(fmu_path, cli_run):
    """A hand-written master loop on FMU2Slave with steps cycling through 0.4,
    1, 2.5 and 4 ms (dt = 1 ms: the larger ones are split into equal internal
    steps). The internal grid is then not the CLI's uniform one, so the two
    agree to the method's discretization error, not to rounding: second order,
    about 2e-7 rad in α and 2e-6 rad in β at 1 ms (tests/convergence.rs); we
    allow 1e-6 and 1e-5, and 1e-5 m/s in V."""
    u = rocketsim.Unit(fmu_path, "varying")
    u.initialize(10.0)
    steps = [0.4e-3, 1e-3, 2.5e-3, 4e-3]
    t, k = 0.0, 0
    while t < 10.0 - 1e-12:
        h = min(steps[k % 4], 10.0 - t)
        u.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        k += 1
    alpha, beta, v = u.get("alpha", "beta", "V")
    u.close()
    cli = cli_run(t_final=10.0)
    assert abs(alpha - cli["alpha"][-1]) < 1e-6
    assert abs(beta - cli["beta"][-1]) < 1e-5
    assert abs(v - cli["V"][-1]) < 1e-5


def run_from(u, t0, t1, h):
    rows = []
    t = t0
    for k in range(int(round((t1 - t0) / h))):
        u.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        rows.append(u.get("alpha", "beta", "V", "x"))
    return np.array(rows)


def test_rollback_with_get_and_set_state(fmu_path):
    """Get the state at t = 1 s, step on to 2 s, set it back and step again:
    bit-identical outputs."""
    u = rocketsim.Unit(fmu_path, "rollback")
    u.initialize(25.0)
    run_from(u, 0.0, 1.0, 0.01)
    s = u.fmu.getFMUState()
    first = run_from(u, 1.0, 2.0, 0.01)
    u.fmu.setFMUState(s)
    again = run_from(u, 1.0, 2.0, 0.01)
    u.fmu.freeFMUState(s)
    u.close()
    assert np.array_equal(first, again)


RESTORE = """
import sys, numpy as np
sys.path.insert(0, {here!r})
import rocketsim
from test_fmu import run_from
u = rocketsim.Unit({fmu!r}, "fresh process")
s = u.fmu.deSerializeFMUstate(open({state!r}, "rb").read())
u.fmu.setFMUState(s)
np.save({out!r}, run_from(u, 1.0, 2.0, 0.01))
"""


def test_serialized_state_restores_in_a_fresh_process(fmu_path, tmp_path):
    u = rocketsim.Unit(fmu_path, "serialize")
    u.initialize(25.0)
    run_from(u, 0.0, 1.0, 0.01)
    s = u.fmu.getFMUState()
    (tmp_path / "state.bin").write_bytes(bytes(u.fmu.serializeFMUState(s)))
    here = run_from(u, 1.0, 2.0, 0.01)
    u.fmu.freeFMUState(s)
    u.close()
    script = RESTORE.format(here=str(Path(__file__).parent), fmu=fmu_path, state=str(tmp_path / "state.bin"),
                            out=str(tmp_path / "there.npy"))
    subprocess.run([sys.executable, "-c", script], check=True, cwd=tmp_path)
    assert np.array_equal(here, np.load(tmp_path / "there.npy"))


@pytest.mark.parametrize("thrust", THRUSTS)
def test_libcosimpy_agrees_with_fmpy(fmu_path, thrust):
    """The Open Simulation Platform's libcosim counts time in integer
    nanoseconds, fmpy in doubles: the communication points agree to rounding,
    so the outputs agree as with the CLI (1e-10 relative)."""
    ref = simulate_fmu(fmu_path, start_values={"T0": thrust}, stop_time=25.0, output_interval=1e-3,
                       output=["alpha", "beta", "V"])
    cos = rocketsim.run_cases_cosim(thrust)
    assert len(cos["time"]) == len(ref)
    for name in ["alpha", "beta", "V"]:
        # libcosim's observer reports the outputs before initialization at t = 0; compare from the first step.
        err = np.max(np.abs(cos[name][1:] - ref[name][1:])) / np.max(np.abs(ref[name]))
        assert err < 1e-10, f"{name}: {err:.2e}"


def test_cross_check_package_is_valid(tmp_path, cli_run):
    """The package (both FMI versions, every platform folder) passes fmpy's
    cross-check validation, and each variant's reference result is the CLI's
    run for its thrust (the start value comes from resources/startValues.txt)."""
    import cross_check
    from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
    for fmi in cross_check.PLATFORMS:
        cross_check.write(tmp_path, fmi)
    for model, thrust in cross_check.CASES.items():
        cli = cli_run(thrust=thrust)
        for fmi, platforms in cross_check.PLATFORMS.items():
            for platform in platforms:
                version = read_model_description(str(rocketsim.GUIDANCE)).version
                d = tmp_path / "fmus" / fmi / "cs" / platform / "rocket-guidance" / version / model
                assert validate_test_fmu(str(d)) == [], d
                assert read_model_description(str(d / f"{model}.fmu")).fmiVersion == fmi
                ref = np.genfromtxt(d / f"{model}_ref.csv", delimiter=",", names=True)
                assert np.max(np.abs(ref["beta"] - cli["beta"][::10])) < 1e-10 * np.max(np.abs(cli["beta"]))
    r = subprocess.run([sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_a_library_that_does_not_load_is_refused_and_the_harness_stays_where_it_was(tmp_path):
    """A unit whose binary is not a shared library: fmpy refuses it naming the
    file, and rocketsim.Unit puts the working directory back (fmpy leaves it in
    the unit's binaries/ folder when the load fails, and a later load in the
    same process would then fail on os.getcwd() once that folder is gone)."""
    bad = tmp_path / "Broken.fmu"
    with zipfile.ZipFile(rocketsim.GUIDANCE) as zi, zipfile.ZipFile(bad, "w") as zo:
        for item in zi.infolist():
            data = zi.read(item.filename)
            zo.writestr(item, b"not an ELF file" if item.filename.endswith(".so") else data)
    here = os.getcwd()
    with pytest.raises(Exception, match="Failed to load shared library .*RocketGuidance.so"):
        rocketsim.Unit(bad, "broken")
    assert os.getcwd() == here
