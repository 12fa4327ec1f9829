//! Every bound the units' validation enforces is their description's `min`
//! and `max`, and the reverse: for each Real parameter and input of both
//! units, probe values inside and outside the description's range, and the
//! unit refuses by that variable's name exactly those outside it (a refusal
//! for another reason, such as the physics of a speed of 5e-324 m/s, does
//! not count either way).

use fmi_unit::description::{Causality, Kind, Variable};
use fmi_unit::{Log, Model, Status, StepOutcome};
use rocket_system::{RocketGuidance, RocketPlant, Unit, bundled_resources};

struct Quiet;

impl Log for Quiet {
    fn enabled(&self, _: &str) -> bool {
        false
    }
    fn log(&self, _: Status, _: &str, _: &str) {}
}

/// Whether `v` for the variable (with the companions set first) is refused
/// by the unit naming it as out of range: at the end of initialization for
/// a parameter, at the first step for an input.
fn refused<M: Model>(unit: Unit, var: &Variable, companions: &[(&str, f64)], v: f64) -> bool {
    let mut m = M::new();
    for (name, x) in companions {
        m.set_real(unit.variable(name).unwrap().vr, *x);
    }
    if let Some(source) = unit.variable("stateSource").filter(|_| var.name == "V_in") {
        m.set_integer(source.vr, 2); // measured: V_in is read
    }
    let wanted = format!("parameter {} = ", var.name);
    if var.causality == Causality::Parameter {
        m.set_real(var.vr, v);
        return match m.exit_initialization(0.0, Some(&bundled_resources().unwrap()), &Quiet) {
            Ok(()) => false,
            Err(e) => e.to_string().contains(&wanted),
        };
    }
    m.exit_initialization(0.0, Some(&bundled_resources().unwrap()), &Quiet)
        .unwrap();
    m.set_real(var.vr, v);
    match m.do_step(0.0, 0.01, &Quiet) {
        StepOutcome::Done => false,
        StepOutcome::Discard { reason, .. } | StepOutcome::Error(reason) => {
            reason.contains(&wanted)
        }
    }
}

fn check<M: Model>(unit: Unit, companions: &[(&str, &[(&str, f64)])]) -> usize {
    let mut bounded = 0;
    for var in unit.settable() {
        let Kind::Real { min, max, .. } = var.kind else {
            continue;
        };
        bounded += usize::from(min.is_some() || max.is_some());
        let with = companions
            .iter()
            .find(|(n, _)| *n == var.name)
            .map_or(&[][..], |(_, c)| c);
        let mut probes = vec![-1.0, 0.0, f64::from_bits(1), 1.0];
        for b in [min, max].into_iter().flatten() {
            probes.extend([b.next_down(), b, b.next_up()]);
        }
        for v in probes {
            let inside = min.is_none_or(|m| v >= m) && max.is_none_or(|m| v <= m);
            assert_eq!(
                refused::<M>(unit, var, with, v),
                !inside,
                "{} {} = {v:e} (min {min:?}, max {max:?})",
                unit.name(),
                var.name
            );
        }
    }
    bounded
}

#[test]
fn every_bound_rocketguidance_enforces_is_its_descriptions() {
    // t_tr <= t_a, m_f <= m0 are bounds by another parameter: probed below
    // those (t_a = 3 s, m0 = 600 kg), not described by a max.
    let n = check::<RocketGuidance>(Unit::Guidance, &[]);
    // 13 of the registry's, the servo's 4, holdStep, V_in and the loop's 3.
    assert_eq!(n, 22);
}

#[test]
fn every_bound_rocketplant_enforces_is_its_descriptions() {
    // servoRateLimit > 0 needs a servo (servoFrequency > 0).
    let n = check::<RocketPlant>(
        Unit::Plant,
        &[("servoRateLimit", &[("servoFrequency", 15.0)])],
    );
    // 12 of the registry's, thrustFactor, thrustScale, the servo's 4 and
    // thrustAngle.
    assert_eq!(n, 19);
}
