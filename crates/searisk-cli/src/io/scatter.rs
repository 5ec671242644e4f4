//! Scatter diagrams from CSV files (`hs_m,tz_s,probability`), validated and normalised once by
//! `searisk::waves::Scatter::new`.

use anyhow::{ensure, Context, Result};
use searisk::waves::scatter::{RawCell, Scatter};
use std::path::Path;

/// Reads a scatter-diagram CSV (`hs_m,tz_s,probability`; `#` lines are comments).
pub fn read_scatter(path: &Path) -> Result<Scatter> {
    let text = crate::io::read_text(path, "scatter diagram", crate::io::INPUT_FILE_LIMIT)?;
    parse_scatter(&text, &path.display().to_string())
}

/// Parses scatter CSV text (`hs_m,tz_s,probability`, `#` comments); `origin` names it in
/// errors and is the diagram's source. Rows are numbered as data rows (the first row after
/// the column row is data row 1), as in the library's validation errors.
pub fn parse_scatter(text: &str, origin: &str) -> Result<Scatter> {
    let mut rdr = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr.headers()?.clone();
    ensure!(
        !headers.is_empty(),
        "{origin}: empty scatter diagram: need the columns hs_m,tz_s,probability and at least one row"
    );
    let col = |name: &str| {
        headers.iter().position(|h| h == name).with_context(|| {
            format!("{origin}: missing column `{name}` (need hs_m,tz_s,probability)")
        })
    };
    let (ih, it, ip) = (col("hs_m")?, col("tz_s")?, col("probability")?);
    let mut cells = Vec::new();
    for (k, rec) in rdr.records().enumerate() {
        let rec = rec.with_context(|| format!("{origin}, data row {}", k + 1))?;
        let num = |i: usize, name: &str| -> Result<f64> {
            let v = rec.get(i).unwrap_or("");
            v.parse::<f64>().with_context(|| {
                format!(
                    "{origin}, data row {}: {name} = `{v}` is not a number",
                    k + 1
                )
            })
        };
        cells.push(RawCell {
            hs_m: num(ih, "hs_m")?,
            tz_s: num(it, "tz_s")?,
            weight: num(ip, "probability")?,
        });
    }
    Ok(Scatter::new(origin, cells)?)
}
