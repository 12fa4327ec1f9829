//! The solver's work at one step, below [`super::Guidance`]: the
//! Runge-Kutta-Gill step of (x, V), the path's and the loop's terms of the
//! rates, the differences of the body's attitude, the initial point and the
//! sample at a point.

use super::law::{self, Differences, FixedPoint, IterationOptions};
use super::sample::Sample;
use super::sincos::SinCos;
use crate::error::GuidanceError;
use crate::model::{Conditions, FlightModel, Hints, StageStart};
use crate::vehicle::Stage;

/// One Runge-Kutta-Gill step of (x, V) over `[t, t+h]`, with α given at the
/// stage times t (with its sine and cosine), t+h/2 and t+h. Returns (x, V) at
/// t+h. `start`, when given for (t, x, V) in `stage`, are the conditions there
/// already evaluated (the end of the previous step): they are used instead of
/// evaluating them again. `gust` is the measured wind added to the model's
/// profile ([`super::Guidance::set_gust`]); `WIND` false compiles the
/// still air's arithmetic alone (the gust is then zero).
#[allow(clippy::too_many_arguments)]
pub(crate) fn rk_gill_step<const WIND: bool>(
    model: &FlightModel,
    stage: Stage,
    (t, x, v): (f64, f64, f64),
    h: f64,
    (sc0, a_mid, a1): (SinCos, f64, f64),
    start: Option<&StageStart>,
    gust: [f64; 2],
    hints: &mut Hints,
) -> Result<(f64, f64), GuidanceError> {
    // α at the stages with its cosine: at t from `sc0`, at the other stages by
    // the angle-addition theorem from it (see [`sincos`]).
    let (a0, a_mid, a1) = (
        (sc0.angle, sc0.cos),
        (a_mid, sc0.at(a_mid).cos),
        (a1, sc0.at(a1).cos),
    );
    // The conditions at the start, the previous step's end when given for this
    // very point, else evaluated here (the same values: a function of
    // (t, x, V, stage) alone, so a restored solver continues bit for bit):
    // the first stage, and the atmosphere's reference for the others.
    let evaluated;
    let start = start.filter(|k| k.t == t && k.x == x && k.v == v && k.stage == stage);
    #[cfg(test)]
    crate::cold::shortcuts::count(&crate::cold::shortcuts::REUSE, start.is_some());
    let start = match start {
        Some(k) => k,
        None => {
            evaluated =
                StageStart::from(&model.conditions_in::<WIND>(t, x, v, stage, gust, hints)?);
            &evaluated
        }
    };
    let reference = Some((start.h, start.rho));
    // (Still air: a constant, so that the stages' code carries no wind.)
    let gust = if WIND { gust } else { [0.0; 2] };
    // The inner stages need V̇ only: its look-ups alone (see [`FlightModel::v_dot_at`]).
    let mut rate = |tt: f64,
                    xx: f64,
                    vv: f64,
                    (alpha, cos): (f64, f64)|
     -> Result<(f64, f64), GuidanceError> {
        Ok((
            h * vv,
            h * model.v_dot_in::<WIND>(tt, xx, vv, stage, (alpha, cos), reference, gust, hints)?,
        ))
    };
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let (k1x, k1v) = (h * v, h * model.v_dot_start::<WIND>(start, a0.0, a0.1));
    let (k2x, k2v) = rate(t + 0.5 * h, x + 0.5 * k1x, v + 0.5 * k1v, a_mid)?;
    let (k3x, k3v) = rate(
        t + 0.5 * h,
        x + (r - 0.5) * k1x + (1.0 - r) * k2x,
        v + (r - 0.5) * k1v + (1.0 - r) * k2v,
        a_mid,
    )?;
    let (k4x, k4v) = rate(
        t + h,
        x - r * k2x + (1.0 + r) * k3x,
        v - r * k2v + (1.0 + r) * k3v,
        a1,
    )?;
    let (w2, w3) = (
        2.0 - std::f64::consts::SQRT_2,
        2.0 + std::f64::consts::SQRT_2,
    );
    Ok((
        x + (k1x + w2 * k2x + w3 * k3x + k4x) / 6.0,
        v + (k1v + w2 * k2v + w3 * k3v + k4v) / 6.0,
    ))
}

/// The first two time derivatives of `f(x(t))` from `[f', f'']` (in x) and
/// `[ẋ, ẍ]`: `[f' ẋ, f'' ẋ² + f' ẍ]`.
#[inline]
pub(super) fn chain_rates([f1, f2]: [f64; 2], [x1, x2]: [f64; 2]) -> [f64; 2] {
    [f1 * x1, f2 * x1 * x1 + f1 * x2]
}

