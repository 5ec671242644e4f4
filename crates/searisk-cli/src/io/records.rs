//! Measured records: the time-series CSV format, units, resampling, window selection and Froude
//! scaling.
//!
//! Format: the first column is `time_s`, then one column per channel named `name[unit]`, e.g.
//! `heave[m]`, `pitch[deg]`, `az_fp[m/s2]`. `#` lines are comments. Values are converted to SI
//! on reading (deg → rad, g → m/s², kN → N, …); the sampling must be uniform (to 0.1 % of the
//! step) unless the record is resampled.

use std::path::Path;

use anyhow::{bail, ensure, Context, Result};
use searisk::signal::scaling::Dimension;

/// One channel, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Name as in the header (without the unit).
    pub name: String,
    /// Unit as written in the header.
    pub unit_written: String,
    /// SI unit of `values`.
    pub unit: &'static str,
    /// What it measures (for Froude scaling).
    pub dimension: Dimension,
    /// Samples [SI].
    pub values: Vec<f64>,
}

/// A record: uniformly sampled channels.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Time of the first sample [s].
    pub t0: f64,
    /// Sampling frequency [Hz].
    pub fs: f64,
    /// Channels.
    pub channels: Vec<Channel>,
}

/// A unit: its SI unit, factor to SI and dimension.
pub fn unit(u: &str) -> Option<(&'static str, f64, Dimension)> {
    use std::f64::consts::PI;
    let d = PI / 180.0;
    Some(match u {
        "m" => ("m", 1.0, Dimension::Length),
        "cm" => ("m", 0.01, Dimension::Length),
        "mm" => ("m", 0.001, Dimension::Length),
        "s" => ("s", 1.0, Dimension::Time),
        "Hz" => ("Hz", 1.0, Dimension::Frequency),
        "m/s" => ("m/s", 1.0, Dimension::Velocity),
        "kn" => ("m/s", searisk::units::KNOT, Dimension::Velocity),
        "m/s2" => ("m/s2", 1.0, Dimension::Acceleration),
        "g" => ("m/s2", searisk::units::GRAVITY, Dimension::Acceleration),
        "rad" => ("rad", 1.0, Dimension::Angle),
        "deg" => ("rad", d, Dimension::Angle),
        "rad/s" => ("rad/s", 1.0, Dimension::AngularVelocity),
        "deg/s" => ("rad/s", d, Dimension::AngularVelocity),
        "rad/s2" => ("rad/s2", 1.0, Dimension::AngularAcceleration),
        "deg/s2" => ("rad/s2", d, Dimension::AngularAcceleration),
        "Pa" => ("Pa", 1.0, Dimension::Pressure),
        "kPa" => ("Pa", 1e3, Dimension::Pressure),
        "bar" => ("Pa", 1e5, Dimension::Pressure),
        "N" => ("N", 1.0, Dimension::Force),
        "kN" => ("N", 1e3, Dimension::Force),
        "N.m" | "Nm" => ("N.m", 1.0, Dimension::Moment),
        "kN.m" | "kNm" => ("N.m", 1e3, Dimension::Moment),
        "MN.m" | "MNm" => ("N.m", 1e6, Dimension::Moment),
        "kg" => ("kg", 1.0, Dimension::Mass),
        "t" => ("kg", 1e3, Dimension::Mass),
        "1" | "-" => ("1", 1.0, Dimension::None),
        // Indoor climate and sync channels (not Froude-scaled).
        "degC" => ("degC", 1.0, Dimension::None),
        "%" => ("%", 1.0, Dimension::None),
        "V" => ("V", 1.0, Dimension::None),
        _ => return None,
    })
}

/// Known unit names, for error messages.
pub const UNITS: &str =
    "m, cm, mm, s, Hz, m/s, kn, m/s2, g, rad, deg, rad/s, deg/s, rad/s2, deg/s2, Pa, kPa, \
bar, N, kN, N.m, kN.m, MN.m, kg, t, 1, degC, %, V";

