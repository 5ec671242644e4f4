//! Risk and cost over the operational profile: each event's frequency with its consequence class
//! (the FSA risk matrix of [`super::matrix`]) and cost, and the expected annual cost broken down
//! into events, delay, fuel and the building-cost annuity ([`super::cost`]).
//!
//! Default consequence classes (override them per event or per kind in `[consequences]`), an
//! **assumption** of this tool, not of the report:
//!
//! | kind | severity |
//! |---|---|
//! | `criterion` (motion limits exceeded: injury, disorientation) | minor |
//! | `slamming` (a load event: its cost, not a safety consequence by itself) | none |
//! | `green_water` | significant |
//! | `vbm_exceedance` (the rule wave moment exceeded) | severe |
//! | `surf_riding` (a surf-ride that does not broach; broaching is its own event) | minor |
//! | `broaching` | severe |
//! | `capsize` | catastrophic |

use super::cost::{annuity, structural_weight};
use super::longterm::{EventEstimate, LongTerm};
use super::matrix::{frequency_index, Band, Severity};
pub use super::profile::kind;
use super::profile::Profile;
use crate::error::Result;
use crate::Ship;

/// One row of the risk table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RiskRow {
    /// The event and its frequency (serialised inline: `name`, `hazard`, `per_hour`,
    /// `per_year`).
    #[serde(flatten)]
    pub event: EventEstimate,
    /// Consequence class.
    pub severity: Severity,
    /// FI (None when the event never occurs).
    pub frequency_index: Option<u8>,
    /// SI of the severity (None for `none`).
    pub severity_index: Option<u8>,
    /// RI = FI + SI (None without a frequency or a severity index).
    pub risk_index: Option<u8>,
    /// Band of RI.
    pub band: Option<Band>,
    /// FI of the ends of the event's 95 % interval, where it has one ([low, high]; a lower end
    /// of 0 reads FI 1, "at most extremely remote"): an unseen event keeps its range.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_index_range: Option<[u8; 2]>,
    /// RI of the ends of the interval (FI range + SI).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub risk_index_range: Option<[u8; 2]>,
    /// Equivalent fatalities per year: per_year × 10^(SI − 3).
    #[serde(rename = "risk_equivalent_fatalities_per_year")]
    pub risk: f64,
    /// Cost per event.
    pub cost_per_event: f64,
    /// Cost per year.
    pub cost_per_year: f64,
}

/// The expected annual cost and its parts (currency units per year).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CostBreakdown {
    /// Σ events × their cost.
    #[serde(rename = "events_per_year")]
    pub events: f64,
    /// Delay hours × the delay rates (`schedule_cost_per_hour`, or the operator's and the
    /// passengers' parts); cancelled sailings are apart, in `cancellations_per_year`.
    #[serde(rename = "delay_per_year")]
    pub delay: f64,
    /// The operator's part of `delay` (None where one schedule rate was given).
    #[serde(rename = "delay_operator_per_year")]
    pub delay_operator: Option<f64>,
    /// The passengers' time part of `delay` (None where one schedule rate was given).
    #[serde(rename = "delay_passenger_time_per_year")]
    pub delay_passenger_time: Option<f64>,
    /// Cancelled sailings a year (by the operating limit).
    pub cancelled_sailings_per_year: f64,
    /// Cancelled sailings × the cost of one (the operator's and the passengers').
    #[serde(rename = "cancellations_per_year")]
    pub cancellations: f64,
    /// Fuel change from speed reduction (negative: saved).
    #[serde(rename = "fuel_per_year")]
    pub fuel: f64,
    /// Building-cost annuity.
    #[serde(rename = "building_per_year")]
    pub building: f64,
    /// Structural weight [t] behind it.
    pub structural_weight_t: f64,
    /// Building cost (capital).
    pub building_capital: f64,
    /// Total per year.
    pub total_per_year: f64,
}

/// Risk rows and costs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RiskReport {
    /// One row per event.
    pub rows: Vec<RiskRow>,
    /// Costs.
    pub costs: CostBreakdown,
}

/// The severity of an event kind without a `[consequences]` entry. Criterion exceedance hours
/// are `none`: an hour above a motion limit is operability and cost, and no injury model says how
/// many people it hurts (issue 24: as `minor` events they gave 10.1 of the example route's 10.5
/// equivalent fatalities a year, and their frequency index depended on the unit of time).
fn default_severity(kind: &str) -> Severity {
    match kind {
        "criterion" => Severity::None,
        "green_water" => Severity::Significant,
        "vbm_exceedance" | "broaching" | "stability_failure" => Severity::Severe,
        "capsize" => Severity::Catastrophic,
        "slamming" => Severity::None,
        _ => Severity::Minor,
    }
}

