//! Vertical motion, acceleration, relative motion and relative velocity at a point,
//! eqs. (1.14) and (2.1)–(2.4) in the complex-amplitude form of docs/decisions.md#d-cf-7.
//!
//! - Vertical motion U = W − xΘ (x forward, θ bow down); |U| = √(Φ_w² + x²Φ_θ²) (1.14) because W
//!   and Θ are in quadrature.
//! - **Decision**: vertical acceleration −ϖ²U, amplitude Φ_v = ϖ²Φ_u (the printed "ω²" is a typo).
//! - **Decision**: relative motion R = U − ζ(x) with ζ(x) = e^{−iσkx cos β} the incident wave at x
//!   relative to the crest at amidships (σ = sgn ϖ, see [`Kinematics`]); r > 0 means the hull point
//!   is above the local wave surface. Relative velocity i|ϖ|R.
//!   Limits: R → 0 as ω → 0 (the ship follows long waves), |R| → 1 as ω → ∞ (short waves leave it
//!   still).

use num_complex::Complex64;

use super::encounter::Kinematics;
use super::vertical::VerticalTransfer;

/// Responses at a point x [m] from amidships, per metre of wave amplitude.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PointTransfer {
    /// Vertical motion u = w − xθ [m/m], positive up.
    pub motion: Complex64,
    /// Vertical acceleration [m/s² per m], positive up.
    pub acceleration: Complex64,
    /// Relative motion r = u − ζ(x) [m/m]: positive when the hull rises above the water.
    pub relative_motion: Complex64,
    /// Relative velocity ṙ [m/s per m].
    pub relative_velocity: Complex64,
}

/// The incident wave elevation at x on the centreline, ζ(x)/a = e^{−iσkx cos β}.
pub fn wave_at(kin: &Kinematics, x: f64) -> Complex64 {
    Complex64::from_polar(1.0, -kin.sigma * kin.k * x * kin.cos_beta)
}

