"""rocket_guidance as installed from its wheel: each function against the
command line it stands for, bit for bit, and every refusal with its message."""
import concurrent.futures
import os
import pydoc
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

import rocket_guidance as rg
from conftest import ROOT, read_csv


def test_the_package_is_the_installed_wheel_not_the_source_tree():
    here = Path(rg.__file__).resolve()
    assert Path(sys.prefix).resolve() in here.parents, here
    assert ROOT / "python" not in here.parents
    assert rg._native.__file__.endswith(".abi3.so")


def as_columns(path):
    header, rows = read_csv(path)
    return {name: np.array([float(r[i]) for r in rows]) for i, name in enumerate(header)}


def same_bits(a, b):
    assert list(a) == list(b)
    for name in a:
        assert a[name].shape == b[name].shape, name
        assert np.array_equal(a[name].astype(np.float64), b[name].astype(np.float64)), name


@pytest.mark.parametrize("flags, kwargs", [
    ([], {}),
    (["--thrust", "50000"], {"T0": 50000.0}),
    (["--thrust", "100000"], {"T0": 100000}),
    (["--atmosphere", "isa76", "--thrust", "40000", "--t-final", "20"],
     {"atmosphere": "isa76", "T0": 40000.0, "t_final": 20}),
    (["--theta-deg", "-30", "--h0", "9000", "--t-final", "10"],
     {"theta": np.radians(-30.0), "h0": 9000.0, "t_final": 10.0}),
])
def test_simulate_equals_the_command_line_to_the_bit(cli, flags, kwargs):
    _, path = cli("simulate", *flags)
    r = rg.simulate(**kwargs)
    assert r["iterations"].dtype == np.int64
    same_bits(r, as_columns(path))
    assert tuple(r) == rg.COLUMNS


def test_simulate_with_table_files_equals_the_command_line(cli, tmp_path):
    aero, mass, path = (ROOT / "data" / f for f in ["aero.csv", "mass.csv", "path.csv"])
    _, out = cli("simulate", "--aero", str(aero), "--mass", str(mass), "--path", str(path), "--t-final", "8")
    r = rg.simulate(aeroTable=aero, massTable=str(mass), pathTable=path, t_final=8.0)
    same_bits(r, as_columns(out))
    assert np.max(np.abs(r["kappa"])) > 0  # the curved path was flown


def test_threads_calling_simulate_at_once_give_the_serial_results():
    thrusts = [23000.0, 35000.0, 50000.0, 75000.0, 100000.0, 60000.0]
    serial = [rg.simulate(T0=t, t_final=5.0) for t in thrusts]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda t: rg.simulate(T0=t, t_final=5.0), thrusts))
    for a, b in zip(serial, parallel):
        same_bits(a, b)


@pytest.mark.parametrize("kwargs, parameter, words", [
    ({"T00": 1.0}, "T00", ["'T00' is not a parameter", "T0", "t_final"]),
    ({"m0": -1.0}, "m0", ["m0", "m0 > 0"]),
    ({"m_f": 700.0}, "m_f", ["m_f", "m_f <= m0"]),
    ({"theta": 2.0}, "theta", ["theta"]),
    ({"dt": float("nan")}, "dt", ["dt"]),
    ({"T0": "a lot"}, "T0", ["T0 = 'a lot'", "number"]),
    ({"t_final": 0.0}, "t_final", ["t_final = 0", "> 0"]),
    ({"atmosphere": "mars"}, "atmosphere", ["'mars'", "paper or isa76"]),
])
def test_a_bad_parameter_raises_parameter_error_naming_it(kwargs, parameter, words):
    with pytest.raises(rg.ParameterError) as e:
        rg.simulate(**kwargs)
    assert e.value.parameter == parameter
    assert isinstance(e.value, ValueError)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


@pytest.mark.parametrize("value", [float("nan"), float("inf")])
def test_every_parameter_refuses_a_non_finite_value_by_name(value):
    for p in rg.PARAMETERS:
        if p["kind"] != "real":
            continue
        with pytest.raises(rg.ParameterError) as e:
            rg.simulate(**{p["name"]: value}, t_final=0.01)
        assert e.value.parameter == p["name"] and p["name"] in str(e.value), (p["name"], str(e.value))