/// The risk table and the cost breakdown of a long-term result on a profile.
pub fn assess(ship: &Ship, profile: &Profile, lt: &LongTerm) -> Result<RiskReport> {
    let rows: Vec<RiskRow> = lt
        .events
        .iter()
        .map(|e| {
            let k = kind(&e.name);
            let spec = profile
                .consequences
                .get(&e.name)
                .or_else(|| profile.consequences.get(k));
            // Criterion hours carry no fatalities, whatever the profile says (the profile reader
            // refuses a severity on them).
            let severity = if k == "criterion" {
                Severity::None
            } else {
                spec.and_then(|c| c.severity)
                    .unwrap_or_else(|| default_severity(k))
            };
            // A slamming or green-water criterion's hours are priced by the counted events of
            // the same point (issue 24, item 6): not costed twice.
            let counted = e
                .cost_counted_by
                .as_ref()
                .is_some_and(|n| lt.events.iter().any(|o| &o.name == n));
            let cost = if counted {
                0.0
            } else {
                spec.and_then(|c| c.cost).unwrap_or(0.0)
            };
            let fi = frequency_index(e.per_year);
            let ri = fi.zip(severity.index()).map(|(f, s)| f + s);
            let fi_range = e.ci95_per_year.map(|[lo, hi]| {
                [
                    frequency_index(lo).unwrap_or(1),
                    frequency_index(hi).unwrap_or(1),
                ]
            });
            let ri_range = fi_range
                .zip(severity.index())
                .map(|([a, b], s)| [a + s, b + s]);
            RiskRow {
                event: e.clone(),
                severity,
                frequency_index: fi,
                severity_index: severity.index(),
                risk_index: ri,
                band: ri.map(Band::of),
                frequency_index_range: fi_range,
                risk_index_range: ri_range,
                risk: e.per_year * severity.equivalent_fatalities(),
                cost_per_event: cost,
                cost_per_year: cost * e.per_year,
            }
        })
        .collect();
    let c = &profile.costs;
    let events: f64 = rows.iter().map(|r| r.cost_per_year).sum();
    // Delay: the operator's cash and the passengers' time, apart where both are given.
    let (delay, delay_operator, delay_passenger_time) = match c.schedule_cost_per_hour {
        Some(rate) => (lt.delay_hours_per_year * rate, None, None),
        None => {
            let op = lt.delay_hours_per_year * c.operator_cost_per_hour.unwrap_or(0.0);
            let pax = lt.delay_hours_per_year * c.passenger_time_cost_per_hour.unwrap_or(0.0);
            (op + pax, Some(op), Some(pax))
        }
    };
    // Cancelled sailings (above the operating limit) are costed per sailing.
    let cancellations = lt.cancelled_sailings_per_year
        * (c.cancelled_sailing_cost.unwrap_or(0.0)
            + c.cancelled_sailing_passenger_cost.unwrap_or(0.0));
    let fuel = lt.fuel_change * lt.hours_per_year * c.fuel_cost_per_hour.unwrap_or(0.0);
    let (weight, capital, building) = match (c.structure_cost_per_tonne, ship.depth) {
        (Some(rate), Some(depth)) if rate > 0.0 => {
            let w = structural_weight(
                ship.lpp,
                ship.breadth_moulded.unwrap_or(ship.breadth),
                ship.draught,
                depth,
                c.steel_coefficient.unwrap_or(0.031),
            )?;
            let cap = w * rate;
            let a = annuity(
                cap,
                c.interest_rate.unwrap_or(0.08),
                c.lifetime_years.unwrap_or(20.0),
            )?;
            (w, cap, a)
        }
        _ => (0.0, 0.0, 0.0),
    };
    Ok(RiskReport {
        rows,
        costs: CostBreakdown {
            events,
            delay,
            delay_operator,
            delay_passenger_time,
            cancelled_sailings_per_year: lt.cancelled_sailings_per_year,
            cancellations,
            fuel,
            building,
            structural_weight_t: weight,
            building_capital: capital,
            total_per_year: events + delay + cancellations + fuel + building,
        },
    })
}
