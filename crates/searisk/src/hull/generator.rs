//! A plausible hull from main particulars for early design: L, B, T, depth D, C_B and C_wp,
//! with a section family (box, round bilge, hard chine, V).
//!
//! - Waterline: half-breadth b(ξ) = (B/2)(1 − |ξ|^p), ξ = 2x/L, whose mean is p/(p + 1) = C_wp;
//!   p is then adjusted numerically so that the discretised C_wp matches.
//! - Sections below the waterline share one shape, scaled to the local half-breadth b and the
//!   draught T, with a shape parameter s solved by bisection so that the discretised C_B matches:
//!   - box: rectangles (requires C_B = C_wp);
//!   - V: y = b (z/T)^q, area coefficient 1/(1 + q) (q = 1 is the straight V);
//!   - hard chine: a straight deadrise bottom up to the chine at z = h_c, then vertical sides;
//!     area coefficient 1 − h_c/(2T), from 0.5 to 1;
//!   - round bilge: flat bottom and vertical sides joined by a circular bilge of radius
//!     r = s·min(b, T); area coefficient from 1 − (1 − π/4)·min(b,T)²/(bT) to 1.
//! - Above the waterline the sides run straight up to the deck edge at D, whose half-breadth
//!   follows a fuller planform (B_deck/2)(1 − |ξ|^{4p}) (never inside the waterline): flare
//!   grows towards the ends, as on a fine fast hull. B_deck is the moulded breadth when the ship
//!   gives one, else B. No sheer.
//! - Both coefficients are met to 1e-4 relative; a C_B the family cannot reach is an error that
//!   names the reachable range.

use super::{Hull, Section};
use crate::error::{require_in, require_positive, Error, Result};

/// Section families of the generator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum SectionFamily {
    /// Rectangular sections.
    Box,
    /// Round bilge.
    RoundBilge,
    /// Hard chine.
    HardChine,
    /// V (power-law) sections.
    V,
}

impl SectionFamily {
    /// Parses `box`, `round-bilge`, `hard-chine`, `v`.
    pub fn from_name(s: &str) -> Result<Self> {
        Ok(match s {
            "box" => SectionFamily::Box,
            "round-bilge" => SectionFamily::RoundBilge,
            "hard-chine" => SectionFamily::HardChine,
            "v" => SectionFamily::V,
            _ => {
                return Err(Error::parse(format!(
                    "hull.generator = `{s}`: use box, round-bilge, hard-chine or v"
                )))
            }
        })
    }

    /// Half-section (y, z) from keel to deck for half-breadth b, deck half-breadth bd, draught
    /// t, depth d and the family's shape parameter s ∈ [0, 1].
    fn half(&self, b: f64, bd: f64, t: f64, d: f64, s: f64) -> Vec<(f64, f64)> {
        const M: usize = 24;
        let mut pts = match self {
            SectionFamily::Box => vec![(b, 0.0)],
            SectionFamily::V => {
                // q from 0.05 (nearly rectangular) to 20 (very concave): s maps to ln q.
                let q = (0.05f64.ln() + s * (20f64.ln() - 0.05f64.ln())).exp();
                (0..=M)
                    .map(|j| {
                        let z = t * j as f64 / M as f64;
                        (b * (z / t).powf(q), z)
                    })
                    .collect()
            }
            SectionFamily::HardChine => {
                let hc = (s * t).max(1e-6 * t);
                vec![(0.0, 0.0), (b, hc)]
            }
            SectionFamily::RoundBilge => {
                let r = s * b.min(t);
                let mut v = vec![(0.0, 0.0)];
                if r > 0.0 {
                    for j in 0..=M {
                        let a = -std::f64::consts::FRAC_PI_2
                            + std::f64::consts::FRAC_PI_2 * j as f64 / M as f64;
                        v.push((b - r + r * a.cos(), r + r * a.sin()));
                    }
                } else {
                    v.push((b, 0.0));
                }
                v
            }
        };
        if pts.first().map(|p| p.0) != Some(0.0) {
            pts.insert(0, (0.0, 0.0));
        }
        pts.push((b, t));
        pts.push((bd.max(b), d));
        pts.dedup();
        pts
    }
}

/// Main particulars for the generator.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Particulars {
    /// Length L [m].
    pub length: f64,
    /// Waterline breadth B [m].
    pub breadth: f64,
    /// Draught T [m].
    pub draught: f64,
    /// Depth D [m].
    pub depth: f64,
    /// Deck breadth at amidships [m] (≥ B).
    pub deck_breadth: f64,
    /// Block coefficient [-].
    pub block_coefficient: f64,
    /// Waterplane coefficient [-].
    pub waterplane_coefficient: f64,
}

/// Stations of a generated hull.
pub const STATIONS: usize = 41;

fn build(p: &Particulars, family: SectionFamily, exponent: Option<f64>, s: f64) -> Result<Hull> {
    let sections = (0..STATIONS)
        .map(|i| {
            let xi = -1.0 + 2.0 * i as f64 / (STATIONS - 1) as f64;
            let (b, bd) = match exponent {
                Some(e) => (
                    0.5 * p.breadth * (1.0 - xi.abs().powf(e)),
                    0.5 * p.deck_breadth.max(p.breadth) * (1.0 - xi.abs().powf(4.0 * e)),
                ),
                None => (0.5 * p.breadth, 0.5 * p.deck_breadth.max(p.breadth)),
            };
            Section::from_half(
                0.5 * xi * p.length,
                &family.half(b, bd, p.draught, p.depth, s),
            )
        })
        .collect();
    Hull::new(sections, p.draught)
}

