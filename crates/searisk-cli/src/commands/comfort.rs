//! `searisk comfort`: ISO 2631 weighted RMS, VDV, MSDV and MSI of acceleration channels, and
//! octave or one-third-octave band levels.

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use searisk::criteria::Weighting;
use searisk::signal::human::{
    band_levels, exposure, weight_frequency_domain, weight_time_domain, Bands,
};
use searisk::signal::{welch, WelchOptions, Window};

use crate::cli::RecordArgs;
use crate::io::{header, Format, Table};

/// Arguments of `searisk comfort`.
#[derive(Args, Debug)]
pub struct ComfortArgs {
    /// Record CSV.
    pub record: PathBuf,
    /// Acceleration channels (unit m/s2 or g); default every acceleration channel.
    #[arg(long = "channel", value_name = "NAME")]
    pub channels: Vec<String>,
    /// Frequency weighting: wf (motion sickness), wk (vertical), wd (horizontal), wc, we, wb
    /// (BS 6841).
    #[arg(long, value_name = "W", default_value = "wf")]
    pub weighting: String,
    /// Realisation of the weighting: frequency (exact below Nyquist) or time (bilinear biquads).
    #[arg(long, value_name = "D", default_value = "frequency")]
    pub domain: String,
    /// Also print band RMS levels of the unweighted channels: octave or third-octave.
    #[arg(long, value_name = "B")]
    pub bands: Option<String>,
    #[command(flatten)]
    pub prep: RecordArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// `searisk comfort`.
pub fn run(a: &ComfortArgs) -> Result<String> {
    let r = a.prep.load(&a.record)?;
    let w = Weighting::from_name(&a.weighting).ok_or_else(|| {
        anyhow::anyhow!("--weighting {}: use wf, wk, wd, wc, we or wb", a.weighting)
    })?;
    let time_domain = match a.domain.as_str() {
        "frequency" => false,
        "time" => true,
        d => bail!("--domain {d}: use frequency or time"),
    };
    let chosen: Vec<_> = if a.channels.is_empty() {
        r.channels.iter().filter(|c| c.unit == "m/s2").collect()
    } else {
        a.channels
            .iter()
            .map(|n| r.channel(n))
            .collect::<Result<_>>()?
    };
    if chosen.is_empty() {
        bail!(
            "{}: no acceleration channel (unit m/s2 or g); name one with --channel",
            a.record.display()
        );
    }
    for c in &chosen {
        if c.unit != "m/s2" {
            bail!(
                "channel `{}` is in {} ({}); the weightings apply to accelerations",
                c.name,
                c.unit_written,
                c.unit
            );
        }
    }
    let mut extra = a.prep.describe(&r);
    extra.push(format!(
        "ISO 2631-1 weighting {:?} ({} domain); vdv = (int a_w^4 dt)^(1/4) m/s^1.75; msdv = (int a_w^2 dt)^(1/2) \
         m/s^1.5; msi = msdv/3 % as a fraction (Annex D, K_m = 1/3 [to verify]); mtvv = max 1 s running RMS",
        w,
        a.domain
    ));
    let mut t = Table::new(
        header(&extra),
        &[
            "channel",
            "weighting",
            "rms_weighted_m_s2",
            "vdv",
            "msdv",
            "msi",
            "crest_factor",
            "mtvv_m_s2",
            "duration_s",
        ],
    );
    let mut out = String::new();
    let mut band_table = None;
    let bands = match a.bands.as_deref() {
        None => None,
        Some("octave") => Some(Bands::Octave),
        Some("third-octave") => Some(Bands::ThirdOctave),
        Some(b) => bail!("--bands {b}: use octave or third-octave"),
    };
    if bands.is_some() {
        band_table = Some(Table::new(
            header(&extra),
            &[
                "channel",
                "band_centre_hz",
                "lower_hz",
                "upper_hz",
                "rms",
                "unit",
            ],
        ));
    }
    for c in &chosen {
        let aw = if time_domain {
            weight_time_domain(&c.values, r.fs, w)?
        } else {
            weight_frequency_domain(&c.values, r.fs, w)?
        };
        let e = exposure(&aw, r.fs);
        t.rows.push(vec![
            c.name.clone().into(),
            a.weighting.clone().into(),
            e.rms.into(),
            e.vdv.into(),
            e.msdv.into(),
            e.msi.into(),
            e.crest_factor.into(),
            e.mtvv.into(),
            e.duration.into(),
        ]);
        if let (Some(b), Some(bt)) = (bands, band_table.as_mut()) {
            let n = c.values.len().min(((r.fs * 100.0) as usize).max(64));
            let p = welch(&c.values, r.fs, &WelchOptions::new(Window::Hann, n))?;
            for (fc, lo, hi, rms) in
                band_levels(&p.frequency, &p.real(), b, p.resolution() * 4.0, r.fs / 2.0)
            {
                bt.rows.push(vec![
                    c.name.clone().into(),
                    fc.into(),
                    lo.into(),
                    hi.into(),
                    rms.into(),
                    c.unit.into(),
                ]);
            }
        }
    }
    out.push_str(&t.render(a.format)?);
    if let Some(bt) = band_table {
        out.push_str(&bt.render(a.format)?);
    }
    Ok(out)
}
