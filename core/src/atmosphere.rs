//! Air density and speed of sound as functions of altitude.
//!
//! Two models share one interface, [`Atmosphere::at`]:
//!
//! * [`Atmosphere::Paper`] (the default): the paper's eqs. (28) and (29),
//!   `ρ = ρ0 exp(−k_ρ(h) h)` with `ρ0 = 1.229 kg/m³`, and the linear sound-speed
//!   law `a = 340.1568 − 0.0041142857 h` up to 10 668 m, `296.2656 m/s` above.
//!   The paper takes "k_ρ per 1000 m band from standard-atmosphere values"; the
//!   scan gives neither the values nor the rule. Our reading, chosen so that the
//!   density is continuous: at the nodes `h_j = j km, j = 1…20`,
//!   `k_j = ln(ρ0 / ρ_US76(h_j)) / h_j` (so ρ equals the 1976 standard exactly at
//!   every node), `k_ρ(h)` linear in h between nodes and `k_1` below 1 km.
//!   Above 20 km the model is refused. Note that at h = 0 this gives 1.229 kg/m³,
//!   not the 1976 standard's 1.225 kg/m³: that is the paper's ρ0.
//! * [`Atmosphere::Isa76`]: the U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562),
//!   exact hydrostatic formulas on geopotential altitude, 7 layers from −5 km up
//!   to 71 km geopotential (about 71.8 km geometric); refused outside.
//!
//! Altitudes are geometric, in metres above sea level; SI units throughout.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Which atmosphere model to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Atmosphere {
    /// The paper's exponential density and linear sound speed, eqs. (28)-(29).
    #[default]
    Paper,
    /// The U.S. Standard Atmosphere 1976.
    Isa76,
}

/// Density and speed of sound at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirState {
    /// Air density ρ, kg/m³.
    pub rho: f64,
    /// Speed of sound a, m/s.
    pub a: f64,
}

/// An altitude outside the model's range.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("altitude {h:.3} m is outside the {model} atmosphere's range [{min} m, {max} m]")]
pub struct AltitudeOutOfRange {
    /// The altitude asked for, m.
    pub h: f64,
    /// The model's name.
    pub model: Atmosphere,
    /// Lowest altitude the model accepts, m.
    pub min: f64,
    /// Highest altitude the model accepts, m.
    pub max: f64,
}

impl fmt::Display for Atmosphere {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Atmosphere {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Atmosphere::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                let names: Vec<String> = Atmosphere::ALL
                    .iter()
                    .map(|m| format!("'{}'", m.name()))
                    .collect();
                format!("unknown atmosphere '{s}': expected {}", names.join(" or "))
            })
    }
}

/// Sea-level density of the paper's model, ρ0 (eq. 28), kg/m³.
pub const PAPER_RHO0: f64 = 1.229;
/// Sea-level sound speed of the paper's model, a0 (eq. 29), m/s.
pub const PAPER_A0: f64 = 340.1568;
/// Sound-speed gradient of the paper's model, k_s (eq. 29), 1/s.
pub const PAPER_KS: f64 = 0.004_114_285_7;
/// Altitude above which the paper's sound speed is constant, m.
pub const PAPER_H_ISOTHERMAL: f64 = 10_668.0;
/// Sound speed of the paper's model above 10 668 m, m/s.
pub const PAPER_A_UPPER: f64 = 296.2656;
/// Highest altitude the paper's density law accepts (the last k_ρ node), m.
pub const PAPER_H_MAX: f64 = 20_000.0;

// --- U.S. Standard Atmosphere 1976 constants (NOAA-S/T 76-1562, section 1.2) ---
/// Standard gravity g0, m/s² (also the gravity of the paper's example).
pub const G0: f64 = 9.806_65;
/// Effective Earth radius for geopotential altitude r0, m.
const R0: f64 = 6_356_766.0;
/// Gas constant of air R*/M0 = 8.31432 / 0.0289644, J/(kg·K).
const R_AIR: f64 = 8.314_32 / 0.028_964_4;
/// Ratio of specific heats γ.
const GAMMA: f64 = 1.4;
/// Base geopotential altitude (m) and temperature gradient (K/m) of each layer.
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.001),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.002),
];
const ISA_H_MIN: f64 = -5_000.0; // geopotential
const ISA_H_MAX: f64 = 71_000.0; // geopotential: the top of the modelled layers

