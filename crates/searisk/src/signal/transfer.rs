//! Transfer functions from records: the H1 estimator with coherence, harmonic fitting of a
//! regular-wave run, moving the measured wave from the probe to amidships, and encounter ↔
//! absolute frequency.
//!
//! - H1(f) = P_xy/P_xx (Bendat & Piersol, *Random Data*, §9.2): unbiased by noise on the
//!   response. Coherence γ² = |P_xy|²/(P_xx P_yy) ∈ [0, 1]. With scipy's csd convention
//!   (conj(X)·Y) the phase of H1 is the response's lead over the wave, as in searisk's RAOs.
//! - Harmonic fit: least squares of x(t) ≈ c + A cos(2πft + φ); A and φ are those of the
//!   convention response = Re{A e^{i(2πft + φ)}}.

use nalgebra::{Matrix3, Vector3};
use num_complex::Complex64;

use super::welch::{csd, WelchOptions};
use crate::error::{require_positive, Error, Result};

/// One frequency of an estimated transfer function.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TransferPoint {
    /// Frequency [Hz].
    pub frequency: f64,
    /// H1 (response per unit wave).
    pub h: Complex64,
    /// Coherence γ² [-].
    pub coherence: f64,
}

/// H1 and coherence from a wave record x and a response record y sampled at `fs` [Hz].
pub fn h1(x: &[f64], y: &[f64], fs: f64, opt: &WelchOptions) -> Result<Vec<TransferPoint>> {
    let pxx = csd(x, x, fs, opt)?;
    let pyy = csd(y, y, fs, opt)?;
    let pxy = csd(x, y, fs, opt)?;
    Ok(pxx
        .frequency
        .iter()
        .zip(pxx.density.iter().zip(&pyy.density).zip(&pxy.density))
        .map(|(&frequency, ((xx, yy), xy))| {
            let (xx, yy) = (xx.re, yy.re);
            let (h, coherence) = if xx > 0.0 && yy > 0.0 {
                (xy / xx, (xy.norm_sqr() / (xx * yy)).min(1.0))
            } else {
                (Complex64::new(0.0, 0.0), 0.0)
            };
            TransferPoint {
                frequency,
                h,
                coherence,
            }
        })
        .collect())
}

/// Least-squares fit of c + a cos ωt + b sin ωt at frequency f [Hz] to x sampled at fs [Hz];
/// returns the complex amplitude A e^{iφ} of Re{A e^{i(ωt + φ)}}.
pub fn harmonic_fit(x: &[f64], fs: f64, f: f64) -> Result<Complex64> {
    let fs = require_positive("sampling frequency", fs, "Hz")?;
    let f = require_positive("harmonic frequency", f, "Hz")?;
    if x.len() < 3 {
        return Err(Error::Inconsistent(
            "a harmonic fit needs at least 3 samples".into(),
        ));
    }
    // Normal equations for the basis [1, cos ωt, sin ωt].
    let w = 2.0 * std::f64::consts::PI * f / fs;
    let mut m = Matrix3::<f64>::zeros();
    let mut r = Vector3::<f64>::zeros();
    for (i, &v) in x.iter().enumerate() {
        let (s, c) = (w * i as f64).sin_cos();
        let b = Vector3::new(1.0, c, s);
        m += b * b.transpose();
        r += b * v;
    }
    let singular = || {
        Error::Inconsistent(format!(
            "harmonic fit at {f} Hz is singular for {} samples at {fs} Hz",
            x.len()
        ))
    };
    if m.determinant().abs() < 1e-9 * m.norm().powi(3) {
        return Err(singular());
    }
    let sol = m.lu().solve(&r).ok_or_else(singular)?;
    // a cos + b sin = A cos(ωt + φ) with a = A cos φ, b = −A sin φ.
    Ok(Complex64::new(sol[1], -sol[2]))
}

/// A transfer function measured against the wave at a ship-fixed probe at x_p [m] from
/// amidships, referred to the wave at amidships: H_0 = H_p·ζ(x_p)/ζ(0) = H_p·e^{−iσkx_p cos β}
/// (the incident wave at x is e^{−iσkx cos β} relative to amidships, docs/decisions.md#d-cf-7),
/// with k the wave number [rad/m] and σ = sgn ϖ.
pub fn refer_to_amidships(
    h_probe: Complex64,
    k: f64,
    x_probe: f64,
    cos_beta: f64,
    sigma: f64,
) -> Complex64 {
    h_probe * Complex64::from_polar(1.0, -sigma * k * x_probe * cos_beta)
}

