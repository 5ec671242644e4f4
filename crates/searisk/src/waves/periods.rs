//! Relations between the characteristic periods of a sea state.
//!
//! T_p peak period, T₁ = 2π m₀/m₁ mean period, T_z = 2π √(m₀/m₂) zero up-crossing period
//! (all in seconds, from moments of the one-sided spectrum in ω).

/// Eq. (6.6), Gran (1992): T_S/T_z = √((10.89 + γ)(5 + γ))/(6.774 + γ) for the report's
/// generalized JONSWAP, where T_S is the mean period T₁ (docs/decisions.md#d-ws-1).
pub fn gran_ts_over_tz(gamma: f64) -> f64 {
    ((10.89 + gamma) * (5.0 + gamma)).sqrt() / (6.774 + gamma)
}

/// DNV-RP-C205 §3.5.5: T_z/T_p = 0.6673 + 0.05037γ − 0.006230γ² + 0.0003341γ³ (JONSWAP).
pub fn dnv_tz_over_tp(gamma: f64) -> f64 {
    0.6673 + gamma * (0.05037 + gamma * (-0.006230 + gamma * 0.0003341))
}

/// DNV-RP-C205 §3.5.5: T₁/T_p = 0.7303 + 0.04936γ − 0.006556γ² + 0.0003610γ³ (JONSWAP).
pub fn dnv_t1_over_tp(gamma: f64) -> f64 {
    0.7303 + gamma * (0.04936 + gamma * (-0.006556 + gamma * 0.0003610))
}

/// Exact T₁/T_p of the two-parameter Pierson–Moskowitz spectrum
/// S = (5/16) H² ω_p⁴ ω⁻⁵ exp(−(5/4)(ω_p/ω)⁴): m₁/m₀ = ω_p (5/4)^{1/4} Γ(3/4), so
/// T₁/T_p = 1/((5/4)^{1/4} Γ(3/4)) = 0.77181.
pub fn pm_t1_over_tp() -> f64 {
    1.0 / (1.25_f64.powf(0.25) * libm::tgamma(0.75))
}

/// Exact T_z/T_p of the two-parameter Pierson–Moskowitz spectrum: m₂/m₀ = ω_p² (5/4)^{1/2} Γ(1/2),
/// so T_z/T_p = 1/√(√(5/4)·√π) = 0.71036.
pub fn pm_tz_over_tp() -> f64 {
    1.0 / (1.25_f64.sqrt() * std::f64::consts::PI.sqrt()).sqrt()
}

/// Eq. (6.4): the coefficients F₁ and F₂ of the generalized JONSWAP as functions of γ.
pub fn seed_f1_f2(gamma: f64) -> (f64, f64) {
    if gamma <= 2.0 {
        (0.24 * gamma + 0.76, -0.05 * gamma + 1.05)
    } else if gamma <= 3.0 {
        (0.22 * gamma + 0.80, -0.02 * gamma + 0.99)
    } else if gamma <= 4.0 {
        (0.20 * gamma + 0.86, -0.02 * gamma + 0.99)
    } else if gamma <= 5.0 {
        (0.20 * gamma + 0.86, -0.01 * gamma + 0.95)
    } else {
        (0.18 * gamma + 0.96, -0.01 * gamma + 0.95)
    }
}

/// Peak period of the report's generalized JONSWAP (6.2): ω_p = 1/(0.206 F₂ T_S), so
/// T_p = 2π · 0.206 · F₂ · T_S (docs/decisions.md#d-ws-1).
pub fn seed_tp_over_ts(gamma: f64) -> f64 {
    2.0 * std::f64::consts::PI * 0.206 * seed_f1_f2(gamma).1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gran_relation_matches_the_reference_table() {
        // docs/decisions.md#d-ws-5: 1.0865 (γ = 1), 1.0773 (γ = 3.3).
        assert!((gran_ts_over_tz(1.0) - 1.0865).abs() < 5e-5);
        assert!((gran_ts_over_tz(3.3) - 1.0773).abs() < 5e-5);
    }

    #[test]
    fn dnv_polynomials_match_the_reference_table() {
        // docs/decisions.md#d-ws-5: T_z/T_p 0.7118, 0.7777; T₁/T_p 0.7735, 0.8348 at γ = 1, 3.3.
        assert!((dnv_tz_over_tp(1.0) - 0.7118).abs() < 5e-5);
        assert!((dnv_tz_over_tp(3.3) - 0.7777).abs() < 5e-5);
        assert!((dnv_t1_over_tp(1.0) - 0.7735).abs() < 5e-5);
        assert!((dnv_t1_over_tp(3.3) - 0.8348).abs() < 5e-5);
    }

    #[test]
    fn pm_exact_ratios_match_the_textbook() {
        // docs/decisions.md#d-ws-4 and the MHKiT (0, ∞) Tz/Tp = 5.68297/8 = 0.71037.
        assert!(
            (pm_t1_over_tp() - 0.7718).abs() < 5e-5,
            "{}",
            pm_t1_over_tp()
        );
        assert!(
            (pm_tz_over_tp() - 5.68296544789 / 8.0).abs() < 1e-6,
            "{}",
            pm_tz_over_tp()
        );
    }
}
