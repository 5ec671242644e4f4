//! Motion sickness incidence (docs/decisions.md#d-cr-2, #d-cr-3), as a fraction 0–1.
//!
//! - O'Hanlon & McCauley (1974) in the seakeeping form of Lloyd (1989), for 2 hours:
//!   MSI = Φ((log₁₀(ā/g) − μ)/0.4), μ = −0.819 + 2.32(log₁₀ ω_e)², ω_e in rad/s.
//! - McCauley et al. (1976), time-dependent: MSI = Φ(z_a)Φ(z_t),
//!   z_a = 2.128 log₁₀ a − 9.277 log₁₀ f − 5.809(log₁₀ f)² − 1.851 (a in g, f in Hz),
//!   z_t = 1.134 z_a + 1.989 log₁₀ t − 2.904 (t in minutes). At 2 h it agrees with the first
//!   form to within a percentage point. [to verify: coefficients, docs/decisions.md#d-cr-2]
//! - ISO 2631-1:1997 Annex D: MSI = K_m·MSDV_z (in per cent), MSDV_z = a_w√t with the
//!   W_f-weighted RMS a_w, K_m = 1/3 for a mixed adult population. [to verify: K_m]
//!
//! **Option stated in output:** the acceleration measure is the mean absolute value
//! ā = √(2/π)σ_a of a Gaussian process, and the frequency of an irregular motion is its mean
//! zero-crossing frequency ω_z = √(m₂/m₀) (Lloyd's moment ratio is [to verify],
//! docs/decisions.md#d-cr-2).
//! The fits were made for 0.083–0.7 Hz; outside that band they are extrapolations.

/// Standard normal cumulative distribution Φ(z) = ½ erfc(−z/√2).
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// Mean absolute value of a zero-mean Gaussian process with standard deviation σ: √(2/π)σ.
pub fn mean_absolute(std: f64) -> f64 {
    (2.0 / std::f64::consts::PI).sqrt() * std
}

/// O'Hanlon & McCauley (1974), Lloyd's form: MSI after 2 hours for mean absolute vertical
/// acceleration ā [m/s²] at ω_e [rad/s], with g [m/s²]. Zero for ā = 0.
pub fn msi_ohanlon_mccauley(mean_abs_acceleration: f64, omega_e: f64, g: f64) -> f64 {
    if mean_abs_acceleration <= 0.0 || omega_e <= 0.0 {
        return 0.0;
    }
    let mu = -0.819 + 2.32 * omega_e.log10().powi(2);
    normal_cdf(((mean_abs_acceleration / g).log10() - mu) / 0.4)
}

/// McCauley et al. (1976): MSI after `minutes` of exposure for mean absolute vertical
/// acceleration ā [m/s²] at frequency f [Hz], with g [m/s²]. Zero for ā = 0 or t = 0.
pub fn msi_mccauley(mean_abs_acceleration: f64, frequency_hz: f64, minutes: f64, g: f64) -> f64 {
    if mean_abs_acceleration <= 0.0 || frequency_hz <= 0.0 || minutes <= 0.0 {
        return 0.0;
    }
    let lf = frequency_hz.log10();
    let za = 2.128 * (mean_abs_acceleration / g).log10() - 9.277 * lf - 5.809 * lf * lf - 1.851;
    let zt = 1.134 * za + 1.989 * minutes.log10() - 2.904;
    normal_cdf(za) * normal_cdf(zt)
}

/// ISO 2631-1 Annex D: MSI = K_m·a_w√t/100 with K_m = 1/3, for the W_f-weighted RMS
/// acceleration a_w [m/s²] and exposure t [s]; capped at 1.
pub fn msi_iso(weighted_rms: f64, seconds: f64) -> f64 {
    let msdv = weighted_rms * seconds.max(0.0).sqrt();
    (msdv / 3.0 / 100.0).min(1.0)
}

/// MSI for a Gaussian vertical acceleration with spectral moments m₀ [m²/s⁴] and m₂ [m²/s⁶]
/// over `hours` of exposure, by McCauley et al. (1976) with ā = √(2/π)σ, σ = √m₀, and
/// f = √(m₂/m₀)/2π.
pub fn msi_from_moments(m0: f64, m2: f64, hours: f64, g: f64) -> f64 {
    if !(m0 > 0.0 && m2 > 0.0) {
        return 0.0;
    }
    let f = (m2 / m0).sqrt() / (2.0 * std::f64::consts::PI);
    msi_mccauley(mean_absolute(m0.sqrt()), f, hours * 60.0, g)
}

#[cfg(test)]
mod tests {
    use super::*;
    const G: f64 = 9.81;

    #[test]
    fn check_values_of_criteria_md() {
        // docs/criteria.md, Check values: ā = 0.1 g at 1.05 rad/s → 32.5 %; ā = 0.5 m/s² at
        // 1 rad/s → 11.8 %.
        assert!((msi_ohanlon_mccauley(0.1 * G, 1.05, G) - 0.325).abs() < 0.0005);
        assert!((msi_ohanlon_mccauley(0.5, 1.0, G) - 0.118).abs() < 0.0005);
        // The pitfall: the same case entered in Hz drops to about 0.004 %.
        assert!(msi_ohanlon_mccauley(0.1 * G, 1.05 / (2.0 * std::f64::consts::PI), G) < 1e-4);
        // McCauley et al. (1976): 0.1 g, 0.167 Hz, 120 min → 32.0 %; t → ∞ → 39.1 %.
        assert!((msi_mccauley(0.1 * G, 0.167, 120.0, G) - 0.320).abs() < 0.0015);
        assert!((msi_mccauley(0.1 * G, 0.167, 1e9, G) - 0.391).abs() < 0.0015);
    }

    #[test]
    fn incidence_grows_with_acceleration_and_time_and_peaks_near_one_rad_per_second() {
        let mut prev = 0.0;
        for i in 1..40 {
            let m = msi_ohanlon_mccauley(0.05 * i as f64, 1.0, G);
            assert!(m > prev && m < 1.0);
            prev = m;
        }
        let mut prev = 0.0;
        for t in [10.0, 30.0, 60.0, 120.0, 480.0] {
            let m = msi_mccauley(1.0, 0.16, t, G);
            assert!(m > prev);
            prev = m;
        }
        let peak = (1..300)
            .map(|i| 0.01 * i as f64)
            .max_by(|a, b| {
                msi_ohanlon_mccauley(1.0, *a, G).total_cmp(&msi_ohanlon_mccauley(1.0, *b, G))
            })
            .unwrap();
        assert!((peak - 1.0).abs() < 0.011, "{peak}");
        assert_eq!(msi_ohanlon_mccauley(0.0, 1.0, G), 0.0);
    }

    #[test]
    fn iso_form_is_proportional_to_the_dose() {
        // a_w = 0.5 m/s² for 2 h: MSDV = 0.5·√7200 = 42.4 m/s^1.5 → 14.1 %.
        assert!((msi_iso(0.5, 7200.0) - 0.5 * 7200f64.sqrt() / 300.0).abs() < 1e-12);
        assert_eq!(msi_iso(100.0, 7200.0), 1.0);
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-15);
        assert!((normal_cdf(1.959964) - 0.975).abs() < 1e-6);
    }
}