/// Encounter frequency ϖ = ω − ω²V cos β/g [rad/s] (signed).
pub fn encounter_frequency(omega: f64, speed: f64, cos_beta: f64, g: f64) -> f64 {
    omega - omega * omega * speed * cos_beta / g
}

/// Every wave frequency ω > 0 [rad/s] with |ϖ(ω)| = `abs_omega_e`: one in head and beam seas,
/// up to three in following and quartering seas (two with ϖ > 0 below g/(4V cos β), one with
/// ϖ < 0). Sorted ascending.
pub fn absolute_frequencies(abs_omega_e: f64, speed: f64, cos_beta: f64, g: f64) -> Vec<f64> {
    let a = speed * cos_beta / g;
    let mut roots = Vec::new();
    if a.abs() < 1e-12 {
        roots.push(abs_omega_e);
        return roots;
    }
    // a ω² − ω ± ϖ = 0.
    for we in [abs_omega_e, -abs_omega_e] {
        let disc = 1.0 - 4.0 * a * we;
        if disc < 0.0 {
            continue;
        }
        let sq = disc.sqrt();
        for w in [(1.0 - sq) / (2.0 * a), (1.0 + sq) / (2.0 * a)] {
            if w > 0.0
                && (encounter_frequency(w, speed, cos_beta, g).abs() - abs_omega_e).abs()
                    < 1e-9 * (1.0 + abs_omega_e)
                && !roots.iter().any(|r: &f64| (r - w).abs() < 1e-12)
            {
                roots.push(w);
            }
        }
    }
    roots.sort_by(f64::total_cmp);
    roots
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::window::Window;
    use std::f64::consts::PI;

    #[test]
    fn h1_recovers_a_known_filter() {
        // y = 2x delayed by 3 samples: H = 2 e^{−iω·3Δt}, coherence 1.
        let fs = 10.0;
        let mut state = 12345u64;
        let x: Vec<f64> = (0..8192)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let y: Vec<f64> = (0..x.len())
            .map(|i| if i >= 3 { 2.0 * x[i - 3] } else { 0.0 })
            .collect();
        let opt = WelchOptions {
            window: Window::Hann,
            nperseg: 256,
            noverlap: None,
        };
        let t = h1(&x, &y, fs, &opt).unwrap();
        for p in &t[5..100] {
            let expect = Complex64::from_polar(2.0, -2.0 * PI * p.frequency * 3.0 / fs);
            assert!((p.h - expect).norm() < 0.03, "{p:?}");
            assert!(p.coherence > 0.99);
        }
    }

    #[test]
    fn harmonic_fit_returns_amplitude_and_phase() {
        let (fs, f) = (20.0, 0.37);
        let x: Vec<f64> = (0..4000)
            .map(|i| 0.3 + 1.7 * (2.0 * PI * f * i as f64 / fs + 0.6).cos())
            .collect();
        let z = harmonic_fit(&x, fs, f).unwrap();
        assert!((z.norm() - 1.7).abs() < 1e-9 && (z.arg() - 0.6).abs() < 1e-9);
        assert!(harmonic_fit(&x[..2], fs, f).is_err());
    }

    #[test]
    fn encounter_roots_and_probe_shift() {
        let g = 9.81;
        // Head seas: one root.
        let r = absolute_frequencies(1.2, 10.0, -1.0, g);
        assert_eq!(r.len(), 1);
        assert!((encounter_frequency(r[0], 10.0, -1.0, g) - 1.2).abs() < 1e-9);
        // Following seas at 10 m/s: ϖ = 0.1 has three roots (two ϖ > 0, one ϖ < 0).
        let r = absolute_frequencies(0.1, 10.0, 1.0, g);
        assert_eq!(r.len(), 3, "{r:?}");
        for w in &r {
            assert!((encounter_frequency(*w, 10.0, 1.0, g).abs() - 0.1).abs() < 1e-9);
        }
        assert_eq!(absolute_frequencies(0.7, 0.0, 1.0, g), vec![0.7]);
        // The probe shift is a pure phase, and undoes itself.
        let h = Complex64::new(0.3, -0.8);
        let m = refer_to_amidships(h, 0.05, 20.0, -1.0, 1.0);
        assert!((m.norm() - h.norm()).abs() < 1e-15);
        assert!((refer_to_amidships(m, 0.05, -20.0, -1.0, 1.0) - h).norm() < 1e-15);
    }
}