/// Base temperature (K) and pressure (Pa) of each layer, integrated upward
/// once from the sea-level values 288.15 K and 101 325 Pa.
fn layer_bases() -> &'static [(f64, f64); 7] {
    use std::sync::OnceLock;
    static BASES: OnceLock<[(f64, f64); 7]> = OnceLock::new();
    BASES.get_or_init(|| {
        let mut bases = [(288.15, 101_325.0); 7];
        for i in 1..LAYERS.len() {
            let (t, p) = bases[i - 1];
            let (h_b, lapse) = LAYERS[i - 1];
            bases[i] = layer_step(t, p, lapse, LAYERS[i].0 - h_b);
        }
        bases
    })
}

impl Atmosphere {
    /// Every model, in the order of their numbers ([`Atmosphere::number`]).
    pub const ALL: [Atmosphere; 2] = [Atmosphere::Paper, Atmosphere::Isa76];

    /// The model's name as used in files, on the command line and as the FMU
    /// enumeration's item name.
    pub const fn name(self) -> &'static str {
        match self {
            Atmosphere::Paper => "paper",
            Atmosphere::Isa76 => "isa76",
        }
    }

    /// One line on what the model is.
    pub const fn description(self) -> &'static str {
        match self {
            Atmosphere::Paper => {
                "The paper's exponential density and linear sound speed, eqs. (28)-(29)"
            }
            Atmosphere::Isa76 => "The U.S. Standard Atmosphere 1976",
        }
    }

    /// The model's number, 1, 2, … in the order of [`Atmosphere::ALL`] (the
    /// FMU enumeration's item value).
    pub const fn number(self) -> i32 {
        self as i32 + 1
    }

    /// The model of number `n`, if there is one.
    pub fn from_number(n: i32) -> Option<Atmosphere> {
        Atmosphere::ALL.into_iter().find(|m| m.number() == n)
    }

    /// Density and sound speed at geometric altitude `h` (m).
    #[inline]
    pub fn at(self, h: f64) -> Result<AirState, AltitudeOutOfRange> {
        self.at_hinted(h, &mut 0)
    }

    /// [`Atmosphere::at`] with the caller's hint of the band the last
    /// altitude fell in (the paper's model; the 1976 standard ignores it):
    /// the same values.
    #[inline]
    pub fn at_hinted(self, h: f64, hint: &mut usize) -> Result<AirState, AltitudeOutOfRange> {
        match self {
            Atmosphere::Paper => paper(h, hint),
            Atmosphere::Isa76 => isa76(h),
        }
    }

    /// The air at `h` from that of a nearby reference altitude (`reference`:
    /// its altitude and density, computed by this model), when the shortcut
    /// applies, else `None` (then use [`Atmosphere::at_hinted`]): the
    /// Runge-Kutta stages of one step lie within a metre of its start. In the
    /// paper's model, when both altitudes lie in the hinted band, the density
    /// is `ρ_ref exp(ΔE)` with the exponent's difference
    /// `ΔE = E(h) − E(h_ref) = (h − h_ref)(p + q (h + h_ref))` (exact
    /// regrouping of the band's quadratic) and exp by its series to ΔE⁴/24
    /// when |ΔE| ≤ 1e-3 (the next term is below 1e-17, under rounding): the
    /// same density to rounding, without a libm `exp`. The 1976 standard has
    /// no shortcut.
    #[inline]
    pub fn near(self, h: f64, reference: (f64, f64), hint: usize) -> Option<AirState> {
        // (NaN fails the range test, as in the direct form)
        if self != Atmosphere::Paper || h.is_nan() || h > PAPER_H_MAX {
            return None;
        }
        let b = &paper_bands()[hint.min(19)];
        let (h_ref, rho_ref) = reference;
        let inside = |z: f64| z >= b.lo && z < b.hi;
        let de = (h - h_ref) * (b.p + b.q * (h + h_ref));
        let taken = inside(h) && inside(h_ref) && de.abs() <= NEAR_EXPONENT;
        #[cfg(test)]
        crate::cold::shortcuts::count(&crate::cold::shortcuts::NEAR, taken);
        taken.then(|| {
            let series = 1.0 + de * (1.0 + de * 0.5 * (1.0 + de * INV_3 * (1.0 + de * 0.25)));
            AirState {
                rho: rho_ref * series,
                a: paper_sound_speed(h),
            }
        })
    }

    /// The speed of sound at `h` and its first two derivatives with
    /// altitude, `[a, da/dh, d²a/dh²]` (m/s, 1/s, 1/(m·s)), analytically
    /// from the model's law: the paper's linear law (29) has `−k_s` and 0
    /// below 10 668 m, 0 and 0 above; the 1976 standard's `a = √(γ R T)`
    /// with `T` linear in geopotential altitude `H = r0 z/(r0 + z)` in each
    /// layer gives `a' = γR T'/(2a)`, `a'' = γR T''/(2a) − γR T' a'/(2a²)`,
    /// `T' = L dH/dz`, `T'' = L d²H/dz²`. At a layer boundary, the
    /// derivatives of the law [`Atmosphere::at`] takes there. Outside the
    /// range, the range error.
    pub fn sound_speed_rates(self, h: f64) -> Result<[f64; 3], AltitudeOutOfRange> {
        let a = self.at(h)?.a;
        match self {
            Atmosphere::Paper if h <= PAPER_H_ISOTHERMAL => Ok([a, -PAPER_KS, 0.0]),
            Atmosphere::Paper => Ok([a, 0.0, 0.0]),
            Atmosphere::Isa76 => {
                let hp = geopotential(h);
                let layer = LAYERS.iter().rposition(|&(h_b, _)| hp >= h_b).unwrap_or(0);
                let lapse = LAYERS[layer].1;
                let r = R0 + h;
                let (dh, ddh) = (R0 * R0 / (r * r), -2.0 * R0 * R0 / (r * r * r));
                let k = GAMMA * R_AIR;
                let a1 = k * lapse * dh / (2.0 * a);
                let a2 = k * lapse * ddh / (2.0 * a) - k * lapse * dh * a1 / (2.0 * a * a);
                Ok([a, a1, a2])
            }
        }
    }

    /// The range of geometric altitude the model accepts, m.
    pub fn range(self) -> (f64, f64) {
        match self {
            Atmosphere::Paper => (f64::NEG_INFINITY, PAPER_H_MAX),
            Atmosphere::Isa76 => (geometric(ISA_H_MIN), geometric(ISA_H_MAX)),
        }
    }
}

