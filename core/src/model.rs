//! The flight model: the look-ups of one instant combined into [`Conditions`].
//!
//! Sign conventions (those of `docs/equations.md`):
//!
//! * x is the distance flown along the commanded path (the arc length s of
//!   [`crate::path`]); V = ẋ. On the line, tilted by θ above the horizontal,
//!   the altitude is `h = h0 + x sin θ` (8); on a curve `h = h0 + Z(x)`.
//! * The flight-path angle is the path's, γ = θ(x), so `γ̇ = κ V` and
//!   `γ̈ = κ' V² + κ V̇` (κ = dθ/ds, κ' = dκ/ds; both 0 on the line).
//! * α (incidence) is the angle from the velocity to the body axis, β the canard
//!   deflection; both positive nose-up. The pitch attitude is γ + α, so the
//!   pitch rate is `q = α̇ + κ V` and its rate `ε = α̈ + γ̈` (on the line
//!   `q = α̇`, `ε = α̈`).
//! * Lift L is normal to V, positive upward for positive α; D opposes V.
//! * Pitching moments are positive nose-up. `M_F` is taken about the fixed body
//!   point F; ξ is the distance from F to the centre of mass C, **positive when F
//!   lies aft of C**, so the moment about C is `M_F − ξ (L cos α + D sin α)`.
//! * In a wind ([`FlightModel::wind`], [`crate::wind`]) the path, x, V and γ
//!   stay the ground's; the aerodynamics see the air-relative velocity:
//!   airspeed V_a, air path angle γ_a = γ + δ, α the incidence to it, so the
//!   pitch attitude is γ + δ + α. The Mach number, qd and l/(2V_a) are the
//!   air's; G* and V̇ gain the wind's terms (docs/equations.md, "The law in
//!   a known wind"). In still air δ = 0 and V_a = V exactly.
//! * Angles are radians inside; degrees only for display.

use crate::aero::{AeroCoeffs, Aerodynamics};
use crate::atmosphere::{AirState, Atmosphere};
use crate::error::{GuidanceError, InvalidParameter};
use crate::path::{Path, PathPoint};
use crate::spline::Clamp;
use crate::tables;
use crate::vehicle::{Stage, Vehicle, VehicleState};
use crate::wind::{AirRelative, WindProfile};

// The parameter groups are defined with the registry (`crate::params`).
pub use crate::params::{EXAMPLE_AERO_CSV, EXAMPLE_MASS_CSV, Factors, Launch, Parameters};

/// Where the last look-ups fell in the aerodynamic and mass tables (interval
/// indices): a search hint that changes no value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Hints {
    /// Interval of the Mach table.
    pub aero: usize,
    /// Interval of the mass-properties table.
    pub mass: usize,
    /// Band of the atmosphere model.
    pub atmosphere: usize,
    /// Sub-interval of the path's position.
    pub path: usize,
}

/// Everything the equations need at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Conditions {
    /// Time, s.
    pub t: f64,
    /// Distance along the path, m.
    pub x: f64,
    /// Altitude, m.
    pub h: f64,
    /// Horizontal distance from the start of the path, m.
    pub downrange: f64,
    /// The path's angle γ and curvature at x.
    pub path: PathPoint,
    /// Ground speed, m/s.
    pub v: f64,
    /// The wind at the body `[w_x, w_z]`, m/s (the profile's plus the
    /// solver's measured part); the air-relative velocity is
    /// [`Conditions::air`].
    pub wind: [f64; 2],
    /// Density, kg/m³.
    pub rho: f64,
    /// Speed of sound, m/s.
    pub a: f64,
    /// Mach number V_a/a.
    pub mach: f64,
    /// Dynamic pressure times area, qd = ½ρV_a²S, N.
    pub qd: f64,
    /// The stage whose law these were evaluated under.
    pub stage: Stage,
    /// Mass, thrust, J, ξ.
    pub veh: VehicleState,
    /// Aerodynamic coefficients at this Mach.
    pub aero: AeroCoeffs,
    /// Whether the Mach number fell outside the aerodynamic table.
    pub clamp: Option<Clamp>,
    /// T* = T/qd (11).
    pub t_star: f64,
    /// G*_κ = m (g cos γ + κ V²) / qd: eq. (11)'s G* = m g cos θ / qd with
    /// the centripetal term of a curved path (docs/equations.md, (11')). In
    /// a wind `m (g cos γ_a + κ V² cos δ) / qd` here; the solver adds the
    /// term `− m V̇ sin δ / qd` that needs α ([`crate::guidance`]).
    pub g_star: f64,
    /// J* = J/(qd l) (11), s².
    pub j_star: f64,
    /// ξ̄ = ξ/l (11).
    pub xi_bar: f64,
    /// l/(2V_a), s: q̄ = q l/(2V_a).
    pub l_2v: f64,
    /// Drag coefficient at zero incidence for this stage: C_D0 (+ C_Dfd in the
    /// coast), eq. (7).
    pub cd_zero: f64,
}

