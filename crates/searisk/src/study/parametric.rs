//! The report's parametric study (Appendix 2): the SuperSeaCat 3 with its breadth and draught
//! each at −20, −10, 0, +10 and +20 % (25 variants, named SSC<B>-<T·10> after the report's
//! B 13.68 … 20.52 m and T 2.1016 … 3.1524 m), at 5 and 40 kn and headings 0–180° in 30° steps,
//! with responses at the CoG and the FP. The report keeps CoG and k_yy and sets k_xx = 0.4B: the
//! variants are made by [`super::apply`], which does the same.

use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::seakeeping::significant_values;
use super::{apply, base_file};
use crate::error::Result;
use crate::statistics::{FrequencyGrid, SeaState};
use crate::units::knots_to_ms;
use crate::Ship;

/// The factors on B and T.
pub const FACTORS: [f64; 5] = [0.8, 0.9, 1.0, 1.1, 1.2];
/// Speeds [kn].
pub const SPEEDS_KN: [f64; 2] = [5.0, 40.0];
/// Headings [deg].
pub const HEADINGS_DEG: [f64; 7] = [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0];

/// One variant of the study.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Variant {
    /// The report's name, e.g. `SSC13-21`.
    pub name: String,
    /// The ship.
    pub ship: Ship,
    /// Factors on B and T.
    pub factors: (f64, f64),
}

/// The 25 variants of the built-in SuperSeaCat 3 (or of `base_toml`), B outer, T inner, as in
/// the report's Table 3.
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
            let (b, t) = (17.1 * fb, 2.627 * ft);
            out.push(Variant {
                name: format!("SSC{}-{}", b.floor() as i64, (t * 10.0).floor() as i64),
                ship: Ship::from_file(&f)?,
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
    use crate::ship::SSC3_TOML;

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
    }
}
