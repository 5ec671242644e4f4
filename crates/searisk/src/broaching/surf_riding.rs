//! Surf-riding thresholds: the IMO second-generation intact stability criteria for
//! surf-riding/broaching (MSC.1/Circ.1627; docs/decisions.md#d-br-1, #d-br-4), Level 1 and the
//! critical Froude number of Level 2 by Melnikov's method (Sakai & Umeda), with the wave surge
//! force from the hull's sections.
//!
//! Surge in a frame moving with the wave at celerity c (ξ_G from a trough, forward +):
//! (m + m_x) ξ̈ = T_e(c + ξ̇; n) − R(c + ξ̇) − f sin kξ, with T_e(u; n) = τ₀n² + τ₁un + τ₂u² and
//! R(u) = Σ r_m u^m (m = 1…5).

use crate::error::{require_in, require_positive, Error, Result};
use crate::hull::hydrostatics::StationData;
use crate::hull::Hull;

/// Level 1: a ship is not vulnerable when L > 200 m or Fn ≤ 0.3 (service speed in calm water).
/// ">" is the project's reference text of MSC.1/Circ.1627 (docs/dynamic-stability.md); the
/// Circular itself is [to verify]; ">" is also the cautious reading (200 m is vulnerable).
pub fn level1_vulnerable(length: f64, froude: f64) -> bool {
    !(length > 200.0 || froude <= 0.3)
}

/// Wave surge force amplitude f [N] for wave length λ and height H [m] (docs/decisions.md#d-br-2):
/// f = ρgk(H/2)√(F_C² + F_S²), F_C = ∫S(x)e^{−kd(x)/2} sin kx dx, F_S = ∫S(x)e^{−kd(x)/2} cos kx dx,
/// with S the submerged sectional area and d the sectional draught in calm water, x from
/// amidships (trapezoid rule over the hull's stations).
pub fn surge_force_amplitude(
    hull: &Hull,
    rho: f64,
    g: f64,
    wave_length: f64,
    wave_height: f64,
) -> Result<f64> {
    surge_force_on_stations(&hull.station_data(), rho, g, wave_length, wave_height)
}

/// As [`surge_force_amplitude`], on station data computed once ([`Hull::station_data`]), for
/// callers that evaluate many waves.
pub fn surge_force_on_stations(
    stations: &[StationData],
    rho: f64,
    g: f64,
    wave_length: f64,
    wave_height: f64,
) -> Result<f64> {
    SurgeForceSums::new(stations, wave_length)?.amplitude(rho, g, wave_height)
}

/// The station sums of [`surge_force_on_stations`] for one wave length, √(F_C² + F_S²), so that
/// many wave heights of that length cost one pass over the stations (the same operations, so
/// the same amplitudes to the bit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurgeForceSums {
    lambda: f64,
    k: f64,
    root: f64,
}

impl SurgeForceSums {
    /// The sums for wave length λ [m].
    pub fn new(stations: &[StationData], wave_length: f64) -> Result<Self> {
        let lambda = require_positive("wave length", wave_length, "m")?;
        let k = 2.0 * std::f64::consts::PI / lambda;
        let (mut fc, mut fs) = (0.0, 0.0);
        for st in stations {
            let a = st.area * (-0.5 * k * st.draught).exp() * st.weight;
            fc += a * (k * st.x).sin();
            fs += a * (k * st.x).cos();
        }
        Ok(SurgeForceSums {
            lambda,
            k,
            root: (fc * fc + fs * fs).sqrt(),
        })
    }

    /// The amplitude f [N] for wave height H [m] in water of density ρ with gravity g.
    pub fn amplitude(&self, rho: f64, g: f64, wave_height: f64) -> Result<f64> {
        // The Level 2 grid reaches H/λ = 0.15, past the breaking limit 1/7: allowed up to 0.2λ.
        let h = require_in(
            "wave height",
            wave_height,
            0.0,
            0.2 * self.lambda,
            false,
            "m (0 to 0.2 λ)",
        )?;
        Ok(rho * g * self.k * 0.5 * h * self.root)
    }
}

