//! `rocket-guidance loop-design`: the loop on the measured deviation,
//! linearised, at launch, burn-out and 25 s of the three example thrusts.
//!
//! * The pitch mode: the eigenvalues of the rocket's Jacobian (RocketPlant's
//!   six equations, [`rocket_guidance::plant::derivatives`], by central
//!   differences about the nominal command law's state and β at that time):
//!   the pair with the largest imaginary part.
//! * The loop, sampled: `d̈ = a` (the normal acceleration), `a` the loop's
//!   filtered command `u_f` through the pitch mode as a second-order lag of
//!   unit gain (**conservative**: the law's feed-forward, which cancels the
//!   rocket's own dynamics when the model is right, is not credited), u_f the
//!   command u through the filter's three lags at ω_f, u held over each
//!   communication step H and one step late (a Jacobi master: the plant flies
//!   over a step the `beta_hold` computed before the guidance saw that step's
//!   measurement), `u = −(k_p d + k_d ḋ + k_i Σ d H)`. The continuous part
//!   is discretised exactly (matrix exponential); the poles are the
//!   eigenvalues z of the closed loop, shown as `s = ln(z)/H`.
//!
//! Linear algebra by nalgebra (eigenvalues, matrix exponential).

use super::error::CliError;
use nalgebra::DMatrix;
use rocket_guidance::guidance::steer::LineFeedback;
use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::FlightModel;
use rocket_guidance::plant::derivatives;
use std::fmt::Write as _;
use std::sync::Arc;

/// The pitch mode at one point of the flight.
#[derive(Debug, Clone, Copy)]
pub struct PitchMode {
    /// Time, s.
    pub t: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Dynamic pressure ½ρV², Pa.
    pub q_dyn: f64,
    /// Natural frequency, rad/s.
    pub omega: f64,
    /// Damping ratio.
    pub zeta: f64,
    /// The law's own α-equation mode there (the zero dynamics of the
    /// inversion, which shows in β): `ω² ≈ (C_L^α C_m^β/C_L^β − C_m^α +
    /// T* C_m^β/C_L^β)/J*`, rad/s.
    pub omega_law: f64,
}

/// The pitch mode of the example rocket of thrust `thrust` at time `t`, on
/// the nominal law's trajectory.
pub fn pitch_mode(thrust: f64, t: f64) -> Result<PitchMode, CliError> {
    let model = Arc::new(FlightModel::paper_example(thrust)?);
    let mut g = Guidance::new(model.clone(), SolverOptions::default())?;
    g.step_to(t, |_| {})?;
    let s = *g.current();
    let y = [s.downrange, s.h, s.v, s.gamma, s.gamma + s.alpha, s.q];
    let stage = model.vehicle.stage_at(t);
    let mut jac = DMatrix::<f64>::zeros(6, 6);
    for j in 0..6 {
        let e = 1e-6 * y[j].abs().max(1e-3);
        let (mut up, mut down) = (y, y);
        up[j] += e;
        down[j] -= e;
        let fu = derivatives(&model, stage, t, &up, s.beta, 1.0)?;
        let fd = derivatives(&model, stage, t, &down, s.beta, 1.0)?;
        for i in 0..6 {
            jac[(i, j)] = (fu[i] - fd[i]) / (2.0 * e);
        }
    }
    let pair = jac
        .complex_eigenvalues()
        .iter()
        .copied()
        .max_by(|a, b| a.im.abs().total_cmp(&b.im.abs()))
        .ok_or(CliError::NoEigenvalues { thrust, t })?;
    let omega = pair.norm();
    let k = model.conditions(t, s.x, s.v, stage)?;
    let c = &k.aero;
    let omega_law = ((c.cla * c.cmb / c.clb - c.cma + k.t_star * c.cmb / c.clb) / k.j_star).sqrt();
    Ok(PitchMode {
        omega_law,
        t,
        v: s.v,
        q_dyn: 0.5 * s.rho * s.v * s.v,
        omega,
        zeta: -pair.re / omega,
    })
}

