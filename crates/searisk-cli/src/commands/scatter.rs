//! `searisk scatter`: the built-in wave scatter diagrams.

use crate::io::{header, Format, Table};
use anyhow::Result;
use clap::Args;

/// Arguments of `searisk scatter`.
#[derive(Args, Debug)]
pub struct ScatterArgs {
    /// `dnv-north-atlantic` (or `iacs-north-atlantic`, which needs the transcribed table).
    #[arg(long, value_name = "NAME")]
    pub builtin: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
}

/// `searisk scatter`.
pub fn run(a: &ScatterArgs) -> Result<String> {
    let cells = searisk::risk::scatter::builtin(&a.builtin)?;
    let mut t = Table::new(
        header(&[
            format!("built-in scatter diagram {}: probabilities sum to 1", a.builtin),
            "DNV-RP-C205 North Atlantic joint model (Weibull Hs, log-normal Tz|Hs) on the IACS class grid; coefficients [to verify against the primary text]".into(),
        ]),
        &["hs_m", "tz_s", "probability"],
    );
    for c in cells {
        t.rows
            .push(vec![c.hs.into(), c.tz.into(), c.probability.into()]);
    }
    t.render(a.format)
}
