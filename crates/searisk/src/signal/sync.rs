//! Records from several acquisition systems on one time base (issue 17, item 5;
//! docs/records.md#merge), as the report's trials synchronise them (Appendix 4, §3.6): each
//! system records the same 1PPS pulse train, whose falling edges are the GPS seconds, with one
//! pulse of a higher level marking a second known to all.
//!
//! - **Edges**: the pulses are the runs above lo + ¼(top − lo) (lo: the 1st percentile, top:
//!   the 99.5th, so that neither the marked pulse nor a spike sets it; the largest value where
//!   the pulses are rarer); each pulse's falling edge is where it crosses half its own height
//!   (linear interpolation between samples, so sub-sample); a run that starts within a pulse's
//!   width of the previous run's end, and within 0.5 s of its edge (a noisy pulse split in two),
//!   is its second half. The marked pulse must last half to twice the median pulse, and an edge
//!   more than 0.1 s off the second grid is left out of the clock fit (a glitch, issue 25 D8). A pulse high at the record's first sample
//!   keeps its falling edge; one cut by the record's end has none. The **marked** pulse is the
//!   highest one, if it stands out of the others' median height by more than 20 % of it.
//! - **Clock fit**: edge k is GPS second g_k = round((t_k − t_mark)/r₀) from the mark, r₀ the
//!   median of the edge spacings over their whole-second counts (so that neither dropped pulses
//!   nor hours of drift miscount the seconds); t = a + b·g by least squares gives the record's time at the
//!   mark (the offset a) and its clock rate (drift (b − 1)·10⁶ ppm), with the RMS residual.
//!   Sharp edges are located to a sample, so the drift is resolved to about 1/(f_s·T).
//! - **Resampling** onto a common grid in GPS time: a record sampled no faster than the grid
//!   is interpolated linearly; a faster one is averaged over each output interval (the exact
//!   mean of its linear interpolant over the interval, centred on the output time and narrowed
//!   symmetrically at the record's ends: a boxcar, the simplest anti-alias filter, whose first
//!   zero is at the output rate, and which turns continuously into interpolation as the
//!   interval shrinks to a sample).

use crate::error::{require_positive, Error, Result};

/// The pulses of a sync channel.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Pulses {
    /// Falling-edge times [s] in the record's time.
    pub edges: Vec<f64>,
    /// Index of the marked pulse among `edges`.
    pub marked: Option<usize>,
}

/// Finds the pulses of `x` sampled at `fs` [Hz] from time `t0` [s] (module comment).
pub fn pulses(x: &[f64], t0: f64, fs: f64) -> Result<Pulses> {
    let fs = require_positive("sampling frequency", fs, "Hz")?;
    if x.len() < 4 {
        return Err(Error::Inconsistent("a sync channel needs samples".into()));
    }
    let mut sorted = x.to_vec();
    sorted.sort_by(f64::total_cmp);
    let lo = sorted[x.len() / 100];
    let mut top = sorted[(x.len() * 995 / 1000).min(x.len() - 1)];
    if top <= lo {
        top = sorted[x.len() - 1];
    }
    if top.is_nan() || top <= lo {
        return Err(Error::Inconsistent(
            "the sync channel is constant: no pulses".into(),
        ));
    }
    let thr = lo + 0.25 * (top - lo);
    let mut runs = Vec::new(); // (start, end exclusive, peak)
    let mut i = 0;
    while i < x.len() {
        if x[i] > thr {
            let s = i;
            let mut peak = x[i];
            while i < x.len() && x[i] > thr {
                peak = peak.max(x[i]);
                i += 1;
            }
            // A pulse cut by the record's end has no falling edge.
            if i < x.len() {
                runs.push((s, i, peak));
            }
        } else {
            i += 1;
        }
    }
    // (edge time, peak, width in samples, end sample).
    let mut edges: Vec<(f64, f64, usize, usize)> = Vec::with_capacity(runs.len());
    for &(s, e, peak) in &runs {
        let half = lo + 0.5 * (peak - lo);
        // The last sample at or above half height, and the next one below.
        let mut k = e - 1;
        while k > s && x[k] < half {
            k -= 1;
        }
        let (y0, y1) = (x[k], x[k + 1]);
        let frac = if y0 != y1 {
            (y0 - half) / (y0 - y1)
        } else {
            0.0
        };
        let t = t0 + (k as f64 + frac.clamp(0.0, 1.0)) / fs;
        // A pulse split in two by noise: one edge a second (the later, falling one kept).
        // Only a run that starts within a pulse's width of the previous one's end is its other
        // half (issue 25, D8: a glitch 0.35 s after a pulse moved that pulse's edge to itself).
        match edges.last_mut() {
            Some((last, p, w, end)) if t - *last < 0.5 && s - *end <= *w => {
                *last = t;
                *p = f64::max(*p, peak);
                *w += e - s;
                *end = e;
            }
            _ => edges.push((t, peak, e - s, e)),
        }
    }
    let mut peaks: Vec<f64> = edges.iter().map(|r| r.1).collect();
    peaks.sort_by(f64::total_cmp);
    let mut widths: Vec<usize> = edges.iter().map(|r| r.2).collect();
    widths.sort_unstable();
    // The mark repeats the pulses' shape (issue 25, D8): a candidate lasts half to twice the
    // median pulse, so that a one-sample glitch, however high, is not taken for it.
    let marked = if peaks.len() >= 3 {
        let median = peaks[peaks.len() / 2];
        let width = widths[widths.len() / 2] as f64;
        edges
            .iter()
            .enumerate()
            .filter(|(_, r)| (0.5 * width..=2.0 * width).contains(&(r.2 as f64)))
            .map(|(k, r)| (k, r.1))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .and_then(|(k, best)| (best - median > 0.2 * (median - lo)).then_some(k))
    } else {
        None
    };
    Ok(Pulses {
        edges: edges.into_iter().map(|e| e.0).collect(),
        marked,
    })
}

