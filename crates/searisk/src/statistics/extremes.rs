//! Extreme values of a narrow-band Gaussian response, eq. (7.1).

use crate::error::{Error, Result};

/// Eq. (7.1): most probable largest value in an exposure t [s], s̃ = s √(2 ln(t/T_R)).
///
/// **Decision** (docs/decisions.md#d-st-3): T_R is the response's own zero up-crossing period
/// 2π√(m₀/m₂) [s] from encounter-frequency moments. N = t/T_R must exceed 1. A response with
/// s = 0 has s̃ = 0 whatever T_R.
pub fn most_probable_largest(std: f64, tz: Option<f64>, exposure: f64) -> Result<f64> {
    if std == 0.0 {
        return Ok(0.0);
    }
    let tz = tz.ok_or_else(|| {
        Error::Numerical("a response with variance but no zero-crossing period".into())
    })?;
    let n = exposure / tz;
    if n.is_nan() || n <= 1.0 {
        return Err(Error::OutOfRange {
            field: "exposure time".into(),
            value: format!("{exposure} s"),
            allowed: format!("more than the response zero-crossing period T_R = {tz:.3} s (eq. 7.1 needs t/T_R > 1)"),
        });
    }
    Ok(std * (2.0 * n.ln()).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_calculation() {
        // s = 2, T_R = 6 s, 3 h: N = 1800, √(2 ln 1800) = 3.8717.
        let m = most_probable_largest(2.0, Some(6.0), 10_800.0).unwrap();
        assert!((m - 2.0 * (2.0 * 1800f64.ln()).sqrt()).abs() < 1e-12);
        assert!((m / 2.0 - 3.87183).abs() < 1e-5);
    }

    #[test]
    fn rayleigh_mode_of_the_maximum() {
        // Independent check: for Rayleigh peaks y = x²/(2s²) is exponential, and the largest of
        // N has density N e^{−y}(1 − e^{−y})^{N−1}, whose mode is exactly y = ln N. Locate it
        // numerically and compare with (7.1) expressed in y.
        let n = 1e4_f64;
        let pdf = |y: f64| n * (-y).exp() * (1.0 - (-y).exp()).powf(n - 1.0);
        let mut best = (0.0, 0.0);
        for i in 1..200_000 {
            let y = i as f64 * 1e-4;
            if pdf(y) > best.1 {
                best = (y, pdf(y));
            }
        }
        let m = most_probable_largest(1.0, Some(1.0), n).unwrap();
        assert!(
            (best.0 - m * m / 2.0).abs() < 2e-4,
            "mode {} vs {}",
            best.0,
            m * m / 2.0
        );
    }

    #[test]
    fn exposure_shorter_than_a_period_is_an_error() {
        let e = most_probable_largest(1.0, Some(8.0), 5.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("exposure time") && e.contains("T_R"), "{e}");
        assert_eq!(most_probable_largest(0.0, None, 5.0).unwrap(), 0.0);
    }
}
