//! The paper's solver: Runge-Kutta-Gill for (x, V), backward differences and a
//! contracting fixed-point iteration for α, and β from the moment equation.
//!
//! One internal step from `t_{i−1}` to `t_i` (all in the law of the step's stage):
//!
//! 1. **Predict α at the Runge-Kutta stage times** `t_{i−1} + Δt/2` and `t_i` from
//!    the α history: the quadratic through `α_{i−1}, α_{i−2}, α_{i−3}`
//!    extrapolated (at steps 1 and 2 the polynomial through α0, q0, ε0 and the
//!    values known so far).
//! 2. **Advance (x, V)** by one Runge-Kutta-Gill step of `ẋ = V`,
//!    `V̇ = (T cos α − D)/m − g sin θ` (13.a, 13.b). Gill's variant is the
//!    paper's; it has the stage times and the order of the classical RK4 and
//!    differs only in the weights (chosen by Gill to curb round-off with little
//!    storage), so either gives the same 4th order here. The first stage
//!    reuses the previous step's end conditions; the three inner stages look
//!    up only what V̇ needs, with the density from the step's start by a series
//!    ([`FlightModel::v_dot_at`], [`crate::atmosphere::Atmosphere::near`]).
//! 3. **Solve for α_i**: with `α̇_i = b1 α_i + b2`, `α̈_i = c1 α_i + c2` (14, 16,
//!    `differences`) eq. (12) becomes the fixed point `α = f(α)` (17)-(19),
//!    iterated from `α_{i−1}` (23) until the bound (22) is below the tolerance
//!    ([`law::solve`]; λ from the slope of f after the first iterate, from the
//!    ratio of changes after that). sin α and cos α come from the state,
//!    carried by the angle addition (`sincos`, [`REANCHOR_STEPS`]).
//! 4. Optionally (**corrector**), redo 2 and 3 once with α at the stage times
//!    interpolated through the new α_i instead of extrapolated.
//! 5. **β_i** from (10) with α̇_i, α̈_i from (14) ([`law::beta`]).
//!
//! In a wind ([`FlightModel::wind`], the forecast, plus the measured wind of
//! [`Guidance::set_gust`]) the same steps with the air-relative velocity:
//! the air's qd and Mach number, V̇ from the balance along the air path,
//! G* with the wind's terms and the body's rates with the air path's
//! (`in_wind`; docs/equations.md, "The law in a known wind"). In still air
//! none of it runs: the paper's arithmetic to the bit.
//!
//! The α-equation's dynamics, which the output shows and the docs of the crate
//! describe: solved for α̈, (12) is a lightly damped oscillator (natural
//! frequency `ω² ≈ (C_L^α C_m^β/C_L^β − C_m^α + T* C_m^β/C_L^β)/J*`, damping
//! `2ζω ≈ −(l/2V) C_m^q / J*`), excited at t = 0 when q0 is not the
//! quasi-steady rate, and at the breakpoints. The backward differences damp it
//! at coarse steps. As C_L^β → 0, ω → ∞: α and V stay well defined (the limit is
//! the force balance `T* sin α + α C_L^α = G*`), but β, which then carries
//! `J* α̈ / C_m^β`, shows impulses at those instants whose discrete height grows
//! like 1/Δt.
//!
//! Everything here is pure computation on in-memory data: no I/O, no global
//! state. [`Guidance`] is cheap to clone (the model is shared through an `Arc`,
//! the solver state is a few hundred bytes of plain data), `Send` and `Sync`,
//! and can be stepped to any time ([`Guidance::step_to`]) or run to the end
//! ([`Guidance::run`]); for the same grid both give identical numbers.

pub(crate) mod differences;
pub mod halving;
pub mod hold;
pub mod law;
pub mod naive;
pub mod rates;
pub mod saved;
pub(crate) mod sincos;
pub mod steer;

