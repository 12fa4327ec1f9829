//! One 25-s run of the paper's example (T0 = 23 000 N, Δt = 1 ms), for profilers:
//! `valgrind --tool=callgrind target/release/examples/one_run`.
use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::FlightModel;
use std::sync::Arc;

fn main() {
    let model = Arc::new(FlightModel::paper_example(23_000.0).expect("the example model"));
    let mut g = Guidance::new(model, SolverOptions::default()).expect("initial point");
    g.step_to(25.0, |_| {}).expect("the example runs");
    println!("beta(25) = {}", g.current().beta);
}