def test_a_bad_table_raises_table_error_with_file_line_and_column(tmp_path):
    lines = (ROOT / "data" / "aero.csv").read_text().splitlines()
    header = next(i for i, l in enumerate(lines) if l.startswith("mach"))
    cells = lines[header + 3].split(",")
    cells[4] = "oops"
    lines[header + 3] = ",".join(cells)
    bad = tmp_path / "bad aero.csv"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(rg.TableError) as e:
        rg.simulate(aeroTable=bad)
    assert e.value.file == str(bad) and e.value.line == header + 4 and e.value.column == "CLa"
    assert "oops" in e.value.problem and f"line {header + 4}" in str(e.value)
    with pytest.raises(rg.TableError) as e:
        rg.simulate(massTable=tmp_path / "missing.csv")
    assert e.value.file.endswith("missing.csv") and e.value.line is None
    short = tmp_path / "path.csv"
    short.write_text("s,theta\n0,0.2\n100,0.2\n")
    with pytest.raises(rg.TableError) as e:
        rg.simulate(pathTable=short)
    assert e.value.file == str(short) and "rows" in str(e.value)


def test_a_solver_failure_raises_with_time_reason_and_the_partial_solution(cli):
    flags = ["--v0", "280", "--h0", "12000", "--dt", "0.002"]
    r, path = cli("simulate", *flags, check=False)
    assert r.returncode == 1
    with pytest.raises(rg.SolverError) as e:
        rg.simulate(V0=280.0, h0=12000.0, dt=0.002)
    assert 19.0 < e.value.time < 19.3 and "validity range" in e.value.reason
    assert f"t = {e.value.time}" in str(e.value)
    same_bits(e.value.partial, as_columns(path))


def test_sample_and_run_cases_equal_the_native_sweep(root, tmp_path):
    import subprocess
    out = tmp_path / "sweep"
    subprocess.run([str(root / "target" / "release" / "rocket-guidance"), "sweep", "--samples", "40",
                    "--out", str(out), "--threads", "2"], check=True, capture_output=True)
    header, rows = read_csv(out / "samples.csv")
    s = rg.sample(40)
    assert list(s) == header
    for i, name in enumerate(header):
        assert np.array_equal(s[name], np.array([float(r[i]) for r in rows])), name
    header, rows = read_csv(out / "cases.csv")
    # Two blocks, in reverse order: a block is any subset of the cases.
    blocks = [{k: v[20:] for k, v in s.items()}, {k: v[:20] for k, v in s.items()}]
    got = [rg.run_cases(b) for b in blocks]
    merged = {k: np.concatenate([got[1][k], got[0][k]]) for k in ["case", "max_alpha", "max_beta",
                                                                   "max_beta_rate", "final_V", "valid"]}
    reasons = got[1]["reason"] + got[0]["reason"]
    assert np.array_equal(merged["case"], np.arange(40))
    for name in ["max_alpha", "max_beta", "max_beta_rate", "final_V"]:
        want = np.array([float(r[header.index(name)]) for r in rows])
        assert np.array_equal(merged[name], want, equal_nan=True), name
    assert [int(v) for v in merged["valid"]] == [int(r[header.index("valid")]) for r in rows]
    assert reasons == [r[header.index("reason")] for r in rows]


def test_run_cases_refusals():
    s = rg.sample(3)
    with pytest.raises(rg.ParameterError) as e:
        rg.run_cases({"case": [0], "wind": [1.0]})
    assert e.value.parameter == "wind"
    with pytest.raises(rg.SpecError) as e:
        rg.run_cases(s, spec="seed = 1\n[quantities.T0]\ndist = 'cauchy'\n")
    assert "cauchy" in str(e.value)
    with pytest.raises(ValueError, match="differ in length"):
        rg.run_cases({"T0": [1.0, 2.0], "t_a": [3.0]})


