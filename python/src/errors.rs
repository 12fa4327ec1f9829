//! The package's exceptions (`rocket_guidance.errors`) from the library's
//! errors, each naming the parameter or the file, line and column.

use pyo3::prelude::*;
use rocket_guidance::error::InvalidParameter;
use rocket_guidance::tables::TableError;

/// An exception class of `rocket_guidance.errors`, constructed with `args`.
pub(crate) fn error<'py, A>(py: Python<'py>, class: &str, args: A) -> PyErr
where
    A: pyo3::call::PyCallArgs<'py>,
{
    let made = py
        .import("rocket_guidance.errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1(args));
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

pub(crate) fn parameter_error(py: Python<'_>, name: &str, message: String) -> PyErr {
    error(py, "ParameterError", (name.to_string(), message))
}

pub(crate) fn invalid(py: Python<'_>, e: InvalidParameter) -> PyErr {
    parameter_error(py, e.name, e.to_string())
}

pub(crate) fn table_error(py: Python<'_>, e: TableError) -> PyErr {
    let message = e.to_string();
    error(
        py,
        "TableError",
        (e.file, e.line, e.column, e.problem, message),
    )
}
