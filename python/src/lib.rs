//! `rocket_guidance._native`: the library's calls for the Python package
//! (`python/rocket_guidance/`, which turns their results into NumPy arrays and
//! their failures into its exceptions, `rocket_guidance.errors`).
//!
//! Each function takes plain values (names and numbers, file paths, TOML
//! text), runs the library with the interpreter released (`Python::detach`),
//! and returns plain values: column names and the numbers as the bytes of
//! native-endian `f64`s, column after column, which NumPy reads without a
//! copy or a conversion, so the Python side sees the library's bits.
//!
//! The computations are those of the command line: `simulate` is
//! `rocket-guidance simulate`, `run_cases` is `rocket-guidance sweep`'s
//! loop over [`rocket_guidance_dispersion::run_case`].

#![forbid(unsafe_code)]

mod errors;
mod system;
mod watch;

use errors::{error, invalid, parameter_error, table_error};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use rayon::prelude::*;
use rocket_guidance::atmosphere::Atmosphere;
use rocket_guidance::guidance::{Guidance, Sample};
use rocket_guidance::params::{self, Parameters, REAL};
use rocket_guidance::path::Path as FlightPath;
use rocket_guidance::tables::{self, AeroTable, MassTable};
use rocket_guidance::wind::WindProfile;
use rocket_guidance_dispersion::{Case, Spec, run_case};
use std::path::PathBuf;
use std::sync::Arc;

/// The default dispersion specification (the command line's).
const DEFAULT_SPEC: &str = include_str!("../../data/dispersion.toml");

/// The registry's parameters, for the package's signature, help and stubs:
/// a dict per Real parameter, then the atmosphere and the tables.
#[pyfunction]
fn registry(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let out = PyList::empty(py);
    for p in &REAL {
        let d = PyDict::new(py);
        d.set_item("name", p.name)?;
        d.set_item("kind", "real")?;
        d.set_item("unit", p.unit.symbol().unwrap_or("1"))?;
        d.set_item("display", p.unit.display())?;
        d.set_item("default", p.default)?;
        d.set_item("description", p.description)?;
        d.set_item("flag", p.flag)?;
        out.append(d)?;
    }
    let a = PyDict::new(py);
    a.set_item("name", params::ATMOSPHERE.name)?;
    a.set_item("kind", "choice")?;
    a.set_item(
        "choices",
        Atmosphere::ALL.iter().map(|m| m.name()).collect::<Vec<_>>(),
    )?;
    a.set_item("default", params::ATMOSPHERE.default.name())?;
    a.set_item("description", params::ATMOSPHERE.description)?;
    out.append(a)?;
    for t in params::TABLES {
        let d = PyDict::new(py);
        d.set_item("name", t.name)?;
        d.set_item("kind", "table")?;
        d.set_item("description", t.description)?;
        out.append(d)?;
    }
    Ok(out)
}

/// The parameters: the registry's defaults with `reals` and `atmosphere` set.
fn parameters(
    py: Python<'_>,
    reals: &[(String, f64)],
    atmosphere: Option<&str>,
) -> PyResult<Parameters> {
    let mut p = Parameters::default();
    for (name, v) in reals {
        if p.set(name, *v).is_err() {
            let known: Vec<&str> = REAL.iter().map(|p| p.name).collect();
            return Err(parameter_error(
                py,
                name,
                format!(
                    "'{name}' is not a parameter (the parameters: {}, atmosphere, aero, mass, path, wind, thrust_table, t_final)",
                    known.join(", ")
                ),
            ));
        }
    }
    if let Some(a) = atmosphere {
        p.atmosphere = Atmosphere::ALL
            .into_iter()
            .find(|m| m.name() == a)
            .ok_or_else(|| {
                parameter_error(
                    py,
                    "atmosphere",
                    format!("atmosphere = '{a}': expected paper or isa76"),
                )
            })?;
    }
    Ok(p)
}

/// The tables: the files given, or the bundled ones.
fn load_tables(
    py: Python<'_>,
    aero: Option<PathBuf>,
    mass: Option<PathBuf>,
) -> PyResult<(AeroTable, MassTable)> {
    let (default_aero, default_mass) = rocket_guidance::model::example_tables();
    let aero = match aero {
        Some(f) => tables::load_aero(&f).map_err(|e| table_error(py, e))?,
        None => default_aero,
    };
    let mass = match mass {
        Some(f) => tables::load_mass(&f).map_err(|e| table_error(py, e))?,
        None => default_mass,
    };
    Ok((aero, mass))
}

