//! `searisk analyze` and `searisk rao-from-records`: spectra, statistics and transfer functions
//! of measured records.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use searisk::signal::crossing::zero_crossings;
use searisk::signal::{welch, WelchOptions, Window};

use crate::args::RecordArgs;
use crate::io::records::{read_record, Record};
use crate::io::{header, write_files, Format, Table};
use crate::plot::{self, Panel, Series};

impl RecordArgs {
    /// Reads and prepares a record.
    pub fn load(&self, path: &std::path::Path) -> Result<Record> {
        let mut r = read_record(path, self.resample)?;
        r.select(self.start, self.end)?;
        if let Some(l) = self.scale {
            r.froude_scale(l, if self.fresh_water { 1.025 } else { 1.0 })?;
        }
        if self.detrend_linear {
            r.detrend_linear();
        }
        Ok(r)
    }

    /// Header lines describing the preparation.
    pub fn describe(&self, r: &Record) -> Vec<String> {
        let n = r.channels.first().map_or(0, |c| c.values.len());
        let mut v = vec![format!(
            "record: {n} samples at {:.6} Hz ({:.1} s) from t = {} s",
            r.fs,
            n as f64 / r.fs,
            r.t0
        )];
        if let Some(l) = self.scale {
            v.push(format!(
                "Froude-scaled from model scale 1:{l}{} (values in full-scale SI)",
                if self.fresh_water {
                    ", fresh to salt water"
                } else {
                    ""
                }
            ));
        }
        if self.detrend_linear {
            v.push("linear trend removed per channel".into());
        }
        v
    }
}

/// The Welch windows of `--window` (`analyze`, `rao-from-records`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum WindowArg {
    /// Flat-top (the report's Appendix 1).
    Flattop,
    /// Hann (scipy's default).
    Hann,
    /// Rectangular.
    Boxcar,
}

impl From<WindowArg> for Window {
    fn from(w: WindowArg) -> Self {
        match w {
            WindowArg::Flattop => Window::Flattop,
            WindowArg::Hann => Window::Hann,
            WindowArg::Boxcar => Window::Boxcar,
        }
    }
}

