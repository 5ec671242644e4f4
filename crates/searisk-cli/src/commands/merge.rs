//! `searisk merge A.csv B.csv ... --sync-channel NAME --out M.csv`: records of several
//! acquisition systems aligned by a shared 1PPS pulse train (or absolute time stamps), their
//! offsets and drifts reported, and resampled onto one time base (docs/records.md#merge;
//! issue 17, item 5).

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use searisk::signal::sync::{fit_clock, pulses, resample, Clock};

use crate::io::records::{read_record, unit, Record, MAX_RESAMPLED_VALUES};
use crate::io::{header, write_atomic, Format, Table};

/// Arguments of `searisk merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Record CSVs (the first is the reference for the default rate).
    #[arg(required = true, num_args = 2..)]
    pub records: Vec<PathBuf>,
    /// The sync channel every record has (1PPS with one marked pulse). Without it the records'
    /// time_s are taken as one absolute clock.
    #[arg(long, value_name = "NAME")]
    pub sync_channel: Option<String>,
    /// GPS time of the marked pulse [s] (the output's time_s at the mark; default 0), the same
    /// pulse in every record.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.0,
        conflicts_with = "mark_times_s"
    )]
    pub mark_time_s: f64,
    /// GPS times of each record's own marked pulse [s], one per record in order (records whose
    /// marks are different pulses, e.g. a short record triggered later).
    #[arg(long, value_name = "S,...", value_delimiter = ',')]
    pub mark_times_s: Vec<f64>,
    /// Output sampling rate [Hz] (default: the first record's).
    #[arg(long, value_name = "HZ")]
    pub rate: Option<f64>,
    /// Merged record CSV.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Format of the offsets table on stdout.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map_or("record".into(), |s| s.to_string_lossy().into_owned())
}

