//! Dispersion studies: many command laws under scattered thrust, aerodynamics,
//! mass and launch conditions.
//!
//! A [`Spec`] (TOML) names each uncertain quantity by its parameter name in
//! the registry ([`rocket_guidance::params::REAL`], the FMU variables' names:
//! `T0`, `t_a`, `m0`, `m_f`, `V0`, `h0`, `theta` in rad, the factors
//! `cd0Factor`, `claFactor`, `clbFactor`, `cmaFactor`, `cmbFactor`,
//! `cmqFactor`, `JFactor`, `xiFactor`, …) with its distribution, and a seed:
//!
//! ```toml
//! seed = 20261213
//! [nominal]            # optional overrides of the paper's example
//! T0 = 23000.0
//! [quantities.T0]
//! dist = "normal"      # mean: the nominal value
//! sigma = 460.0
//! [quantities.h0]
//! dist = "uniform"
//! low = 800.0
//! high = 1200.0
//! ```
//!
//! [`Spec::sample`] draws the sample set once (ChaCha, from the seed, the
//! quantities in name order), so every engine runs exactly the same cases;
//! [`run_case`] computes one case; [`summarize`] gives the percentiles, the
//! infeasible share and the rank correlations. No I/O here.

#![forbid(unsafe_code)]

pub mod closed_loop;
pub mod real_flight;

use rand::SeedableRng;
use rand_distr::{Distribution, Normal, Uniform};
use rocket_guidance::UnknownParameter;
use rocket_guidance::guidance::{Guidance, Trajectory};
use rocket_guidance::params::Parameters;
use rocket_guidance::tables::{AeroTable, MassTable};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::sync::Arc;

/// A distribution of one quantity.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(tag = "dist", rename_all = "lowercase", deny_unknown_fields)]
pub enum Dist {
    /// Normal about the nominal value (or `mean`), standard deviation `sigma`.
    Normal {
        /// Mean; the nominal value when absent.
        mean: Option<f64>,
        /// Standard deviation (same unit as the quantity).
        sigma: f64,
    },
    /// Uniform on `[low, high]`.
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
}

/// A dispersion specification.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Seed of the sample set.
    pub seed: u64,
    /// Overrides of the paper's example, by parameter name.
    #[serde(default)]
    pub nominal: BTreeMap<String, f64>,
    /// The uncertain quantities, by parameter name.
    pub quantities: BTreeMap<String, Dist>,
    /// End time of each run, s (default 25).
    #[serde(default = "default_t_final")]
    pub t_final: f64,
}

fn default_t_final() -> f64 {
    25.0
}

/// One case: the sampled values, in the spec's name order.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Index in the sample set.
    pub index: usize,
    /// (name, value) pairs.
    pub values: Vec<(String, f64)>,
}

/// What one case gave.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// Index in the sample set.
    pub index: usize,
    /// Largest |α|, rad.
    pub max_alpha: f64,
    /// Largest |β|, rad.
    pub max_beta: f64,
    /// Largest |β̇| (finite differences between grid points), rad/s.
    pub max_beta_rate: f64,
    /// Speed at the end (or at the failure), m/s.
    pub final_v: f64,
    /// Why the solver stopped early, if it did (the case is infeasible).
    pub failure: Option<String>,
    /// β at every 0.1 s (for envelopes; NaN after a failure), rad.
    pub beta_trace: Vec<f64>,
}

/// Sets a Real parameter by its registry name (the FMU variable's,
/// [`rocket_guidance::params::REAL`]).
pub fn set_parameter(p: &mut Parameters, name: &str, v: f64) -> Result<(), UnknownParameter> {
    p.set(name, v)
}

