//! `searisk estimate-sea`: H_s, T_p and the relative wave heading from ship motions (wave buoy
//! analogy).

use crate::commands::trial::*;
use crate::inputs::{self};
use crate::io::{header, Format, Table};
use anyhow::Result;
use clap::Args;

/// Arguments of `searisk estimate-sea`.
#[derive(Args, Debug)]
pub struct EstimateArgs {
    #[command(flatten)]
    pub trial: TrialArgs,
    /// The relative wave heading as logged [deg]: spectra cannot tell port from starboard, so
    /// the estimate is reported on this heading's side.
    #[arg(long, value_name = "BETA")]
    pub heading_deg: f64,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// The JSON of `searisk estimate-sea` (derived: one object with these keys).
#[derive(serde::Serialize)]
struct EstimateJson<'a> {
    hs_m: f64,
    tp_s: f64,
    heading_deg: f64,
    residual: f64,
    channels: Vec<&'a str>,
    excluded_channels: &'a [String],
}

/// `searisk estimate-sea`.
pub fn run(a: &EstimateArgs) -> Result<String> {
    let logged = inputs::heading(a.heading_deg)?;
    let m = measure(&a.trial)?;
    let e = estimate_from_motions(&m, &a.trial)?;
    let mut heading = e.heading.to_degrees();
    if logged.sin() < 0.0 {
        heading = 360.0 - heading;
    }
    let mut extra = a.trial.prep.describe(&m.record);
    extra.push(format!(
        "sea state from ship motions (wave buoy analogy): DNV JONSWAP gamma {} fitted to the band powers of {}",
        a.trial.gamma,
        m.channels.iter().map(|c| c.0.as_str()).collect::<Vec<_>>().join(", ")
    ));
    extra.extend(m.excluded_note());
    extra.push("heading_deg: relative wave heading (180 head seas), on the side of --heading-deg; residual = \
        misfit / misfit of a zero prediction".into());
    let mut t = Table::new(header(&extra), &["hs_m", "tp_s", "heading_deg", "residual"]);
    t.rows.push(vec![
        e.hs.into(),
        e.tp.into(),
        heading.into(),
        e.residual.into(),
    ]);
    if a.format == Format::Json {
        // One object, not an array, with the fixed keys.
        let v = EstimateJson {
            hs_m: e.hs,
            tp_s: e.tp,
            heading_deg: heading,
            residual: e.residual,
            channels: m.channels.iter().map(|c| c.0.as_str()).collect(),
            excluded_channels: &m.excluded,
        };
        return Ok(format!("{}\n", serde_json::to_string_pretty(&v)?));
    }
    t.render(a.format)
}