use crate::error::GuidanceError;
use crate::grid;
// Defined with the registry (`crate::params`).
use crate::model::{Conditions, FlightModel, Hints, StageStart};
pub use crate::params::SolverOptions;
use crate::vehicle::Stage;
use law::FixedPoint;
pub use saved::SavedState;
use sincos::SinCos;
use std::sync::Arc;
use steer::{LineFeedback, Measurement, Steering};

mod point;
mod sample;
mod state;
use point::*;
pub use sample::{Diagnostics, Impulse, ImpulseMeter, Sample, Trajectory};
use state::State;

/// Every this many steps the sine and cosine of α are taken from libm
/// instead of carried by the angle addition, which bounds the drift of the
/// carried values (measured: about a quarter ulp per step, 17.5 ulp at most
/// over the example) to rounding level. Part of the method's arithmetic: a
/// state restored anywhere continues bit for bit.
pub const REANCHOR_STEPS: u64 = 64;

/// The solver: a shared model and its own state.
#[derive(Debug)]
pub struct Guidance {
    model: Arc<FlightModel>,
    options: SolverOptions,
    state: State,
    /// What the next step's first Runge-Kutta stage needs of the conditions
    /// at the last point (a cache: checked against (t, x, V, stage) before
    /// use).
    last: Option<StageStart>,
    /// Table-interval hints of the last look-ups (change no value).
    hints: Hints,
    /// The measured wind added to the model's profile, m/s, held until
    /// changed ([`Guidance::set_gust`]).
    gust: [f64; 2],
}

impl Clone for Guidance {
    fn clone(&self) -> Self {
        Guidance {
            model: self.model.clone(),
            options: self.options,
            state: self.state,
            last: self.last,
            hints: self.hints,
            gust: self.gust,
        }
    }

    /// In place: one copy of the state, no new value moved in, and the
    /// model's count left alone when both share it (two atomic operations
    /// fewer): a look-ahead into a solver kept for it allocates nothing.
    fn clone_from(&mut self, source: &Self) {
        if !Arc::ptr_eq(&self.model, &source.model) {
            self.model = source.model.clone();
        }
        self.options = source.options;
        self.state = source.state;
        self.last = source.last;
        self.hints = source.hints;
        self.gust = source.gust;
    }
}

impl Guidance {
    /// Sets up the solver at t = 0: validates the options and computes α0 by
    /// the fixed point (24)-(27) and β0 by (10).
    pub fn new(model: Arc<FlightModel>, options: SolverOptions) -> Result<Self, GuidanceError> {
        options.validate()?;
        let t0 = 0.0;
        let (k, sol, beta, [d1, d2]) = initial_point(&model, t0, &options.iteration)?;
        let l = model.launch;
        // α̇(t0), α̈(t0) from the body's q0, ε0, less the path's rates and
        // (in a wind) the air path's.
        let mut rates0 = match path_rates(&model, &k, sol.alpha) {
            None => [l.q0, l.eps0],
            Some((gd, gdd)) => [l.q0 - gd, l.eps0 - gdd],
        };
        if k.wind != [0.0; 2] {
            rates0 = [rates0[0] - d1, rates0[1] - d2];
        }
        let history = rates::History::start((t0, beta, model.v_dot(&k, sol.alpha), l.eps0), rates0);
        let mut diagnostics = Diagnostics::default();
        diagnostics.record(&k, sol.iterations, sol.lambda);
        let s = sample(
            &k,
            sol.alpha,
            beta,
            l.q0,
            l.eps0,
            sol.iterations,
            sol.lambda,
        );
        Ok(Guidance {
            state: State {
                t: t0,
                x: l.x0,
                v: l.v0,
                hist_t: [t0; 3],
                hist_alpha: [sol.alpha; 3],
                sin_cos: {
                    let (s, c) = sol.alpha.sin_cos();
                    [s, c]
                },
                count: 1,
                t0,
                rates0,
                sample: s,
                diagnostics,
                steer: Steering::default(),
                history,
            },
            model,
            options,
            last: Some(StageStart::from(&k)),
            hints: Hints::default(),
            gust: [0.0; 2],
        })
    }

    /// The model.
    pub fn model(&self) -> &Arc<FlightModel> {
        &self.model
    }

