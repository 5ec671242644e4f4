//! Steering of the broaching models: a waterjet nozzle or a rudder, and the autopilot that
//! drives it (docs/decisions.md#d-br-12). The `[steering]` table of the ship file:
//!
//! ```toml
//! [steering]
//! kind = "waterjet"            # or "rudder"
//! x_m = -44.0                  # nozzle or rudder from amidships [m] (default −lpp_m/2)
//! z_m = -1.3                   # from the calm waterline, up + [m] (default −draught_m/2)
//! max_angle_deg = 30.0         # deflection limit δ_max
//! max_rate_deg_s = 20.0        # actuator rate limit
//! rudder_area_m2 = 1.5         # rudder only
//! lift_slope_per_rad = 3.09    # rudder only: dC_L/dα
//! gain = 1.0                   # autopilot G_R [rad/rad]
//! derivative_time_s = 1.0      # autopilot T_D [s]
//! time_constant_s = 0.63       # actuator T_E [s]
//! ```
//!
//! **Sign:** δ > 0 is the deflection whose yaw moment is positive (turns the bow to port); the
//! side force at the stern is then to starboard. The autopilot is the PD law of Umeda's model,
//! δ̇ = (δ_c − δ)/T_E with δ_c = −G_R(χ − χ_c) − G_R T_D r clipped to ±δ_max, and δ̇ clipped to the
//! rate limit.
//!
//! Forces, with u_s the inflow speed at the actuator:
//! - waterjet: side force Y = −T_e sin δ from the effective thrust T_e (thrust vectoring);
//! - rudder: Y = −½ρA_R (dC_L/dα) u_s|u_s| δ (lift only, no hull–rudder interaction factors).
//!
//! The wave's orbital velocity changes u_s (Hashimoto et al. 2004, docs/decisions.md#d-br-12): on
//! a crest it runs with the ship and weakens the steering.

use crate::error::{require_in, Error, Result};
pub use crate::ship::spec::SteeringSpec;

/// What produces the steering force.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Actuator {
    /// Waterjet nozzle: side force from the jet thrust.
    Waterjet,
    /// Rudder with area [m²] and lift slope [1/rad].
    Rudder {
        /// A_R [m²].
        area: f64,
        /// dC_L/dα [1/rad].
        lift_slope: f64,
    },
}

/// Validated steering and autopilot settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Steering {
    /// The actuator.
    pub actuator: Actuator,
    /// x from amidships [m].
    pub x: f64,
    /// z from the calm waterline [m].
    pub z: f64,
    /// δ_max [rad].
    pub max_angle: f64,
    /// Rate limit [rad/s].
    pub max_rate: f64,
    /// Autopilot gain G_R.
    pub gain: f64,
    /// Derivative time T_D [s].
    pub derivative_time: f64,
    /// Actuator time constant T_E [s].
    pub time_constant: f64,
}

impl Steering {
    /// The defaults for a ship of length L and draught T [m]: a waterjet at the transom,
    /// half a draught down, ±30°, 20°/s, G_R = 1, T_D = 1 s, T_E = 0.63 s (assumed values,
    /// of the order used in Umeda's broaching studies).
    pub fn default_for(length: f64, draught: f64) -> Self {
        Steering {
            actuator: Actuator::Waterjet,
            x: -0.5 * length,
            z: -0.5 * draught,
            max_angle: 30f64.to_radians(),
            max_rate: 20f64.to_radians(),
            gain: 1.0,
            derivative_time: 1.0,
            time_constant: 0.63,
        }
    }

    /// The commanded deflection δ_c [rad] for heading error χ − χ_c and yaw rate r.
    pub fn command(&self, heading_error: f64, yaw_rate: f64) -> f64 {
        (-self.gain * (heading_error + self.derivative_time * yaw_rate))
            .clamp(-self.max_angle, self.max_angle)
    }

    /// The actuator rate δ̇ [rad/s] towards the command.
    pub fn rate(&self, delta: f64, command: f64) -> f64 {
        ((command - delta) / self.time_constant).clamp(-self.max_rate, self.max_rate)
    }

    /// The side force Y [N] at deflection δ with inflow speed u_s [m/s], jet thrust T_e [N]
    /// and water density ρ.
    pub fn side_force(&self, delta: f64, inflow: f64, thrust: f64, rho: f64) -> f64 {
        match self.actuator {
            Actuator::Waterjet => -thrust * delta.sin(),
            Actuator::Rudder { area, lift_slope } => {
                -0.5 * rho * area * lift_slope * inflow * inflow.abs() * delta
            }
        }
    }
}