/// The first two time derivatives of `f/g` from `[f, ḟ, f̈]` and
/// `[g, ġ, g̈]`: `ḟ/g − f ġ/g²` and `f̈/g − 2ḟġ/g² − f g̈/g² + 2f ġ²/g³`.
#[inline]
pub(super) fn quotient_rates([f, f1, f2]: [f64; 3], [g, g1, g2]: [f64; 3]) -> [f64; 2] {
    [
        f1 / g - f * g1 / (g * g),
        f2 / g - 2.0 * f1 * g1 / (g * g) - f * g2 / (g * g) + 2.0 * f * g1 * g1 / (g * g * g),
    ]
}

/// The path's share of the body's pitch rate and acceleration at a point,
/// `(γ̇, γ̈) = (κ V, κ' V² + κ V̇)`, with V̇ at incidence `alpha`; `None`
/// where the path is straight (κ = κ' = 0: the line, and a curve beyond its
/// last row), so that the straight line's arithmetic is the paper's to the bit.
///
/// **Approximation** (in the step): V̇ at the new point depends on α_i, not
/// yet known when the map is built; it is taken at the predicted α (the
/// extrapolation the Runge-Kutta stages use, error O(Δt³)), which puts an
/// error `κ ∂V̇/∂α · O(Δt³)` into γ̈, far below the O(Δt²) of the differences.
#[inline]
pub(crate) fn path_rates(model: &FlightModel, k: &Conditions, alpha: f64) -> Option<(f64, f64)> {
    let p = &k.path;
    if p.kappa == 0.0 && p.dkappa == 0.0 {
        return None;
    }
    let v_dot = model.v_dot(k, alpha);
    Some((p.kappa * k.v, p.dkappa * (k.v * k.v) + p.kappa * v_dot))
}

/// The law's conditions on the steered trajectory ([`steer`]): the flight
/// path angle `θ(x) + δγ` (gravity's share of G*_κ and of V̇), the
/// curvature `κ + u_f / V²`. The path's κ' is kept: the loop's share of γ̈
/// is added by [`steered_rates`].
#[inline]
pub(crate) fn steered(model: &FlightModel, k: &Conditions, uf: f64, dgamma: f64) -> Conditions {
    let mut s = *k;
    let v2 = k.v * k.v;
    s.path.gamma = k.path.gamma + dgamma;
    (s.path.sin, s.path.cos) = s.path.gamma.sin_cos();
    s.path.kappa = k.path.kappa + uf / v2;
    s.g_star = if k.wind == [0.0; 2] {
        (s.veh.mass * model.g * s.path.cos + s.veh.mass * s.path.kappa * v2) / s.qd
    } else {
        crate::model::g_star(s.veh.mass, model.g, &s.path, k.v, &k.air()) / s.qd
    };
    s
}

/// `(γ̇, γ̈)` on the steered trajectory: `γ̇ = κV + u_f/V` (= the steered
/// κ times V), `γ̈ = κ'V² + κV̇ + u̇_f/V − u_f V̇/V²`, written with the
/// steered κ as `κ'V² + κ_s V̇ + u̇_f/V − 2 u_f V̇/V²` (V̇ at `alpha`, as in
/// [`path_rates`]). Without steering, [`path_rates`].
#[inline]
pub(crate) fn steered_rates(
    model: &FlightModel,
    k: &Conditions,
    alpha: f64,
    accel: Option<(f64, f64)>,
) -> Option<(f64, f64)> {
    let Some((uf, ufd)) = accel else {
        return path_rates(model, k, alpha);
    };
    let (v, p) = (k.v, &k.path);
    let v_dot = model.v_dot(k, alpha);
    Some((
        p.kappa * v,
        p.dkappa * (v * v) + p.kappa * v_dot + ufd / v - 2.0 * uf * v_dot / (v * v),
    ))
}