    /// The options.
    pub fn options(&self) -> &SolverOptions {
        &self.options
    }

    /// The last point computed.
    pub fn current(&self) -> &Sample {
        &self.state.sample
    }

    /// The state, to save ([`Guidance::restore`] goes back to it).
    pub fn save(&self) -> SavedState {
        SavedState::from(&self.state)
    }

    /// Puts back a state taken from [`Guidance::save`] of a solver on the
    /// same model and options. A state from outside (a deserialized
    /// snapshot) is checked first ([`SavedState::check`]); a bad one is
    /// refused and the solver is unchanged.
    pub fn restore(&mut self, saved: SavedState) -> Result<(), GuidanceError> {
        saved.check()?;
        self.state = State::from(&saved);
        self.last = None;
        Ok(())
    }

    /// The solver's counters (steps, halvings, iterations, clamps).
    pub fn diagnostics(&self) -> &Diagnostics {
        &self.state.diagnostics
    }

    /// The measured wind `[w_x, w_z]` (m/s, the ground frame's components as
    /// the profile's, [`crate::wind`]) added to the model's profile from the
    /// next step on, held until changed. Refused, changing nothing, unless
    /// finite.
    pub fn set_gust(&mut self, gust: [f64; 2]) -> Result<(), GuidanceError> {
        use crate::error::require;
        require("w_x", gust[0], true, "a measured wind in m/s")?;
        require("w_z", gust[1], true, "a measured wind in m/s")?;
        if gust != self.gust {
            self.gust = gust;
            // The last point's conditions were taken in the old wind.
            self.last = None;
        }
        Ok(())
    }

    /// The measured wind added to the profile ([`Guidance::set_gust`]).
    pub fn gust(&self) -> [f64; 2] {
        self.gust
    }

    /// Replaces the position and speed (measured-state mode): the next step
    /// starts from (x, V) instead of the solver's own values; the α history is
    /// kept. Refused unless both are finite and V > 0.
    pub fn set_position_speed(&mut self, x: f64, v: f64) -> Result<(), GuidanceError> {
        use crate::error::require;
        require("x_in", x, true, "a measured distance in m")?;
        require("V_in", v, v > 0.0, "a measured speed > 0 m/s")?;
        self.state.x = x;
        self.state.v = v;
        Ok(())
    }

    /// Closes the loop on the measured deviation at the current point
    /// ([`steer`]): the command `u = −(k_p d + k_d ḋ + k_i ∫d)` with
    /// `ḋ = V sin(γ_m − θ(x_m))` (V the solver's), held until the next call;
    /// then `∫d += d · dt` (dt the coming communication step). Returns u,
    /// m/s². Refused, changing nothing, unless the measurement is finite and
    /// the design valid.
    pub fn steer(
        &mut self,
        design: &LineFeedback,
        m: Measurement,
        dt: f64,
    ) -> Result<f64, GuidanceError> {
        self.steer_with(design, m, dt, true)
    }

    /// [`Guidance::steer`], the integral of the deviation grown over the
    /// coming step only if `integrate`: a unit whose command is clipped at
    /// the canards' stop holds it (anti-windup by conditional integration:
    /// the loop cannot deliver more, and an integral grown meanwhile would
    /// overshoot once the stop is left).
    pub fn steer_with(
        &mut self,
        design: &LineFeedback,
        m: Measurement,
        dt: f64,
        integrate: bool,
    ) -> Result<f64, GuidanceError> {
        use crate::error::require;
        design.validate()?;
        m.check()?;
        require("dt", dt, dt >= 0.0, "a communication step >= 0 s")?;
        let g = design.gains();
        let theta = self.model.path.point(m.x).gamma;
        let d_dot = self.state.v * (m.gamma - theta).sin();
        // The solver's flight-path angle is the measured one from here on:
        // δγ relative to the path's angle at the solver's own x.
        let dgamma = m.gamma - self.model.path.point(self.state.x).gamma;
        let s = &mut self.state.steer;
        let u = -(g.kp * m.deviation + g.kd * d_dot + g.ki * s.integral);
        s.on = true;
        s.rate = design.filter_rate();
        s.command = u;
        s.dgamma = dgamma;
        if integrate {
            s.integral += m.deviation * dt;
        }
        Ok(u)
    }