/// The columns of `samples` as native-endian f64 bytes, column after column.
fn column_bytes(samples: &[Sample]) -> Vec<u8> {
    let n = samples.len();
    let mut out = Vec::with_capacity(n * Sample::COLUMNS.len() * 8);
    for c in 0..Sample::COLUMNS.len() {
        for s in samples {
            out.extend_from_slice(&s.values()[c].to_ne_bytes());
        }
    }
    out
}

/// One run, as `rocket-guidance simulate`: returns the column names, their
/// values (bytes), the number of rows, and the failure `(time, reason)` if the
/// solver stopped early (the rows end at its last good point).
#[pyfunction]
#[pyo3(signature = (reals, atmosphere, aero, mass, path, wind, thrust_table, t_final))]
#[allow(clippy::too_many_arguments)]
#[allow(clippy::type_complexity)]
fn simulate<'py>(
    py: Python<'py>,
    reals: Vec<(String, f64)>,
    atmosphere: Option<String>,
    aero: Option<PathBuf>,
    mass: Option<PathBuf>,
    path: Option<PathBuf>,
    wind: Option<PathBuf>,
    thrust_table: Option<PathBuf>,
    t_final: f64,
) -> PyResult<(
    [&'static str; 16],
    Bound<'py, PyBytes>,
    usize,
    Option<(f64, String)>,
)> {
    if !(t_final.is_finite() && t_final > 0.0) {
        return Err(parameter_error(
            py,
            "t_final",
            format!("t_final = {t_final}: expected a finite time > 0 s"),
        ));
    }
    let p = parameters(py, &reals, atmosphere.as_deref())?;
    let (aero, mass) = load_tables(py, aero, mass)?;
    let flight_path = match &path {
        None => FlightPath::line(p.launch.theta),
        Some(f) => tables::load_path(f)
            .and_then(|table| FlightPath::from_table(&table))
            .map_err(|e| table_error(py, e))?,
    };
    let wind = match &wind {
        None => WindProfile::still(),
        Some(f) => WindProfile::new(&tables::load_wind(f).map_err(|e| table_error(py, e))?),
    };
    let mut model = p
        .build_on(&aero, &mass, flight_path)
        .map_err(|e| invalid(py, e))?
        .with_wind(wind);
    if let Some(f) = &thrust_table {
        let (table, _) = tables::load_thrust(f).map_err(|e| table_error(py, e))?;
        model = model
            .with_thrust_curve(rocket_guidance::motor::ThrustCurve::new(&table))
            .map_err(|e| invalid(py, e))?;
    }
    let model = Arc::new(model);
    // Ctrl-C: checked every 4096 points (a few milliseconds).
    let mut raised: Option<PyErr> = None;
    let run = py.detach(|| {
        Guidance::new(model, p.solver).map(|mut g| {
            let mut points = 0u32;
            let (tr, _) = g.run_while(t_final, |_| {
                points = points.wrapping_add(1);
                if !points.is_multiple_of(4096) {
                    return true;
                }
                Python::attach(|py| py.check_signals())
                    .map_err(|e| raised = Some(e))
                    .is_ok()
            });
            let last = tr.samples.last().map_or(0.0, |s| s.t);
            let failure = tr
                .error
                .as_ref()
                .map(|e| (e.time().unwrap_or(last), e.to_string()));
            (column_bytes(&tr.samples), tr.samples.len(), failure)
        })
    });
    if let Some(e) = raised {
        return Err(e);
    }
    match run {
        Ok((bytes, n, failure)) => Ok((Sample::COLUMNS, PyBytes::new(py, &bytes), n, failure)),
        Err(e) => Ok((
            Sample::COLUMNS,
            PyBytes::new(py, &[]),
            0,
            Some((0.0, e.to_string())),
        )),
    }
}

fn spec(py: Python<'_>, text: Option<&str>) -> PyResult<Spec> {
    let (text, source) = match text {
        Some(t) => (t, "the spec given"),
        None => (DEFAULT_SPEC, "the default spec (data/dispersion.toml)"),
    };
    Spec::parse(text, source).map_err(|e| error(py, "SpecError", (e.to_string(),)))
}

/// The sample set of `n` cases of the spec (TOML text; `None`: the default
/// study's): the quantities' names and their values (bytes, a column per
/// quantity), the same cases as `rocket-guidance sweep`.
#[pyfunction]
#[pyo3(signature = (spec, n))]
fn sample<'py>(
    py: Python<'py>,
    spec: Option<&str>,
    n: usize,
) -> PyResult<(Vec<String>, Bound<'py, PyBytes>)> {
    let s = self::spec(py, spec)?;
    let cases = s.sample(n);
    let names: Vec<String> = s.quantities.keys().cloned().collect();
    let mut out = Vec::with_capacity(n * names.len() * 8);
    for q in 0..names.len() {
        for c in &cases {
            out.extend_from_slice(&c.values[q].1.to_ne_bytes());
        }
    }
    Ok((names, PyBytes::new(py, &out)))
}

