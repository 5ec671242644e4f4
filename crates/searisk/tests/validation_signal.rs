//! Spectral analysis against scipy (the flat-top window of test-data/spectra/scipy_flattop64.csv)
//! and against records synthesised from a known JONSWAP spectrum.

use searisk::signal::crossing::zero_crossings;
use searisk::signal::synthesis::{random_components, synthesize};
use searisk::signal::{welch, WelchOptions, Window};
use searisk::waves::spectrum::Period;
use searisk::waves::Spectrum;
use std::f64::consts::PI;

const FLATTOP64: &str = include_str!("../../../test-data/spectra/scipy_flattop64.csv");

#[test]
fn flattop_matches_scipy_both_variants() {
    let sym = Window::Flattop.coefficients(64, false);
    let per = Window::Flattop.coefficients(64, true);
    let mut n = 0;
    for line in FLATTOP64.lines().skip(1) {
        let f: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let i = f[0] as usize;
        assert!(
            (sym[i] - f[1]).abs() < 1e-12,
            "sym {i}: {} vs {}",
            sym[i],
            f[1]
        );
        assert!(
            (per[i] - f[2]).abs() < 1e-12,
            "periodic {i}: {} vs {}",
            per[i],
            f[2]
        );
        n += 1;
    }
    assert_eq!(n, 64);
}

/// A record of T seconds at fs from the DNV JONSWAP (Hs 2 m, Tp 8 s, γ 3.3), seeded.
fn jonswap_record(fs: f64, samples: usize, seed: u64) -> (Spectrum, Vec<f64>) {
    let s = Spectrum::jonswap(2.0, Period::Peak(8.0), 3.3).unwrap();
    let c = random_components(|w| s.density(w), 0.1, 3.0, 6000, seed).unwrap();
    (s, synthesize(&c, fs, samples))
}

/// ∫ S(ω) dω over [lo, hi] rad/s by fine trapezoid.
fn band(s: &Spectrum, lo: f64, hi: f64) -> f64 {
    let n = 4000;
    let h = (hi - lo) / n as f64;
    (0..=n)
        .map(|i| {
            let w = lo + i as f64 * h;
            let c = if i == 0 || i == n { 0.5 } else { 1.0 };
            c * s.density(w) * h
        })
        .sum()
}

#[test]
fn welch_of_a_synthetic_record_returns_its_spectrum() {
    // 4 Hz, 2^14 samples (68 min): segments of 1024 (Δf = 3.9 mHz), 31 of them with overlap.
    let (fs, n) = (4.0, 1 << 14);
    let (s, x) = jonswap_record(fs, n, 42);
    let p = welch(
        &x,
        fs,
        &WelchOptions {
            window: Window::Hann,
            nperseg: 1024,
            noverlap: None,
        },
    )
    .unwrap();
    let df = p.resolution();
    let psd = p.real();
    // Band powers over octave-wide bands around the peak (fp = 0.125 Hz). A Welch band power
    // over B Hz from a record of T s has a relative standard error of about 1/√(B·T)
    // (Bendat & Piersol, Random Data, §8.5); the bounds are 3 of those, plus 2 % for the
    // window's leakage across the band edges.
    let t = n as f64 / fs;
    for (f_lo, f_hi) in [(0.08, 0.11), (0.11, 0.14), (0.14, 0.2), (0.2, 0.35)] {
        let measured: f64 = p
            .frequency
            .iter()
            .zip(&psd)
            .filter(|(f, _)| **f >= f_lo && **f < f_hi)
            .map(|(_, v)| v * df)
            .sum();
        // The bins [f, f + Δf) tile the band from its first bin: integrate S on the same span.
        let first = (f_lo / df).ceil() * df;
        let last = (f_hi / df).ceil() * df;
        let expect = band(
            &s,
            2.0 * PI * (first - df / 2.0),
            2.0 * PI * (last - df / 2.0),
        );
        let tol = 3.0 / ((f_hi - f_lo) * t).sqrt() + 0.02;
        assert!(
            (measured / expect - 1.0).abs() < tol,
            "{f_lo}-{f_hi} Hz: {measured} vs {expect} (tolerance {tol})"
        );
    }
    // Total variance from the PSD and from the record, against the spectrum's variance on
    // 0.1–3 rad/s. A variance estimate from T seconds has a relative standard error
    // 1/√(B_e T), with the statistical bandwidth B_e = (∫S df)²/∫S² df (Bendat & Piersol §8.2);
    // the bound is 3 of those.
    let m0: f64 = psd.iter().sum::<f64>() * df;
    let m0_spec = band(&s, 0.1, 3.0);
    let s2: f64 = {
        let (lo, hi, k) = (0.1, 3.0, 4000);
        let h = (hi - lo) / k as f64;
        // ∫S_f² df with S_f = 2πS(ω), df = dω/2π.
        (0..=k)
            .map(|i| (2.0 * PI * s.density(lo + i as f64 * h)).powi(2) * h / (2.0 * PI))
            .sum()
    };
    let b_e = m0_spec * m0_spec / s2;
    let tol = 3.0 / (b_e * t).sqrt();
    let stats = zero_crossings(&x, fs);
    for (name, v) in [("welch", m0), ("variance", stats.std * stats.std)] {
        assert!(
            (v / m0_spec - 1.0).abs() < tol,
            "{name}: {v} vs {m0_spec} (B_e {b_e} Hz, tolerance {tol})"
        );
    }
    // H1/3 ≈ Hm0 for a narrow-banded sea (ratio 0.9–1.0 typical; Goda 2000).
    let r = stats.h_one_third().unwrap() / stats.hm0();
    assert!((0.85..1.02).contains(&r), "H1/3 / Hm0 = {r}");
    // Mean zero-crossing period near the spectral Tz = 2π√(m0/m2) of the band.
    let m2: f64 = p
        .frequency
        .iter()
        .zip(&psd)
        .map(|(f, v)| (2.0 * PI * f).powi(2) * v * df)
        .sum();
    let tz = 2.0 * PI * (m0 / m2).sqrt();
    assert!(
        (stats.mean_period().unwrap() / tz - 1.0).abs() < 0.08,
        "{} vs {tz}",
        stats.mean_period().unwrap()
    );
}

#[test]
fn crest_heights_follow_rayleigh_in_a_long_record() {
    let (fs, n) = (4.0, 1 << 15);
    let (_, x) = jonswap_record(fs, n, 7);
    let st = zero_crossings(&x, fs);
    let nw = st.waves.len() as f64;
    // Exceedance of 1σ and 2σ crests: binomial standard error √(p(1−p)/N); 4 of them plus the
    // known narrow-band bias of Rayleigh for real spectra (it over-predicts, up to ~20 % at 2σ).
    for k in [1.0, 2.0] {
        let (obs, ray) = st.crest_exceedance(k * st.std);
        let se = (ray * (1.0 - ray) / nw).sqrt();
        assert!(obs < ray + 4.0 * se, "{k}σ: {obs} vs {ray}");
        assert!(obs > 0.75 * ray - 4.0 * se, "{k}σ: {obs} vs {ray}");
    }
}
