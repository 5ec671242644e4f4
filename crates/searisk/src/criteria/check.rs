//! Checking a criteria set against the moments of a condition: which responses a set needs,
//! and each criterion's value, limit and margin.

use super::interruptions::tipping_rate_per_minute;
use super::sets::{CriteriaSet, Measure, PointSelection};
use crate::error::{Error, Result};
use crate::human::sickness::{mean_absolute, msi_from_moments, msi_iso, msi_ohanlon_mccauley};
use crate::seakeeping::ResponseId;
use crate::ship::PointId;
use crate::ship::Ship;
use crate::statistics::events::{green_water, slamming, slamming_threshold_velocity};
use crate::statistics::Moments;

/// One evaluation of one criterion at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Check {
    criterion: usize,
    point: Option<PointId>,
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
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CheckResult {
    /// Index of the criterion in its set.
    pub criterion: usize,
    /// The point, where the criterion has one.
    pub point: Option<PointId>,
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
            let points: Vec<Option<PointId>> = match &c.point {
                PointSelection::None => vec![None],
                PointSelection::All => ship.point_ids().map(Some).collect(),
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
                    Measure::Msi { hours } => msi_from_moments(m.m0, m.m2, hours, self.g),
                    Measure::MsiIso { hours } => msi_iso(m.std(), hours * 3600.0),
                    Measure::MsiOhanlon => {
                        if m.m0 > 0.0 && m.m2 > 0.0 {
                            msi_ohanlon_mccauley(
                                mean_absolute(m.std()),
                                (m.m2 / m.m0).sqrt(),
                                self.g,
                            )
                        } else {
                            0.0
                        }
                    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::SSC3_TOML;
    use crate::statistics::{FrequencyGrid, SeaState, ShortTerm};
    use crate::waves::spectrum::Period;
    use crate::waves::Spectrum;

    fn evaluate(set_text: &str) -> (CriteriaSet, Vec<CheckResult>, Vec<Moments>) {
        let ship = Ship::from_toml(SSC3_TOML).unwrap();
        let set = CriteriaSet::from_toml(set_text).unwrap();
        let plan = Plan::new(&set, &ship).unwrap();
        let sea = SeaState::long_crested(Spectrum::jonswap(2.0, Period::Peak(7.0), 3.3).unwrap());
        let st = ShortTerm::new(
            &ship,
            &sea,
            FrequencyGrid::simpson(0.05, 4.0, 400).unwrap(),
            plan.responses().to_vec(),
        )
        .unwrap();
        let m = st.moments(15.0, 150f64.to_radians());
        (set.clone(), plan.evaluate(&set, &ship, &m), m)
    }

    #[test]
    fn values_follow_the_moments_and_the_two_msi_fits_agree_at_two_hours() {
        let (set, r, m) = evaluate(
            "name = \"t\"\n\
             [[criterion]]\nquantity = \"vertical_acceleration\"\npoint = \"FP\"\nlimit = 0.1\nunit = \"g\"\n\
             [[criterion]]\nquantity = \"vertical_acceleration\"\npoint = \"FP\"\nstatistic = \"significant\"\nlimit = 1\n\
             [[criterion]]\nquantity = \"msi\"\npoint = \"FP\"\nlimit = 1\nhours = 2\n\
             [[criterion]]\nquantity = \"msi_ohanlon\"\npoint = \"FP\"\nlimit = 1\n\
             [[criterion]]\nquantity = \"msi_iso\"\npoint = \"FP\"\nlimit = 1\nhours = 2\n",
        );
        assert_eq!(set.criteria.len(), 5);
        // One response serves the first four criteria; msi_iso needs the W_f-weighted one.
        assert_eq!(m.len(), 2);
        assert!((r[0].value - m[0].std()).abs() < 1e-12);
        assert!((r[1].value - 2.0 * m[0].std()).abs() < 1e-12);
        assert!((r[0].margin() - (1.0 - r[0].value / (0.1 * 9.81))).abs() < 1e-12);
        let (msi, ohanlon, iso) = (r[2].value, r[3].value, r[4].value);
        assert!(msi > 0.01 && msi < 1.0);
        assert!((msi - ohanlon).abs() < 0.03, "{msi} vs {ohanlon}");
        // The W_f weighting (≤ 1.01) can only lower the RMS.
        assert!(m[1].std() <= 1.01 * m[0].std() && iso > 0.0);
    }

    #[test]
    fn missing_points_and_point_data_are_named() {
        let ship = Ship::from_toml(SSC3_TOML).unwrap();
        let plan = |t: &str| Plan::new(&CriteriaSet::from_toml(t).unwrap(), &ship);
        let e = plan("name = \"t\"\n[[criterion]]\nquantity = \"heave\"\nlimit = 1\n[[criterion]]\nquantity = \"slamming\"\npoint = \"bridge\"\nlimit = 0.03\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("bridge") && e.contains("local_draught_m"), "{e}");
        let e = plan("name = \"t\"\n[[criterion]]\nquantity = \"roll\"\nlimit = 1\n[[criterion]]\nquantity = \"vertical_acceleration\"\npoint = \"galley\"\nlimit = 1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("galley") && e.contains("CoG"), "{e}");
        let e = CriteriaSet::from_toml(
            "name = \"t\"\n[[criterion]]\nquantity = \"msi_ohanlon\"\npoint = \"FP\"\nlimit = 0.2\nhours = 4\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("2-hour"), "{e}");
    }
}
