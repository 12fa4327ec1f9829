"""rocket_guidance: the command law of a canard rocket that keeps it on a given
path (A. Codoban's method), from Python.

    import rocket_guidance as rg
    r = rg.simulate(T0=50000.0)              # the paper's example at 50 kN
    r["beta"]                                 # the command, rad, at r["t"]
    rg.fmu_path("RocketGuidance")             # the FMI 2.0 unit, for fmpy
    s = rg.closed_loop(H=0.01, plant=dict(servoFrequency=15.0))
    s["deviation"]                            # the plant off the line, m

* ``simulate(**parameters)``: one run, as ``rocket-guidance simulate``.
* ``closed_loop(H, ..., plant=dict(...), **guidance)``: RocketGuidance
  flying RocketPlant (the two units' models under a fixed-step master).
* ``sample(n, spec)`` and ``run_cases(samples, spec)``: a dispersion study's
  cases, as ``rocket-guidance sweep``, with the interpreter released;
  ``run_loop_cases`` the closed loop's, as ``rocket-guidance loop-sweep``.
* ``fmu_path(name, fmi_version)``: the FMUs shipped in the package;
  ``parameterize_fmu`` a copy with other start values, ``write_ssp`` the
  closed loop as an SSP package for FMI tools.

Units are SI and angles radians, as in the FMUs; the parameter names are the
FMU variables'. Errors are the exceptions of ``rocket_guidance.errors``.
"""
import inspect
import os
import sys
import time
from pathlib import Path

import numpy as np

from . import _native
from .errors import Error, ParameterError, SolverError, SpecError, TableError

__all__ = ["simulate", "closed_loop", "sample", "run_cases", "run_loop_cases", "fmu_path", "parameterize_fmu", "write_ssp",
           "PARAMETERS", "COLUMNS", "LOOP_COLUMNS",
           "Error", "ParameterError", "TableError", "SpecError", "SolverError"]
__version__ = _native.__version__

#: The registry's parameters: a dict each (name, kind, unit, default, description, ...).
PARAMETERS = tuple(_native.registry())
_REAL = {p["name"]: p for p in PARAMETERS if p["kind"] == "real"}
_TABLES = [p["name"] for p in PARAMETERS if p["kind"] == "table"]
_UNITS = ["RocketGuidance", "RocketPlant"]
#: The keywords of 0.1.0 that are now named as the FMU variables.
_RENAMED = {"aero": "aeroTable", "mass": "massTable", "path": "pathTable", "wind": "windTable",
            "thrust_table": "thrustTable"}


def _refuse_renamed(call, names):
    for old in names:
        if old in _RENAMED:
            raise ParameterError(old, f"{call}: '{old}' is now '{_RENAMED[old]}' (the FMU variable's name)")


def _columns(names, data, n):
    a = np.frombuffer(data, dtype=np.float64).reshape(len(names), n) if n else np.empty((len(names), 0))
    out = {name: a[i] for i, name in enumerate(names)}
    if "iterations" in out:
        out["iterations"] = out["iterations"].astype(np.int64)
    return out


def _path(p):
    return None if p is None else os.fspath(p)


def simulate(*, t_final=25.0, atmosphere="paper", **parameters):
    _refuse_renamed("simulate", parameters)
    files = {name: _path(parameters.pop(name)) for name in _TABLES if name in parameters}
    reals = []
    for name, value in parameters.items():
        if name not in _REAL:
            known = ", ".join([*_REAL, "atmosphere", *_TABLES, "t_final"])
            raise ParameterError(name, f"'{name}' is not a parameter (the parameters: {known})")
        try:
            reals.append((name, float(value)))
        except (TypeError, ValueError):
            raise ParameterError(name, f"{name} = {value!r}: expected a number") from None
    try:
        t_final = float(t_final)
    except (TypeError, ValueError):
        raise ParameterError("t_final", f"t_final = {t_final!r}: expected a number") from None
    names, data, n, failure = _native.simulate(reals, atmosphere, *(files.get(t) for t in _TABLES), t_final)
    result = _columns(names, data, n)
    if failure is not None:
        raise SolverError(failure[0], failure[1], result)
    return result


def _interactive():
    """Whether a person is likely watching: stderr is a terminal, or this
    is a Jupyter kernel."""
    try:
        if sys.stderr is not None and sys.stderr.isatty():
            return True
    except (AttributeError, ValueError):
        pass
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None and hasattr(ipython, "get_ipython") else None
    return type(shell).__name__ == "ZMQInteractiveShell"


