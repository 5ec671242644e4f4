//! The operational profile file (TOML): route legs with their wave climate, headings and speeds,
//! the master's speed policy, consequence classes and cost rates. Parsing is pure; the caller
//! reads the files (the profile and its scatter CSVs) and passes a resolver.
//!
//! ```toml
//! [profile]
//! name = "Irish Sea, Liverpool–Dublin"
//! criteria = "nordforsk-fast-craft"   # criteria events and the policy's test
//! policy = "reduce-speed"             # or "keep-speed", or "imo-guidance" (MSC.1/Circ.1228)
//! guidance_min_hs_m = 3.5             # "imo-guidance": least H_s where it applies (0.04 L)
//! speed_step_kn = 5.0
//! min_speed_kn = 15.0
//! gamma = 3.3                         # JONSWAP γ of every sea state
//! spreading_n = 2                     # cosⁿ spreading (2: cos²); omit for long-crested seas
//! vbm_limit_kn_m = 1.2e5              # default: the IACS UR S11 wave moment
//! max_hs_m = 4.0                      # operating limit: higher seas are cancelled sailings
//! loss_of_control = "dsa"             # or "4dof", "surf-riding" or "off"
//! dsa_budget_hours = 80.0             # "dsa": simulated hours over all conditions (first stage)
//! dsa_min_hours = 0.1                 # "dsa": least simulated hours of a condition
//! dsa_refine_hours = 60.0             # "dsa": second stage, where the rates' upper ends come from
//! dsa_seed = 1                        # "dsa": seed of the random seas
//!
//! [[leg]]
//! name = "Liverpool–Dublin"
//! hours_per_year = 3000.0             # or share = 0.5 of [profile] hours_per_year
//! scatter = "irish-sea-scatter.csv"   # or "builtin:dnv-north-atlantic"
//! headings_deg = [0, 45, 90, 135, 180]
//! heading_weights = [0.2, 0.2, 0.2, 0.2, 0.2]
//! speeds_kn = [38.0]
//! speed_weights = [1.0]
//!
//! [consequences.broaching]            # per event name, or per kind (`slamming`, `criterion`)
//! severity = "severe"
//! cost = 2.0e5
//!
//! [costs]
//! schedule_cost_per_hour = 3000.0
//! fuel_cost_per_hour = 4000.0         # at the nominal speed
//! structure_cost_per_tonne = 0.0
//! steel_coefficient = 0.031
//! interest_rate = 0.08
//! lifetime_years = 20.0
//! ```

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

use crate::error::{require_in, Error, Result};
use crate::risk::matrix::Severity;
use crate::units::knots_to_ms;
use crate::waves::{Scatter, Spreading};

/// The kinds of event the long-term sums produce; `[consequences]` keys must start with one.
pub const EVENT_KINDS: [&str; 8] = [
    "criterion",
    "slamming",
    "green_water",
    "vbm_exceedance",
    "surf_riding",
    "broaching",
    "stability_failure",
    "capsize",
];

/// The kind of an event name: the part before `:` or `@`.
pub fn kind(name: &str) -> &str {
    name.split([':', '@']).next().unwrap_or(name)
}

/// One route leg.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Leg {
    /// Name.
    pub name: String,
    /// Operating hours per year on this leg.
    pub hours_per_year: f64,
    /// Wave climate (validated, probabilities summing to 1).
    pub scatter: Scatter,
    /// Wave headings β [rad] (0 following, π head seas) with their weights (summing to 1).
    pub headings: Vec<(f64, f64)>,
    /// Nominal speeds [m/s] with their weights (summing to 1).
    pub speeds: Vec<(f64, f64)>,
    /// Duration of one sailing [h]: the route's hours between its waypoints, or the leg's
    /// `sailing_hours`; cancelled sailings are counted with it (None: not known).
    pub sailing_hours: Option<f64>,
}

/// The master's speed policy.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Policy {
    /// Keep the nominal speed whatever the sea.
    KeepSpeed,
    /// Reduce speed in steps [m/s] down to a minimum [m/s] until the criteria set is met.
    Reduce {
        /// Step [m/s].
        step: f64,
        /// Lowest speed [m/s].
        min_speed: f64,
    },
    /// The master follows MSC.1/Circ.1228 §4.2.1 in following and quartering seas: where the
    /// encounter angle is within 135°–225° (|β| < 45°) and the speed above 1.8√L/cos β kn, the
    /// speed is brought down to that limit or the course turned to |β| = 50°, whichever costs
    /// less time; in sea states of H_s ≥ `min_hs` (default 0.04 L, the guidance's own height for
    /// dangerous following seas, §4.2.2; docs/decisions.md#d-dsa-7). Then the criteria set is
    /// met by speed steps as `Reduce`.
    ImoGuidance {
        /// Step [m/s].
        step: f64,
        /// Lowest speed [m/s].
        min_speed: f64,
        /// Least H_s [m] where the guidance is applied (None: 0.04 L).
        min_hs: Option<f64>,
    },
}

