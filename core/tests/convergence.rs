//! Convergence of the paper's method: halving Δt shows second order (set by the
//! backward differences (15)) for α, β and V in the asymptotic range.
//!
//! Errors are measured against a run at Δt/32 of the finest step tested, on the
//! grid of the coarsest (the grids nest exactly). Outside the asymptotic range,
//! at Δt of several ms, the backward differences damp the pitch oscillation of
//! (12) (about 9 Hz at launch) and the observed order is lower: 1.4 between 8
//! and 4 ms, 1.85 between 4 and 2 ms, as the docs of `guidance` say.

mod common;

use common::{THRUSTS, errors, example_model, run};

#[test]
fn second_order_in_alpha_beta_and_v() {
    for thrust in THRUSTS {
        let model = example_model(thrust, 1.0);
        let reference = run(&model, 0.5e-3 / 32.0, 25.0);
        let dts = [2e-3, 1e-3, 0.5e-3];
        let errs: Vec<[f64; 3]> = dts
            .iter()
            .map(|&dt| errors(&run(&model, dt, 25.0), &reference))
            .collect();
        for (k, pair) in errs.windows(2).enumerate() {
            let order: Vec<f64> = (0..3).map(|i| (pair[0][i] / pair[1][i]).log2()).collect();
            println!(
                "T0 = {thrust:>6} N, dt {} -> {} ms: errors alpha {:.3e} rad, beta {:.3e} rad, V {:.3e} m/s; orders {:.3} {:.3} {:.3}",
                dts[k] * 1e3,
                dts[k + 1] * 1e3,
                pair[1][0],
                pair[1][1],
                pair[1][2],
                order[0],
                order[1],
                order[2]
            );
            // Between 2 and 1 ms the damping of the oscillation still shows
            // (1.97 measured); between 1 and 0.5 ms it is 1.99.
            let lo = if k == 0 { 1.85 } else { 1.93 };
            for (name, o) in ["alpha", "beta", "V"].iter().zip(&order) {
                assert!((lo..2.1).contains(o), "{name} order {o} for T0 = {thrust}");
            }
        }
        // At 1 ms the absolute errors are those the forward simulation sees.
        assert!(errs[1][0] < 1e-6 && errs[1][2] < 1e-6, "{:?}", errs[1]);
    }
}