/// Runs the cases `(index, values)` (values in the order of `names`) of the
/// spec, as `rocket-guidance sweep` does, on a pool of `threads` workers
/// (`None`: one per core), watched ([`watch::watched`]: Ctrl-C stops it
/// between cases, `progress(done, total)` is called every 50 ms).
/// Returns, per case in the order given: max_alpha, max_beta, max_beta_rate,
/// final_V (bytes, a column each), and the failure reasons ("" for a valid
/// case).
#[pyfunction]
#[pyo3(signature = (names, indices, values, spec, aero, mass, threads, progress))]
#[allow(clippy::type_complexity)]
#[allow(clippy::too_many_arguments)]
fn run_cases<'py>(
    py: Python<'py>,
    names: Vec<String>,
    indices: Vec<usize>,
    values: Vec<f64>,
    spec: Option<&str>,
    aero: Option<PathBuf>,
    mass: Option<PathBuf>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Bound<'py, PyBytes>, Vec<String>)> {
    let pool = pool(py, threads)?;
    let s = self::spec(py, spec)?;
    check_cases(py, &s, &names, &indices, &values)?;
    let (aero, mass) = load_tables(py, aero, mass)?;
    let cases = cases_of(&names, &indices, &values);
    let results = run_all(py, &pool, &cases, progress, |c| {
        run_case(&s, &aero, &mass, c)
    })?;
    let metrics: [fn(&rocket_guidance_dispersion::CaseResult) -> f64; 4] = [
        |r| r.max_alpha,
        |r| r.max_beta,
        |r| r.max_beta_rate,
        |r| r.final_v,
    ];
    let out = metric_bytes(&results, &metrics);
    let reasons = results
        .into_iter()
        .map(|r| r.failure.unwrap_or_default())
        .collect();
    Ok((PyBytes::new(py, &out), reasons))
}

/// `run` of every case on `pool`, in the order given, watched
/// ([`watch::watched`]: a signal stops the workers between two cases and
/// is raised).
fn run_all<R: Send>(
    py: Python<'_>,
    pool: &rayon::ThreadPool,
    cases: &[Case],
    progress: Option<Py<PyAny>>,
    run: impl Fn(&Case) -> R + Sync,
) -> PyResult<Vec<R>> {
    let results = watch::watched(py, cases.len(), progress, |w| {
        pool.install(|| {
            cases
                .par_iter()
                .map(|c| {
                    if w.stopped() {
                        return None;
                    }
                    let r = run(c);
                    w.tick();
                    Some(r)
                })
                .collect::<Vec<_>>()
        })
    })?;
    // A case is skipped only after a signal, which `watched` raised.
    Ok(results.into_iter().flatten().collect())
}

/// Each metric of every result, as native-endian f64 bytes, a column per
/// metric.
fn metric_bytes<R>(results: &[R], metrics: &[fn(&R) -> f64]) -> Vec<u8> {
    let mut out = Vec::with_capacity(results.len() * metrics.len() * 8);
    for f in metrics {
        for r in results {
            out.extend_from_slice(&f(r).to_ne_bytes());
        }
    }
    out
}

/// The cases `(index, values)`, values in the order of `names`.
fn cases_of(names: &[String], indices: &[usize], values: &[f64]) -> Vec<Case> {
    let m = names.len();
    indices
        .iter()
        .enumerate()
        .map(|(k, &index)| Case {
            index,
            values: names
                .iter()
                .cloned()
                .zip(values[k * m..(k + 1) * m].iter().copied())
                .collect(),
        })
        .collect()
}