    /// The first and second time derivatives of the outputs at the current
    /// point. x, V, α, q and β from the solver's own points ([`rates`]); the
    /// others analytically from those, with `ẋ = V` along the path
    /// (γ = θ(x), κ = θ'(x)):
    ///
    /// * `γ̇ = κV`, `γ̈ = κ'V² + κV̇`; `κ̇ = κ'V`, `κ̈ = κ''V² + κ'V̇`
    ///   (κ' = dκ/ds, κ'' = d²κ/ds² of the path's spline), plus, with the
    ///   loop on, its share: γ and κ are then the flown ones, `θ(x) + δγ`
    ///   and `κ + k` (`k = u_f/V²`, `δγ̇ = kV`), so γ̇ gains `kV`, γ̈
    ///   `k̇V + kV̇`, κ̇ and κ̈ the loop's k̇, k̈;
    /// * `ḣ = V sin γ`, `ḧ = V̇ sin γ + V γ̇ cos γ`; the downrange distance
    ///   the same with cos γ and −sin γ;
    /// * Mach `M = V/A`, `A(t) = a(h(t))`: `Ṁ = V̇/A − V Ȧ/A²`,
    ///   `M̈ = V̈/A − 2V̇Ȧ/A² − V Ä/A² + 2V Ȧ²/A³`, `Ȧ = a' ḣ`,
    ///   `Ä = a'' ḣ² + a' ḧ` ([`crate::atmosphere::Atmosphere::sound_speed_rates`]);
    ///   V̈ is the differences' (second order); in a wind the Mach number
    ///   is V_a/a, and its rates are still V/a's (**approximation**: the
    ///   airspeed's own rates are not kept; the error is the along-path
    ///   wind's rate over a);
    /// * thrust and mass from their laws ([`crate::vehicle::Vehicle::mass_thrust_rates`]),
    ///   the stage's: at a breakpoint the left limit's, as the values are;
    /// * the loop's curvature `k = u_f/V²` from the filter's lags
    ///   (`u̇_f = ω_f (y₂ − y₃)`, `ü_f = ω_f² (y₁ − 2y₂ + y₃)`):
    ///   `k̇ = u̇_f/V² − 2u_f V̇/V³`,
    ///   `k̈ = ü_f/V² − 4u̇_f V̇/V³ − 2u_f V̈/V³ + 6u_f V̇²/V⁴`.
    ///
    /// **Approximation** (named): x advances at V, also on the steered
    /// trajectory (see [`steer`]), so γ's and κ's rates are the path's at
    /// the solver's x.
    pub fn output_rates(&self) -> rates::OutputRates {
        let mut r = self.state.history.rates(self.state.v);
        let s = &self.state.sample;
        let m = &*self.model;
        let (v, [v1, v2]) = (s.v, r.v);
        let st = &self.state.steer;
        if st.on {
            let (y, w, vs) = (st.filter, st.rate, self.state.v);
            let (u, u1, u2) = (y[2], w * (y[1] - y[2]), w * w * (y[0] - 2.0 * y[1] + y[2]));
            let (vv, vvv) = (vs * vs, vs * vs * vs);
            r.kappa_loop = [
                u1 / vv - 2.0 * u * v1 / vvv,
                u2 / vv - 4.0 * u1 * v1 / vvv - 2.0 * u * v2 / vvv + 6.0 * u * v1 * v1 / (vv * vv),
            ];
        }
        let p = m.path.point(s.x);
        let (k, k1, k2) = (p.kappa, p.dkappa, m.path.dkappa_rate(s.x));
        // γ and κ are the trajectory's flown: the path's plus the loop's
        // (δγ̇ = u_f/V = k_loop V).
        let kl = self.feedback_curvature();
        r.gamma = [
            (k + kl) * v,
            k1 * v * v + k * v1 + r.kappa_loop[0] * v + kl * v1,
        ];
        r.kappa = [
            k1 * v + r.kappa_loop[0],
            k2 * v * v + k1 * v1 + r.kappa_loop[1],
        ];
        // h and the downrange distance are the path's at x.
        let (sin, cos, g1) = (p.sin, p.cos, k * v);
        r.h = [v * sin, v1 * sin + v * g1 * cos];
        r.downrange = [v * cos, v1 * cos - v * g1 * sin];
        let [a, a_h, a_hh] = m
            .atmosphere
            .sound_speed_rates(s.h)
            .unwrap_or([s.a, 0.0, 0.0]);
        let [a1, a2] = chain_rates([a_h, a_hh], r.h);
        r.mach = quotient_rates([v, v1, v2], [a, a1, a2]);
        (r.mass, r.thrust) = m.vehicle.mass_thrust_rates(s.t, s.stage);
        r
    }

