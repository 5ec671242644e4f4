//! Hull geometry for dynamic stability: stations with section contours, hydrostatics, and the
//! righting lever GZ in calm water and in a regular wave (Froude–Krylov).
//!
//! Axes as everywhere in searisk: x forward from amidships, y to port; **z here is measured up
//! from the baseline (keel)**, as offsets are, so the design waterline is at z = T.

pub mod generator;
pub mod hydrostatics;
pub mod offsets;
pub mod section;
pub mod stability;

pub use generator::{generate, SectionFamily};
pub use hydrostatics::Hydrostatics;
pub use section::Section;

use crate::error::{Error, Result};

/// A hull: sections at increasing x, each a closed polygon from keel to deck.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Hull {
    /// Sections, sorted by x.
    pub(crate) sections: Vec<Section>,
    /// Design draught T [m] above the baseline.
    pub(crate) draught: f64,
}

impl Hull {
    /// The sections, sorted by x (forward).
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }

    /// The design draught T [m] above the baseline.
    pub fn draught(&self) -> f64 {
        self.draught
    }

    /// A hull from sections (sorted here); at least 3 sections with distinct x.
    pub fn new(mut sections: Vec<Section>, draught: f64) -> Result<Self> {
        if sections.len() < 3 {
            return Err(Error::Inconsistent(format!(
                "a hull needs at least 3 stations, got {}",
                sections.len()
            )));
        }
        sections.sort_by(|a, b| a.x.total_cmp(&b.x));
        if let Some(w) = sections.windows(2).find(|w| w[1].x - w[0].x <= 0.0) {
            return Err(Error::Inconsistent(format!(
                "two stations at x = {} m",
                w[0].x
            )));
        }
        crate::error::require_positive("hull draught", draught, "m")?;
        Ok(Hull { sections, draught })
    }

    /// Length between the end stations [m].
    pub fn length(&self) -> f64 {
        self.sections[self.sections.len() - 1].x - self.sections[0].x
    }

    /// Whether the hull is symmetric fore and aft: station i mirrors station n − 1 − i
    /// (x → −x, the same section points), to `tol` of the hull's length.
    pub fn is_fore_aft_symmetric(&self, tol: f64) -> bool {
        let n = self.sections.len();
        let eps = tol * self.length();
        (0..n).all(|i| {
            let (a, b) = (&self.sections[i], &self.sections[n - 1 - i]);
            (a.x + b.x).abs() <= eps
                && a.points.len() == b.points.len()
                && a.points
                    .iter()
                    .zip(&b.points)
                    .all(|(p, q)| (p.0 - q.0).abs() <= eps && (p.1 - q.1).abs() <= eps)
        })
    }

    /// Trapezoid weights of the stations for ∫ f dx.
    pub(crate) fn station_weights(&self) -> Vec<f64> {
        let x: Vec<f64> = self.sections.iter().map(|s| s.x).collect();
        let n = x.len();
        (0..n)
            .map(|i| {
                let left = if i > 0 { x[i] - x[i - 1] } else { 0.0 };
                let right = if i + 1 < n { x[i + 1] - x[i] } else { 0.0 };
                0.5 * (left + right)
            })
            .collect()
    }
}
