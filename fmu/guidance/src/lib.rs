//! # RocketGuidance: the command law as an FMI 2.0 Co-Simulation unit
//!
//! Wraps [`rocket_guidance::guidance::Guidance`] behind the safe
//! [`fmi2_slave::Model`] contract; the FMI layer (`fmi2-slave`) does the C ABI,
//! the state machine, logging and snapshots. This crate knows the variables and
//! maps them onto the library's public API; it computes no physics itself.
//!
//! Time: the unit's time τ counts from ignition, which happens at the
//! experiment's start time: solver time = FMU time − startTime.
//!
//! Measured state (`stateSource = measured`): at the start of every
//! `fmi2DoStep` the solver's distance x and speed V are replaced by the inputs
//! `x_in` (m along the line) and `V_in` (m/s); the α history (and so α̇, α̈
//! through the backward differences) is the solver's own. Nothing else is
//! taken from the inputs. With `stateSource = internal` the inputs are ignored.

mod variables;

use fmi2_slave::{Log, Model, StepOutcome, types::fmi2Status};
pub use rocket_fmu_common::bundled_tables;
use rocket_fmu_common::{Rocket, aero_in, mass_in, table_out};
use rocket_guidance::guidance::{Guidance, State};
use rocket_guidance::model::Parameters;
use rocket_guidance::tables::{AeroTable, MassTable};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;
pub use variables::{INFO, vr};

/// Where the measured x and V come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StateSource {
    /// The solver's own x and V.
    Internal = 1,
    /// x_in and V_in at the start of each step.
    Measured = 2,
}

/// The solver once initialized, with the tables it was built on.
#[derive(Debug, Clone)]
struct Run {
    solver: Guidance,
    tables: Arc<(AeroTable, MassTable)>,
    /// FMU time of ignition (the experiment's start), s.
    start_time: f64,
    /// Mach-clamp points already reported.
    clamps_reported: u64,
}

/// One RocketGuidance instance.
#[derive(Debug, Clone)]
pub struct RocketGuidance {
    rocket: Rocket,
    alpha_tolerance: f64,
    state_source: i32,
    x_in: f64,
    v_in: f64,
    resources: Option<PathBuf>,
    run: Option<Run>,
}

/// What a serialized state holds (tables included, so that it restores
/// anywhere, even where the table files are not).
#[derive(Serialize, Deserialize)]
struct Saved {
    params: Parameters,
    atmosphere: i32,
    alpha_tolerance: f64,
    state_source: i32,
    aero_table: String,
    mass_table: String,
    x_in: f64,
    v_in: f64,
    run: Option<SavedRun>,
}

#[derive(Serialize, Deserialize)]
struct SavedRun {
    aero: (String, Vec<Vec<f64>>),
    mass: (String, Vec<Vec<f64>>),
    state: State,
    start_time: f64,
    clamps_reported: u64,
}

impl RocketGuidance {
    /// The solver, once initialized.
    pub fn solver(&self) -> Option<&Guidance> {
        self.run.as_ref().map(|r| &r.solver)
    }

    /// The library's parameters: the shared ones and the fixed-point tolerance.
    fn parameters(&self) -> Result<Parameters, String> {
        let mut params = self.rocket.parameters()?;
        params.solver.iteration.tolerance = self.alpha_tolerance;
        Ok(params)
    }

    fn build(&self, start_time: f64) -> Result<Run, String> {
        let params = self.parameters()?;
        if ![1, 2].contains(&self.state_source) {
            return Err(format!(
                "stateSource = {} is not 1 (internal) or 2 (measured)",
                self.state_source
            ));
        }
        let (aero, mass) = self.rocket.load_tables(self.resources.as_deref())?;
        let model = params.build(&aero, &mass).map_err(|e| e.to_string())?;
        let solver = Guidance::new(Arc::new(model), params.solver)
            .map_err(|e| format!("initial incidence: {e}"))?;
        Ok(Run {
            solver,
            tables: Arc::new((aero, mass)),
            start_time,
            clamps_reported: 0,
        })
    }

    fn measured(&self) -> bool {
        self.state_source == StateSource::Measured as i32
    }
}

// The rare paths of a step, out of line (`#[cold]`): the common one stays
// short, which matters when an importer runs much other code between steps.