/// Geopotential altitude H (m) of geometric altitude z (m).
fn geopotential(z: f64) -> f64 {
    R0 * z / (R0 + z)
}

/// Geometric altitude z (m) of geopotential altitude H (m).
fn geometric(h: f64) -> f64 {
    R0 * h / (R0 - h)
}

/// Temperature (K) and pressure (Pa) of the 1976 standard at geopotential
/// altitude `hp` (m), which must lie in [ISA_H_MIN, ISA_H_MAX].
fn isa76_tp(hp: f64) -> (f64, f64) {
    let layer = LAYERS.iter().rposition(|&(h_b, _)| hp >= h_b).unwrap_or(0);
    let (h_b, lapse) = LAYERS[layer];
    let (t, p) = layer_bases()[layer];
    layer_step(t, p, lapse, hp - h_b)
}

/// Temperature and pressure `dh` (geopotential m) above a layer base at
/// (`t`, `p`) in a layer of temperature gradient `lapse` (K/m): the hydrostatic
/// equation integrated exactly (US76 eqs. 33a and 33b).
fn layer_step(t: f64, p: f64, lapse: f64, dh: f64) -> (f64, f64) {
    if lapse == 0.0 {
        (t, p * (-G0 * dh / (R_AIR * t)).exp())
    } else {
        let t1 = t + lapse * dh;
        (t1, p * (t / t1).powf(G0 / (R_AIR * lapse)))
    }
}