/// Effective thrust T_e(u; n) = τ₀n² + τ₁un + τ₂u² [N] (n in 1/s, u in m/s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Thrust {
    /// τ₀ [N·s²].
    pub tau0: f64,
    /// τ₁ [N·s²/m].
    pub tau1: f64,
    /// τ₂ [N·s²/m²].
    pub tau2: f64,
}

impl Thrust {
    /// T_e(u; n).
    pub fn at(&self, u: f64, n: f64) -> f64 {
        self.tau0 * n * n + self.tau1 * u * n + self.tau2 * u * u
    }
}

/// The surge model: mass with added mass, thrust and calm-water resistance.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SurgeModel {
    /// m + m_x [kg].
    pub mass: f64,
    /// Effective thrust.
    pub thrust: Thrust,
    /// r₁…r₅ of R(u) = Σ r_m u^m [N (s/m)^m].
    pub resistance: [f64; 5],
}

impl SurgeModel {
    /// R(u) [N].
    pub fn resistance(&self, u: f64) -> f64 {
        self.resistance
            .iter()
            .enumerate()
            .map(|(m, r)| r * u.powi(m as i32 + 1))
            .sum()
    }

    /// Propeller rate n [1/s] that gives speed u [m/s] in calm water (T_e = R), the positive
    /// root of τ₀n² + τ₁un + τ₂u² − R(u) = 0.
    pub fn rate_for_speed(&self, u: f64) -> Result<f64> {
        let t = &self.thrust;
        let c0 = t.tau2 * u * u - self.resistance(u);
        let disc = (t.tau1 * u).powi(2) - 4.0 * t.tau0 * c0;
        if t.tau0 <= 0.0 || disc < 0.0 {
            return Err(Error::Inconsistent(format!(
                "no propeller rate gives {u} m/s in calm water"
            )));
        }
        Ok((-t.tau1 * u + disc.sqrt()) / (2.0 * t.tau0))
    }

    /// Calm-water speed [m/s] at rate n: the root of T_e(u; n) = R(u) on u > 0.
    pub fn speed_for_rate(&self, n: f64) -> Result<f64> {
        let g = |u: f64| self.thrust.at(u, n) - self.resistance(u);
        if g(0.0) <= 0.0 {
            return Err(Error::Inconsistent(format!("no thrust at rate {n}")));
        }
        let mut hi = 1.0;
        while g(hi) > 0.0 {
            hi *= 2.0;
            if hi > 1e4 {
                return Err(Error::Inconsistent(
                    "thrust exceeds resistance at every speed".into(),
                ));
            }
        }
        // R − T_e increases through zero on [0, hi]: Illinois regula falsi to round-off (a
        // dozen evaluations where bisection took two hundred).
        let f = |u: f64| -g(u);
        let scale = g(0.0).abs();
        Ok(crate::numerics::illinois(
            f,
            (0.0, f(0.0)),
            (hi, f(hi)),
            200,
            |_, fx, lo, hi| fx.abs() <= 1e-13 * scale || hi - lo <= 1e-14 * hi,
        ))
    }
}

/// A critical condition for surf-riding.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Critical {
    /// Propeller rate n_cr [1/s].
    pub rate: f64,
    /// Calm-water speed at n_cr [m/s].
    pub speed: f64,
    /// Critical Froude number u_cr/√(gL).
    pub froude: f64,
}

/// Averages of cos^q(y/2) over y ∈ [−π, π], q = 0…5 (docs/decisions.md#d-br-4).
const GAMMA: [f64; 6] = [
    1.0,
    2.0 / std::f64::consts::PI,
    0.5,
    4.0 / (3.0 * std::f64::consts::PI),
    3.0 / 8.0,
    16.0 / (15.0 * std::f64::consts::PI),
];

fn binomial(p: usize, q: usize) -> f64 {
    (0..q).fold(1.0, |a, i| a * (p - i) as f64 / (i + 1) as f64)
}

