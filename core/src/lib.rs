//! # rocket-guidance
//!
//! The command law of a canard rocket on a straight line through the
//! atmosphere, after A. Codoban, "Determination of necessary commands for the
//! motion of a rocket on a given linear trajectory in the atmosphere": the
//! canard deflection β(t), with the incidence α(t) and the speed V(t), that keep
//! the rocket on a line tilted by θ, through the powered stage, the thrust
//! tail-off and the coast.
//!
//! The equations are those of `docs/equations.md` in the repository, with
//! their numbers in the docs; SI units and radians inside. Sign conventions:
//! see [`model`]. Its dependencies are serde and thiserror, nothing else: the
//! FMUs embed it.
//!
//! * [`params`]: the parameter registry (every parameter once: name, unit,
//!   range, default, description) and [`params::Parameters`].
//! * [`atmosphere`]: density and sound speed, the paper's law or the 1976 standard.
//! * [`tables`]: loading and validation of the tables (aerodynamic, mass,
//!   path, wind, thrust curve; CSV, and RASP `.eng` motor files).
//! * [`spline`]: not-a-knot cubic splines.
//! * [`aero`], [`vehicle`]: coefficients over Mach; mass, thrust, J, ξ over time.
//! * [`motor`]: a motor's thrust curve, the impulse and the mass it burns.
//! * [`path`]: the commanded path: the straight line, or a curve θ(s) from a table.
//! * [`wind`]: the wind over altitude, the air-relative velocity, the air path's rates.
//! * [`model`]: the look-ups of one instant (in a wind, the air's), and the paper's example.
//! * [`guidance`]: the paper's solver (in still air or a known wind), the step
//!   halving and the naive method.
//! * `grid` (internal): the step grid, landing on the breakpoints (the
//!   solver's and the forward model's).
//! * [`plant`]: the rocket flown forward in time from the force and moment
//!   balance, the real one too (wind, servo, launch errors, misaligned thrust).
//!
//! ```
//! use rocket_guidance::{guidance::{Guidance, SolverOptions}, model::FlightModel};
//! use std::sync::Arc;
//! let model = Arc::new(FlightModel::paper_example(23_000.0).unwrap());
//! let mut solver = Guidance::new(model, SolverOptions::default()).unwrap();
//! solver.step_to(1.0, |_| {}).unwrap();
//! assert!(solver.current().beta.abs() < 0.2);
//! ```

#![forbid(unsafe_code)]

pub mod aero;
pub mod atmosphere;
mod cold;
pub mod error;
pub(crate) mod grid;
pub mod guidance;
pub mod model;
pub mod motor;
pub mod params;
pub mod path;
pub mod plant;
pub mod spline;
pub mod tables;
pub mod vehicle;
pub mod wind;

pub use error::{GuidanceError, InvalidParameter, UnknownParameter};