/// A record's clock against GPS time: t = offset + rate·g.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Clock {
    /// The record's time at the mark (g = 0) [s].
    pub offset: f64,
    /// Record seconds per GPS second.
    pub rate: f64,
    /// RMS residual of the fit [s].
    pub residual_rms: f64,
    /// Pulses used.
    pub pulses: usize,
}

impl Clock {
    /// The identity (records already on one clock).
    pub fn identity() -> Self {
        Clock {
            offset: 0.0,
            rate: 1.0,
            residual_rms: 0.0,
            pulses: 0,
        }
    }

    /// Drift [ppm].
    pub fn drift_ppm(&self) -> f64 {
        (self.rate - 1.0) * 1e6
    }

    /// Record time of GPS time g [s].
    pub fn record_time(&self, g: f64) -> f64 {
        self.offset + self.rate * g
    }

    /// GPS time of record time t [s].
    pub fn gps_time(&self, t: f64) -> f64 {
        (t - self.offset) / self.rate
    }
}

/// How far the pulse period may be from 1 s, as a fraction.
pub const PPS_TOLERANCE: f64 = 0.01;
/// How far from the one-second grid [s per second of period] an edge may lie and be fitted.
pub const OFF_GRID: f64 = 0.1;

/// Fits the clock of a record from its pulses (module comment): needs the mark and at least
/// two pulses, a period of 1 s within [`PPS_TOLERANCE`]; edges more than [`OFF_GRID`] off the
/// second grid are left out.
pub fn fit_clock(p: &Pulses) -> Result<Clock> {
    let Some(m) = p.marked else {
        return Err(Error::Missing {
            field: "marked sync pulse".into(),
            hint: "the sync channel needs one pulse of a higher level than the others (the 1PPS train's GPS mark)"
                .into(),
        });
    };
    if p.edges.len() < 2 {
        return Err(Error::Inconsistent(
            "the sync channel has fewer than two pulses".into(),
        ));
    }
    let tm = p.edges[m];
    // r₀: the median spacing per whole second, so that long records with drift and dropped
    // pulses still count their seconds right.
    let mut per_second: Vec<f64> = p
        .edges
        .windows(2)
        .filter_map(|w| {
            let d = w[1] - w[0];
            let k = d.round();
            (k >= 1.0).then_some(d / k)
        })
        .collect();
    per_second.sort_by(f64::total_cmp);
    let r0 = per_second.get(per_second.len() / 2).copied().unwrap_or(1.0);
    // A 1PPS train comes every second (issue 25, D9: a 0.7 s train was fitted as a clock
    // drifting −300 000 ppm).
    if (r0 - 1.0).abs() > PPS_TOLERANCE {
        return Err(Error::OutOfRange {
            field: "sync pulse period".into(),
            value: format!("{r0:.6} s"),
            allowed: format!(
                "1 s within {:.0} % (a 1PPS train; the clocks of acquisition systems drift by \
                 parts per million)",
                100.0 * PPS_TOLERANCE
            ),
        });
    }
    // Edges off the one-second grid (a glitch between pulses) are left out of the fit (D8).
    let pts: Vec<(f64, f64)> = p
        .edges
        .iter()
        .map(|&t| (((t - tm) / r0).round(), t))
        .filter(|&(g, t)| ((t - tm) / r0 - g).abs() <= OFF_GRID)
        .collect();
    let n = pts.len() as f64;
    let (sg, st) = pts.iter().fold((0.0, 0.0), |(a, b), (g, t)| (a + g, b + t));
    let (mg, mt) = (sg / n, st / n);
    let (mut sgg, mut sgt) = (0.0, 0.0);
    for (g, t) in &pts {
        sgg += (g - mg) * (g - mg);
        sgt += (g - mg) * (t - mt);
    }
    if sgg <= 0.0 {
        return Err(Error::Inconsistent(
            "the sync pulses do not span two GPS seconds".into(),
        ));
    }
    let rate = sgt / sgg;
    let offset = mt - rate * mg;
    let res = (pts
        .iter()
        .map(|(g, t)| (t - offset - rate * g).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Ok(Clock {
        offset,
        rate,
        residual_rms: res,
        pulses: pts.len(),
    })
}

/// Samples `x` (sampled at `fs` [Hz] from `t0` [s] in its own time) at the GPS times `g` through
/// `clock`, with the output interval `dt_out` [s] (module comment). Times outside the record are
/// an error naming them.
pub fn resample(
    x: &[f64],
    t0: f64,
    fs: f64,
    clock: &Clock,
    g: &[f64],
    dt_out: f64,
) -> Result<Vec<f64>> {
    let n = x.len();
    if n < 2 {
        return Err(Error::Inconsistent("a channel needs two samples".into()));
    }
    let pos = |t: f64| (t - t0) * fs;
    let last = (n - 1) as f64;
    let width = dt_out * clock.rate * fs; // output interval in input samples
                                          // C[i] = ∫₀^i of the linear interpolant (trapezoids), for the interval means.
    let mut cum = Vec::new();
    if width > 1.0 {
        cum.reserve(n);
        cum.push(0.0);
        let mut acc = 0.0;
        for w in x.windows(2) {
            acc += 0.5 * (w[0] + w[1]);
            cum.push(acc);
        }
    }
    let integral = |u: f64| -> f64 {
        let i = (u.floor() as usize).min(n - 2);
        let f = u - i as f64;
        cum[i] + f * x[i] + 0.5 * f * f * (x[i + 1] - x[i])
    };
    g.iter()
        .map(|&gi| {
            let p = pos(clock.record_time(gi));
            // A thousandth of a sample of slack: rounding of large absolute times.
            if !(-1e-3..=last + 1e-3).contains(&p) {
                return Err(Error::Inconsistent(format!(
                    "GPS time {gi:.6} s is outside the record (its samples 0 to {last})"
                )));
            }
            let p = p.clamp(0.0, last);
            let half = (0.5 * width).min(p).min(last - p);
            if width <= 1.0 || half <= 1e-9 {
                let i = (p.floor() as usize).min(n - 2);
                let f = p - i as f64;
                Ok(x[i] * (1.0 - f) + x[i + 1] * f)
            } else {
                Ok((integral(p + half) - integral(p - half)) / (2.0 * half))
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 1PPS train as a record of clock offset `off` [s] and drift `ppm` sees it: 5 V pulses
    /// of 0.1 s whose falling edges are the GPS seconds, the one at GPS second `mark` at 8 V.
    pub(crate) fn pps(fs: f64, seconds: f64, off: f64, ppm: f64, mark: i64) -> Vec<f64> {
        let rate = 1.0 + ppm * 1e-6;
        (0..(fs * seconds) as usize)
            .map(|i| {
                let t = i as f64 / fs;
                let g = (t - off) / rate; // GPS time of this sample
                let next = g.ceil();
                if next - g < 0.1 && next - g > 0.0 {
                    if next as i64 == mark {
                        8.0
                    } else {
                        5.0
                    }
                } else {
                    0.0
                }
            })
            .collect()
    }

    #[test]
    fn offsets_and_drift_are_recovered() {
        // Sharp edges are quantised to the sampling, with the same phase every second when fs is
        // a whole number of hertz: the drift is resolved to about 1/(fs·T) (42 ppm at 20 Hz over
        // 20 minutes; a 20 Hz system should rather carry the GPS time itself).
        for (fs, seconds, off, ppm, tol) in [
            (1000.0, 300.0, 3.2, 50.0, 1.0),
            (20.0, 1200.0, -0.37, -200.0, 45.0),
            (20_000.0, 60.0, 0.0123, 0.0, 1.0),
        ] {
            let x = pps(fs, seconds, off, ppm, 10);
            let p = pulses(&x, 0.0, fs).unwrap();
            assert!(p.marked.is_some(), "{fs}");
            let c = fit_clock(&p).unwrap();
            // The mark is GPS 10 s: record time off + rate·10.
            let want = off + (1.0 + ppm * 1e-6) * 10.0;
            assert!(
                (c.offset - want).abs() < 0.6 / fs,
                "{fs}: {} vs {want}",
                c.offset
            );
            assert!(
                (c.drift_ppm() - ppm).abs() < tol,
                "{fs}: {} vs {ppm}",
                c.drift_ppm()
            );
        }
    }

    /// Issue 25, D8 and D9: a one-sample glitch higher than the mark is neither the mark nor
    /// an edge of the fit; a train of 0.7 s is not 1PPS.
    #[test]
    fn a_glitch_is_not_the_mark_and_a_slow_train_is_not_1pps() {
        let fs = 1000.0;
        let mut x = pps(fs, 30.0, 0.0, 0.0, 10);
        x[12_345] = 100.0;
        let p = pulses(&x, 0.0, fs).unwrap();
        let m = p.marked.expect("the mark");
        assert!((p.edges[m] - 10.0).abs() < 2.0 / fs, "{}", p.edges[m]);
        let c = fit_clock(&p).unwrap();
        // The mark is the 10 s pulse: the record's time there; the glitch's edge is not fitted.
        assert!(
            (c.offset - 10.0).abs() < 2.0 / fs && c.drift_ppm().abs() < 5.0,
            "{c:?}"
        );
        assert!(c.residual_rms < 1.0 / fs, "{c:?}");
        assert_eq!(c.pulses, 29, "{c:?}");
        // A train of one pulse every 0.7 s (the 10th at 8 V).
        let slow: Vec<f64> = (0..30_000)
            .map(|i| {
                let t = i as f64 / fs;
                let next = (t / 0.7).ceil() * 0.7;
                if next - t > 0.0 && next - t < 0.05 {
                    if ((next / 0.7).round() as i64) == 10 {
                        8.0
                    } else {
                        5.0
                    }
                } else {
                    0.0
                }
            })
            .collect();
        let e = fit_clock(&pulses(&slow, 0.0, fs).unwrap())
            .unwrap_err()
            .to_string();
        assert!(e.contains("sync pulse period") && e.contains("0.7"), "{e}");
    }

    #[test]
    fn resampling_interpolates_and_averages() {
        let fs = 100.0;
        let x: Vec<f64> = (0..1000).map(|i| i as f64 / fs * 2.0 + 1.0).collect(); // 2t + 1
        let c = Clock {
            offset: 1.5,
            rate: 1.0,
            residual_rms: 0.0,
            pulses: 2,
        };
        // Upsampling: exact on a line; record time = 1.5 + g.
        let g = [0.0, 0.123, 2.0];
        let y = resample(&x, 0.0, fs, &c, &g, 0.001).unwrap();
        for (gi, yi) in g.iter().zip(&y) {
            assert!((yi - (2.0 * (1.5 + gi) + 1.0)).abs() < 1e-9);
        }
        // Downsampling to 1 Hz: the mean over the second around each time, exactly the line's
        // value there (the mean of a linear interpolant over a centred interval).
        let y = resample(&x, 0.0, fs, &c, &[1.0, 3.0], 1.0).unwrap();
        assert!(
            (y[0] - 6.0).abs() < 1e-9 && (y[1] - 10.0).abs() < 1e-9,
            "{y:?}"
        );
        // A clock a hair fast at the same rate (interval 1.00005 samples): no staircase, the
        // line's value at every time (a zero-order hold would lag by up to a sample).
        let fast = Clock { rate: 1.00005, ..c };
        let g: Vec<f64> = (0..50).map(|i| 0.5 + i as f64 * 0.0137).collect();
        let y = resample(&x, 0.0, fs, &fast, &g, 1.0 / fs).unwrap();
        for (gi, yi) in g.iter().zip(&y) {
            let want = 2.0 * fast.record_time(*gi) + 1.0;
            assert!((yi - want).abs() < 1e-9, "{gi}: {yi} vs {want}");
        }
        // Near the record's ends the interval narrows and stays centred.
        let y = resample(&x, 0.0, fs, &c, &[-1.5 + 0.001], 1.0).unwrap();
        assert!((y[0] - (2.0 * 0.001 + 1.0)).abs() < 1e-9, "{y:?}");
        assert!(resample(&x, 0.0, fs, &c, &[20.0], 0.01).is_err());
    }

    #[test]
    fn a_train_without_a_mark_is_an_error() {
        let x: Vec<f64> = pps(100.0, 10.0, 0.0, 0.0, 1000);
        let p = pulses(&x, 0.0, 100.0).unwrap();
        assert_eq!(p.marked, None);
        assert!(fit_clock(&p).unwrap_err().to_string().contains("mark"));
        assert!(pulses(&[1.0; 50], 0.0, 10.0).is_err());
    }
}
