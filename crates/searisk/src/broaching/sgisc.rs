//! IMO second-generation intact stability criteria, surf-riding/broaching, Level 2
//! (docs/decisions.md#d-br-5): C = Σ_{H_s,T_z} W(H_s, T_z) Σ_i Σ_j w_ij C2_ij ≤ R_SR = 0.005.
//!
//! - W(H_s, T_z): a validated scatter diagram ([`Scatter`]); IMO MSC.1/Circ.1652 uses the IACS
//!   Rec. 34 North Atlantic table, built in as
//!   [`builtin("iacs-north-atlantic")`](crate::waves::scatter::builtin).
//! - Local-wave grid: r = λ/L on 1.0…3.0 (Δr = 0.025, 80 cells), s = H/λ on 0.03…0.15
//!   (Δs = 0.0012, 100 cells). **Decision:** the nodes are the cell mid-points (the Circular's
//!   choice is [to verify]), so the cells tile the stated ranges exactly.
//! - C2_ij = 1 when the ship's Froude number exceeds Fn_cr(r_i, s_j) (Melnikov,
//!   docs/decisions.md#d-br-4).
//! - w_ij = p(R, τ)·Lτ/(√2 H_s)·Δs Δr from the Longuet-Higgins (1983) joint density of wave
//!   height and period, p(R, τ) = 𝓛(ν)(2/(√π ν))(R²/τ²) exp{−R²[1 + (1 − 1/τ)²/ν²]},
//!   𝓛(ν) = 2/(1 + (1 + ν²)^{−½}), with R = √2 H/H_s, τ = √(2πλ/g)/T₀₁, T₀₁ = 1.086 T_z and
//!   ν = 0.425 [to verify]. The grid sum is not renormalised.

use rayon::prelude::*;

use crate::error::Result;
use crate::waves::Scatter;

/// R_SR of the criterion.
pub const R_SR: f64 = 0.005;
/// Spectral bandwidth ν of the ITTC spectrum in the weights.
pub const NU: f64 = 0.425;

/// The (r, s) grid: (r_i, s_j) cell mid-points and cell sizes.
pub fn grid() -> (Vec<f64>, Vec<f64>, f64, f64) {
    let (dr, ds) = (0.025, 0.0012);
    let r = (0..80).map(|i| 1.0 + (i as f64 + 0.5) * dr).collect();
    let s = (0..100).map(|j| 0.03 + (j as f64 + 0.5) * ds).collect();
    (r, s, dr, ds)
}

/// The Longuet-Higgins (1983) joint density of normalised height R and period τ.
pub fn longuet_higgins(r: f64, tau: f64, nu: f64) -> f64 {
    if r <= 0.0 || tau <= 0.0 {
        return 0.0;
    }
    let e = density_exponent(tau, nu);
    density_prefactor(nu) * r * r / (tau * tau) * (-r * r * e).exp()
}

/// 𝓛(ν)·2/(√π ν): the constant factor of [`longuet_higgins`].
fn density_prefactor(nu: f64) -> f64 {
    let l = 2.0 / (1.0 + 1.0 / (1.0 + nu * nu).sqrt());
    l * 2.0 / (std::f64::consts::PI.sqrt() * nu)
}

/// 1 + (1 − 1/τ)²/ν²: the exponent of [`longuet_higgins`] per R².
fn density_exponent(tau: f64, nu: f64) -> f64 {
    1.0 + (1.0 - 1.0 / tau).powi(2) / (nu * nu)
}

/// τ = √(2πλ/g)/T₀₁ with T₀₁ = 1.086 T_z.
fn period_ratio(lambda: f64, tz: f64, g: f64) -> f64 {
    (2.0 * std::f64::consts::PI * lambda / g).sqrt() / (1.086 * tz)
}

/// Weight w_ij of the local wave (s, r) of cell size `(Δs, Δr)` in the sea state (H_s, T_z) for
/// ship length L [m].
pub fn weight(s: f64, r: f64, hs: f64, tz: f64, length: f64, g: f64, (ds, dr): (f64, f64)) -> f64 {
    let lambda = r * length;
    let big_r = std::f64::consts::SQRT_2 * s * lambda / hs;
    let tau = period_ratio(lambda, tz, g);
    longuet_higgins(big_r, tau, NU) * length * tau / (std::f64::consts::SQRT_2 * hs) * ds * dr
}

