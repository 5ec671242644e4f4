//! Data windows for spectral analysis, with scipy's definitions (scipy.signal.windows).
//!
//! - Flat-top: the report's Appendix 1 window, w_i = Σ_k (−1)^k a_k cos(2πki/M) with
//!   a = 0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368 (docs/decisions.md#d-rs-2).
//!   The report's form, with i = 0…n−1 and ω_i = 2πi/n, is the **periodic** (DFT-even) variant,
//!   scipy's `flattop(n, sym=False)`; the symmetric one uses M = n − 1.
//! - Hann: 0.5 − 0.5 cos(2πi/M).
//! - Boxcar: 1.
//!
//! scipy.signal.welch uses the periodic variant (`get_window(..., fftbins=True)`).

use crate::error::{Error, Result};

/// Flat-top coefficients a₀…a₄ (scipy `flattop`, the report's Appendix 1).
pub const FLATTOP: [f64; 5] = [
    0.21557895,
    0.41663158,
    0.277263158,
    0.083578947,
    0.006947368,
];

/// A data window.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Window {
    /// Rectangular.
    Boxcar,
    /// Hann.
    Hann,
    /// Flat-top (the report's Appendix 1).
    Flattop,
}

impl Window {
    /// Parses `boxcar`, `hann` or `flattop`.
    pub fn from_name(s: &str) -> Result<Self> {
        match s {
            "boxcar" => Ok(Window::Boxcar),
            "hann" => Ok(Window::Hann),
            "flattop" => Ok(Window::Flattop),
            _ => Err(Error::parse(format!(
                "unknown window `{s}`: use flattop, hann or boxcar"
            ))),
        }
    }

    /// The window's name.
    pub fn name(&self) -> &'static str {
        match self {
            Window::Boxcar => "boxcar",
            Window::Hann => "hann",
            Window::Flattop => "flattop",
        }
    }

    /// n coefficients; `periodic` for spectral analysis (scipy `sym=False`), else symmetric.
    pub fn coefficients(&self, n: usize, periodic: bool) -> Vec<f64> {
        if n == 0 {
            return Vec::new();
        }
        if n == 1 {
            return vec![1.0];
        }
        let m = if periodic { n as f64 } else { (n - 1) as f64 };
        let cosine_sum = |a: &[f64], i: usize| -> f64 {
            let x = 2.0 * std::f64::consts::PI * i as f64 / m;
            a.iter()
                .enumerate()
                .map(|(k, &ak)| {
                    let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                    s * ak * (k as f64 * x).cos()
                })
                .sum()
        };
        (0..n)
            .map(|i| match self {
                Window::Boxcar => 1.0,
                Window::Hann => cosine_sum(&[0.5, 0.5], i),
                Window::Flattop => cosine_sum(&FLATTOP, i),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flattop_derived_values_of_closed_form_md() {
        let w = Window::Flattop.coefficients(4096, true);
        let mean: f64 = w.iter().sum::<f64>() / w.len() as f64;
        let mean2: f64 = w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64;
        assert!((mean - 0.21557895).abs() < 1e-12, "coherent gain {mean}");
        assert!((mean2 - 0.17522).abs() < 1e-5, "{mean2}");
        // Equivalent noise bandwidth n Σw²/(Σw)² = 3.77 bins.
        assert!((mean2 / (mean * mean) - 3.77).abs() < 0.005);
        assert!((w[0] + 0.000421051).abs() < 1e-9);
        assert!((w[2048] - 1.000000003).abs() < 1e-9);
    }

    #[test]
    fn hann_and_boxcar() {
        let h = Window::Hann.coefficients(8, true);
        assert!(h[0].abs() < 1e-15 && (h[4] - 1.0).abs() < 1e-15);
        let hs = Window::Hann.coefficients(9, false);
        assert!(hs[0].abs() < 1e-15 && hs[8].abs() < 1e-15 && (hs[4] - 1.0).abs() < 1e-15);
        assert_eq!(Window::Boxcar.coefficients(3, true), vec![1.0; 3]);
        assert!(Window::from_name("hamming").is_err());
    }
}