fn isa76(z: f64) -> Result<AirState, AltitudeOutOfRange> {
    let hp = geopotential(z);
    if !(ISA_H_MIN..=ISA_H_MAX).contains(&hp) {
        let (min, max) = Atmosphere::Isa76.range();
        return Err(AltitudeOutOfRange {
            h: z,
            model: Atmosphere::Isa76,
            min,
            max,
        });
    }
    let (t, p) = isa76_tp(hp);
    Ok(AirState {
        rho: p / (R_AIR * t),
        a: (GAMMA * R_AIR * t).sqrt(),
    })
}

/// The paper's k_ρ at the nodes 1, 2, …, 20 km, 1/m: `ln(ρ0/ρ_US76(h_j))/h_j`.
fn paper_k_nodes() -> &'static [f64; 20] {
    use std::sync::OnceLock;
    static NODES: OnceLock<[f64; 20]> = OnceLock::new();
    NODES.get_or_init(|| {
        let mut k = [0.0; 20];
        for (j, kj) in k.iter_mut().enumerate() {
            let h = 1000.0 * (j + 1) as f64;
            let rho = isa76(h).expect("1-20 km lies inside the 1976 standard").rho;
            *kj = (PAPER_RHO0 / rho).ln() / h;
        }
        k
    })
}

/// The paper's k_ρ(h), 1/m: linear between the 1-km nodes, k_1 below 1 km.
/// (The reference form; [`Atmosphere::at`] evaluates the same law per 1-km
/// band as `exp(h (p + q h))`, equal to rounding.)
pub fn paper_k_rho(h: f64) -> f64 {
    let k = paper_k_nodes();
    if h <= 1000.0 {
        return k[0];
    }
    let s = h / 1000.0; // in (1, 20] km
    let j = s as usize; // floor (s > 1); k[j - 1] is the node at j km
    if j >= 20 {
        return k[19];
    }
    k[j - 1] + (k[j] - k[j - 1]) * (s - j as f64)
}

/// One band of the paper's density law: on `[lo, hi)` the exponent
/// `−k_ρ(h) h` is the quadratic `h (p + q h)`.
#[derive(Debug, Clone, Copy)]
struct PaperBand {
    lo: f64,
    hi: f64,
    p: f64,
    q: f64,
}

/// The paper's law per band: band 0 is `h < 1 km` (k_ρ = k_1: p = −k_1,
/// q = 0), band j = 1…19 is `[j, j+1) km`, where
/// `k_ρ = k_j + (k_{j+1} − k_j)(h/1000 − j)` (k_j the node at j km), so
/// `p = −(k_j − j Δ)`, `q = −Δ/1000` with `Δ = k_{j+1} − k_j`; band 19 also
/// takes h = 20 km. The same function as [`paper_k_rho`] to rounding (the
/// exponent's terms are regrouped), with no division and no band search on the
/// way from h to ρ when the caller keeps the band as a hint.
fn paper_bands() -> &'static [PaperBand; 20] {
    use std::sync::OnceLock;
    static BANDS: OnceLock<[PaperBand; 20]> = OnceLock::new();
    BANDS.get_or_init(|| {
        let k = paper_k_nodes();
        std::array::from_fn(|j| {
            if j == 0 {
                PaperBand {
                    lo: f64::NEG_INFINITY,
                    hi: 1000.0,
                    p: -k[0],
                    q: 0.0,
                }
            } else {
                let delta = k[j] - k[j - 1];
                PaperBand {
                    lo: 1000.0 * j as f64,
                    hi: if j == 19 {
                        f64::INFINITY
                    } else {
                        1000.0 * (j + 1) as f64
                    },
                    p: -(k[j - 1] - j as f64 * delta),
                    q: -delta / 1000.0,
                }
            }
        })
    })
}

