//! An offsets hull checked against the ship file's particulars (issue 25, D5): its wetted
//! length, its displacement at the design draught and the middle of its wetted length (x is from
//! amidships, docs/ship-file.md). A disagreement of more than [`TOLERANCE`] is warned about in
//! every output header, naming both values: a 400 m hull under an 88 m ship, or one measured
//! from the aft perpendicular, gave strip-theory results with no word.

use crate::hull::Hull;

/// Relative disagreement above which a warning is given.
pub const TOLERANCE: f64 = 0.05;

/// The warnings for `hull` under a ship of length L [m] and displacement Δ [kg] in water of
/// density ρ [kg/m³] (none when they agree).
pub fn offsets_warnings(hull: &Hull, lpp: f64, displacement: f64, rho: f64) -> Vec<String> {
    let t = hull.draught();
    let wetted: Vec<f64> = hull
        .sections()
        .iter()
        .filter(|s| s.submerged(0.0, t).area > 0.0)
        .map(|s| s.x)
        .collect();
    let mut out = Vec::new();
    let (Some(&aft), Some(&fore)) = (wetted.first(), wetted.last()) else {
        out.push(format!(
            "hull: no offsets station is wetted at the design draught {t} m (offsets_file)"
        ));
        return out;
    };
    let pct = |a: f64, b: f64| 100.0 * (a / b - 1.0);
    let length = fore - aft;
    if (length / lpp - 1.0).abs() > TOLERANCE {
        out.push(format!(
            "hull: the offsets' wetted length {length:.2} m differs from ship.lpp_m = {lpp} m by \
             {:+.1} % (more than {:.0} %); check the offsets' units and stations",
            pct(length, lpp),
            100.0 * TOLERANCE
        ));
    }
    let middle = 0.5 * (aft + fore);
    if middle.abs() > TOLERANCE * lpp {
        out.push(format!(
            "hull: the offsets' wetted length runs from x = {aft:.2} to {fore:.2} m, its middle \
             {middle:+.2} m from amidships (more than {:.0} % of lpp_m); x is measured from \
             amidships, forward positive (docs/ship-file.md)",
            100.0 * TOLERANCE
        ));
    }
    let hull_displacement = hull.hydrostatics(rho).displacement;
    if (hull_displacement / displacement - 1.0).abs() > TOLERANCE {
        out.push(format!(
            "hull: the offsets displace {:.1} t at the design draught {t} m, the ship file {:.1} t \
             ({:+.1} %, more than {:.0} %); the models take the ship file's mass",
            hull_displacement / 1000.0,
            displacement / 1000.0,
            pct(hull_displacement, displacement),
            100.0 * TOLERANCE
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::Section;

    /// A box of length L [m] from x0, breadth 14.2 m, depth 7.1 m, at draught 2.6 m.
    fn boxed(x0: f64, l: f64) -> Hull {
        let sections = (0..=10)
            .map(|k| {
                Section::from_half(
                    x0 + l * k as f64 / 10.0,
                    &[(0.0, 0.0), (7.1, 0.0), (7.1, 7.1)],
                )
            })
            .collect();
        Hull::new(sections, 2.6).unwrap()
    }

    #[test]
    fn a_hull_that_disagrees_with_the_particulars_is_named() {
        let rho = 1025.0;
        // The box's own displacement: 88 × 14.2 × 2.6 m³ (the trapezoidal weights are exact).
        let own = rho * 88.0 * 14.2 * 2.6;
        assert!(offsets_warnings(&boxed(-44.0, 88.0), 88.0, own, rho).is_empty());
        // 4 % off in mass: within the tolerance.
        assert!(offsets_warnings(&boxed(-44.0, 88.0), 88.0, 1.04 * own, rho).is_empty());
        let w = offsets_warnings(&boxed(-200.0, 400.0), 88.0, own, rho);
        assert!(
            w.iter()
                .any(|w| w.contains("wetted length 400.00 m") && w.contains("88")),
            "{w:?}"
        );
        assert!(w.iter().any(|w| w.contains("displace")), "{w:?}");
        let ap = offsets_warnings(&boxed(0.0, 88.0), 88.0, own, rho);
        assert_eq!(ap.len(), 1, "{ap:?}");
        assert!(ap[0].contains("+44.00 m from amidships"), "{ap:?}");
    }
}
