//! Froude scaling from model to full scale, with the fresh-to-salt water density correction.
//!
//! With the scale factor λ = L_ship/L_model and equal Froude numbers, a quantity of dimension
//! L^a T^b M^c scales by λ^(a + b/2) for kinematic quantities and by λ^(a + b/2)·(λ³ρ_s/ρ_m)^c
//! with mass (ρ_s/ρ_m the density ratio, 1025/1000 for a fresh-water tank):
//!
//! | quantity | exponent of λ | density ratio |
//! |---|---|---|
//! | length, wave height, motion | 1 | – |
//! | time, period | 1/2 | – |
//! | frequency | −1/2 | – |
//! | velocity | 1/2 | – |
//! | acceleration | 0 | – |
//! | angle, RAO of angle per wave slope | 0 | – |
//! | angular velocity | −1/2 | – |
//! | angular acceleration | −1 | – |
//! | pressure | 1 | ×ρ_s/ρ_m |
//! | force | 3 | ×ρ_s/ρ_m |
//! | moment | 4 | ×ρ_s/ρ_m |
//! | mass | 3 | ×ρ_s/ρ_m |

/// What a channel measures, for scaling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Dimension {
    /// Length (m).
    Length,
    /// Time (s).
    Time,
    /// Frequency (Hz, rad/s).
    Frequency,
    /// Velocity (m/s).
    Velocity,
    /// Acceleration (m/s²).
    Acceleration,
    /// Angle (rad).
    Angle,
    /// Angular velocity (rad/s).
    AngularVelocity,
    /// Angular acceleration (rad/s²).
    AngularAcceleration,
    /// Pressure (Pa).
    Pressure,
    /// Force (N).
    Force,
    /// Moment (N·m).
    Moment,
    /// Mass (kg).
    Mass,
    /// Dimensionless.
    None,
}

impl Dimension {
    /// (exponent of λ, power of the density ratio).
    pub fn exponents(&self) -> (f64, f64) {
        match self {
            Dimension::Length => (1.0, 0.0),
            Dimension::Time | Dimension::Velocity => (0.5, 0.0),
            Dimension::Frequency | Dimension::AngularVelocity => (-0.5, 0.0),
            Dimension::Acceleration | Dimension::Angle | Dimension::None => (0.0, 0.0),
            Dimension::AngularAcceleration => (-1.0, 0.0),
            Dimension::Pressure => (1.0, 1.0),
            Dimension::Force | Dimension::Mass => (3.0, 1.0),
            Dimension::Moment => (4.0, 1.0),
        }
    }

    /// Full-scale value / model-scale value for scale λ and density ratio ρ_ship/ρ_model.
    pub fn froude_factor(&self, lambda: f64, density_ratio: f64) -> f64 {
        let (a, c) = self.exponents();
        lambda.powf(a) * density_ratio.powf(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn froude_numbers_and_accelerations_are_kept() {
        let l = 20.0;
        // Fn = V/√(gL) unchanged: velocity scales as √λ with length λ.
        let v = Dimension::Velocity.froude_factor(l, 1.0);
        let len = Dimension::Length.froude_factor(l, 1.0);
        assert!((v / len.sqrt() - 1.0).abs() < 1e-12);
        assert_eq!(Dimension::Acceleration.froude_factor(l, 1.025), 1.0);
        // Period × frequency = 1 at both scales.
        let t = Dimension::Time.froude_factor(l, 1.0) * Dimension::Frequency.froude_factor(l, 1.0);
        assert!((t - 1.0).abs() < 1e-12);
        // Moment = force × length; force = pressure × area.
        let (f, m, p) = (
            Dimension::Force.froude_factor(l, 1.025),
            Dimension::Moment.froude_factor(l, 1.025),
            Dimension::Pressure.froude_factor(l, 1.025),
        );
        assert!((m / (f * len) - 1.0).abs() < 1e-12 && (f / (p * len * len) - 1.0).abs() < 1e-12);
        assert!((Dimension::Mass.froude_factor(20.0, 1.025) - 8000.0 * 1.025).abs() < 1e-9);
    }
}