/// The band of altitude h (not NaN, at most 20 km).
fn paper_band_of(h: f64, bands: &[PaperBand; 20]) -> usize {
    let mut j = ((h / 1000.0).max(0.0) as usize).min(19);
    // h/1000 may round across a node: step back or on by one.
    if h < bands[j].lo {
        j -= 1;
    } else if h >= bands[j].hi {
        j += 1;
    }
    j
}

#[inline]
fn paper(h: f64, hint: &mut usize) -> Result<AirState, AltitudeOutOfRange> {
    if h.is_nan() || h > PAPER_H_MAX {
        crate::cold::rare();
        return Err(AltitudeOutOfRange {
            h,
            model: Atmosphere::Paper,
            min: f64::NEG_INFINITY,
            max: PAPER_H_MAX,
        });
    }
    let bands = paper_bands();
    let mut j = (*hint).min(19);
    if !(h >= bands[j].lo && h < bands[j].hi) {
        crate::cold::rare();
        j = paper_band_of(h, bands);
        *hint = j;
    }
    let b = &bands[j];
    let rho = PAPER_RHO0 * (h * (b.p + b.q * h)).exp();
    Ok(AirState {
        rho,
        a: paper_sound_speed(h),
    })
}

/// The paper's sound speed (29), m/s.
#[inline]
fn paper_sound_speed(h: f64) -> f64 {
    if h <= PAPER_H_ISOTHERMAL {
        PAPER_A0 - PAPER_KS * h
    } else {
        PAPER_A_UPPER
    }
}

/// Largest exponent difference [`Atmosphere::near`] takes by the series.
const NEAR_EXPONENT: f64 = 1e-3;
const INV_3: f64 = 1.0 / 3.0;

#[cfg(test)]
mod tests {
    use super::*;

    /// U.S. Standard Atmosphere 1976, Table I (geometric altitude), as
    /// reprinted in the Mechanical Engineers' Handbook vol. 4, "Thermophysical
    /// properties of the U.S. Standard Atmosphere": density (4 significant
    /// digits) and sound speed (the table's 4 digits).
    #[test]
    fn isa76_matches_the_published_table() {
        let table = [
            (0.0, 1.2250, 340.3),
            (1000.0, 1.1117, 336.4),
            (2000.0, 1.0066, 332.5),
            (3000.0, 0.9093, 328.6),
            (5000.0, 0.7364, 320.6),
            (8000.0, 0.5258, 308.1),
            (10_000.0, 0.4135, 299.5),
            (11_000.0, 0.3648, 295.2),
            (12_000.0, 0.3119, 295.1),
        ];
        for (h, rho, a) in table {
            let s = Atmosphere::Isa76.at(h).unwrap();
            // 4 significant digits: within 2 units of the 5th.
            assert!(
                ((s.rho - rho) / rho).abs() < 2e-4,
                "rho({h}) = {} vs {rho}",
                s.rho
            );
            assert!(((s.a - a) / a).abs() < 2e-4, "a({h}) = {} vs {a}", s.a);
        }
    }

    /// The layer-boundary values of the 1976 standard at geopotential 11, 20,
    /// 32 and 47 km (density 1.224999, 0.363918, 0.088035, 0.013225, 0.001428
    /// kg/m³; temperatures 216.65, 228.65, 270.65 K).
    #[test]
    fn isa76_layer_boundaries() {
        for (hp, rho, t) in [
            (0.0, 1.224_999, 288.15),
            (11_000.0, 0.363_918, 216.65),
            (20_000.0, 0.088_035, 216.65),
            (32_000.0, 0.013_225, 228.65),
            (47_000.0, 0.001_428, 270.65),
        ] {
            let s = Atmosphere::Isa76.at(geometric(hp)).unwrap();
            // The reference gives 4 to 7 significant digits: agree to 1 unit in the last.
            assert!(((s.rho - rho) / rho).abs() < 4e-4, "rho({hp}) = {}", s.rho);
            let a = (GAMMA * R_AIR * t).sqrt();
            assert!((s.a - a).abs() < 1e-6, "a({hp})");
        }
        assert!(Atmosphere::Isa76.at(80_000.0).is_err());
        assert!(Atmosphere::Isa76.at(-6_000.0).is_err());
        assert!(Atmosphere::Isa76.at(f64::NAN).is_err());
    }

