//! Slamming and green-water counts, eqs. (7.2) and (7.3) (Ochi 1964).
//!
//! **Decision** (docs/decisions.md#d-st-4): T_Z is the zero up-crossing period of the relative
//! motion at the point, 2π s_r/s_rv, so the rate is Ochi's (1/2π)(s_rv/s_r) crossings per second
//! times the per-cycle probability. Trim, sinkage and the bow wave are not in d and f_b; the
//! counts carry large uncertainty (report §4.2.1.5).

use super::short_term::Moments;

/// An event's per-encounter probability and its rate.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EventRate {
    /// Probability per relative-motion cycle [-].
    pub probability: f64,
    /// Expected number per hour [1/h].
    pub rate_per_hour: f64,
}

impl EventRate {
    /// Expected count in an exposure of `seconds` [s].
    pub fn count(&self, seconds: f64) -> f64 {
        self.rate_per_hour * seconds / 3600.0
    }
}

/// Ochi's threshold velocity for a slam, V_cr = 0.093√(gL) [m/s] (12 ft/s for a 520 ft ship,
/// Froude-scaled).
pub fn slamming_threshold_velocity(length: f64, g: f64) -> f64 {
    0.093 * (g * length).sqrt()
}

fn rate(relative_motion: &Moments, probability: f64) -> EventRate {
    let (s_r, s_rv) = (relative_motion.std(), relative_motion.m2.sqrt());
    if s_r == 0.0 || s_rv == 0.0 || probability == 0.0 {
        return EventRate {
            probability,
            rate_per_hour: 0.0,
        };
    }
    // N/t = exp(…)/T_Z with T_Z = 2π s_r/s_rv.
    EventRate {
        probability,
        rate_per_hour: 3600.0 * probability * s_rv / (2.0 * std::f64::consts::PI * s_r),
    }
}

/// Eq. (7.2): bottom slamming at a point with local draught d [m]:
/// P = exp(−½[(d/s_r)² + (V_cr/s_rv)²]), where the relative-motion moments give s_r² = m₀ and
/// s_rv² = m₂.
pub fn slamming(relative_motion: &Moments, local_draught: f64, v_cr: f64) -> EventRate {
    let (s_r, s_rv) = (relative_motion.std(), relative_motion.m2.sqrt());
    let p = if s_r == 0.0 || s_rv == 0.0 {
        0.0
    } else {
        (-0.5 * ((local_draught / s_r).powi(2) + (v_cr / s_rv).powi(2))).exp()
    };
    rate(relative_motion, p)
}

/// Eq. (7.3): green water (deck wetness) at a point with local freeboard f_b [m]:
/// P = exp(−½(f_b/s_r)²).
pub fn green_water(relative_motion: &Moments, freeboard: f64) -> EventRate {
    let s_r = relative_motion.std();
    let p = if s_r == 0.0 {
        0.0
    } else {
        (-0.5 * (freeboard / s_r).powi(2)).exp()
    };
    rate(relative_motion, p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ochi_threshold_for_a_520_ft_ship_is_12_ft_per_s() {
        // docs/decisions.md#d-st-4: 3.667 m/s for L = 158.5 m (12 ft/s = 3.6576 m/s).
        let v = slamming_threshold_velocity(158.5, 9.81);
        assert!((v - 3.667).abs() < 1e-3, "{v}");
    }

    #[test]
    fn hand_calculated_counts() {
        // s_r = 1 m, s_rv = 2 m/s → T_Z = π s; d = 1.5 m, V_cr = 2 m/s:
        // P = exp(−½(2.25 + 1)) = 0.19691; per hour 3600/π · P = 225.63.
        let m = Moments {
            m0: 1.0,
            m2: 4.0,
            m4: 0.0,
        };
        let s = slamming(&m, 1.5, 2.0);
        assert!((s.probability - (-1.625f64).exp()).abs() < 1e-15);
        assert!(
            (s.rate_per_hour - 3600.0 / std::f64::consts::PI * (-1.625f64).exp()).abs() < 1e-10
        );
        assert!((s.count(1800.0) - 0.5 * s.rate_per_hour).abs() < 1e-12);
        let g = green_water(&m, 3.0);
        assert!((g.probability - (-4.5f64).exp()).abs() < 1e-15);
    }

    #[test]
    fn no_motion_no_events() {
        let m = Moments {
            m0: 0.0,
            m2: 0.0,
            m4: 0.0,
        };
        assert_eq!(slamming(&m, 1.0, 2.0).rate_per_hour, 0.0);
        assert_eq!(green_water(&m, 1.0).probability, 0.0);
    }

    #[test]
    fn probability_falls_with_draught_and_freeboard() {
        let m = Moments {
            m0: 2.0,
            m2: 5.0,
            m4: 0.0,
        };
        assert!(slamming(&m, 1.0, 2.0).probability > slamming(&m, 2.0, 2.0).probability);
        assert!(green_water(&m, 2.0).probability > green_water(&m, 4.0).probability);
    }
}
