"""rocket_guidance: the command law of a canard rocket that keeps it on a given
path (A. Codoban's method), from Python.

    import rocket_guidance as rg
    r = rg.simulate(T0=50000.0)              # the paper's example at 50 kN
    r["beta"]                                 # the command, rad, at r["t"]
    rg.fmu_path("RocketGuidance")             # the FMI 2.0 unit, for fmpy

* ``simulate(**parameters)``: one run, as ``rocket-guidance simulate``.
* ``sample(n, spec)`` and ``run_cases(samples, spec)``: a dispersion study's
  cases, as ``rocket-guidance sweep``, with the interpreter released.
* ``fmu_path(name)``: the FMUs shipped in the package.

Units are SI and angles radians, as in the FMUs; the parameter names are the
FMU variables'. Errors are the exceptions of ``rocket_guidance.errors``.
"""
import inspect
import os
from pathlib import Path

import numpy as np

from . import _native
from .errors import Error, ParameterError, SolverError, SpecError, TableError

__all__ = ["simulate", "sample", "run_cases", "fmu_path", "PARAMETERS", "COLUMNS",
           "Error", "ParameterError", "TableError", "SpecError", "SolverError"]
__version__ = _native.__version__

#: The registry's parameters: a dict each (name, kind, unit, default, description, ...).
PARAMETERS = tuple(_native.registry())
_REAL = {p["name"]: p for p in PARAMETERS if p["kind"] == "real"}
_UNITS = ["RocketGuidance", "RocketPlant"]


def _columns(names, data, n):
    a = np.frombuffer(data, dtype=np.float64).reshape(len(names), n) if n else np.empty((len(names), 0))
    out = {name: a[i] for i, name in enumerate(names)}
    if "iterations" in out:
        out["iterations"] = out["iterations"].astype(np.int64)
    return out


def _path(p):
    return None if p is None else os.fspath(p)


def simulate(*, t_final=25.0, atmosphere="paper", aero=None, mass=None, path=None, wind=None, thrust_table=None,
             **parameters):
    reals = []
    for name, value in parameters.items():
        if name not in _REAL:
            known = ", ".join(_REAL)
            raise ParameterError(name, f"'{name}' is not a parameter (the parameters: {known}, "
                                       "atmosphere, aero, mass, path, wind, thrust_table, t_final)")
        try:
            reals.append((name, float(value)))
        except (TypeError, ValueError):
            raise ParameterError(name, f"{name} = {value!r}: expected a number") from None
    try:
        t_final = float(t_final)
    except (TypeError, ValueError):
        raise ParameterError("t_final", f"t_final = {t_final!r}: expected a number") from None
    names, data, n, failure = _native.simulate(reals, atmosphere, _path(aero), _path(mass), _path(path),
                                               _path(wind), _path(thrust_table), t_final)
    result = _columns(names, data, n)
    if failure is not None:
        raise SolverError(failure[0], failure[1], result)
    return result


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


def run_cases(samples, spec=None, *, aero=None, mass=None):
    """Runs a block of dispersion cases, as ``rocket-guidance sweep`` does, with
    the interpreter released (threads run blocks in parallel).

    ``samples``: a dict of equal-length arrays, one per quantity of ``spec``,
    and optionally ``case`` (the indices; default 0, 1, ...), as ``sample``
    returns. Returns a dict: ``case``, ``max_alpha``, ``max_beta`` (rad),
    ``max_beta_rate`` (rad/s), ``final_V`` (m/s), ``valid`` (bool) and
    ``reason`` (a list of str, "" for a valid case): the native sweep's
    cases.csv columns, bit for bit."""
    names = [k for k in samples if k != "case"]
    columns = [np.asarray(samples[k], dtype=np.float64) for k in names]
    n = len(columns[0]) if columns else len(samples.get("case", []))
    if any(len(c) != n for c in columns):
        raise ValueError("run_cases: the sample columns differ in length")
    cases = np.asarray(samples["case"], dtype=np.int64) if "case" in samples else np.arange(n)
    values = np.column_stack(columns).ravel().tolist() if columns else []
    data, reasons = _native.run_cases(names, cases.tolist(), values, _spec_text(spec), _path(aero), _path(mass))
    out = {"case": cases}
    out.update(_columns(["max_alpha", "max_beta", "max_beta_rate", "final_V"], data, n))
    out["valid"] = np.array([r == "" for r in reasons], dtype=bool)
    out["reason"] = list(reasons)
    return out


def fmu_path(name="RocketGuidance"):
    """The path of an FMU shipped in the package: ``RocketGuidance`` or
    ``RocketPlant`` (FMI 2.0 Co-Simulation, linux64 and win64)."""
    if name not in _UNITS:
        raise ValueError(f"fmu_path: '{name}' is not a unit of the package ({', '.join(_UNITS)})")
    p = Path(__file__).resolve().parent / "fmus" / f"{name}.fmu"
    if not p.is_file():
        raise FileNotFoundError(f"{p}: this installation has no FMUs (built without `cargo xtask fmu`?)")
    return str(p)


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
        "SolverError with the time, the reason and the partial solution.",
        "",
        "Parameters (name: unit, default; what it is):",
    ]
    for p in PARAMETERS:
        if p["kind"] == "real":
            lines.append(f"    {p['name']}: {_unit_text(p)}, default {p['default']!r}; {p['description']}")
    lines += [
        "    atmosphere: 'paper' or 'isa76', default 'paper'; " + next(
            p["description"] for p in PARAMETERS if p["name"] == "atmosphere"),
        "    aero, mass, path: table files (str or path), default the bundled tables and the straight line:",
    ]
    for arg, p in zip(["aero", "mass", "path"], [p for p in PARAMETERS if p["kind"] == "table"]):
        lines.append(f"        {arg} (the FMUs' {p['name']}): {p['description']}")
    lines.append("    t_final: s, default 25.0; the end time")
    return "\n".join(lines)


#: The columns of a run (the command line's CSV header).
COLUMNS = tuple(_native.COLUMNS)
simulate.__doc__ = _simulate_doc()
simulate.__signature__ = inspect.Signature(
    [inspect.Parameter(n, inspect.Parameter.KEYWORD_ONLY, default=p["default"]) for n, p in _REAL.items()]
    + [inspect.Parameter(n, inspect.Parameter.KEYWORD_ONLY, default=d)
       for n, d in [("atmosphere", "paper"), ("aero", None), ("mass", None), ("path", None), ("t_final", 25.0)]])
