"""Shared fixtures: the packaged FMU and the CLI's results for the same runs.

The FMU (target/fmu/RocketGuidance.fmu) and the release CLI are built by the
README's test command (scripts/test-all.sh) before pytest runs.
"""
import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
FMU = ROOT / "target" / "fmu" / "RocketGuidance.fmu"
CLI = ROOT / "target" / "release" / "rocket-guidance"
THRUSTS = [23000.0, 50000.0, 100000.0]


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.exists(), f"{FMU} missing: run `cargo xtask fmu`"
    return str(FMU)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.fixture(scope="session")
def cli_run(tmp_path_factory):
    """Runs `rocket-guidance simulate` with the given flags; returns its columns."""
    assert CLI.exists(), f"{CLI} missing: run `cargo build --release`"
    out = tmp_path_factory.mktemp("cli")
    cache = {}

    def run(**flags):
        key = tuple(sorted(flags.items()))
        if key not in cache:
            path = out / f"run{len(cache)}.csv"
            args = [str(CLI), "simulate", "--out", str(path)]
            for k, v in flags.items():
                args += [f"--{k.replace('_', '-')}", str(v)]
            subprocess.run(args, check=True, capture_output=True)
            cache[key] = read_csv(path)
        return cache[key]

    return run


@pytest.fixture(autouse=True)
def the_working_directory_is_left_as_it_was():
    """Each test leaves the process's working directory where it found it.
    fmpy changes it while it loads a unit's library; a test that loads units
    from several threads at once, or one whose load fails, can leave it in an
    extracted FMU's folder that is then deleted, and every later test that
    loads a unit fails on os.getcwd(). This names the test that did it."""
    before = os.getcwd()
    yield
    try:
        after = os.getcwd()
    except FileNotFoundError:
        after = "a deleted folder"
    if after != before:
        os.chdir(before)
        pytest.fail(f"the test left the working directory at {after}, not {before}")


def pytest_runtest_logreport(report):
    """A failure's reason printed when it happens, not only in the summary at
    the end: a later crash of the process (a foreign library's segfault) would
    take the summary with it, and CI shows only the tail of the output."""
    if report.failed:
        lines = str(report.longrepr).strip().splitlines()
        print(f"\n[{report.when} failed] {report.nodeid}\n  " + "\n  ".join(lines[-12:]), flush=True)
