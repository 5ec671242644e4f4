//! The report's parametric study (Appendix 2): the SuperSeaCat 3 with its breadth and draught
//! each at −20, −10, 0, +10 and +20 % (25 variants, named SSC<B>-<T·10> after the report's
//! B 13.68 … 20.52 m and T 2.1016 … 3.1524 m), at 5 and 40 kn and headings 0–180° in 30° steps,
//! with responses at the CoG and the FP. The report keeps CoG and k_yy and sets k_xx = 0.4B: the
//! variants are made by [`super::apply`], which does the same.
//!
//! The same study runs on any base ship; its variants are then named after that ship and their
//! own B₀ and T ([`variant_name`]), so nothing says "SuperSeaCat" or "SSC" unless the base is
//! the report's ship.

use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::seakeeping::significant_values;
use super::{apply, base_file};
use crate::error::Result;
use crate::ship::{ShipFile, SSC3_TOML};
use crate::statistics::{FrequencyGrid, SeaState};
use crate::units::knots_to_ms;
use crate::Ship;

/// The factors on B and T.
pub const FACTORS: [f64; 5] = [0.8, 0.9, 1.0, 1.1, 1.2];
/// Speeds [kn].
pub const SPEEDS_KN: [f64; 2] = [5.0, 40.0];
/// Headings [deg].
pub const HEADINGS_DEG: [f64; 7] = [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0];

/// The report's own dimensions of the SuperSeaCat 3 behind its Table 3 names: moulded breadth
/// 17.1 m and draught 2.627 m (the names are SSC⌊17.1·f_B⌋-⌊26.27·f_T⌋).
const REPORT_DIMENSIONS: (f64, f64) = (17.1, 2.627);

/// Whether `base` is the report's SuperSeaCat 3: the built-in ship file or a copy of it (same
/// name, length, waterline breadth and draught).
pub fn is_report_ship(base: &ShipFile) -> bool {
    let Ok(builtin) = base_file(SSC3_TOML) else {
        return false;
    };
    let (a, b) = (&base.ship, &builtin.ship);
    a.name == b.name
        && a.lpp_m == b.lpp_m
        && a.breadth_waterline_m == b.breadth_waterline_m
        && a.draught_m == b.draught_m
}

/// The name and the figure-title description of the variant of `base` with factors
/// (f_B, f_T) on B₀ and T.
///
/// - The report's SuperSeaCat 3 ([`is_report_ship`]): the report's Table 3 name, e.g.
///   `SSC13-23`, described as `SSC13-23 (B 13.68 m, T 2.36 m in the report)`.
/// - Any other base: the ship's name with anything but ASCII letters, digits, `.`, `_` and `-`
///   replaced by `-` (so that it can name a file), then the variant's own B₀ and T [m], e.g.
///   `Ferry-A_B12.00_T2.70`, described as `Ferry A: B 12.00 m, T 2.70 m`.
pub fn variant_name(base: &ShipFile, (fb, ft): (f64, f64)) -> (String, String) {
    if is_report_ship(base) {
        let (b, t) = (REPORT_DIMENSIONS.0 * fb, REPORT_DIMENSIONS.1 * ft);
        let name = format!("SSC{}-{}", b.floor() as i64, (t * 10.0).floor() as i64);
        let title = format!("{name} (B {b:.2} m, T {t:.2} m in the report)");
        return (name, title);
    }
    let s = &base.ship;
    let (b, t) = (fb * s.breadth_waterline_m, ft * s.draught_m);
    let mut slug = String::new();
    for c in s.name.trim().chars() {
        let c = if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
            c
        } else {
            '-'
        };
        if !(c == '-' && slug.ends_with('-')) {
            slug.push(c);
        }
    }
    let slug = slug.trim_matches('-');
    let slug = if slug.is_empty() { "ship" } else { slug };
    (
        format!("{slug}_B{b:.2}_T{t:.2}"),
        format!("{}: B {b:.2} m, T {t:.2} m", s.name.trim()),
    )
}

/// One variant of the study.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Variant {
    /// The name ([`variant_name`]): the report's, e.g. `SSC13-21`, for its SuperSeaCat 3.
    pub name: String,
    /// The name with its dimensions, for figure titles ([`variant_name`]).
    pub title: String,
    /// The ship.
    pub ship: Ship,
    /// Factors on B and T.
    pub factors: (f64, f64),
}

