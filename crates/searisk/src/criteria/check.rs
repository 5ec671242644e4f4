//! Checking a criteria set against the moments of a condition: which responses a set needs,
//! and each criterion's value, limit and margin.

use super::interruptions::tipping_rate_per_minute;
use super::sets::{CriteriaSet, Measure, PointSelection};
use super::sickness::{msi_from_moments, msi_iso};
use crate::error::{Error, Result};
use crate::seakeeping::ResponseId;
use crate::ship::Ship;
use crate::statistics::events::{green_water, slamming, slamming_threshold_velocity};
use crate::statistics::Moments;

/// One evaluation of one criterion at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Check {
    criterion: usize,
    point: Option<usize>,
    response: usize,
}

/// The responses a set needs on a ship, and how its checks map onto them.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    responses: Vec<ResponseId>,
    checks: Vec<Check>,
    v_cr: f64,
    g: f64,
}

/// The result of one check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckResult {
    /// Index of the criterion in its set.
    pub criterion: usize,
    /// The point, where the criterion has one.
    pub point: Option<usize>,
    /// The value [SI: rad, m/s², fraction, per minute].
    pub value: f64,
    /// The limit [same unit].
    pub limit: f64,
}

impl CheckResult {
    /// value/limit: at most 1 when the criterion is met.
    pub fn ratio(&self) -> f64 {
        self.value / self.limit
    }

    /// Margin 1 − value/limit: the fraction of the limit left (negative when failing).
    pub fn margin(&self) -> f64 {
        1.0 - self.ratio()
    }

    /// Whether the criterion is met.
    pub fn passed(&self) -> bool {
        self.value <= self.limit
    }
}

impl Plan {
    /// Resolves the set's points on the ship. Errors name the criterion and the missing point
    /// or point property (a slamming criterion needs `local_draught_m`, deck wetness
    /// `freeboard_m`).
    pub fn new(set: &CriteriaSet, ship: &Ship) -> Result<Plan> {
        let mut responses: Vec<ResponseId> = Vec::new();
        let mut checks = Vec::new();
        for (ci, c) in set.criteria.iter().enumerate() {
            let points: Vec<Option<usize>> = match &c.point {
                PointSelection::None => vec![None],
                PointSelection::All => (0..ship.points.len()).map(Some).collect(),
                PointSelection::Named(n) => vec![Some(ship.point_index(n).map_err(|e| {
                    Error::Inconsistent(format!("criterion `{}` of set {}: {e}", c.name, set.name))
                })?)],
            };
            for point in points {
                if let Some(i) = point {
                    let p = &ship.points[i];
                    let missing = match c.measure {
                        Measure::Slamming if p.local_draught.is_none() => Some("local_draught_m"),
                        Measure::GreenWater if p.freeboard.is_none() => Some("freeboard_m"),
                        _ => None,
                    };
                    if let Some(key) = missing {
                        return Err(Error::Missing {
                            field: format!("point `{}`.{key}", p.name),
                            hint: format!("criterion `{}` needs it", c.name),
                        });
                    }
                }
                let id = ResponseId {
                    quantity: c.measure.quantity(),
                    point,
                };
                let response = match responses.iter().position(|r| *r == id) {
                    Some(k) => k,
                    None => {
                        responses.push(id);
                        responses.len() - 1
                    }
                };
                checks.push(Check {
                    criterion: ci,
                    point,
                    response,
                });
            }
        }
        Ok(Plan {
            responses,
            checks,
            v_cr: slamming_threshold_velocity(ship.lpp, ship.g),
            g: ship.g,
        })
    }

    /// The responses to compute, in the order [`Plan::evaluate`] expects their moments.
    pub fn responses(&self) -> &[ResponseId] {
        &self.responses
    }

    /// Number of checks (criteria × points).
    pub fn len(&self) -> usize {
        self.checks.len()
    }

    /// Whether the plan has no checks.
    pub fn is_empty(&self) -> bool {
        self.checks.is_empty()
    }

    /// Every check's value and limit from the moments of [`Plan::responses`].
    pub fn evaluate(
        &self,
        set: &CriteriaSet,
        ship: &Ship,
        moments: &[Moments],
    ) -> Vec<CheckResult> {
        self.checks
            .iter()
            .map(|ch| {
                let c = &set.criteria[ch.criterion];
                let m = &moments[ch.response];
                let point = ch.point.map(|i| &ship.points[i]);
                let value = match c.measure {
                    Measure::Rms(_) => m.std(),
                    Measure::Significant(_) => 2.0 * m.std(),
                    Measure::Slamming => point
                        .and_then(|p| p.local_draught)
                        .map_or(0.0, |d| slamming(m, d, self.v_cr).probability),
                    Measure::GreenWater => point
                        .and_then(|p| p.freeboard)
                        .map_or(0.0, |f| green_water(m, f).probability),
                    Measure::Msi { hours } => msi_from_moments(m, hours, self.g),
                    Measure::MsiIso { hours } => msi_iso(m.std(), hours * 3600.0),
                    Measure::Mii {
                        tipping_coefficient,
                        ..
                    } => tipping_rate_per_minute(m, tipping_coefficient, self.g),
                };
                CheckResult {
                    criterion: ch.criterion,
                    point: ch.point,
                    value,
                    limit: c.limit,
                }
            })
            .collect()
    }
}