class _Plain:
    """A progress line on stderr, from the call's second second on."""

    def __init__(self, total, unit):
        self.total, self.unit, self.start, self.shown = total, unit, time.monotonic(), False

    def __call__(self, done, total):
        if not self.shown and time.monotonic() - self.start < 2.0:
            return
        self.shown = True
        sys.stderr.write(f"\r{done}/{total} {self.unit}s ({100.0 * done / max(total, 1):.0f} %)")
        sys.stderr.flush()

    def close(self):
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _progress(progress, total, unit):
    """What the native call reports to, ``f(done, total)`` or None, and what
    closes it. ``progress``: None (on when a person is likely watching),
    True, False, or a function called as ``progress(done, total)``. On:
    tqdm's bar if tqdm is installed (shown after 2 s), else a plain line."""
    if progress is None:
        progress = _interactive()
    if progress is False:
        return None, lambda: None
    if progress is not True:
        if not callable(progress):
            raise ParameterError("progress", f"progress = {progress!r}: expected None, True, False or a function")
        return progress, lambda: None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        plain = _Plain(total, unit)
        return plain, plain.close
    bar = tqdm(total=total, unit=unit, delay=2.0)

    def update(done, _total):
        bar.update(done - bar.n)
    return update, bar.close


def _spec_text(spec):
    """A spec: None (the default study), TOML text, or a file's path."""
    if spec is None:
        return None
    if isinstance(spec, os.PathLike) or (isinstance(spec, str) and "\n" not in spec and os.path.isfile(spec)):
        return Path(spec).read_text()
    return spec


def sample(n, spec=None):
    """The sample set of ``n`` cases of ``spec`` (None: the default study,
    data/dispersion.toml of the project; TOML text; or a file): a dict of
    arrays, ``case`` and one per quantity, the cases ``rocket-guidance sweep``
    runs."""
    names, data = _native.sample(_spec_text(spec), int(n))
    out = {"case": np.arange(int(n))}
    out.update(_columns(names, data, int(n)))
    return out


def run_cases(samples, spec=None, *, aeroTable=None, massTable=None, threads=None, progress=None, **renamed):
    """Runs dispersion cases, as ``rocket-guidance sweep`` does: on a pool of
    ``threads`` workers (None: one per core, as the command line's; 1: on one
    thread, as a Dask worker's block), the interpreter released. The results
    are the same to the bit whatever the number of threads. ``progress``:
    None (a bar when stderr is a terminal or in a notebook: tqdm's if tqdm
    is installed, shown after 2 s), True, False, or a function called as
    ``progress(done, total)`` every 50 ms. Ctrl-C stops the workers between
    two cases and raises KeyboardInterrupt.

    ``samples``: a dict of equal-length arrays, one per quantity of ``spec``,
    and optionally ``case`` (the indices; default 0, 1, ...), as ``sample``
    returns. Returns a dict: ``case``, ``max_alpha``, ``max_beta`` (rad),
    ``max_beta_rate`` (rad/s), ``final_V`` (m/s), ``valid`` (bool) and
    ``reason`` (a list of str, "" for a valid case): the native sweep's
    cases.csv columns, bit for bit. ``aeroTable``, ``massTable``: the
    tables' files (default: the bundled ones)."""
    _refuse_renamed("run_cases", renamed)
    if renamed:
        raise TypeError(f"run_cases() got an unexpected keyword argument '{next(iter(renamed))}'")
    names, cases, values, n = _block("run_cases", samples, threads)
    report, close = _progress(progress, n, "case")
    try:
        data, reasons = _native.run_cases(names, cases.tolist(), values, _spec_text(spec), _path(aeroTable),
                                          _path(massTable), threads, report)
    finally:
        close()
    out = {"case": cases}
    out.update(_columns(["max_alpha", "max_beta", "max_beta_rate", "final_V"], data, n))
    out["valid"] = np.array([r == "" for r in reasons], dtype=bool)
    out["reason"] = list(reasons)
    return out


def _block(call, samples, threads):
    """A block of cases as the native calls take it: the quantities' names,
    the indices, the values case after case, the count."""
    names = [k for k in samples if k != "case"]
    columns = [np.asarray(samples[k], dtype=np.float64) for k in names]
    n = len(columns[0]) if columns else len(samples.get("case", []))
    if any(len(c) != n for c in columns):
        raise ValueError(f"{call}: the sample columns differ in length")
    cases = np.asarray(samples["case"], dtype=np.int64) if "case" in samples else np.arange(n)
    values = np.column_stack(columns).ravel().tolist() if columns else []
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
        raise ParameterError("threads", f"threads = {threads!r}: expected None (one per core) or a count >= 1")
    return names, cases, values, n


