//! Random-phase synthesis of records from a spectrum, with a seeded generator (ChaCha8), so that
//! tests and studies are reproducible on every platform.
//!
//! x(t) = Σ_i a_i cos(ω_i t + φ_i), a_i = √(2S(ω_i)Δω), φ_i uniform on [0, 2π), ω_i the
//! midpoints of n equal bins on [ω_lo, ω_hi]. The record repeats after 2π/Δω; keep it shorter.

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::{require_in, Result};

/// One harmonic component: amplitude, frequency [rad/s] and phase [rad].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Component {
    /// Frequency [rad/s].
    pub omega: f64,
    /// Amplitude.
    pub amplitude: f64,
    /// Phase [rad].
    pub phase: f64,
}

/// Components of a one-sided spectrum S(ω) [unit²·s/rad] on n bins of [lo, hi] rad/s with
/// random phases from `seed`.
pub fn random_components(
    spectrum: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    n: usize,
    seed: u64,
) -> Result<Vec<Component>> {
    let lo = require_in(
        "synthesis lower frequency",
        lo,
        0.0,
        f64::INFINITY,
        false,
        "rad/s",
    )?;
    require_in(
        "synthesis upper frequency",
        hi,
        lo,
        f64::INFINITY,
        true,
        "rad/s",
    )?;
    require_in("synthesis components", n as f64, 1.0, 1e6, false, "")?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let dw = (hi - lo) / n as f64;
    Ok((0..n)
        .map(|i| {
            let omega = lo + (i as f64 + 0.5) * dw;
            Component {
                omega,
                amplitude: (2.0 * spectrum(omega).max(0.0) * dw).sqrt(),
                phase: rng.gen::<f64>() * 2.0 * std::f64::consts::PI,
            }
        })
        .collect())
}

/// The record Σ a cos(ωt + φ) at `samples` instants t = i/fs [s].
pub fn synthesize(components: &[Component], fs: f64, samples: usize) -> Vec<f64> {
    // Recurrence per component (rotation by ωΔt) instead of a cosine per sample.
    let dt = 1.0 / fs;
    let mut x = vec![0.0; samples];
    for c in components {
        let (s, co) = (c.omega * dt).sin_cos();
        let (mut re, mut im) = (c.amplitude * c.phase.cos(), c.amplitude * c.phase.sin());
        for (i, v) in x.iter_mut().enumerate() {
            if i % 1024 == 0 {
                // Re-anchor to keep rounding from accumulating.
                let a = c.omega * i as f64 * dt + c.phase;
                re = c.amplitude * a.cos();
                im = c.amplitude * a.sin();
            }
            *v += re;
            let r = re * co - im * s;
            im = re * s + im * co;
            re = r;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synthesis_reproduces_its_components_and_seeds() {
        let c = random_components(|w| if w < 1.0 { 1.0 } else { 0.0 }, 0.5, 1.5, 10, 7).unwrap();
        // Variance Σa²/2 = ∫S dω = 0.5.
        let var: f64 = c.iter().map(|c| c.amplitude * c.amplitude / 2.0).sum();
        assert!((var - 0.5).abs() < 1e-12);
        let again =
            random_components(|w| if w < 1.0 { 1.0 } else { 0.0 }, 0.5, 1.5, 10, 7).unwrap();
        assert_eq!(c, again);
        let other = random_components(|_| 1.0, 0.5, 1.5, 10, 8).unwrap();
        assert_ne!(c[0].phase, other[0].phase);
        let x = synthesize(&c, 10.0, 5000);
        for (i, &v) in x.iter().enumerate().step_by(777) {
            let t = i as f64 / 10.0;
            let direct: f64 = c
                .iter()
                .map(|c| c.amplitude * (c.omega * t + c.phase).cos())
                .sum();
            assert!((v - direct).abs() < 1e-9, "{i}: {v} vs {direct}");
        }
        assert!(random_components(|_| 1.0, 1.0, 0.5, 10, 1).is_err());
    }
}
