//! Zero up-crossing analysis of a record: individual waves (heights, periods, crests, troughs),
//! H1/3, H_max, the mean period, level up-crossings and peaks over a threshold.
//!
//! Definitions (IAHR/PIANC wave-statistics conventions; MHKiT's zero-crossing analysis): the
//! mean is removed, a wave runs from one zero up-crossing to the next, crossing instants are
//! linearly interpolated, the height is crest + trough (crest = max, trough = −min within the
//! wave). Samples before the first and after the last up-crossing are not a wave.

/// One individual wave.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Wave {
    /// Zero up-crossing period [s].
    pub period: f64,
    /// Height = crest + trough.
    pub height: f64,
    /// Crest (maximum above the mean).
    pub crest: f64,
    /// Trough depth (minimum below the mean, positive).
    pub trough: f64,
}

/// Crossing statistics of a record.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CrossingStats {
    /// The individual waves.
    pub waves: Vec<Wave>,
    /// Mean of the record.
    pub mean: f64,
    /// Standard deviation (population).
    pub std: f64,
}

impl CrossingStats {
    /// Mean height of the highest third of the waves, H1/3; `None` with fewer than 3 waves.
    pub fn h_one_third(&self) -> Option<f64> {
        let mut h: Vec<f64> = self.waves.iter().map(|w| w.height).collect();
        if h.len() < 3 {
            return None;
        }
        h.sort_by(|a, b| b.total_cmp(a));
        let k = h.len() / 3;
        Some(h[..k].iter().sum::<f64>() / k as f64)
    }

    /// Mean zero up-crossing period [s]; `None` without waves.
    pub fn mean_period(&self) -> Option<f64> {
        (!self.waves.is_empty())
            .then(|| self.waves.iter().map(|w| w.period).sum::<f64>() / self.waves.len() as f64)
    }

    /// Largest height.
    pub fn h_max(&self) -> Option<f64> {
        self.waves.iter().map(|w| w.height).reduce(f64::max)
    }

    /// Spectral significant height estimate H_m0 = 4σ.
    pub fn hm0(&self) -> f64 {
        4.0 * self.std
    }

    /// Fraction of crests above `a` and its Rayleigh prediction exp(−a²/(2σ²)) (narrow band).
    pub fn crest_exceedance(&self, a: f64) -> (f64, f64) {
        let n = self.waves.len().max(1) as f64;
        let observed = self.waves.iter().filter(|w| w.crest > a).count() as f64 / n;
        let rayleigh = if self.std > 0.0 {
            (-a * a / (2.0 * self.std * self.std)).exp()
        } else {
            0.0
        };
        (observed, rayleigh)
    }
}

/// Mean and population standard deviation.
pub fn mean_std(x: &[f64]) -> (f64, f64) {
    if x.is_empty() {
        return (0.0, 0.0);
    }
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    (
        m,
        (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n).sqrt(),
    )
}

/// Zero up-crossing analysis of x sampled at `fs` [Hz].
pub fn zero_crossings(x: &[f64], fs: f64) -> CrossingStats {
    let (mean, std) = mean_std(x);
    let y: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let mut ups: Vec<(usize, f64)> = Vec::new();
    for i in 1..y.len() {
        if y[i - 1] < 0.0 && y[i] >= 0.0 {
            let frac = -y[i - 1] / (y[i] - y[i - 1]);
            ups.push((i, (i as f64 - 1.0 + frac) / fs));
        }
    }
    let waves = ups
        .windows(2)
        .map(|p| {
            let seg = &y[p[0].0..p[1].0];
            let crest = seg.iter().cloned().fold(f64::MIN, f64::max);
            let trough = -seg.iter().cloned().fold(f64::MAX, f64::min);
            Wave {
                period: p[1].1 - p[0].1,
                height: crest + trough,
                crest,
                trough,
            }
        })
        .collect();
    CrossingStats { waves, mean, std }
}

/// Number of up-crossings of `level` (deck wetness from relative motion above the freeboard).
pub fn upcrossings(x: &[f64], level: f64) -> usize {
    x.windows(2)
        .filter(|w| w[0] < level && w[1] >= level)
        .count()
}

/// Number of local maxima above `threshold`, one per excursion above it (slams from pressure
/// or acceleration peaks).
pub fn peaks_over(x: &[f64], threshold: f64) -> usize {
    let mut count = 0;
    let mut above = false;
    for &v in x {
        if v > threshold && !above {
            count += 1;
            above = true;
        } else if v <= threshold {
            above = false;
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_sinusoid_has_its_height_and_period() {
        let fs = 50.0;
        let x: Vec<f64> = (0..5000)
            .map(|i| 2.0 + 1.5 * (2.0 * PI * 0.4 * i as f64 / fs).sin())
            .collect();
        let s = zero_crossings(&x, fs);
        assert!((s.mean - 2.0).abs() < 1e-3);
        // 40 cycles starting at an up-crossing: 39 detected crossings (t = 2.5 … 97.5 s), 38 waves.
        assert_eq!(s.waves.len(), 38);
        for w in &s.waves {
            assert!((w.period - 2.5).abs() < 1e-6, "{w:?}");
            assert!((w.height - 3.0).abs() < 2e-3 && (w.crest - 1.5).abs() < 2e-3);
        }
        assert!((s.h_one_third().unwrap() - 3.0).abs() < 2e-3);
        assert!((s.std - 1.5 / 2f64.sqrt()).abs() < 1e-3);
        // 40 cycles cross 1.0 above the mean once each (the first starts at the mean, going up).
        assert_eq!(upcrossings(&x, 3.0), 40);
        assert_eq!(peaks_over(&x, 3.4), 40);
        assert_eq!(peaks_over(&x, 3.6), 0);
    }
}