def run_loop_cases(samples, spec=None, *, H=0.01, line_feedback=True, lineBandwidth=2.0, lineDamping=0.7,
                   lineIntegral=2.0 / 3.0, threads=None, progress=None):
    """Runs closed-loop dispersion cases, as ``rocket-guidance loop-sweep``
    does: each case's rocket (RocketPlant's equations, the spec's values
    and the real rocket's departures: thrustScale, the launch errors, the
    servo, windScale, a gust) flown by the nominal law with its loop on the
    measured deviation (``line_feedback``, ``lineBandwidth``, ``lineDamping``,
    ``lineIntegral``: RocketGuidance's), under a Jacobi master of step ``H``
    holding ``beta_hold``. ``samples`` as ``sample`` returns them (of the
    same spec: None is data/dispersion.toml; data/real_flight.toml is the
    real rocket's study); ``threads`` and ``progress`` as ``run_cases``'s;
    Ctrl-C stops it. Returns a dict: ``case``, ``max_deviation``,
    ``final_deviation`` (m), ``max_beta`` (rad), ``saturated``, ``valid``
    (bool) and ``reason``: loop-sweep's cases.csv columns, bit for bit."""
    names, cases, values, n = _block("run_loop_cases", samples, threads)
    design = (float(lineBandwidth), float(lineDamping), float(lineIntegral)) if line_feedback else None
    report, close = _progress(progress, n, "case")
    try:
        data, saturated, reasons = _native.run_loop_cases(names, cases.tolist(), values, _spec_text(spec),
                                                          float(H), design, threads, report)
    finally:
        close()
    out = {"case": cases}
    out.update(_columns(["max_deviation", "final_deviation", "max_beta"], data, n))
    out["saturated"] = np.array(saturated, dtype=bool)
    out["valid"] = np.array([r == "" for r in reasons], dtype=bool)
    out["reason"] = list(reasons)
    return out


def fmu_path(name="RocketGuidance", fmi_version="2.0"):
    """The path of an FMU shipped in the package: ``RocketGuidance`` or
    ``RocketPlant``, Co-Simulation, FMI ``"2.0"`` (linux64, win64) or
    ``"3.0"`` (x86_64-linux, x86_64-windows, aarch64-linux)."""
    if name not in _UNITS:
        raise ValueError(f"fmu_path: '{name}' is not a unit of the package ({', '.join(_UNITS)})")
    folders = {"2.0": "fmus", "3.0": "fmus/fmi3"}
    if fmi_version not in folders:
        raise ValueError(f"fmu_path: fmi_version = {fmi_version!r}: expected '2.0' or '3.0'")
    p = Path(__file__).resolve().parent / folders[fmi_version] / f"{name}.fmu"
    if not p.is_file():
        raise FileNotFoundError(f"{p}: this installation has no FMUs (built without `cargo xtask fmu`?)")
    return str(p)


def _inputs(inputs, n, H):
    """Time-varying inputs: name -> a value per communication point (an
    array of at least n) or a function of t called at t_k = k H."""
    out = []
    for name, v in (inputs or {}).items():
        if callable(v):
            values = [float(v(k * H)) for k in range(n)]
        else:
            values = np.asarray(v, dtype=np.float64).ravel().tolist()
        out.append((name, values))
    return out


