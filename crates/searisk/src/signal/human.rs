//! Human-response processing of acceleration records (ISO 2631-1:1997; docs/decisions.md#d-rs-10):
//! frequency weighting in the frequency domain and as a time-domain filter, weighted RMS, VDV,
//! MSDV, MSI, crest factor, MTVV, and octave / one-third-octave band levels.
//!
//! - Frequency domain (default, exact at every frequency below Nyquist): the record's DFT is
//!   multiplied by the complex W(f) of [`Weighting::response`] and transformed back
//!   (circular; the mean is removed first).
//! - Time domain: each second-order factor of W (band limits, transition, step) becomes a
//!   biquad by the bilinear transform, pre-warped at the factor's own corner frequency when it
//!   lies below 0.45 f_s (otherwise the plain transform, K = 2f_s). Accurate for corners well
//!   below Nyquist (W_f in ship records); for W_k or W_d at f_s below ~10× their 12.5–100 Hz
//!   corners use the frequency domain.
//! - a_w = RMS; VDV = (∫a_w⁴dt)^¼ [m/s^1.75]; MSDV = (∫a_w²dt)^½ [m/s^1.5]; MSI = MSDV/3 % as a
//!   fraction (Annex D, K_m = 1/3 [to verify]); crest factor = max|a_w|/a_w; MTVV = max of the
//!   1 s running RMS.

use num_complex::Complex64;
use realfft::RealFftPlanner;

use crate::error::{require_positive, Error, Result};
use crate::human::Weighting;

/// Weights a record in the frequency domain.
pub fn weight_frequency_domain(x: &[f64], fs: f64, w: Weighting) -> Result<Vec<f64>> {
    let fs = require_positive("sampling frequency", fs, "Hz")?;
    if x.len() < 2 {
        return Err(Error::Inconsistent(
            "a record needs at least 2 samples".into(),
        ));
    }
    Ok(filter_frequency_domain(x, fs, |f| w.response(f))?.0)
}

/// The record `x` (sampled at `fs` [Hz], at least 2 samples) filtered in the frequency domain:
/// its mean-free DFT times `gain(f)`, inverted (the DC and Nyquist bins kept real), without the
/// mean; and the mean. Shared by the human-response weightings and the whipping split
/// ([`super::impulsive`]).
pub(crate) fn filter_frequency_domain(
    x: &[f64],
    fs: f64,
    gain: impl Fn(f64) -> Complex64,
) -> Result<(Vec<f64>, f64)> {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let mut buf: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut buf, &mut spec)
        .map_err(|e| Error::Numerical(format!("FFT: {e}")))?;
    for (k, z) in spec.iter_mut().enumerate() {
        *z *= gain(k as f64 * fs / n as f64);
    }
    // The DC and (even n) Nyquist bins must be real for the inverse real FFT.
    spec[0].im = 0.0;
    if n % 2 == 0 {
        let last = spec.len() - 1;
        spec[last].im = 0.0;
    }
    let mut out = inv.make_output_vec();
    inv.process(&mut spec, &mut out)
        .map_err(|e| Error::Numerical(format!("inverse FFT: {e}")))?;
    Ok((out.iter().map(|v| v / n as f64).collect(), mean))
}

/// A digital second-order section y = (b₀ + b₁z⁻¹ + b₂z⁻²)/(1 + a₁z⁻¹ + a₂z⁻²) x.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Bilinear transform of (n₂p² + n₁p + n₀)/(d₂p² + d₁p + d₀), pre-warped at ω₀ [rad/s].
    fn bilinear(num: [f64; 3], den: [f64; 3], omega0: f64, fs: f64) -> Self {
        let k = if omega0 < 0.45 * 2.0 * std::f64::consts::PI * fs {
            omega0 / (omega0 / (2.0 * fs)).tan()
        } else {
            2.0 * fs
        };
        let [n0, n1, n2] = num;
        let [d0, d1, d2] = den;
        let k2 = k * k;
        let a0 = d2 * k2 + d1 * k + d0;
        Biquad {
            b: [
                (n2 * k2 + n1 * k + n0) / a0,
                2.0 * (n0 - n2 * k2) / a0,
                (n2 * k2 - n1 * k + n0) / a0,
            ],
            a: [2.0 * (d0 - d2 * k2) / a0, (d2 * k2 - d1 * k + d0) / a0],
        }
    }

    fn run(&self, x: &mut [f64]) {
        let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
        for v in x.iter_mut() {
            let y =
                self.b[0] * *v + self.b[1] * x1 + self.b[2] * x2 - self.a[0] * y1 - self.a[1] * y2;
            x2 = x1;
            x1 = *v;
            y2 = y1;
            y1 = y;
            *v = y;
        }
    }
}

