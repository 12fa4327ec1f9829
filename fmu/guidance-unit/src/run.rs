//! The run: the solver once initialized, its look-ahead for `beta_hold`
//! ([`Run::ahead`]), what a step changes ([`Checkpoint`]), and the rare
//! paths of a step (out of line): the warnings, the solver trace, a
//! discard.

use fmi_unit::{Log, Status, StepOutcome};
use rocket_fmu_common::Tables;
use rocket_guidance::guidance::hold::{FeedForward, Hold, clip};
use rocket_guidance::guidance::{Guidance, Impulse, ImpulseMeter};
use std::cell::{Cell, RefCell};
use std::sync::Arc;

/// The solver once initialized, with the tables it was built on.
#[derive(Debug)]
pub(crate) struct Run {
    /// Boxed, as [`Run::spare`]: the step that reuses a look-ahead swaps
    /// the two pointers, not two 896-byte states.
    pub(crate) solver: Box<Guidance>,
    pub(crate) tables: Arc<Tables>,
    /// FMU time of ignition (the experiment's start), s.
    pub(crate) start_time: f64,
    /// Mach-clamp points already reported.
    pub(crate) clamps_reported: u64,
    /// What the holds so far owe, and the value held over the last step
    /// ([`Hold`]).
    pub(crate) hold: Hold,
    /// FMU time of the current point, the unit's clock: the end of the
    /// last step as the FMI layer anchored it (its start + h), where the
    /// next step starts (the anchor rule,
    /// `fmi_export::instance::Instance::check_step`).
    pub(crate) time: f64,
    /// The step `beta_hold` assumes: holdStep, or the last step's size.
    pub(crate) next_h: f64,
    /// `beta_hold`'s look-ahead over `next_h` from the current point,
    /// once something asked for it ([`Run::ahead`]).
    pub(crate) ahead: Cell<Option<Ahead>>,
    /// The solver the look-ahead stepped, allocated once at
    /// initialization: a look-ahead is one copy of the state into it, and
    /// its reuse a swap of the boxes.
    pub(crate) spare: RefCell<Box<Guidance>>,
    /// The look-ahead passes computed so far (a diagnostic:
    /// [`crate::RocketGuidance::look_aheads`]).
    pub(crate) look_aheads: Cell<u64>,
    /// The solver passes so far, look-aheads and steps' own
    /// ([`crate::RocketGuidance::solver_passes`]).
    pub(crate) passes: Cell<u64>,
    /// canardLimit, rad (0: none): `beta`, `beta_hold` and the command the
    /// hold delivers are clipped there.
    pub(crate) limit: f64,
    /// The servo the command is fed forward through (servoFrequency > 0):
    /// `beta` is `β + (2ζ/ω) β̇ + β̈/ω²`, `beta_hold` that command's mean.
    pub(crate) feed: Option<FeedForward>,
    /// Whether the law's command is beyond the limit at the current point
    /// (an episode's warning is logged once, where it starts).
    pub(crate) saturated: bool,
    /// servoRateLimit, rad/s (0: none): where the law's β̇ passes it, the
    /// servo cannot follow (a warning, once per episode).
    pub(crate) rate_limit: f64,
    /// Whether the law's β̇ at the current point is beyond `rate_limit`.
    pub(crate) too_fast: bool,
}

impl Clone for Run {
    /// A copy with boxes of its own (GetFMUState, initialization; a step's
    /// checkpoint is a [`Checkpoint`], which allocates nothing).
    fn clone(&self) -> Self {
        Run {
            solver: self.solver.clone(),
            tables: self.tables.clone(),
            start_time: self.start_time,
            clamps_reported: self.clamps_reported,
            hold: self.hold,
            time: self.time,
            next_h: self.next_h,
            ahead: self.ahead.clone(),
            spare: self.spare.clone(),
            look_aheads: self.look_aheads.clone(),
            passes: self.passes.clone(),
            limit: self.limit,
            feed: self.feed,
            saturated: self.saturated,
            rate_limit: self.rate_limit,
            too_fast: self.too_fast,
        }
    }
}

/// What a step changes ([`fmi_unit::Model::checkpoint`]), by value: the
/// solver, the look-ahead's solver where it holds, and the run's small
/// state. Taken at every FMI 3.0 step, so it allocates nothing.
#[derive(Debug)]
pub struct Checkpoint(pub(crate) Option<RunCheckpoint>);