/// The closed-loop poles `s = ln(z)/H` of the sampled loop with the pitch
/// mode `(ω_p, ζ_p)` in series (or none).
pub fn loop_poles(
    design: &LineFeedback,
    h: f64,
    pitch: Option<(f64, f64)>,
) -> Vec<nalgebra::Complex<f64>> {
    let g = design.gains();
    let wf = design.filter_rate();
    // Continuous states: d, ḋ, [a, ȧ,] y1, y2, y3; input u.
    let np = if pitch.is_some() { 2 } else { 0 };
    let n = 5 + np;
    let (y1, y2, y3) = (2 + np, 3 + np, 4 + np);
    let mut a = DMatrix::<f64>::zeros(n + 1, n + 1);
    a[(0, 1)] = 1.0;
    match pitch {
        Some((wp, zp)) => {
            a[(1, 2)] = 1.0;
            a[(2, 3)] = 1.0;
            a[(3, 2)] = -wp * wp;
            a[(3, 3)] = -2.0 * zp * wp;
            a[(3, y3)] = wp * wp;
        }
        None => a[(1, y3)] = 1.0,
    }
    a[(y1, y1)] = -wf;
    a[(y1, n)] = wf;
    a[(y2, y1)] = wf;
    a[(y2, y2)] = -wf;
    a[(y3, y2)] = wf;
    a[(y3, y3)] = -wf;
    let e = (a * h).exp();
    // Discrete states: x (n), I, u_prev.
    let m = n + 2;
    let mut f = DMatrix::<f64>::zeros(m, m);
    for i in 0..n {
        for j in 0..n {
            f[(i, j)] = e[(i, j)];
        }
        f[(i, n + 1)] = e[(i, n)];
    }
    f[(n, 0)] = h;
    f[(n, n)] = 1.0;
    f[(n + 1, 0)] = -g.kp;
    f[(n + 1, 1)] = -g.kd;
    f[(n + 1, n)] = -g.ki;
    f.complex_eigenvalues().iter().map(|z| z.ln() / h).collect()
}

/// The report: a markdown text.
pub fn report(design: &LineFeedback) -> Result<String, CliError> {
    let mut t = String::new();
    let g = design.gains();
    let _ = writeln!(
        t,
        "# The loop on the measured deviation, linearised\n\n\
         Design: omega = {} rad/s, zeta = {}, integral pole a = {:.4} rad/s; gains k_p = {:.4} 1/s^2, \
         k_d = {:.4} 1/s, k_i = {:.4} 1/s^3; the filter's three lags at omega_f = {} rad/s. The design poles \
         of d'' = u with the filter: {}.\n",
        design.bandwidth,
        design.damping,
        design.integral,
        g.kp,
        g.kd,
        g.ki,
        design.filter_rate(),
        fmt_poles(
            &loop_poles(design, 1e-5, None)
                .into_iter()
                .filter(|s| s.norm() < 1e3)
                .collect::<Vec<_>>()
        )
    );
    let _ = writeln!(
        t,
        "## The rocket's pitch mode and the law's alpha-equation mode\n\n\
         omega_p, zeta_p: the eigenvalues of the rocket's Jacobian on the nominal trajectory (the plant's \
         short period under a fixed beta). omega_law: the law's own alpha-equation oscillator, the \
         zero dynamics of the inversion that shows in beta.\n\n\
         | T0 [N] | t [s] | V [m/s] | q [kPa] | omega_p [rad/s] | f_p [Hz] | zeta_p | omega_law [rad/s] | f_law [Hz] |\n|---|---|---|---|---|---|---|---|---|"
    );
    let tau = std::f64::consts::TAU;
    let mut modes = Vec::new();
    for thrust in [23_000.0, 50_000.0, 100_000.0] {
        for time in [0.0, 3.0, 25.0] {
            let p = pitch_mode(thrust, time)?;
            let _ = writeln!(
                t,
                "| {thrust} | {} | {:.1} | {:.1} | {:.2} | {:.2} | {:.4} | {:.1} | {:.2} |",
                p.t,
                p.v,
                p.q_dyn / 1e3,
                p.omega,
                p.omega / tau,
                p.zeta,
                p.omega_law,
                p.omega_law / tau
            );
            modes.push((thrust, p));
        }
    }
    let _ = writeln!(
        t,
        "\n## Closed-loop poles, sampled at H, the pitch mode in series\n\n\
         The loop's own poles (|s| < omega_f / 3), the filter's, the pitch pair (the two nearest the \
         rocket's own), the least damping ratio of the loop's and the filter's, and the largest |z| (the \
         poles at z = 0, the one-step delay's, are left out).\n\n\
         | T0 [N] | t [s] | H [ms] | loop poles s [rad/s] | filter poles s [rad/s] | pitch pair s [rad/s] | least damping | max abs(z) |\n|---|---|---|---|---|---|---|---|"
    );
    for (thrust, p) in &modes {
        for h in [1e-3, 2e-3, 5e-3, 1e-2, 2e-2] {
            let c = classify(design, h, p);
            let _ = writeln!(
                t,
                "| {thrust} | {} | {} | {} | {} | {} | {:.3} | {:.5} |",
                p.t,
                h * 1e3,
                fmt_poles(&c.outer),
                fmt_poles(&c.filter),
                fmt_poles(&c.pitch),
                c.least_damping,
                c.max_z
            );
        }
    }
    Ok(t)
}