    /// The paper's density equals the 1976 standard at every 1-km node, is
    /// continuous between them, and ρ(0) is the paper's ρ0.
    #[test]
    fn paper_density_matches_isa_at_nodes_and_is_continuous() {
        assert_eq!(Atmosphere::Paper.at(0.0).unwrap().rho, PAPER_RHO0);
        for j in 1..=20 {
            let h = 1000.0 * j as f64;
            let p = Atmosphere::Paper.at(h).unwrap().rho;
            let s = Atmosphere::Isa76.at(h).unwrap().rho;
            assert!(((p - s) / s).abs() < 1e-12, "node {h}: {p} vs {s}");
            // Continuity at the node from both sides.
            let below = Atmosphere::Paper.at(h - 1e-6).unwrap().rho;
            assert!(((below - p) / p).abs() < 1e-9);
            if j < 20 {
                let above = Atmosphere::Paper.at(h + 1e-6).unwrap().rho;
                assert!(((above - p) / p).abs() < 1e-9);
            }
        }
        // Between nodes the paper's law stays within 1 % of the standard.
        for k in 0..200 {
            let h = 100.0 * k as f64;
            let p = Atmosphere::Paper.at(h).unwrap().rho;
            let s = Atmosphere::Isa76.at(h).unwrap().rho;
            assert!(((p - s) / s).abs() < 0.01, "h = {h}: {p} vs {s}");
        }
        assert!(Atmosphere::Paper.at(20_000.1).is_err());
    }

    /// The per-band form of the density equals the reference form
    /// `ρ0 exp(−k_ρ(h) h)` to rounding, whatever the hint, across every band
    /// and at the nodes.
    #[test]
    fn paper_bands_equal_the_k_rho_form() {
        let mut hint = 7;
        let mut heights: Vec<f64> = (-40..=4000).map(|k| 5.0 * k as f64 + 0.37).collect();
        heights.extend((1..=20).flat_map(|j| {
            let h = 1000.0 * j as f64;
            [h.next_down(), h, h.next_up()]
        }));
        heights.retain(|&h| h <= PAPER_H_MAX);
        for (i, &h) in heights.iter().enumerate() {
            let reference = PAPER_RHO0 * (-paper_k_rho(h) * h).exp();
            let plain = Atmosphere::Paper.at(h).unwrap().rho;
            let hinted = Atmosphere::Paper.at_hinted(h, &mut hint).unwrap().rho;
            assert_eq!(plain, hinted, "h = {h}");
            // The exponent (up to ~2.8) regrouped: a few ulp of it.
            assert!(
                ((plain - reference) / reference).abs() < 2e-15,
                "h = {h}: {plain} vs {reference}"
            );
            if i % 97 == 0 {
                hint = i % 20; // a wrong hint must not change the value
            }
        }
    }

    /// Near a reference point the series gives the density of the direct
    /// form to rounding; across a band boundary, far away, or in the 1976
    /// standard it is the direct form itself.
    #[test]
    fn density_near_a_reference_equals_the_direct_form() {
        for model in [Atmosphere::Paper, Atmosphere::Isa76] {
            let mut hint = 0;
            for k in 0..1900 {
                let h_ref = -300.0 + 10.37 * k as f64; // up to 19.4 km
                let rho_ref = model.at_hinted(h_ref, &mut hint).unwrap().rho;
                for dh in [-7.0, -0.3, -1e-6, 0.0, 2e-4, 0.9, 6.5, 40.0] {
                    let h = h_ref + dh;
                    let near = model
                        .near(h, (h_ref, rho_ref), hint)
                        .unwrap_or_else(|| model.at_hinted(h, &mut hint.clone()).unwrap());
                    let direct = model.at(h).unwrap();
                    // ρ_ref and the series each round: a few ulp.
                    let rel = ((near.rho - direct.rho) / direct.rho).abs();
                    assert!(
                        rel < 8.0 * f64::EPSILON,
                        "{model} h = {h} (ref {h_ref}): {rel:e}"
                    );
                    assert_eq!(near.a, direct.a);
                }
            }
        }
        assert!(
            Atmosphere::Paper
                .near(20_000.5, (19_999.5, 0.09), 19)
                .is_none()
        );
        assert!(Atmosphere::Isa76.near(1000.5, (1000.0, 1.1), 0).is_none());
    }