/// Why a dispersion specification is refused (`source` names the file).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// Not TOML of the specification's shape.
    #[error("{file}: {message}")]
    Toml {
        /// The file.
        file: String,
        /// The TOML parser's message.
        message: String,
    },
    /// A name that is no parameter a dispersion can vary.
    #[error("{file}: [{section}] {name} a dispersion can vary (see rocket_guidance::params::REAL)")]
    NotAParameter {
        /// The file.
        file: String,
        /// `nominal` or `quantities`.
        section: &'static str,
        /// The error, which names the parameter.
        name: UnknownParameter,
    },
    /// A distribution with bad numbers.
    #[error(
        "{file}: quantities.{name}: a normal needs a finite sigma >= 0, a uniform finite low <= high"
    )]
    Distribution {
        /// The file.
        file: String,
        /// The quantity.
        name: String,
    },
    /// A run length that is not positive.
    #[error("{file}: t_final = {t_final} must be > 0 s")]
    TFinal {
        /// The file.
        file: String,
        /// The value given, s.
        t_final: f64,
    },
}

impl Spec {
    /// Parses a spec from TOML text; `source` names it in errors.
    pub fn parse(text: &str, source: &str) -> Result<Spec, SpecError> {
        let spec: Spec = toml::from_str(text).map_err(|e| SpecError::Toml {
            file: source.to_string(),
            message: e.to_string(),
        })?;
        let not_a_parameter = |section| {
            move |name| SpecError::NotAParameter {
                file: source.to_string(),
                section,
                name,
            }
        };
        let mut p = Parameters::paper_example(23_000.0);
        for (name, v) in spec.nominal.iter() {
            if real_flight::quantity(name).is_none() {
                set_parameter(&mut p, name, *v).map_err(not_a_parameter("nominal"))?;
            }
        }
        for (name, d) in &spec.quantities {
            if real_flight::quantity(name).is_none() {
                set_parameter(&mut p, name, 0.0).map_err(not_a_parameter("quantities"))?;
            }
            let ok = match *d {
                Dist::Normal { sigma, mean } => {
                    sigma.is_finite() && sigma >= 0.0 && mean.is_none_or(f64::is_finite)
                }
                Dist::Uniform { low, high } => low.is_finite() && high.is_finite() && low <= high,
            };
            if !ok {
                return Err(SpecError::Distribution {
                    file: source.to_string(),
                    name: name.clone(),
                });
            }
        }
        if !(spec.t_final.is_finite() && spec.t_final > 0.0) {
            return Err(SpecError::TFinal {
                file: source.to_string(),
                t_final: spec.t_final,
            });
        }
        Ok(spec)
    }

    /// The nominal parameters: the paper's example with the overrides.
    pub fn nominal(&self) -> Parameters {
        let mut p = Parameters::paper_example(23_000.0);
        for (name, v) in &self.nominal {
            if real_flight::quantity(name).is_none() {
                set_parameter(&mut p, name, *v).expect("checked by parse");
            }
        }
        p
    }

    /// The nominal value of a quantity (a name checked by [`Spec::parse`]):
    /// a registry parameter's, or a real-flight quantity's
    /// ([`real_flight::QUANTITIES`]) with the spec's override.
    fn nominal_of(&self, name: &str) -> f64 {
        match real_flight::quantity(name) {
            Some(q) => self.nominal.get(name).copied().unwrap_or(q.nominal),
            None => self.nominal().get(name).expect("checked by parse"),
        }
    }

    /// The sample set: `n` cases drawn from the seed.
    pub fn sample(&self, n: usize) -> Vec<Case> {
        let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(self.seed);
        (0..n)
            .map(|index| Case {
                index,
                values: self
                    .quantities
                    .iter()
                    .map(|(name, d)| {
                        let v = match *d {
                            Dist::Normal { mean, sigma } => {
                                let m = mean.unwrap_or_else(|| self.nominal_of(name));
                                Normal::new(m, sigma)
                                    .expect("sigma checked")
                                    .sample(&mut rng)
                            }
                            Dist::Uniform { low, high } => {
                                if low == high {
                                    low
                                } else {
                                    Uniform::new_inclusive(low, high).sample(&mut rng)
                                }
                            }
                        };
                        (name.clone(), v)
                    })
                    .collect(),
            })
            .collect()
    }
}

