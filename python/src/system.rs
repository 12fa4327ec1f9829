//! `closed_loop`: RocketGuidance commanding RocketPlant under a fixed-step
//! master ([`rocket_system`]), the interpreter released between the checks
//! for a signal (Ctrl-C) and the progress reports.

use crate::errors::parameter_error;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};
use rocket_system::{Command, System, SystemError, Trace, Value};

/// A start value from Python: str, int or float (a bool is refused: the
/// units' settable variables are Real, Integer, Enumeration and String).
fn value(py: Python<'_>, name: &str, v: &Bound<'_, PyAny>) -> PyResult<Value> {
    if v.is_instance_of::<pyo3::types::PyBool>() {
        return Err(parameter_error(
            py,
            name,
            format!("{name} = {v}: a bool; expected a number or a name"),
        ));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Value::Text(v.extract::<String>()?));
    }
    if let Ok(i) = v.extract::<i64>() {
        return Ok(Value::Integer(i));
    }
    match v.extract::<f64>() {
        Ok(x) => Ok(Value::Real(x)),
        Err(_) => Err(parameter_error(
            py,
            name,
            format!("{name} = {v}: expected a number, a file name or an item's name"),
        )),
    }
}

fn values(py: Python<'_>, list: &[(String, Bound<'_, PyAny>)]) -> PyResult<Vec<(String, Value)>> {
    list.iter()
        .map(|(k, v)| Ok((k.clone(), value(py, k, v)?)))
        .collect()
}

/// The trace's columns, in the order of [`COLUMNS`], as f64 bytes.
fn columns(t: &Trace) -> Vec<u8> {
    let saturated: Vec<f64> = t
        .saturated
        .iter()
        .map(|&s| f64::from(u8::from(s)))
        .collect();
    let cols: [&[f64]; 10] = [
        &t.t,
        &t.deviation,
        &t.beta,
        &t.command,
        &t.beta_actual,
        &t.alpha,
        &t.v,
        &t.x,
        &t.gamma,
        &saturated,
    ];
    let mut out = Vec::with_capacity(cols.len() * t.t.len() * 8);
    for c in cols {
        for x in c {
            out.extend_from_slice(&x.to_ne_bytes());
        }
    }
    out
}

/// The names of the trace's columns.
pub const COLUMNS: [&str; 10] = [
    "t",
    "deviation",
    "beta",
    "command",
    "beta_actual",
    "alpha",
    "V",
    "x",
    "gamma",
    "saturated",
];

/// What went wrong, for the Python side: `(kind, name or unit, time, message)`.
type Failure = (&'static str, String, f64, String);

/// The closed loop: returns the trace's bytes, its length, the units'
/// warnings and the failure, if any (the trace then ends before it).
/// `progress(k, n)`, if given, is called with the interpreter held every
/// 64 steps; a pending signal (Ctrl-C) stops the run and is raised.
#[pyfunction]
#[pyo3(signature = (step, t_final, connect, guidance, plant, guidance_inputs, plant_inputs, progress))]
#[allow(clippy::too_many_arguments)]
#[allow(clippy::type_complexity)]
pub fn closed_loop<'py>(
    py: Python<'py>,
    step: f64,
    t_final: f64,
    connect: &str,
    guidance: Vec<(String, Bound<'py, PyAny>)>,
    plant: Vec<(String, Bound<'py, PyAny>)>,
    guidance_inputs: Vec<(String, Vec<f64>)>,
    plant_inputs: Vec<(String, Vec<f64>)>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<(Bound<'py, PyBytes>, usize, Vec<String>, Option<Failure>)> {
    let mut system = System::new(step, t_final);
    system.command = match connect {
        "beta_hold" => Command::BetaHold,
        "beta" => Command::Beta,
        other => {
            return Err(parameter_error(
                py,
                "connect",
                format!("connect = '{other}': expected 'beta_hold' or 'beta'"),
            ));
        }
    };
    system.guidance = values(py, &guidance)?;
    system.plant = values(py, &plant)?;
    system.guidance_inputs = guidance_inputs;
    system.plant_inputs = plant_inputs;
    let progress = progress.map(Bound::unbind);
    let mut raised: Option<PyErr> = None;
    let result = py.detach(|| {
        rocket_system::run(&system, &mut |k, n| {
            Python::attach(|py| {
                let checked = py.check_signals().and_then(|()| match &progress {
                    Some(f) => f.call1(py, (k, n)).map(drop),
                    None => Ok(()),
                });
                match checked {
                    Ok(()) => true,
                    Err(e) => {
                        raised = Some(e);
                        false
                    }
                }
            })
        })
    });
    if let Some(e) = raised {
        return Err(e);
    }
    let (trace, failure) = match result {
        Ok(t) => (t, None),
        Err(SystemError::Variable { name, message, .. }) => {
            return Err(parameter_error(py, &name, message));
        }
        Err(e @ SystemError::Setting(_)) => {
            return Err(parameter_error(py, "closed_loop", e.to_string()));
        }
        Err(SystemError::Initialization { unit, message }) => (
            Trace::default(),
            Some(("initialization", unit.to_string(), 0.0, message)),
        ),
        Err(SystemError::Step {
            unit,
            time,
            reason,
            trace,
        }) => (*trace, Some(("step", unit.to_string(), time, reason))),
        Err(SystemError::Interrupted { .. }) => unreachable!("only a raised signal interrupts"),
    };
    let n = trace.t.len();
    let warnings = trace.warnings.clone();
    Ok((PyBytes::new(py, &columns(&trace)), n, warnings, failure))
}
