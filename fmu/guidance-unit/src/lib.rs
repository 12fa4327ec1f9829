//! # RocketGuidance: the command law as an FMI 2.0 and 3.0 Co-Simulation unit
//!
//! Wraps [`rocket_guidance::guidance::Guidance`] behind the safe
//! [`fmi_unit::Model`] contract; the FMI layers (`fmi-export`'s `fmi2` and `fmi3`,
//! both exported by one cdylib, the `rocket-guidance-fmu` crate) do the C ABI,
//! the state machine, logging and snapshots. This crate knows the variables and
//! maps them onto the library's public API; it computes no physics itself.
//!
//! Time: the unit's time τ counts from ignition, which happens at the
//! experiment's start time: solver time = FMU time − startTime.
//!
//! Measured state (`stateSource = measured`): at the start of every
//! `fmi2DoStep` the solver's distance x and speed V are replaced by the inputs
//! `x_in` (m along the path: RocketPlant's `x`) and `V_in` (m/s); the α history (and so α̇, α̈
//! through the backward differences) is the solver's own. Nothing else is
//! taken from the inputs. With `stateSource = internal` the inputs are ignored.
//!
//! Line feedback (`lineFeedback = on`): at the start of every `fmi2DoStep`
//! the loop of [`rocket_guidance::guidance::steer`] reads `deviation_in`,
//! `gamma_in` and `x_in` (RocketPlant's `deviation`, `gamma` and `x`) and
//! commands the curvature that brings the deviation and its rate back to
//! zero, on top of the path's, with the gains of `lineBandwidth`,
//! `lineDamping` and `lineIntegral`. Off, the inputs are ignored and the
//! numbers are the paper's law's.
//!
//! Wind (`windTable`, the forecast over altitude, plus the inputs `w_x`,
//! `w_z` added from the start of each step): the law in a known wind of
//! `rocket_guidance::guidance` (docs/equations.md); still air, the paper's
//! law to the bit, with neither.
//!
//! The servo (`servoFrequency` > 0, `servoDamping`): `beta` is the command
//! whose response through that second-order servo is the law's β,
//! `β + (2ζ/ω) β̇ + β̈/ω²`, and `beta_hold` that command's mean
//! (`rocket_guidance::guidance::hold::FeedForward`).
//!
//! The canards' stop (`canardLimit` > 0): `beta`, `beta_hold` and the
//! command whose impulse the hold delivers are clipped there; while the
//! law's command is beyond it the loop's integral is held, and a warning
//! marks where each such episode starts.

#![deny(unsafe_code)]

/// The registry parameters this unit carries.
const SCOPE: rocket_guidance::params::Scope = rocket_guidance::params::Scope::Guidance;

mod modes;
mod run;
mod variables;

use fmi_unit::{Log, Model, Status, StepOutcome};
pub use modes::{LineFeedbackMode, StateSource};
pub use rocket_fmu_common::bundled_tables;
use rocket_fmu_common::{Rocket, RocketError, SavedTables, Tables, decode, encode};
use rocket_guidance::error::{InvalidParameter, ParameterValue};
use rocket_guidance::guidance::hold::{FeedForward, Hold, clip};
use rocket_guidance::guidance::steer::{LineFeedback, Measurement};
use rocket_guidance::guidance::{Guidance, Impulse, SavedState};
pub use run::Checkpoint;
use run::{Ahead, Run, RunCheckpoint, discarded, fly, log_step, report_clamps, report_saturation};
use serde::{Deserialize, Serialize};
use std::cell::{Cell, RefCell};
use std::path::Path;
use std::sync::Arc;
use variables::DECLARED;
pub use variables::{INFO, vr};

/// The loop's settings and inputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Feedback {
    mode: LineFeedbackMode,
    design: LineFeedback,
    deviation_in: f64,
    gamma_in: f64,
}

/// What the importer sets: the parameters and the inputs (the variables'
/// values, [`variables`]; serialized as they are in a snapshot).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Settings {
    rocket: Rocket,
    state_source: StateSource,
    /// `holdStep`: the step `beta_hold` assumes (0: the last one's).
    hold_step: f64,
    /// `canardLimit`, rad (0: none).
    canard_limit: f64,
    /// `servoFrequency` (Hz, 0: ideal) and `servoDamping`: the servo the
    /// command is fed forward through; `servoRateLimit` (rad/s, 0: none):
    /// the rate it cannot pass.
    servo: [f64; 3],
    x_in: f64,
    v_in: f64,
    feedback: Feedback,
    /// `w_x`, `w_z`: the measured wind, m/s.
    wind_in: [f64; 2],
}

