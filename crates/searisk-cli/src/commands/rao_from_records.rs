//! `searisk rao-from-records`: the H1 transfer function and coherence between a wave channel
//! and a response channel of a measured record.

use crate::args::RecordArgs;
use crate::commands::analyze::WindowArg;
use crate::inputs;
use crate::io::{header, Format, Table};
use anyhow::Result;
use clap::Args;
use searisk::signal::transfer::{
    absolute_frequencies, encounter_frequency, h1, harmonic_fit, refer_to_amidships,
};
use searisk::signal::{WelchOptions, Window};
use std::path::PathBuf;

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
    #[arg(long, value_name = "W", value_enum, default_value = "hann")]
    pub window: WindowArg,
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
pub fn run(a: &RaoFromRecordsArgs) -> Result<String> {
    // Every number is checked when given, also those that only --probe-x-m uses.
    if let Some(kn) = a.speed_kn {
        searisk::error::require_in("--speed-kn", kn, 0.0, 100.0, false, "kn")?;
    }
    if let Some(b) = a.heading_deg {
        inputs::heading(b)?;
    }
    if let Some(x) = a.probe_x_m {
        searisk::error::require_in("--probe-x-m", x, -1000.0, 1000.0, false, "m from amidships")?;
    }
    let r = a.prep.load(&a.record)?;
    let (x, y) = (r.channel(&a.wave)?, r.channel(&a.response)?);
    let opt = WelchOptions::new(Window::from(a.window), a.nperseg);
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