impl Conditions {
    /// The air-relative velocity: airspeed V_a and δ = γ_a − γ (V and 0
    /// exactly in still air). Computed, not stored: the conditions stay as
    /// small as the still air's need.
    #[inline]
    pub fn air(&self) -> AirRelative {
        AirRelative::new(self.v, self.path.sin, self.path.cos, self.wind)
    }

    /// C_D = C_D0 + k_D α² (+ C_Dfd in the coast), eq. (7).
    #[inline]
    pub fn cd(&self, alpha: f64) -> f64 {
        self.cd_zero + self.aero.kd * alpha * alpha
    }
}

/// What the first Runge-Kutta stage of a step needs of the conditions at
/// its start: the solver keeps it from the end of the previous step (a
/// cache, checked against (t, x, V, stage) before use), half the size of
/// the [`Conditions`] it is taken from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StageStart {
    pub(crate) t: f64,
    pub(crate) x: f64,
    pub(crate) v: f64,
    pub(crate) stage: Stage,
    /// Altitude and density: the atmosphere's reference for the inner stages.
    pub(crate) h: f64,
    pub(crate) rho: f64,
    thrust: f64,
    mass: f64,
    qd: f64,
    cd_zero: f64,
    kd: f64,
    path: PathPoint,
    wind: [f64; 2],
}

impl From<&Conditions> for StageStart {
    #[inline(always)]
    fn from(c: &Conditions) -> Self {
        StageStart {
            t: c.t,
            x: c.x,
            v: c.v,
            stage: c.stage,
            h: c.h,
            rho: c.rho,
            thrust: c.veh.thrust,
            mass: c.veh.mass,
            qd: c.qd,
            cd_zero: c.cd_zero,
            kd: c.aero.kd,
            path: c.path,
            wind: c.wind,
        }
    }
}

/// The rocket, its aerodynamics, the atmosphere and the launch.
#[derive(Debug, Clone)]
pub struct FlightModel {
    /// Mass, thrust and mass properties.
    pub vehicle: Vehicle,
    /// The aerodynamic table.
    pub aero: Aerodynamics,
    /// Density and sound speed model.
    pub atmosphere: Atmosphere,
    /// The initial state (and the line's angle, when the path is the line).
    pub launch: Launch,
    /// The commanded path.
    pub path: Path,
    /// Gravity g, m/s².
    pub g: f64,
    /// The wind the law flies through (the forecast): still air unless set
    /// by [`FlightModel::with_wind`].
    pub wind: WindProfile,
}

impl FlightModel {
    /// Combines the parts, after checking the launch and g.
    pub fn new(
        vehicle: Vehicle,
        aero: Aerodynamics,
        atmosphere: Atmosphere,
        launch: Launch,
        path: Path,
        g: f64,
    ) -> Result<Self, InvalidParameter> {
        launch.validate()?;
        crate::params::G.check(g, f64::NAN)?;
        Ok(FlightModel {
            vehicle,
            aero,
            atmosphere,
            launch,
            path,
            g,
            wind: WindProfile::still(),
        })
    }

    /// The model flown through the wind profile `wind`.
    pub fn with_wind(mut self, wind: WindProfile) -> Self {
        self.wind = wind;
        self
    }

    /// The model with a motor's thrust curve in place of the law (5)
    /// ([`Vehicle::with_thrust_curve`]); refused if the mass table does not
    /// cover its burn.
    pub fn with_thrust_curve(
        mut self,
        curve: crate::motor::ThrustCurve,
    ) -> Result<Self, InvalidParameter> {
        self.vehicle = self.vehicle.with_thrust_curve(curve)?;
        Ok(self)
    }

    /// The wind at altitude `h`: the profile's plus `gust`.
    #[inline(always)]
    fn wind_at(&self, h: f64, gust: [f64; 2]) -> [f64; 2] {
        if self.wind.is_still() {
            return gust;
        }
        let [x, z] = self.wind.at(h);
        [x + gust[0], z + gust[1]]
    }