fn parse_header(h: &str, col: usize, source: &str) -> Result<(String, String)> {
    let h = h.trim();
    let (Some(open), true) = (h.find('['), h.ends_with(']')) else {
        bail!(
            "{source}: column {}: `{h}` must be `name[unit]`, e.g. heave[m]",
            col + 1
        );
    };
    let name = h[..open].trim().to_string();
    let u = h[open + 1..h.len() - 1].trim().to_string();
    ensure!(
        !name.is_empty(),
        "{source}: column {}: `{h}` has no channel name",
        col + 1
    );
    Ok((name, u))
}

/// The largest magnitude of a record value in SI units: far above any measured quantity
/// (pressures in Pa reach 1e7), low enough that squares and sums in the spectra stay finite.
pub const MAX_VALUE: f64 = 1e100;

/// The most samples per channel after resampling (a 1 kHz record of 5.5 hours).
pub const MAX_SAMPLES: usize = 20_000_000;

/// The most values after resampling, over all channels and the time axis together: 5·10⁷
/// (400 MB), what the largest record file holds ([`crate::io::RECORD_FILE_LIMIT`], about 50
/// million values), so that resampling never makes a record larger than one that could be read.
/// [`MAX_SAMPLES`] alone bounds one channel: a file of a few hundred bytes with many channels
/// over a long span would otherwise resample into any amount of memory.
pub const MAX_RESAMPLED_VALUES: usize = 50_000_000;

