//! `searisk analyze` and `searisk rao-from-records`: spectra, statistics and transfer functions
//! of measured records.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use searisk::signal::crossing::zero_crossings;
use searisk::signal::transfer::{
    absolute_frequencies, encounter_frequency, h1, harmonic_fit, refer_to_amidships,
};
use searisk::signal::{welch, WelchOptions, Window};

use crate::inputs;
use crate::output::{header, write_files, Format, Table};
use crate::plot::{self, Panel, Series};
use crate::records::{read_record, Record};

/// Record preparation shared by the record commands.
#[derive(Args, Debug, Clone)]
pub struct RecordArgs {
    /// Resample to this frequency [Hz] by linear interpolation (needed for non-uniform time
    /// stamps).
    #[arg(long, value_name = "HZ")]
    pub resample: Option<f64>,
    /// Keep samples from this time [s].
    #[arg(long, value_name = "S")]
    pub start: Option<f64>,
    /// Keep samples up to this time [s].
    #[arg(long, value_name = "S")]
    pub end: Option<f64>,
    /// Remove each channel's least-squares line before the analysis (Welch also removes each
    /// segment's mean, as scipy's default detrend "constant").
    #[arg(long)]
    pub detrend_linear: bool,
    /// Model scale λ: Froude-scale the record to full scale (time × √λ, lengths × λ, …).
    #[arg(long, value_name = "LAMBDA")]
    pub scale: Option<f64>,
    /// With --scale: the model was tested in fresh water (forces × 1025/1000).
    #[arg(long)]
    pub fresh_water: bool,
}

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