    /// The paper's example (section 6) with thrust `thrust` (N), on the bundled
    /// tables, the paper's atmosphere and standard gravity.
    pub fn paper_example(thrust: f64) -> Result<Self, GuidanceError> {
        FlightModel::paper_example_with(thrust, Factors::default())
    }

    /// The paper's example with factors on the table columns (e.g. C_L^β scaled).
    pub fn paper_example_with(thrust: f64, factors: Factors) -> Result<Self, GuidanceError> {
        let (aero, mass) = example_tables();
        let mut p = Parameters::paper_example(thrust);
        p.factors = factors;
        Ok(p.build(&aero, &mass)?)
    }

    /// Altitude at distance x along the path, eq. (8) on the line, m.
    #[inline]
    pub fn altitude(&self, x: f64) -> f64 {
        self.launch.h0 + self.path.position(x).1
    }

    /// The altitude and sin γ at x (what a Runge-Kutta stage needs).
    #[inline(always)]
    fn altitude_sin(&self, x: f64, hint: &mut usize) -> (f64, f64) {
        let (z, sin) = self.path.z_sin_hinted(x, hint);
        (self.launch.h0 + z, sin)
    }

    /// The altitude, the path's angle and curvature, and the downrange
    /// distance at x, from one look-up (on the line: eq. (8) and θ).
    #[inline(always)]
    fn geometry(&self, x: f64, hint: &mut usize) -> (f64, PathPoint, f64) {
        match &self.path {
            Path::Line(l) => (self.launch.h0 + x * l.sin, l.point(), x * l.cos),
            Path::Curve(c) => {
                let (px, pz) = c.position(x, hint);
                (self.launch.h0 + pz, c.point(x, hint), px)
            }
        }
    }

    /// The look-ups at (t, x, V) under the law of `stage`.
    #[inline]
    pub fn conditions(
        &self,
        t: f64,
        x: f64,
        v: f64,
        stage: Stage,
    ) -> Result<Conditions, GuidanceError> {
        self.conditions_hinted(t, x, v, stage, [0.0; 2], &mut Hints::default())
    }

    /// [`FlightModel::conditions`] with the caller's table-interval hints (a solver
    /// keeps them from one step to the next; the same values) and a wind
    /// `gust` added to the profile's (m/s; the measured wind).
    #[inline]
    pub fn conditions_hinted(
        &self,
        t: f64,
        x: f64,
        v: f64,
        stage: Stage,
        gust: [f64; 2],
        hints: &mut Hints,
    ) -> Result<Conditions, GuidanceError> {
        if self.is_still(gust) {
            self.conditions_in::<false>(t, x, v, stage, gust, hints)
        } else {
            self.conditions_in::<true>(t, x, v, stage, gust, hints)
        }
    }

    /// Whether the law flies in still air: no profile, no measured wind
    /// `gust`.
    #[inline(always)]
    pub fn is_still(&self, gust: [f64; 2]) -> bool {
        self.wind.is_still() && gust == [0.0; 2]
    }

    /// [`FlightModel::conditions_hinted`] compiled for still air (`WIND`
    /// false: the paper's arithmetic, no wind's code) or for a wind.
    #[inline(always)]
    pub(crate) fn conditions_in<const WIND: bool>(
        &self,
        t: f64,
        x: f64,
        v: f64,
        stage: Stage,
        gust: [f64; 2],
        hints: &mut Hints,
    ) -> Result<Conditions, GuidanceError> {
        check_speed(t, v)?;
        let (h, path, downrange) = self.geometry(x, &mut hints.path);
        let air = self.air(t, h, None, hints)?;
        let (wind, rel) = if WIND {
            let wind = self.wind_at(h, gust);
            let rel = AirRelative::new(v, path.sin, path.cos, wind);
            check_airspeed(t, rel.airspeed)?;
            (wind, rel)
        } else {
            ([0.0; 2], AirRelative::still(v))
        };
        let (mach, qd) = self.mach_qd(&air, rel.airspeed);
        let (aero, clamp) = self.aero.coeffs_hinted(mach, &mut hints.aero);
        let veh = self.vehicle.at_hinted(t, stage, &mut hints.mass);
        let p = self.vehicle.params();
        let cd_zero = cd_zero(stage, aero.cd0, aero.cdfd);
        // One division for the three groups over qd (qd is on the path from V;
        // their numerators are not).
        let inv_qd = 1.0 / qd;
        Ok(Conditions {
            t,
            x,
            h,
            downrange,
            path,
            v,
            wind,
            rho: air.rho,
            a: air.a,
            mach,
            qd,
            stage,
            veh,
            aero,
            clamp: (clamp != Clamp::Inside).then_some(clamp),
            t_star: veh.thrust * inv_qd,
            g_star: if WIND {
                g_star(veh.mass, self.g, &path, v, &rel) * inv_qd
            } else {
                // κ = 0 on the line: the added term is +0.0, the value (11)'s.
                (veh.mass * self.g * path.cos + veh.mass * path.kappa * (v * v)) * inv_qd
            },
            j_star: (veh.j / p.ref_length) * inv_qd,
            xi_bar: veh.xi / p.ref_length,
            l_2v: p.ref_length / (2.0 * rel.airspeed),
            cd_zero,
        })
    }

