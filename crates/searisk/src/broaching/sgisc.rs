//! IMO second-generation intact stability criteria, surf-riding/broaching, Level 2
//! (docs/decisions.md#d-br-5): C = Σ_{H_s,T_z} W(H_s, T_z) Σ_i Σ_j w_ij C2_ij ≤ R_SR = 0.005.
//!
//! - C, as the Circular writes it: C2_ij = 1 when Fn > Fn_cr(r_i, s_j) (one-sided). The verdict
//!   is on this C.
//! - C_two_sided: C2_ij = 1 only in the capture band Fn_cr < Fn < Fn_wb (wave blocking, Maki et
//!   al. 2014), reported beside it. For a ship slower than every wave of the grid they are equal.
//! - R_SR is a screening level for C, a long-term probability per encountered local wave of
//!   being in the surf-riding zone; it is not an event rate.
//!
//! - W(H_s, T_z): a validated scatter diagram ([`Scatter`]); IMO MSC.1/Circ.1652 uses the IACS
//!   Rec. 34 North Atlantic table, built in as
//!   [`builtin("iacs-north-atlantic")`](crate::waves::scatter::builtin).
//! - Local-wave grid: r = λ/L on 1.0…3.0 (Δr = 0.025, 80 cells), s = H/λ on 0.03…0.15
//!   (Δs = 0.0012, 100 cells). **Decision:** the nodes are the cell mid-points (the Circular's
//!   choice is [to verify]), so the cells tile the stated ranges exactly.
//! - C2_ij = 1 when the ship's Froude number lies in the band Fn_cr(r_i, s_j) < Fn <
//!   Fn_wb(r_i, s_j) ([`Band`]: Melnikov's thresholds on both branches, docs/decisions.md#d-br-4;
//!   a ship faster than the wave is captured only below the wave-blocking threshold).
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

/// The band of Froude numbers (along the wave direction) in which one local wave captures the
/// ship: above the surf-riding threshold Fn_cr and below the wave-blocking threshold Fn_wb
/// (Maki et al. 2014; issue 18, finding 1). A ship slower than Fn_cr is overtaken, one faster
/// than Fn_wb overtakes the wave.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Band {
    /// Fn_cr: Melnikov's threshold on the overtaken branch.
    pub fn_cr: f64,
    /// Fn_wb: Melnikov's threshold on the overtaking branch (wave blocking).
    pub fn_wb: f64,
}

impl Band {
    /// Whether a ship at Froude number `froude_along` (of its speed along the wave direction)
    /// is captured: Fn_cr < Fn < Fn_wb.
    pub fn captures(&self, froude_along: f64) -> bool {
        froude_along > self.fn_cr && froude_along < self.fn_wb
    }

    /// Whether the ship exceeds the surf-riding threshold, Fn > Fn_cr: the Circular's C2_ij = 1
    /// (MSC.1/Circ.1652, Level 2), one-sided.
    pub fn exceeds_threshold(&self, froude_along: f64) -> bool {
        froude_along > self.fn_cr
    }
}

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

impl Default for WaveShape {
    fn default() -> Self {
        WaveShape::CIRCULAR
    }
}

/// The wave-shape parameters of the Longuet-Higgins weights: the spectral bandwidth
/// ν = √(m₀m₂/m₁² − 1) and T₀₁/T_z = √(m₀m₂)/m₁ (T₀₁ = 2πm₀/m₁, T_z = 2π√(m₀/m₂)).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WaveShape {
    /// ν.
    pub nu: f64,
    /// T₀₁/T_z.
    pub t01_over_tz: f64,
}

impl WaveShape {
    /// The Circular's values for its ITTC (Pierson–Moskowitz) spectrum: ν 0.425, T₀₁ = 1.086 T_z
    /// ([to verify] against MSC.1/Circ.1652), used by the Level 2 criterion.
    pub const CIRCULAR: WaveShape = WaveShape {
        nu: NU,
        t01_over_tz: 1.086,
    };

