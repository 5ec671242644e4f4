//! `searisk noise RECORD.csv`: A-weighted equivalent level, band levels, the Noise Rating and
//! the shipboard limits of a sound-pressure record (docs/records.md#noise; issue 17, item 2).

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use searisk::criteria::noise_limits;
use searisk::signal::acoustics::{band_set, noise_rating, Periodogram};
use searisk::signal::human::Bands;

use crate::args::RecordArgs;
use crate::commands::comfort::BandsArg;
use crate::io::{header, Format, Table};

/// Arguments of `searisk noise`.
#[derive(Args, Debug)]
pub struct NoiseArgs {
    /// Record CSV with sound-pressure channels (unit Pa).
    pub record: PathBuf,
    /// Channels (default: every channel in Pa).
    #[arg(long = "channel", value_name = "NAME")]
    pub channels: Vec<String>,
    /// Band set: octave or third-octave (IEC 61260-1 class-1 filters).
    #[arg(long, value_enum, value_name = "B", default_value = "octave")]
    pub bands: BandsArg,
    /// Lowest and highest nominal band centre LO:HI [Hz], within 25:20000 (the standard range
    /// 31.5:8000 by default).
    #[arg(long, value_name = "LO:HI", default_value = "31.5:8000")]
    pub band_range: String,
    /// Space type whose limits to show (IMO A.468(XII), MSC.337(91), HSC Code), e.g.
    /// hsc-accommodation, cabin, bridge, machinery-manned.
    #[arg(long, value_name = "TYPE")]
    pub space: Option<String>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output format (json: a `channels` list).
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

#[derive(serde::Serialize)]
struct BandJson {
    nominal_hz: f64,
    centre_hz: f64,
    leq_db: f64,
    laeq_db: f64,
}

#[derive(serde::Serialize)]
struct LimitJson {
    source: &'static str,
    limit_db_a: f64,
    margin_db: f64,
}

#[derive(serde::Serialize)]
struct ChannelJson {
    name: String,
    laeq_db: f64,
    leq_db: f64,
    bands: Vec<BandJson>,
    noise_rating: Option<f64>,
    noise_rating_exact: Option<f64>,
    noise_rating_band_hz: Option<f64>,
    limits: Vec<LimitJson>,
}

fn range(s: &str) -> Result<(f64, f64)> {
    let Some((a, b)) = s.split_once(':') else {
        bail!("--band-range {s}: expected LO:HI in Hz");
    };
    let (lo, hi): (f64, f64) = (a.trim().parse()?, b.trim().parse()?);
    anyhow::ensure!(
        lo.is_finite()
            && hi.is_finite()
            && (25.0..=20000.0).contains(&lo)
            && (lo..=20000.0).contains(&hi),
        "--band-range {s}: allowed within 25:20000 Hz, LO <= HI"
    );
    Ok((lo, hi))
}

/// `searisk noise`.
pub fn run(a: &NoiseArgs) -> Result<String> {
    let r = a.prep.load(&a.record)?;
    let (lo, hi) = range(&a.band_range)?;
    let bands: Bands = a.bands.into();
    let space = match &a.space {
        None => None,
        Some(s) => Some(noise_limits::limits(s).ok_or_else(|| {
            anyhow::anyhow!(
                "--space {s}: not a space type; allowed: {}",
                noise_limits::space_names().join(", ")
            )
        })?),
    };
    let chosen = r.channels_in(
        &a.channels,
        "Pa",
        (
            "sound-pressure channel (unit Pa)",
            "noise needs a sound pressure in Pa",
        ),
        &a.record,
    )?;
    let set = band_set(bands, lo, hi);
    let mut out = Vec::new();
    let mut incomplete = Vec::new();
    // A band needs at least one period of its lowest frequency (issue 25, D6): 16 samples at
    // 48 kHz gave a 1 kHz tone in the 4 kHz octave and −inf dB in the others.
    let duration = chosen.first().map_or(0.0, |c| c.values.len() as f64 / r.fs);
    let long_enough = |centre: f64, b: Bands| duration * b.lower_edge(centre) >= 1.0;
    // The lowest band sets the least record (the bands are sorted by frequency).
    if let Some(b) = set.first().filter(|b| !long_enough(b.centre_hz, bands)) {
        bail!(
            "noise record of {:.4} s is shorter than the longest period of its lowest band: the {} Hz \
             band needs at least {:.4} s (allowed: a record of at least one period of the lowest \
             band's lower edge; raise --band-range or give a longer record)",
            duration,
            b.nominal_hz,
            1.0 / bands.lower_edge(b.centre_hz)
        );
    }
    for c in &chosen {
        let p = Periodogram::new(&c.values, r.fs)?;
        let nyq = p.nyquist();
        let mut bl = Vec::new();
        for b in &set {
            if b.centre_hz > 0.85 * nyq {
                bail!(
                    "channel `{}`: the {} Hz band is too close to the Nyquist frequency {nyq} Hz of the record; \
                     lower --band-range or sample faster",
                    c.name,
                    b.nominal_hz
                );
            }
            if bands.upper_edge(b.centre_hz) > nyq {
                incomplete.push(format!("{} Hz ({})", b.nominal_hz, c.name));
            }
            let (l, la) = p.band_levels(bands, b);
            if !(l.is_finite() && la.is_finite()) {
                incomplete.push(format!(
                    "{} Hz ({}): no level (silent band)",
                    b.nominal_hz, c.name
                ));
                continue;
            }
            bl.push(BandJson {
                nominal_hz: b.nominal_hz,
                centre_hz: b.centre_hz,
                leq_db: l,
                laeq_db: la,
            });
        }
        // NR from the octave bands 31.5 Hz–8 kHz (whatever --bands shows).
        let mut oct = Vec::new();
        for b in band_set(Bands::Octave, 31.5, 8000.0) {
            if !long_enough(b.centre_hz, Bands::Octave) {
                incomplete.push(format!(
                    "{} Hz octave left out of NR: the record is shorter than its longest period ({})",
                    b.nominal_hz, c.name
                ));
                continue;
            }
            if b.centre_hz > 0.85 * nyq {
                incomplete.push(format!(
                    "{} Hz octave left out of NR ({})",
                    b.nominal_hz, c.name
                ));
                continue;
            }
            if Bands::Octave.upper_edge(b.centre_hz) > nyq {
                incomplete.push(format!("{} Hz octave of NR ({})", b.nominal_hz, c.name));
            }
            let l = p.band_levels(Bands::Octave, &b).0;
            if l.is_finite() {
                oct.push((b.nominal_hz, l));
            }
        }
        let nr = noise_rating(&oct);
        let laeq = p.laeq_db();
        anyhow::ensure!(laeq.is_finite(), "channel `{}`: silent (no level)", c.name);
        out.push(ChannelJson {
            name: c.name.clone(),
            laeq_db: laeq,
            leq_db: p.leq_db(),
            bands: bl,
            noise_rating: nr.map(|x| x.0),
            noise_rating_exact: nr.map(|x| x.1),
            noise_rating_band_hz: nr.map(|x| x.2),
            limits: space
                .as_ref()
                .map(|(_, l)| {
                    l.iter()
                        .map(|(s, v)| LimitJson {
                            source: s,
                            limit_db_a: *v,
                            margin_db: v - laeq,
                        })
                        .collect()
                })
                .unwrap_or_default(),
        });
    }
    let method = "L_Aeq: IEC 61672-1 A weighting on the record's periodogram; bands: IEC 61260-1 base-10, third-order \
        Butterworth (class 1 mask checked); Noise Rating: largest (L - a)/b over the octaves 31.5 Hz-8 kHz \
        (BS 8233, after ISO R 1996), rounded up; levels dB re 20 uPa; measure to ISO 2923";
    if a.format == Format::Json {
        #[derive(serde::Serialize)]
        struct Doc<'a> {
            record: String,
            method: &'a str,
            bands_above_nyquist: Vec<String>,
            space: Option<&'a str>,
            space_description: Option<&'a str>,
            channels: Vec<ChannelJson>,
        }
        let d = Doc {
            record: a.record.display().to_string(),
            method,
            bands_above_nyquist: incomplete,
            space: a.space.as_deref(),
            space_description: space.as_ref().map(|s| s.0),
            channels: out,
        };
        return Ok(format!("{}\n", serde_json::to_string_pretty(&d)?));
    }
    let mut extra = vec![
        format!("record: {}", a.record.display()),
        method.to_string(),
    ];
    for n in &incomplete {
        extra.push(format!("note: {n}"));
    }
    if let Some((desc, l)) = &space {
        extra.push(format!(
            "space: {} ({desc}); limits: {}",
            a.space.as_deref().unwrap_or(""),
            l.iter()
                .map(|(s, v)| format!("{v} dB(A) by {s}"))
                .collect::<Vec<_>>()
                .join("; ")
        ));
    }
    for c in &out {
        extra.push(format!(
            "{}: L_Aeq {:.1} dB(A), L_eq {:.1} dB, NR {}{}",
            c.name,
            c.laeq_db,
            c.leq_db,
            c.noise_rating.map_or("-".into(), |n| format!("{n}")),
            c.noise_rating_band_hz
                .map_or(String::new(), |f| format!(" (set by the {f} Hz octave)"))
        ));
        for l in &c.limits {
            extra.push(format!(
                "{}: {} limit {} dB(A): margin {:+.1} dB ({})",
                c.name,
                l.source,
                l.limit_db_a,
                l.margin_db,
                if l.margin_db >= 0.0 {
                    "met"
                } else {
                    "EXCEEDED"
                }
            ));
        }
    }
    let mut t = Table::new(
        header(&extra),
        &["channel", "band_hz", "centre_hz", "leq_db", "laeq_db"],
    );
    for c in &out {
        for b in &c.bands {
            t.rows.push(vec![
                c.name.clone().into(),
                b.nominal_hz.into(),
                b.centre_hz.into(),
                b.leq_db.into(),
                b.laeq_db.into(),
            ]);
        }
    }
    t.render(a.format)
}
