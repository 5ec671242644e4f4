//! ISO 2631-1:1997 frequency weightings (Annex A, realised as in ISO 8041) and W_b of BS 6841,
//! as complex frequency responses (docs/decisions.md#d-cr-1).
//!
//! Each weighting is H_h·H_l·H_t·H_s in p = i2πf: a second-order Butterworth high pass at f₁
//! and low pass at f₂ (Q = 1/√2), the acceleration–velocity transition (f₃, f₄, Q₄) and the
//! upward step (f₅, Q₅, f₆, Q₆). A spectral prediction applies |W(|ϖ|/2π)| at the encounter
//! frequency in hertz.

use num_complex::Complex64;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// A frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Weighting {
    /// W_k: vertical (z) acceleration, seated, standing, recumbent (health, comfort).
    Wk,
    /// W_d: horizontal (x, y) acceleration.
    Wd,
    /// W_f: motion sickness (vertical), 0.1–0.5 Hz.
    Wf,
    /// W_c: seat back (x).
    Wc,
    /// W_e: rotational acceleration.
    We,
    /// W_b of BS 6841 (vertical, rail passengers); without the ISO 2631-4 gain [to verify].
    Wb,
}

/// Constants f₁…f₆ [Hz] and Q₄, Q₅, Q₆; `None` where a factor is absent (gain 1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Constants {
    /// High-pass band limit f₁ [Hz].
    pub f1: f64,
    /// Low-pass band limit f₂ [Hz].
    pub f2: f64,
    /// Transition numerator corner f₃ [Hz] (`None`: ∞).
    pub f3: Option<f64>,
    /// Transition corner f₄ [Hz].
    pub f4: f64,
    /// Transition quality Q₄.
    pub q4: f64,
    /// Upward step (f₅, Q₅, f₆, Q₆).
    pub step: Option<(f64, f64, f64, f64)>,
}

impl Weighting {
    /// Parses `wk`, `wd`, `wf`, `wc`, `we`, `wb`.
    pub fn from_name(s: &str) -> Option<Self> {
        Some(match s.to_ascii_lowercase().as_str() {
            "wk" => Weighting::Wk,
            "wd" => Weighting::Wd,
            "wf" => Weighting::Wf,
            "wc" => Weighting::Wc,
            "we" => Weighting::We,
            "wb" => Weighting::Wb,
            _ => return None,
        })
    }

    /// The weighting's corner frequencies and quality factors (docs/decisions.md#d-cr-1 table).
    pub fn corners(&self) -> Constants {
        let c = |f1, f2, f3, f4, q4, step| Constants {
            f1,
            f2,
            f3,
            f4,
            q4,
            step,
        };
        match self {
            Weighting::Wk => c(
                0.4,
                100.0,
                Some(12.5),
                12.5,
                0.63,
                Some((2.37, 0.91, 3.35, 0.91)),
            ),
            Weighting::Wd => c(0.4, 100.0, Some(2.0), 2.0, 0.63, None),
            Weighting::Wf => c(
                0.08,
                0.63,
                None,
                0.25,
                0.86,
                Some((0.0625, 0.80, 0.10, 0.80)),
            ),
            Weighting::Wc => c(0.4, 100.0, Some(8.0), 8.0, 0.63, None),
            Weighting::We => c(0.4, 100.0, Some(1.0), 1.0, 0.63, None),
            Weighting::Wb => c(
                0.4,
                100.0,
                Some(16.0),
                16.0,
                0.55,
                Some((2.5, 0.90, 4.0, 0.95)),
            ),
        }
    }

    /// The complex weighting W(f) at frequency f [Hz]; W(0) = 0 (high pass).
    pub fn response(&self, f: f64) -> Complex64 {
        if f <= 0.0 {
            return Complex64::new(0.0, 0.0);
        }
        let c = self.corners();
        let p = Complex64::new(0.0, 2.0 * PI * f);
        let w = |fj: f64| 2.0 * PI * fj;
        let one = Complex64::new(1.0, 0.0);
        let (w1, w2, w4) = (w(c.f1), w(c.f2), w(c.f4));
        let q = FRAC_1_SQRT_2;
        let hh = one / (one + w1 / (q * p) + (w1 / p) * (w1 / p));
        let hl = one / (one + p / (q * w2) + (p / w2) * (p / w2));
        let num = c.f3.map_or(one, |f3| one + p / w(f3));
        let ht = num / (one + p / (c.q4 * w4) + (p / w4) * (p / w4));
        let hs = c.step.map_or(one, |(f5, q5, f6, q6)| {
            let (w5, w6) = (w(f5), w(f6));
            (w5 / w6).powi(2) * (one + p / (q5 * w5) + (p / w5) * (p / w5))
                / (one + p / (q6 * w6) + (p / w6) * (p / w6))
        });
        hh * hl * ht * hs
    }

    /// |W(f)| at f [Hz].
    pub fn magnitude(&self, f: f64) -> f64 {
        self.response(f).norm()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magnitudes_match_the_check_values_of_criteria_md() {
        // docs/criteria.md, Check values, three decimals.
        let table: [(Weighting, &[(f64, f64)]); 6] = [
            (
                Weighting::Wk,
                &[
                    (0.5, 0.418),
                    (1.0, 0.482),
                    (2.0, 0.531),
                    (4.0, 0.967),
                    (6.3, 1.054),
                    (8.0, 1.036),
                    (16.0, 0.769),
                    (31.5, 0.405),
                ],
            ),
            (
                Weighting::Wd,
                &[
                    (0.5, 0.853),
                    (1.0, 1.011),
                    (2.0, 0.890),
                    (4.0, 0.512),
                    (8.0, 0.253),
                ],
            ),
            (
                Weighting::Wf,
                &[
                    (0.1, 0.695),
                    (0.125, 0.895),
                    (0.16, 1.006),
                    (0.2, 0.992),
                    (0.25, 0.854),
                    (0.315, 0.619),
                    (0.4, 0.384),
                ],
            ),
            (
                Weighting::Wc,
                &[
                    (0.5, 0.843),
                    (1.0, 0.991),
                    (2.0, 1.012),
                    (4.0, 1.024),
                    (8.0, 0.891),
                    (16.0, 0.512),
                ],
            ),
            (
                Weighting::We,
                &[
                    (0.5, 0.862),
                    (1.0, 0.880),
                    (2.0, 0.512),
                    (4.0, 0.253),
                    (8.0, 0.125),
                ],
            ),
            (
                Weighting::Wb,
                &[
                    (1.0, 0.376),
                    (2.0, 0.408),
                    (4.0, 0.868),
                    (8.0, 1.001),
                    (16.0, 0.791),
                ],
            ),
        ];
        for (wt, values) in table {
            for &(f, expect) in values {
                let m = wt.magnitude(f);
                assert!(
                    (m - expect).abs() <= 0.0015,
                    "{wt:?} at {f} Hz: {m:.4} vs {expect}"
                );
            }
        }
    }

    #[test]
    fn band_limits_go_to_zero_outside_the_band() {
        for wt in [Weighting::Wk, Weighting::Wd, Weighting::Wf, Weighting::Wb] {
            assert_eq!(wt.magnitude(0.0), 0.0);
            assert!(wt.magnitude(1e-4) < 1e-4, "{wt:?}");
            assert!(wt.magnitude(1e4) < 1e-3, "{wt:?}");
        }
        assert!(Weighting::from_name("WF") == Some(Weighting::Wf));
        assert!(Weighting::from_name("wz").is_none());
    }
}
