"""The installed package under test, and the project's command line to compare
it with (ROCKET_ROOT: the repository, set by python/test-wheel.sh)."""
import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(os.environ.get("ROCKET_ROOT", Path(__file__).resolve().parents[2]))
CLI = ROOT / "target" / "release" / "rocket-guidance"


def read_csv(path):
    """A CSV of the command line: every number reads back to its f64 bits."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.fixture(scope="session")
def cli(tmp_path_factory):
    assert CLI.exists(), f"{CLI} missing: cargo build --release"
    out = tmp_path_factory.mktemp("cli")
    runs = []

    def run(*args, check=True):
        path = out / f"run{len(runs)}.csv"
        runs.append(path)
        r = subprocess.run([str(CLI), *args, "--out", str(path)], capture_output=True, text=True)
        if check:
            assert r.returncode == 0, r.stderr
        return r, path
    return run


@pytest.fixture(scope="session")
def root():
    return ROOT


def pytest_report_header():
    import rocket_guidance
    return f"rocket_guidance {rocket_guidance.__version__} from {Path(rocket_guidance.__file__).parent}"
