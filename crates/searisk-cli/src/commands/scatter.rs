//! `searisk scatter`: the built-in wave scatter diagrams.

use crate::io::{header, Format, Table};
use anyhow::Result;
use clap::builder::{PossibleValue, PossibleValuesParser};
use clap::Args;
use searisk::waves::scatter::{builtin, builtin_description, BUILTINS};

/// The built-in diagrams' names, from the library's list (so a new diagram needs no change here).
fn builtin_names() -> PossibleValuesParser {
    PossibleValuesParser::new(
        BUILTINS
            .iter()
            .map(|b| PossibleValue::new(b.name).help(b.description)),
    )
}

/// Arguments of `searisk scatter`.
#[derive(Args, Debug)]
pub struct ScatterArgs {
    /// `iacs-north-atlantic` (IACS Rec. 34 table) or `dnv-north-atlantic` (DNV-RP-C205 model).
    #[arg(long, value_name = "NAME", value_parser = builtin_names())]
    pub builtin: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
}

/// `searisk scatter`.
pub fn run(a: &ScatterArgs) -> Result<String> {
    let scatter = builtin(&a.builtin)?;
    let mut t = Table::new(
        header(&[
            format!(
                "built-in scatter diagram {}: probabilities sum to 1",
                a.builtin
            ),
            builtin_description(&a.builtin).unwrap_or_default().into(),
        ]),
        &["hs_m", "tz_s", "probability"],
    );
    for c in scatter {
        t.rows
            .push(vec![c.hs.into(), c.tz.into(), c.probability.into()]);
    }
    t.render(a.format)
}