    /// The sound speed's derivatives with altitude are those of central
    /// differences of [`Atmosphere::at`] (a step of 10 m: truncation of order
    /// a''' d²/6, rounding of order ε a/d²), in every layer of both models,
    /// away from the layers' boundaries; the second derivative to 1e-3 of
    /// itself (the geopotential's share of it is 2.5 % in the troposphere).
    #[test]
    fn sound_speed_rates_are_the_laws_derivatives() {
        let cases: [(Atmosphere, &[f64]); 2] = [
            (Atmosphere::Paper, &[0.0, 3000.0, 10_000.0, 15_000.0]),
            (
                Atmosphere::Isa76,
                &[
                    -2000.0, 5000.0, 15_000.0, 25_000.0, 40_000.0, 49_000.0, 60_000.0,
                ],
            ),
        ];
        for (m, hs) in cases {
            for &h in hs {
                let a = |z: f64| m.at(z).unwrap().a;
                let [a0, a1, a2] = m.sound_speed_rates(h).unwrap();
                let d = 10.0;
                assert_eq!(a0, a(h));
                let fd1 = (a(h + d) - a(h - d)) / (2.0 * d);
                let fd2 = (a(h + d) - 2.0 * a(h) + a(h - d)) / (d * d);
                assert!((a1 - fd1).abs() < 1e-9, "{m} at {h}: {a1} vs {fd1}");
                assert!(
                    (a2 - fd2).abs() < 1e-3 * a2.abs() + 1e-13,
                    "{m} at {h}: {a2} vs {fd2}"
                );
            }
        }
        // The 1976 troposphere: a' = γR L / (2a) = -0.0041 1/s; a'' is the
        // square root's, about -a'²/a = -5.2e-8 1/(m s), less the
        // geopotential's share (2.5 %).
        let [a, a1, a2] = Atmosphere::Isa76.sound_speed_rates(5000.0).unwrap();
        assert!((a1 + 0.00407).abs() < 1e-4, "{a1}");
        assert!((a2 + a1 * a1 / a).abs() < 0.05 * a1 * a1 / a, "{a2}");
        assert!(Atmosphere::Paper.sound_speed_rates(25_000.0).is_err());
    }

    #[test]
    fn paper_sound_speed_is_eq_29() {
        assert_eq!(Atmosphere::Paper.at(0.0).unwrap().a, 340.1568);
        let a = Atmosphere::Paper.at(5000.0).unwrap().a;
        assert!((a - (340.1568 - 0.0041142857 * 5000.0)).abs() < 1e-12);
        // Continuous at 10 668 m to the 7 digits of the paper's constants.
        let below = Atmosphere::Paper.at(10_668.0).unwrap().a;
        assert!((below - 296.2656).abs() < 1e-6);
        assert_eq!(Atmosphere::Paper.at(15_000.0).unwrap().a, 296.2656);
    }

    #[test]
    fn names_round_trip() {
        for (i, m) in Atmosphere::ALL.into_iter().enumerate() {
            assert_eq!(m.name().parse::<Atmosphere>().unwrap(), m);
            assert_eq!(m.number(), i as i32 + 1);
            assert_eq!(Atmosphere::from_number(m.number()), Some(m));
        }
        assert!(Atmosphere::Paper.description().contains("(28)-(29)"));
        assert!(Atmosphere::Isa76.description().contains("1976"));
        assert_eq!(Atmosphere::from_number(0), None);
        assert_eq!(Atmosphere::from_number(3), None);
        let e = "isa".parse::<Atmosphere>().unwrap_err();
        assert!(
            e.contains("'isa'") && e.contains("'paper' or 'isa76'"),
            "{e}"
        );
    }
}
