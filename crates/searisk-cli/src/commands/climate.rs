//! `searisk climate RECORD.csv`: indoor temperature and humidity channels summarised against a
//! comfort band (docs/records.md#indoor-climate; issue 17, item 4).

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use searisk::signal::climate::{summarise, HUMIDITY_BAND_PERCENT, TEMPERATURE_BAND_C};

use crate::args::RecordArgs;
use crate::io::{header, Format, Table};

/// Arguments of `searisk climate`.
#[derive(Args, Debug)]
pub struct ClimateArgs {
    /// Record CSV with temperature (degC) and relative-humidity (%) channels.
    pub record: PathBuf,
    /// Comfort band of the temperature channels LO:HI [degC] (default 20:26, ISO 7730 category B).
    #[arg(long, value_name = "LO:HI")]
    pub temperature_band: Option<String>,
    /// Comfort band of the humidity channels LO:HI [%] (default 30:70).
    #[arg(long, value_name = "LO:HI")]
    pub humidity_band: Option<String>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

fn band(flag: &str, s: Option<&str>, default: (f64, f64)) -> Result<(f64, f64)> {
    let Some(s) = s else { return Ok(default) };
    let Some((a, b)) = s.split_once(':') else {
        bail!("{flag} {s}: expected LO:HI");
    };
    let (lo, hi): (f64, f64) = (a.trim().parse()?, b.trim().parse()?);
    anyhow::ensure!(
        lo.is_finite() && hi.is_finite() && lo < hi,
        "{flag} {s}: LO and HI finite with LO < HI"
    );
    Ok((lo, hi))
}

/// `searisk climate`.
pub fn run(a: &ClimateArgs) -> Result<String> {
    // A temperature or a humidity is an absolute level (issue 25, D13): detrending it leaves
    // its deviation from a line (a 23 °C cabin read as 0 °C), and Froude scaling does not apply
    // to it.
    if a.prep.detrend_linear {
        bail!(
            "--detrend-linear is not allowed for climate: a temperature or humidity is compared              with its comfort band as measured (allowed: no detrending)"
        );
    }
    if a.prep.scale.is_some() || a.prep.fresh_water {
        bail!(
            "--scale and --fresh-water are not allowed for climate: a temperature or humidity is              not Froude scaled (allowed: full-scale records as measured)"
        );
    }
    let r = a.prep.load(&a.record)?;
    let tb = band(
        "--temperature-band",
        a.temperature_band.as_deref(),
        TEMPERATURE_BAND_C,
    )?;
    let hb = band(
        "--humidity-band",
        a.humidity_band.as_deref(),
        HUMIDITY_BAND_PERCENT,
    )?;
    let extra = [
        format!("record: {}", a.record.display()),
        format!(
            "comfort bands: temperature {}-{} degC (default: ISO 7730:2005 category B, 20-24 winter and 23-26 summer), \
             relative humidity {}-{} % (default 30-70 %, ISO 7730); seconds_outside below plus above the band",
            tb.0, tb.1, hb.0, hb.1
        ),
    ];
    let mut t = Table::new(
        header(&extra),
        &[
            "channel",
            "unit",
            "mean",
            "min",
            "max",
            "range",
            "band_low",
            "band_high",
            "seconds_below",
            "seconds_above",
            "share_outside",
        ],
    );
    for c in &r.channels {
        let b = match c.unit {
            "degC" => tb,
            "%" => hb,
            _ => continue,
        };
        // A temperature below absolute zero or a relative humidity outside 0–100 % is a broken
        // sensor or a wrong unit, not a climate (issue 25, item 8).
        let (lo, hi, what) = match c.unit {
            "degC" => (
                -273.15,
                f64::INFINITY,
                "degC (at least -273.15, absolute zero)",
            ),
            _ => (0.0, 100.0, "% (0 to 100, relative humidity)"),
        };
        if let Some((i, v)) = c
            .values
            .iter()
            .enumerate()
            .find(|(_, v)| !(**v >= lo && **v <= hi))
        {
            bail!(
                "climate record, channel `{}`: sample {} is {v} {}; allowed: {what}",
                c.name,
                i + 1,
                c.unit
            );
        }
        let s = summarise(&c.values, r.fs, b)?;
        t.rows.push(vec![
            c.name.clone().into(),
            c.unit.into(),
            s.mean.into(),
            s.min.into(),
            s.max.into(),
            s.range.into(),
            s.band.0.into(),
            s.band.1.into(),
            s.seconds_below.into(),
            s.seconds_above.into(),
            s.share_outside.into(),
        ]);
    }
    if t.rows.is_empty() {
        bail!(
            "{}: no temperature (degC) or humidity (%) channel",
            a.record.display()
        );
    }
    t.render(a.format)
}
