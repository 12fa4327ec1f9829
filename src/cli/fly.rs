//! `rocket-guidance fly`: one closed loop, RocketGuidance flying RocketPlant
//! under a fixed-step master ([`rocket_system`]: the two units' own code,
//! the Python package's `closed_loop`), every variable of either unit set by
//! its name; the trace as a CSV and a summary.

use super::error::CliError;
use rocket_system::{Command, SystemError, Trace, Unit, Value};
use std::fmt::Write as _;
use std::path::Path;

/// `NAME=VALUE`: a number, else a name (an enumeration's item, a file).
pub fn parse_setting(s: &str) -> Result<(String, Value), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("'{s}': expected NAME=VALUE"))?;
    let (name, value) = (name.trim(), value.trim());
    if name.is_empty() {
        return Err(format!("'{s}': no variable name before '='"));
    }
    let value = match value.parse::<f64>() {
        Ok(x) => Value::Real(x),
        Err(_) => Value::Text(value.to_string()),
    };
    Ok((name.to_string(), value))
}

/// Every variable a master may set in either unit, a line each: the unit,
/// the name, the causality, the unit of measure, the start value and the
/// description.
pub fn variables() -> String {
    let mut out = String::from("unit\tname\tcausality\tunit\tstart\tdescription\n");
    for unit in [Unit::Guidance, Unit::Plant] {
        for v in unit.settable() {
            let (measure, start) = match v.kind {
                fmi_unit::description::Kind::Real { start, unit, .. } => (
                    unit.unwrap_or("1").to_string(),
                    start.map_or(String::new(), |x| format!("{x:?}")),
                ),
                fmi_unit::description::Kind::Integer { start }
                | fmi_unit::description::Kind::Enumeration { start, .. } => (
                    String::new(),
                    start.map_or(String::new(), |x| x.to_string()),
                ),
                fmi_unit::description::Kind::String { start } => {
                    (String::new(), format!("\"{}\"", start.unwrap_or("")))
                }
                fmi_unit::description::Kind::Boolean { start } => (
                    String::new(),
                    start.map_or(String::new(), |x| x.to_string()),
                ),
            };
            let _ = writeln!(
                out,
                "{}\t{}\t{}\t{measure}\t{start}\t{}",
                unit.name(),
                v.name,
                v.causality.name(),
                v.description
            );
        }
    }
    out
}

/// The vertical 1-cos gust `A,START,LENGTH` (m/s, s, s) into the plant's
/// `w_z` at each of the `n` communication points of step `h`.
pub fn gust(spec: &str, n: usize, h: f64) -> Result<Vec<f64>, String> {
    let v: Vec<f64> = spec
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--gust {spec}: {e}; expected AMPLITUDE,START,LENGTH"))?;
    let &[a, start, length] = &v[..] else {
        return Err(format!("--gust {spec}: expected AMPLITUDE,START,LENGTH"));
    };
    if !(a.is_finite() && start.is_finite() && length.is_finite() && length > 0.0) {
        return Err(format!(
            "--gust {spec}: expected finite values and a length > 0 s"
        ));
    }
    Ok((0..n)
        .map(|k| {
            let t = k as f64 * h;
            if (start..=start + length).contains(&t) {
                0.5 * a * (1.0 - (2.0 * std::f64::consts::PI * (t - start) / length).cos())
            } else {
                0.0
            }
        })
        .collect())
}

/// Which guidance output drives the plant.
pub fn command(name: &str) -> Command {
    if name == "beta" {
        Command::Beta
    } else {
        Command::BetaHold
    }
}

/// The trace as CSV: t, deviation, beta, command, beta_actual, alpha, V,
/// x, gamma, saturated (SI units, rad; `command` empty at the end).
pub fn csv(t: &Trace) -> String {
    let mut out = String::from("t,deviation,beta,command,beta_actual,alpha,V,x,gamma,saturated\n");
    for k in 0..t.t.len() {
        let command = if t.command[k].is_nan() {
            String::new()
        } else {
            format!("{:?}", t.command[k])
        };
        let _ = writeln!(
            out,
            "{:?},{:?},{:?},{command},{:?},{:?},{:?},{:?},{:?},{}",
            t.t[k],
            t.deviation[k],
            t.beta[k],
            t.beta_actual[k],
            t.alpha[k],
            t.v[k],
            t.x[k],
            t.gamma[k],
            u8::from(t.saturated[k])
        );
    }
    out
}

/// A summary of the trace: the largest and the final deviation, the largest
/// commanded and flown deflections, the steps at the canards' stop.
pub fn summary(t: &Trace) -> String {
    let max = |v: &[f64]| {
        v.iter()
            .filter(|x| !x.is_nan())
            .fold(0.0f64, |m, x| m.max(x.abs()))
    };
    let last = t.t.len().saturating_sub(1);
    format!(
        "t = {} s: max |deviation| {:.4e} m, final deviation {:.4e} m; max |command| {:.4} deg, \
max |beta_actual| {:.4} deg; saturated at {} of {} points",
        t.t[last],
        max(&t.deviation),
        t.deviation[last],
        max(&t.command).to_degrees(),
        max(&t.beta_actual).to_degrees(),
        t.saturated.iter().filter(|&&s| s).count(),
        t.t.len()
    )
}

/// Writes the trace (what there is of it, also after a failed step).
pub fn write(t: &Trace, out: &Path) -> Result<(), CliError> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(CliError::create(dir))?;
    }
    std::fs::write(out, csv(t)).map_err(CliError::write(out))
}

/// The trace of a failed run, if it has one.
pub fn partial(e: &SystemError) -> Option<&Trace> {
    match e {
        SystemError::Step { trace, .. } | SystemError::Interrupted { trace, .. } => Some(trace),
        _ => None,
    }
}
