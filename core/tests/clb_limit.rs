//! The paper's claim: the method works even when C_L^β is tiny or zero, where
//! the explicit formulation (13.c)-(13.d) is stiff or singular.
//!
//! Measured by step halving (relative change of α, β, V between Δt and Δt/2, as
//! in `guidance::halving::compare`), T0 = 23 000 N, 25 s. The full table for both
//! methods and Δt = 4 … 0.5 ms is printed by
//! `cargo run --release --example clb_table`.

mod common;

use common::{example_model, run, run_to_rounding};
use rocket_guidance::guidance::{SolverOptions, halving::compare, naive};

#[test]
fn paper_method_converges_for_every_clb_scale() {
    for scale in [1.0, 0.1, 0.01, 0.001, 0.0] {
        let model = example_model(23_000.0, scale);
        let coarse = run(&model, 1e-3, 25.0);
        let fine = run(&model, 0.5e-3, 25.0);
        assert!(
            coarse.error.is_none() && fine.error.is_none(),
            "{scale}: {:?} {:?}",
            coarse.error,
            fine.error
        );
        let [da, db, dv] = compare(&coarse, &fine);
        println!("C_L^beta x {scale}: relative change alpha {da:.2e}, beta {db:.2e}, V {dv:.2e}");
        // α and V agree to 1e-4 and 1e-9 whatever C_L^β: the paper's claim.
        assert!(da < 1e-4, "alpha changes by {da} at scale {scale}");
        assert!(dv < 1e-9, "V changes by {dv} at scale {scale}");
    }
}

/// At C_L^β = 0, α converges at second order, but β carries impulses at t = 0
/// and the breakpoints whose discrete height grows like 1/Δt: the change of β
/// doubles with each halving.
#[test]
fn at_zero_clb_alpha_converges_and_beta_impulses_grow_like_one_over_dt() {
    let model = example_model(23_000.0, 0.0);
    // α's discretization changes here are ~1e-13 rad, below the default
    // iteration tolerance (1e-12 rad): iterate to rounding to see them.
    let runs: Vec<_> = [2e-3, 1e-3, 0.5e-3, 0.25e-3]
        .iter()
        .map(|&dt| run_to_rounding(&model, dt, 25.0))
        .collect();
    let changes: Vec<[f64; 3]> = runs.windows(2).map(|w| compare(&w[0], &w[1])).collect();
    for w in changes.windows(2) {
        let alpha_order = (w[0][0] / w[1][0]).log2();
        let beta_growth = w[1][1] / w[0][1];
        println!("alpha order {alpha_order:.3}, beta change ratio {beta_growth:.3}");
        assert!(
            (1.8..2.2).contains(&alpha_order),
            "alpha order {alpha_order}"
        );
        assert!(
            (1.7..2.3).contains(&beta_growth),
            "beta change ratio {beta_growth}"
        );
    }
    // The impulse sits at the start: the largest β of the finest run is at t ≈ 0.
    let finest = runs.last().unwrap();
    let peak = finest
        .samples
        .iter()
        .max_by(|a, b| a.beta.abs().total_cmp(&b.beta.abs()))
        .unwrap();
    assert!(peak.t < 0.01, "largest beta at t = {}", peak.t);
}

#[test]
fn naive_method_needs_ever_smaller_steps_then_fails() {
    let naive_run = |scale: f64, dt: f64| {
        naive::run(
            &example_model(23_000.0, scale),
            &SolverOptions {
                dt,
                ..Default::default()
            },
            25.0,
        )
    };
    // C_L^β x 1: fine at 4 ms (the problem is not stiff there; RK4 is even the
    // more accurate of the two, being 4th order).
    assert!(naive_run(1.0, 4e-3).error.is_none());
    // x 0.001: the pitch oscillation is at ~280 Hz; RK4 is unstable at 2 ms.
    let e = naive_run(0.001, 2e-3)
        .error
        .expect("naive RK4 must fail at 2 ms");
    println!("C_L^beta x 0.001 at 2 ms: {e}");
    assert!(e.time().unwrap() < 1.0);
    assert!(naive_run(0.001, 0.5e-3).error.is_none());
    // x 0: singular at once.
    let e = naive_run(0.0, 1e-4)
        .error
        .expect("naive method must refuse C_L^beta = 0");
    println!("C_L^beta = 0: {e}");
    assert_eq!(e.time(), Some(0.0));
}