/// `searisk merge`.
pub fn run(a: &MergeArgs) -> Result<String> {
    let recs: Vec<Record> = a
        .records
        .iter()
        .map(|p| read_record(p, None))
        .collect::<Result<_>>()?;
    anyhow::ensure!(a.mark_time_s.is_finite(), "--mark-time-s must be finite");
    anyhow::ensure!(
        a.mark_times_s.is_empty()
            || (a.mark_times_s.len() == recs.len() && a.mark_times_s.iter().all(|t| t.is_finite())),
        "--mark-times-s: give one finite GPS time per record ({} records, {} times)",
        recs.len(),
        a.mark_times_s.len()
    );
    anyhow::ensure!(
        a.sync_channel.is_some() || (a.mark_times_s.is_empty() && a.mark_time_s == 0.0),
        "--mark-time-s and --mark-times-s need --sync-channel (the marked pulse)"
    );
    let marks: Vec<f64> = if a.mark_times_s.is_empty() {
        vec![a.mark_time_s; recs.len()]
    } else {
        a.mark_times_s.clone()
    };
    let clocks: Vec<Clock> = match &a.sync_channel {
        None => vec![Clock::identity(); recs.len()],
        Some(name) => recs
            .iter()
            .zip(&a.records)
            .map(|(r, p)| {
                let c = r
                    .channel(name)
                    .with_context(|| format!("{}", p.display()))?;
                // In the record's own time from its first sample (large absolute time stamps
                // would cost the fit its precision).
                let pl = pulses(&c.values, 0.0, r.fs)
                    .with_context(|| format!("{}: sync channel `{name}`", p.display()))?;
                fit_clock(&pl).with_context(|| format!("{}: sync channel `{name}`", p.display()))
            })
            .collect::<Result<_>>()?,
    };
    // Each clock on absolute GPS time: t = offset + rate (g - mark).
    let clocks: Vec<Clock> = clocks
        .into_iter()
        .zip(&marks)
        .map(|(c, m)| Clock {
            offset: c.offset - c.rate * m,
            ..c
        })
        .collect();
    // Each record's start in the time the clocks map from: its own time from its first sample
    // with a sync channel; without one, the records' common clock less the first record's start
    // (`base`, added back to the output's time_s), so that absolute time stamps keep precision.
    let base = if a.sync_channel.is_some() {
        0.0
    } else {
        recs[0].t0
    };
    let starts: Vec<f64> = recs
        .iter()
        .map(|r| {
            if a.sync_channel.is_some() {
                0.0
            } else {
                r.t0 - base
            }
        })
        .collect();
    // The common span in GPS time.
    let span = |(r, t0): (&Record, f64), c: &Clock| {
        let n = r.channels[0].values.len();
        (c.gps_time(t0), c.gps_time(t0 + (n - 1) as f64 / r.fs))
    };
    let (mut g0, mut g1) = (f64::NEG_INFINITY, f64::INFINITY);
    for (k, (r, c)) in recs.iter().zip(&clocks).enumerate() {
        let (s, e) = span((r, starts[k]), c);
        g0 = g0.max(s);
        g1 = g1.min(e);
    }
    if g1.is_nan() || g0.is_nan() || g1 <= g0 {
        bail!("the records do not overlap in time once aligned");
    }
    let rate = match a.rate {
        Some(r) => searisk::error::require_in("--rate", r, 0.0, 1e6, true, "Hz")?,
        None => recs[0].fs,
    };
    let channels: usize = recs
        .iter()
        .map(|r| r.channels.len() - usize::from(a.sync_channel.is_some()))
        .sum();
    // The sample count in floating point first (issue 25, D11: spans of 1e300 s overflowed
    // the cast and the +1, giving 0 samples and exit 0); an empty result is an error.
    let samples = ((g1 - g0) * rate).floor() + 1.0;
    anyhow::ensure!(
        samples.is_finite() && samples * (channels + 1) as f64 <= MAX_RESAMPLED_VALUES as f64,
        "the merged record would hold {samples:e} samples x {} columns (allowed: at most {} \
         values); lower --rate",
        channels + 1,
        MAX_RESAMPLED_VALUES
    );
    let n = samples as usize;
    anyhow::ensure!(
        n >= 2,
        "the merged record would hold {n} sample(s): the records overlap for less than one \
         sample at {rate} Hz"
    );
    let g: Vec<f64> = (0..n).map(|i| g0 + i as f64 / rate).collect();
    // Names: unique (issue 25, D10 and D3). A name in several records is prefixed with its
    // file's stem, or with the file's place (`r2_`) where two files share a stem; the records
    // holding each name are counted once, in a map, not searched per channel.
    let mut holders: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    for r in &recs {
        let mut own = std::collections::HashSet::new();
        for ch in &r.channels {
            if own.insert(ch.name.as_str()) {
                *holders.entry(ch.name.as_str()).or_default() += 1;
            }
        }
    }
    let stems: Vec<String> = a.records.iter().map(|p| stem(p)).collect();
    let stems_unique = stems.iter().collect::<std::collections::HashSet<_>>().len() == stems.len();
    let mut used = std::collections::HashSet::new();
    let mut cols: Vec<(String, String, Vec<f64>)> = Vec::new();
    for (k, (r, c)) in recs.iter().zip(&clocks).enumerate() {
        for ch in &r.channels {
            if a.sync_channel.as_deref() == Some(ch.name.as_str()) {
                continue;
            }
            let name = match holders.get(ch.name.as_str()) {
                Some(&h) if h > 1 && stems_unique => format!("{}_{}", stems[k], ch.name),
                Some(&h) if h > 1 => format!("r{}_{}", k + 1, ch.name),
                _ => ch.name.clone(),
            };
            anyhow::ensure!(
                used.insert(name.clone()),
                "{}: merged channel `{name}` would appear twice; rename a channel",
                a.records[k].display()
            );
            let si = resample(&ch.values, starts[k], r.fs, c, &g, 1.0 / rate)
                .with_context(|| format!("{}: channel `{}`", a.records[k].display(), ch.name))?;
            let factor = unit(&ch.unit_written).map_or(1.0, |u| u.1);
            cols.push((
                name,
                ch.unit_written.clone(),
                si.into_iter().map(|v| v / factor).collect(),
            ));
        }
    }
    let mut text = format!(
        "# searisk {} merge of {}; time_s: GPS time (the marked pulses at {} s)\n",
        env!("CARGO_PKG_VERSION"),
        a.records
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", "),
        marks
            .iter()
            .map(|m| format!("{m}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    text.push_str("time_s");
    for (name, u, _) in &cols {
        text.push_str(&format!(",{name}[{u}]"));
    }
    text.push('\n');
    let num = crate::io::table::round_trip_num;
    for i in 0..n {
        text.push_str(&num(g[i] + base));
        for (_, _, v) in &cols {
            text.push(',');
            text.push_str(&num(v[i]));
        }
        text.push('\n');
    }
    write_atomic(&a.out, text.as_bytes())?;
    let extra = [
        format!("merged {} records into {} ({n} samples at {rate} Hz, {} channels)", recs.len(), a.out.display(), cols.len()),
        match &a.sync_channel {
            Some(s) => format!(
                "sync: 1PPS channel `{s}`: falling edges at half height, GPS seconds counted from the marked pulse; \
                 record time = offset_s + rate x GPS time (least squares); drift_ppm = (rate - 1) 1e6"
            ),
            None => "sync: none, the records' time_s taken as one clock".to_string(),
        },
        "resampling: linear interpolation where the record is not faster than the output, else the mean over \
         each output interval"
            .to_string(),
    ];
    let mut t = Table::new(
        header(&extra),
        &[
            "record",
            "fs_hz",
            "offset_s",
            "drift_ppm",
            "residual_rms_s",
            "pulses",
        ],
    );
    for (((p, r), c), m) in a.records.iter().zip(&recs).zip(&clocks).zip(&marks) {
        t.rows.push(vec![
            p.display().to_string().into(),
            r.fs.into(),
            if a.sync_channel.is_some() {
                r.t0 + c.record_time(*m)
            } else {
                0.0
            }
            .into(),
            c.drift_ppm().into(),
            c.residual_rms.into(),
            (c.pulses as f64).into(),
        ]);
    }
    t.render(a.format)
}