/// Eqs. (1.14), (2.1)–(2.4): the point responses at x [m].
pub fn at_point(kin: &Kinematics, v: &VerticalTransfer, x: f64) -> PointTransfer {
    let motion = v.heave - v.pitch * x;
    let we = kin.abs_omega_e();
    let relative_motion = motion - wave_at(kin, x);
    PointTransfer {
        motion,
        acceleration: -motion * (we * we),
        relative_motion,
        relative_velocity: Complex64::new(0.0, we) * relative_motion,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seakeeping::vertical::BoxHull;
    use crate::ship::SmithFactor;
    use crate::units::GRAVITY;
    use std::f64::consts::PI;

    fn hull(smith: SmithFactor) -> BoxHull {
        BoxHull {
            length: 88.0,
            breadth: 0.372 * 14.2,
            draught: 2.6,
            smith,
        }
    }

    #[test]
    fn vertical_motion_is_the_root_sum_square_of_eq_1_14() {
        // docs/decisions.md#k-cf item 8.
        let h = hull(SmithFactor::Effective);
        for (v, b) in [(0.0, 180.0), (20.0, 150.0), (20.0, 30.0), (20.0, 0.0)] {
            for i in 0..80 {
                let kin = Kinematics::new(0.05 + 0.05 * i as f64, v, f64::to_radians(b), GRAVITY);
                let tr = h.transfer(&kin);
                for x in [-44.0, -10.5, 0.0, 44.0] {
                    let p = at_point(&kin, &tr, x);
                    let rss = (tr.heave.norm_sqr() + x * x * tr.pitch.norm_sqr()).sqrt();
                    assert!((p.motion.norm() - rss).abs() < 1e-12 * (1.0 + rss));
                    let we2 = kin.omega_e * kin.omega_e;
                    assert!((p.acceleration.norm() - we2 * rss).abs() < 1e-11 * (1.0 + we2 * rss));
                }
            }
        }
    }

    #[test]
    fn relative_motion_vanishes_in_long_waves() {
        // docs/decisions.md#k-cf item 7: head and following seas give Φ_r/k → 0.
        let h = hull(SmithFactor::Effective);
        // With forward speed the remainder is of order k^{3/2} (docs/decisions.md#k-cf item 7):
        // Φ_r/k ∝ ω, so it halves when ω halves, and it is small at ω = 1e-4.
        for b in [180.0, 0.0] {
            let ratio = |w: f64| {
                let kin = Kinematics::new(w, 15.0, f64::to_radians(b), GRAVITY);
                at_point(&kin, &h.transfer(&kin), 44.0)
                    .relative_motion
                    .norm()
                    / kin.k
            };
            assert!(ratio(1e-4) < 0.01, "β {b}: Φr/k = {}", ratio(1e-4));
            assert!((ratio(2e-4) / ratio(1e-4) - 2.0).abs() < 0.01, "β {b}");
            // At zero speed the first-order terms cancel exactly: Φ_r/k → 0 faster.
            let kin = Kinematics::new(1e-3, 0.0, f64::to_radians(b), GRAVITY);
            assert!(
                at_point(&kin, &h.transfer(&kin), 44.0)
                    .relative_motion
                    .norm()
                    / kin.k
                    < 1e-3
            );
        }
        // With κ = exp(−kT), Φ_r/k → 0 at every heading; with the default, ≈ T(1 − |cos β|) remains.
        let full = hull(SmithFactor::Full);
        let kin = Kinematics::new(1e-3, 15.0, f64::to_radians(120.0), GRAVITY);
        let p = at_point(&kin, &full.transfer(&kin), 44.0);
        assert!(
            p.relative_motion.norm() / kin.k < 0.05,
            "{}",
            p.relative_motion.norm() / kin.k
        );
        let p = at_point(&kin, &h.transfer(&kin), 44.0);
        let remainder = p.relative_motion.norm() / kin.k / (2.6 * (1.0 - 0.5));
        assert!((remainder - 1.0).abs() < 0.05, "{remainder}");
    }

    #[test]
    fn relative_motion_tends_to_the_wave_in_short_waves() {
        let h = hull(SmithFactor::Effective);
        for b in [180.0, 150.0, 30.0] {
            let kin = Kinematics::new(6.0, 5.0, f64::to_radians(b), GRAVITY);
            let p = at_point(&kin, &h.transfer(&kin), 44.0);
            assert!(
                (p.relative_motion.norm() - 1.0).abs() < 1e-3,
                "β {b}: {}",
                p.relative_motion.norm()
            );
        }
    }

    #[test]
    fn zero_lag_form_equals_eq_2_2_in_head_seas() {
        // docs/decisions.md#k-cf item 9: replacing H by η,
        // Φ_r⁽⁰⁾ = √((Φ_w − cos φ)² + (xΦ_θ − sin φ)²) with φ = ξ + k_e x, cos ξ = (1 − kT)/f,
        // sin ξ = −√(1 − cos²ξ) (eq. 2.4).
        let h = hull(SmithFactor::Effective);
        for i in 1..60 {
            let w = 0.05 * i as f64;
            let kin = Kinematics::new(w, 0.0, PI, GRAVITY);
            let tr = h.transfer(&kin);
            if tr.heave.norm() < 1e-6 {
                continue; // λ = L/n: the heave/pitch ratio below is undefined
            }
            // E from eqs. (1.5) and (1.9) as printed: E = (1 − kT) + i A²/(kBα³), ξ_c = arg E.
            let big_a = 2.0 * (0.5 * kin.k * h.breadth).sin() * (-kin.k * 2.6).exp();
            let e = Complex64::new(1.0 - kin.k * 2.6, big_a * big_a / (kin.k * h.breadth));
            // Signed amplitudes of (1.11)–(1.12): the signs of F and G follow sin u and
            // sin u − u cos u (u = k_eL/2).
            let u = 0.5 * kin.k_e() * 88.0;
            let phi_w = tr.heave.norm() * u.sin().signum();
            let phi_t = tr.pitch.norm() * (u.sin() - u * u.cos()).signum();
            // Zero-lag form from the code's own conventions: W⁰ = Φ_w E/|E|, Θ⁰ = (Θ/W)·W⁰.
            let w0 = e / e.norm() * phi_w;
            let t0 = tr.pitch / tr.heave * w0;
            let x = 44.0;
            let zeta = wave_at(&kin, x);
            let r0 = (w0 - t0 * x - zeta).norm();
            let xi = -(e.arg());
            let phi = xi + kin.k_e() * x;
            let printed = ((phi_w - phi.cos()).powi(2) + (x * phi_t - phi.sin()).powi(2)).sqrt();
            assert!((r0 - printed).abs() < 1e-10, "ω {w}: {r0} vs {printed}");
            assert!(((1.0 - kin.k * 2.6) / e.norm() - xi.cos()).abs() < 1e-12);
        }
    }

    #[test]
    fn relative_velocity_is_encounter_frequency_times_relative_motion() {
        let h = hull(SmithFactor::Effective);
        let kin = Kinematics::new(1.2, 20.0, PI, GRAVITY);
        let p = at_point(&kin, &h.transfer(&kin), 44.0);
        assert!(
            (p.relative_velocity.norm() - kin.omega_e.abs() * p.relative_motion.norm()).abs()
                < 1e-12
        );
    }
}