/// The 25 variants of the built-in SuperSeaCat 3 (or of `base_toml`), B outer, T inner, as in
/// the report's Table 3, named by [`variant_name`].
pub fn variants(base_toml: &str) -> Result<Vec<Variant>> {
    let base = base_file(base_toml)?;
    let mut out = Vec::new();
    for fb in FACTORS {
        for ft in FACTORS {
            let mut f = base.clone();
            apply(
                &mut f,
                "breadth_waterline_m",
                fb * base.ship.breadth_waterline_m,
            )?;
            apply(&mut f, "draught_m", ft * base.ship.draught_m)?;
            let (name, title) = variant_name(&base, (fb, ft));
            out.push(Variant {
                name,
                title,
                ship: Ship::from_spec(&f)?,
                factors: (fb, ft),
            });
        }
    }
    Ok(out)
}

/// Significant values `[variant][speed][heading][column]` in the sea `sea`, in parallel;
/// `progress(done, total)` as variants finish.
pub fn run(
    variants: &[Variant],
    sea: &SeaState,
    grid: &FrequencyGrid,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<Vec<Vec<Vec<f64>>>>> {
    let speeds: Vec<f64> = SPEEDS_KN.iter().map(|v| knots_to_ms(*v)).collect();
    let headings: Vec<f64> = HEADINGS_DEG.iter().map(|h| h.to_radians()).collect();
    let done = AtomicUsize::new(0);
    variants
        .par_iter()
        .map(|v| {
            let r = significant_values(&v.ship, sea, grid, &speeds, &headings)?;
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, variants.len());
            Ok(r)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_25_variants_carry_the_reports_names_and_dimensions() {
        let v = variants(SSC3_TOML).unwrap();
        assert_eq!(v.len(), 25);
        assert_eq!(v[0].name, "SSC13-21");
        assert_eq!(v[1].name, "SSC13-23");
        assert_eq!(v[12].name, "SSC17-26");
        assert_eq!(v[24].name, "SSC20-31");
        assert!((v[24].ship.breadth / 14.2 - 1.2).abs() < 1e-12);
        assert!((v[24].ship.draught / 2.6 - 1.2).abs() < 1e-12);
        assert!(
            (v[12].ship.displacement - Ship::from_toml(SSC3_TOML).unwrap().displacement).abs()
                < 1e-3 * v[12].ship.displacement
        );
        assert_eq!(v[1].title, "SSC13-23 (B 13.68 m, T 2.36 m in the report)");
    }

    #[test]
    fn another_base_ship_names_its_variants_after_itself() {
        // The SuperSeaCat 3 file under another name and with other B and T: no report names.
        let text = SSC3_TOML
            .replace("name = \"SuperSeaCat 3\"", "name = \"Ferry A/2 (test)\"")
            .replace("breadth_waterline_m = 14.2", "breadth_waterline_m = 15.0")
            .replace("draught_m = 2.6", "draught_m = 2.5")
            .replace("displacement_t = 1239.4", "");
        let v = variants(&text).unwrap();
        assert_eq!(v.len(), 25);
        for x in &v {
            assert!(
                !x.name.contains("SSC") && !x.title.contains("SuperSeaCat"),
                "{x:?}"
            );
            assert!(x.name.starts_with("Ferry-A-2-test_B"), "{}", x.name);
            let safe = |c: char| c.is_ascii_alphanumeric() || ".-_".contains(c);
            assert!(x.name.chars().all(safe), "{}", x.name);
        }
        assert_eq!(v[0].name, "Ferry-A-2-test_B12.00_T2.00");
        assert_eq!(v[1].title, "Ferry A/2 (test): B 12.00 m, T 2.25 m");
        assert_eq!(v[24].name, "Ferry-A-2-test_B18.00_T3.00");
        let names: std::collections::BTreeSet<&str> = v.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names.len(), 25);
        // A copy of the report's ship under its own name keeps the report's names.
        let base = base_file(SSC3_TOML).unwrap();
        assert!(is_report_ship(&base));
        assert_eq!(variant_name(&base, (1.2, 1.2)).0, "SSC20-31");
    }
}