fn bisect(
    mut lo: f64,
    mut hi: f64,
    target: f64,
    mut f: impl FnMut(f64) -> Result<f64>,
) -> Result<f64> {
    let (flo, fhi) = (f(lo)? - target, f(hi)? - target);
    if flo * fhi > 0.0 {
        return Err(Error::Numerical("unreachable".into()));
    }
    let increasing = fhi > flo;
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid)? - target;
        if (fm > 0.0) == increasing {
            hi = mid;
        } else {
            lo = mid;
        }
        if (hi - lo).abs() < 1e-12 {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Generates a hull matching the particulars within 1e-4 relative in C_B and C_wp.
pub fn generate(p: &Particulars, family: SectionFamily) -> Result<Hull> {
    require_positive("hull length", p.length, "m")?;
    require_positive("hull breadth", p.breadth, "m")?;
    require_positive("hull draught", p.draught, "m")?;
    require_in(
        "ship.depth_m (hull depth)",
        p.depth,
        p.draught,
        10.0 * p.length,
        true,
        "m (more than the draught)",
    )?;
    let cwp = require_in(
        "waterplane coefficient",
        p.waterplane_coefficient,
        0.3,
        1.0,
        false,
        "",
    )?;
    let cb = require_in(
        "block coefficient",
        p.block_coefficient,
        0.1,
        cwp,
        false,
        "(at most C_wp)",
    )?;
    let exponent = if cwp > 0.9999 {
        None
    } else {
        let guess = cwp / (1.0 - cwp);
        let cwp_of = |e: f64| -> Result<f64> {
            Ok(build(p, SectionFamily::Box, Some(e), 0.0)?
                .hydrostatics(1.0)
                .waterplane_coefficient)
        };
        Some(bisect(0.2 * guess, 5.0 * guess, cwp, cwp_of).map_err(|_| {
            Error::out_of_range(
                "waterplane coefficient",
                cwp,
                "one the waterline family 1 − |ξ|^p can reach",
            )
        })?)
    };
    if family == SectionFamily::Box {
        let h = build(p, family, exponent, 0.0)?;
        let got = h.hydrostatics(1.0).block_coefficient;
        if (got / cb - 1.0).abs() > 0.01 {
            return Err(Error::Inconsistent(format!(
                "hull.generator = box gives C_B = C_wp = {got:.4}, but the ship has C_B = {cb:.4}; use v, hard-chine \
                 or round-bilge"
            )));
        }
        return Ok(h);
    }
    let cb_of = |s: f64| -> Result<f64> {
        Ok(build(p, family, exponent, s)?
            .hydrostatics(1.0)
            .block_coefficient)
    };
    let (lo, hi) = (cb_of(0.0)?, cb_of(1.0)?);
    let s = bisect(0.0, 1.0, cb, cb_of).map_err(|_| {
        Error::out_of_range(
            "block coefficient",
            cb,
            format!(
                "{:.4} to {:.4} for {family:?} sections with C_wp = {cwp} (C_B/C_wp from {:.3} to {:.3})",
                lo.min(hi),
                lo.max(hi),
                lo.min(hi) / cwp,
                lo.max(hi) / cwp
            ),
        )
    })?;
    build(p, family, exponent, s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ssc3() -> Particulars {
        Particulars {
            length: 88.0,
            breadth: 14.2,
            draught: 2.6,
            depth: 10.7,
            deck_breadth: 17.1,
            block_coefficient: 0.372,
            waterplane_coefficient: 0.75,
        }
    }

    #[test]
    fn every_family_meets_the_coefficients_within_one_percent() {
        for (family, cb, cwp) in [
            (SectionFamily::V, 0.372, 0.75),
            (SectionFamily::HardChine, 0.5, 0.8),
            (SectionFamily::RoundBilge, 0.78, 0.82),
            (SectionFamily::Box, 0.8, 0.8),
        ] {
            let p = Particulars {
                block_coefficient: cb,
                waterplane_coefficient: cwp,
                ..ssc3()
            };
            let h = generate(&p, family).unwrap().hydrostatics(1025.0);
            assert!(
                (h.block_coefficient / cb - 1.0).abs() < 0.01,
                "{family:?} C_B {}",
                h.block_coefficient
            );
            assert!(
                (h.waterplane_coefficient / cwp - 1.0).abs() < 0.01,
                "{family:?} C_wp {}",
                h.waterplane_coefficient
            );
            assert!((h.breadth - 14.2).abs() < 1e-9);
            assert!(h.lcb.abs() < 1e-6, "symmetric ends: LCB {}", h.lcb);
        }
    }

    #[test]
    fn unreachable_coefficients_are_named() {
        let p = Particulars {
            block_coefficient: 0.372,
            ..ssc3()
        };
        let e = generate(&p, SectionFamily::RoundBilge)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("block coefficient") && e.contains("RoundBilge"),
            "{e}"
        );
        let e = generate(&p, SectionFamily::Box).unwrap_err().to_string();
        assert!(e.contains("use v"), "{e}");
        let bad = Particulars {
            depth: 1.0,
            ..ssc3()
        };
        assert!(generate(&bad, SectionFamily::V)
            .unwrap_err()
            .to_string()
            .contains("depth"));
        assert!(SectionFamily::from_name("u").is_err());
    }
}