impl Policy {
    /// The profile name of the policy.
    pub fn name(&self) -> &'static str {
        match self {
            Policy::KeepSpeed => "keep-speed",
            Policy::Reduce { .. } => "reduce-speed",
            Policy::ImoGuidance { .. } => "imo-guidance",
        }
    }
}

/// Candidate speeds of a nominal speed under the policy, fastest first.
pub(crate) fn candidates(v0: f64, policy: &Policy) -> Vec<f64> {
    match policy {
        Policy::KeepSpeed => vec![v0],
        Policy::Reduce { step, min_speed }
        | Policy::ImoGuidance {
            step, min_speed, ..
        } => {
            let mut v = vec![v0];
            let mut x = v0 - step;
            while x >= *min_speed - 1e-9 && x > 0.0 {
                v.push(x);
                x -= step;
            }
            v
        }
    }
}

/// The loss-of-control models to include.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum LossOfControl {
    /// None.
    Off,
    /// Surf-riding by the Melnikov threshold on the SGISC grid.
    SurfRiding,
    /// Surf-riding plus broaching and capsize from the 4-DOF model on the local-wave grid.
    FourDof,
    /// Surf-riding, broaching and capsize by direct simulation of the 4-DOF model in irregular
    /// seas, with intervals ([`super::loss_of_control::table`]).
    Dsa,
}

/// Default first-stage hours of the loss-of-control table (`dsa_budget_hours`).
pub const DEFAULT_BUDGET_HOURS: f64 = 80.0;
/// Default least hours of a condition (`dsa_min_hours`).
pub const DEFAULT_MIN_HOURS: f64 = 0.1;
/// Default second-stage hours (`dsa_refine_hours`).
pub const DEFAULT_REFINE_HOURS: f64 = 60.0;

/// Settings of the direct-simulation loss-of-control table (`loss_of_control = "dsa"`,
/// [`crate::risk::loss_of_control::table`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TableSettings {
    /// Simulated hours over all conditions.
    pub budget_hours: f64,
    /// Least simulated hours of a condition.
    pub min_hours: f64,
    /// Seed of the random seas (each condition draws from its own seed, `seed` + its index).
    pub seed: u64,
    /// Wave components per realisation.
    pub components: usize,
    /// JONSWAP γ.
    pub gamma: f64,
    /// cosⁿ spreading exponent (None: long-crested).
    pub spreading_n: Option<u32>,
    /// Simulated hours of the second stage, given to the conditions that carry the split-time
    /// estimates' upper ends (0: none; [`crate::risk::loss_of_control::table`]).
    #[serde(default)]
    pub refine_hours: f64,
}

impl Default for TableSettings {
    /// 80 simulated hours, at least 0.1 h a condition, then 60 h where the rates' upper ends
    /// come from; seed 1, 200 components, γ 3.3, cos² (issue 24: until then 400 h by hours,
    /// at least 0.25 h a condition, and no second stage).
    fn default() -> Self {
        TableSettings {
            budget_hours: DEFAULT_BUDGET_HOURS,
            min_hours: DEFAULT_MIN_HOURS,
            seed: 1,
            components: 200,
            gamma: 3.3,
            spreading_n: Some(2),
            refine_hours: DEFAULT_REFINE_HOURS,
        }
    }
}

mod file;
pub use file::{ConsequenceSpec, CostRates, LegSpec, ProfileFile, ProfileTable};

/// A validated profile.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Profile {
    /// Name.
    pub name: String,
    /// Source text.
    pub source: Option<String>,
    /// Criteria set name or file.
    pub criteria: String,
    /// Legs.
    pub legs: Vec<Leg>,
    /// Policy.
    pub policy: Policy,
    /// γ.
    pub gamma: f64,
    /// Spreading.
    pub spreading: Option<Spreading>,
    /// VBM limit [N·m], None: IACS.
    pub vbm_limit: Option<f64>,
    /// Operating limit on H_s [m] (`max_hs_m`; None: none).
    pub max_hs: Option<f64>,
    /// Loss-of-control models.
    pub loss_of_control: LossOfControl,
    /// Settings of the direct-simulation table (`loss_of_control = "dsa"`).
    pub dsa: TableSettings,
    /// Consequences.
    pub consequences: BTreeMap<String, ConsequenceSpec>,
    /// Costs.
    pub costs: CostRates,
    /// Response model of the seakeeping part (`model` key; the closed form by default).
    pub model: crate::ship::ModelKind,
    /// The routes of the legs given as waypoints (for `searisk route`), in leg order.
    pub routes: Vec<super::route::LegRoute>,
}

