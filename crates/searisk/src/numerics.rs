//! Small numerically regular building blocks: shape functions with their series near zero, so
//! that no formula divides zero by zero as k → 0 or α → 0.

/// sin(u)/u, with its Taylor series for |u| < 1e-3 (error < 1e-19).
pub fn sinc(u: f64) -> f64 {
    if u.abs() < 1e-3 {
        let u2 = u * u;
        1.0 - u2 / 6.0 + u2 * u2 / 120.0
    } else {
        u.sin() / u
    }
}

/// 3(sin u − u cos u)/u², the pitch-excitation shape of eq. (1.7): G = κ f (2/L)·this.
/// Series u − u³/10 + u⁵/280 − u⁷/15120 for |u| < 0.05 (avoids the cancellation).
pub fn pitch_shape(u: f64) -> f64 {
    if u.abs() < 0.05 {
        let u2 = u * u;
        u * (1.0 - u2 / 10.0 + u2 * u2 / 280.0 - u2 * u2 * u2 / 15120.0)
    } else {
        3.0 * (u.sin() - u * u.cos()) / (u * u)
    }
}

/// [1 − cos u − (u/2) sin u]/(4u²), the bending-moment shape of eq. (3.1) with u = k_eL/2
/// (so the denominator is (k_eL)²).
///
/// Evaluated as sin h·(sin h − h cos h)/(2u²), h = u/2 (the same by 1 − cos u = 2 sin²h and
/// sin u = 2 sin h cos h), with the bracket from [`sin_minus_h_cos`]: the printed form loses
/// up to ε·24/u⁴ to cancellation (1e-11 relative near u = 0.1, where a three-term series had
/// taken over with a truncation error of 3e-11); this one stays at rounding for every u.
pub fn bending_shape(u: f64) -> f64 {
    if u == 0.0 {
        return 0.0;
    }
    let h = 0.5 * u;
    h.sin() * sin_minus_h_cos(h) / (2.0 * u * u)
}

/// sin h − h cos h without cancellation: for |h| < 1 its Taylor series
/// Σ (−1)ⁿ⁺¹ 2n h²ⁿ⁺¹/(2n + 1)! = h³/3 − h⁵/30 + h⁷/840 − …, summed until the terms fall below
/// rounding; beyond, the direct form, whose relative rounding error (about 3ε/h²) is below 1e-15.
fn sin_minus_h_cos(h: f64) -> f64 {
    if h.abs() >= 1.0 {
        return h.sin() - h * h.cos();
    }
    let h2 = h * h;
    let mut term = h * h2 / 3.0;
    let mut sum = term;
    for n in 1..20 {
        // term_{n+1}/term_n = −h²/(2n(2n + 3)).
        term *= -h2 / f64::from(2 * n * (2 * n + 3));
        sum += term;
        if term.abs() <= 1e-17 * sum.abs() {
            break;
        }
    }
    sum
}