/// Checks a block of cases against the spec: as many values as names
/// times cases, each name a quantity of the spec.
fn check_cases(
    py: Python<'_>,
    s: &Spec,
    names: &[String],
    indices: &[usize],
    values: &[f64],
) -> PyResult<()> {
    if values.len() != names.len() * indices.len() {
        return Err(PyValueError::new_err(format!(
            "{} values for {} cases of {} quantities",
            values.len(),
            indices.len(),
            names.len()
        )));
    }
    for n in names {
        if !s.quantities.contains_key(n) {
            return Err(parameter_error(
                py,
                n,
                format!("'{n}' is not a quantity of the spec"),
            ));
        }
    }
    Ok(())
}

/// Runs closed-loop cases, as `rocket-guidance loop-sweep` does
/// ([`rocket_guidance_dispersion::closed_loop::run_loop_case`]: the
/// dispersed plant flown by the nominal law under a Jacobi master of step
/// `step` holding `beta_hold`, the loop on if `design` is given), watched
/// as `run_cases`. Returns per case: max_deviation, final_deviation,
/// max_beta (bytes, a column each), saturated, and the failure reasons.
#[pyfunction]
#[pyo3(signature = (names, indices, values, spec, step, design, threads, progress))]
#[allow(clippy::type_complexity)]
#[allow(clippy::too_many_arguments)]
fn run_loop_cases<'py>(
    py: Python<'py>,
    names: Vec<String>,
    indices: Vec<usize>,
    values: Vec<f64>,
    spec: Option<&str>,
    step: f64,
    design: Option<(f64, f64, f64)>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Bound<'py, PyBytes>, Vec<bool>, Vec<String>)> {
    use rocket_guidance::guidance::steer::LineFeedback;
    use rocket_guidance_dispersion::closed_loop::{LoopOptions, run_loop_case};
    let s = self::spec(py, spec)?;
    check_cases(py, &s, &names, &indices, &values)?;
    if !(step.is_finite() && step > 0.0) {
        return Err(parameter_error(
            py,
            "H",
            format!("H = {step}: expected a finite communication step > 0 s"),
        ));
    }
    let feedback = match design {
        None => None,
        Some((bandwidth, damping, integral)) => {
            let f = LineFeedback {
                bandwidth,
                damping,
                integral,
            };
            f.validate().map_err(|e| invalid(py, e))?;
            Some(f)
        }
    };
    let options = LoopOptions { step, feedback };
    let pool = pool(py, threads)?;
    let (aero, mass) = rocket_guidance::model::example_tables();
    let cases = cases_of(&names, &indices, &values);
    let results = run_all(py, &pool, &cases, progress, |c| {
        run_loop_case(&s, &aero, &mass, c, options)
    })?;
    let metrics: [fn(&rocket_guidance_dispersion::closed_loop::LoopResult) -> f64; 3] =
        [|r| r.max_deviation, |r| r.final_deviation, |r| r.max_beta];
    let out = metric_bytes(&results, &metrics);
    let saturated = results.iter().map(|r| r.saturated).collect();
    let reasons = results
        .into_iter()
        .map(|r| r.failure.unwrap_or_default())
        .collect();
    Ok((PyBytes::new(py, &out), saturated, reasons))
}

/// A pool of `threads` workers (`None`: one per core).
fn pool(py: Python<'_>, threads: Option<usize>) -> PyResult<rayon::ThreadPool> {
    if threads == Some(0) {
        return Err(parameter_error(
            py,
            "threads",
            "threads = 0: expected None (one per core) or a count >= 1".into(),
        ));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| PyValueError::new_err(format!("no thread pool: {e}")))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(registry, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sample, m)?)?;
    m.add_function(wrap_pyfunction!(run_cases, m)?)?;
    m.add_function(wrap_pyfunction!(run_loop_cases, m)?)?;
    m.add_function(wrap_pyfunction!(system::closed_loop, m)?)?;
    m.add("LOOP_COLUMNS", system::COLUMNS.to_vec())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("COLUMNS", Sample::COLUMNS.to_vec())?;
    Ok(())
}
