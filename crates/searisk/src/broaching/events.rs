//! Events of the time-domain broaching models and the zone of a run (docs/decisions.md#d-br-15):
//! the thresholds are parameters, the classification is the most severe event found.
//!
//! - **capsize:** |φ| reaches the capsize angle (by default the calm-water angle of vanishing
//!   stability, at most 90°); the run stops there.
//! - **broaching:** the heading deviates from the commanded one by more than the threshold while
//!   the steering is at its limit against the turn ("yaw keeps growing despite maximum opposite
//!   steering").
//! - **surf-riding:** over the final window the ship is never overtaken (ξ_G spans less than
//!   half a wave length) and the mean speed relative to the wave is below a fraction of the
//!   celerity.
//! - **none:** otherwise.

/// The zone of a run, in increasing severity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
pub enum Zone {
    /// Overtaken by the waves (or overtaking them), course kept.
    None,
    /// Captured by a wave.
    SurfRiding,
    /// Course lost despite maximum opposite steering.
    Broaching,
    /// Capsized.
    Capsize,
}

impl Zone {
    /// All zones, in increasing severity.
    pub const ALL: [Zone; 4] = [Zone::None, Zone::SurfRiding, Zone::Broaching, Zone::Capsize];

    /// The zone's name in outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Zone::None => "none",
            Zone::SurfRiding => "surf-riding",
            Zone::Broaching => "broaching",
            Zone::Capsize => "capsize",
        }
    }
}

/// Event thresholds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Thresholds {
    /// Heading deviation [rad] beyond which a saturated steering means broaching (default 20°,
    /// the middle of the 15°–30° in use).
    pub broaching_heading: f64,
    /// Fraction of δ_max at which the steering counts as saturated (default 0.99).
    pub saturation: f64,
    /// Capsize angle [rad] (None: the calm-water angle of vanishing stability, at most 90°).
    pub capsize_angle: Option<f64>,
    /// Surf-riding: the largest mean |ξ̇_G| over the window as a fraction of the celerity
    /// (default 0.02).
    pub surf_riding_speed: f64,
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds {
            broaching_heading: 20f64.to_radians(),
            saturation: 0.99,
            capsize_angle: None,
            surf_riding_speed: 0.02,
        }
    }
}

/// Whether a state is broaching: heading error beyond the threshold with the deflection at its
/// limit and against the error (δ opposes χ − χ_c).
pub fn is_broaching(th: &Thresholds, heading_error: f64, delta: f64, max_angle: f64) -> bool {
    heading_error.abs() > th.broaching_heading
        && delta.abs() >= th.saturation * max_angle
        && delta * heading_error < 0.0
}

/// Whether the final window shows capture: positions `xi` [m] and relative speeds `xi_dot`
/// [m/s] sampled over the window, wave length λ and celerity c.
pub fn is_captured(
    th: &Thresholds,
    xi: &[f64],
    xi_dot: &[f64],
    wave_length: f64,
    celerity: f64,
) -> bool {
    if xi.is_empty() {
        return false;
    }
    let (lo, hi) = xi
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let mean = xi_dot.iter().sum::<f64>() / xi_dot.len().max(1) as f64;
    hi - lo < 0.5 * wave_length && mean.abs() < th.surf_riding_speed * celerity
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broaching_needs_saturated_opposite_steering() {
        let th = Thresholds::default();
        let dmax = 0.5;
        let big = 25f64.to_radians();
        assert!(is_broaching(&th, big, -dmax, dmax));
        assert!(is_broaching(&th, -big, dmax, dmax));
        // Steering with the turn, or not saturated, or a small error: not broaching.
        assert!(!is_broaching(&th, big, dmax, dmax));
        assert!(!is_broaching(&th, big, -0.5 * dmax, dmax));
        assert!(!is_broaching(&th, 10f64.to_radians(), -dmax, dmax));
    }

    #[test]
    fn capture_needs_a_short_span_and_a_small_mean_speed() {
        let th = Thresholds::default();
        let xi: Vec<f64> = (0..100).map(|i| 50.0 + (i as f64 * 0.1).sin()).collect();
        let v = vec![0.01; 100];
        assert!(is_captured(&th, &xi, &v, 100.0, 12.0));
        // Overtaken: ξ spans more than λ/2.
        let moving: Vec<f64> = (0..100).map(|i| -(i as f64)).collect();
        assert!(!is_captured(&th, &moving, &v, 100.0, 12.0));
        // Drifting slowly but steadily: mean speed too high.
        assert!(!is_captured(&th, &xi, &vec![-1.0; 100], 100.0, 12.0));
        assert!(!is_captured(&th, &[], &[], 100.0, 12.0));
        assert!(Zone::Capsize > Zone::Broaching && Zone::Broaching > Zone::SurfRiding);
    }
}