/// The closed-loop poles of one case, sorted out.
#[derive(Debug, Clone)]
pub struct Poles {
    /// The loop's own (|s| < ω_f/3).
    pub outer: Vec<nalgebra::Complex<f64>>,
    /// The filter's.
    pub filter: Vec<nalgebra::Complex<f64>>,
    /// The two nearest the rocket's pitch pair.
    pub pitch: Vec<nalgebra::Complex<f64>>,
    /// Least damping ratio of `outer` and `filter`.
    pub least_damping: f64,
    /// Largest |z| of all.
    pub max_z: f64,
}

/// [`loop_poles`] with the pitch mode `p` in series, sorted out; the poles
/// at z ≈ 0 (|z| < 1e-4) are dropped.
pub fn classify(design: &LineFeedback, h: f64, p: &PitchMode) -> Poles {
    let all = loop_poles(design, h, Some((p.omega, p.zeta)));
    let max_z = all.iter().map(|s| (s * h).exp().norm()).fold(0.0, f64::max);
    let mut live: Vec<_> = all
        .into_iter()
        .filter(|s| (s * h).exp().norm() > 1e-4)
        .collect();
    let open = nalgebra::Complex::new(-p.zeta * p.omega, p.omega * (1.0 - p.zeta * p.zeta).sqrt());
    live.sort_by(|a, b| {
        let da = (a - open).norm().min((a - open.conj()).norm());
        let db = (b - open).norm().min((b - open.conj()).norm());
        da.total_cmp(&db)
    });
    let pitch: Vec<_> = live.drain(..2.min(live.len())).collect();
    let (outer, filter): (Vec<_>, Vec<_>) = live
        .into_iter()
        .partition(|s| s.norm() < design.filter_rate() / 3.0);
    let least_damping = outer
        .iter()
        .chain(&filter)
        .map(|s| -s.re / s.norm())
        .fold(f64::INFINITY, f64::min);
    Poles {
        outer,
        filter,
        pitch,
        least_damping,
        max_z,
    }
}