    /// The loop's share of the curvature flown at the current point,
    /// `u_f / V²` (rad/m; 0 before the loop is closed).
    pub fn feedback_curvature(&self) -> f64 {
        let s = &self.state;
        s.steer.filter[2] / (s.v * s.v)
    }

    /// Advances to `target` (s) with steps no larger than Δt that land on the
    /// breakpoints and on `target`, calling `on_sample` with each new point.
    /// On error the solver stays at its last good point.
    pub fn step_to(
        &mut self,
        target: f64,
        mut on_sample: impl FnMut(&Sample),
    ) -> Result<(), GuidanceError> {
        self.step_while(target, |s| {
            on_sample(s);
            true
        })
        .map(drop)
    }

    /// [`Guidance::step_to`], asking `keep_going` after each new point:
    /// `Ok(false)` if it said stop (the solver stays at that point, short
    /// of `target`), `Ok(true)` at `target`.
    pub fn step_while(
        &mut self,
        target: f64,
        mut keep_going: impl FnMut(&Sample) -> bool,
    ) -> Result<bool, GuidanceError> {
        let from = self.state.t;
        if !target.is_finite() {
            return Err(GuidanceError::BadStep {
                from,
                to: target,
                why: "the target time is not finite",
            });
        }
        if target < from - grid::TIME_SLACK {
            return Err(GuidanceError::BadStep {
                from,
                to: target,
                why: "the target lies in the past",
            });
        }
        while let Some(stretch) = grid::next_stretch(
            &self.model.vehicle,
            self.state.t,
            target,
            self.options.dt,
            self.options.refinement,
        ) {
            for k in 1..=stretch.steps {
                self.step(stretch.time(k), stretch.stage)?;
                if !keep_going(&self.state.sample) {
                    return Ok(false);
                }
            }
        }
        Ok(true)
    }

    /// Looks `h` seconds ahead without moving: [`Guidance::look_ahead_to`]
    /// the time `t + h`.
    pub fn look_ahead(&self, h: f64) -> Result<(Impulse, Guidance), GuidanceError> {
        self.look_ahead_to(self.state.t + h)
    }

    /// Looks ahead to `target` (s) without moving: the command's
    /// [`Impulse`] over `[t, target]` and the solver there (a clone stepped
    /// there, the same numbers as stepping this one to `target`).
    pub fn look_ahead_to(&self, target: f64) -> Result<(Impulse, Guidance), GuidanceError> {
        let mut ahead = self.clone();
        let mut meter = ImpulseMeter::new(self.state.t, self.state.sample.beta);
        ahead.step_to(target, |s| meter.add(s.t, s.beta))?;
        Ok((meter.finish(), ahead))
    }

    /// Runs from the current point to `t_final`, keeping every point.
    pub fn run(&mut self, t_final: f64) -> Trajectory {
        self.run_while(t_final, |_| true).0
    }

