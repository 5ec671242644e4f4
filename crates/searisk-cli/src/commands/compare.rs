//! `searisk compare`: a record held against the closed-form prediction.

use crate::commands::trial::*;
use crate::inputs::{self};
use crate::io::{header, write_files, Format, Table};
use crate::plot::{self, Panel, Series};
use anyhow::{bail, Context, Result};
use clap::Args;
use searisk::seakeeping::{Quantity, ResponseId};
use searisk::signal::fit::{binned_power, calibrate_roll_damping, Condition};
use searisk::signal::transfer::absolute_frequencies;
use searisk::signal::{welch, WelchOptions, Window};
use searisk::statistics::SeaState;
use searisk::waves::spectrum::Period;
use searisk::waves::Spectrum;
use std::path::PathBuf;

/// Arguments of `searisk compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    pub trial: TrialArgs,
    /// Relative wave heading [deg] (180 head seas).
    #[arg(long, value_name = "BETA")]
    pub heading_deg: f64,
    /// Significant wave height [m]; with --tp. Without them the sea is estimated from the wave
    /// channel (head and beam seas) or from the motions.
    #[arg(long, value_name = "H", requires = "tp")]
    pub hs: Option<f64>,
    /// Peak period [s].
    #[arg(long, value_name = "T", requires = "hs")]
    pub tp: Option<f64>,
    /// The wave channel for the sea-state estimate (default: `wave` where the record has one;
    /// a channel named here must exist; `none`: estimate the sea from the motions).
    #[arg(long, value_name = "CH")]
    pub wave: Option<String>,
    /// Fit the viscous roll damping fraction to the roll channel (least squares).
    #[arg(long)]
    pub calibrate_roll: bool,
    /// A slam sensor: channel CH (pressure or acceleration), detection level LEVEL in the
    /// channel's unit, at X,Y,Z [m] in ship axes; its measured slams per hour go beside the
    /// slamming map's prediction at the nearest hull control point (slams_comparison.csv; the
    /// ship needs a [hull]). Repeatable.
    #[arg(
        long = "slam-sensor",
        value_name = "CH:LEVEL@X,Y,Z",
        allow_hyphen_values = true
    )]
    pub slam_sensors: Vec<String>,
    /// Output folder for comparison.csv and comparison.svg.
    #[arg(long, value_name = "DIR", default_value = "searisk-out")]
    pub out: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// The sea from the wave channel: H_s = 4σ, T_p from the encounter-frequency peak mapped to
/// the wave frequency (it must map to a single wave frequency).
fn sea_from_wave(m: &Measured, name: &str, beta: f64, nperseg: usize) -> Result<(f64, f64)> {
    let c = m.record.channel(name)?;
    let p = welch(
        &c.values,
        m.record.fs,
        &WelchOptions::new(Window::Hann, nperseg),
    )?;
    let k = p.peak_index();
    let we = 2.0 * std::f64::consts::PI * p.frequency[k];
    let roots = absolute_frequencies(we, m.speed, beta.cos(), m.ship.g());
    let [w] = roots[..] else {
        bail!(
            "the wave record's peak at {:.3} Hz maps to {} wave frequencies at this speed and heading \
             (following seas); give --hs and --tp",
            p.frequency[k],
            roots.len()
        );
    };
    let (_, std) = searisk::signal::crossing::mean_std(&c.values);
    Ok((4.0 * std, 2.0 * std::f64::consts::PI / w))
}

