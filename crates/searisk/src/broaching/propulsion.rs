//! The `[propulsion]` table of the ship file: the calm-water surge model of the surf-riding
//! check (docs/decisions.md#d-br-3).
//!
//! ```toml
//! [propulsion]
//! thrust_tau0 = 7670.0                        # T_e = τ₀n² + τ₁un + τ₂u² [N], n in 1/s, u in m/s
//! thrust_tau1 = 0.0
//! thrust_tau2 = -400.0
//! resistance_coefficients = [0.0, 1620.0]     # r₁…r₅ of R(u) = Σ r_m u^m [N]
//! added_mass_fraction = 0.1                   # m_x/m (default 0.1)
//! ```
//!
//! For a waterjet, fit the same quadratic to the jet's thrust–speed map at constant impeller
//! speed (docs/decisions.md#d-br-3); the threshold algebra is unchanged.

use super::surf_riding::{SurgeModel, Thrust};
use crate::error::{require_in, Error, Result};
pub use crate::ship::spec::PropulsionSpec;

/// Least surge time constant (m + m_x)/(dR/du) [s] a `[propulsion]` may give.
pub const MIN_SURGE_TIME_S: f64 = 1.0;

impl PropulsionSpec {
    /// The surge model for a ship of displacement Δ [kg], validated; errors name the key. The
    /// resistance must be positive and no stiffer than a surge time constant of
    /// [`MIN_SURGE_TIME_S`] at 1–20 m/s.
    pub fn model(&self, displacement: f64) -> Result<SurgeModel> {
        let tau0 = require_in(
            "propulsion.thrust_tau0",
            self.thrust_tau0,
            0.0,
            f64::INFINITY,
            true,
            "N·s² (> 0)",
        )?;
        for (k, v) in [
            ("thrust_tau1", self.thrust_tau1),
            ("thrust_tau2", self.thrust_tau2),
        ] {
            if !v.is_finite() {
                return Err(Error::out_of_range(
                    format!("propulsion.{k}"),
                    v,
                    "a finite value",
                ));
            }
        }
        let n = self.resistance_coefficients.len();
        if n == 0 || n > 5 {
            return Err(Error::Inconsistent(format!(
                "propulsion.resistance_coefficients has {n} values; give r1 … r5 (1 to 5 values)"
            )));
        }
        let mut r = [0.0; 5];
        for (i, v) in self.resistance_coefficients.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::out_of_range(
                    format!("propulsion.resistance_coefficients[{i}]"),
                    *v,
                    "finite",
                ));
            }
            r[i] = *v;
        }
        let mx = require_in(
            "propulsion.added_mass_fraction",
            self.added_mass_fraction.unwrap_or(0.1),
            0.0,
            1.0,
            false,
            "of the mass",
        )?;
        let model = SurgeModel {
            mass: displacement * (1.0 + mx),
            thrust: Thrust {
                tau0,
                tau1: self.thrust_tau1,
                tau2: self.thrust_tau2,
            },
            resistance: r,
        };
        // The resistance must be positive at forward speed.
        for u in [1.0, 5.0, 10.0, 20.0] {
            if model.resistance(u) <= 0.0 {
                return Err(Error::Inconsistent(format!(
                    "propulsion.resistance_coefficients give R({u} m/s) = {} N; the resistance must be positive",
                    model.resistance(u)
                )));
            }
            // A surge time constant (m + m_x)/(dR/du) of microseconds cannot be simulated by an
            // explicit integrator in any time (issue 25, D15: resistance 1e12 kept `dsa` busy
            // for many minutes); a ship's is tens of seconds.
            let slope = (0..5)
                .map(|m| (m + 1) as f64 * r[m] * u.powi(m as i32))
                .sum::<f64>();
            let tau = model.mass / slope;
            if slope > 0.0 && tau < MIN_SURGE_TIME_S {
                return Err(Error::OutOfRange {
                    field: "propulsion.resistance_coefficients".into(),
                    value: format!(
                        "{:?}: a surge time constant (m + m_x)/(dR/du) of {tau:.3e} s at {u} m/s",
                        self.resistance_coefficients
                    ),
                    allowed: format!(
                        "at least {MIN_SURGE_TIME_S} s (a ship's is tens of seconds): check the \
                         coefficients' units (N (s/m)^m)"
                    ),
                });
            }
        }
        Ok(model)
    }
}