    /// [`Guidance::run`], asking `keep_going` after each new point (a
    /// caller's interruption: false ends the run there); with whether it
    /// ended at `t_final` or at an error (`false`: stopped by `keep_going`).
    pub fn run_while(
        &mut self,
        t_final: f64,
        mut keep_going: impl FnMut(&Sample) -> bool,
    ) -> (Trajectory, bool) {
        let mut samples = vec![self.state.sample];
        let run = self.step_while(t_final, |s| {
            samples.push(*s);
            keep_going(s)
        });
        let (finished, error) = match run {
            Ok(finished) => (finished, None),
            Err(e) => (true, Some(e)),
        };
        let trajectory = Trajectory {
            samples,
            diagnostics: self.state.diagnostics,
            error,
        };
        (trajectory, finished)
    }

    /// One internal step to `t_new` in `stage`; commits only on success.
    /// Compiled twice: without the loop's arithmetic (the paper's law, the
    /// same code as before the loop existed) and with it.
    #[inline]
    fn step(&mut self, t_new: f64, stage: Stage) -> Result<(), GuidanceError> {
        if !self.model.is_still(self.gust) {
            return self.step_in_wind(t_new, stage);
        }
        if self.state.steer.on {
            self.step_with::<true, false>(t_new, stage)
        } else {
            self.step_with::<false, false>(t_new, stage)
        }
    }

    /// [`Guidance::step`] in a wind: out of line, so that the still air's
    /// step is compiled (and inlined) as if the wind's did not exist.
    #[inline(never)]
    #[cold]
    fn step_in_wind(&mut self, t_new: f64, stage: Stage) -> Result<(), GuidanceError> {
        if self.state.steer.on {
            self.step_with::<true, true>(t_new, stage)
        } else {
            self.step_with::<false, true>(t_new, stage)
        }
    }