    /// The air at altitude h; near `reference` (altitude, density) when
    /// given (see [`Atmosphere::near`]).
    #[inline(always)]
    fn air(
        &self,
        t: f64,
        h: f64,
        reference: Option<(f64, f64)>,
        hints: &mut Hints,
    ) -> Result<AirState, GuidanceError> {
        let near = reference.and_then(|r| self.atmosphere.near(h, r, hints.atmosphere));
        let air = match near {
            Some(air) => air,
            None => self
                .atmosphere
                .at_hinted(h, &mut hints.atmosphere)
                .map_err(|source| GuidanceError::Altitude { t, source })?,
        };
        Ok(air)
    }

    /// The Mach number V/a and qd = ½ρV²S, grouped so that V enters last:
    /// 1/a and ½ρS depend on the altitude only and are ready before V in a
    /// Runge-Kutta stage, which leaves one product each on the path from V
    /// (the values differ from `V/a` and `½ρVVS` by rounding).
    #[inline]
    fn mach_qd(&self, air: &AirState, v: f64) -> (f64, f64) {
        let area = self.vehicle.params().area;
        (v * (1.0 / air.a), (0.5 * air.rho * area) * (v * v))
    }

    /// V̇ (13.b) at (t, x, V) under `stage`, for incidence α with cosine
    /// `cos_alpha`, from only the look-ups V̇ needs: the atmosphere, the drag
    /// columns (C_D0, k_D, C_Dfd), mass and thrust; not the moment
    /// coefficients, J, ξ or the groups of the α equation. The inner
    /// Runge-Kutta stages of a step use it, with the step's start as the
    /// atmosphere's `reference` (altitude, density; see
    /// [`Atmosphere::near`]). Same checks as [`FlightModel::conditions_hinted`],
    /// and, without a reference, the same value, to the bit, as
    /// [`FlightModel::v_dot_cos`] on those conditions (with one, the same to
    /// rounding).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn v_dot_at(
        &self,
        t: f64,
        x: f64,
        v: f64,
        stage: Stage,
        alpha: f64,
        cos_alpha: f64,
        reference: Option<(f64, f64)>,
        gust: [f64; 2],
        hints: &mut Hints,
    ) -> Result<f64, GuidanceError> {
        if self.is_still(gust) {
            self.v_dot_in::<false>(t, x, v, stage, (alpha, cos_alpha), reference, gust, hints)
        } else {
            self.v_dot_in::<true>(t, x, v, stage, (alpha, cos_alpha), reference, gust, hints)
        }
    }

    /// [`FlightModel::v_dot_at`] compiled for still air or (`WIND`) a wind.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn v_dot_in<const WIND: bool>(
        &self,
        t: f64,
        x: f64,
        v: f64,
        stage: Stage,
        (alpha, cos_alpha): (f64, f64),
        reference: Option<(f64, f64)>,
        gust: [f64; 2],
        hints: &mut Hints,
    ) -> Result<f64, GuidanceError> {
        check_speed(t, v)?;
        if WIND {
            return self.v_dot_in_wind(t, x, v, stage, (alpha, cos_alpha), reference, gust, hints);
        }
        let (h, sin_gamma) = self.altitude_sin(x, &mut hints.path);
        let air = self.air(t, h, reference, hints)?;
        let (mach, qd) = self.mach_qd(&air, v);
        let ([cd0, kd, cdfd], _) = self.aero.drag_hinted(mach, &mut hints.aero);
        let (mass, thrust) = self.vehicle.mass_thrust(t, stage);
        Ok(self.accel(
            thrust,
            mass,
            qd,
            cd_zero(stage, cd0, cdfd),
            kd,
            (alpha, cos_alpha),
            sin_gamma,
        ))
    }

    /// [`FlightModel::v_dot_at`] in a wind: the path's point (γ and κ), the
    /// air-relative velocity there and (13.b) in the air's frame
    /// ([`FlightModel::v_dot_cos`]).
    #[allow(clippy::too_many_arguments)]
    fn v_dot_in_wind(
        &self,
        t: f64,
        x: f64,
        v: f64,
        stage: Stage,
        alpha: (f64, f64),
        reference: Option<(f64, f64)>,
        gust: [f64; 2],
        hints: &mut Hints,
    ) -> Result<f64, GuidanceError> {
        let (h, path, _) = self.geometry(x, &mut hints.path);
        let air = self.air(t, h, reference, hints)?;
        let rel = AirRelative::new(v, path.sin, path.cos, self.wind_at(h, gust));
        check_airspeed(t, rel.airspeed)?;
        let (mach, qd) = self.mach_qd(&air, rel.airspeed);
        let ([cd0, kd, cdfd], _) = self.aero.drag_hinted(mach, &mut hints.aero);
        let (mass, thrust) = self.vehicle.mass_thrust(t, stage);
        let still = self.accel(thrust, mass, qd, cd_zero(stage, cd0, cdfd), kd, alpha, 0.0);
        Ok(self.accel_in_wind(still, &path, v, &rel))
    }

    /// Acceleration along the path, eq. (13.b) in dimensional form:
    /// `V̇ = (T cos α − D)/m − g sin γ` (on the line γ = θ, and this equals
    /// `g [(T* cos α − C_D) cos θ / G* − sin θ]`). m/s².
    #[inline]
    pub fn v_dot(&self, c: &Conditions, alpha: f64) -> f64 {
        self.v_dot_cos(c, alpha, alpha.cos())
    }

    /// [`FlightModel::v_dot`] with cos α given. In a wind, (13.b) in the
    /// air's frame solved for the ground's V̇ (docs/equations.md, (13.b'')).
    #[inline]
    pub fn v_dot_cos(&self, c: &Conditions, alpha: f64, cos_alpha: f64) -> f64 {
        if c.wind == [0.0; 2] {
            self.v_dot_cos_in::<false>(c, alpha, cos_alpha)
        } else {
            self.v_dot_cos_in::<true>(c, alpha, cos_alpha)
        }
    }

    /// [`FlightModel::v_dot_cos`] compiled for still air or (`WIND`) a wind
    /// (the conditions' own wind: zero gives the still air's value).
    #[inline(always)]
    pub(crate) fn v_dot_cos_in<const WIND: bool>(
        &self,
        c: &Conditions,
        alpha: f64,
        cos_alpha: f64,
    ) -> f64 {
        let in_wind = WIND && c.wind != [0.0; 2];
        let a = self.accel(
            c.veh.thrust,
            c.veh.mass,
            c.qd,
            c.cd_zero,
            c.aero.kd,
            (alpha, cos_alpha),
            if in_wind { 0.0 } else { c.path.sin },
        );
        if in_wind {
            self.accel_in_wind(a, &c.path, c.v, &c.air())
        } else {
            a
        }
    }

    /// The ground's V̇ in a wind from `(T cos α − D)/m` (α to the air, D
    /// from V_a): the balance along the air path, `m (V̇ cos δ + V γ̇ sin δ)
    /// = T cos α − D − m g sin γ_a` (γ̇ = κ V, γ_a = γ + δ), solved for V̇.
    #[inline]
    fn accel_in_wind(&self, thrust_drag: f64, path: &PathPoint, v: f64, rel: &AirRelative) -> f64 {
        let sin_gamma_a = path.sin * rel.cos_delta + path.cos * rel.sin_delta;
        (thrust_drag - self.g * sin_gamma_a - path.kappa * (v * v) * rel.sin_delta) / rel.cos_delta
    }

    /// [`FlightModel::v_dot_cos_in`] from a step's [`StageStart`]: the same
    /// operands, the same value to the bit.
    #[inline(always)]
    pub(crate) fn v_dot_start<const WIND: bool>(
        &self,
        s: &StageStart,
        alpha: f64,
        cos_alpha: f64,
    ) -> f64 {
        let in_wind = WIND && s.wind != [0.0; 2];
        let a = self.accel(
            s.thrust,
            s.mass,
            s.qd,
            s.cd_zero,
            s.kd,
            (alpha, cos_alpha),
            if in_wind { 0.0 } else { s.path.sin },
        );
        if in_wind {
            let rel = AirRelative::new(s.v, s.path.sin, s.path.cos, s.wind);
            self.accel_in_wind(a, &s.path, s.v, &rel)
        } else {
            a
        }
    }

    /// `(T cos α − qd C_D)/m − g sin γ` with `C_D = cd_zero + k_D α²` (7):
    /// the one expression of V̇, whichever look-up fed it.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn accel(
        &self,
        thrust: f64,
        mass: f64,
        qd: f64,
        cd_zero: f64,
        kd: f64,
        (alpha, cos_alpha): (f64, f64),
        sin_gamma: f64,
    ) -> f64 {
        // 1/m by itself: the mass depends on t only, so the reciprocal is
        // ready early and the path from V ends in a product, not a division.
        (thrust * cos_alpha - qd * (cd_zero + kd * alpha * alpha)) * (1.0 / mass)
            - self.g * sin_gamma
    }
}