/// Warns, once, that Mach left the table.
#[cold]
#[inline(never)]
fn report_clamps(run: &mut Run, clamps: u64, log: &impl Log) {
    if run.clamps_reported == 0 && log.enabled("logStatusWarning") {
        let d = &run.solver.state().diagnostics;
        for w in d.warnings(run.solver.model()) {
            log.log(fmi2Status::fmi2Warning, "logStatusWarning", &w);
        }
    }
    run.clamps_reported = clamps;
}

/// The `logSolver` line of a step.
#[cold]
#[inline(never)]
fn log_step(run: &Run, log: &impl Log) {
    let s = run.solver.current();
    log.log(
        fmi2Status::fmi2OK,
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

/// A step the solver refused: where it stopped, and why.
#[cold]
#[inline(never)]
fn discarded(run: &Run, e: rocket_guidance::GuidanceError) -> StepOutcome {
    StepOutcome::Discard {
        reached: run.solver.current().t + run.start_time,
        reason: e.to_string(),
    }
}

/// The Real outputs in value-reference order, `alpha` (vr::ALPHA) to `mass`
/// (vr::MASS).
fn outputs(s: &rocket_guidance::guidance::Sample) -> [f64; 9] {
    const {
        assert!(
            vr::BETA == vr::ALPHA + 1
                && vr::V == vr::ALPHA + 2
                && vr::X == vr::ALPHA + 3
                && vr::H == vr::ALPHA + 4
                && vr::MACH == vr::ALPHA + 5
                && vr::Q == vr::ALPHA + 6
                && vr::THRUST == vr::ALPHA + 7
                && vr::MASS == vr::ALPHA + 8
        )
    };
    [
        s.alpha, s.beta, s.v, s.x, s.h, s.mach, s.q, s.thrust, s.mass,
    ]
}

impl Model for RocketGuidance {
    fn info() -> &'static fmi2_slave::ModelInfo {
        &INFO
    }

    fn new(resources: Option<&Path>) -> Self {
        let rocket = Rocket::default();
        let p = rocket.params;
        RocketGuidance {
            alpha_tolerance: p.solver.iteration.tolerance,
            rocket,
            state_source: StateSource::Internal as i32,
            x_in: p.launch.x0,
            v_in: p.launch.v0,
            resources: resources.map(Path::to_path_buf),
            run: None,
        }
    }

    fn get_real(&self, r: u32) -> f64 {
        // The outputs first (what an importer reads at every step): one
        // indexed load, no jump table.
        if let (Some(run), Some(i)) = (self.run.as_ref(), r.checked_sub(vr::ALPHA))
            && let Some(v) = outputs(run.solver.current()).get(i as usize)
        {
            return *v;
        }
        if let Some(v) = self.rocket.get_real(r) {
            return v;
        }
        let p = &self.rocket.params;
        let s = self.run.as_ref().map(|r| r.solver.current());
        let out =
            |f: fn(&rocket_guidance::guidance::Sample) -> f64, before: f64| s.map_or(before, f);
        match r {
            vr::ALPHA_TOLERANCE => self.alpha_tolerance,
            vr::X_IN => self.x_in,
            vr::V_IN => self.v_in,
            // Outputs: before fmi2ExitInitializationMode, the launch values
            // where they are parameters and 0 where they are computed.
            vr::ALPHA => out(|s| s.alpha, 0.0),
            vr::BETA => out(|s| s.beta, 0.0),
            vr::V => out(|s| s.v, p.launch.v0),
            vr::X => out(|s| s.x, p.launch.x0),
            vr::H => out(|s| s.h, p.launch.h0 + p.launch.x0 * p.launch.theta.sin()),
            vr::MACH => out(|s| s.mach, 0.0),
            vr::Q => out(|s| s.q, p.launch.q0),
            vr::THRUST => out(|s| s.thrust, p.vehicle.thrust),
            vr::MASS => out(|s| s.mass, p.vehicle.m0),
            _ => f64::NAN,
        }
    }

    fn get_integer(&self, r: u32) -> i32 {
        let s = self.run.as_ref().map(|r| *r.solver.current());
        match r {
            vr::ATMOSPHERE => self.rocket.atmosphere,
            vr::STATE_SOURCE => self.state_source,
            vr::ITERATIONS => s.map_or(0, |s| s.iterations as i32),
            vr::STAGE => s.map_or(1, |s| s.stage as i32 + 1),
            _ => 0,
        }
    }

    fn get_string(&self, r: u32) -> &str {
        self.rocket.get_string(r).unwrap_or("")
    }

    fn set_real(&mut self, r: u32, v: f64) {
        if self.rocket.set_real(r, v) {
            return;
        }
        match r {
            vr::ALPHA_TOLERANCE => self.alpha_tolerance = v,
            vr::X_IN => self.x_in = v,
            vr::V_IN => self.v_in = v,
            _ => {}
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) {
        match r {
            vr::ATMOSPHERE => self.rocket.atmosphere = v,
            vr::STATE_SOURCE => self.state_source = v,
            _ => {}
        }
    }

    fn set_string(&mut self, r: u32, v: &str) {
        self.rocket.set_string(r, v);
    }

    fn exit_initialization(&mut self, start_time: f64, log: &impl Log) -> Result<(), String> {
        let run = self.build(start_time)?;
        if log.enabled("logSolver") {
            let s = run.solver.current();
            log.log(
                fmi2Status::fmi2OK,
                "logSolver",
                &format!(
                    "initialized on {} and {}: alpha0 = {} rad, beta0 = {} rad ({} iterations)",
                    run.tables.0.source, run.tables.1.source, s.alpha, s.beta, s.iterations
                ),
            );
        }
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &impl Log) -> StepOutcome {
        let measured = self.measured();
        let (x_in, v_in) = (self.x_in, self.v_in);
        let Some(run) = self.run.as_mut() else {
            return StepOutcome::Error(
                "no solver: fmi2ExitInitializationMode did not succeed".into(),
            );
        };
        if measured && let Err(e) = run.solver.set_position_speed(x_in, v_in) {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("measured state refused: {e}"),
            };
        }
        let target = t + h - run.start_time;
        let result = run.solver.step_to(target, |_| {});
        let d = &run.solver.state().diagnostics;
        let clamps = d.mach_below + d.mach_above;
        if clamps > run.clamps_reported {
            report_clamps(run, clamps, log);
        }
        if log.enabled("logSolver") {
            log_step(run, log);
        }
        match result {
            Ok(()) => StepOutcome::Done,
            Err(e) => discarded(run, e),
        }
    }

    fn to_bytes(&self) -> Vec<u8> {
        let saved = Saved {
            params: self.rocket.params,
            atmosphere: self.rocket.atmosphere,
            alpha_tolerance: self.alpha_tolerance,
            state_source: self.state_source,
            aero_table: self.rocket.aero_table.clone(),
            mass_table: self.rocket.mass_table.clone(),
            x_in: self.x_in,
            v_in: self.v_in,
            run: self.run.as_ref().map(|r| SavedRun {
                aero: table_out(&r.tables.0),
                mass: table_out(&r.tables.1),
                state: *r.solver.state(),
                start_time: r.start_time,
                clamps_reported: r.clamps_reported,
            }),
        };
        bincode::serialize(&saved).expect("plain data serializes")
    }

    fn from_bytes(bytes: &[u8], resources: Option<&Path>) -> Result<Self, String> {
        use bincode::Options;
        let saved: Saved = bincode::DefaultOptions::new()
            .with_fixint_encoding()
            .with_limit(1 << 24)
            .deserialize(bytes)
            .map_err(|e| format!("the model state does not decode: {e}"))?;
        let mut m = RocketGuidance::new(resources);
        m.rocket = Rocket {
            params: saved.params,
            atmosphere: saved.atmosphere,
            aero_table: saved.aero_table,
            mass_table: saved.mass_table,
        };
        m.alpha_tolerance = saved.alpha_tolerance;
        m.state_source = saved.state_source;
        m.x_in = saved.x_in;
        m.v_in = saved.v_in;
        if let Some(r) = saved.run {
            let aero: AeroTable = aero_in(r.aero)?;
            let mass: MassTable = mass_in(r.mass)?;
            let params = m.parameters()?;
            let model = params
                .build(&aero, &mass)
                .map_err(|e| format!("the saved parameters are invalid: {e}"))?;
            let mut solver =
                Guidance::new(Arc::new(model), params.solver).map_err(|e| e.to_string())?;
            solver.restore(r.state).map_err(|e| e.to_string())?;
            m.run = Some(Run {
                solver,
                tables: Arc::new((aero, mass)),
                start_time: r.start_time,
                clamps_reported: r.clamps_reported,
            });
        }
        Ok(m)
    }
}

fmi2_slave::export_fmi2!(crate::RocketGuidance);
