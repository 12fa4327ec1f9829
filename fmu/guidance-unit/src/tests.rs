//! The look-ahead of `beta_hold` ([`Run::ahead`]): one solver pass a step
//! on the grid whether `beta_hold` is read or not, and outputs that never
//! depend on which outputs were read before.

use super::*;

/// A logger that takes nothing.
struct Quiet;

impl Log for Quiet {
    fn enabled(&self, _: &str) -> bool {
        false
    }
    fn log(&self, _: Status, _: &str, _: &str) {}
}

/// A unit on the bundled tables, initialized at t = 0 in the given modes.
fn unit(source: StateSource, loop_on: bool) -> RocketGuidance {
    // A folder per call: the tests run in parallel threads of one process,
    // and one writing the tables while another reads them is a race.
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("rg lookahead {} {n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in bundled_tables() {
        std::fs::write(dir.join(name), text).unwrap();
    }
    let mut g = RocketGuidance::new();
    g.settings.state_source = source;
    if loop_on {
        g.settings.feedback.mode = LineFeedbackMode::On;
    }
    g.exit_initialization(0.0, Some(&dir), &Quiet).unwrap();
    g
}

/// Every Real output, bit patterns.
fn outputs(g: &RocketGuidance) -> Vec<u64> {
    INFO.variables
        .iter()
        .filter(|v| v.causality == fmi_unit::description::Causality::Output)
        .filter(|v| matches!(v.kind, fmi_unit::description::Kind::Real { .. }))
        .map(|v| g.get_real(v.vr).to_bits())
        .collect()
}

/// Steps `n` times by `h` on the unit's own clock; `read`: beta_hold (and
/// its derivatives) read at every point. With the measured state, the
/// inputs are the solver's own x and V nudged by a millimetre and a
/// centimetre a second, and the loop's deviation a slow sine: the
/// measurement moves every step's start.
fn fly(g: &mut RocketGuidance, n: usize, h: f64, read: bool) -> Vec<f64> {
    let mut held = Vec::new();
    let mut t = 0.0;
    for k in 0..n {
        if read {
            held.push(g.get_real(vr::BETA_HOLD));
            let _ = g.output_derivative(vr::BETA_HOLD, 1);
        }
        let s = *g.solver().unwrap().current();
        g.set_real(vr::X_IN, s.x + 1e-3);
        g.set_real(vr::V_IN, s.v + 1e-2);
        g.set_real(vr::DEVIATION_IN, 0.01 * (k as f64 * 0.01).sin());
        g.set_real(vr::GAMMA_IN, s.gamma);
        assert_eq!(g.do_step(t, h, &Quiet), StepOutcome::Done, "step {k}");
        t += h;
    }
    held
}

/// On the grid the look-ahead assumes, with the internal state and the
/// loop off: no look-ahead at all when nothing reads beta_hold, one a
/// step when it is read, and the next step reuses it: one solver pass a
/// step either way; with the measured state or the loop on, one look-ahead
/// a step whether it is read or not (the hold's bookkeeping needs the value
/// the master held, from the point before the measurement moves the
/// start), and the step's own pass: two.
#[test]
fn a_step_on_the_grid_costs_one_solver_pass() {
    let n = 200;
    for (source, loop_on, read, look_aheads, passes) in [
        (StateSource::Internal, false, false, 0, n),
        (StateSource::Internal, false, true, n, n),
        (StateSource::Measured, false, false, n, 2 * n),
        (StateSource::Internal, true, false, n, 2 * n),
        (StateSource::Measured, true, true, n, 2 * n),
    ] {
        let mut g = unit(source, loop_on);
        fly(&mut g, n as usize, 1e-3, read);
        let what = format!("{source:?}, loop {loop_on}, read {read}");
        assert_eq!(g.look_aheads(), look_aheads, "{what}");
        assert_eq!(g.solver_passes(), passes, "{what}");
    }
}

