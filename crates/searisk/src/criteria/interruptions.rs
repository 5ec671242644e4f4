//! Motion-induced interruptions (Graham 1990; docs/decisions.md#d-cr-4) [to verify throughout].
//!
//! A standing person (half stance width l, centre of gravity at height h) tips when the
//! specific force along the deck exceeds (l/h)·g. For a zero-mean Gaussian force with moments
//! m₀, m₂ the up-crossing rate of a level a per side is (1/2π)√(m₂/m₀)·exp(−a²/(2m₀)).
//! **Decision:** tips to both sides are counted (2ν), per minute. The lateral force is the
//! `lateral_acceleration` quantity (gφ plus the roll-acceleration lever; Graham's small
//! roll-acceleration term in h is neglected), the longitudinal one `longitudinal_acceleration`.

use crate::statistics::Moments;

/// Typical tipping coefficient l/h for lateral tipping (docs/decisions.md#d-cr-4).
pub const LATERAL_TIPPING_COEFFICIENT: f64 = 0.25;
/// Typical tipping coefficient l/h for longitudinal tipping.
pub const LONGITUDINAL_TIPPING_COEFFICIENT: f64 = 0.17;

/// Tipping rate per minute, both sides, for a specific force with moments `m` and tipping
/// coefficient l/h, with g [m/s²]. Zero when the force has no variance.
pub fn tipping_rate_per_minute(m: &Moments, tipping_coefficient: f64, g: f64) -> f64 {
    if m.m0 <= 0.0 || m.m2 <= 0.0 {
        return 0.0;
    }
    let a = tipping_coefficient * g;
    let nu = (m.m2 / m.m0).sqrt() / (2.0 * std::f64::consts::PI) * (-a * a / (2.0 * m.m0)).exp();
    60.0 * 2.0 * nu
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rate_by_hand_and_limits() {
        // σ = 1 m/s², T_z = 8 s, l/h = 0.25: a = 2.4525 m/s², ν = exp(−3.0074)/8 per side.
        let m = Moments {
            m0: 1.0,
            m2: (2.0 * std::f64::consts::PI / 8.0f64).powi(2),
            m4: 0.0,
        };
        let expect = 60.0 * 2.0 * (-(0.25f64 * 9.81).powi(2) / 2.0).exp() / 8.0;
        assert!((tipping_rate_per_minute(&m, 0.25, 9.81) - expect).abs() < 1e-12);
        // More variance, more tips; a larger stance, fewer; none without motion.
        let big = Moments {
            m0: 4.0,
            m2: 4.0 * m.m2,
            m4: 0.0,
        };
        assert!(
            tipping_rate_per_minute(&big, 0.25, 9.81) > tipping_rate_per_minute(&m, 0.25, 9.81)
        );
        assert!(tipping_rate_per_minute(&m, 0.3, 9.81) < tipping_rate_per_minute(&m, 0.25, 9.81));
        assert_eq!(
            tipping_rate_per_minute(&Moments::default(), 0.25, 9.81),
            0.0
        );
        // The rate never exceeds twice the zero-crossing rate.
        assert!(tipping_rate_per_minute(&big, 1e-6, 9.81) <= 60.0 * 2.0 / 8.0 + 1e-9);
    }
}