/// Parses a record from CSV text; `source` names it in errors. `resample`: a new sampling
/// frequency [Hz] (linear interpolation), which also accepts non-uniform time stamps.
pub fn parse_record(text: &str, source: &str, resample: Option<f64>) -> Result<Record> {
    let mut rdr = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .with_context(|| format!("{source}: header"))?
        .clone();
    ensure!(
        headers.get(0) == Some("time_s"),
        "{source}: the first column must be `time_s`, found `{}`",
        headers.get(0).unwrap_or("")
    );
    ensure!(headers.len() >= 2, "{source}: no channels after time_s");
    let mut specs: Vec<(String, String, &str, f64, Dimension)> = Vec::new();
    // Names seen, in a set: one lookup per column (issue 25, D3: a scan of the earlier columns
    // was quadratic, 50 s for 200 000 columns).
    let mut seen = std::collections::HashSet::new();
    for (i, h) in headers.iter().enumerate().skip(1) {
        let (name, u) = parse_header(h, i, source)?;
        let Some((si, factor, dimension)) = unit(&u) else {
            bail!("{source}: column `{h}`: unknown unit `{u}`; known units: {UNITS}");
        };
        ensure!(
            seen.insert(name.clone()),
            "{source}: channel `{name}` appears twice"
        );
        specs.push((name, u, si, factor, dimension));
    }
    let mut time = Vec::new();
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); specs.len()];
    // One record buffer for every line (a new allocation per line cost a third of the parse).
    let mut rec = csv::StringRecord::new();
    while rdr
        .read_record(&mut rec)
        .with_context(|| format!("{source}: malformed line"))?
    {
        let line = rec.position().map_or(0, |p| p.line());
        ensure!(
            rec.len() == headers.len(),
            "{source}: line {line} has {} fields, the header {}",
            rec.len(),
            headers.len()
        );
        let num = |i: usize| -> Result<f64> {
            let s = rec.get(i).unwrap_or("");
            let v: f64 = s.parse().with_context(|| {
                format!(
                    "{source}: line {line}, column `{}`: `{s}` is not a number",
                    &headers[i]
                )
            })?;
            ensure!(
                v.is_finite(),
                "{source}: line {line}, column `{}`: {v} (missing samples must be filled or the record cut)",
                &headers[i]
            );
            Ok(v)
        };
        time.push(num(0)?);
        for (j, c) in cols.iter_mut().enumerate() {
            let v = num(j + 1)? * specs[j].3;
            ensure!(
                v.abs() <= MAX_VALUE,
                "{source}: line {line}, column `{}`: {v:e} in SI units is above the {MAX_VALUE:e} \
                 allowed (spectra square and sum the values)",
                &headers[j + 1]
            );
            c.push(v);
        }
    }
    ensure!(
        time.len() >= 8,
        "{source}: {} samples; a record needs at least 8",
        time.len()
    );
    for (i, w) in time.windows(2).enumerate() {
        ensure!(
            w[1] > w[0],
            "{source}: time_s must increase: sample {} has {} s after {} s",
            i + 2,
            w[1],
            w[0]
        );
    }
    let n = time.len();
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    let uniform = time
        .windows(2)
        .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-3 * dt);
    let (fs, cols) = match resample {
        Some(fs_new) => {
            ensure!(
                fs_new.is_finite() && fs_new > 0.0,
                "--resample {fs_new}: must be a positive frequency [Hz]"
            );
            let m = ((time[n - 1] - time[0]) * fs_new).floor() + 1.0;
            ensure!(
                m <= MAX_SAMPLES as f64,
                "--resample {fs_new}: {m:e} samples over the record's {} s; at most {MAX_SAMPLES} \
                 per channel (a lower frequency, or --start/--end)",
                time[n - 1] - time[0]
            );
            let values = m * (specs.len() + 1) as f64;
            ensure!(
                values <= MAX_RESAMPLED_VALUES as f64,
                "--resample {fs_new}: {m:e} samples × {} channels and the time axis = {values:e} \
                 values; at most {MAX_RESAMPLED_VALUES} in all (a lower frequency, or fewer channels)",
                specs.len()
            );
            let m = m as usize;
            let new_t: Vec<f64> = (0..m).map(|i| time[0] + i as f64 / fs_new).collect();
            let cols = cols.iter().map(|c| interpolate(&time, c, &new_t)).collect();
            (fs_new, cols)
        }
        None => {
            ensure!(
                uniform,
                "{source}: the sampling is not uniform (steps differ from the mean {dt} s by more than 0.1 %); \
                 give --resample HZ"
            );
            (1.0 / dt, cols)
        }
    };
    Ok(Record {
        t0: time[0],
        fs,
        channels: specs
            .into_iter()
            .zip(cols)
            .map(|((name, u, si, _, dimension), values)| Channel {
                name,
                unit_written: u,
                unit: si,
                dimension,
                values,
            })
            .collect(),
    })
}