impl SteeringSpec {
    /// Validates the table for a ship of length L and draught T [m]; errors name the key.
    pub fn validate(&self, length: f64, draught: f64) -> Result<Steering> {
        let d = Steering::default_for(length, draught);
        let get = |key: &str, v: Option<f64>, def: f64, lo: f64, hi: f64, allowed: &str| {
            v.map_or(Ok(def), |x| {
                require_in(&format!("steering.{key}"), x, lo, hi, true, allowed)
            })
        };
        let actuator = match self.kind.as_deref().unwrap_or("waterjet") {
            "waterjet" => {
                if self.rudder_area_m2.is_some() || self.lift_slope_per_rad.is_some() {
                    return Err(Error::Inconsistent(
                        "steering.rudder_area_m2 and lift_slope_per_rad are for kind = \"rudder\""
                            .into(),
                    ));
                }
                Actuator::Waterjet
            }
            "rudder" => Actuator::Rudder {
                area: require_in(
                    "steering.rudder_area_m2",
                    self.rudder_area_m2.ok_or_else(|| Error::Missing {
                        field: "steering.rudder_area_m2".into(),
                        hint: "a rudder needs its area".into(),
                    })?,
                    0.0,
                    length * draught,
                    true,
                    "m² (0 to lpp_m·draught_m)",
                )?,
                lift_slope: get(
                    "lift_slope_per_rad",
                    self.lift_slope_per_rad,
                    2.0 * std::f64::consts::PI * 0.5,
                    0.0,
                    2.0 * std::f64::consts::PI,
                    "1/rad (0 to 2π)",
                )?,
            },
            other => {
                return Err(Error::Inconsistent(format!(
                    "steering.kind = \"{other}\": allowed \"waterjet\" or \"rudder\""
                )))
            }
        };
        // x and z may be at the ends or zero: closed bounds with a small margin.
        let x = match self.x_m {
            Some(x) if x.is_finite() && x.abs() <= 0.6 * length => x,
            Some(x) => {
                return Err(Error::out_of_range(
                    "steering.x_m",
                    x,
                    "m from amidships (within ±0.6 lpp_m)",
                ))
            }
            None => d.x,
        };
        let z = match self.z_m {
            Some(z) if z.is_finite() && z.abs() <= length => z,
            Some(z) => return Err(Error::out_of_range("steering.z_m", z, "m (|z| ≤ lpp_m)")),
            None => d.z,
        };
        Ok(Steering {
            actuator,
            x,
            z,
            max_angle: get(
                "max_angle_deg",
                self.max_angle_deg,
                30.0,
                0.0,
                60.0,
                "deg (0 to 60)",
            )?
            .to_radians(),
            max_rate: get(
                "max_rate_deg_s",
                self.max_rate_deg_s,
                20.0,
                0.0,
                200.0,
                "deg/s (0 to 200)",
            )?
            .to_radians(),
            gain: get("gain", self.gain, d.gain, 0.0, 100.0, "(0 to 100)")?,
            derivative_time: match self.derivative_time_s {
                None => d.derivative_time,
                Some(t) => require_in(
                    "steering.derivative_time_s",
                    t,
                    0.0,
                    100.0,
                    false,
                    "s (0 to 100)",
                )?,
            },
            time_constant: get(
                "time_constant_s",
                self.time_constant_s,
                d.time_constant,
                0.0,
                60.0,
                "s (0 to 60)",
            )?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn autopilot_opposes_the_heading_error_within_its_limits() {
        let s = Steering::default_for(88.0, 2.6);
        // Bow 10° to port of the course: deflect to starboard (negative δ).
        let c = s.command(10f64.to_radians(), 0.0);
        assert!((c + 10f64.to_radians()).abs() < 1e-12);
        // Large errors saturate at δ_max.
        assert_eq!(s.command(1.0, 0.0), -s.max_angle);
        // The derivative term leads: turning to port adds starboard deflection.
        assert!(s.command(0.0, 0.1) < 0.0);
        // Rate limit.
        assert_eq!(s.rate(0.0, 1.0), s.max_rate);
        assert!((s.rate(0.0, 0.01) - 0.01 / 0.63).abs() < 1e-12);
        // Positive δ: side force to starboard at the stern, yaw moment x·Y > 0.
        let y = s.side_force(0.1, 20.0, 1e5, 1025.0);
        assert!(y < 0.0 && s.x * y > 0.0);
    }

    #[test]
    fn table_is_validated_with_the_key_named() {
        let ok = SteeringSpec {
            kind: Some("rudder".into()),
            rudder_area_m2: Some(1.5),
            lift_slope_per_rad: Some(3.09),
            ..SteeringSpec::default()
        }
        .validate(51.5, 2.3)
        .unwrap();
        let y = ok.side_force(0.1, 8.0, 0.0, 1025.0);
        assert!((y + 0.5 * 1025.0 * 1.5 * 3.09 * 64.0 * 0.1).abs() < 1e-9);
        for (spec, key) in [
            (
                SteeringSpec {
                    kind: Some("rudder".into()),
                    ..SteeringSpec::default()
                },
                "rudder_area_m2",
            ),
            (
                SteeringSpec {
                    kind: Some("sail".into()),
                    ..SteeringSpec::default()
                },
                "kind",
            ),
            (
                SteeringSpec {
                    max_angle_deg: Some(-5.0),
                    ..SteeringSpec::default()
                },
                "max_angle_deg",
            ),
            (
                SteeringSpec {
                    time_constant_s: Some(f64::NAN),
                    ..SteeringSpec::default()
                },
                "time_constant_s",
            ),
        ] {
            let e = spec.validate(51.5, 2.3).unwrap_err().to_string();
            assert!(e.contains(key), "{key}: {e}");
        }
    }
}