impl Settings {
    /// The step `beta_hold` assumes after a step of size `h`.
    fn hold_step_or(&self, h: f64) -> f64 {
        if self.hold_step > 0.0 {
            self.hold_step
        } else {
            h
        }
    }
}

/// One RocketGuidance instance. (The resources folder is the instance's,
/// not part of this state: it comes with each initialization.)
#[derive(Debug, Clone)]
pub struct RocketGuidance {
    settings: Settings,
    run: Option<Run>,
}

/// What a serialized state holds (tables included, so that it restores
/// anywhere, even where the table files are not).
#[derive(Serialize, Deserialize)]
struct Saved {
    settings: Settings,
    run: Option<SavedRun>,
}

#[derive(Serialize, Deserialize)]
struct SavedRun {
    tables: SavedTables,
    state: SavedState,
    start_time: f64,
    clamps_reported: u64,
    hold: Hold,
    time: f64,
    next_h: f64,
    /// Whether `beta_hold` was asked for at this point (the restored unit
    /// computes its look-ahead again: the same numbers).
    asked: bool,
    saturated: bool,
    too_fast: bool,
    /// The measured wind the solver flies in (the last step's inputs).
    gust: [f64; 2],
}

impl RocketGuidance {
    /// The solver, once initialized.
    pub fn solver(&self) -> Option<&Guidance> {
        self.run.as_ref().map(|r| &*r.solver)
    }

    /// How many look-ahead passes for `beta_hold` the unit has computed
    /// since initialization (or since its state was restored from bytes):
    /// a diagnostic of the cost, a solver pass each; none on the grid when
    /// nothing reads `beta_hold`.
    pub fn look_aheads(&self) -> u64 {
        self.run.as_ref().map_or(0, |r| r.look_aheads.get())
    }

    /// How many solver passes the unit has computed since initialization
    /// (or since its state was restored from bytes): the look-aheads and
    /// the steps that did not reuse one (a diagnostic: one a step on the
    /// grid).
    pub fn solver_passes(&self) -> u64 {
        self.run.as_ref().map_or(0, |r| r.passes.get())
    }

    /// The solver on the parameters and the given tables.
    fn new_solver(&self, tables: &Tables) -> Result<Guidance, RocketError> {
        let rocket = &self.settings.rocket;
        let model = rocket.build(tables)?;
        Guidance::new(Arc::new(model), rocket.params.solver).map_err(RocketError::InitialIncidence)
    }

    /// An output of the current point (`before`: its value before the end
    /// of initialization, from the parameters).
    fn sample_or(
        &self,
        now: fn(&rocket_guidance::guidance::Sample) -> f64,
        before: fn(&rocket_guidance::params::Parameters) -> f64,
    ) -> f64 {
        match &self.run {
            Some(r) => now(r.solver.current()),
            None => before(&self.settings.rocket.params),
        }
    }

    /// An output's first and second time derivatives at the current point
    /// ([`Guidance::output_rates`]), once initialized.
    fn rates(
        &self,
        pick: fn(&rocket_guidance::guidance::rates::OutputRates) -> [f64; 2],
    ) -> Option<[f64; 2]> {
        self.run.as_ref().map(|r| pick(&r.solver.output_rates()))
    }

    /// `beta_hold`'s derivatives: those of the mean of β over the coming
    /// hold step of length H, `(β(t + H) − β(t))/H` and
    /// `(β̇(t + H) − β̇(t))/H`, from the look-ahead's point (what earlier
    /// holds owe is constant between communication points: no share);
    /// where there is no look-ahead (the next step will be a discard), β's
    /// own.
    fn hold_rates(&self) -> Option<[f64; 2]> {
        let run = self.run.as_ref()?;
        let d = run.solver.output_rates().beta;
        let a = run.ahead();
        if run.limit > 0.0 && a.value.abs() >= run.limit {
            // Held at the stop.
            return Some([0.0; 2]);
        }
        let reached = a.reached;
        let spare = run.spare.borrow();
        Some(match Some(&**spare).filter(|_| reached) {
            Some(ahead) => {
                let h = run.end_ahead() - run.solver.current().t;
                let (b0, b1) = (
                    run::law_command(&run.solver, run.feed),
                    run::law_command(ahead, run.feed),
                );
                [(b1 - b0) / h, (ahead.output_rates().beta[0] - d[0]) / h]
            }
            None => d,
        })
    }

