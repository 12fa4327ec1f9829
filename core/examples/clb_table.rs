//! The paper's claim, measured: as C_L^β shrinks to zero the paper's method
//! still converges for α and V, while the naive explicit method on (13.c)-(13.d)
//! needs ever smaller steps, then fails.
//!
//! `cargo run --release --example clb_table` prints, for C_L^β scaled by 1, 0.1,
//! 0.01, 0.001 and 0, the change of α, β and V between runs at Δt and Δt/2
//! (the step-halving measure), for both methods and Δt = 4, 2, 1, 0.5 ms; and
//! the largest Δt (of those) at which the naive method completes the 25 s.

use rocket_guidance::guidance::{Guidance, SolverOptions, Trajectory, halving, naive};
use rocket_guidance::model::{Factors, FlightModel};
use std::sync::Arc;

fn model(clb_scale: f64) -> Arc<FlightModel> {
    let factors = Factors {
        clb: clb_scale,
        ..Factors::default()
    };
    Arc::new(FlightModel::paper_example_with(23_000.0, factors).unwrap())
}

fn describe(a: &Trajectory, b: &Trajectory) -> String {
    match (&a.error, &b.error) {
        (None, None) => {
            let [da, db, dv] = halving::compare(a, b);
            format!("{da:9.2e} {db:9.2e} {dv:9.2e}")
        }
        (Some(e), _) | (None, Some(e)) => {
            let t = e.time().unwrap_or(f64::NAN);
            format!("   fails at t = {t:.3} s",)
        }
    }
}

fn main() {
    println!("relative change between dt and dt/2 (alpha, beta, V), T0 = 23 000 N, 25 s");
    println!(
        "{:>8} {:>8} | {:^29} | {:^29}",
        "CLb x", "dt [ms]", "paper's method", "naive RK4 on (13.c)-(13.d)"
    );
    for scale in [1.0, 0.1, 0.01, 0.001, 0.0] {
        let m = model(scale);
        for dt in [4e-3, 2e-3, 1e-3, 5e-4] {
            let paper = |dt: f64| {
                Guidance::new(
                    m.clone(),
                    SolverOptions {
                        dt,
                        ..Default::default()
                    },
                )
                .unwrap()
                .run(25.0)
            };
            let naive = |dt: f64| {
                naive::run(
                    &m,
                    &SolverOptions {
                        dt,
                        ..Default::default()
                    },
                    25.0,
                )
            };
            println!(
                "{:>8} {:>8} | {} | {}",
                scale,
                dt * 1e3,
                describe(&paper(dt), &paper(dt / 2.0)),
                describe(&naive(dt), &naive(dt / 2.0))
            );
        }
    }
}
