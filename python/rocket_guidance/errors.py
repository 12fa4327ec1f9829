"""The exceptions of rocket_guidance: each says what was wrong and where."""

__all__ = ["Error", "ParameterError", "TableError", "SpecError", "SolverError"]


class Error(Exception):
    """Base class of the package's exceptions."""


class ParameterError(Error, ValueError):
    """A parameter that does not exist or is out of its range.

    ``parameter`` is its name (the FMU variable's, the registry's)."""

    def __init__(self, parameter, message):
        super().__init__(message)
        self.parameter = parameter


class TableError(Error, ValueError):
    """A table file that cannot be read or is not valid.

    ``file``, ``line`` (1-based, or None), ``column`` (or None) and
    ``problem`` say where and what."""

    def __init__(self, file, line, column, problem, message):
        super().__init__(message)
        self.file, self.line, self.column, self.problem = file, line, column, problem


class SpecError(Error, ValueError):
    """A dispersion specification that is not valid TOML or names an unknown
    quantity or distribution."""


class SolverError(Error, RuntimeError):
    """The solver stopped before the end time.

    ``time`` is where, ``reason`` why, and ``partial`` the solution up to the
    last good point (the same dict of arrays ``simulate`` returns)."""

    def __init__(self, time, reason, partial):
        super().__init__(f"the solver stopped at t = {time} s: {reason}")
        self.time, self.reason, self.partial = time, reason, partial
