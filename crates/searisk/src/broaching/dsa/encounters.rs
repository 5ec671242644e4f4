//! Encounter integrals of one loss-of-control condition: how many local waves of a kind the ship
//! meets an hour, from the Longuet-Higgins (1983) joint density of wave height and period
//! (docs/decisions.md#d-br-6), without sampling error (issue 24, item 2a).
//!
//! A local wave of length λ = rL and steepness s = H/λ has the weight w(s, r) of
//! [`crate::broaching::sgisc::weight_shaped`] (the wave shape ν, T₀₁/T_z of the condition's
//! JONSWAP spectrum). Waves of celerity c = √(gλ/2π) pass the fixed point at 1/T₀₁ each, and are
//! met by a ship making U cos β along them at |1 − U cos β/c| times that rate (Åberg, Rychlik &
//! Leadbetter 2005; as `risk::loss_of_control::events_per_hour`). So
//!
//! ν = (3600/T₀₁) Σ_r Σ_s w(s, r) |1 − U cos β/c(r)| [s ≥ s_min(r)]   [1/h]
//!
//! - **steep waves**, s_min = a fixed steepness: the waves that can drive any loss of control;
//! - **hazardous captures**, s_min(r) the steepness whose surge force reaches the capture floor
//!   of the local wave length ([`crate::broaching::dsa::hazard::CaptureFloor`]; the force is
//!   linear in H, f = (s/0.1)·f(λ, 0.1λ)): every such wave met holds the ship in Melnikov's band. This is
//!   the deterministic hazardous surf-riding rate.
//!
//! Limits: the waves are independent and long-crested (the Longuet-Higgins model has no groups
//! and no spreading), and a capture is counted per wave met, however long it holds the ship.
//! The simulation counts a capture only where the force's phase holds for 5 T_p and the ship
//! runs within 15 % of the local celerity; the validation (docs/dynamic-stability.md, "Rare
//! events", `studies/dsa_capture_rate_validation.py`) compares the two. They agree within a
//! factor 2 in long-crested seas on the SuperSeaCat 3, but not in short-crested seas nor on the
//! naval vessel (up to 8×, and once 5.5 captures an hour where the simulation counts none), so
//! the integral is reported beside the count, not used as the rate.

use super::CaptureFloor;
use crate::broaching::four_dof::Vessel;
use crate::broaching::sgisc::{weight_shaped, WaveShape};
use crate::error::Result;

/// The local-wave grid of the integrals: λ/L 0.5–5 (the capture floor's range) in 90 cells,
/// H/λ up to the breaking steepness 1/7 in 300 cells.
const R_RANGE: (f64, f64, usize) = (0.5, 5.0, 90);
const S_TOP: f64 = 1.0 / 7.0;
const S_CELLS: usize = 300;

/// ν of the module comment for the sea state (H_s [m], T_z [s]) of wave shape `shape`, ship
/// length L [m] and speed along the waves U cos β [m/s], with the least steepness `s_min(λ)`
/// per local wave length (∞: no wave of that length counts).
pub fn encounters_per_hour(
    hs: f64,
    tz: f64,
    shape: WaveShape,
    length: f64,
    g: f64,
    speed_along: f64,
    s_min: impl Fn(f64) -> f64,
) -> f64 {
    let (r0, r1, nr) = R_RANGE;
    let dr = (r1 - r0) / nr as f64;
    let ds = S_TOP / S_CELLS as f64;
    let mut sum = 0.0;
    for i in 0..nr {
        let r = r0 + (i as f64 + 0.5) * dr;
        let lambda = r * length;
        let lo = s_min(lambda);
        if lo.is_nan() || lo >= S_TOP {
            continue;
        }
        let celerity = (g * lambda / (2.0 * std::f64::consts::PI)).sqrt();
        let encounter = (1.0 - speed_along / celerity).abs();
        for j in 0..S_CELLS {
            let s = (j as f64 + 0.5) * ds;
            if s >= lo {
                sum += weight_shaped(s, r, hs, tz, length, g, (ds, dr), shape) * encounter;
            }
        }
    }
    sum * 3600.0 / (shape.t01_over_tz * tz)
}

/// Waves steeper than `steepness` met an hour at speed U [m/s] and heading β [rad] (0
/// following seas), λ/L 0.5–5.
#[allow(clippy::too_many_arguments)]
pub fn steep_waves_per_hour(
    hs: f64,
    tz: f64,
    shape: WaveShape,
    length: f64,
    g: f64,
    speed: f64,
    heading: f64,
    steepness: f64,
) -> f64 {
    encounters_per_hour(hs, tz, shape, length, g, speed * heading.cos(), |_| {
        steepness
    })
}

