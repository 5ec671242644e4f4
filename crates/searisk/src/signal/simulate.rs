//! Synthetic ship records: the wave at amidships and linear responses in a long- or
//! short-crested sea, by random-phase synthesis through the closed-form transfer functions. Used
//! to test the record analysis, the sea-state estimation and the damping calibration on a known
//! sea, and by `searisk simulate-record`.
//!
//! For each direction μ_d (weight w_d) and frequency ω_i of the sea: amplitude
//! a = √(2S(ω_i)Δω w_d), random phase φ (seeded), and the component is referred to e^{i|ϖ|t}
//! (docs/decisions.md#d-co-4): ζ(t) = Σ a cos(|ϖ|t + σφ), r(t) = Σ a|Φ| cos(|ϖ|t + σφ + arg Φ).
//! The ship-fixed wave is thus seen at the encounter frequency, as a ship-borne probe sees it.

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::synthesis::{synthesize, Component};
use crate::error::{require_in, Result};
use crate::seakeeping::{Position, ResponseId, ResponseModel};
use crate::ship::Ship;
use crate::statistics::SeaState;

/// What to simulate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SimulationSpec {
    /// Ship speed [m/s].
    pub speed: f64,
    /// Heading of the ship to the main wave direction [rad].
    pub heading: f64,
    /// Sampling frequency [Hz].
    pub fs: f64,
    /// Number of samples.
    pub samples: usize,
    /// Wave frequencies per direction.
    pub components: usize,
    /// Frequency range [rad/s].
    pub omega_range: (f64, f64),
    /// Seed of the phases.
    pub seed: u64,
}

/// Simulates the wave at amidships and `responses` (indices into `ship.points`).
/// Returns (wave, one series per response).
pub fn simulate(
    ship: &Ship,
    sea: &SeaState,
    responses: &[ResponseId],
    spec: &SimulationSpec,
) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    require_in("sampling frequency", spec.fs, 0.0, 1e4, true, "Hz")?;
    require_in("samples", spec.samples as f64, 8.0, 1e8, false, "")?;
    require_in("components", spec.components as f64, 1.0, 1e5, false, "")?;
    let (lo, hi) = spec.omega_range;
    require_in("simulation lower frequency", lo, 0.0, hi, true, "rad/s")?;
    let model = ResponseModel::new(ship);
    let positions: Vec<Position> = responses.iter().map(|r| r.position(ship)).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    let dw = (hi - lo) / spec.components as f64;
    let mut wave = Vec::new();
    let mut resp: Vec<Vec<Component>> = vec![Vec::new(); responses.len()];
    for (mu, w) in sea.direction_weights() {
        for i in 0..spec.components {
            // A random offset within each bin avoids the exact periodicity 2π/Δω.
            let omega = lo + (i as f64 + rng.gen::<f64>()) * dw;
            let phi = rng.gen::<f64>() * 2.0 * std::f64::consts::PI;
            let a = (2.0 * sea.spectrum.density(omega) * dw * w).sqrt();
            if a == 0.0 {
                continue;
            }
            let fr = model.evaluate(omega, spec.speed, spec.heading - mu);
            let (we, s) = (fr.kin.abs_omega_e(), fr.kin.sigma);
            wave.push(Component {
                omega: we,
                amplitude: a,
                phase: s * phi,
            });
            for ((r, p), out) in responses.iter().zip(&positions).zip(resp.iter_mut()) {
                let h = fr.value(r.quantity, p);
                out.push(Component {
                    omega: we,
                    amplitude: a * h.norm(),
                    phase: s * phi + h.arg(),
                });
            }
        }
    }
    Ok((
        synthesize(&wave, spec.fs, spec.samples),
        resp.iter()
            .map(|c| synthesize(c, spec.fs, spec.samples))
            .collect(),
    ))
}