/// E[u^p] along the orbit u(y) = c + sign·A cos(y/2).
fn orbit_mean(c: f64, a: f64, sign: f64, p: usize) -> f64 {
    (0..=p)
        .map(|q| binomial(p, q) * c.powi((p - q) as i32) * (sign * a).powi(q as i32) * GAMMA[q])
        .sum()
}

fn threshold_on_branch(
    model: &SurgeModel,
    f: f64,
    k: f64,
    c: f64,
    length: f64,
    g: f64,
    sign: f64,
) -> Result<Critical> {
    let a = 2.0 * (f / (k * model.mass)).sqrt();
    let r_bar: f64 = model
        .resistance
        .iter()
        .enumerate()
        .map(|(m, r)| r * orbit_mean(c, a, sign, m + 1))
        .sum();
    let t = &model.thrust;
    let (eu, eu2) = (orbit_mean(c, a, sign, 1), orbit_mean(c, a, sign, 2));
    let disc = (t.tau1 * eu).powi(2) - 4.0 * t.tau0 * (t.tau2 * eu2 - r_bar);
    if t.tau0 <= 0.0 || disc < 0.0 {
        return Err(Error::Inconsistent(
            "the Melnikov condition has no real propeller rate (check τ₀ > 0 and the resistance)"
                .into(),
        ));
    }
    let rate = (-t.tau1 * eu + disc.sqrt()) / (2.0 * t.tau0);
    let speed = model.speed_for_rate(rate)?;
    Ok(Critical {
        rate,
        speed,
        froude: speed / (g * length).sqrt(),
    })
}

/// The upper threshold of surf-riding, wave blocking: a ship faster than the wave is captured
/// by it only below this Froude number (Maki, Umeda, Renilson & Ueta 2014, J. Mar. Sci.
/// Technol. 19:415–424), by Melnikov's method on the overtaking branch u(y) = c + A cos(y/2)
/// (the heteroclinic orbit of a ship that overtakes the wave). Above the wave celerity's Froude
/// number, equal to it for f = 0. With [`melnikov_threshold`] it bounds the band
/// Fn_cr < Fn < Fn_wb where a wave captures the ship ([`crate::broaching::sgisc::Band`];
/// docs/decisions.md#d-br-4).
pub fn wave_blocking_threshold(
    model: &SurgeModel,
    f: f64,
    wave_length: f64,
    length: f64,
    g: f64,
) -> Result<Critical> {
    checked_branch(model, f, wave_length, length, g, 1.0)
}

/// [`threshold_on_branch`] after checking the wave and ship lengths and the surge force.
fn checked_branch(
    model: &SurgeModel,
    f: f64,
    wave_length: f64,
    length: f64,
    g: f64,
    sign: f64,
) -> Result<Critical> {
    require_positive("wave length", wave_length, "m")?;
    require_positive("ship length", length, "m")?;
    if !(f >= 0.0 && f.is_finite()) {
        return Err(Error::out_of_range("surge force amplitude", f, "≥ 0 N"));
    }
    let k = 2.0 * std::f64::consts::PI / wave_length;
    let c = (g / k).sqrt();
    threshold_on_branch(model, f, k, c, length, g, sign)
}

