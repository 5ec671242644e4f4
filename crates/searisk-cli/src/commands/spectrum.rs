//! `searisk spectrum`: a wave spectrum S(ω) on a frequency grid.

use crate::args::PeriodArgs;
use crate::args::{OmegaSteps, SpectrumKind};
use crate::inputs;
use crate::io::Format;
use crate::io::{header, Table};
use anyhow::Result;
use clap::Args;

/// Arguments of `searisk spectrum`.
#[derive(Args, Debug)]
pub struct SpectrumArgs {
    /// Spectrum family.
    #[arg(long, value_enum)]
    pub kind: SpectrumKind,
    /// Significant wave height H_s [m].
    #[arg(long, value_name = "H")]
    pub hs: f64,
    #[command(flatten)]
    pub period: PeriodArgs,
    /// Peak enhancement factor γ, 1 to 6 (ignored by pm).
    #[arg(long, value_name = "G", default_value_t = 3.3)]
    pub gamma: f64,
    /// Frequency grid A:B:STEP [rad/s].
    #[arg(long, value_name = "A:B:STEP", default_value = "0.05:4.0:0.05")]
    pub omega: OmegaSteps,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// `searisk spectrum`.
pub fn run(a: &SpectrumArgs) -> Result<String> {
    let s = inputs::spectrum(a.kind, a.hs, inputs::period(&a.period), a.gamma)?;
    let omegas = a.omega.values();
    let dens: Vec<f64> = omegas.iter().map(|&w| s.density(w)).collect();
    // Trapezoid moments on the printed grid, for the header.
    let mom = |n: i32| -> f64 {
        omegas
            .windows(2)
            .zip(dens.windows(2))
            .map(|(w, d)| 0.5 * (w[1] - w[0]) * (w[0].powi(n) * d[0] + w[1].powi(n) * d[1]))
            .sum()
    };
    let (m0, m1, m2) = (mom(0), mom(1), mom(2));
    let pi2 = 2.0 * std::f64::consts::PI;
    let mut extra = vec![format!(
        "spectrum: {}; peak period Tp = {:.4} s",
        s.describe(),
        s.peak_period()
    )];
    if m0 > 0.0 && m1 > 0.0 {
        extra.push(format!(
            "on this grid (trapezoid): m0 = {m0:.6} m2, Hm0 = 4 sqrt(m0) = {:.4} m, T1 = {:.4} s, Tz = {:.4} s",
            4.0 * m0.sqrt(),
            pi2 * m0 / m1,
            pi2 * (m0 / m2).sqrt()
        ));
    }
    let mut t = Table::new(header(&extra), &["omega_rad_s", "s_m2s_rad"]);
    for (w, d) in omegas.iter().zip(&dens) {
        t.rows.push(vec![(*w).into(), (*d).into()]);
    }
    t.render(a.format)
}
