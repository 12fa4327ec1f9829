"""The long calls: run_cases on every core with the same numbers as on one,
the progress reports, and Ctrl-C (SIGINT to a child interpreter) raising
KeyboardInterrupt promptly with nothing left running."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import rocket_guidance as rg


def test_run_cases_gives_the_same_bits_on_any_number_of_threads():
    s = rg.sample(48)
    one = rg.run_cases(s, threads=1)
    for threads in (2, 3, None):
        r = rg.run_cases(s, threads=threads)
        for k in ("case", "max_alpha", "max_beta", "max_beta_rate", "final_V", "valid"):
            assert np.array_equal(r[k], one[k], equal_nan=True), (threads, k)
        assert r["reason"] == one["reason"]
    for bad in (0, -1, 1.5, True):
        with pytest.raises(rg.ParameterError, match="threads"):
            rg.run_cases(s, threads=bad)


def test_progress_is_reported_and_ends_at_the_total():
    seen = []
    rg.run_cases(rg.sample(200), progress=lambda done, total: seen.append((done, total)))
    assert seen[-1] == (200, 200)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen) and all(t == 200 for _, t in seen)
    steps = []
    rg.closed_loop(t_final=1.0, progress=lambda k, n: steps.append((k, n)))
    assert steps == [(0, 100), (64, 100), (100, 100)]
    with pytest.raises(rg.ParameterError, match="progress"):
        rg.run_cases(rg.sample(2), progress="yes")


def test_a_failing_progress_function_stops_the_call_with_its_exception():
    def fail(done, total):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        rg.run_cases(rg.sample(400), progress=fail)


def test_the_plain_progress_line_appears_after_two_seconds(capsys):
    bar = rg._Plain(10, "case")
    bar(3, 10)
    bar.close()
    assert capsys.readouterr().err == ""
    bar.start -= 2.5
    bar(4, 10)
    bar.close()
    assert capsys.readouterr().err == "\r4/10 cases (40 %)\n"


CHILD = r"""
import sys, time
import rocket_guidance as rg
call = sys.argv[1]
work = {
    "run_cases": lambda: rg.run_cases(rg.sample(20000), progress=False),
    "simulate": lambda: rg.simulate(t_final=50.0, dt=2e-5),  # 2.5 million points, 2 s
    "closed_loop": lambda: rg.closed_loop(H=5e-5, t_final=50.0, progress=False),  # a million steps
}[call]
print("started", flush=True)
started = time.monotonic()
try:
    work()
    print("finished", time.monotonic() - started, flush=True)
except KeyboardInterrupt:
    print("interrupted", time.monotonic() - started, flush=True)
    cpu = time.process_time()
    time.sleep(0.5)
    print("cpu", time.process_time() - cpu, flush=True)
"""


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to a child is POSIX")
@pytest.mark.parametrize("call", ["run_cases", "simulate", "closed_loop"])
def test_ctrl_c_raises_keyboard_interrupt_promptly_and_stops_the_work(call):
    """SIGINT 0.3 s into a call that runs for seconds: the child raises
    KeyboardInterrupt, within 0.5 s of the signal on a quiet machine
    (bounded here by 5 s, far below the call's length: a shared machine),
    and uses no CPU after it (no worker left running)."""
    child = subprocess.Popen([sys.executable, "-c", CHILD, call], stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "started"
        time.sleep(0.3)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline().split()
        latency = time.monotonic() - sent
        cpu = child.stdout.readline().split()
    finally:
        child.kill()
        child.wait()
    assert line[0] == "interrupted", line
    print(f"{call}: KeyboardInterrupt {latency:.3f} s after SIGINT; CPU in the 0.5 s after it {float(cpu[1]):.3f} s")
    assert latency < 5.0
    assert cpu[0] == "cpu" and float(cpu[1]) < 0.1


def test_run_loop_cases_equals_loop_sweeps_cases_to_the_bit(tmp_path):
    """The real rocket's closed-loop study (data/real_flight.toml, the loop at
    3 rad/s): the package's cases are the CLI's cases.csv, every column, on
    any number of threads."""
    import csv
    from conftest import CLI, ROOT
    spec = ROOT / "data" / "real_flight.toml"
    out = tmp_path / "loop"
    subprocess.run([str(CLI), "loop-sweep", "--spec", str(spec), "--samples", "12", "--bandwidth", "3",
                    "--out", str(out)], check=True, capture_output=True)
    rows = list(csv.DictReader(open(out / "cases.csv")))
    for threads in (1, None):
        r = rg.run_loop_cases(rg.sample(12, spec), spec, lineBandwidth=3.0, threads=threads, progress=False)
        for k in ("max_deviation", "final_deviation", "max_beta"):
            assert r[k].tolist() == [float(row[k]) for row in rows], k
        assert r["saturated"].tolist() == [row["saturated"] == "1" for row in rows]
        assert r["valid"].tolist() == [row["valid"] == "1" for row in rows]
    assert r["max_deviation"].max() > 0.05  # a real rocket
    off = rg.run_loop_cases(rg.sample(3, spec), spec, line_feedback=False, progress=False)
    assert off["max_deviation"].min() > r["max_deviation"][:3].max()
    with pytest.raises(rg.ParameterError, match="lineDamping"):
        rg.run_loop_cases(rg.sample(1), lineDamping=-1.0)
