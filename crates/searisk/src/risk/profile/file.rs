//! The profile file as written (TOML tables, before validation; [`super::Profile::from_toml`]
//! validates them).

use serde::Deserialize;
use std::collections::BTreeMap;

use crate::risk::matrix::Severity;

/// The `[profile]` table.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileTable {
    /// Name.
    pub name: String,
    /// Where the profile's values come from.
    pub source: Option<String>,
    /// Criteria set name (or file, resolved by the caller).
    pub criteria: String,
    /// `keep-speed` or `reduce-speed`.
    pub policy: String,
    /// Speed step [kn] of `reduce-speed`.
    pub speed_step_kn: Option<f64>,
    /// Lowest speed [kn] of `reduce-speed`.
    pub min_speed_kn: Option<f64>,
    /// JONSWAP γ (default 3.3).
    pub gamma: Option<f64>,
    /// cosⁿ spreading exponent n, even (2: cos²; none: long-crested).
    pub spreading_n: Option<i64>,
    /// VBM limit [kN·m] (default: IACS UR S11).
    pub vbm_limit_kn_m: Option<f64>,
    /// `4dof`, `surf-riding` or `off` (default `4dof`).
    pub loss_of_control: Option<String>,
    /// Operating hours per year, shared among legs given by `share`.
    pub hours_per_year: Option<f64>,
    /// Response model: `closed-form` (default) or `strip` (needs the ship's `[hull]`).
    pub model: Option<crate::ship::ModelKind>,
    /// `imo-guidance`: the least H_s [m] where the guidance is applied (default 0.04 L).
    pub guidance_min_hs_m: Option<f64>,
    /// The craft's operating limit on H_s [m]: sea states above it are cancelled sailings.
    pub max_hs_m: Option<f64>,
    /// `dsa`: simulated hours over all loss-of-control conditions, first stage (default 80).
    pub dsa_budget_hours: Option<f64>,
    /// `dsa`: least simulated hours of a condition (default 0.1).
    pub dsa_min_hours: Option<f64>,
    /// `dsa`: seed of the random seas (default 1).
    pub dsa_seed: Option<u64>,
    /// `dsa`: simulated hours of the second stage, in the conditions that carry the split-time
    /// estimates' upper ends (default 60).
    pub dsa_refine_hours: Option<f64>,
}

/// One `[[leg]]`.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct LegSpec {
    /// Name.
    pub name: String,
    /// Operating hours per year (or `share`).
    pub hours_per_year: Option<f64>,
    /// Share of the profile's `hours_per_year` (or `hours_per_year`).
    pub share: Option<f64>,
    /// Scatter CSV (relative to the profile) or `builtin:NAME`.
    pub scatter: String,
    /// Headings [deg] (0 following, 180 head seas); or a `route`.
    #[serde(default)]
    pub headings_deg: Vec<f64>,
    /// Their weights.
    #[serde(default)]
    pub heading_weights: Vec<f64>,
    /// Nominal speeds [kn] (default with a route: its speed).
    #[serde(default)]
    pub speeds_kn: Vec<f64>,
    /// Their weights.
    #[serde(default)]
    pub speed_weights: Vec<f64>,
    /// The leg as a route: waypoints and a speed ([`super::route`]); the headings then follow
    /// from the segments' courses and `wave_sectors`.
    pub route: Option<crate::risk::route::RouteSpec>,
    /// With a route: the directions the waves come from, their probabilities and optionally
    /// their own scatter diagrams.
    #[serde(default)]
    pub wave_sectors: Vec<crate::risk::route::WaveSectorSpec>,
    /// Duration of one sailing [h] (default with a route: its hours between the waypoints), to
    /// count cancelled sailings.
    pub sailing_hours: Option<f64>,
}

/// A consequence class and cost for an event (or a kind of event).
#[derive(Debug, Clone, Copy, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct ConsequenceSpec {
    /// FSA severity.
    pub severity: Option<Severity>,
    /// Cost per event (currency units).
    pub cost: Option<f64>,
}

/// The `[costs]` table (currency units; all default 0 except the structural-weight inputs).
#[derive(Debug, Clone, Copy, Default, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct CostRates {
    /// Cost of one hour of delay, the operator's and the passengers' together (or give its two
    /// parts, `operator_cost_per_hour` and `passenger_time_cost_per_hour`).
    pub schedule_cost_per_hour: Option<f64>,
    /// The operator's cash cost of one hour of delay (crew, ship time; fuel is costed apart).
    pub operator_cost_per_hour: Option<f64>,
    /// The passengers' time lost in one hour of delay (passengers × value of time).
    pub passenger_time_cost_per_hour: Option<f64>,
    /// The operator's cost of one cancelled sailing (lost revenue net of running costs saved).
    pub cancelled_sailing_cost: Option<f64>,
    /// The passengers' time lost by one cancelled sailing (passengers × wait × value of time).
    pub cancelled_sailing_passenger_cost: Option<f64>,
    /// Fuel cost per hour at the nominal speed.
    pub fuel_cost_per_hour: Option<f64>,
    /// Building cost per tonne of structure.
    pub structure_cost_per_tonne: Option<f64>,
    /// Watson & Gilfillan K (default 0.031, ferries).
    pub steel_coefficient: Option<f64>,
    /// Interest rate of the capital annuity (default 0.08).
    pub interest_rate: Option<f64>,
    /// Lifetime [years] (default 20).
    pub lifetime_years: Option<f64>,
}

/// The whole profile file.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileFile {
    /// Settings.
    pub profile: ProfileTable,
    /// Legs.
    pub leg: Vec<LegSpec>,
    /// Consequences by event name or kind.
    #[serde(default)]
    pub consequences: BTreeMap<String, ConsequenceSpec>,
    /// Cost rates.
    #[serde(default)]
    pub costs: CostRates,
}