    /// [`Guidance::step`], steering or not, in still air or a wind (the
    /// still air's compiled without the wind's arithmetic).
    #[inline]
    fn step_with<const STEER: bool, const WIND: bool>(
        &mut self,
        t_new: f64,
        stage: Stage,
    ) -> Result<(), GuidanceError> {
        let model = &*self.model;
        // The few fields the step reads (not a copy of the whole state).
        let (t0, x0, v0) = (self.state.t, self.state.x, self.state.v);
        let (hist_t, hist_alpha) = (self.state.hist_t, self.state.hist_alpha);
        let h = t_new - t0;
        let t_mid = t0 + 0.5 * h;
        let alpha_prev = hist_alpha[0];
        let diff = self.state.differences(t_new);
        let it = &self.options.iteration;

        let sc_prev = if self.state.count.is_multiple_of(REANCHOR_STEPS) {
            SinCos::new(alpha_prev)
        } else {
            let [sin, cos] = self.state.sin_cos;
            SinCos {
                angle: alpha_prev,
                sin,
                cos,
            }
        };
        let alphas = (
            sc_prev,
            self.state.predict(t_mid),
            self.state.predict(t_new),
        );
        let start = self.last.as_ref();
        let mut hints = self.hints;
        // The loop's filter over the step (exact), when steering.
        let steer = &self.state.steer;
        let filter = STEER.then(|| (steer.filter_at(0.5 * h), steer.filter_at(h)));
        // The law's conditions: the path's, or (steering) the steered
        // trajectory's, with the loop's (u_f, u̇_f) and δγ at the step's end
        // (the Runge-Kutta stages keep the path's: `last` stays unsteered).
        let steer_at = |k: &Conditions| -> Option<(Conditions, (f64, f64), f64)> {
            filter.map(|(mid, end)| {
                // δγ̇ = u_f / V by Simpson's rule, V at the middle the mean
                // of its ends.
                let u0 = steer.filter[2];
                let dgamma =
                    steer.dgamma + h / 6.0 * (u0 / v0 + 8.0 * mid[2] / (v0 + k.v) + end[2] / k.v);
                let accel = steer.accel(&end);
                (steered(model, k, accel.0, dgamma), accel, dgamma)
            })
        };
        let gust = self.gust;
        let new_stage = stage != self.state.sample.stage;
        let history = &self.state.history;
        // The law's conditions and the body's rates: α's differences plus
        // the path's γ̇, γ̈ (V̇ at the predicted α, see [`path_rates`]) and,
        // in a wind, the air path's δ̇, δ̈ with G*'s V̇ term ([`in_wind`]).
        // (The wind's conditions, when there is one: in still air the
        // law's are `ks` themselves, not copied.)
        let law_at = |ks: &Conditions, alpha: f64, accel: Option<(f64, f64)>| {
            let rates = steered_rates(model, ks, alpha, accel);
            if !WIND || ks.wind == [0.0; 2] {
                return (None, body(&diff, rates));
            }
            let (kw, rates) = in_wind(model, ks, alpha, rates, |v_dot| {
                history.v_ddot_with(t_new, v_dot, new_stage)
            });
            (Some(kw), body(&diff, Some(rates)))
        };
        let (x1, v1) = rk_gill_step::<WIND>(
            model,
            stage,
            (t0, x0, v0),
            h,
            alphas,
            start,
            gust,
            &mut hints,
        )?;
        let mut k = model.conditions_in::<WIND>(t_new, x1, v1, stage, gust, &mut hints)?;
        let mut steered_k = steer_at(&k);
        let (mut kw, mut pitch, mut sol, mut sc);
        {
            let ks = steered_k.as_ref().map_or(&k, |s| &s.0);
            (kw, pitch) = law_at(ks, alphas.2, steered_k.as_ref().map(|s| s.1));
            let kl = kw.as_ref().unwrap_or(ks);
            (sol, sc) = law::solve_from(&FixedPoint::new(kl, &pitch), sc_prev, t_new, it)?;
        }
        let mut iterations = sol.iterations;
        if self.options.corrector {
            let alphas = (
                sc_prev,
                self.state.interpolate(t_mid, t_new, sol.alpha),
                sol.alpha,
            );
            let (x1, v1) = rk_gill_step::<WIND>(
                model,
                stage,
                (t0, x0, v0),
                h,
                alphas,
                start,
                gust,
                &mut hints,
            )?;
            k = model.conditions_in::<WIND>(t_new, x1, v1, stage, gust, &mut hints)?;
            steered_k = steer_at(&k);
            let ks = steered_k.as_ref().map_or(&k, |s| &s.0);
            (kw, pitch) = law_at(ks, sol.alpha, steered_k.as_ref().map(|s| s.1));
            let kl = kw.as_ref().unwrap_or(ks);
            (sol, sc) = law::solve_from(&FixedPoint::new(kl, &pitch), sc, t_new, it)?;
            iterations += sol.iterations;
        }
        let ks = kw
            .as_ref()
            .unwrap_or(steered_k.as_ref().map_or(&k, |s| &s.0));
        let alpha = sol.alpha;
        debug_assert_eq!(sc.angle, alpha);
        let (q, eps) = (pitch.rate(alpha), pitch.accel(alpha));
        let beta = law::beta_sc(ks, &sc, q, eps)?;

        // V̇ at the new point for the output derivatives (13.b, with the
        // carried cos α).
        let v_dot = model.v_dot_cos_in::<WIND>(ks, alpha, sc.cos);
        let st = &mut self.state;
        st.history.push(
            (t_new, beta, v_dot, eps),
            [diff.rate(alpha), diff.accel(alpha)],
            new_stage,
        );
        st.t = t_new;
        st.x = k.x;
        st.v = k.v;
        st.hist_t = [t_new, hist_t[0], hist_t[1]];
        st.hist_alpha = [alpha, hist_alpha[0], hist_alpha[1]];
        st.sin_cos = [sc.sin, sc.cos];
        st.count += 1;
        st.sample = sample(ks, alpha, beta, q, eps, iterations, sol.lambda);
        if let (Some((_, end)), Some((_, _, dgamma))) = (filter, &steered_k) {
            st.steer.filter = end;
            st.steer.dgamma = *dgamma;
        }
        st.diagnostics.steps += 1;
        st.diagnostics.record(&k, iterations, sol.lambda);
        self.last = Some(StageStart::from(&k));
        self.hints = hints;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
