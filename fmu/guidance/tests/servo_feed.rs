//! The servo in the law: RocketGuidance told of RocketPlant's canard servo
//! (`servoFrequency`, `servoDamping`) sends the command whose servo response
//! is the law's β. Checked against the plant's own servo (the second-order
//! lag integrated by its Runge-Kutta, with its rate and position limits):
//! the closed loop (`beta_hold`, measured state, loop off, 10 ms) stays on
//! the line; and a serialized state carries the feed-forward.

use fmi_unit::{Log, Model, Status, StepOutcome};
use rocket_guidance_fmu::{RocketGuidance, vr};
use rocket_plant_unit::RocketPlant;

mod common;
use common::resources;

struct Quiet;

impl Log for Quiet {
    fn enabled(&self, _: &str) -> bool {
        false
    }
    fn log(&self, _: Status, _: &str, _: &str) {}
}

const H: f64 = 0.01;
/// RocketPlant's servo of the issue: 15 Hz, ζ 0.7, 300 deg/s, ±15 deg.
const SERVO: [f64; 4] = [15.0, 0.7, 5.235987755982989, 0.2617993877991494];

fn guidance(told: bool) -> RocketGuidance {
    let mut g = RocketGuidance::new();
    g.set_integer(vr::STATE_SOURCE, 2);
    if told {
        g.set_real(vr::SERVO_FREQUENCY, SERVO[0]);
        g.set_real(vr::SERVO_DAMPING, SERVO[1]);
    }
    g.exit_initialization(0.0, Some(&resources()), &Quiet)
        .unwrap();
    g
}

fn plant() -> RocketPlant {
    use rocket_plant_unit::vr as pv;
    let mut p = RocketPlant::new();
    for (r, v) in [
        pv::SERVO_FREQUENCY,
        pv::SERVO_DAMPING,
        pv::SERVO_RATE_LIMIT,
        pv::CANARD_LIMIT,
    ]
    .into_iter()
    .zip(SERVO)
    {
        p.set_real(r, v);
    }
    p.exit_initialization(0.0, Some(&resources()), &Quiet)
        .unwrap();
    p
}

/// `steps` of the loop from `g`, `p`; the largest |deviation| and the
/// guidance's `beta_hold` at each point.
fn fly(g: &mut RocketGuidance, p: &mut RocketPlant, from: usize, steps: usize) -> (f64, Vec<f64>) {
    use rocket_plant_unit::vr as pv;
    let (mut worst, mut held) = (0.0f64, Vec::new());
    for k in from..from + steps {
        let t = k as f64 * H;
        worst = worst.max(p.get_real(pv::DEVIATION).abs());
        g.set_real(vr::X_IN, p.get_real(pv::X));
        g.set_real(vr::V_IN, p.get_real(pv::V));
        let hold = g.get_real(vr::BETA_HOLD);
        held.push(hold);
        p.set_real(pv::BETA, hold);
        assert_eq!(g.do_step(t, H, &Quiet), StepOutcome::Done);
        assert_eq!(p.do_step(t, H, &Quiet), StepOutcome::Done);
    }
    (worst, held)
}

#[test]
fn the_command_through_the_servo_keeps_the_rocket_on_the_line() {
    let (mut g, mut p) = (guidance(true), plant());
    let (known, _) = fly(&mut g, &mut p, 0, 2500);
    let (mut g, mut p) = (guidance(false), plant());
    let (blind, _) = fly(&mut g, &mut p, 0, 2500);
    println!("25 s at 23 kN: servo known {known:.3e} m, unknown {blind:.3} m");
    assert!(known < 1e-3, "{known} m");
    assert!(blind > 0.5, "{blind} m");
}