/// The mass table for a burn of `t_a` seconds: the times of a table made for
/// the nominal burn `t_a_nominal` are stretched by `t_a/t_a_nominal`, so that J
/// and ξ follow the burnt fraction (a longer burn of the same propellant
/// loading moves the centre of mass the same way, more slowly).
pub fn stretch_mass_table(mass: &MassTable, t_a_nominal: f64, t_a: f64) -> MassTable {
    let k = t_a / t_a_nominal;
    let mut m = mass.clone();
    for r in &mut m.rows {
        // The row at the nominal burn-out lands on the new one exactly.
        r[0] = if r[0] == t_a_nominal { t_a } else { r[0] * k };
    }
    m
}

/// Runs one case on the given tables: the nominal parameters with the case's
/// values, to `t_final`, the mass table stretched to the case's burn time
/// ([`stretch_mass_table`]), with the metrics taken at every [`OUTPUT_STEP`].
/// Invalid parameters and solver failures are results.
pub fn run_case(spec: &Spec, aero: &AeroTable, mass: &MassTable, case: &Case) -> CaseResult {
    let mut p = spec.nominal();
    let t_a_nominal = p.vehicle.t_a;
    let fail = |why: String| CaseResult {
        index: case.index,
        max_alpha: f64::NAN,
        max_beta: f64::NAN,
        max_beta_rate: f64::NAN,
        final_v: f64::NAN,
        failure: Some(why),
        beta_trace: vec![f64::NAN; trace_len(spec.t_final)],
    };
    for (name, v) in &case.values {
        if real_flight::quantity(name).is_some() {
            return fail(format!(
                "{name} is a departure of the real rocket: it acts in the closed loop only (rocket-guidance loop-sweep)"
            ));
        }
        if let Err(e) = set_parameter(&mut p, name, *v) {
            return fail(e.to_string());
        }
    }
    let mass = stretch_mass_table(mass, t_a_nominal, p.vehicle.t_a);
    let model = match p.build(aero, &mass) {
        Ok(m) => Arc::new(m),
        Err(e) => return fail(e.to_string()),
    };
    let mut g = match Guidance::new(model, p.solver) {
        Ok(g) => g,
        Err(e) => return fail(e.to_string()),
    };
    // Output every OUTPUT_STEP, as an FMU stepped at that communication step
    // (and with the same internal grid: steps of at most Δt between the output
    // points, split at the breakpoints), so both paths compute the same thing.
    let n = (spec.t_final / OUTPUT_STEP).round() as usize;
    let mut samples = Vec::with_capacity(n + 1);
    samples.push(*g.current());
    let mut error = None;
    for k in 1..=n {
        if let Err(e) = g.step_to(k as f64 * OUTPUT_STEP, |_| {}) {
            error = Some(e);
            break;
        }
        samples.push(*g.current());
    }
    let tr = Trajectory {
        samples,
        diagnostics: *g.diagnostics(),
        error,
    };
    summarize_run(case.index, &tr, spec.t_final)
}

/// The output (communication) step of a case, s.
pub const OUTPUT_STEP: f64 = 1e-3;

fn trace_len(t_final: f64) -> usize {
    (t_final * 10.0).round() as usize + 1
}

/// The metrics of one run.
pub fn summarize_run(index: usize, tr: &Trajectory, t_final: f64) -> CaseResult {
    let s = &tr.samples;
    let max = |f: fn(&rocket_guidance::guidance::Sample) -> f64| {
        s.iter().map(f).fold(0.0f64, |a, v| a.max(v.abs()))
    };
    let rate = s
        .windows(2)
        .map(|w| ((w[1].beta - w[0].beta) / (w[1].t - w[0].t)).abs())
        .fold(0.0f64, f64::max);
    let mut trace = vec![f64::NAN; trace_len(t_final)];
    let mut j = 0;
    for (k, slot) in trace.iter_mut().enumerate() {
        let t = k as f64 * 0.1;
        while j + 1 < s.len() && (s[j + 1].t - t).abs() <= (s[j].t - t).abs() {
            j += 1;
        }
        if (s[j].t - t).abs() < 0.05 {
            *slot = s[j].beta;
        }
    }
    CaseResult {
        index,
        max_alpha: max(|s| s.alpha),
        max_beta: max(|s| s.beta),
        max_beta_rate: rate,
        final_v: s.last().map_or(f64::NAN, |s| s.v),
        failure: tr.error.as_ref().map(|e| e.to_string()),
        beta_trace: trace,
    }
}