    fn build(&self, start_time: f64, resources: Option<&Path>) -> Result<Run, RocketError> {
        let tables = self.settings.rocket.load(resources)?;
        let solver = Box::new(self.new_solver(&tables)?);
        Ok(Run {
            spare: RefCell::new(solver.clone()),
            solver,
            tables: Arc::new(tables),
            start_time,
            clamps_reported: 0,
            hold: Hold::default(),
            time: start_time,
            // Before the first step its size is unknown: holdStep, or the
            // default experiment's step.
            next_h: self.settings.hold_step_or(INFO.default_experiment.2),
            ahead: Cell::new(None),
            look_aheads: Cell::new(0),
            passes: Cell::new(0),
            limit: self.settings.canard_limit,
            rate_limit: self.settings.servo[2],
            feed: self.feed_forward()?,
            saturated: false,
            too_fast: false,
        })
    }

    /// `beta_hold`: the look-ahead's value (computed now if nobody asked
    /// before at this point), 0 before initialization.
    fn beta_hold(&self) -> f64 {
        self.run.as_ref().map_or(0.0, |r| r.ahead().value)
    }

    /// `beta`: the law's command, clipped at canardLimit.
    fn beta(&self) -> f64 {
        self.run.as_ref().map_or(0.0, Run::command)
    }

    /// `beta`'s derivatives: the law's, or zero while clipped.
    /// **Approximation** with a servo fed forward: the law's β's, not the
    /// command's (which would need β⃛ and β⁗).
    fn beta_rates(&self) -> Option<[f64; 2]> {
        let run = self.run.as_ref()?;
        Some(if run.beyond_limit() {
            [0.0; 2]
        } else {
            run.solver.output_rates().beta
        })
    }

    /// The servo's feed-forward, if servoFrequency > 0; refused with the
    /// variable's name unless valid.
    fn feed_forward(&self) -> Result<Option<FeedForward>, RocketError> {
        let [frequency, damping, _] = self.settings.servo;
        Ok(FeedForward::new(frequency, damping)?)
    }

    fn measured(&self) -> bool {
        self.settings.state_source == StateSource::Measured
    }

    fn steering(&self) -> bool {
        self.settings.feedback.mode == LineFeedbackMode::On
    }
}