/// Arguments of `searisk analyze`.
#[derive(Args, Debug)]
pub struct AnalyzeArgs {
    /// Record CSV: `time_s`, then `name[unit]` columns.
    pub record: PathBuf,
    /// Channels to analyse (default all).
    #[arg(long = "channel", value_name = "NAME")]
    pub channels: Vec<String>,
    /// Window: flattop (the report's Appendix 1), hann (scipy's default) or boxcar.
    #[arg(long, value_name = "W", default_value = "hann")]
    pub window: String,
    /// Welch segment length [samples] (scipy default 256; 50 % overlap).
    #[arg(long, value_name = "N", default_value_t = 256)]
    pub nperseg: usize,
    /// Event threshold CH:LEVEL (level in the channel's unit as written): counts up-crossings
    /// and separate peaks above it (slams from pressure or acceleration, green water from
    /// relative motion) into events.csv. Repeatable.
    #[arg(long = "threshold", value_name = "CH:LEVEL")]
    pub thresholds: Vec<String>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output folder for psd.csv, stats.csv, extremes.csv, events.csv and psd.svg.
    #[arg(long, value_name = "DIR", default_value = "searisk-out")]
    pub out: PathBuf,
    /// Format of the statistics printed on standard output.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Columns of `stats.csv` (fixed by the issue).
pub const RECORD_STATS_COLUMNS: [&str; 9] = [
    "channel", "mean", "std", "hm0", "h13", "tz_s", "max", "min", "unit",
];

/// `searisk analyze`.
pub fn analyze(a: &AnalyzeArgs) -> Result<String> {
    let r = a.prep.load(&a.record)?;
    let window = Window::from_name(&a.window).context("--window")?;
    anyhow::ensure!(a.nperseg >= 8, "--nperseg {}: at least 8", a.nperseg);
    let opt = WelchOptions {
        window,
        nperseg: a.nperseg,
        noverlap: None,
    };
    let chosen: Vec<&crate::records::Channel> = if a.channels.is_empty() {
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
        let (name, level) = th
            .rsplit_once(':')
            .with_context(|| format!("--threshold {th}: expected CH:LEVEL"))?;
        let level: f64 = level
            .parse()
            .with_context(|| format!("--threshold {th}: `{level}` is not a number"))?;
        let c = r.channel(name)?;
        let factor = crate::records::unit(&c.unit_written).map_or(1.0, |u| u.1);
        let lv = level * factor;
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
    let mut files = vec![
        ("psd.csv", psd.csv()?),
        ("stats.csv", stats.csv()?),
        ("extremes.csv", extremes.csv()?),
        ("psd.svg", svg),
    ];
    if !a.thresholds.is_empty() {
        files.push(("events.csv", events.csv()?));
    }
    write_files(&a.out, &files, stats.render(a.format)?, a.format)
}

/// Arguments of `searisk rao-from-records`.
#[derive(Args, Debug)]
pub struct RaoFromRecordsArgs {
    /// Record CSV.
    pub record: PathBuf,
    /// The wave channel (input).
    #[arg(long, value_name = "CH")]
    pub wave: String,
    /// The response channel (output).
    #[arg(long, value_name = "CH")]
    pub response: String,
    /// Welch segment length [samples] (50 % overlap).
    #[arg(long, value_name = "N", default_value_t = 256)]
    pub nperseg: usize,
    /// Window: hann, flattop or boxcar.
    #[arg(long, value_name = "W", default_value = "hann")]
    pub window: String,
    /// Regular-wave run: fit amplitude and phase at one frequency by least squares instead of
    /// H1 (the `coherence` column then holds the fraction of the response variance the
    /// harmonic explains).
    #[arg(long)]
    pub regular: bool,
    /// With --regular: the (encounter) frequency [Hz]; default the wave channel's periodogram
    /// peak refined by the fit.
    #[arg(long, value_name = "F", requires = "regular")]
    pub frequency_hz: Option<f64>,
    /// Wave probe position x [m] from amidships (forward +), ship-fixed: the transfer function
    /// is referred to the wave at amidships. Needs --speed-kn and --heading-deg.
    #[arg(long, value_name = "X", requires_all = ["speed_kn", "heading_deg"])]
    pub probe_x_m: Option<f64>,
    /// Ship speed [kn] (for --probe-x-m).
    #[arg(long, value_name = "V")]
    pub speed_kn: Option<f64>,
    /// Heading β [deg] (for --probe-x-m).
    #[arg(long, value_name = "BETA")]
    pub heading_deg: Option<f64>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// The wave-probe correction of `rao-from-records`: e^{−iσkx_p cos β} at the wave frequency
/// of encounter frequency f [Hz]; `None` where f maps to several wave frequencies.
fn probe_shift(x: f64, speed: f64, beta: f64, f: f64) -> Option<searisk::Complex64> {
    let g = searisk::units::GRAVITY;
    let we = 2.0 * std::f64::consts::PI * f;
    let roots = absolute_frequencies(we, speed, beta.cos(), g);
    let [w] = roots[..] else { return None };
    let sigma = encounter_frequency(w, speed, beta.cos(), g).signum();
    let sigma = if sigma == 0.0 { 1.0 } else { sigma };
    Some(refer_to_amidships(
        searisk::Complex64::new(1.0, 0.0),
        w * w / g,
        x,
        beta.cos(),
        sigma,
    ))
}

/// Regular-wave fit: (frequency, response/wave complex ratio, explained fraction).
fn regular_fit(
    x: &[f64],
    y: &[f64],
    fs: f64,
    f: Option<f64>,
) -> Result<(f64, searisk::Complex64, f64)> {
    let f = match f {
        Some(f) => f,
        None => {
            let p = searisk::signal::periodogram(x, fs, Window::Hann)?;
            let k = p.peak_index();
            // Refine within ±1 bin by maximising the fitted wave amplitude.
            let (mut lo, mut hi) = (
                (k as f64 - 1.0).max(0.5) * p.resolution(),
                (k as f64 + 1.0) * p.resolution(),
            );
            for _ in 0..60 {
                let (a, b) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
                if harmonic_fit(x, fs, a)?.norm() < harmonic_fit(x, fs, b)?.norm() {
                    lo = a;
                } else {
                    hi = b;
                }
            }
            0.5 * (lo + hi)
        }
    };
    let (zx, zy) = (harmonic_fit(x, fs, f)?, harmonic_fit(y, fs, f)?);
    anyhow::ensure!(
        zx.norm() > 0.0,
        "the wave channel has no component at {f} Hz"
    );
    let (_, sy) = searisk::signal::crossing::mean_std(y);
    let explained = if sy > 0.0 {
        (zy.norm_sqr() / 2.0 / (sy * sy)).min(1.0)
    } else {
        0.0
    };
    Ok((f, zy / zx, explained))
}

/// `searisk rao-from-records`.
pub fn rao_from_records(a: &RaoFromRecordsArgs) -> Result<String> {
    let r = a.prep.load(&a.record)?;
    let (x, y) = (r.channel(&a.wave)?, r.channel(&a.response)?);
    let opt = WelchOptions::new(Window::from_name(&a.window).context("--window")?, a.nperseg);
    let mut t = if a.regular {
        let (f, h, explained) = regular_fit(&x.values, &y.values, r.fs, a.frequency_hz)?;
        vec![searisk::signal::transfer::TransferPoint {
            frequency: f,
            h,
            coherence: explained,
        }]
    } else {
        h1(&x.values, &y.values, r.fs, &opt)?
    };
    let mut extra = a.prep.describe(&r);
    if a.regular {
        extra.push("regular-wave run: least-squares harmonic fit of both channels; coherence column = fraction \
            of the response variance explained by the harmonic".into());
    }
    if let (Some(xp), Some(kn), Some(b)) = (a.probe_x_m, a.speed_kn, a.heading_deg) {
        let (v, beta) = (searisk::units::knots_to_ms(kn), inputs::heading(b)?);
        let before = t.len();
        t = t
            .into_iter()
            .filter_map(|p| {
                probe_shift(xp, v, beta, p.frequency)
                    .map(|s| searisk::signal::transfer::TransferPoint { h: p.h * s, ..p })
            })
            .collect();
        extra.push(format!(
            "wave referred from the probe at x = {xp} m to amidships (e^(-i sigma k x cos beta)) at {kn} kn, heading {b}              deg; {} frequencies with several wave frequencies dropped",
            before - t.len()
        ));
    }
    extra.push(format!(
        "H1 = Pxy/Pxx of `{}` [{}] per `{}` [{}] (encounter frequency as recorded); coherence = |Pxy|^2/(Pxx Pyy); \
         phase = response lead over the wave",
        y.name, y.unit, x.name, x.unit
    ));
    let mut table = Table::new(
        header(&extra),
        &["frequency_hz", "amplitude", "phase_deg", "coherence"],
    );
    for p in &t {
        table.rows.push(vec![
            p.frequency.into(),
            p.h.norm().into(),
            p.h.arg().to_degrees().into(),
            p.coherence.into(),
        ]);
    }
    table.render(a.format)
}