/// Linear interpolation of (t, y) at `at` (inside [t₀, t_n]).
fn interpolate(t: &[f64], y: &[f64], at: &[f64]) -> Vec<f64> {
    let mut j = 0;
    at.iter()
        .map(|&x| {
            while j + 2 < t.len() && t[j + 1] < x {
                j += 1;
            }
            let u = ((x - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
            y[j] + u * (y[j + 1] - y[j])
        })
        .collect()
}

/// Reads a record file.
pub fn read_record(path: &Path, resample: Option<f64>) -> Result<Record> {
    let text = crate::io::read_text(path, "record", crate::io::RECORD_FILE_LIMIT)?;
    parse_record(&text, &path.display().to_string(), resample)
}

impl Record {
    /// Keeps the samples with start ≤ t ≤ end [s] (record time).
    pub fn select(&mut self, start: Option<f64>, end: Option<f64>) -> Result<()> {
        for (flag, v) in [("--start", start), ("--end", end)] {
            if let Some(v) = v {
                ensure!(v.is_finite(), "{flag} {v}: must be a finite time [s]");
            }
        }
        if let (Some(s), Some(e)) = (start, end) {
            ensure!(e > s, "--end {e} must be after --start {s} [s]");
        }
        let n = self.channels[0].values.len();
        let t = |i: usize| self.t0 + i as f64 / self.fs;
        // Sample indices as floats clamped to [0, n] before the cast, so that times far
        // outside the record (1e30 s) neither wrap nor overflow.
        let index = |time: f64| ((time - self.t0) * self.fs).clamp(0.0, n as f64);
        let i0 = start.map_or(0, |s| index(s).ceil() as usize);
        let i1 = end.map_or(n, |e| (index(e).floor() as usize + 1).min(n));
        // At least 8 samples kept, as the message says (issue 25, item 8: `i1 > i0 + 8` asked
        // for 9, and refused "8 samples of 8").
        ensure!(
            i1 >= i0 + 8,
            "--start/--end keep {} samples of {n} (record {} to {} s); a window needs at least 8",
            i1.saturating_sub(i0),
            self.t0,
            t(n - 1)
        );
        let t0 = t(i0);
        for c in &mut self.channels {
            c.values = c.values[i0..i1].to_vec();
        }
        self.t0 = t0;
        Ok(())
    }

    /// Removes each channel's least-squares straight line.
    pub fn detrend_linear(&mut self) {
        for c in &mut self.channels {
            c.values = searisk::signal::welch::detrend_linear(&c.values);
        }
    }

    /// Froude scaling from model to full scale: scale λ, density ratio ρ_ship/ρ_model. Time
    /// stretches by √λ (so f_s shrinks by √λ); each channel by its dimension's factor.
    pub fn froude_scale(&mut self, lambda: f64, density_ratio: f64) -> Result<()> {
        ensure!(
            lambda.is_finite() && (1e-3..=1e3).contains(&lambda),
            "--scale {lambda}: the model scale must be between 1e-3 and 1000"
        );
        let ts = Dimension::Time.froude_factor(lambda, density_ratio);
        self.fs /= ts;
        self.t0 *= ts;
        for c in &mut self.channels {
            let f = c.dimension.froude_factor(lambda, density_ratio);
            c.values.iter_mut().for_each(|v| *v *= f);
            if let Some(v) = c.values.iter().find(|v| v.abs() > MAX_VALUE) {
                bail!(
                    "--scale {lambda}: channel `{}` reaches {v:e} at full scale, above the \
                     {MAX_VALUE:e} allowed",
                    c.name
                );
            }
        }
        Ok(())
    }

    /// The channels a record command works on: those named (`--channel`), or, when none is
    /// named, every channel in the SI unit `unit`; an error where there is none, or where a named
    /// one is in another unit (`kind` names what is wanted, e.g. "acceleration channel (unit m/s2 or g)",
    /// `need` why, in the errors; `source` is the record's path).
    pub fn channels_in(
        &self,
        names: &[String],
        unit: &str,
        (kind, need): (&str, &str),
        source: &Path,
    ) -> Result<Vec<&Channel>> {
        let chosen: Vec<&Channel> = if names.is_empty() {
            self.channels.iter().filter(|c| c.unit == unit).collect()
        } else {
            names
                .iter()
                .map(|n| self.channel(n))
                .collect::<Result<_>>()?
        };
        if chosen.is_empty() {
            bail!("{}: no {kind}; name one with --channel", source.display());
        }
        for c in &chosen {
            if c.unit != unit {
                bail!(
                    "channel `{}` is in {} ({}); {need}",
                    c.name,
                    c.unit_written,
                    c.unit
                );
            }
        }
        Ok(chosen)
    }

    /// The channel named `name`.
    pub fn channel(&self, name: &str) -> Result<&Channel> {
        self.channels
            .iter()
            .find(|c| c.name == name)
            .with_context(|| {
                format!(
                    "no channel `{name}`; the record has {}",
                    self.channels
                        .iter()
                        .map(|c| c.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_units_and_fails_clearly() {
        let text = "# trial 3\ntime_s,heave[m],pitch[deg],az_fp[g]\n0,0.1,1,0.1\n0.05,0.2,2,0.2\n0.1,0.3,3,0.3\n\
                    0.15,0.2,2,0.1\n0.2,0.1,1,0\n0.25,0,0,0\n0.3,-0.1,-1,0\n0.35,-0.2,-2,0\n0.4,0,0,0\n";
        let r = parse_record(text, "t.csv", None).unwrap();
        assert!((r.fs - 20.0).abs() < 1e-9);
        let p = r.channel("pitch").unwrap();
        assert_eq!((p.unit, p.unit_written.as_str()), ("rad", "deg"));
        assert!((p.values[2] - 3f64.to_radians()).abs() < 1e-15);
        assert!((r.channel("az_fp").unwrap().values[0] - 0.981).abs() < 1e-12);
        assert!(r
            .channel("roll")
            .unwrap_err()
            .to_string()
            .contains("heave, pitch, az_fp"));
        let err = |t: &str| parse_record(t, "t.csv", None).unwrap_err().to_string();
        assert!(err("t,heave[m]\n0,1\n").contains("time_s"));
        assert!(err("time_s,heave[furlong]\n0,1\n").contains("unknown unit `furlong`"));
        assert!(err("time_s,heave\n0,1\n").contains("name[unit]"));
        assert!(err(&text.replace("0.3,3,0.3", "x,3,0.3")).contains("line 5"));
        assert!(err(&text.replace("0.15,0.2", "0.17,0.2")).contains("--resample"));
        let r = parse_record(&text.replace("0.15,0.2", "0.17,0.2"), "t.csv", Some(10.0)).unwrap();
        assert_eq!(r.channels[0].values.len(), 5);
    }

    /// Found while fuzzing (fuzz/, target `record`, a hand-made input: libFuzzer's own 10⁶ runs
    /// did not reach it): 40 channels over 595 000 s resampled at 32 Hz are 19 million samples
    /// each, under [`MAX_SAMPLES`], but 6 GB in all from a file of under 1 KB. The total is now
    /// checked before anything is allocated.
    #[test]
    fn resampling_is_bounded_over_all_channels() {
        let k = 40;
        let mut text = String::from("time_s");
        for i in 0..k {
            text += &format!(",c{i}[m]");
        }
        for j in 0..8 {
            text += &format!("\n{}{}", j * 85_000, ",0".repeat(k));
        }
        let e = parse_record(&text, "t.csv", Some(32.0))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--resample 32")
                && e.contains("40 channels")
                && e.contains("at most 50000000"),
            "{e}"
        );
        // One channel at 1 kHz over the same span meets the per-channel limit first.
        let one: String = (0..8).map(|j| format!("{},0\n", j * 85_000)).collect();
        let e = parse_record(&format!("time_s,a[m]\n{one}"), "t.csv", Some(1e3))
            .unwrap_err()
            .to_string();
        assert!(e.contains("at most 20000000 per channel"), "{e}");
    }

    #[test]
    fn froude_scaling_and_selection() {
        let mut text = String::from("time_s,heave[m],az[m/s2],m[kN.m]\n");
        for i in 0..100 {
            text += &format!("{},{},{},{}\n", i as f64 * 0.01, 0.01 * i as f64, 1.0, 2.0);
        }
        let mut r = parse_record(&text, "m.csv", None).unwrap();
        r.froude_scale(25.0, 1.025).unwrap();
        assert!((r.fs - 100.0 / 5.0).abs() < 1e-9);
        assert!((r.channels[0].values[10] - 0.1 * 25.0).abs() < 1e-12);
        assert_eq!(r.channels[1].values[0], 1.0);
        assert!((r.channels[2].values[0] - 2000.0 * 25f64.powi(4) * 1.025).abs() < 1e-3);
        r.select(Some(0.5), Some(1.0)).unwrap();
        assert!(r.channels[0].values.len() > 8);
        assert!(r.select(Some(10.0), None).is_err());
    }
}