/// The weighting's second-order factors as biquads at f_s [Hz].
fn sections(w: Weighting, fs: f64) -> Vec<Biquad> {
    let c = w.corners();
    let om = |f: f64| 2.0 * std::f64::consts::PI * f;
    let q = std::f64::consts::FRAC_1_SQRT_2;
    let (w1, w2, w4) = (om(c.f1), om(c.f2), om(c.f4));
    let mut v = vec![
        // High pass p²/(p² + ω₁p/Q + ω₁²).
        Biquad::bilinear([0.0, 0.0, 1.0], [w1 * w1, w1 / q, 1.0], w1, fs),
        // Low pass ω₂²/(p² + ω₂p/Q + ω₂²).
        Biquad::bilinear([w2 * w2, 0.0, 0.0], [w2 * w2, w2 / q, 1.0], w2, fs),
    ];
    // Transition (1 + p/ω₃)/(1 + p/(Q₄ω₄) + p²/ω₄²).
    let n1 = c.f3.map_or(0.0, |f3| 1.0 / om(f3));
    v.push(Biquad::bilinear(
        [1.0, n1, 0.0],
        [1.0, 1.0 / (c.q4 * w4), 1.0 / (w4 * w4)],
        w4,
        fs,
    ));
    if let Some((f5, q5, f6, q6)) = c.step {
        let (w5, w6) = (om(f5), om(f6));
        v.push(Biquad::bilinear(
            [w5 * w5, w5 / q5, 1.0],
            [w6 * w6, w6 / q6, 1.0],
            w6,
            fs,
        ));
    }
    v
}

/// Weights a record with the time-domain filter (zero initial state; the mean is removed).
pub fn weight_time_domain(x: &[f64], fs: f64, w: Weighting) -> Result<Vec<f64>> {
    let fs = require_positive("sampling frequency", fs, "Hz")?;
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    let mut y: Vec<f64> = x.iter().map(|v| v - mean).collect();
    for s in sections(w, fs) {
        s.run(&mut y);
    }
    Ok(y)
}

/// Exposure measures of a weighted acceleration record a_w [m/s²] at f_s [Hz].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Exposure {
    /// Weighted RMS a_w [m/s²].
    pub rms: f64,
    /// Vibration dose value [m/s^1.75].
    pub vdv: f64,
    /// Motion sickness dose value [m/s^1.5].
    pub msdv: f64,
    /// Motion sickness incidence K_m·MSDV, K_m = 1/3 %, as a fraction (capped at 1).
    pub msi: f64,
    /// Crest factor max|a_w|/a_w.
    pub crest_factor: f64,
    /// Maximum transient vibration value (1 s running RMS) [m/s²].
    pub mtvv: f64,
    /// Duration [s].
    pub duration: f64,
}

/// Exposure measures of a weighted record.
pub fn exposure(aw: &[f64], fs: f64) -> Exposure {
    let dt = 1.0 / fs;
    let n = aw.len().max(1);
    let s2: f64 = aw.iter().map(|v| v * v).sum();
    let s4: f64 = aw.iter().map(|v| v.powi(4)).sum();
    let rms = (s2 / n as f64).sqrt();
    let peak = aw.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let win = (fs.round() as usize).clamp(1, n);
    let mut run: f64 = aw[..win.min(aw.len())].iter().map(|v| v * v).sum();
    let mut mtvv = run;
    for i in win..aw.len() {
        run += aw[i] * aw[i] - aw[i - win] * aw[i - win];
        mtvv = mtvv.max(run);
    }
    let msdv = (s2 * dt).sqrt();
    Exposure {
        rms,
        vdv: (s4 * dt).powf(0.25),
        msdv,
        msi: crate::human::sickness::msi_iso(rms, n as f64 * dt),
        crest_factor: if rms > 0.0 { peak / rms } else { 0.0 },
        mtvv: (mtvv.max(0.0) / win as f64).sqrt(),
        duration: n as f64 * dt,
    }
}

/// Octave or one-third-octave bands (base-10 centres, IEC 61260).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Bands {
    /// Octave: f_c = 10^{3n/10}, edges f_c·10^{±3/20}.
    Octave,
    /// One-third octave: f_c = 10^{n/10}, edges f_c·10^{±1/20}.
    ThirdOctave,
}

impl Bands {
    /// The exponent h of a band's edges f_c·10^{±h}: 3/20 (octave) or 1/20 (one-third octave).
    pub fn half_width_exponent(self) -> f64 {
        match self {
            Bands::Octave => 3.0 / 20.0,
            Bands::ThirdOctave => 1.0 / 20.0,
        }
    }

    /// The lower edge f_c·10^{−h} [Hz] of the band of centre f_c [Hz].
    pub fn lower_edge(self, centre: f64) -> f64 {
        centre * 10f64.powf(-self.half_width_exponent())
    }

    /// The upper edge f_c·10^{h} [Hz] of the band of centre f_c [Hz].
    pub fn upper_edge(self, centre: f64) -> f64 {
        centre * 10f64.powf(self.half_width_exponent())
    }
}

