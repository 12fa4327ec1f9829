//! The output derivatives ([`rocket_guidance::guidance::rates`]) against an
//! independent reference: central differences of a run at a twentieth of
//! the step, at points inside each stage and past the startup.

use rocket_guidance::guidance::{Guidance, Sample, SolverOptions};
use rocket_guidance::model::FlightModel;
use std::sync::Arc;

fn samples(thrust: f64, dt: f64, t_end: f64) -> Vec<Sample> {
    let model = Arc::new(FlightModel::paper_example(thrust).unwrap());
    let opts = SolverOptions {
        dt,
        ..SolverOptions::default()
    };
    Guidance::new(model, opts)
        .unwrap()
        .run(t_end)
        .into_result()
        .unwrap()
        .samples
}

#[test]
fn the_derivatives_match_central_differences_of_a_fine_run() {
    let fine_dt = 5e-5;
    let fine = samples(50_000.0, fine_dt, 12.0);
    let at = |t: f64| fine[(t / fine_dt).round() as usize];
    let model = Arc::new(FlightModel::paper_example(50_000.0).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    for t in [1.5, 2.8, 8.0, 12.0 - 0.01] {
        g.step_to(t, |_| {}).unwrap();
        let r = g.output_rates();
        let s = *g.current();
        let d = 5e-4;
        let (a, b, c) = (at(t - d), at(t), at(t + d));
        let central = |f: fn(&Sample) -> f64| {
            (
                (f(&c) - f(&a)) / (2.0 * d),
                (f(&c) - 2.0 * f(&b) + f(&a)) / (d * d),
            )
        };
        let beta = central(|s| s.beta);
        let alpha = central(|s| s.alpha);
        let v = central(|s| s.v);
        let q = central(|s| s.q);
        println!(
            "t = {t}: beta' {:.6e} vs {:.6e}, beta'' {:.6e} vs {:.6e}, alpha' {:.6e} vs {:.6e}, alpha'' {:.6e} vs {:.6e}, V' {:.6e} vs {:.6e}, V'' {:.6e} vs {:.6e}, q' {:.6e} vs {:.6e}",
            r.beta[0],
            beta.0,
            r.beta[1],
            beta.1,
            r.alpha[0],
            alpha.0,
            r.alpha[1],
            alpha.1,
            r.v[0],
            v.0,
            r.v[1],
            v.1,
            r.q[0],
            q.0
        );
        // The solutions at the two steps differ by the 1-ms run's O(Δt²)
        // error and, in the second derivatives, by the lightly damped 9 Hz
        // oscillation of the α-equation, which the differences damp
        // differently at the two steps (measured: 1-2 % of β'' and α'' on
        // the tail-off, 1.2e-3 rad/s² in β'' at 1.5 s).
        let close = |what: &str, got: f64, reference: f64, rel: f64, abs: f64| {
            assert!(
                (got - reference).abs() <= rel * reference.abs() + abs,
                "t = {t}: {what} {got:e} vs {reference:e}"
            );
        };
        close("beta'", r.beta[0], beta.0, 0.0, 2.5e-4);
        close("beta''", r.beta[1], beta.1, 0.03, 2e-3);
        close("alpha'", r.alpha[0], alpha.0, 0.0, 3e-5);
        close("alpha''", r.alpha[1], alpha.1, 0.03, 2e-4);
        close("V'", r.v[0], v.0, 1e-6, 0.0);
        close("V''", r.v[1], v.1, 1e-5, 1e-3);
        close("q'", r.q[0], q.0, 0.03, 2e-4);
        // On the line q = α̇ and ε = α̈, and ẋ = V, ẍ = V̇.
        assert_eq!(r.alpha[0], s.q);
        assert_eq!(r.q[0], s.eps);
        assert_eq!(r.x, [s.v, r.v[0]]);
    }
}
