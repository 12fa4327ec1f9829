//! An independent forward simulation of the rocket, for verification only.
//!
//! The equations of motion are the library's `plant` module: a planar rigid
//! body (X, Z, V, γ, ϑ, q) written from the force and moment balance, not from
//! the solver's rearranged formulas; it shares only the look-ups (atmosphere,
//! aero table, mass and thrust) with the guidance. Here it is integrated by an
//! independent, high-order integrator, the `ode_solvers` crate's DOP853
//! (Dormand-Prince 8(5,3)), driven by β(t), the command computed by the solver,
//! splined (not-a-knot cubic) through its grid values within each stage.
//!
//! The distance from the path is measured with a geometry computed here
//! ([`RefPath`]), not with the library's position pieces and foot: only the
//! path's definition θ(s) (the spline through the table) is shared.

use ode_solvers::{Dop853, System, Vector6};
use rocket_guidance::guidance::Trajectory;
use rocket_guidance::model::FlightModel;
use rocket_guidance::plant::Departures;
use rocket_guidance::spline::Spline;
use rocket_guidance::vehicle::Stage;
use rocket_guidance::wind::{AirRelative, WindProfile};

const RTOL: f64 = 1e-11;

struct Rocket<'a> {
    model: &'a FlightModel,
    stage: Stage,
    beta: &'a Spline<1>,
    wind: &'a WindProfile,
}

impl System<f64, Vector6<f64>> for Rocket<'_> {
    fn system(&self, t: f64, y: &Vector6<f64>, dy: &mut Vector6<f64>) {
        let s = [y[0], y[1], y[2], y[3], y[4], y[5]];
        let beta = self.beta.eval(t).0[0];
        let d = rocket_guidance::plant::derivatives_in(
            self.model,
            &Departures::thrust(1.0),
            self.wind.at(s[1]),
            self.stage,
            t,
            &s,
            beta,
        )
        .expect("the flight stays inside the model's range")
        .0;
        for i in 0..6 {
            dy[i] = d[i];
        }
    }
}

/// The path's geometry, independently of `rocket_guidance::path`'s position
/// pieces and foot: C(s) = ∫ (cos θ, sin θ) ds by composite 6-point
/// Gauss-Legendre on cells of [`RefPath::CELL`] m over the library's θ(s),
/// and the foot of the normal by bisection on `g(s) = (P − C(s))·T(s)`.
pub struct RefPath<'a> {
    path: &'a rocket_guidance::path::Path,
    /// C at the cell ends k·CELL.
    nodes: Vec<(f64, f64)>,
}

impl<'a> RefPath<'a> {
    /// Cell length, m.
    pub const CELL: f64 = 2.0;

    /// The geometry over [0, s_max].
    pub fn new(path: &'a rocket_guidance::path::Path, s_max: f64) -> Self {
        let n = (s_max / Self::CELL).ceil() as usize + 1;
        let mut nodes = vec![(0.0, 0.0)];
        for k in 0..n {
            let (x, z) = nodes[k];
            let (dx, dz) = Self::integral(path, k as f64 * Self::CELL, (k + 1) as f64 * Self::CELL);
            nodes.push((x + dx, z + dz));
        }
        RefPath { path, nodes }
    }

