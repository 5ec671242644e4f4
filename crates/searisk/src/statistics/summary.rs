//! The rows a designer reads: standard deviation, zero-crossing period, most probable largest,
//! and slamming / green-water probabilities and rates, for each response.

use crate::error::Result;
use crate::human::sickness::msi_from_moments;
use crate::seakeeping::bending::hog_sag_surrogate;
use crate::seakeeping::{Quantity, ResponseId};
use crate::ship::{PointId, Ship};

use super::events::{green_water, slamming, slamming_threshold_velocity};
use super::extremes::most_probable_largest;
use super::short_term::Moments;

/// What a row describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum RowKind {
    /// A linear response.
    Response(Quantity),
    /// Most probable largest hogging moment by the labelled surrogate split
    /// (docs/decisions.md#d-cf-10).
    VbmHogSurrogate,
    /// Most probable largest sagging moment by the labelled surrogate split.
    VbmSagSurrogate,
    /// Bottom slamming (7.2).
    Slamming,
    /// Green water (7.3).
    GreenWater,
    /// Motion sickness incidence over the exposure (McCauley et al. 1976), a fraction 0–1 in
    /// the `probability` column.
    Msi,
}

impl RowKind {
    /// The `quantity` column value.
    pub fn name(&self) -> &'static str {
        match self {
            RowKind::Response(q) => q.name(),
            RowKind::VbmHogSurrogate => "vbm_hog_surrogate",
            RowKind::VbmSagSurrogate => "vbm_sag_surrogate",
            RowKind::Slamming => "slamming",
            RowKind::GreenWater => "green_water",
            RowKind::Msi => "msi",
        }
    }

    /// The `unit` column value.
    pub fn unit(&self) -> &'static str {
        match self {
            RowKind::Response(q) => q.unit(),
            RowKind::VbmHogSurrogate | RowKind::VbmSagSurrogate => "N.m",
            RowKind::Slamming | RowKind::GreenWater | RowKind::Msi => "1",
        }
    }
}

/// One output row. Empty (`None`) cells are those that do not apply.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StatRow {
    /// The quantity.
    pub kind: RowKind,
    /// Point index, `None` for heave, pitch and VBM.
    pub point: Option<PointId>,
    /// Standard deviation s_R.
    pub std: Option<f64>,
    /// Zero up-crossing period [s].
    pub tz: Option<f64>,
    /// Most probable largest in the exposure (7.1).
    pub mpm: Option<f64>,
    /// Probability per relative-motion cycle (slamming, green water).
    pub probability: Option<f64>,
    /// Rate per hour (slamming, green water).
    pub rate_per_hour: Option<f64>,
}

/// Turns moments into rows: one per response, plus the VBM surrogate hog/sag extremes after a
/// `vbm` row, a slamming (where the point has a local draught) and a green-water row (where
/// it has a freeboard) after each `relative_motion` row, and an `msi` row (motion sickness
/// incidence over the exposure, [`msi_from_moments`]) after each point's
/// `vertical_acceleration` row. `exposure` in seconds.
pub fn summarize(
    ship: &Ship,
    responses: &[ResponseId],
    moments: &[Moments],
    exposure: f64,
) -> Result<Vec<StatRow>> {
    let v_cr = slamming_threshold_velocity(ship.lpp, ship.g);
    let mut rows = Vec::with_capacity(responses.len() + 8);
    for (r, m) in responses.iter().zip(moments) {
        let tz = m.zero_crossing_period();
        let mpm = most_probable_largest(m.std(), tz, exposure)?;
        rows.push(StatRow {
            kind: RowKind::Response(r.quantity),
            point: r.point,
            std: Some(m.std()),
            tz,
            mpm: Some(mpm),
            probability: None,
            rate_per_hour: None,
        });
        if r.quantity == Quantity::Vbm {
            let (fh, fs) = hog_sag_surrogate(ship.block_coefficient);
            for (kind, f) in [
                (RowKind::VbmHogSurrogate, fh),
                (RowKind::VbmSagSurrogate, fs),
            ] {
                rows.push(StatRow {
                    kind,
                    point: None,
                    std: None,
                    tz,
                    mpm: Some(f * mpm),
                    probability: None,
                    rate_per_hour: None,
                });
            }
        }
        if r.quantity == Quantity::VerticalAcceleration && r.point.is_some() {
            rows.push(StatRow {
                kind: RowKind::Msi,
                point: r.point,
                std: None,
                tz: None,
                mpm: None,
                probability: Some(msi_from_moments(m.m0, m.m2, exposure / 3600.0, ship.g)),
                rate_per_hour: None,
            });
        }
        if r.quantity == Quantity::RelativeMotion {
            let Some(i) = r.point else { continue };
            let p = &ship.points[i];
            let events = [
                p.local_draught
                    .map(|d| (RowKind::Slamming, slamming(m, d, v_cr))),
                p.freeboard
                    .map(|f| (RowKind::GreenWater, green_water(m, f))),
            ];
            for (kind, e) in events.into_iter().flatten() {
                rows.push(StatRow {
                    kind,
                    point: Some(i),
                    std: None,
                    tz: None,
                    mpm: None,
                    probability: Some(e.probability),
                    rate_per_hour: Some(e.rate_per_hour),
                });
            }
        }
    }
    Ok(rows)
}
