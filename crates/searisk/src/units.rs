//! Physical constants and unit conversions, in one place.
//!
//! Everything inside the library is SI: metres, seconds, kilograms, newtons and radians.
//! Input and output files may use `_kn` and `_deg` suffixed keys; they are converted here,
//! once, at the edge.

/// Standard acceleration of gravity used by default, g = 9.81 m/s² (docs/decisions.md#d-co-1).
pub const GRAVITY: f64 = 9.81;

/// Default sea-water density, ρ = 1025 kg/m³ (docs/decisions.md#d-co-1).
pub const RHO_SEAWATER: f64 = 1025.0;

/// One international knot in m/s (1852 m per hour).
pub const KNOT: f64 = 1852.0 / 3600.0;

/// Knots to metres per second.
pub fn knots_to_ms(kn: f64) -> f64 {
    kn * KNOT
}

/// Metres per second to knots.
pub fn ms_to_knots(v: f64) -> f64 {
    v / KNOT
}

/// Degrees to radians.
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees.
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// Deep-water wave number k = ω²/g [rad/m] for the wave frequency ω [rad/s].
pub fn wave_number(omega: f64, g: f64) -> f64 {
    omega * omega / g
}

/// Froude number Fn = V/√(gL) for speed V [m/s] and length L [m].
pub fn froude_number(speed: f64, length: f64, g: f64) -> f64 {
    speed / (g * length).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knot_is_1852_m_per_hour() {
        // 1 kn = 0.514444… m/s (definition of the nautical mile, 1852 m).
        assert!((knots_to_ms(1.0) - 0.514_444_444_444).abs() < 1e-12);
        assert!((ms_to_knots(knots_to_ms(38.0)) - 38.0).abs() < 1e-12);
    }

    #[test]
    fn froude_number_of_ssc3_at_40_knots() {
        // Hand calculation: 40 kn = 20.5778 m/s, √(9.81·88) = 29.3816 m/s → Fn = 0.70036.
        let fn_ = froude_number(knots_to_ms(40.0), 88.0, GRAVITY);
        assert!((fn_ - 0.70036).abs() < 1e-4, "{fn_}");
    }

    #[test]
    fn wave_number_of_a_100_m_wave() {
        // λ = 2πg/ω²: a 100 m deep-water wave has ω = √(2πg/λ) and k = 2π/λ.
        let omega = (2.0 * std::f64::consts::PI * GRAVITY / 100.0).sqrt();
        let k = wave_number(omega, GRAVITY);
        assert!((k - 2.0 * std::f64::consts::PI / 100.0).abs() < 1e-12);
    }
}
