//! Scatter diagrams from CSV files (`hs_m,tz_s,probability`).

use anyhow::{ensure, Context, Result};
use searisk::criteria::operability::ScatterCell;
use std::path::Path;

/// Reads a scatter-diagram CSV (`hs_m,tz_s,probability`; `#` lines are comments).
pub fn read_scatter(path: &Path) -> Result<Vec<ScatterCell>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading scatter diagram {}", path.display()))?;
    parse_scatter(&text, &path.display().to_string())
}

/// Parses scatter CSV text (`hs_m,tz_s,probability`, `#` comments); `origin` names it in
/// errors.
pub fn parse_scatter(text: &str, origin: &str) -> Result<Vec<ScatterCell>> {
    let path = std::path::Path::new(origin);
    let mut rdr = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr.headers()?.clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).with_context(|| {
            format!(
                "{}: missing column `{name}` (need hs_m,tz_s,probability)",
                path.display()
            )
        })
    };
    let (ih, it, ip) = (col("hs_m")?, col("tz_s")?, col("probability")?);
    let mut cells = Vec::new();
    for (k, rec) in rdr.records().enumerate() {
        let rec = rec.with_context(|| format!("{}: row {}", path.display(), k + 2))?;
        let num = |i: usize, name: &str| -> Result<f64> {
            rec.get(i)
                .unwrap_or("")
                .parse::<f64>()
                .with_context(|| format!("{}: row {}, column {name}", path.display(), k + 2))
        };
        cells.push(ScatterCell {
            hs: num(ih, "hs_m")?,
            tz: num(it, "tz_s")?,
            probability: num(ip, "probability")?,
        });
    }
    ensure!(!cells.is_empty(), "{}: no rows", path.display());
    Ok(cells)
}