#[derive(Debug)]
pub(crate) struct RunCheckpoint {
    pub(crate) solver: Guidance,
    /// Only where the look-ahead holds: no copy of a solver nobody will use.
    pub(crate) spare: Option<Guidance>,
    pub(crate) clamps_reported: u64,
    pub(crate) hold: Hold,
    pub(crate) time: f64,
    pub(crate) next_h: f64,
    pub(crate) ahead: Option<Ahead>,
    pub(crate) look_aheads: u64,
    pub(crate) passes: u64,
    pub(crate) saturated: bool,
    pub(crate) too_fast: bool,
}

/// `beta_hold` at the current point, from the solver's look-ahead.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ahead {
    /// The value to hold over the next step.
    pub(crate) value: f64,
    /// Whether the look-ahead got to its end ([`Run::spare`] is the
    /// solver there): the next step to exactly that end from this state
    /// (internal state, no loop) takes it instead of computing the same
    /// points again. Not: the solver cannot get there (the next step will
    /// be a discard), and the command itself is held.
    pub(crate) reached: bool,
    /// The command's impulse over the look-ahead.
    pub(crate) impulse: Impulse,
}

impl Run {
    /// Where the look-ahead ends, solver time: the point `next_h` after
    /// this one on the FMI layer's clock.
    pub(super) fn end_ahead(&self) -> f64 {
        self.time + self.next_h - self.start_time
    }

    /// The command at the current point: the law's (fed forward through
    /// the servo, [`law_command`]) clipped at the limit.
    pub(super) fn command(&self) -> f64 {
        clip(law_command(&self.solver, self.feed), self.limit)
    }

    /// Whether the law's command at the current point is beyond the limit.
    pub(super) fn beyond_limit(&self) -> bool {
        self.limit > 0.0 && law_command(&self.solver, self.feed).abs() > self.limit
    }

    /// `beta_hold`'s look-ahead, computed on the first call at a point: a
    /// read of `beta_hold` or of its derivatives, a serialized state, or
    /// the next step when that step cannot fly its points.
    ///
    /// **Lazy**, so that a step costs one solver pass where it can: a step
    /// on the grid the look-ahead assumes (internal state, no loop) flies
    /// exactly the look-ahead's points, so it reuses a look-ahead already
    /// computed (`beta_hold` was read), or computes beta_hold from its own
    /// points (nobody asked: the same numbers). The value is a function of
    /// the unit's state alone, never of which outputs were read. With the
    /// measured state or the loop on, a step starts elsewhere and the
    /// look-ahead is a pass of its own (two a step, as before).
    pub(super) fn ahead(&self) -> Ahead {
        if let Some(a) = self.ahead.get() {
            return a;
        }
        self.look_aheads.set(self.look_aheads.get() + 1);
        self.passes.set(self.passes.get() + 1);
        let mut into = self.spare.borrow_mut();
        (**into).clone_from(&self.solver);
        let (result, impulse) = fly(&mut into, self.end_ahead(), self.limit, self.feed);
        let a = match result {
            Ok(()) => {
                let mut hold = self.hold;
                hold.set_next(impulse.mean(self.command()), self.next_h);
                Ahead {
                    value: clip(hold.value, self.limit),
                    reached: true,
                    impulse,
                }
            }
            Err(_) => Ahead {
                value: self.command(),
                reached: false,
                impulse: Impulse::default(),
            },
        };
        self.ahead.set(Some(a));
        a
    }
}

// The rare paths of a step, out of line (`#[cold]`): the common one stays
// short, which matters when an importer runs much other code between steps.

/// Warns, once, that Mach left the table.
#[cold]
#[inline(never)]
pub(super) fn report_clamps(run: &mut Run, clamps: u64, log: &impl Log) {
    if run.clamps_reported == 0 && log.enabled("logStatusWarning") {
        let d = &run.solver.diagnostics();
        for w in d.warnings(run.solver.model()) {
            log.log(Status::Warning, "logStatusWarning", &w);
        }
    }
    run.clamps_reported = clamps;
}

/// Whether the law's command is beyond canardLimit at the current point;
/// where an episode starts, one warning.
pub(super) fn report_saturation(run: &mut Run, log: &impl Log) {
    let beyond = run.beyond_limit();
    if beyond && !run.saturated {
        saturation_warning(run, log);
    }
    run.saturated = beyond;
    if run.rate_limit > 0.0 {
        let rate = run.solver.output_rates().beta[0];
        let fast = rate.abs() > run.rate_limit;
        if fast && !run.too_fast {
            rate_warning(run, rate, log);
        }
        run.too_fast = fast;
    }
}