/// Hazardous captures met an hour: local waves whose surge force reaches the capture floor
/// `floor` of the ship's speed along the waves (module comment).
pub fn captures_per_hour(
    vessel: &Vessel,
    floor: &CaptureFloor,
    hs: f64,
    tz: f64,
    shape: WaveShape,
    speed: f64,
    heading: f64,
) -> Result<f64> {
    let (r0, r1, nr) = R_RANGE;
    let dr = (r1 - r0) / nr as f64;
    // The steepness of the floor per local wave length, from the force of a wave of H/λ 0.1.
    let mut s_min = Vec::with_capacity(nr);
    for i in 0..nr {
        let lambda = (r0 + (i as f64 + 0.5) * dr) * vessel.length;
        let f = floor.at(lambda);
        s_min.push(if f.is_finite() {
            0.1 * f / vessel.surge_force(lambda, 0.1 * lambda)?
        } else {
            f64::INFINITY
        });
    }
    let l = vessel.length;
    Ok(encounters_per_hour(
        hs,
        tz,
        shape,
        l,
        vessel.gravity(),
        speed * heading.cos(),
        |lambda| {
            let i = ((lambda / l - r0) / dr).floor() as usize;
            s_min.get(i).copied().unwrap_or(f64::INFINITY)
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At rest every wave passes at the fixed-point rate 1/T₀₁: with no steepness floor the
    /// integral is 3600/T₀₁ times the share of the density the grid holds (most of it for a
    /// sea whose waves are 0.5–5 L long), and by hand a sea of 1 cm has no wave of H/λ 0.03.
    #[test]
    fn at_rest_the_waves_pass_at_the_fixed_point_rate() {
        let shape = WaveShape::jonswap(3.3).unwrap();
        let (l, g, tz) = (88.0, 9.81, 8.0);
        let all = steep_waves_per_hour(3.0, tz, shape, l, g, 0.0, 0.0, 0.0);
        let fixed = 3600.0 / (shape.t01_over_tz * tz);
        // λ_p ≈ g T_p²/2π ≈ 160 m at T_z 8 s: the grid (44–440 m) holds most waves.
        assert!(all < fixed && all > 0.8 * fixed, "{all} vs {fixed}");
        assert_eq!(
            steep_waves_per_hour(0.01, tz, shape, l, g, 0.0, 0.0, 0.03),
            0.0
        );
        // Steeper floors, fewer waves; a higher sea, more steep waves.
        let s2 = steep_waves_per_hour(3.0, tz, shape, l, g, 0.0, 0.0, 0.02);
        let s4 = steep_waves_per_hour(3.0, tz, shape, l, g, 0.0, 0.0, 0.04);
        let h4 = steep_waves_per_hour(4.0, tz, shape, l, g, 0.0, 0.0, 0.04);
        assert!(all > s2 && s2 > s4 && s4 > 0.0 && h4 > s4, "{s2} {s4} {h4}");
        // In following seas the ship runs with the waves and meets fewer of them; at 90° it
        // meets them as at rest.
        let follow = steep_waves_per_hour(3.0, tz, shape, l, g, 12.0, 0.0, 0.02);
        let beam = steep_waves_per_hour(
            3.0,
            tz,
            shape,
            l,
            g,
            12.0,
            std::f64::consts::FRAC_PI_2,
            0.02,
        );
        assert!(
            follow < s2 && (beam - s2).abs() < 1e-9 * s2,
            "{follow} {beam} {s2}"
        );
    }

    /// A ship whose speed along the waves no wave can hold meets no hazardous capture; a wave
    /// length where the floor is the gentlest steepness counts every wave steeper than it.
    #[test]
    fn captures_need_a_floor_the_sea_can_reach() {
        let v = crate::broaching::four_dof::ssc3_vessel();
        let shape = WaveShape::jonswap(3.3).unwrap();
        let none = CaptureFloor::none(v.length);
        assert_eq!(
            captures_per_hour(&v, &none, 3.0, 7.0, shape, 15.0, 0.0).unwrap(),
            0.0
        );
        // Gentlest steepness 0 with an infinite floor everywhere but where the band holds.
        let (l, g) = (v.length, v.gravity());
        let u = 0.45 * (g * l).sqrt();
        let floor = CaptureFloor::new(&v, 0.45, 0.03).unwrap();
        let c = captures_per_hour(&v, &floor, 3.5, 7.0, shape, u, 0.0).unwrap();
        let steep = steep_waves_per_hour(3.5, 7.0, shape, l, g, u, 0.0, 0.03);
        assert!(c > 0.0 && c <= steep, "{c} vs {steep}");
        let low = captures_per_hour(&v, &floor, 1.0, 7.0, shape, u, 0.0).unwrap();
        assert!(low < 1e-3 * c, "{low} vs {c}");
    }
}