/// A state serialized mid-flight continues the same flight: the
/// feed-forward is rebuilt from the settings it carries.
#[test]
fn a_serialized_state_carries_the_feed_forward() {
    let (mut g, mut p) = (guidance(true), plant());
    fly(&mut g, &mut p, 0, 150);
    let mut g2 = RocketGuidance::from_bytes(&g.to_bytes()).unwrap();
    let mut p2 = RocketPlant::from_bytes(&p.to_bytes()).unwrap();
    let (_, a) = fly(&mut g, &mut p, 150, 100);
    let (_, b) = fly(&mut g2, &mut p2, 150, 100);
    assert_eq!(a, b);
}

/// servoFrequency 0 is no feed-forward, whatever the damping: the paper's
/// command to the bit; a bad frequency or damping is refused by name.
#[test]
fn frequency_zero_is_the_ideal_servo_and_bad_values_are_refused() {
    let mut a = RocketGuidance::new();
    a.set_real(vr::SERVO_DAMPING, 0.3);
    a.exit_initialization(0.0, Some(&resources()), &Quiet)
        .unwrap();
    let mut b = RocketGuidance::new();
    b.exit_initialization(0.0, Some(&resources()), &Quiet)
        .unwrap();
    for k in 0..50 {
        let t = k as f64 * H;
        assert_eq!(
            a.get_real(vr::BETA).to_bits(),
            b.get_real(vr::BETA).to_bits()
        );
        assert_eq!(
            a.get_real(vr::BETA_HOLD).to_bits(),
            b.get_real(vr::BETA_HOLD).to_bits()
        );
        assert_eq!(a.do_step(t, H, &Quiet), StepOutcome::Done);
        assert_eq!(b.do_step(t, H, &Quiet), StepOutcome::Done);
    }
    for (r, bad, name) in [
        (vr::SERVO_FREQUENCY, -1.0, "servoFrequency"),
        (vr::SERVO_FREQUENCY, f64::NAN, "servoFrequency"),
        (vr::SERVO_DAMPING, 0.0, "servoDamping"),
        (vr::SERVO_RATE_LIMIT, -1.0, "servoRateLimit"),
    ] {
        let mut g = RocketGuidance::new();
        g.set_real(r, bad);
        let e = g
            .exit_initialization(0.0, Some(&resources()), &Quiet)
            .unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
}

/// Collects the warnings.
#[derive(Default)]
struct Warnings(std::cell::RefCell<Vec<String>>);

impl Log for Warnings {
    fn enabled(&self, category: &str) -> bool {
        category == "logStatusWarning"
    }
    fn log(&self, status: Status, _: &str, message: &str) {
        if status == Status::Warning {
            self.0.borrow_mut().push(message.to_string());
        }
    }
}

/// servoRateLimit: where the law's β̇ passes it, one warning per episode
/// (at 0.001 rad/s, 23 kN: from the first step, and ten episodes in all
/// over 5 s, most while the tail-off's pitch oscillation swings β̇ through
/// the limit: never one a step); none above the law's rates; the command
/// is not changed.
#[test]
fn a_rate_the_servo_cannot_follow_is_a_warning_once_per_episode() {
    let fly = |rate: f64| {
        let log = Warnings::default();
        let mut g = RocketGuidance::new();
        g.set_real(vr::SERVO_RATE_LIMIT, rate);
        g.exit_initialization(0.0, Some(&resources()), &log)
            .unwrap();
        let mut beta = Vec::new();
        for k in 0..500 {
            beta.push(g.get_real(vr::BETA));
            assert_eq!(g.do_step(k as f64 * H, H, &log), StepOutcome::Done);
        }
        (log.0.take(), beta)
    };
    let (slow, b_slow) = fly(0.001);
    let (fast, b_fast) = fly(100.0);
    let (_, b_none) = fly(0.0);
    assert!(
        !slow.is_empty() && slow[0].contains("servoRateLimit"),
        "{slow:?}"
    );
    assert!(slow[0].starts_with("at t = 0.01 s"), "{slow:?}");
    assert!(
        (2..=20).contains(&slow.len()),
        "one warning per episode: {slow:?}"
    );
    assert!(fast.is_empty(), "{fast:?}");
    assert_eq!(b_slow, b_none);
    assert_eq!(b_fast, b_none);
}