impl Model for RocketGuidance {
    fn info() -> &'static fmi_unit::ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let rocket = Rocket::default();
        let p = rocket.params;
        RocketGuidance {
            settings: Settings {
                rocket,
                state_source: StateSource::Internal,
                hold_step: 0.0,
                canard_limit: 0.0,
                servo: [0.0, 0.7, 0.0],
                x_in: p.launch.x0,
                v_in: p.launch.v0,
                feedback: Feedback {
                    mode: LineFeedbackMode::Off,
                    design: LineFeedback::default(),
                    deviation_in: 0.0,
                    gamma_in: 0.0,
                },
                wind_in: [0.0; 2],
            },
            run: None,
        }
    }

    // The unit's own variables ([`variables`]) first (the outputs are what
    // an importer reads at every step), then the registry's.

    fn get_real(&self, r: u32) -> f64 {
        DECLARED
            .get_real(self, r)
            .or_else(|| self.settings.rocket.get_real(SCOPE, r))
            .unwrap_or(f64::NAN)
    }

    fn get_integer(&self, r: u32) -> i32 {
        DECLARED
            .get_integer(self, r)
            .or_else(|| self.settings.rocket.get_integer(r))
            .unwrap_or(0)
    }

    fn get_string(&self, r: u32) -> &str {
        self.settings.rocket.get_string(r).unwrap_or("")
    }

    fn get_boolean(&self, r: u32) -> bool {
        DECLARED.get_boolean(self, r).unwrap_or(false)
    }

    fn set_real(&mut self, r: u32, v: f64) {
        if !DECLARED.set_real(self, r, v) {
            self.settings.rocket.set_real(SCOPE, r, v);
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) {
        if !DECLARED.set_integer(self, r, v) {
            self.settings.rocket.set_integer(r, v);
        }
    }

    fn set_string(&mut self, r: u32, v: &str) {
        self.settings.rocket.set_string(r, v);
    }

    fn dimension(&self, r: u32) -> u64 {
        self.settings.rocket.dimension(r).unwrap_or(0)
    }

    fn set_dimension(&mut self, r: u32, n: u64) {
        self.settings.rocket.set_dimension(r, n);
    }

    fn real_array(&self, r: u32) -> &[f64] {
        self.settings.rocket.real_array(r).unwrap_or(&[])
    }

    fn set_real_array(&mut self, r: u32, values: &[f64]) {
        self.settings.rocket.set_real_array(r, values);
    }

    fn exit_initialization(
        &mut self,
        start_time: f64,
        resources: Option<&Path>,
        log: &impl Log,
    ) -> Result<(), RocketError> {
        let hold_step = self.settings.hold_step;
        if !(hold_step.is_finite() && hold_step >= 0.0) {
            return Err(InvalidParameter {
                name: "holdStep",
                value: ParameterValue::Real(hold_step),
                expected: "a finite step >= 0 s (0: the last communication step's size)".into(),
            }
            .into());
        }
        let limit = self.settings.canard_limit;
        if !(limit.is_finite() && limit >= 0.0) {
            return Err(InvalidParameter {
                name: "canardLimit",
                value: ParameterValue::Real(limit),
                expected: "a finite deflection >= 0 rad (0: none)".into(),
            }
            .into());
        }
        let rate = self.settings.servo[2];
        if !(rate.is_finite() && rate >= 0.0) {
            return Err(InvalidParameter {
                name: "servoRateLimit",
                value: ParameterValue::Real(rate),
                expected: "a finite rate >= 0 rad/s (0: none)".into(),
            }
            .into());
        }
        self.settings.feedback.design.validate()?;
        let mut run = self.build(start_time, resources)?;
        if log.enabled("logStatusWarning") {
            for w in self.settings.rocket.warnings(&run.tables) {
                log.log(Status::Warning, "logStatusWarning", &w);
            }
        }
        report_saturation(&mut run, log);
        if log.enabled("logSolver") {
            let s = run.solver.current();
            log.log(
                Status::Ok,
                "logSolver",
                &format!(
                    "initialized on {}: alpha0 = {} rad, beta0 = {} rad ({} iterations)",
                    run.tables.sources(),
                    s.alpha,
                    s.beta,
                    s.iterations
                ),
            );
        }
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &impl Log) -> StepOutcome {
        let measured = self.measured();
        let steering = self.steering();
        let (x_in, v_in, fb, wind_in) = (
            self.settings.x_in,
            self.settings.v_in,
            self.settings.feedback,
            self.settings.wind_in,
        );
        let Some(run) = self.run.as_mut() else {
            return StepOutcome::Error(
                "no solver: the end of initialization mode did not succeed".into(),
            );
        };
        let m = Measurement {
            deviation: fb.deviation_in,
            gamma: fb.gamma_in,
            x: x_in,
        };
        // A bad measurement changes nothing: checked before x and V are.
        if steering && let Err(e) = m.check() {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("line feedback: measurement refused: {e}"),
            };
        }
        let target = t + h - run.start_time;
        // This step flies exactly the look-ahead's points if it goes to its
        // end from this state (internal state only: a measured x and V, the
        // loop's command or a new measured wind change the start).
        // Otherwise beta_hold, what the master held over this step, is the
        // look-ahead's from the point before the measurement moves it:
        // computed now if nobody asked before.
        let own =
            !measured && !steering && wind_in == run.solver.gust() && target == run.end_ahead();
        if !own {
            run.ahead();
        }
        if let Err(e) = run.solver.set_gust(wind_in) {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("measured wind refused: {e}"),
            };
        }
        if measured && let Err(e) = run.solver.set_position_speed(x_in, v_in) {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("measured state refused: {e}"),
            };
        }
        // Anti-windup: the loop's integral is held while the command is
        // clipped at the canards' stop.
        let integrate = !run.beyond_limit();
        if steering && let Err(e) = run.solver.steer_with(&fb.design, m, h, integrate) {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("line feedback: measurement refused: {e}"),
            };
        }
        // The command's impulse over the step, for what beta_hold owes, and
        // the value the master held (`None`: not computed, and this step's
        // own points are the look-ahead's).
        let beta_from = run.command();
        let (result, impulse, held) = match run.ahead.take() {
            Some(a) if own && a.reached => {
                std::mem::swap(&mut run.solver, run.spare.get_mut());
                (Ok(()), a.impulse, Some(a.value))
            }
            asked => {
                run.passes.set(run.passes.get() + 1);
                let (r, impulse) = fly(&mut run.solver, target, run.limit, run.feed);
                (r, impulse, asked.map(|a| a.value))
            }
        };
        let d = &run.solver.diagnostics();
        let clamps = d.mach_below + d.mach_above;
        if clamps > run.clamps_reported {
            report_clamps(run, clamps, log);
        }
        if log.enabled("logSolver") {
            log_step(run, log);
        }
        match result {
            Ok(()) => {
                // The master held the beta_hold of the point before this
                // step (not computed: the look-ahead's, from this step's
                // own points, the same numbers).
                run.hold.value = match held {
                    Some(value) => value,
                    None => {
                        let mut hold = run.hold;
                        hold.set_next(impulse.mean(beta_from), run.next_h);
                        clip(hold.value, run.limit)
                    }
                };
                run.hold.record(&impulse);
                run.time = t + h;
                run.next_h = self.settings.hold_step_or(h);
                report_saturation(run, log);
                StepOutcome::Done
            }
            Err(e) => {
                let outcome = discarded(run, e, steering.then_some(fb.deviation_in));
                // The unit stays at the last good point: the command itself
                // is held from there (the next step would be refused).
                run.time = run.solver.current().t + run.start_time;
                run.ahead.set(Some(Ahead {
                    value: run.command(),
                    reached: false,
                    impulse: Impulse::default(),
                }));
                outcome
            }
        }
    }

    fn output_derivative(&self, r: u32, order: i32) -> Option<f64> {
        DECLARED.derivative(self, r, order)
    }

    /// The run: the solver, the hold and the look-ahead (`Arc`s to the
    /// model and the tables, and plain data: no allocation). The inputs and
    /// parameters are not changed by a step.
    type Checkpoint = Checkpoint;

    fn checkpoint(&self) -> Checkpoint {
        Checkpoint(self.run.as_ref().map(|r| {
            let ahead = r.ahead.get();
            RunCheckpoint {
                solver: (*r.solver).clone(),
                spare: ahead
                    .filter(|a| a.reached)
                    .map(|_| (**r.spare.borrow()).clone()),
                clamps_reported: r.clamps_reported,
                hold: r.hold,
                time: r.time,
                next_h: r.next_h,
                ahead,
                look_aheads: r.look_aheads.get(),
                passes: r.passes.get(),
                saturated: r.saturated,
                too_fast: r.too_fast,
            }
        }))
    }

    /// Back into the boxes the run has (a step neither builds nor drops
    /// the run: there is one at both ends, or none).
    fn rollback(&mut self, c: Checkpoint) {
        let Some(c) = c.0 else {
            self.run = None;
            return;
        };
        let Some(run) = self.run.as_mut() else {
            return;
        };
        (*run.solver).clone_from(&c.solver);
        if let Some(spare) = &c.spare {
            (**run.spare.get_mut()).clone_from(spare);
        }
        run.clamps_reported = c.clamps_reported;
        run.hold = c.hold;
        run.time = c.time;
        run.next_h = c.next_h;
        run.ahead.set(c.ahead);
        run.look_aheads.set(c.look_aheads);
        run.passes.set(c.passes);
        run.saturated = c.saturated;
        run.too_fast = c.too_fast;
    }

    fn to_bytes(&self) -> Vec<u8> {
        let saved = Saved {
            settings: self.settings.clone(),
            run: self.run.as_ref().map(|r| SavedRun {
                tables: r.tables.save(),
                state: r.solver.save(),
                start_time: r.start_time,
                clamps_reported: r.clamps_reported,
                hold: r.hold,
                time: r.time,
                next_h: r.next_h,
                asked: r.ahead.get().is_some(),
                saturated: r.saturated,
                too_fast: r.too_fast,
                gust: r.solver.gust(),
            }),
        };
        encode(&saved)
    }

    type Error = RocketError;

    fn from_bytes(bytes: &[u8]) -> Result<Self, RocketError> {
        let saved: Saved = decode(bytes)?;
        let mut m = RocketGuidance {
            settings: saved.settings,
            run: None,
        };
        if let Some(r) = saved.run {
            let tables = Tables::restore(r.tables)?;
            let mut solver = m
                .new_solver(&tables)
                .map_err(|e| RocketError::SavedParameters(Box::new(e)))?;
            solver.restore(r.state).map_err(RocketError::SavedState)?;
            solver.set_gust(r.gust).map_err(RocketError::SavedState)?;
            let solver = Box::new(solver);
            let run = Run {
                spare: RefCell::new(solver.clone()),
                solver,
                tables: Arc::new(tables),
                start_time: r.start_time,
                clamps_reported: r.clamps_reported,
                hold: r.hold,
                time: r.time,
                next_h: r.next_h,
                // Not saved: computed again from the restored state (the
                // same numbers), if it was asked for.
                ahead: Cell::new(None),
                look_aheads: Cell::new(0),
                passes: Cell::new(0),
                limit: m.settings.canard_limit,
                rate_limit: m.settings.servo[2],
                feed: m
                    .feed_forward()
                    .map_err(|e| RocketError::SavedParameters(Box::new(e)))?,
                saturated: r.saturated,
                too_fast: r.too_fast,
            };
            if r.asked {
                run.ahead();
            }
            m.run = Some(run);
        }
        Ok(m)
    }
}

#[cfg(test)]
mod tests;