fn fmt_poles(s: &[nalgebra::Complex<f64>]) -> String {
    let mut v: Vec<_> = s.iter().filter(|s| s.im >= -1e-9).collect();
    v.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    v.iter()
        .map(|s| {
            if s.im.abs() < 1e-9 {
                format!("{:.3}", s.re)
            } else {
                format!("{:.3} ± {:.3}i", s.re, s.im)
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    /// At a tiny step and without the pitch mode the sampled loop's poles
    /// are the roots of the continuous closed loop's characteristic
    /// polynomial, written independently:
    /// `s³ (s + ω_f)³ + ω_f³ (k_d s² + k_p s + k_i) = 0`.
    #[test]
    fn the_sampled_poles_tend_to_the_continuous_ones() {
        let d = LineFeedback::default();
        let g = d.gains();
        let wf = d.filter_rate();
        let poly = |s: Complex<f64>| {
            s * s * s * (s + wf).powi(3) + wf.powi(3) * (g.kd * s * s + g.kp * s + g.ki)
        };
        let poles: Vec<_> = loop_poles(&d, 1e-5, None)
            .into_iter()
            .filter(|s| s.norm() < 1e3)
            .collect();
        assert_eq!(poles.len(), 6, "{poles:?}");
        for s in poles {
            let scale = (s.norm() + wf).powi(6);
            assert!(
                poly(s).norm() < 1e-3 * scale,
                "{s}: {}",
                poly(s).norm() / scale
            );
        }
    }

    /// The rocket's pitch mode from the six-state Jacobian against the
    /// classical short-period approximation in (α, q) written from the
    /// plant's equations: `ω² = −Z_α M_q − M_α`, with `Z_α = (T + qd S
    /// C_L^α)/(mV)`, `M_α = qd S (l C_m^α − ξ C_L^α)/J`, `M_q = qd S l²
    /// C_m^q/(2VJ)`: within 10 % in frequency.
    #[test]
    fn the_pitch_mode_is_the_short_period() {
        for (thrust, t) in [(23_000.0, 0.0), (50_000.0, 3.0), (100_000.0, 25.0)] {
            let p = pitch_mode(thrust, t).unwrap();
            let model = FlightModel::paper_example(thrust).unwrap();
            let mut g = Guidance::new(Arc::new(model.clone()), SolverOptions::default()).unwrap();
            g.step_to(t, |_| {}).unwrap();
            let s = *g.current();
            let k = model
                .conditions(t, s.x, s.v, model.vehicle.stage_at(t))
                .unwrap();
            let (c, veh, vp) = (&k.aero, &k.veh, model.vehicle.params());
            let (qs, l) = (k.qd, vp.ref_length);
            let z_a = (veh.thrust + qs * c.cla) / (veh.mass * s.v);
            let m_a = qs * (l * c.cma - veh.xi * c.cla) / veh.j;
            let m_q = qs * l * l * c.cmq / (2.0 * s.v * veh.j);
            let omega = (-z_a * m_q - m_a).sqrt();
            assert!(
                (p.omega / omega - 1.0).abs() < 0.1,
                "{thrust} {t}: {} vs {omega}",
                p.omega
            );
            assert!(p.zeta > 0.0, "{p:?}");
        }
    }

    /// The design holds for communication steps up to 20 ms at launch,
    /// burn-out and 25 s of the three thrusts, the pitch mode in series:
    /// every pole inside the unit circle, the loop's and the filter's
    /// damped at least 0.4, the loop's own below 4.5 rad/s (0.7 Hz; measured
    /// 3.9 at most: a factor 5 at least below the rocket's pitch mode, 8
    /// below the law's α mode),
    /// and the pitch pair within 5 % of the rocket's own (the loop leaves
    /// it alone).
    #[test]
    fn the_loop_is_stable_and_separated_from_the_pitch_modes() {
        let d = LineFeedback::default();
        for thrust in [23_000.0, 50_000.0, 100_000.0] {
            for t in [0.0, 3.0, 25.0] {
                let p = pitch_mode(thrust, t).unwrap();
                for h in [1e-3, 2e-3, 5e-3, 1e-2, 2e-2] {
                    let c = classify(&d, h, &p);
                    let what = format!("T0 {thrust}, t {t}, H {h}: {c:?}");
                    assert!(c.max_z < 1.0, "{what}");
                    assert!(c.least_damping >= 0.4, "{what}");
                    assert_eq!(c.outer.len(), 4, "{what}");
                    let fastest = c.outer.iter().map(|s| s.norm()).fold(0.0, f64::max);
                    assert!(fastest < 4.5, "{what}");
                    assert!(
                        5.0 * fastest < p.omega && 8.0 * fastest < p.omega_law,
                        "{what}"
                    );
                    for s in &c.pitch {
                        assert!((s.norm() / p.omega - 1.0).abs() < 0.05, "{what}");
                    }
                }
            }
        }
    }
}