def test_help_lists_every_parameter_with_its_unit():
    text = pydoc.render_doc(rg.simulate)
    reals = [p for p in rg.PARAMETERS if p["kind"] == "real"]
    assert len(reals) == 24
    for p in reals:
        assert f"{p['name']}: {p['unit']}" in text, p["name"]
        assert f"{p['name']}={p['default']!r}" in text, p["name"]
    for arg in ["atmosphere", "aeroTable", "massTable", "pathTable", "windTable", "thrustTable", "t_final"]:
        assert f"{arg}:" in text, arg
        assert f"{arg}=" in text, arg
    assert "theta: rad, shown in deg" in text


def test_the_stubs_list_what_the_package_has():
    stub = (Path(rg.__file__).parent / "__init__.pyi").read_text()
    for p in rg.PARAMETERS:
        if p["kind"] == "real":
            assert f"    {p['name']}: float = ...," in stub, p["name"]
    for name in rg.__all__:
        assert name in stub, name


def test_the_wheels_fmus_are_valid_and_fly(tmp_path):
    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu
    for unit in ["RocketGuidance", "RocketPlant"]:
        p = rg.fmu_path(unit)
        assert Path(p).is_file() and Path(rg.__file__).parent in Path(p).parents
        assert validate_fmu(p) == []
    r = simulate_fmu(rg.fmu_path(), start_values={"T0": 50000.0}, stop_time=1.0, output_interval=1e-3,
                     output=["beta"])
    lib = rg.simulate(T0=50000.0, t_final=1.0)
    assert abs(r["beta"][-1] - lib["beta"][-1]) < 1e-12
    with pytest.raises(ValueError, match="RocketGuidance, RocketPlant"):
        rg.fmu_path("NullUnit")
    for unit in ["RocketGuidance", "RocketPlant"]:
        p = rg.fmu_path(unit, fmi_version="3.0")
        assert Path(p).parent.name == "fmi3" and validate_fmu(p) == []
        assert read_model_description(p).fmiVersion == "3.0"
    with pytest.raises(ValueError, match="'2.0' or '3.0'"):
        rg.fmu_path("RocketPlant", fmi_version="1.0")


@pytest.mark.parametrize("call", [rg.simulate, rg.closed_loop])
def test_the_old_table_keywords_are_refused_with_the_new_name(call):
    for old, new in [("aero", "aeroTable"), ("mass", "massTable"), ("path", "pathTable"), ("wind", "windTable"),
                     ("thrust_table", "thrustTable")]:
        with pytest.raises(rg.ParameterError) as e:
            call(**{old: "x.csv"})
        assert e.value.parameter == old and f"'{new}'" in str(e.value), str(e.value)
    with pytest.raises(rg.ParameterError, match="'massTable'"):
        rg.run_cases(rg.sample(1), mass="x.csv")


def test_the_example_runs_as_a_script(tmp_path):
    """examples/python_tour.py: beta(t) for three thrusts drawn, the FMU through
    fmpy from fmu_path, a 1 000-case study on a local cluster."""
    import subprocess
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "python_tour.py"), str(tmp_path)],
                       capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "beta.png").stat().st_size > 10_000
    assert "RocketGuidance.fmu: beta(25 s)" in r.stdout and "1000 cases" in r.stdout, r.stdout
    text = (ROOT / "examples" / "python_tour.py").read_text()
    assert text.count("# %%") >= 6


def test_the_version_is_the_workspaces():
    import importlib.metadata
    import re
    text = (ROOT / "Cargo.toml").read_text()
    version = re.search(r'\[workspace\.package\]\s*\nversion = "([^"]+)"', text).group(1)
    assert rg.__version__ == version == importlib.metadata.version("rocket-guidance")
    wheel = importlib.metadata.distribution("rocket-guidance").read_text("WHEEL")
    assert "Tag: cp39-abi3-manylinux2014_x86_64" in wheel, wheel


def test_the_readmes_python_example_runs():
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## The Python package"):]
    code = section[section.index("```python\n") + 10:section.index("```\n", section.index("```python\n") + 10)]
    assert "rg.simulate(" in code and "rg.run_cases(" in code and "rg.fmu_path(" in code
    exec(compile(code, "README.md", "exec"), {})


def test_the_committed_stub_is_the_generators_output_for_the_installed_package():
    r = subprocess.run([sys.executable, str(ROOT / "python" / "generate_stub.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