def closed_loop(*, H=0.01, t_final=25.0, connect="beta_hold", state_source="measured", line_feedback=True,
                plant=None, guidance_inputs=None, plant_inputs=None, progress=None, **guidance):
    """RocketGuidance flying RocketPlant: the two units' models (the code of
    the FMUs) under a fixed-step Jacobi master of step ``H`` to ``t_final``,
    as an FMI master runs the two FMUs (the same numbers as the FMUs under
    fmpy; ``write_ssp`` is the same system for FMI tools).

    At each communication point t_k = k H the guidance's ``connect``
    (``"beta_hold"``, the mean command over the coming step, or ``"beta"``)
    goes to the plant's ``beta``; the plant's ``x``, ``V``, ``deviation``,
    ``gamma`` to the guidance's ``x_in``, ``V_in``, ``deviation_in``,
    ``gamma_in``; then both step.

    * ``**guidance``: RocketGuidance's start values, named as its variables
      (``T0``, ``windTable``, ``canardLimit``, ``lineBandwidth``, ...). Those
      RocketPlant also has (the rocket, the tables, the wind, the servo) go
      to it too: the same rocket, the wind and the servo known to both.
    * ``plant``: RocketPlant's own start values (they win): the real rocket
      (``thrustScale``, ``gammaError0``, ``servoFrequency``, ``windTable``,
      ...).
    * ``state_source``: ``"measured"`` (x and V from the plant) or
      ``"internal"``; ``line_feedback``: the loop on the deviation, on or off
      (the guidance's ``stateSource`` and ``lineFeedback``).
    * ``guidance_inputs``, ``plant_inputs``: inputs that change over time, a
      dict of name to an array (a value per communication point, held over
      its step) or a function of t (a gust into the plant's ``w_z``, say).
    * ``progress``: None (a bar when stderr is a terminal or in a notebook,
      shown after 2 s), True, False, or a function called as
      ``progress(k, n)`` every 64 steps.

    Returns a dict of arrays at t_k: ``t``, ``deviation`` (m), ``beta``
    (the guidance's command at t_k), ``command`` (what the plant was given
    for the step from t_k; NaN at the end), ``beta_actual`` (the deflection
    the plant's servo flies), ``alpha`` (the plant's incidence to the air),
    ``V``, ``x``, ``gamma`` (rad) and ``saturated`` (bool); the units'
    warnings are issued as RuntimeWarning. Raises ParameterError naming the
    variable a unit does not have or refuses, and SolverError (with the
    points before it as ``partial``) if a step fails. Ctrl-C stops it
    (KeyboardInterrupt)."""
    _refuse_renamed("closed_loop", [*guidance, *(plant or {})])
    for name, keyword in (("stateSource", "state_source"), ("lineFeedback", "line_feedback")):
        if name in guidance:
            raise ParameterError(name, f"closed_loop: give {name} as {keyword}=")
    try:
        H, t_final = float(H), float(t_final)
    except (TypeError, ValueError):
        raise ParameterError("H", f"closed_loop: H = {H!r}, t_final = {t_final!r}: expected numbers") from None
    n = int(round(t_final / H)) if H > 0 and np.isfinite(t_final / H) else 0
    if not isinstance(line_feedback, bool):
        raise ParameterError("line_feedback", f"line_feedback = {line_feedback!r}: expected True or False")
    start = {"stateSource": state_source, "lineFeedback": "on" if line_feedback else "off", **guidance}
    files = set(_TABLES)
    g = [(k, _path(v) if k in files else v) for k, v in start.items()]
    p = [(k, _path(v) if k in files else v) for k, v in (plant or {}).items()]
    report, close = _progress(progress, n, "step")
    try:
        data, rows, warned, failure = _native.closed_loop(
            H, t_final, connect, g, p, _inputs(guidance_inputs, n, H), _inputs(plant_inputs, n, H), report)
        if report is not None and failure is None:
            report(n, n)
    finally:
        close()
    out = _columns(LOOP_COLUMNS, data, rows)
    out["saturated"] = out["saturated"].astype(bool)
    import warnings
    for w in warned:
        warnings.warn(w, RuntimeWarning, stacklevel=2)
    if failure is not None:
        kind, unit, time, message = failure
        if kind == "initialization":
            raise ParameterError(unit, f"{unit}: {message}")
        raise SolverError(time, f"{unit}: {message}", out)
    return out


def _unit_text(p):
    u = p["unit"]
    if p.get("display"):
        shown, _ = p["display"]
        return f"{u}, shown in {shown}" if shown != u else u
    return u


def _simulate_doc():
    lines = [
        "One run of the paper's method, as ``rocket-guidance simulate``.",
        "",
        "Every argument is keyword-only; a parameter not given keeps its default",
        "(the paper's example at T0 = 23 000 N), bit for bit the command line's.",
        "Returns a dict of NumPy arrays, one per column of the command line's CSV:",
        "    " + ", ".join(COLUMNS),
        "(SI units, radians; one row per internal step). Raises ParameterError",
        "naming the parameter, TableError naming the file, line and column, and",
        "SolverError with the time, the reason and the partial solution. Ctrl-C",
        "stops it within a few milliseconds (KeyboardInterrupt).",
        "",
        "Parameters (name: unit, default; what it is):",
    ]
    for p in PARAMETERS:
        if p["kind"] == "real":
            lines.append(f"    {p['name']}: {_unit_text(p)}, default {p['default']!r}; {p['description']}")
    lines += [
        "    atmosphere: 'paper' or 'isa76', default 'paper'; " + next(
            p["description"] for p in PARAMETERS if p["name"] == "atmosphere"),
        "    the tables' files (str or path; default: the bundled tables, the straight line, still air,",
        "    the thrust law of T0, t_a and t_tr):",
    ]
    for p in PARAMETERS:
        if p["kind"] == "table":
            lines.append(f"        {p['name']}: {p['description']}")
    lines.append("    t_final: s, default 25.0; the end time")
    return "\n".join(lines)


from .ssp import parameterize_fmu, write_ssp  # noqa: E402 (they use the functions above)

#: The columns of a run (the command line's CSV header).
COLUMNS = tuple(_native.COLUMNS)
#: The arrays ``closed_loop`` returns.
LOOP_COLUMNS = tuple(_native.LOOP_COLUMNS)
simulate.__doc__ = _simulate_doc()
simulate.__signature__ = inspect.Signature(
    [inspect.Parameter(n, inspect.Parameter.KEYWORD_ONLY, default=p["default"]) for n, p in _REAL.items()]
    + [inspect.Parameter(n, inspect.Parameter.KEYWORD_ONLY, default=d)
       for n, d in [("atmosphere", "paper"), *((t, None) for t in _TABLES), ("t_final", 25.0)]])
