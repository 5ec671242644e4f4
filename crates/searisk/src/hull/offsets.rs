//! Hull offsets as CSV text: one row per offset point, `x_m,z_m,y_m` with x from amidships
//! (forward +), z above the baseline and y the half-breadth (≥ 0), grouped by station; each
//! station's points in increasing z from the keel (y = 0 there or a flat bottom) to the deck.
//! Sections are symmetric about the centreline.

use super::{Hull, Section};
use crate::error::{Error, Result};

/// Most stations an offsets file may hold (issue 25, D4): the strip model solves a section per
/// station, and 2 000 took 15 s and 80 MB; 20 000 over a minute. Naval architects' offsets have
/// 20–60 stations.
pub const MAX_STATIONS: usize = 400;
/// Most points one station may hold.
pub const MAX_POINTS_PER_STATION: usize = 200;

/// Parses offsets CSV text (header `x_m,z_m,y_m`; `#` lines are comments).
pub fn parse_offsets(text: &str, draught: f64) -> Result<Hull> {
    let mut rows: Vec<(f64, f64, f64)> = Vec::new();
    let mut header = false;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        if !header {
            // The line is not echoed (issue 25, item 8): `offsets_file` may name any file, and
            // its first line (`root:x:0:0:…` of /etc/passwd) is none of the error's business.
            if l.replace(' ', "") != "x_m,z_m,y_m" {
                return Err(Error::parse(format!(
                    "offsets line {}: the header must be `x_m,z_m,y_m` (found another first line \
                     of {} characters: is this an offsets file?)",
                    i + 1,
                    l.chars().count()
                )));
            }
            header = true;
            continue;
        }
        let f: Vec<&str> = l.split(',').map(str::trim).collect();
        let num = |k: usize, name: &str| -> Result<f64> {
            let v: f64 = f
                .get(k)
                .ok_or_else(|| Error::parse(format!("offsets line {}: missing {name}", i + 1)))?
                .parse()
                .map_err(|_| {
                    Error::parse(format!(
                        "offsets line {}: {name} is not a number ({} characters)",
                        i + 1,
                        f[k].chars().count()
                    ))
                })?;
            if !v.is_finite() {
                return Err(Error::parse(format!(
                    "offsets line {}: {name} is {v}",
                    i + 1
                )));
            }
            Ok(v)
        };
        let (x, z, y) = (num(0, "x_m")?, num(1, "z_m")?, num(2, "y_m")?);
        if y < 0.0 {
            return Err(Error::parse(format!(
                "offsets line {}: half-breadth y_m = {y} must be ≥ 0 (sections are symmetric)",
                i + 1
            )));
        }
        rows.push((x, z, y));
    }
    let mut sections: Vec<Section> = Vec::new();
    let mut start = 0;
    while start < rows.len() {
        let x = rows[start].0;
        let mut end = start;
        while end < rows.len() && rows[end].0 == x {
            end += 1;
        }
        if sections.len() == MAX_STATIONS {
            return Err(Error::OutOfRange {
                field: "offsets stations".into(),
                value: format!("more than {MAX_STATIONS}"),
                allowed: format!("at most {MAX_STATIONS} stations (20-60 are usual)"),
            });
        }
        if end - start > MAX_POINTS_PER_STATION {
            return Err(Error::OutOfRange {
                field: format!("offsets station x = {x} m"),
                value: format!("{} points", end - start),
                allowed: format!("at most {MAX_POINTS_PER_STATION} points per station"),
            });
        }
        let half: Vec<(f64, f64)> = rows[start..end].iter().map(|r| (r.2, r.1)).collect();
        if half.len() < 2 || half.windows(2).any(|w| w[1].1 < w[0].1) {
            return Err(Error::parse(format!(
                "offsets station x = {x} m: give at least 2 points in increasing z_m"
            )));
        }
        let mut h = half;
        if h[0].0 != 0.0 {
            h.insert(0, (0.0, h[0].1));
        }
        sections.push(Section::from_half(x, &h));
        start = end;
    }
    Hull::new(sections, draught)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// D4: the stations are bounded, and the bound is named.
    #[test]
    fn offsets_stations_are_bounded() {
        let box_of = |n: usize| {
            let mut t = String::from("x_m,z_m,y_m\n");
            for k in 0..n {
                let x = -44.0 + 88.0 * k as f64 / (n - 1) as f64;
                t += &format!("{x},0,0\n{x},0,7.1\n{x},10.7,7.1\n");
            }
            t
        };
        assert!(parse_offsets(&box_of(MAX_STATIONS), 2.6).is_ok());
        let e = parse_offsets(&box_of(MAX_STATIONS + 1), 2.6)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("offsets stations") && e.contains("at most 400"),
            "{e}"
        );
    }

    #[test]
    fn a_box_from_offsets_and_clear_errors() {
        let mut t = String::from("# box\nx_m,z_m,y_m\n");
        for x in [-10.0, 0.0, 10.0] {
            t += &format!("{x},0,3\n{x},5,3\n");
        }
        let h = parse_offsets(&t, 2.0).unwrap().hydrostatics(1000.0);
        assert!((h.volume - 20.0 * 6.0 * 2.0).abs() < 1e-9);
        assert!(parse_offsets("x,z,y\n", 2.0)
            .unwrap_err()
            .to_string()
            .contains("x_m,z_m,y_m"));
        assert!(parse_offsets("x_m,z_m,y_m\n0,0,-1\n", 2.0)
            .unwrap_err()
            .to_string()
            .contains("≥ 0"));
        assert!(parse_offsets("x_m,z_m,y_m\n0,1,1\n0,0,1\n", 2.0)
            .unwrap_err()
            .to_string()
            .contains("increasing"));
        assert!(parse_offsets("x_m,z_m,y_m\n0,a,1\n", 2.0)
            .unwrap_err()
            .to_string()
            .contains("line 2"));
    }
}
