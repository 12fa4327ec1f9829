//! The closed loop of the two FMUs, without FMI: a dispersed rocket (the
//! plant) flown by the nominal command law with its loop on the measured
//! deviation closed, under a fixed-step Jacobi master of step H that holds
//! RocketGuidance's `beta_hold`. The same library calls, in the same order,
//! as RocketGuidance and RocketPlant do under such a master (fmpy's loop,
//! libcosim): at each communication point the plant's outputs go to the
//! guidance's inputs (measured x, V; deviation, γ), the guidance steps and
//! gives the next hold, the plant flies the hold it had. `fmu-test` checks
//! this against the FMUs through fmpy.
//!
//! What is dispersed in the plant: everything of the spec but the line
//! (`theta`, `h0`: they define the commanded line both units share; the
//! launch errors are `gammaError0`, `pitchError0`, `tipOffRate`), and the
//! real rocket's departures ([`crate::real_flight`]: thrust scale, launch
//! errors, misaligned thrust, servo, the example wind scaled, a vertical
//! 1-cos gust through the plant's measured-wind input). The guidance keeps
//! the nominal values and flies in still air (it is told of none of it).

use crate::real_flight::RealFlight;
use crate::{Case, Spec, set_parameter, stretch_mass_table};
use rocket_guidance::GuidanceError;
use rocket_guidance::guidance::hold::Hold;
use rocket_guidance::guidance::steer::{LineFeedback, Measurement};
use rocket_guidance::guidance::{Guidance, ImpulseMeter};
use rocket_guidance::plant::Plant;
use rocket_guidance::tables::{AeroTable, MassTable};
use std::sync::Arc;

/// The quantities that define the commanded line, not dispersed in the plant.
pub const LINE: [&str; 2] = ["theta", "h0"];

/// What one closed-loop case gave.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopResult {
    /// Index in the sample set.
    pub index: usize,
    /// Largest |deviation| at the communication points, m.
    pub max_deviation: f64,
    /// The deviation at the end (or at the failure), m.
    pub final_deviation: f64,
    /// Largest |β| of the command at the guidance's points, rad.
    pub max_beta: f64,
    /// Whether the command held at the plant went beyond its canards'
    /// stop (canardLimit) at some step.
    pub saturated: bool,
    /// Why the run stopped early, if it did.
    pub failure: Option<String>,
}

/// How the loop is closed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopOptions {
    /// The communication step H, s.
    pub step: f64,
    /// The loop's design; `None`: the paper's feed-forward law.
    pub feedback: Option<LineFeedback>,
}

/// Runs one case to the spec's `t_final`.
pub fn run_loop_case(
    spec: &Spec,
    aero: &AeroTable,
    mass: &MassTable,
    case: &Case,
    options: LoopOptions,
) -> LoopResult {
    let mut result = LoopResult {
        index: case.index,
        max_deviation: 0.0,
        final_deviation: f64::NAN,
        max_beta: 0.0,
        saturated: false,
        failure: None,
    };
    if let Err(e) = fly(spec, aero, mass, case, options, &mut result) {
        result.failure = Some(e.to_string());
    }
    result
}

fn fly(
    spec: &Spec,
    aero: &AeroTable,
    mass: &MassTable,
    case: &Case,
    options: LoopOptions,
    r: &mut LoopResult,
) -> Result<(), GuidanceError> {
    let nominal = spec.nominal();
    let mut real = nominal;
    for (name, v) in &case.values {
        if !LINE.contains(&name.as_str()) && crate::real_flight::quantity(name).is_none() {
            set_parameter(&mut real, name, *v).expect("checked by Spec::parse");
        }
    }
    let values = spec
        .nominal
        .iter()
        .chain(case.values.iter().map(|(k, v)| (k, v)));
    let rf = RealFlight::new(values.map(|(k, v)| (k.as_str(), *v)))?;
    let nominal_model = Arc::new(nominal.build(aero, mass)?);
    let real_mass = stretch_mass_table(mass, nominal.vehicle.t_a, real.vehicle.t_a);
    let real_model = Arc::new(real.build(aero, &real_mass)?);
    let mut g = Guidance::new(nominal_model, nominal.solver)?;
    // RocketPlant starts at the trimmed incidence of its own rocket in its
    // wind, the servo at rest at the trim's deflection.
    let trim_model = Arc::new(Arc::unwrap_or_clone(real_model.clone()).with_wind(rf.wind.clone()));
    let start = *Guidance::new(trim_model, real.solver)?.current();
    let limit = rf.departures.servo.limit;
    let mut p = Plant::real(
        real_model,
        rf.departures,
        Arc::new(rf.wind.clone()),
        real.solver.dt,
        [start.alpha, start.beta],
    )?;
    let h = options.step;
    let n = (spec.t_final / h).round() as usize;
    let mut hold = Hold::default();
    let first = g.look_ahead(h)?.0;
    hold.set_next(first.mean(g.current().beta), h);
    r.max_beta = g.current().beta.abs();
    for k in 0..n {
        let t = k as f64 * h;
        let o = p.outputs();
        r.max_deviation = r.max_deviation.max(o.deviation.abs());
        r.final_deviation = o.deviation;
        let held = hold.value;
        g.set_position_speed(o.x, o.v)?;
        if let Some(design) = &options.feedback {
            let m = Measurement {
                deviation: o.deviation,
                gamma: o.gamma,
                x: o.x,
            };
            g.steer(design, m, h)?;
        }
        let s = *g.current();
        let mut meter = ImpulseMeter::new(s.t, s.beta);
        let max_beta = &mut r.max_beta;
        g.step_to(t + h, |s| {
            meter.add(s.t, s.beta);
            *max_beta = max_beta.max(s.beta.abs());
        })?;
        hold.record(&meter.finish());
        let next = g.look_ahead(h)?.0;
        hold.set_next(next.mean(g.current().beta), h);
        r.saturated |= limit > 0.0 && held.abs() > limit;
        p.set_gust([0.0, rf.gust_at(t)]);
        p.step_to(t + h, held)?;
    }
    let o = p.outputs();
    r.max_deviation = r.max_deviation.max(o.deviation.abs());
    r.final_deviation = o.deviation;
    Ok(())
}