    /// ν and T₀₁/T_z of a JONSWAP spectrum of peak enhancement γ, from its moments m₀, m₁, m₂
    /// (midpoint rule to 50 ω_p, where the ω⁻⁵ tail leaves m₂ short by 2·10⁻⁴; issue 18,
    /// finding 7: the risk profile's seas are JONSWAP, not Pierson–Moskowitz). γ = 1 (PM) gives
    /// the Circular's ν 0.425 and T₀₁/T_z 1.086; γ = 3.3 gives ν ≈ 0.39, T₀₁/T_z ≈ 1.07.
    pub fn jonswap(gamma: f64) -> Result<WaveShape> {
        let sp =
            crate::waves::Spectrum::jonswap(1.0, crate::waves::spectrum::Period::Peak(1.0), gamma)?;
        let wp = 2.0 * std::f64::consts::PI;
        let n = 200_000;
        let (mut m0, mut m1, mut m2) = (0.0, 0.0, 0.0);
        let top = 50.0 * wp;
        for i in 0..n {
            let w = (i as f64 + 0.5) * top / n as f64;
            let d = sp.density(w) * top / n as f64;
            m0 += d;
            m1 += w * d;
            m2 += w * w * d;
        }
        Ok(WaveShape {
            nu: (m0 * m2 / (m1 * m1) - 1.0).sqrt(),
            t01_over_tz: (m0 * m2).sqrt() / m1,
        })
    }
}

/// τ = √(2πλ/g)/T₀₁ with T₀₁ = (T₀₁/T_z)·T_z.
fn period_ratio(lambda: f64, tz: f64, g: f64, shape: WaveShape) -> f64 {
    (2.0 * std::f64::consts::PI * lambda / g).sqrt() / (shape.t01_over_tz * tz)
}

/// Weight w_ij of the local wave (s, r) of cell size `(Δs, Δr)` in the sea state (H_s, T_z) for
/// ship length L [m], with the Circular's wave shape.
pub fn weight(s: f64, r: f64, hs: f64, tz: f64, length: f64, g: f64, cells: (f64, f64)) -> f64 {
    weight_shaped(s, r, hs, tz, length, g, cells, WaveShape::CIRCULAR)
}

/// [`weight`] with the wave shape `shape` (ν, T₀₁/T_z).
#[allow(clippy::too_many_arguments)]
pub fn weight_shaped(
    s: f64,
    r: f64,
    hs: f64,
    tz: f64,
    length: f64,
    g: f64,
    (ds, dr): (f64, f64),
    shape: WaveShape,
) -> f64 {
    let lambda = r * length;
    let big_r = std::f64::consts::SQRT_2 * s * lambda / hs;
    let tau = period_ratio(lambda, tz, g, shape);
    longuet_higgins(big_r, tau, shape.nu) * length * tau / (std::f64::consts::SQRT_2 * hs) * ds * dr
}

/// [`weight`] of every cell of the grid for one sea state, in grid order (r outer, s inner),
/// with what depends on r, H_s and T_z only (λ, τ, the exponent) computed once per r: the same
/// operations in the same order, so the same values to the bit.
fn sea_state_weights(hs: f64, tz: f64, length: f64, g: f64, shape: WaveShape) -> Vec<f64> {
    let (r, s, dr, ds) = grid();
    let pre = density_prefactor(shape.nu);
    let mut out = Vec::with_capacity(r.len() * s.len());
    for &ri in &r {
        let lambda = ri * length;
        let tau = period_ratio(lambda, tz, g, shape);
        let e = density_exponent(tau, shape.nu);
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
    /// C as the Circular writes it: C2_ij = 1 when Fn > Fn_cr (one-sided).
    pub c: f64,
    /// C with C2_ij = 1 only in the capture band Fn_cr < Fn < Fn_wb (wave blocking).
    pub c_two_sided: f64,
    /// C ≤ R_SR (the Circular's, one-sided C).
    pub pass: bool,
    /// The capture band on the grid: `bands[i][j]` for r_i, s_j.
    pub bands: Vec<Vec<Band>>,
}

/// A value per cell of the Level 2 grid ([`grid`]), `out[i][j]` for r_i, s_j: the capture
/// [`Band`]s, or anything else computed per local wave.
pub fn critical_grid<T>(mut critical: impl FnMut(f64, f64) -> Result<T>) -> Result<Vec<Vec<T>>> {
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
    critical: impl FnMut(f64, f64) -> Result<Band>,
) -> Result<Level2> {
    level2_on_grid(froude, length, g, sea, critical_grid(critical)?)
}

/// The inner sum of C for one sea state (H_s, T_z): the probability that a local wave of the
/// grid captures the ship at Froude number `froude`, Σ w_ij·[Fn_cr < Fn < Fn_wb](r_i, s_j).
pub fn sea_state_probability(
    froude: f64,
    length: f64,
    g: f64,
    hs: f64,
    tz: f64,
    bands: &[Vec<Band>],
) -> f64 {
    sea_state_sums(froude, length, g, hs, tz, bands).1
}

/// The inner sums of C for one sea state: (one-sided Σ w_ij·[Fn > Fn_cr], two-sided
/// Σ w_ij·[Fn_cr < Fn < Fn_wb]).
fn sea_state_sums(
    froude: f64,
    length: f64,
    g: f64,
    hs: f64,
    tz: f64,
    bands: &[Vec<Band>],
) -> (f64, f64) {
    let (r, s, dr, ds) = grid();
    let (mut one, mut two) = (0.0, 0.0);
    for (i, &ri) in r.iter().enumerate() {
        for (j, &sj) in s.iter().enumerate() {
            let b = bands[i][j];
            if b.exceeds_threshold(froude) {
                let w = weight(sj, ri, hs, tz, length, g, (ds, dr));
                one += w;
                if b.captures(froude) {
                    two += w;
                }
            }
        }
    }
    (one, two)
}

/// The local-wave weights w_ij of a set of sea states for one ship length, in grid order, so
/// that [`sea_state_probability`] at many Froude numbers costs one pass over stored weights.
/// They do not depend on the ship otherwise, so a design sweep computes them once for every
/// variant.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct LocalWaveWeights {
    length: f64,
    shape: WaveShape,
    cells: std::collections::HashMap<(u64, u64), Vec<f64>>,
}