/// V > 0, the check of every look-up.
#[inline(always)]
fn check_speed(t: f64, v: f64) -> Result<(), GuidanceError> {
    if v.is_nan() || v <= 0.0 {
        crate::cold::rare();
        return Err(GuidanceError::NonPositiveSpeed { t, v });
    }
    Ok(())
}

/// V_a > 0: the aerodynamics need an air-relative velocity.
#[inline(always)]
fn check_airspeed(t: f64, va: f64) -> Result<(), GuidanceError> {
    if va.is_nan() || va <= 0.0 {
        crate::cold::rare();
        return Err(GuidanceError::Singular {
            t,
            quantity: "the airspeed",
            value: va,
            why: "the rocket moves with the wind: no aerodynamic force is defined",
        });
    }
    Ok(())
}

/// G* times qd: `m (g cos γ + κ V²)` in still air (κ = 0 on the line: the
/// added term is +0.0, the value (11)'s); in a wind, the balance normal to
/// the air path without its V̇ term, `m (g cos γ_a + κ V² cos δ)`.
#[inline(always)]
pub(crate) fn g_star(mass: f64, g: f64, path: &PathPoint, v: f64, rel: &AirRelative) -> f64 {
    if rel.sin_delta == 0.0 {
        mass * g * path.cos + mass * path.kappa * (v * v)
    } else {
        let cos_gamma_a = path.cos * rel.cos_delta - path.sin * rel.sin_delta;
        mass * g * cos_gamma_a + mass * path.kappa * (v * v) * rel.cos_delta
    }
}