/// [`weight`] of every cell of the grid for one sea state, in grid order (r outer, s inner),
/// with what depends on r, H_s and T_z only (λ, τ, the exponent) computed once per r: the same
/// operations in the same order, so the same values to the bit.
fn sea_state_weights(hs: f64, tz: f64, length: f64, g: f64) -> Vec<f64> {
    let (r, s, dr, ds) = grid();
    let pre = density_prefactor(NU);
    let mut out = Vec::with_capacity(r.len() * s.len());
    for &ri in &r {
        let lambda = ri * length;
        let tau = period_ratio(lambda, tz, g);
        let e = density_exponent(tau, NU);
        for &sj in &s {
            let big_r = std::f64::consts::SQRT_2 * sj * lambda / hs;
            let density = if big_r <= 0.0 || tau <= 0.0 {
                0.0
            } else {
                pre * big_r * big_r / (tau * tau) * (-big_r * big_r * e).exp()
            };
            out.push(density * length * tau / (std::f64::consts::SQRT_2 * hs) * ds * dr);
        }
    }
    out
}

/// The Level 2 result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Level2 {
    /// C.
    pub c: f64,
    /// C ≤ R_SR.
    pub pass: bool,
    /// Fn_cr on the grid: `fn_cr[i][j]` for r_i, s_j.
    pub fn_cr: Vec<Vec<f64>>,
}

/// Fn_cr(r_i, s_j) on the Level 2 grid ([`grid`]): `fn_cr[i][j]`.
pub fn critical_grid(mut critical: impl FnMut(f64, f64) -> Result<f64>) -> Result<Vec<Vec<f64>>> {
    let (r, s, _, _) = grid();
    r.iter()
        .map(|&ri| {
            s.iter()
                .map(|&sj| critical(ri, sj))
                .collect::<Result<Vec<_>>>()
        })
        .collect()
}

/// C for a ship of length L [m] at Froude number `froude`, with Fn_cr(r, s) from `critical`
/// and the scatter diagram `sea` (W: its probabilities).
pub fn level2(
    froude: f64,
    length: f64,
    g: f64,
    sea: &Scatter,
    critical: impl FnMut(f64, f64) -> Result<f64>,
) -> Result<Level2> {
    level2_on_grid(froude, length, g, sea, critical_grid(critical)?)
}

/// The inner sum of C for one sea state (H_s, T_z): the probability that a local wave of the
/// grid captures the ship at Froude number `froude`, Σ w_ij·[Fn > Fn_cr(r_i, s_j)].
pub fn sea_state_probability(
    froude: f64,
    length: f64,
    g: f64,
    hs: f64,
    tz: f64,
    fn_cr: &[Vec<f64>],
) -> f64 {
    let (r, s, dr, ds) = grid();
    let mut inner = 0.0;
    for (i, &ri) in r.iter().enumerate() {
        for (j, &sj) in s.iter().enumerate() {
            if froude > fn_cr[i][j] {
                inner += weight(sj, ri, hs, tz, length, g, (ds, dr));
            }
        }
    }
    inner
}

/// The local-wave weights w_ij of a set of sea states for one ship length, in grid order, so
/// that [`sea_state_probability`] at many Froude numbers costs one pass over stored weights.
/// They do not depend on the ship otherwise, so a design sweep computes them once for every
/// variant.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct LocalWaveWeights {
    length: f64,
    cells: std::collections::HashMap<(u64, u64), Vec<f64>>,
}

impl LocalWaveWeights {
    /// The weights of the sea states (H_s, T_z) for ship length L [m].
    pub fn new(length: f64, g: f64, seas: &[(f64, f64)]) -> Self {
        let mut distinct: Vec<(f64, f64)> = Vec::new();
        let mut seen = std::collections::HashSet::new();
        for &(hs, tz) in seas {
            if seen.insert((hs.to_bits(), tz.to_bits())) {
                distinct.push((hs, tz));
            }
        }
        let cells = distinct
            .par_iter()
            .map(|&(hs, tz)| {
                (
                    (hs.to_bits(), tz.to_bits()),
                    sea_state_weights(hs, tz, length, g),
                )
            })
            .collect();
        LocalWaveWeights { length, cells }
    }

