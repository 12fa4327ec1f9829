//! Aerodynamic coefficients as functions of Mach number, eqs. (6)-(7).
//!
//! `L = qd (α C_L^α + β C_L^β)`, `D = qd C_D` with
//! `C_D = C_D0 + k_D α²` (`+ C_Dfd` in the coast, after burn-out), and
//! `M_F = qd l (α C_m^α + β C_m^β + q̄ C_m^q)`, `qd = ½ ρ V² S`, `q̄ = q l / (2V)`.
//! All eight coefficients are splined over Mach (not-a-knot cubics, one
//! interval search for all eight); outside the table the end row is held and
//! the lookup says so.

use crate::spline::{Clamp, Spline};
use crate::tables::AeroTable;

/// The eight coefficients at one Mach number. Per radian; moments about F,
/// referred to S and l.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroCoeffs {
    /// Zero-lift drag coefficient C_D0.
    pub cd0: f64,
    /// Induced-drag factor k_D in `C_D0 + k_D α²`, 1/rad².
    pub kd: f64,
    /// Base-drag increment after burn-out C_Dfd.
    pub cdfd: f64,
    /// Lift derivative in incidence C_L^α, 1/rad.
    pub cla: f64,
    /// Lift derivative in canard deflection C_L^β, 1/rad.
    pub clb: f64,
    /// Pitching-moment derivative about F in incidence C_m^α, 1/rad.
    pub cma: f64,
    /// Pitching-moment derivative about F in canard deflection C_m^β, 1/rad.
    pub cmb: f64,
    /// Pitch-damping derivative C_m^q (per unit q̄ = q l/(2V)).
    pub cmq: f64,
}

/// The splined aerodynamic table.
#[derive(Debug, Clone)]
pub struct Aerodynamics {
    spline: Spline<8>,
    source: String,
}

impl Aerodynamics {
    /// Splines a validated table.
    pub fn new(table: &AeroTable) -> Self {
        let mach = table.abscissa();
        let rows: Vec<[f64; 8]> = table
            .rows
            .iter()
            .map(|r| std::array::from_fn(|i| r[i + 1]))
            .collect();
        Aerodynamics {
            spline: Spline::new(&mach, &rows),
            source: table.source.clone(),
        }
    }

    /// Where the table came from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The Mach range the table covers.
    pub fn mach_range(&self) -> (f64, f64) {
        let k = self.spline.knots();
        (k[0], k[k.len() - 1])
    }

    /// The coefficients at Mach `mach`; outside the table, the end row's.
    #[inline]
    pub fn coeffs(&self, mach: f64) -> (AeroCoeffs, Clamp) {
        self.coeffs_hinted(mach, &mut 0)
    }

    /// The drag coefficients alone, `[C_D0, k_D, C_Dfd]`, with the caller's
    /// interval hint: the values [`Aerodynamics::coeffs_hinted`] gives for
    /// them, to the bit (the three are the spline's first columns).
    #[inline]
    pub fn drag_hinted(&self, mach: f64, hint: &mut usize) -> ([f64; 3], Clamp) {
        self.spline.eval_first_hinted::<3>(mach, hint)
    }

    /// [`Aerodynamics::coeffs`] with the caller's interval hint (see
    /// [`Spline::eval_hinted`]); the same values.
    #[inline]
    pub fn coeffs_hinted(&self, mach: f64, hint: &mut usize) -> (AeroCoeffs, Clamp) {
        let ([cd0, kd, cdfd, cla, clb, cma, cmb, cmq], clamp) = self.spline.eval_hinted(mach, hint);
        (
            AeroCoeffs {
                cd0,
                kd,
                cdfd,
                cla,
                clb,
                cma,
                cmb,
                cmq,
            },
            clamp,
        )
    }
}