/// The drag coefficient at zero incidence under `stage`: C_D0, plus the base
/// drag C_Dfd in the coast (7).
#[inline]
fn cd_zero(stage: Stage, cd0: f64, cdfd: f64) -> f64 {
    match stage {
        Stage::Coast => cd0 + cdfd,
        _ => cd0,
    }
}

impl Parameters {
    /// Builds the model on the given tables and the straight line at θ,
    /// after checking every parameter ([`Parameters::validate`]).
    pub fn build(
        &self,
        aero: &tables::AeroTable,
        mass: &tables::MassTable,
    ) -> Result<FlightModel, InvalidParameter> {
        self.build_on(aero, mass, Path::line(self.launch.theta))
    }

    /// [`Parameters::build`] on a given path (θ is then unused).
    pub fn build_on(
        &self,
        aero: &tables::AeroTable,
        mass: &tables::MassTable,
        path: Path,
    ) -> Result<FlightModel, InvalidParameter> {
        self.validate()?;
        let (aero, mass) = self.factors.apply(aero, mass)?;
        let vehicle = Vehicle::new(self.vehicle, &mass)?;
        FlightModel::new(
            vehicle,
            Aerodynamics::new(&aero),
            self.atmosphere,
            self.launch,
            path,
            self.g,
        )
    }
}

/// The bundled example tables, parsed.
pub fn example_tables() -> (tables::AeroTable, tables::MassTable) {
    (
        tables::parse_aero(EXAMPLE_AERO_CSV, "data/aero.csv")
            .expect("the bundled aerodynamic table is valid"),
        tables::parse_mass(EXAMPLE_MASS_CSV, "data/mass.csv")
            .expect("the bundled mass table is valid"),
    )
}