    /// Whether the weights are for ship length L and hold every sea state of `seas`.
    pub fn covers(&self, length: f64, seas: &[(f64, f64)]) -> bool {
        length == self.length
            && seas
                .iter()
                .all(|(hs, tz)| self.cells.contains_key(&(hs.to_bits(), tz.to_bits())))
    }

    /// [`sea_state_probability`] from the stored weights, if this sea state and length are
    /// stored.
    pub fn probability(
        &self,
        length: f64,
        hs: f64,
        tz: f64,
        froude: f64,
        fn_cr: &[Vec<f64>],
    ) -> Option<f64> {
        if length != self.length {
            return None;
        }
        let w = self.cells.get(&(hs.to_bits(), tz.to_bits()))?;
        Some(
            fn_cr
                .iter()
                .flatten()
                .zip(w)
                .filter(|(f, _)| froude > **f)
                .map(|(_, w)| w)
                .sum(),
        )
    }
}

/// As [`level2`], with Fn_cr already on the grid ([`critical_grid`]).
pub fn level2_on_grid(
    froude: f64,
    length: f64,
    g: f64,
    sea: &Scatter,
    fn_cr: Vec<Vec<f64>>,
) -> Result<Level2> {
    let mut c = 0.0;
    for cell in sea {
        c += cell.probability * sea_state_probability(froude, length, g, cell.hs, cell.tz, &fn_cr);
    }
    Ok(Level2 {
        c,
        pass: c <= R_SR,
        fn_cr,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::scatter::RawCell;

    #[test]
    fn stored_weights_give_the_direct_sum() {
        // A synthetic Fn_cr surface falling with steepness and rising with length.
        let (r, s, _, _) = grid();
        let fn_cr: Vec<Vec<f64>> = r
            .iter()
            .map(|ri| {
                s.iter()
                    .map(|sj| (ri / (2.0 * std::f64::consts::PI)).sqrt() - sj)
                    .collect()
            })
            .collect();
        let table = LocalWaveWeights::new(60.0, 9.81, &[(3.0, 6.5)]);
        assert_eq!(table.probability(61.0, 3.0, 6.5, 0.3, &fn_cr), None);
        assert!(table.covers(60.0, &[(3.0, 6.5)]));
        assert!(!table.covers(60.0, &[(3.0, 6.5), (2.0, 5.5)]) && !table.covers(61.0, &[]));
        // The stored weights are `weight` to the bit.
        let (r, s, dr, ds) = grid();
        let w = sea_state_weights(3.0, 6.5, 60.0, 9.81);
        for (i, ri) in r.iter().enumerate() {
            for (j, sj) in s.iter().enumerate() {
                let direct = weight(*sj, *ri, 3.0, 6.5, 60.0, 9.81, (ds, dr));
                assert_eq!(w[i * s.len() + j].to_bits(), direct.to_bits());
            }
        }
        for f in [0.0, 0.2, 0.3, 0.35, 0.45, 0.8] {
            let d = sea_state_probability(f, 60.0, 9.81, 3.0, 6.5, &fn_cr);
            let q = table.probability(60.0, 3.0, 6.5, f, &fn_cr).unwrap();
            assert!((q - d).abs() <= 1e-12 * d.max(1e-300), "{f}: {q} vs {d}");
        }
    }

    #[test]
    fn huge_scatter_weights_give_the_c_of_the_normalised_diagram() {
        // The 1e308 reproduction: with a sum taken before scaling, weights of 1e308 made the
        // total infinite, every W zero and C = 0, "pass".
        let (r, s, _, _) = grid();
        let fn_cr: Vec<Vec<f64>> = r
            .iter()
            .map(|ri| s.iter().map(|sj| 0.2 * ri.sqrt() + sj).collect())
            .collect();
        let seas = [(1.5, 6.5, 0.5), (3.5, 8.5, 0.3), (5.5, 9.5, 0.2)];
        let c = |scale: f64| {
            let d = Scatter::new(
                "t",
                seas.iter().map(|&(hs_m, tz_s, p)| RawCell {
                    hs_m,
                    tz_s,
                    weight: p / 0.5 * scale,
                }),
            )
            .unwrap();
            level2_on_grid(0.35, 60.0, 9.81, &d, fn_cr.clone()).unwrap()
        };
        // Weights p/0.5 × scale: 1e308, 6e307 and 4e307 for scale 1e308 (plain sum 2e308 = ∞).
        let one = c(0.5);
        assert!(one.c > 0.0 && !one.pass, "{}", one.c);
        for scale in [1e308, f64::MAX] {
            let big = c(scale);
            assert!(
                (big.c - one.c).abs() <= 1e-12 * one.c,
                "{} vs {}",
                big.c,
                one.c
            );
            assert_eq!(big.pass, one.pass);
        }
    }

    #[test]
    fn the_joint_density_integrates_to_one() {
        // τ ∈ (0, 1) directly and τ ∈ (1, ∞) through u = 1/τ (the density falls only as τ⁻²).
        let (n, m) = (800, 800);
        let hr = 6.0 / n as f64;
        let h = 1.0 / m as f64;
        let mut sum = 0.0;
        for i in 0..n {
            let r = (i as f64 + 0.5) * hr;
            for j in 0..m {
                let x = (j as f64 + 0.5) * h;
                sum += (longuet_higgins(r, x, NU) + longuet_higgins(r, 1.0 / x, NU) / (x * x))
                    * hr
                    * h;
            }
        }
        assert!((sum - 1.0).abs() < 2e-3, "{sum}");
    }

    #[test]
    fn weights_over_the_whole_plane_are_the_density_and_the_grid_holds_part_of_it() {
        // Changing variables (s, r) → (R, τ) keeps the mass: the weights summed over a wide
        // (s, r) plane equal the density integrated over the image of that plane in (R, τ).
        let (l, g, hs, tz) = (50.0, 9.81, 3.0, 7.0);
        let (nr, ns, rmax, smax) = (1200, 600, 12.0, 0.3);
        let (dr, ds) = (rmax / nr as f64, smax / ns as f64);
        let mut wide = 0.0;
        for i in 0..nr {
            for j in 0..ns {
                wide += weight(
                    (j as f64 + 0.5) * ds,
                    (i as f64 + 0.5) * dr,
                    hs,
                    tz,
                    l,
                    g,
                    (ds, dr),
                );
            }
        }
        let t01 = 1.086 * tz;
        let tau_max = (2.0 * std::f64::consts::PI * rmax * l / g).sqrt() / t01;
        let (nt, nq) = (2000, 2000);
        let ht = tau_max / nt as f64;
        let mut image = 0.0;
        for i in 0..nt {
            let tau = (i as f64 + 0.5) * ht;
            let r = g * (tau * t01).powi(2) / (2.0 * std::f64::consts::PI * l);
            let r_max = std::f64::consts::SQRT_2 * smax * r * l / hs;
            let hq = r_max / nq as f64;
            for j in 0..nq {
                image += longuet_higgins((j as f64 + 0.5) * hq, tau, NU) * hq * ht;
            }
        }
        assert!((wide / image - 1.0).abs() < 5e-3, "{wide} vs {image}");
        assert!(wide > 0.5 && wide < 1.0);
        let one = Scatter::new(
            "t",
            [RawCell {
                hs_m: hs,
                tz_s: tz,
                weight: 1.0,
            }],
        )
        .unwrap();
        let always = level2(1.0, l, g, &one, |_, _| Ok(0.0)).unwrap();
        assert!(always.c > 0.0 && always.c < wide);
        let never = level2(0.1, l, g, &one, |_, _| Ok(0.5)).unwrap();
        assert_eq!(never.c, 0.0);
        assert!(never.pass && !always.pass || always.c <= R_SR);
    }
}