/// Root of an increasing f on a bracket, f(lo) ≤ 0 ≤ f(hi), by regula falsi with the Illinois
/// modification (the retained end's value is halved when the same side is kept twice), which
/// keeps the superlinear convergence of the secant and the safety of the bracket. Stops when
/// `done(x, f(x), lo, hi)` (with the bracket before it is updated) or after `max_iter`
/// evaluations, returning the last estimate.
pub(crate) fn illinois(
    f: impl Fn(f64) -> f64,
    (mut lo, mut flo): (f64, f64),
    (mut hi, mut fhi): (f64, f64),
    max_iter: usize,
    done: impl Fn(f64, f64, f64, f64) -> bool,
) -> f64 {
    let mut side = 0;
    let mut x = 0.5 * (lo + hi);
    for _ in 0..max_iter {
        x = if fhi != flo {
            (lo * fhi - hi * flo) / (fhi - flo)
        } else {
            0.5 * (lo + hi)
        };
        let fx = f(x);
        if done(x, fx, lo, hi) {
            break;
        }
        if fx < 0.0 {
            lo = x;
            flo = fx;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            fhi = fx;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Checks that the series branch joins the direct formula at the switch point.
    #[test]
    fn series_and_direct_forms_agree_at_the_switch() {
        let direct_pitch = |u: f64| 3.0 * (u.sin() - u * u.cos()) / (u * u);
        let direct_bend = |u: f64| (1.0 - u.cos() - 0.5 * u * u.sin()) / (4.0 * u * u);
        for u in [0.0499, 0.0501, 0.03] {
            assert!((pitch_shape(u) / direct_pitch(u) - 1.0).abs() < 1e-9, "{u}");
        }
        for u in [0.0999_f64, 0.1001, 0.12, 0.2] {
            // Direct form checked with the series at moderately small u (cancellation is small there).
            let s = u * u / 96.0 - u.powi(4) / 1440.0 + u.powi(6) / 53760.0;
            assert!(
                (s / direct_bend(u) - 1.0).abs() < 1e-7,
                "{u}: {s} vs {}",
                direct_bend(u)
            );
        }
        assert!((sinc(0.000999) - 0.000999f64.sin() / 0.000999).abs() < 1e-16);
        assert_eq!(sinc(0.0), 1.0);
        assert_eq!(pitch_shape(0.0), 0.0);
        assert_eq!(bending_shape(0.0), 0.0);
    }

    #[test]
    fn bending_shape_is_accurate_to_rounding_where_the_printed_form_cancels() {
        // Reference: the Taylor series of [1 − cos u − (u/2) sin u]/(4u²),
        // Σ_{m≥2} (−1)^m (m − 1) u^{2m−2}/(4(2m)!), whose first term dominates for u ≤ 1 (no
        // cancellation). The printed form with a three-term series below u = 0.1 was up to
        // 3e-11 off near the switch (found by the port/starboard property of
        // tests/properties.rs).
        let reference = |u: f64| {
            let (mut sum, mut fact) = (0.0, 24.0); // (2m)! for m = 2
            for m in 2..30u32 {
                if m > 2 {
                    fact *= f64::from((2 * m - 1) * (2 * m));
                }
                let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
                sum += sign * f64::from(m - 1) * u.powi(2 * m as i32 - 2) / (4.0 * fact);
            }
            sum
        };
        for u in [
            1e-6, 0.01, 0.05, 0.0999, 0.1, 0.104, 0.2, 0.5, 1.0, 1.9, 2.1,
        ] {
            let (b, r) = (bending_shape(u), reference(u));
            assert!((b / r - 1.0).abs() < 2e-15, "u {u}: {b:e} vs {r:e}");
        }
    }

    #[test]
    fn bending_shape_maximum_is_at_lambda_over_l_0_896() {
        // docs/decisions.md#k-cf item 4: max of bracket/(k_eL)² = 0.0520479 at λ/L = 0.8961.
        let (mut best, mut at) = (0.0, 0.0);
        for i in 1..200_000 {
            let u = i as f64 * 5e-5;
            let b = bending_shape(u);
            if b > best {
                best = b;
                at = u;
            }
        }
        let lambda_over_l = std::f64::consts::PI / at; // u = kL/2 = πL/λ
        assert!((best - 0.0520479).abs() < 1e-7, "{best}");
        assert!((lambda_over_l - 0.8961).abs() < 1e-4, "{lambda_over_l}");
    }

    #[test]
    fn illinois_finds_roots_of_increasing_functions() {
        let r = illinois(
            |x| x * x * x - 2.0,
            (0.0, -2.0),
            (2.0, 6.0),
            100,
            |_, fx, _, _| fx.abs() < 1e-14,
        );
        assert!((r - 2f64.cbrt()).abs() < 1e-12);
        // A flat-then-steep function, where plain regula falsi stalls.
        let f = |x: f64| (10.0 * (x - 0.9)).exp() - 1.0;
        let r = illinois(f, (0.0, f(0.0)), (1.0, f(1.0)), 100, |_, fx, _, _| {
            fx.abs() < 1e-13
        });
        assert!((r - 0.9).abs() < 1e-12);
    }
}