/// Parses `4dof`, `surf-riding` or `off`.
pub fn loss_of_control(name: &str) -> Result<LossOfControl> {
    match name {
        "4dof" => Ok(LossOfControl::FourDof),
        "dsa" => Ok(LossOfControl::Dsa),
        "surf-riding" => Ok(LossOfControl::SurfRiding),
        "off" => Ok(LossOfControl::Off),
        other => Err(Error::Inconsistent(format!(
            "loss_of_control = \"{other}\": allowed \"dsa\", \"4dof\", \"surf-riding\" or \"off\""
        ))),
    }
}

fn weights(field: &str, values: &[f64], weights: &[f64]) -> Result<Vec<f64>> {
    if values.is_empty() || values.len() != weights.len() {
        return Err(Error::Inconsistent(format!(
            "{field}: {} values and {} weights; give one weight per value (at least one)",
            values.len(),
            weights.len()
        )));
    }
    for (i, w) in weights.iter().enumerate() {
        require_in(
            &format!("{field} weight {}", i + 1),
            *w,
            0.0,
            f64::INFINITY,
            false,
            "≥ 0",
        )?;
    }
    let total: f64 = weights.iter().sum();
    if total.is_nan() || total <= 0.0 {
        return Err(Error::Inconsistent(format!(
            "{field}: the weights sum to 0"
        )));
    }
    Ok(weights.iter().map(|w| w / total).collect())
}

