"""The dispersion study on a local Dask cluster with the wheel's run_cases
(fmu-test/dask_sweep.py, engine "wheel"): the native sweep's numbers, bit for
bit, and no case lost or doubled when a worker dies mid-study."""
import importlib.util
import subprocess

import pytest

from conftest import CLI, ROOT, read_csv

spec = importlib.util.spec_from_file_location("dask_sweep", ROOT / "fmu-test" / "dask_sweep.py")
dask_sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dask_sweep)

N = 120


@pytest.fixture(scope="module")
def native(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    subprocess.run([str(CLI), "sweep", "--samples", str(N), "--out", str(out), "--threads", "2"],
                   check=True, capture_output=True)
    return out


def rows(path):
    header, rows = read_csv(path)
    return header, {int(r[0]): [float(v) for v in r[1:-2]] + r[-2:] for r in rows}


def same_as_native(native, dask_csv):
    h1, a = rows(native / "cases.csv")
    h2, b = rows(dask_csv)
    assert h1 == h2
    assert sorted(b) == list(range(N)), "every case once"
    for k in a:
        # Floats compared as floats (NaN for infeasible cases), valid and reason as text.
        x, y = a[k], b[k]
        assert [repr(v) for v in x[:-2]] == [repr(v) for v in y[:-2]] and x[-2:] == y[-2:], (k, x, y)


def test_the_wheel_on_dask_gives_the_native_sweeps_numbers(native, tmp_path):
    out = tmp_path / "dask_cases.csv"
    f = dask_sweep.run(native / "samples.csv", out, workers=2, batch=25, quiet=True, engine="wheel")
    assert f["engine"] == "wheel" and f["cases"] == N and f["workers"] == 2
    same_as_native(native, out)


def test_a_worker_that_dies_mid_study_loses_no_case(native, tmp_path):
    marker = tmp_path / "died"
    out = tmp_path / "dask_cases.csv"
    dask_sweep.run(native / "samples.csv", out, workers=2, batch=20, quiet=True, engine="wheel",
                   die_once=(2, str(marker)))
    assert marker.exists(), "the fault was injected"
    same_as_native(native, out)