/// Nearest-rank percentile `p` (0-100) of `v` (NaN if empty).
pub fn percentile(v: &[f64], p: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    // Nearest rank; the small offset keeps p·n = 999.0000000000001 at 999.
    let rank = ((p / 100.0) * s.len() as f64 - 1e-9).ceil().max(1.0) as usize;
    s[rank.min(s.len()) - 1]
}

fn ranks(v: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    let mut r = vec![0.0; v.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && v[idx[j + 1]] == v[idx[i]] {
            j += 1;
        }
        let avg = (i + j) as f64 / 2.0 + 1.0; // average rank of ties
        for k in i..=j {
            r[idx[k]] = avg;
        }
        i = j + 1;
    }
    r
}

/// Spearman's rank correlation of `a` and `b`.
pub fn spearman(a: &[f64], b: &[f64]) -> f64 {
    let (ra, rb) = (ranks(a), ranks(b));
    let n = ra.len() as f64;
    let (ma, mb) = (ra.iter().sum::<f64>() / n, rb.iter().sum::<f64>() / n);
    let cov: f64 = ra.iter().zip(&rb).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = ra.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = rb.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

/// The study's summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Cases run.
    pub cases: usize,
    /// Cases the solver could not finish.
    pub infeasible: usize,
    /// Percentiles (50, 90, 99, 99.9) of max |β| over the feasible cases, rad.
    pub max_beta: [f64; 4],
    /// The same of max |α|, rad.
    pub max_alpha: [f64; 4],
    /// Spearman correlation of each quantity with max |β|, strongest first.
    pub drivers: Vec<(String, f64)>,
}