/// Arguments of `searisk analyze`.
#[derive(Args, Debug)]
pub struct AnalyzeArgs {
    /// Record CSV: `time_s`, then `name[unit]` columns.
    pub record: PathBuf,
    /// Channels to analyse (default all).
    #[arg(long = "channel", value_name = "NAME")]
    pub channels: Vec<String>,
    /// Window: flattop (the report's Appendix 1), hann (scipy's default) or boxcar.
    #[arg(long, value_name = "W", value_enum, default_value = "hann")]
    pub window: WindowArg,
    /// Welch segment length [samples] (scipy default 256; 50 % overlap).
    #[arg(long, value_name = "N", default_value_t = 256)]
    pub nperseg: usize,
    /// Event threshold CH:LEVEL (level in the channel's unit as written): counts up-crossings
    /// and separate peaks above it (slams from pressure or acceleration, green water from
    /// relative motion) into events.csv. Repeatable.
    #[arg(long = "threshold", value_name = "CH:LEVEL")]
    pub thresholds: Vec<String>,
    /// Channels to split into their wave-frequency and high-frequency (whipping) parts: rows
    /// `<channel>_wave` and `<channel>_whipping` in stats.csv and extremes.csv, and
    /// whipping.csv (docs/records.md). Repeatable.
    #[arg(long = "whipping", value_name = "CH")]
    pub whipping: Vec<String>,
    /// Split frequency of --whipping [Hz]; default the PSD's valley between the wave peak and
    /// the vibration peak.
    #[arg(long, value_name = "F")]
    pub split_frequency_hz: Option<f64>,
    /// Slam detection CH:LEVEL (level in the channel's unit as written): every slam's start,
    /// peak, rise time, duration and impulse into slams.csv, and the count per hour. Repeatable.
    #[arg(long = "slams", value_name = "CH:LEVEL")]
    pub slams: Vec<String>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output folder for psd.csv, stats.csv, extremes.csv, events.csv and psd.svg.
    #[arg(long, value_name = "DIR", default_value = "searisk-out")]
    pub out: PathBuf,
    /// Format of the statistics printed on standard output.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Columns of `stats.csv` (fixed names that scripts rely on; docs/records.md).
pub const RECORD_STATS_COLUMNS: [&str; 9] = [
    "channel", "mean", "std", "hm0", "h13", "tz_s", "max", "min", "unit",
];

/// `searisk analyze`.
pub fn run(a: &AnalyzeArgs) -> Result<String> {
    let r = a.prep.load(&a.record)?;
    let window = Window::from(a.window);
    anyhow::ensure!(a.nperseg >= 8, "--nperseg {}: at least 8", a.nperseg);
    let opt = WelchOptions {
        window,
        nperseg: a.nperseg,
        noverlap: None,
    };
    let chosen: Vec<&crate::io::records::Channel> = if a.channels.is_empty() {
        r.channels.iter().collect()
    } else {
        a.channels
            .iter()
            .map(|n| r.channel(n))
            .collect::<Result<_>>()?
    };
    let mut extra = a.prep.describe(&r);
    extra.push(format!(
        "Welch: {} window (periodic), nperseg {}, 50 % overlap, constant detrend per segment, one-sided density \
         (scipy.signal.welch conventions)",
        window.name(),
        opt.nperseg.min(chosen[0].values.len())
    ));
    extra.push("stats: hm0 = 4 std; h13 = mean of the highest third of zero up-crossing heights; tz_s = mean \
        zero up-crossing period".into());
    let mut psd = Table::new(header(&extra), &["frequency_hz", "channel", "psd", "unit"]);
    let mut stats = Table::new(header(&extra), &RECORD_STATS_COLUMNS);
    let mut extremes = Table::new(
        header(&extra),
        &[
            "channel",
            "waves",
            "crest_max",
            "crest_mpm_rayleigh",
            "exceed_2std_observed",
            "exceed_2std_rayleigh",
            "unit",
        ],
    );
    // The whipping split: each --whipping channel adds its two parts as derived channels.
    let mut derived: Vec<crate::io::records::Channel> = Vec::new();
    let mut whipping = Table::new(
        header(&extra),
        &[
            "channel",
            "split_frequency_hz",
            "max",
            "max_wave",
            "whipping_share_of_max",
            "min",
            "min_wave",
            "whipping_share_of_min",
            "unit",
        ],
    );
    for name in &a.whipping {
        let c = r.channel(name)?;
        let split = match a.split_frequency_hz {
            Some(f) => f,
            None => {
                let p = welch(&c.values, r.fs, &opt)?;
                let f_wave = 0.5; // wave peaks of ships lie below 0.5 Hz at full scale
                searisk::signal::impulsive::valley_frequency(&p.frequency, &p.real(), f_wave)
                    .with_context(|| {
                        format!(
                            "--whipping {name}: no spectral valley between a wave peak below {f_wave} Hz and a \
                             vibration peak; give --split-frequency-hz"
                        )
                    })?
            }
        };
        let sp = searisk::signal::impulsive::whipping_split(&c.values, r.fs, split)
            .with_context(|| format!("--whipping {name}"))?;
        let mx = |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max);
        let mn = |v: &[f64]| v.iter().cloned().fold(f64::MAX, f64::min);
        // The whipping's share of an extreme, 0 to 1 (issue 25, item 8): where the wave part
        // alone reaches further than the total (a clipped trough, whipping against it), the
        // whipping added nothing to that extreme, so 0, not a negative share.
        let share =
            |total: f64, wave: f64| (total != 0.0).then(|| (1.0 - wave / total).clamp(0.0, 1.0));
        whipping.rows.push(vec![
            c.name.clone().into(),
            split.into(),
            mx(&c.values).into(),
            mx(&sp.wave).into(),
            share(mx(&c.values), mx(&sp.wave)).into(),
            mn(&c.values).into(),
            mn(&sp.wave).into(),
            share(mn(&c.values), mn(&sp.wave)).into(),
            c.unit.into(),
        ]);
        for (suffix, values) in [("wave", sp.wave), ("whipping", sp.whipping)] {
            derived.push(crate::io::records::Channel {
                name: format!("{}_{suffix}", c.name),
                values,
                ..c.clone()
            });
        }
    }
    let chosen: Vec<&crate::io::records::Channel> = chosen.into_iter().chain(&derived).collect();
    let mut panels = Vec::new();
    for c in &chosen {
        let p = welch(&c.values, r.fs, &opt)?;
        let unit = format!("{}2/Hz", c.unit);
        for (f, v) in p.frequency.iter().zip(p.real()) {
            psd.rows.push(vec![
                (*f).into(),
                c.name.clone().into(),
                v.into(),
                unit.clone().into(),
            ]);
        }
        let s = zero_crossings(&c.values, r.fs);
        let max = c.values.iter().cloned().fold(f64::MIN, f64::max);
        let min = c.values.iter().cloned().fold(f64::MAX, f64::min);
        stats.rows.push(vec![
            c.name.clone().into(),
            s.mean.into(),
            s.std.into(),
            s.hm0().into(),
            s.h_one_third().into(),
            s.mean_period().into(),
            max.into(),
            min.into(),
            c.unit.into(),
        ]);
        let n = s.waves.len();
        let crest_max = s.waves.iter().map(|w| w.crest).fold(0.0, f64::max);
        let (obs, ray) = s.crest_exceedance(2.0 * s.std);
        extremes.rows.push(vec![
            c.name.clone().into(),
            (n as f64).into(),
            crest_max.into(),
            // Most probable largest of N Rayleigh crests, eq. (7.1) with N = waves.
            (n > 1)
                .then(|| s.std * (2.0 * (n as f64).ln()).sqrt())
                .into(),
            obs.into(),
            ray.into(),
            c.unit.into(),
        ]);
        panels.push(Panel {
            title: c.name.clone(),
            x_label: "frequency [Hz]".into(),
            y_label: format!("PSD [{unit}]"),
            series: vec![Series {
                label: format!("Welch, {}", window.name()),
                points: p.frequency.iter().copied().zip(p.real()).collect(),
            }],
        });
    }
    let svg = plot::panels(
        &format!("{}: spectral density", a.record.display()),
        &panels,
        2,
    )?;
    let mut events = Table::new(
        header(&extra),
        &[
            "channel",
            "level",
            "upcrossings",
            "peaks_over",
            "rate_per_hour",
            "unit",
        ],
    );
    for th in &a.thresholds {
        let (c, lv) = channel_level(&r, "--threshold", th)?;
        let up = searisk::signal::crossing::upcrossings(&c.values, lv);
        let peaks = searisk::signal::crossing::peaks_over(&c.values, lv);
        let hours = c.values.len() as f64 / r.fs / 3600.0;
        events.rows.push(vec![
            c.name.clone().into(),
            lv.into(),
            (up as f64).into(),
            (peaks as f64).into(),
            (up as f64 / hours).into(),
            c.unit.into(),
        ]);
    }
    let mut slams = Table::new(
        header(&extra),
        &[
            "channel",
            "level",
            "start_s",
            "peak",
            "peak_time_s",
            "rise_time_s",
            "duration_s",
            "impulse",
            "unit",
        ],
    );
    for th in &a.slams {
        let (c, lv) = channel_level(&r, "--slams", th)?;
        let found = searisk::signal::impulsive::detect_slams(&c.values, r.fs, lv)?;
        let hours = c.values.len() as f64 / r.fs / 3600.0;
        events.rows.push(vec![
            format!("{}_slams", c.name).into(),
            lv.into(),
            (found.len() as f64).into(),
            (found.len() as f64).into(),
            (found.len() as f64 / hours).into(),
            c.unit.into(),
        ]);
        for sl in found {
            slams.rows.push(vec![
                c.name.clone().into(),
                lv.into(),
                sl.start.into(),
                sl.peak.into(),
                sl.peak_time.into(),
                sl.rise_time.into(),
                sl.duration.into(),
                sl.impulse.into(),
                c.unit.into(),
            ]);
        }
    }
    let mut files = vec![
        ("psd.csv", psd.csv()?),
        ("stats.csv", stats.csv()?),
        ("extremes.csv", extremes.csv()?),
        ("psd.svg", svg),
    ];
    if !a.thresholds.is_empty() || !a.slams.is_empty() {
        files.push(("events.csv", events.csv()?));
    }
    if !a.slams.is_empty() {
        files.push(("slams.csv", slams.csv()?));
    }
    if !a.whipping.is_empty() {
        files.push(("whipping.csv", whipping.csv()?));
    }
    write_files(&a.out, &files, stats.render(a.format)?, a.format)
}

/// The channel and the level in SI of a `CH:LEVEL` argument of option `flag` (the level in the
/// channel's unit as written).
pub(crate) fn channel_level<'r>(
    r: &'r crate::io::records::Record,
    flag: &str,
    spec: &str,
) -> Result<(&'r crate::io::records::Channel, f64)> {
    let (name, level) = spec
        .rsplit_once(':')
        .with_context(|| format!("{flag} {spec}: expected CH:LEVEL"))?;
    let level: f64 = level
        .parse()
        .with_context(|| format!("{flag} {spec}: `{level}` is not a number"))?;
    anyhow::ensure!(
        level.is_finite() && level.abs() <= crate::io::records::MAX_VALUE,
        "{flag} {spec}: the level must be a finite number of at most {:e} in magnitude",
        crate::io::records::MAX_VALUE
    );
    let c = r.channel(name)?;
    let factor = crate::io::records::unit(&c.unit_written).map_or(1.0, |u| u.1);
    Ok((c, level * factor))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    #[test]
    fn window_words_are_the_library_names() {
        for w in WindowArg::value_variants() {
            let name = w.to_possible_value().unwrap();
            assert_eq!(
                Window::from_name(name.get_name()).unwrap(),
                Window::from(*w)
            );
        }
    }
}