impl LocalWaveWeights {
    /// The weights of the sea states (H_s, T_z) for ship length L [m], with the Circular's
    /// wave shape ([`WaveShape::CIRCULAR`]).
    pub fn new(length: f64, g: f64, seas: &[(f64, f64)]) -> Self {
        Self::with_shape(length, g, seas, WaveShape::CIRCULAR)
    }

    /// [`LocalWaveWeights::new`] with the bandwidth ν and T₀₁/T_z of `shape` (those of the
    /// spectrum the sea states are meant to have, [`WaveShape::jonswap`]).
    pub fn with_shape(length: f64, g: f64, seas: &[(f64, f64)], shape: WaveShape) -> Self {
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
                    sea_state_weights(hs, tz, length, g, shape),
                )
            })
            .collect();
        LocalWaveWeights {
            length,
            shape,
            cells,
        }
    }

    /// Whether the weights are for ship length L and the wave shape `shape` and hold every sea
    /// state of `seas`.
    pub fn covers(&self, length: f64, shape: WaveShape, seas: &[(f64, f64)]) -> bool {
        length == self.length
            && shape == self.shape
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
        bands: &[Vec<Band>],
    ) -> Option<f64> {
        let w = self.weights(length, hs, tz)?;
        Some(
            bands
                .iter()
                .flatten()
                .zip(w)
                .filter(|(b, _)| b.captures(froude))
                .map(|(_, w)| w)
                .sum(),
        )
    }

    /// The stored weights w_ij of one sea state, in grid order (r outer, s inner), if stored.
    pub fn weights(&self, length: f64, hs: f64, tz: f64) -> Option<&[f64]> {
        if length != self.length {
            return None;
        }
        self.cells
            .get(&(hs.to_bits(), tz.to_bits()))
            .map(Vec::as_slice)
    }

    /// The wave shape the weights were made with.
    pub fn shape(&self) -> WaveShape {
        self.shape
    }
}

