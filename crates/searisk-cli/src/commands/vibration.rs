//! `searisk vibration RECORD.csv`: RMS and peak vibration velocity of accelerometer channels,
//! band spectra, the ISO 6954:2000 evaluation and the engine and propulsion order lines
//! (docs/records.md#vibration; issue 17, item 3).

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use searisk::signal::vibration::{analyse, Settings, ISO_6954_2000};

use crate::args::RecordArgs;
use crate::commands::comfort::BandsArg;
use crate::io::{header, Format, Table};

/// Arguments of `searisk vibration`.
#[derive(Args, Debug)]
pub struct VibrationArgs {
    /// Record CSV with acceleration channels (unit m/s2 or g).
    pub record: PathBuf,
    /// Channels (default: every acceleration channel).
    #[arg(long = "channel", value_name = "NAME")]
    pub channels: Vec<String>,
    /// Band spectrum of the velocity: octave or third-octave.
    #[arg(long, value_enum, value_name = "B", default_value = "third-octave")]
    pub bands: BandsArg,
    /// Corner of the integration's high-pass [Hz] (drift control).
    #[arg(long, value_name = "HZ", default_value_t = 0.5)]
    pub high_pass_hz: f64,
    /// Shaft rotation rate [Hz]: the lines at 1x and 2x shaft rate (and the blade rates with
    /// --blades).
    #[arg(long, value_name = "HZ")]
    pub shaft_rate_hz: Option<f64>,
    /// Propeller (or waterjet impeller) blades: the lines at 1x and 2x blade rate.
    #[arg(long, value_name = "Z")]
    pub blades: Option<u32>,
    /// Engine firing rate [Hz] (cylinders × rev/s for two-stroke, half that for four-stroke):
    /// the line at 1x and 2x.
    #[arg(long, value_name = "HZ")]
    pub firing_rate_hz: Option<f64>,
    /// ISO 6954:2000 area class of the space: A (passenger cabins), B (crew accommodation) or
    /// C (work areas).
    #[arg(long, value_name = "A|B|C")]
    pub area_class: Option<String>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output format (json: a `channels` list).
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

#[derive(serde::Serialize)]
struct BandJson {
    centre_hz: f64,
    lower_hz: f64,
    upper_hz: f64,
    velocity_rms_m_s: f64,
}

#[derive(serde::Serialize)]
struct OrderJson {
    label: String,
    expected_hz: f64,
    found_hz: f64,
    velocity_rms_m_s: f64,
}

#[derive(serde::Serialize)]
struct EvaluationJson {
    source: &'static str,
    area_class: &'static str,
    spaces: &'static str,
    adverse_comments_probable_above_m_s: f64,
    adverse_comments_not_probable_below_m_s: f64,
    verdict: &'static str,
}

#[derive(serde::Serialize)]
struct ChannelJson {
    name: String,
    velocity_rms_m_s: f64,
    velocity_peak_m_s: f64,
    acceleration_peak_m_s2: f64,
    weighted_velocity_rms_m_s: f64,
    bands: Vec<BandJson>,
    orders: Vec<OrderJson>,
    evaluation: Option<EvaluationJson>,
}

/// `searisk vibration`.
pub fn run(a: &VibrationArgs) -> Result<String> {
    let r = a.prep.load(&a.record)?;
    let class = match a.area_class.as_deref() {
        None => None,
        Some(c) => Some(
            ISO_6954_2000
                .iter()
                .find(|x| x.0.eq_ignore_ascii_case(c))
                .ok_or_else(|| {
                    anyhow::anyhow!("--area-class {c}: allowed A, B or C (ISO 6954:2000)")
                })?,
        ),
    };
    let mut orders = Vec::new();
    if let Some(f) = a.shaft_rate_hz {
        searisk::error::require_in("--shaft-rate-hz", f, 0.0, 1000.0, true, "Hz")?;
        orders.push(("shaft 1x".to_string(), f));
        orders.push(("shaft 2x".to_string(), 2.0 * f));
        if let Some(z) = a.blades {
            anyhow::ensure!((1..=20).contains(&z), "--blades {z}: allowed 1 to 20");
            orders.push((format!("blade rate {z}x"), z as f64 * f));
            orders.push((format!("blade rate 2x ({}x)", 2 * z), 2.0 * z as f64 * f));
        }
    } else if a.blades.is_some() {
        bail!("--blades needs --shaft-rate-hz");
    }
    if let Some(f) = a.firing_rate_hz {
        searisk::error::require_in("--firing-rate-hz", f, 0.0, 2000.0, true, "Hz")?;
        orders.push(("firing 1x".to_string(), f));
        orders.push(("firing 2x".to_string(), 2.0 * f));
    }
    let settings = Settings {
        high_pass_hz: a.high_pass_hz,
        bands: a.bands.into(),
        orders,
        ..Settings::default()
    };
    anyhow::ensure!(
        r.fs > 2.0 * settings.band.1,
        "{}: sampled at {} Hz; the evaluation band reaches {} Hz, so sample above {} Hz",
        a.record.display(),
        r.fs,
        settings.band.1,
        2.0 * settings.band.1
    );
    let chosen = r.channels_in(
        &a.channels,
        "m/s2",
        (
            "acceleration channel (unit m/s2 or g)",
            "vibration needs an acceleration",
        ),
        &a.record,
    )?;
    // The evaluation needs at least one period of its lowest band's lower edge (issue 25, D7):
    // an 8 ms record read as 0 mm/s, "adverse comments not probable".
    let duration = chosen.first().map_or(0.0, |c| c.values.len() as f64 / r.fs);
    let lower_edge = settings.bands.lower_edge(settings.band.0);
    anyhow::ensure!(
        duration * lower_edge >= 1.0,
        "vibration record of {duration:.4} s is shorter than the longest period of its lowest band: \
         the {} Hz band needs at least {:.3} s (allowed: a vibration record of at least one period of \
         the evaluation band's lower edge; ISO 6954 evaluates 1-80 Hz)",
        settings.band.0,
        1.0 / lower_edge
    );
    let mut out = Vec::new();
    for c in &chosen {
        let v = analyse(&c.values, r.fs, &settings)?;
        anyhow::ensure!(
            v.weighted_velocity_rms.is_finite() && v.weighted_velocity_rms > 0.0,
            "vibration record, channel `{}`: no vibration in the 1-80 Hz band (velocity 0): nothing \
             to evaluate",
            c.name
        );
        let evaluation = class.map(|(cl, spaces, hi, lo)| EvaluationJson {
            source: "ISO 6954:2000 Table 1 (overall W_m-weighted RMS velocity, 1-80 Hz)",
            area_class: cl,
            spaces,
            adverse_comments_probable_above_m_s: *hi,
            adverse_comments_not_probable_below_m_s: *lo,
            verdict: if v.weighted_velocity_rms > *hi {
                "adverse comments probable"
            } else if v.weighted_velocity_rms < *lo {
                "adverse comments not probable"
            } else {
                "between the guideline values (commonly experienced and accepted)"
            },
        });
        out.push(ChannelJson {
            name: c.name.clone(),
            velocity_rms_m_s: v.velocity_rms,
            velocity_peak_m_s: v.velocity_peak,
            acceleration_peak_m_s2: v.acceleration_peak,
            weighted_velocity_rms_m_s: v.weighted_velocity_rms,
            bands: v
                .bands
                .iter()
                .map(|b| BandJson {
                    centre_hz: b.0,
                    lower_hz: b.1,
                    upper_hz: b.2,
                    velocity_rms_m_s: b.3,
                })
                .collect(),
            orders: v
                .orders
                .iter()
                .map(|o| OrderJson {
                    label: o.label.clone(),
                    expected_hz: o.expected_hz,
                    found_hz: o.found_hz,
                    velocity_rms_m_s: o.velocity_rms,
                })
                .collect(),
            evaluation,
        });
    }
    let method = format!(
        "velocity: acceleration integrated in the frequency domain with a zero-phase 4th-order high-pass at {} Hz; \
         velocity_rms over 1-80 Hz (SNAME T&R 2-29A, ISO 6954); weighted: W_m of ISO 2631-2 / (2 pi 5.684 Hz) \
         (ISO 6954:2000); bands base-10 (IEC 61260); orders: largest line within +-3 %",
        a.high_pass_hz
    );
    if a.format == Format::Json {
        #[derive(serde::Serialize)]
        struct Doc {
            record: String,
            method: String,
            channels: Vec<ChannelJson>,
        }
        let d = Doc {
            record: a.record.display().to_string(),
            method,
            channels: out,
        };
        return Ok(format!("{}\n", serde_json::to_string_pretty(&d)?));
    }
    let mut extra = vec![format!("record: {}", a.record.display()), method];
    for c in &out {
        extra.push(format!(
            "{}: RMS velocity {:.4} mm/s (1-80 Hz), peak {:.4} mm/s, W_m-weighted {:.4} mm/s, peak acceleration {:.4} m/s2",
            c.name,
            c.velocity_rms_m_s * 1e3,
            c.velocity_peak_m_s * 1e3,
            c.weighted_velocity_rms_m_s * 1e3,
            c.acceleration_peak_m_s2
        ));
        if let Some(e) = &c.evaluation {
            extra.push(format!(
                "{}: {} class {} ({}): {} (guideline values {} and {} mm/s)",
                c.name,
                e.source,
                e.area_class,
                e.spaces,
                e.verdict,
                e.adverse_comments_not_probable_below_m_s * 1e3,
                e.adverse_comments_probable_above_m_s * 1e3
            ));
        }
        for o in &c.orders {
            extra.push(format!(
                "{}: {} at {:.3} Hz (expected {:.3}): {:.4} mm/s RMS",
                c.name,
                o.label,
                o.found_hz,
                o.expected_hz,
                o.velocity_rms_m_s * 1e3
            ));
        }
    }
    let mut t = Table::new(
        header(&extra),
        &[
            "channel",
            "band_hz",
            "lower_hz",
            "upper_hz",
            "velocity_rms_m_s",
        ],
    );
    for c in &out {
        for b in &c.bands {
            t.rows.push(vec![
                c.name.clone().into(),
                b.centre_hz.into(),
                b.lower_hz.into(),
                b.upper_hz.into(),
                b.velocity_rms_m_s.into(),
            ]);
        }
    }
    t.render(a.format)
}