#[cold]
#[inline(never)]
fn rate_warning(run: &Run, rate: f64, log: &impl Log) {
    if log.enabled("logStatusWarning") {
        let s = run.solver.current();
        log.log(
            Status::Warning,
            "logStatusWarning",
            &format!(
                "at t = {} s the law's beta changes at {rate} rad/s, faster than servoRateLimit = {} rad/s: the servo cannot follow the command until the rate is back inside",
                s.t + run.start_time,
                run.rate_limit
            ),
        );
    }
}

#[cold]
#[inline(never)]
fn saturation_warning(run: &Run, log: &impl Log) {
    if log.enabled("logStatusWarning") {
        let s = run.solver.current();
        log.log(
            Status::Warning,
            "logStatusWarning",
            &format!(
                "at t = {} s the law's beta = {} rad is beyond canardLimit = {} rad: beta and beta_hold are clipped there, and the loop's integral held, until it is back inside",
                s.t + run.start_time,
                s.beta,
                run.limit
            ),
        );
    }
}

/// The `logSolver` line of a step.
#[cold]
#[inline(never)]
pub(super) fn log_step(run: &Run, log: &impl Log) {
    let s = run.solver.current();
    log.log(
        Status::Ok,
        "logSolver",
        &format!(
            "t = {} s: alpha = {} rad, beta = {} rad, V = {} m/s, {} iterations, lambda = {:e}, stage {}",
            s.t + run.start_time,
            s.alpha,
            s.beta,
            s.v,
            s.iterations,
            s.lambda,
            s.stage.name()
        ),
    );
}

/// A step the solver refused: where it stopped, and why. With the loop
/// closed (`deviation`: the measured one), an incidence out of range is the
/// loop's: the deviation cannot be corrected within the α range.
#[cold]
#[inline(never)]
pub(super) fn discarded(
    run: &Run,
    e: rocket_guidance::GuidanceError,
    deviation: Option<f64>,
) -> StepOutcome {
    let reason = match (&e, deviation) {
        (rocket_guidance::GuidanceError::AlphaOutOfRange { .. }, Some(d)) => format!(
            "line feedback: the measured deviation {d} m cannot be corrected within the incidence range (the loop commands kappa_loop = {} rad/m on top of the path's): {e}",
            run.solver.feedback_curvature()
        ),
        _ => e.to_string(),
    };
    StepOutcome::Discard {
        reached: run.solver.current().t + run.start_time,
        reason,
    }
}

/// The solver to `target`, and the impulse of the command (clipped at
/// `limit`; fed forward through `feed`'s servo) on the way. One copy
/// of the stepping code for the step and the look-ahead (`inline(never)`):
/// whichever runs, the other finds it in the caches.
///
/// The feed-forward's share of the impulse comes from β and β̇ at the two
/// ends ([`FeedForward::impulse`], exact for the law's β). **Approximation**
/// where the law's β is clipped in the interval: the clipped β's impulse
/// plus the rates' terms of the ends (β̇ = 0 at an end on the stop).
#[inline(never)]
pub(crate) fn fly(
    solver: &mut Guidance,
    target: f64,
    limit: f64,
    feed: Option<FeedForward>,
) -> (Result<(), rocket_guidance::GuidanceError>, Impulse) {
    let s = solver.current();
    let mut meter = ImpulseMeter::new(s.t, clip(s.beta, limit));
    let start = feed.map(|_| ends(solver, limit));
    let r = solver.step_to(target, |s| meter.add(s.t, clip(s.beta, limit)));
    let impulse = meter.finish();
    match (feed, start) {
        (Some(f), Some(start)) if r.is_ok() => (r, f.impulse(&impulse, start, ends(solver, limit))),
        _ => (r, impulse),
    }
}

/// `(β, β̇)` at the solver's point, clipped at `limit` (β̇ = 0 on the stop).
fn ends(solver: &Guidance, limit: f64) -> [f64; 2] {
    let beta = solver.current().beta;
    let rate = solver.output_rates().beta[0];
    if limit > 0.0 && beta.abs() >= limit {
        [clip(beta, limit), 0.0]
    } else {
        [beta, rate]
    }
}

/// The law's command at the solver's point: β, or with a servo
/// `β + (2ζ/ω) β̇ + β̈/ω²` with the rates of its output derivatives
/// (second-order backward differences, [`Guidance::output_rates`]).
pub(crate) fn law_command(solver: &Guidance, feed: Option<FeedForward>) -> f64 {
    let beta = solver.current().beta;
    match feed {
        None => beta,
        Some(f) => f.command(beta, solver.output_rates().beta),
    }
}