/// `searisk compare`.
pub fn run(a: &CompareArgs) -> Result<String> {
    let beta = inputs::heading(a.heading_deg)?;
    let mut m = measure(&a.trial)?;
    // A wave channel asked for by name must be there (issue 25, item 8: a missing one fell
    // back silently to estimating the sea from the motions).
    if let Some(w) = a.wave.as_deref().filter(|w| *w != "none") {
        m.record.channel(w).with_context(|| {
            format!("--wave {w}: no such channel in the record (give `--wave none` to estimate the sea from the motions)")
        })?;
    }
    // `none` names no channel: the sea is estimated from the motions.
    let wave = a.wave.as_deref().unwrap_or("wave");
    let wave = if wave == "none" { "" } else { wave };
    let (hs, tp, source) = match (a.hs, a.tp) {
        (Some(h), Some(t)) => (h, t, "given".to_string()),
        _ if m.record.channel(wave).is_ok() => {
            let (h, t) = sea_from_wave(&m, wave, beta, a.trial.nperseg)?;
            (
                h,
                t,
                format!("from the wave channel `{wave}` (Hs = 4 std, Tp from its peak)"),
            )
        }
        _ => {
            let e = estimate_from_motions(&m, &a.trial)?;
            (
                e.hs,
                e.tp,
                "estimated from the motions (wave buoy analogy)".to_string(),
            )
        }
    };
    let spectrum = Spectrum::jonswap(hs, Period::Peak(tp), a.trial.gamma).context("sea state")?;
    let sea = SeaState::new(spectrum, inputs::spreading(a.trial.spreading_n)?);
    let mut extra = a.trial.prep.describe(&m.record);
    extra.push(format!("sea: {} ({source})", sea.spectrum().describe()));
    extra.extend(m.excluded_note());
    if a.calibrate_roll {
        let Some(roll) = m
            .channels
            .iter()
            .find(|c| c.1.response.quantity == Quantity::Roll)
        else {
            bail!("--calibrate-roll: the record has no `roll` channel");
        };
        let condition = Condition {
            sea: &sea,
            grid: &m.grid,
            speed: m.speed,
            heading: beta,
        };
        let mu = calibrate_roll_damping(&m.ship, &roll.1.power, m.bins.df, &condition)?;
        extra.push(format!(
            "roll damping calibrated to the record: fraction of critical {mu:.4} (was {})",
            m.ship.roll().damping_fraction
        ));
        m.ship.set_roll_damping_fraction(mu)?;
    }
    extra.push(crate::commands::common::roll_header(&m.ship));
    let responses: Vec<ResponseId> = m.channels.iter().map(|c| c.1.response).collect();
    let condition = Condition {
        sea: &sea,
        grid: &m.grid,
        speed: m.speed,
        heading: beta,
    };
    let predicted = binned_power(&m.ship, &responses, &condition, m.bins);
    let mut t = Table::new(
        header(&extra),
        &[
            "channel",
            "quantity",
            "point",
            "measured_std",
            "predicted_std",
            "ratio",
            "measured_max",
            "predicted_mpm",
            "unit",
        ],
    );
    let duration = m.record.channels[0].values.len() as f64 / m.record.fs;
    let mut panels = Vec::new();
    for ((name, mc, unit), pred) in m.channels.iter().zip(&predicted) {
        let (ms, ps) = (
            mc.power.iter().sum::<f64>().sqrt(),
            pred.iter().sum::<f64>().sqrt(),
        );
        // Largest excursion from the mean in the record, and the most probable largest (7.1)
        // of the prediction over the record's duration, T_R from the predicted m₀ and m₂.
        let values = &m.record.channel(name)?.values;
        let (mean, _) = searisk::signal::crossing::mean_std(values);
        let measured_max = values.iter().fold(0.0f64, |a, v| a.max((v - mean).abs()));
        let m2: f64 = pred
            .iter()
            .enumerate()
            .map(|(k, p)| (2.0 * std::f64::consts::PI * k as f64 * m.bins.df).powi(2) * p)
            .sum();
        let tz = (ps > 0.0 && m2 > 0.0).then(|| 2.0 * std::f64::consts::PI * ps / m2.sqrt());
        let mpm = searisk::statistics::extremes::most_probable_largest(ps, tz, duration).ok();
        t.rows.push(vec![
            name.clone().into(),
            mc.response.quantity.name().into(),
            crate::commands::common::point_name(&m.ship, mc.response.point).into(),
            ms.into(),
            ps.into(),
            if ps > 0.0 { Some(ms / ps) } else { None }.into(),
            measured_max.into(),
            mpm.into(),
            (*unit).into(),
        ]);
        let pts = |v: &[f64]| -> Vec<(f64, f64)> {
            v.iter()
                .enumerate()
                .map(|(k, x)| (k as f64 * m.bins.df, x / m.bins.df))
                .collect()
        };
        panels.push(Panel {
            title: name.clone(),
            x_label: "encounter frequency [Hz]".into(),
            y_label: format!("PSD [{unit}2/Hz]"),
            series: vec![
                Series {
                    label: "measured (Welch)".into(),
                    points: pts(&mc.power),
                },
                Series {
                    label: "searisk".into(),
                    points: pts(pred),
                },
            ],
        });
    }
    let svg = plot::panels(
        &format!(
            "{}: measured and predicted spectra",
            a.trial.record.display()
        ),
        &panels,
        2,
    )?;
    let mut files = vec![("comparison.csv", t.csv()?), ("comparison.svg", svg)];
    if m.record.channel(wave).is_ok() {
        let chans: Vec<(String, ResponseId, &'static str)> = m
            .channels
            .iter()
            .map(|(n, c, u)| (n.clone(), c.response, *u))
            .collect();
        let recorded = crate::commands::comparison::RecordChannels {
            record: &m.record,
            wave,
            channels: &chans,
            nperseg: a.trial.nperseg,
        };
        let (rt, rp) =
            crate::commands::comparison::rao_comparison(&m.ship, &recorded, &condition, &extra)?;
        files.push(("rao_comparison.csv", rt.csv()?));
        files.push((
            "rao_comparison.svg",
            plot::panels("Transfer functions: measured H1 and searisk", &rp, 2)?,
        ));
    }
    if let Some(et) =
        crate::commands::comparison::event_comparison(&m.ship, &m.record, &condition, &extra)?
    {
        files.push(("events_comparison.csv", et.csv()?));
    }
    if !a.slam_sensors.is_empty() {
        let st = crate::commands::slam_comparison::slam_comparison(
            &m.ship,
            a.trial.ship.as_deref().unwrap_or(std::path::Path::new(".")),
            &m.record,
            (&sea, m.speed, beta),
            &a.slam_sensors,
            &extra,
        )?;
        files.push(("slams_comparison.csv", st.csv()?));
    }
    write_files(&a.out, &files, t.render(a.format)?, a.format)
}
