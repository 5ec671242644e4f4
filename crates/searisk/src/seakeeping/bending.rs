//! Vertical wave bending moment amidships, eqs. (3.1)–(3.3) (Jensen & Mansour 2002), and the
//! labelled hogging/sagging **surrogate** of docs/decisions.md#d-cf-10.
//!
//! (3.1) Φ_M = ρ g B₀ L² κ |1 − kT|/(k_eL)² [1 − cos(k_eL/2) − (k_eL/4) sin(k_eL/2)] F_V F_C
//! [N·m per m of wave amplitude], with **Decisions**: B₀ (not C_B·B₀), |1 − kT|, κ as in (1.10).
//! The closed form gives an amplitude; the complex value returned here carries the quasi-static
//! sign (positive = hogging, in phase with a crest amidships), so its phase is 0° or 180°. The
//! dynamic phase lag is not modelled. Beam seas (k_e = 0) give zero moment, a limitation of the
//! model.

use num_complex::Complex64;

use super::encounter::Kinematics;
use crate::numerics::bending_shape;

/// Eq. (3.2): F_C = (1 − ϑ)² + 0.6ϑ(2 − ϑ), ϑ = 2.5(1 − C_B), C_B replaced by max(0.6, C_B).
pub fn block_coefficient_factor(cb: f64) -> f64 {
    let theta = 2.5 * (1.0 - cb.max(0.6));
    (1.0 - theta).powi(2) + 0.6 * theta * (2.0 - theta)
}

/// Eq. (3.3): F_V = 1 + 3Fn².
pub fn speed_factor(froude: f64) -> f64 {
    1.0 + 3.0 * froude * froude
}

/// Eq. (3.1) for given κ, ρgB₀L², F_V and F_C: the signed midship moment per m of wave amplitude
/// [N·m/m], positive hogging.
pub fn midship_moment(
    kin: &Kinematics,
    kappa: f64,
    draught: f64,
    length: f64,
    rho_g_b_l2: f64,
    fv_fc: f64,
) -> Complex64 {
    let u = 0.5 * kin.k_e() * length;
    let m = rho_g_b_l2 * kappa * (1.0 - kin.k * draught) * bending_shape(u) * fv_fc;
    Complex64::new(m, 0.0)
}

/// Hogging and sagging factors of the **surrogate** split (docs/decisions.md#d-cf-10, NOT the
/// JM2002 non-linear correction): the linear amplitude is the mean of hog and sag, and their
/// ratio is IACS UR S11's M_sag/M_hog = 110(C_B + 0.7)/(190C_B), with C_B clamped to ≥ 0.6 as in
/// (3.2). Returns (f_hog, f_sag).
pub fn hog_sag_surrogate(cb: f64) -> (f64, f64) {
    let cb = cb.max(0.6);
    let hog = 190.0 * cb;
    let sag = 110.0 * (cb + 0.7);
    (2.0 * hog / (hog + sag), 2.0 * sag / (hog + sag))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::GRAVITY;
    use std::f64::consts::PI;

    #[test]
    fn block_coefficient_factor_matches_the_reference_values() {
        // docs/decisions.md#d-cf-9: F_C(1) = 1, F_C(0.8) = 0.700, F_C(0.7) = 0.625,
        // F_C(≤ 0.6) = 0.600.
        for (cb, fc) in [
            (1.0, 1.0),
            (0.8, 0.7),
            (0.7, 0.625),
            (0.6, 0.6),
            (0.372, 0.6),
        ] {
            assert!((block_coefficient_factor(cb) - fc).abs() < 1e-12, "{cb}");
        }
        assert_eq!(speed_factor(0.0), 1.0);
        assert!((speed_factor(0.7) - 2.47).abs() < 1e-12);
    }

    #[test]
    fn box_moment_for_lambda_equal_l_is_one_over_two_pi_squared() {
        // docs/decisions.md#k-cf item 3: λ = L, head seas, Fn = 0, C_B = 1, kT → 0 →
        // Φ_M/(ρgB₀L²) = 1/(2π²).
        let l = 100.0;
        let k = 2.0 * PI / l;
        let kin = Kinematics::new((k * GRAVITY).sqrt(), 0.0, PI, GRAVITY);
        let m = midship_moment(
            &kin,
            1.0,
            0.0,
            l,
            1.0,
            speed_factor(0.0) * block_coefficient_factor(1.0),
        );
        assert!((m.re - 1.0 / (2.0 * PI * PI)).abs() < 1e-12, "{}", m.re);
        assert!((1.0 / (2.0 * PI * PI) - 0.0506606).abs() < 1e-7);
    }

    #[test]
    fn long_wave_series_and_beam_seas() {
        // docs/decisions.md#k-cf item 3: Φ_M/(ρgB₀L²) ≈ κ(1 − kT)(k_eL)²/384 for long waves;
        // zero in beam seas.
        let l = 88.0;
        let kin = Kinematics::new(0.02, 0.0, PI, GRAVITY);
        let m = midship_moment(&kin, 1.0, 2.6, l, 1.0, 1.0);
        let series = (1.0 - kin.k * 2.6) * (kin.k * l).powi(2) / 384.0;
        assert!((m.re / series - 1.0).abs() < 1e-4);
        let beam = Kinematics::new(0.8, 10.0, PI / 2.0, GRAVITY);
        assert_eq!(midship_moment(&beam, 1.0, 2.6, l, 1.0, 1.0).norm(), 0.0);
    }

    #[test]
    fn surrogate_factors_match_the_table_and_average_to_one() {
        // docs/decisions.md#d-cf-10 table.
        for (cb, h, s) in [
            (0.6, 0.887, 1.113),
            (0.7, 0.927, 1.073),
            (0.8, 0.959, 1.041),
        ] {
            let (fh, fs) = hog_sag_surrogate(cb);
            assert!(
                (fh - h).abs() < 5e-4 && (fs - s).abs() < 5e-4,
                "{cb}: {fh} {fs}"
            );
            assert!((0.5 * (fh + fs) - 1.0).abs() < 1e-14);
        }
        assert_eq!(hog_sag_surrogate(0.372), hog_sag_surrogate(0.6));
    }
}