    fn integral(path: &rocket_guidance::path::Path, a: f64, b: f64) -> (f64, f64) {
        const GL: [(f64, f64); 6] = [
            (-0.932_469_514_203_152, 0.171_324_492_379_170_35),
            (-0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
            (-0.238_619_186_083_196_9, 0.467_913_934_572_691),
            (0.238_619_186_083_196_9, 0.467_913_934_572_691),
            (0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
            (0.932_469_514_203_152, 0.171_324_492_379_170_35),
        ];
        let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
        let (mut x, mut z) = (0.0, 0.0);
        for (xi, w) in GL {
            let (s, c) = path.point(m + h * xi).gamma.sin_cos();
            x += w * c;
            z += w * s;
        }
        (h * x, h * z)
    }

    /// C(s), relative to the start of the path (0 ≤ s ≤ s_max).
    pub fn c(&self, s: f64) -> (f64, f64) {
        assert!(s >= 0.0, "s = {s} before the path");
        let k = ((s / Self::CELL) as usize).min(self.nodes.len() - 2);
        let (x, z) = self.nodes[k];
        let (dx, dz) = Self::integral(self.path, k as f64 * Self::CELL, s);
        (x + dx, z + dz)
    }

    /// (g, d) at s: the tangential and the normal component of P − C(s).
    fn components(&self, (px, pz): (f64, f64), s: f64) -> (f64, f64) {
        let (cx, cz) = self.c(s);
        let (sn, cs) = self.path.point(s).gamma.sin_cos();
        let (dx, dz) = (px - cx, pz - cz);
        (dx * cs + dz * sn, -dx * sn + dz * cs)
    }

    /// The foot of the normal from P (relative to the start of the path)
    /// within `guess ± 20 m`: (s, signed normal distance, positive to the left).
    pub fn foot(&self, p: (f64, f64), guess: f64) -> (f64, f64) {
        let (mut a, mut b) = ((guess - 20.0).max(0.0), guess + 20.0);
        assert!(
            self.components(p, a).0 >= 0.0 && self.components(p, b).0 <= 0.0,
            "no foot within 20 m of s = {guess}"
        );
        for _ in 0..80 {
            let m = 0.5 * (a + b);
            if self.components(p, m).0 >= 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
        let s = 0.5 * (a + b);
        (s, self.components(p, s).1)
    }
}

/// What the forward simulation found.
#[derive(Debug, Clone, Copy)]
pub struct Flight {
    /// Largest |normal distance from the path|, m.
    pub max_deviation: f64,
    /// Largest |γ − θ(s)| at the foot of the normal, rad.
    pub max_gamma_error: f64,
    /// Largest |α_plant − α_guidance| at the grid points, rad.
    pub max_alpha_error: f64,
    /// Largest |V_plant − V_guidance|, m/s.
    pub max_speed_error: f64,
    /// Largest |arc length of the foot − x_guidance|, m.
    pub max_along_error: f64,
    /// DOP853 function evaluations.
    pub evaluations: u64,
}

/// Flies the rocket with the command β(t) of `tr` from the launch state of
/// `model`, comparing with the guidance at every grid point.
pub fn fly(model: &FlightModel, tr: &Trajectory) -> Flight {
    fly_in(model, tr, &WindProfile::still())
}

/// [`fly`] through the wind profile `wind` (the plant's own, whatever the
/// law's model assumed); α compared is the incidence to the air.
pub fn fly_in(model: &FlightModel, tr: &Trajectory, wind: &WindProfile) -> Flight {
    let l = model.launch;
    let s_max = tr.samples.last().map_or(0.0, |s| s.x) + 100.0;
    let geometry = RefPath::new(&model.path, s_max);
    let s0 = &tr.samples[0];
    let (x0, z0) = geometry.c(l.x0);
    let gamma0 = model.path.point(l.x0).gamma;
    let (sg, cg) = gamma0.sin_cos();
    let delta0 = AirRelative::new(l.v0, sg, cg, wind.at(l.h0 + z0)).delta;
    let mut y = Vector6::new(
        x0,
        l.h0 + z0,
        l.v0,
        gamma0,
        gamma0 + delta0 + s0.alpha,
        l.q0,
    );
    let mut out = Flight {
        max_deviation: 0.0,
        max_gamma_error: 0.0,
        max_alpha_error: 0.0,
        max_speed_error: 0.0,
        max_along_error: 0.0,
        evaluations: 0,
    };
    // Split the samples at the stage changes: each stage's β is one spline.
    let mut start = 0;
    while start + 1 < tr.samples.len() {
        let stage = tr.samples[start + 1].stage;
        let mut end = start + 1;
        while end + 1 < tr.samples.len() && tr.samples[end + 1].stage == stage {
            end += 1;
        }
        let seg = &tr.samples[start..=end];
        assert!(
            seg.len() >= 4,
            "a stage needs at least 4 grid points for the β spline"
        );
        let t: Vec<f64> = seg.iter().map(|s| s.t).collect();
        let b: Vec<[f64; 1]> = seg.iter().map(|s| [s.beta]).collect();
        let beta = Spline::new(&t, &b);
        // β is a cubic on each grid interval, with jumps in its third derivative
        // at the knots: integrate interval by interval, so that DOP853 never
        // steps across a knot.
        for (i, g) in seg.iter().enumerate().skip(1) {
            let mut solver = Dop853::from_param(
                Rocket {
                    model,
                    stage,
                    beta: &beta,
                    wind,
                },
                t[i - 1],
                t[i],
                t[i] - t[i - 1],
                y,
                RTOL,
                RTOL,
                0.9,
                0.0,
                0.333,
                6.0,
                t[i] - t[i - 1],
                t[i] - t[i - 1],
                100_000,
                1000,
                ode_solvers::dop_shared::OutputType::Sparse,
            );
            let stats = solver.integrate().expect("DOP853 integrates the flight");
            out.evaluations += stats.num_eval as u64;
            y = *solver.y_out().last().expect("an end point");
            let (along, dev) = geometry.foot((y[0], y[1] - l.h0), g.x);
            out.max_deviation = out.max_deviation.max(dev.abs());
            let theta = model.path.point(along).gamma;
            out.max_gamma_error = out.max_gamma_error.max((y[3] - theta).abs());
            let (sg, cg) = y[3].sin_cos();
            let delta = AirRelative::new(y[2], sg, cg, wind.at(y[1])).delta;
            out.max_alpha_error = out
                .max_alpha_error
                .max((y[4] - y[3] - delta - g.alpha).abs());
            out.max_speed_error = out.max_speed_error.max((y[2] - g.v).abs());
            out.max_along_error = out.max_along_error.max((along - g.x).abs());
        }
        start = end;
    }
    out
}