/// Reading beta_hold (or not) changes nothing: after the same steps, every
/// Real output of a unit that read beta_hold at every point equals, to the
/// bit, that of a unit that never did, in every mode, also after a step
/// of another size than the look-ahead assumed.
#[test]
fn reading_beta_hold_changes_no_output() {
    for (source, loop_on) in [
        (StateSource::Internal, false),
        (StateSource::Measured, false),
        (StateSource::Internal, true),
        (StateSource::Measured, true),
    ] {
        let (mut a, mut b) = (unit(source, loop_on), unit(source, loop_on));
        let held = fly(&mut a, 300, 1e-3, true);
        fly(&mut b, 300, 1e-3, false);
        assert_eq!(outputs(&a), outputs(&b), "{source:?}, loop {loop_on}");
        assert!(held.iter().all(|v| v.is_finite() && *v != 0.0));
        // A step of another size (no reuse), then on.
        for g in [&mut a, &mut b] {
            let t = g.run.as_ref().unwrap().time;
            assert_eq!(g.do_step(t, 2.5e-3, &Quiet), StepOutcome::Done);
        }
        let _ = a.get_real(vr::BETA_HOLD);
        for g in [&mut a, &mut b] {
            let t = g.run.as_ref().unwrap().time;
            assert_eq!(g.do_step(t, 2.5e-3, &Quiet), StepOutcome::Done);
        }
        assert_eq!(outputs(&a), outputs(&b), "{source:?}, loop {loop_on}");
    }
}

/// A state saved after beta_hold was read, restored from its bytes,
/// continues bit for bit like the original (its look-ahead computed
/// again), and so does one saved where nobody asked.
#[test]
fn a_restored_unit_continues_like_the_original() {
    for read_before_save in [false, true] {
        let mut a = unit(StateSource::Measured, true);
        fly(&mut a, 50, 1e-3, false);
        if read_before_save {
            let _ = a.get_real(vr::BETA_HOLD);
        }
        let mut b = RocketGuidance::from_bytes(&a.to_bytes()).unwrap();
        let t = a.run.as_ref().unwrap().time;
        for g in [&mut a, &mut b] {
            assert_eq!(g.do_step(t, 1e-3, &Quiet), StepOutcome::Done);
        }
        assert_eq!(
            outputs(&a),
            outputs(&b),
            "read before save {read_before_save}"
        );
    }
}

/// A unit at the experiment's start `start` (internal state, loop off),
/// stepped `n` times by `h` on its clock, beta_hold read at every point.
fn held_from(start: f64, hold_step: f64, n: usize, h: f64) -> (RocketGuidance, Vec<f64>) {
    let mut g = unit(StateSource::Internal, false);
    g.settings.hold_step = hold_step;
    // Initialized again at `start` with the same tables.
    let dir = std::env::temp_dir().join(format!("rg lookahead start {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in bundled_tables() {
        let p = dir.join(name);
        if !p.exists() {
            std::fs::write(p, text).unwrap();
        }
    }
    g.exit_initialization(start, Some(&dir), &Quiet).unwrap();
    let mut held = Vec::new();
    for _ in 0..n {
        held.push(g.get_real(vr::BETA_HOLD));
        let t = g.run.as_ref().unwrap().time;
        assert_eq!(g.do_step(t, h, &Quiet), StepOutcome::Done);
    }
    (g, held)
}

/// beta_hold looks one step ahead in the solver's time whatever the
/// experiment's start time: a unit started at 2 s holds what one started
/// at 0 holds, to the rounding of the clock's larger numbers.
#[test]
fn the_look_ahead_is_in_solver_time() {
    let (_, at_zero) = held_from(0.0, 0.0, 100, 1e-3);
    let (g, at_two) = held_from(2.0, 0.0, 100, 1e-3);
    for (k, (a, b)) in at_zero.iter().zip(&at_two).enumerate() {
        assert!((a - b).abs() <= 1e-10 * a.abs(), "point {k}: {a} {b}");
    }
    assert_eq!(g.look_aheads(), 100);
}

/// holdStep sets the step beta_hold assumes: holdStep = h is the same as
/// none (the last step's size), holdStep = 2h another value.
#[test]
fn hold_step_is_the_step_beta_hold_assumes() {
    let h = 1e-3;
    let (_, none) = held_from(0.0, 0.0, 5, h);
    let (_, same) = held_from(0.0, h, 5, h);
    let (_, double) = held_from(0.0, 2.0 * h, 5, h);
    // At the first point the last step is unknown: the default
    // experiment's step, 1 ms, is h.
    assert_eq!(none, same);
    for k in 0..5 {
        assert!(
            (double[k] - none[k]).abs() > 1e-9,
            "point {k}: {} {}",
            double[k],
            none[k]
        );
    }
}