/// Percentiles, infeasible share and rank correlations of a study.
pub fn summarize(cases: &[Case], results: &[CaseResult]) -> Summary {
    let ok: Vec<usize> = (0..results.len())
        .filter(|&i| results[i].failure.is_none())
        .collect();
    let pick =
        |f: fn(&CaseResult) -> f64| -> Vec<f64> { ok.iter().map(|&i| f(&results[i])).collect() };
    let (mb, ma) = (pick(|r| r.max_beta), pick(|r| r.max_alpha));
    let pct = |v: &[f64]| [50.0, 90.0, 99.0, 99.9].map(|p| percentile(v, p));
    let mut drivers: Vec<(String, f64)> = cases
        .first()
        .map(|c| {
            (0..c.values.len())
                .map(|q| {
                    let x: Vec<f64> = ok.iter().map(|&i| cases[i].values[q].1).collect();
                    (c.values[q].0.clone(), spearman(&x, &mb))
                })
                .collect()
        })
        .unwrap_or_default();
    drivers.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    Summary {
        cases: results.len(),
        infeasible: results.len() - ok.len(),
        max_beta: pct(&mb),
        max_alpha: pct(&ma),
        drivers,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A dispersion may vary every Real parameter of the registry, by its
    /// name, and only those.
    #[test]
    fn the_names_are_the_registry() {
        for r in &rocket_guidance::params::REAL {
            let mut p = Parameters::default();
            set_parameter(&mut p, r.name, 0.75).unwrap();
            assert_eq!((r.get)(&p), 0.75, "{}", r.name);
            let mut q = Parameters::default();
            (r.set)(&mut q, 0.75);
            assert_eq!(p, q, "{} sets only its own field", r.name);
        }
        let e = set_parameter(&mut Parameters::default(), "atmosphere", 1.0).unwrap_err();
        assert!(e.to_string() == "'atmosphere' is not a parameter", "{e}");
        let toml = "seed = 1\n[quantities.thrust]\ndist = \"normal\"\nsigma = 1.0\n";
        let e = Spec::parse(toml, "spec.toml").unwrap_err();
        assert!(
            e.to_string().contains(
                "spec.toml: [quantities] 'thrust' is not a parameter a dispersion can vary"
            ),
            "{e}"
        );
    }

    /// The real rocket's quantities are a spec's too: their nominal values
    /// are the defaults or the spec's, a normal's mean defaults to them, and
    /// the open-loop sweep refuses a case that names one.
    #[test]
    fn real_flight_quantities_are_the_closed_loops() {
        let toml = "seed = 3\n[nominal]\nwindScale = 0.5\n[quantities.windScale]\ndist = \"normal\"\nsigma = 0.0\n\
                    [quantities.thrustScale]\ndist = \"normal\"\nsigma = 0.0\n";
        let spec = Spec::parse(toml, "rf.toml").unwrap();
        let case = &spec.sample(1)[0];
        assert_eq!(
            case.values,
            vec![
                ("thrustScale".to_string(), 1.0),
                ("windScale".to_string(), 0.5)
            ]
        );
        assert_eq!(spec.nominal(), Parameters::paper_example(23_000.0));
        let (aero, mass) = rocket_guidance::model::example_tables();
        let r = run_case(&spec, &aero, &mass, case);
        assert!(
            r.failure
                .as_deref()
                .is_some_and(|f| f.contains("closed loop only")),
            "{r:?}"
        );
    }

    #[test]
    fn statistics_are_right_on_known_data() {
        let v: Vec<f64> = (1..=1000).map(f64::from).collect();
        assert_eq!(percentile(&v, 50.0), 500.0);
        assert_eq!(percentile(&v, 99.9), 999.0);
        assert_eq!(percentile(&v, 100.0), 1000.0);
        let a = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert!((spearman(&a, &[2.0, 4.0, 6.0, 8.0, 100.0]) - 1.0).abs() < 1e-12);
        assert!((spearman(&a, &[5.0, 4.0, 3.0, 2.0, 1.0]) + 1.0).abs() < 1e-12);
        // Ties get average ranks: [1, 2.5, 2.5, 4] against [1, 2, 3, 4].
        let r = spearman(&[1.0, 2.0, 2.0, 3.0], &[1.0, 2.0, 3.0, 4.0]);
        assert!((r - 0.9486832980505138).abs() < 1e-12, "{r}");
    }

    #[test]
    fn the_sample_set_is_reproducible_and_follows_the_spec() {
        let spec = Spec::parse(
            "seed = 7\n[quantities.T0]\ndist = \"normal\"\nsigma = 460.0\n[quantities.h0]\ndist = \"uniform\"\nlow = 800.0\nhigh = 1200.0\n",
            "s.toml",
        )
        .unwrap();
        let a = spec.sample(20_000);
        assert_eq!(a, spec.sample(20_000));
        let t: Vec<f64> = a.iter().map(|c| c.values[0].1).collect();
        let h: Vec<f64> = a.iter().map(|c| c.values[1].1).collect();
        assert_eq!(a[0].values[0].0, "T0");
        let mean = t.iter().sum::<f64>() / t.len() as f64;
        let sd = (t.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / t.len() as f64).sqrt();
        assert!(
            (mean - 23_000.0).abs() < 10.0 && (sd - 460.0).abs() < 10.0,
            "{mean} {sd}"
        );
        assert!(h.iter().all(|&x| (800.0..=1200.0).contains(&x)));
        assert!(
            Spec::parse(
                "seed = 1\n[quantities.Tzero]\ndist = \"normal\"\nsigma = 1.0\n",
                "s.toml"
            )
            .unwrap_err()
            .to_string()
            .contains("Tzero")
        );
        assert!(
            Spec::parse(
                "seed = 1\n[quantities.h0]\ndist = \"uniform\"\nlow = 2.0\nhigh = 1.0\n",
                "s.toml"
            )
            .is_err()
        );
    }
}