/// Band RMS levels from a one-sided PSD (frequencies [Hz] uniformly spaced, density
/// [unit²/Hz]) between `f_lo` and `f_hi` [Hz]: (centre, lower edge, upper edge, RMS).
pub fn band_levels(
    freq: &[f64],
    psd: &[f64],
    bands: Bands,
    f_lo: f64,
    f_hi: f64,
) -> Vec<(f64, f64, f64, f64)> {
    let step = match bands {
        Bands::Octave => 3,
        Bands::ThirdOctave => 1,
    };
    let half = bands.half_width_exponent();
    let df = if freq.len() > 1 {
        freq[1] - freq[0]
    } else {
        return vec![];
    };
    let mut out = Vec::new();
    let n0 = (10.0 * f_lo.max(1e-3).log10()).floor() as i64;
    let n1 = (10.0 * f_hi.log10()).ceil() as i64;
    let mut n = n0 - n0.rem_euclid(step);
    while n <= n1 {
        let fc = 10f64.powf(n as f64 / 10.0);
        let (lo, hi) = (fc * 10f64.powf(-half), fc * 10f64.powf(half));
        if lo >= f_lo && hi <= f_hi {
            let p: f64 = freq
                .iter()
                .zip(psd)
                .filter(|(f, _)| **f >= lo && **f < hi)
                .map(|(_, v)| v * df)
                .sum();
            out.push((fc, lo, hi, p.sqrt()));
        }
        n += step;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn steady_gain(w: Weighting, f: f64, fs: f64, time_domain: bool) -> f64 {
        let n = (fs * 40.0 / f.min(1.0)).round() as usize;
        // An integer number of periods for the frequency-domain check.
        let f = (f * n as f64 / fs).round() * fs / n as f64;
        let x: Vec<f64> = (0..n)
            .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
            .collect();
        let y = if time_domain {
            weight_time_domain(&x, fs, w).unwrap()
        } else {
            weight_frequency_domain(&x, fs, w).unwrap()
        };
        // RMS over the second half (transients gone) × √2.
        let tail = &y[n / 2..];
        (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt() * 2f64.sqrt()
    }

    #[test]
    fn both_realisations_give_the_weighting_gain() {
        for (w, fs, freqs) in [
            (Weighting::Wf, 20.0, vec![0.1, 0.16, 0.25, 0.4]),
            (Weighting::Wk, 1000.0, vec![0.5, 2.0, 6.3, 16.0]),
            (Weighting::Wd, 1000.0, vec![0.5, 1.0, 4.0]),
        ] {
            for f in freqs {
                let exact = w.magnitude(f);
                let fd = steady_gain(w, f, fs, false);
                let td = steady_gain(w, f, fs, true);
                assert!(
                    (fd / exact - 1.0).abs() < 2e-3,
                    "{w:?} {f} Hz freq domain {fd} vs {exact}"
                );
                assert!(
                    (td / exact - 1.0).abs() < 0.01,
                    "{w:?} {f} Hz time domain {td} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn exposure_measures_of_a_sinusoid() {
        // a_w = A sin: RMS A/√2, VDV = (3A⁴T/8)^¼, MSDV = A√(T/2), crest factor √2.
        let (fs, t, a) = (50.0, 600.0, 0.8);
        let x: Vec<f64> = (0..(fs * t) as usize)
            .map(|i| a * (2.0 * PI * 0.2 * i as f64 / fs).sin())
            .collect();
        let e = exposure(&x, fs);
        assert!((e.rms - a / 2f64.sqrt()).abs() < 1e-4);
        assert!((e.vdv - (3.0 * a.powi(4) * t / 8.0).powf(0.25)).abs() < 1e-3);
        assert!((e.msdv - a * (t / 2.0).sqrt()).abs() < 1e-3);
        assert!((e.crest_factor - 2f64.sqrt()).abs() < 1e-3);
        assert!((e.msi - e.msdv / 300.0).abs() < 1e-12);
        assert!(e.mtvv >= e.rms * 0.9 && e.mtvv <= a);
    }

    #[test]
    fn third_octave_bands_partition_the_variance() {
        let freq: Vec<f64> = (0..2000).map(|k| k as f64 * 0.01).collect();
        let psd = vec![1.0; 2000];
        let b = band_levels(&freq, &psd, Bands::ThirdOctave, 0.1, 19.0);
        // Centres 0.125 … 16 Hz, each band's power its width.
        assert!((b[0].0 - 0.12589).abs() < 1e-4);
        for (fc, lo, hi, rms) in &b {
            assert!((hi / lo - 10f64.powf(0.1)).abs() < 1e-12 && lo < fc && fc < hi);
            // Bins of 0.01 Hz tile a band to within one bin.
            assert!((rms * rms - (hi - lo)).abs() <= 0.0101, "{fc}: {rms}");
        }
        let o = band_levels(&freq, &psd, Bands::Octave, 0.1, 19.0);
        assert!(o.len() * 3 <= b.len() + 3);
    }
}
