//! Directional spreading for short-crested seas, eqs. (6.7)–(6.8).
//!
//! S(ω, μ) = S(ω) D(μ), D(μ) = C_n cosⁿ μ for |μ| ≤ π/2, where μ is the angle of a wave component
//! from the main direction. **Decision** (docs/decisions.md#d-ws-6):
//! C_n = Γ(n/2 + 1)/(√π Γ(n/2 + ½)), so that ∫D dμ = 1 (the report calls the constant A and
//! leaves it undefined).

use crate::error::{Error, Result};

/// Largest spreading exponent accepted.
pub const MAX_SPREADING_N: u32 = 100;

/// A cosⁿ spreading function with an even exponent n ≥ 2.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Spreading {
    n: u32,
}

impl Spreading {
    /// A cosⁿ spreading; `n` must be even, 2 ≤ n ≤ 100 (eq. 6.8 takes n even).
    pub fn cos_n(n: i64) -> Result<Self> {
        if n < 2 || n % 2 != 0 || n > MAX_SPREADING_N as i64 {
            return Err(Error::OutOfRange {
                field: "spreading exponent n".into(),
                value: n.to_string(),
                allowed: format!("an even integer 2 ≤ n ≤ {MAX_SPREADING_N}"),
            });
        }
        Ok(Spreading { n: n as u32 })
    }

    /// The exponent n.
    pub fn n(&self) -> u32 {
        self.n
    }

    /// Normalisation constant C_n = Γ(n/2 + 1)/(√π Γ(n/2 + ½)).
    pub fn constant(&self) -> f64 {
        let h = self.n as f64 / 2.0;
        libm::tgamma(h + 1.0) / (std::f64::consts::PI.sqrt() * libm::tgamma(h + 0.5))
    }

    /// D(μ) [1/rad]: C_n cosⁿ μ for |μ| ≤ π/2, 0 outside.
    pub fn density(&self, mu: f64) -> f64 {
        if mu.abs() > std::f64::consts::FRAC_PI_2 {
            0.0
        } else {
            self.constant() * mu.cos().max(0.0).powi(self.n as i32)
        }
    }

    /// `count` directions μ_j (midpoints of equal cells over (−π/2, π/2)) with weights
    /// D(μ_j)Δμ rescaled to sum to exactly 1, so that the long-crested variance is kept
    /// (docs/decisions.md#d-ws-7).
    pub fn discretize(&self, count: usize) -> Vec<(f64, f64)> {
        let count = count.max(1);
        let d_mu = std::f64::consts::PI / count as f64;
        let mut dirs: Vec<(f64, f64)> = (0..count)
            .map(|j| {
                let mu = -std::f64::consts::FRAC_PI_2 + (j as f64 + 0.5) * d_mu;
                (mu, self.density(mu) * d_mu)
            })
            .collect();
        let sum: f64 = dirs.iter().map(|d| d.1).sum();
        for d in &mut dirs {
            d.1 /= sum;
        }
        dirs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_match_the_table() {
        // docs/decisions.md#d-ws-6: 2/π, 8/(3π), 1.01859, 1.16411, 1.29345; exactly (Wallis):
        // 2/π, 8/(3π), 16/(5π), 128/(35π), 256/(63π).
        let pi = std::f64::consts::PI;
        for (n, c) in [
            (2, 2.0 / pi),
            (4, 8.0 / (3.0 * pi)),
            (6, 16.0 / (5.0 * pi)),
            (8, 128.0 / (35.0 * pi)),
            (10, 256.0 / (63.0 * pi)),
        ] {
            let got = Spreading::cos_n(n).unwrap().constant();
            assert!((got - c).abs() < 1e-12, "n = {n}: {got} vs {c}");
        }
        assert!((Spreading::cos_n(10).unwrap().constant() - 1.29345).abs() < 5e-6);
    }

    #[test]
    fn density_integrates_to_one() {
        // Fine midpoint rule of the raw density (no rescaling): checks C_n independently.
        for n in [2, 4, 6, 10, 20, 100] {
            let s = Spreading::cos_n(n).unwrap();
            let m = 20_000;
            let h = std::f64::consts::PI / m as f64;
            let total: f64 = (0..m)
                .map(|j| s.density(-std::f64::consts::FRAC_PI_2 + (j as f64 + 0.5) * h) * h)
                .sum();
            assert!((total - 1.0).abs() < 1e-8, "n = {n}: {total}");
        }
    }

    #[test]
    fn discrete_weights_sum_to_one_and_are_symmetric() {
        let dirs = Spreading::cos_n(2).unwrap().discretize(24);
        assert_eq!(dirs.len(), 24);
        let sum: f64 = dirs.iter().map(|d| d.1).sum();
        assert!((sum - 1.0).abs() < 1e-14);
        for j in 0..12 {
            assert!((dirs[j].0 + dirs[23 - j].0).abs() < 1e-14);
            assert!((dirs[j].1 - dirs[23 - j].1).abs() < 1e-15);
        }
    }

    #[test]
    fn odd_negative_or_huge_exponents_are_rejected() {
        for n in [-2, 0, 1, 3, 7, 102] {
            let e = Spreading::cos_n(n).unwrap_err().to_string();
            assert!(e.contains("even integer"), "{e}");
        }
    }
}