/// The law's conditions and the body's rates in a wind, at a point: the
/// pitch attitude is γ + δ + α (δ = γ_a − γ, [`crate::wind`]), so the
/// body's rates gain the air path's `(δ̇, δ̈)` on top of the path's
/// `rates` (γ̇, γ̈; none: 0), and G* its term `− m V̇ sin δ / qd` (the
/// balance normal to the air path, docs/equations.md). Returns the
/// conditions with that G* and `(γ̇ + δ̇, γ̈ + δ̈)`.
///
/// **Approximations** (in the step): V̇ at the predicted α, as in
/// [`path_rates`] (G*'s term and δ's rates); V̈, which δ̈ needs (with the
/// weight N/V_a², N the wind's component normal to the path), from
/// `v_ddot`: the three-point backward difference of V̇ over the solver's
/// points (second order; after a breakpoint the two-point one), as the
/// output derivatives take it. With the loop on, δ is taken from the
/// path's direction, not the steered one (an error of |w| δγ / V_a in δ,
/// which the loop itself corrects).
#[inline]
pub(crate) fn in_wind(
    model: &FlightModel,
    k: &Conditions,
    alpha: f64,
    rates: Option<(f64, f64)>,
    v_ddot: impl FnOnce(f64) -> f64,
) -> (Conditions, (f64, f64)) {
    let v_dot = model.v_dot(k, alpha);
    let (g1, g2) = rates.unwrap_or((0.0, 0.0));
    let p = &k.path;
    let v = k.v;
    // ḣ and ḧ along the ground path, the wind's time derivatives by the
    // chain rule from its profile's in h (the measured part is held: none).
    let h_rates = [v * p.sin, v_dot * p.sin + v * g1 * p.cos];
    let [_, dw, ddw] = model.wind.derivatives(k.h);
    let [wx1, wx2] = chain_rates([dw[0], ddw[0]], h_rates);
    let [wz1, wz2] = chain_rates([dw[1], ddw[1]], h_rates);
    let [d1, d2] = crate::wind::air_path_rates(
        [v, v_dot, v_ddot(v_dot)],
        [p.gamma, g1, g2],
        [k.wind, [wx1, wz1], [wx2, wz2]],
    );
    let mut kw = *k;
    kw.g_star -= k.veh.mass * v_dot * k.air().sin_delta / k.qd;
    (kw, (g1 + d1, g2 + d2))
}

/// The differences of the body's pitch rate and acceleration, `q = α̇ + γ̇`,
/// `ε = α̈ + γ̈`, from those of α (14): the same weights b1, c1, the path's
/// rates added to b2, c2. Eq. (12') with these is (12) term for term.
#[inline]
pub(crate) fn body(diff: &Differences, rates: Option<(f64, f64)>) -> Differences {
    match rates {
        None => *diff,
        Some((gd, gdd)) => Differences {
            b2: diff.b2 + gd,
            c2: diff.c2 + gdd,
            ..*diff
        },
    }
}

/// The initial incidence α0 (24)-(27), the conditions at t0 and the air
/// path's rates there (δ̇, δ̈; zero in still air).
///
/// In a wind G* at t0 has the term `− m V̇ sin δ / qd` ([`in_wind`]), and
/// V̇ needs α0: solved first with V̇ at α = 0, then again with V̇ at that
/// α0 (the change of α0 between the two is `∂V̇/∂α` times the first's
/// error, below the tolerance on the example's winds). **Approximation**:
/// V̈(t0) = 0 in δ̈(t0) (no earlier point to difference).
pub(crate) fn initial_point(
    model: &FlightModel,
    t0: f64,
    opts: &IterationOptions,
) -> Result<(Conditions, law::Solution, f64, [f64; 2]), GuidanceError> {
    let l = &model.launch;
    let stage = model.vehicle.stage_at(t0);
    let k = model.conditions(t0, l.x0, l.v0, stage)?;
    // q0 and ε0 are the body's pitch rate and acceleration: the body form
    // of the differences at t0 (α̇ = q0 − κV on a curve).
    let initial = Differences::initial(l.q0, l.eps0);
    if k.wind == [0.0; 2] {
        let fp = FixedPoint::new(&k, &initial);
        // Starting from 0, the first iterate is (27): (E0 − F0)/(D0 + A0 − B0).
        let sol = law::solve(&fp, 0.0, t0, opts)?;
        let beta = law::beta(&k, sol.alpha, l.q0, l.eps0)?;
        return Ok((k, sol, beta, [0.0; 2]));
    }
    let mut alpha = 0.0;
    let mut out = None;
    for _ in 0..2 {
        let (kw, rates) = in_wind(model, &k, alpha, path_rates(model, &k, alpha), |_| 0.0);
        let sol = law::solve(&FixedPoint::new(&kw, &initial), alpha, t0, opts)?;
        alpha = sol.alpha;
        let path = path_rates(model, &k, alpha).unwrap_or((0.0, 0.0));
        out = Some((kw, sol, [rates.0 - path.0, rates.1 - path.1]));
    }
    let (kw, sol, air_rates) = out.expect("two passes");
    let beta = law::beta(&kw, sol.alpha, l.q0, l.eps0)?;
    Ok((kw, sol, beta, air_rates))
}

pub(crate) fn sample(
    k: &Conditions,
    alpha: f64,
    beta: f64,
    q: f64,
    eps: f64,
    it: u32,
    lambda: f64,
) -> Sample {
    Sample {
        t: k.t,
        x: k.x,
        h: k.h,
        v: k.v,
        mach: k.mach,
        alpha,
        beta,
        q,
        eps,
        thrust: k.veh.thrust,
        mass: k.veh.mass,
        rho: k.rho,
        a: k.a,
        iterations: it,
        lambda,
        stage: k.stage,
        gamma: k.path.gamma,
        kappa: k.path.kappa,
        downrange: k.downrange,
    }
}