/// As [`level2`], with the bands already on the grid ([`critical_grid`]).
pub fn level2_on_grid(
    froude: f64,
    length: f64,
    g: f64,
    sea: &Scatter,
    bands: Vec<Vec<Band>>,
) -> Result<Level2> {
    let (mut c, mut c_two_sided) = (0.0, 0.0);
    for cell in sea {
        let (one, two) = sea_state_sums(froude, length, g, cell.hs, cell.tz, &bands);
        c += cell.probability * one;
        c_two_sided += cell.probability * two;
    }
    Ok(Level2 {
        c,
        c_two_sided,
        pass: c <= R_SR,
        bands,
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
        let fn_cr: Vec<Vec<Band>> = r
            .iter()
            .map(|ri| {
                s.iter()
                    .map(|sj| Band {
                        fn_cr: (ri / (2.0 * std::f64::consts::PI)).sqrt() - sj,
                        fn_wb: (ri / (2.0 * std::f64::consts::PI)).sqrt() + 0.3 * sj,
                    })
                    .collect()
            })
            .collect();
        let table = LocalWaveWeights::new(60.0, 9.81, &[(3.0, 6.5)]);
        assert_eq!(table.probability(61.0, 3.0, 6.5, 0.3, &fn_cr), None);
        let c = WaveShape::CIRCULAR;
        assert!(table.covers(60.0, c, &[(3.0, 6.5)]));
        assert!(!table.covers(60.0, c, &[(3.0, 6.5), (2.0, 5.5)]) && !table.covers(61.0, c, &[]));
        let jonswap = WaveShape::jonswap(3.3).unwrap();
        assert!(!table.covers(60.0, jonswap, &[(3.0, 6.5)]));
        // The stored weights are `weight` to the bit.
        let (r, s, dr, ds) = grid();
        let w = sea_state_weights(3.0, 6.5, 60.0, 9.81, WaveShape::CIRCULAR);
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
        let fn_cr: Vec<Vec<Band>> = r
            .iter()
            .map(|ri| {
                s.iter()
                    .map(|sj| Band {
                        fn_cr: 0.2 * ri.sqrt() + sj,
                        fn_wb: 10.0,
                    })
                    .collect()
            })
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
        let band = |fn_cr: f64| Ok(Band { fn_cr, fn_wb: 10.0 });
        let always = level2(1.0, l, g, &one, |_, _| band(0.0)).unwrap();
        assert!(always.c > 0.0 && always.c < wide);
        let never = level2(0.1, l, g, &one, |_, _| band(0.5)).unwrap();
        assert_eq!(never.c, 0.0);
        assert!(never.pass && !always.pass || always.c <= R_SR);
    }

    /// Issue 18, finding 7: ν and T₀₁/T_z from the spectrum. Pierson–Moskowitz (γ = 1) gives
    /// the Circular's 0.425 and 1.086; JONSWAP γ 3.3 a narrower spectrum, ν ≈ 0.39 and
    /// T₀₁/T_z ≈ 1.07 (the values the issue quotes).
    #[test]
    fn wave_shape_from_the_spectrum_not_pierson_moskowitz() {
        let pm = WaveShape::jonswap(1.0).unwrap();
        assert!((pm.nu - 0.425).abs() < 0.003, "{pm:?}");
        assert!((pm.t01_over_tz - 1.086).abs() < 0.002, "{pm:?}");
        let j = WaveShape::jonswap(3.3).unwrap();
        assert!((j.nu - 0.39).abs() < 0.01 && j.nu < pm.nu, "{j:?}");
        assert!((j.t01_over_tz - 1.07).abs() < 0.01, "{j:?}");
    }

    /// Issue 18, finding 1 and issue 24, item 5: the band is two-sided; a ship faster than the
    /// wave-blocking threshold is not captured, and `c_two_sided` counts only the band, while
    /// the Circular's `c` counts every Fn > Fn_cr.
    #[test]
    fn surf_riding_is_two_sided_between_fn_cr_and_fn_wb() {
        let b = Band {
            fn_cr: 0.40,
            fn_wb: 0.55,
        };
        assert!(!b.captures(0.39) && b.captures(0.41) && b.captures(0.54) && !b.captures(0.56));
        let one = Scatter::new(
            "t",
            [RawCell {
                hs_m: 3.0,
                tz_s: 7.0,
                weight: 1.0,
            }],
        )
        .unwrap();
        let one_sided = level2(0.6, 50.0, 9.81, &one, |_, _| {
            Ok(Band {
                fn_cr: 0.4,
                fn_wb: 10.0,
            })
        })
        .unwrap();
        let two_sided = level2(0.6, 50.0, 9.81, &one, |_, _| Ok(b)).unwrap();
        assert!(one_sided.c > 0.0 && two_sided.c_two_sided == 0.0);
        // The Circular's C does not see the upper threshold: the same for both bands.
        assert_eq!(one_sided.c, two_sided.c);
        assert_eq!(one_sided.c, one_sided.c_two_sided);
        assert!(!two_sided.pass);
        // Inside the band the two agree; below Fn_cr both are zero.
        let inside = level2(0.5, 50.0, 9.81, &one, |_, _| Ok(b)).unwrap();
        assert!(inside.c > 0.0 && inside.c == inside.c_two_sided);
        let below = level2(0.3, 50.0, 9.81, &one, |_, _| Ok(b)).unwrap();
        assert!(below.c == 0.0 && below.c_two_sided == 0.0 && below.pass);
    }
}