/// Critical Froude number for surf-riding in a regular wave of length λ [m] whose surge force
/// amplitude is f [N], for a ship of length L [m], by Melnikov's method on the overtaken
/// branch u(y) = c − A cos(y/2), A = 2√(f/(k(m + m_x))) (Sakai & Umeda): the lower threshold.
/// The other branch gives the upper one, [`wave_blocking_threshold`].
pub fn melnikov_threshold(
    model: &SurgeModel,
    f: f64,
    wave_length: f64,
    length: f64,
    g: f64,
) -> Result<Critical> {
    checked_branch(model, f, wave_length, length, g, -1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::Section;

    pub(crate) fn model() -> SurgeModel {
        // A 50 m, 500 t craft: R = 2000u + 800u², thrust 1000n² − 500un − 50u².
        SurgeModel {
            mass: 550e3,
            thrust: Thrust {
                tau0: 1000.0,
                tau1: -500.0,
                tau2: -50.0,
            },
            resistance: [2000.0, 800.0, 0.0, 0.0, 0.0],
        }
    }

    fn boxhull(l: f64, b: f64, d: f64) -> Hull {
        let s = (0..=80)
            .map(|i| {
                Section::from_half(
                    -l / 2.0 + l * i as f64 / 80.0,
                    &[(b / 2.0, 0.0), (b / 2.0, 2.0 * d)],
                )
            })
            .collect();
        Hull::new(s, d).unwrap()
    }

    #[test]
    fn level1_boundaries() {
        assert!(!level1_vulnerable(100.0, 0.3));
        assert!(level1_vulnerable(100.0, 0.31));
        assert!(!level1_vulnerable(200.1, 0.5));
        assert!(level1_vulnerable(200.0, 0.5));
        // Circ. 1228: 1.8√L kn in following seas is Fn 0.2956.
        assert!((1.8 * crate::units::KNOT / 9.81f64.sqrt() - 0.2956).abs() < 1e-4);
    }

    /// Issue 18, finding 7: Level 1's length limit as the project's reference text gives it,
    /// "L > 200 m" (not yet checked against the Circular itself): 200 m exactly is vulnerable,
    /// the cautious reading, and the boundary moves with the length, not with rounding.
    #[test]
    fn level1_length_limit_is_strictly_above_200_m() {
        assert!(level1_vulnerable(200.0, 0.4));
        assert!(!level1_vulnerable(200.0 + 1e-9, 0.4));
        assert!(level1_vulnerable(199.0, 0.4) && !level1_vulnerable(199.0, 0.3));
    }

    #[test]
    fn box_surge_force_has_its_closed_form_and_zeros() {
        let (l, b, d, rho, g) = (50.0, 8.0, 3.0, 1025.0, 9.81);
        let h = boxhull(l, b, d);
        for r in [0.6, 1.25, 1.5, 2.0, 3.0] {
            let lam = r * l;
            let k = 2.0 * std::f64::consts::PI / lam;
            let a = 0.5 * 0.05 * lam;
            let exact =
                2.0 * rho * g * a * b * d * (-k * d / 2.0).exp() * (k * l / 2.0).sin().abs();
            let f = surge_force_amplitude(&h, rho, g, lam, 2.0 * a).unwrap();
            assert!((f / exact - 1.0).abs() < 2e-3, "λ/L {r}: {f} vs {exact}");
        }
        let f1 = surge_force_amplitude(&h, rho, g, l, 2.5).unwrap();
        let f15 = surge_force_amplitude(&h, rho, g, 1.5 * l, 2.5).unwrap();
        assert!(f1 < 1e-3 * f15, "zero at λ = L: {f1}");
    }

    #[test]
    fn melnikov_anchors() {
        let (l, g) = (50.0, 9.81);
        let m = model();
        let h = boxhull(l, 8.0, 3.0);
        for r in [1.25f64, 1.5, 2.0, 2.5, 3.0] {
            let lam = r * l;
            let celerity_fn = (r / (2.0 * std::f64::consts::PI)).sqrt();
            // f = 0 (H → 0): Fn_cr is the wave celerity's Froude number √(λ/(2πL)).
            let c0 = melnikov_threshold(&m, 0.0, lam, l, g).unwrap();
            assert!(
                (c0.froude - celerity_fn).abs() < 1e-9,
                "r {r}: {}",
                c0.froude
            );
            // Steeper waves capture at lower speed, always below the celerity.
            let mut prev = c0.froude;
            for s in [0.02, 0.05, 0.1] {
                let f = surge_force_amplitude(&h, 1025.0, g, lam, s * lam).unwrap();
                let c = melnikov_threshold(&m, f, lam, l, g).unwrap();
                assert!(
                    c.froude < prev && c.froude < celerity_fn,
                    "r {r} s {s}: {}",
                    c.froude
                );
                prev = c.froude;
                // The other branch, wave blocking, lies above the celerity (issue 18: it bounds
                // the band of capture from above; its self-consistency with the surge
                // simulation is tested in tests/surf_riding.rs).
                let wb = wave_blocking_threshold(&m, f, lam, l, g).unwrap();
                assert!(wb.froude > celerity_fn);
            }
        }
        // The tabulated H → 0 values of docs/decisions.md#k-br item 3.
        for (r, v) in [
            (1.0, 0.399),
            (1.25, 0.446),
            (1.5, 0.489),
            (2.0, 0.564),
            (2.5, 0.631),
            (3.0, 0.691),
        ] {
            let c = melnikov_threshold(&m, 0.0, r * l, l, g).unwrap();
            assert!((c.froude - v).abs() < 5e-4, "{r}: {}", c.froude);
        }
    }

    /// Issue 24, item 5: with purely quadratic thrust and resistance (τ₁ = 0, R = r₂u²) the
    /// Melnikov condition τ₀n² = (r₂ − τ₂)E[u²] and the calm-water balance
    /// τ₀n² = (r₂ − τ₂)u_cr² give u_cr² = E[u²]: Fn_cr (and Fn_wb, on the other branch) do not
    /// depend on the coefficients' values, only on the wave and m + m_x. By hand for f = 0 at
    /// λ/L 2 the orbit is u = c and both thresholds are the celerity's Froude number.
    #[test]
    fn quadratic_propulsion_does_not_move_the_thresholds() {
        let (l, g) = (88.0, 9.81);
        let quad = |tau0: f64, tau2: f64, r2: f64| SurgeModel {
            mass: 1.1 * 1.2e6,
            thrust: Thrust {
                tau0,
                tau1: 0.0,
                tau2,
            },
            resistance: [0.0, r2, 0.0, 0.0, 0.0],
        };
        let a = quad(7146.0, -300.0, 1570.0);
        let b = quad(2.0e5, -10.0, 9000.0);
        let h = boxhull(l, 12.0, 3.0);
        for r in [1.0, 1.5, 2.0, 3.0] {
            let lam = r * l;
            for s in [0.0, 0.03, 0.08] {
                let f = surge_force_amplitude(&h, 1025.0, g, lam, s * lam).unwrap();
                let (ca, cb) = (
                    melnikov_threshold(&a, f, lam, l, g).unwrap().froude,
                    melnikov_threshold(&b, f, lam, l, g).unwrap().froude,
                );
                let (wa, wb) = (
                    wave_blocking_threshold(&a, f, lam, l, g).unwrap().froude,
                    wave_blocking_threshold(&b, f, lam, l, g).unwrap().froude,
                );
                assert!(
                    (ca - cb).abs() < 1e-9 && (wa - wb).abs() < 1e-9,
                    "r {r} s {s}"
                );
                // u_cr² = E[u²] on the overtaken orbit: E[u²] = c² − 2cA·(2/π) + A²/2.
                let k = 2.0 * std::f64::consts::PI / lam;
                let c = (g / k).sqrt();
                let amp = 2.0 * (f / (k * a.mass)).sqrt();
                let eu2 = c * c - 4.0 * c * amp / std::f64::consts::PI + amp * amp / 2.0;
                assert!(
                    (ca - eu2.sqrt() / (g * l).sqrt()).abs() < 1e-9,
                    "r {r} s {s}"
                );
            }
        }
        // A linear resistance term breaks the independence.
        let mut lin = quad(7146.0, -300.0, 1570.0);
        lin.resistance[0] = 2.0e4;
        let lam = 2.0 * l;
        let f = surge_force_amplitude(&h, 1025.0, g, lam, 0.05 * lam).unwrap();
        let (c1, c2) = (
            melnikov_threshold(&a, f, lam, l, g).unwrap().froude,
            melnikov_threshold(&lin, f, lam, l, g).unwrap().froude,
        );
        assert!((c1 - c2).abs() > 1e-4, "{c1} vs {c2}");
    }
}