impl Profile {
    /// Parses and validates a profile; `scatter(name)` resolves a leg's `scatter` value (a file
    /// relative to the profile, or `builtin:NAME`, see [`crate::waves::scatter::builtin`]) to its
    /// validated diagram.
    pub fn from_toml(text: &str, mut scatter: impl FnMut(&str) -> Result<Scatter>) -> Result<Self> {
        let f: ProfileFile = toml::from_str(text).map_err(|e| Error::from_toml(&e))?;
        let p = &f.profile;
        let step_and_min = || -> Result<(f64, f64)> {
            Ok((
                knots_to_ms(require_in(
                    "profile.speed_step_kn",
                    p.speed_step_kn.unwrap_or(5.0),
                    // At least 0.1 kn: the speed search takes at most a thousand steps (a step
                    // of 1e-12 kn would never end).
                    0.1,
                    50.0,
                    false,
                    "kn (0.1 to 50)",
                )?),
                knots_to_ms(require_in(
                    "profile.min_speed_kn",
                    p.min_speed_kn.unwrap_or(5.0),
                    0.0,
                    100.0,
                    true,
                    "kn (above 0)",
                )?),
            ))
        };
        let policy = match p.policy.as_str() {
            "keep-speed" => Policy::KeepSpeed,
            "reduce-speed" => {
                let (step, min_speed) = step_and_min()?;
                Policy::Reduce { step, min_speed }
            }
            "imo-guidance" => {
                let (step, min_speed) = step_and_min()?;
                let min_hs = p
                    .guidance_min_hs_m
                    .map(|h| {
                        require_in("profile.guidance_min_hs_m", h, 0.0, 30.0, false, "m (0 to 30)")
                    })
                    .transpose()?;
                Policy::ImoGuidance {
                    step,
                    min_speed,
                    min_hs,
                }
            }
            other => {
                return Err(Error::Inconsistent(format!(
                    "profile.policy = \"{other}\": allowed \"keep-speed\", \"reduce-speed\" or \"imo-guidance\""
                )))
            }
        };
        let loss_of_control = loss_of_control(p.loss_of_control.as_deref().unwrap_or("4dof"))?;
        let gamma = require_in(
            "profile.gamma",
            p.gamma.unwrap_or(3.3),
            1.0,
            7.0,
            false,
            "(1 to 7)",
        )?;
        let spreading = p.spreading_n.map(Spreading::cos_n).transpose()?;
        let dsa = TableSettings {
            budget_hours: require_in(
                "profile.dsa_budget_hours",
                p.dsa_budget_hours.unwrap_or(DEFAULT_BUDGET_HOURS),
                0.01,
                1e5,
                false,
                "h (0.01 to 100 000)",
            )?,
            min_hours: require_in(
                "profile.dsa_min_hours",
                p.dsa_min_hours.unwrap_or(DEFAULT_MIN_HOURS),
                0.001,
                1e4,
                false,
                "h (0.001 to 10 000)",
            )?,
            seed: p.dsa_seed.unwrap_or(1),
            components: 200,
            gamma,
            spreading_n: spreading.map(|s| s.n()),
            refine_hours: require_in(
                "profile.dsa_refine_hours",
                p.dsa_refine_hours.unwrap_or(DEFAULT_REFINE_HOURS),
                0.0,
                1e5,
                false,
                "h (0 to 100 000)",
            )?,
        };
        let vbm_limit = p
            .vbm_limit_kn_m
            .map(|v| {
                require_in(
                    "profile.vbm_limit_kn_m",
                    v,
                    0.0,
                    f64::INFINITY,
                    true,
                    "kN·m (> 0)",
                )
            })
            .transpose()?
            .map(|v| v * 1e3);
        if f.leg.is_empty() {
            return Err(Error::Missing {
                field: "[[leg]]".into(),
                hint: "give at least one route leg".into(),
            });
        }
        let mut legs = Vec::new();
        let mut routes = Vec::new();
        for (k, l) in f.leg.iter().enumerate() {
            let field = |s: &str| format!("leg[{}] ({}).{s}", k + 1, l.name);
            let hours = match (l.hours_per_year, l.share, p.hours_per_year) {
                (Some(h), None, _) => require_in(
                    &field("hours_per_year"),
                    h,
                    0.0,
                    8760.0,
                    true,
                    "h (0 to 8760)",
                )?,
                (None, Some(sh), Some(total)) => {
                    let total = require_in(
                        "profile.hours_per_year",
                        total,
                        0.0,
                        8760.0,
                        true,
                        "h (0 to 8760)",
                    )?;
                    total * require_in(&field("share"), sh, 0.0, 1.0, true, "(0 to 1)")?
                }
                (None, Some(_), None) => {
                    return Err(Error::Missing {
                        field: "profile.hours_per_year".into(),
                        hint: format!("{} gives a share of it", field("share")),
                    })
                }
                _ => {
                    return Err(Error::Inconsistent(format!(
                        "{}: give exactly one of hours_per_year and share",
                        field("")
                    )))
                }
            };
            let (speeds_kn, speed_weights) = match (&l.route, l.speeds_kn.is_empty()) {
                (Some(r), true) => (vec![r.speed_kn], vec![1.0]),
                _ => (l.speeds_kn.clone(), l.speed_weights.clone()),
            };
            let sw = weights(&field("speeds_kn"), &speeds_kn, &speed_weights)?;
            let mut speeds = Vec::new();
            for (v, w) in speeds_kn.iter().zip(sw) {
                require_in(
                    &field("speeds_kn"),
                    *v,
                    super::route::MIN_ROUTE_SPEED_KN,
                    100.0,
                    false,
                    "kn (0.5 to 100)",
                )?;
                speeds.push((knots_to_ms(*v), w));
            }
            let sailing_hours = l
                .sailing_hours
                .map(|h| {
                    require_in(
                        &field("sailing_hours"),
                        h,
                        0.0,
                        hours,
                        true,
                        "h (more than 0, at most the leg's hours_per_year)",
                    )
                })
                .transpose()?;
            let Some(r) = &l.route else {
                if !l.wave_sectors.is_empty() {
                    return Err(Error::Inconsistent(format!(
                        "{}: wave_sectors need a route",
                        field("")
                    )));
                }
                let hw = weights(&field("headings_deg"), &l.headings_deg, &l.heading_weights)?;
                let mut headings = Vec::new();
                for (h, w) in l.headings_deg.iter().zip(hw) {
                    require_in(
                        &field("headings_deg"),
                        *h,
                        0.0,
                        180.0,
                        false,
                        "deg (0 following to 180 head seas)",
                    )?;
                    headings.push((h.to_radians(), w));
                }
                legs.push(Leg {
                    name: l.name.clone(),
                    hours_per_year: hours,
                    scatter: scatter(&l.scatter)?,
                    headings,
                    speeds,
                    sailing_hours,
                });
                continue;
            };
            if !l.headings_deg.is_empty() || !l.heading_weights.is_empty() {
                return Err(Error::Inconsistent(format!(
                    "{}: give headings_deg or a route, not both",
                    field("")
                )));
            }
            let (parts, route) = super::route::expand(&l.name, r, &l.wave_sectors, &field)?;
            let route_hours: f64 = route.segments.iter().map(|s| s.hours).sum();
            let sailing_hours = sailing_hours.or(Some(route_hours));
            for part in parts {
                legs.push(Leg {
                    name: part.name,
                    hours_per_year: hours * part.share,
                    scatter: scatter(part.scatter.as_deref().unwrap_or(&l.scatter))?,
                    headings: part.headings,
                    speeds: speeds.clone(),
                    sailing_hours,
                });
            }
            routes.push(route);
        }
        let total: f64 = legs.iter().map(|l| l.hours_per_year).sum();
        require_in(
            "total hours_per_year of the legs",
            total,
            0.0,
            8760.0,
            true,
            "h (at most 8760)",
        )?;
        for (name, c) in &f.consequences {
            let kind = kind(name);
            if !EVENT_KINDS.contains(&kind) {
                return Err(Error::Invalid {
                    field: format!("consequences.{name}"),
                    value: name.escape_debug().to_string(),
                    allowed: format!(
                        "an event kind ({}) or an event name that starts with one (`slamming@FP`)",
                        EVENT_KINDS.join(", ")
                    ),
                });
            }
            if kind == "criterion" && c.severity.is_some_and(|s| s != Severity::None) {
                return Err(Error::Invalid {
                    field: format!("consequences.{name}.severity"),
                    value: c.severity.map_or("", |s| s.name()).into(),
                    allowed: "none: criterion hours are operability and cost, not injuries (no \
                              injury model gives their equivalent fatalities; docs/risk.md)"
                        .into(),
                });
            }
            if let Some(v) = c.cost {
                require_in(
                    &format!("consequences.{name}.cost"),
                    v,
                    0.0,
                    f64::INFINITY,
                    false,
                    "≥ 0",
                )?;
            }
        }
        let c = &f.costs;
        for (k, v) in [
            ("schedule_cost_per_hour", c.schedule_cost_per_hour),
            ("operator_cost_per_hour", c.operator_cost_per_hour),
            (
                "passenger_time_cost_per_hour",
                c.passenger_time_cost_per_hour,
            ),
            ("cancelled_sailing_cost", c.cancelled_sailing_cost),
            (
                "cancelled_sailing_passenger_cost",
                c.cancelled_sailing_passenger_cost,
            ),
            ("fuel_cost_per_hour", c.fuel_cost_per_hour),
            ("structure_cost_per_tonne", c.structure_cost_per_tonne),
        ] {
            if let Some(x) = v {
                require_in(&format!("costs.{k}"), x, 0.0, f64::INFINITY, false, "≥ 0")?;
            }
        }
        if c.schedule_cost_per_hour.is_some()
            && (c.operator_cost_per_hour.is_some() || c.passenger_time_cost_per_hour.is_some())
        {
            return Err(Error::Inconsistent(
                "costs: give schedule_cost_per_hour (one rate for every delay hour) or \
                 operator_cost_per_hour and passenger_time_cost_per_hour (its two parts), not both"
                    .into(),
            ));
        }
        let max_hs = p
            .max_hs_m
            .map(|h| require_in("profile.max_hs_m", h, 0.0, 30.0, true, "m (0 to 30)"))
            .transpose()?;
        let per_sailing = c.cancelled_sailing_cost.unwrap_or(0.0)
            + c.cancelled_sailing_passenger_cost.unwrap_or(0.0);
        if let (Some(_), true) = (max_hs, per_sailing > 0.0) {
            if let Some(l) = legs.iter().find(|l| l.sailing_hours.is_none()) {
                return Err(Error::Missing {
                    field: format!("leg \"{}\".sailing_hours", l.name.escape_debug()),
                    hint: "cancelled sailings are costed per sailing: give the leg a route or \
                           sailing_hours (h, the duration of one sailing)"
                        .into(),
                });
            }
        }
        Ok(Profile {
            name: p.name.clone(),
            source: p.source.clone(),
            criteria: p.criteria.clone(),
            legs,
            policy,
            gamma,
            spreading,
            vbm_limit,
            max_hs,
            loss_of_control,
            dsa,
            consequences: f.consequences.clone(),
            costs: f.costs,
            model: p.model.unwrap_or_default(),
            routes,
        })
    }
}
