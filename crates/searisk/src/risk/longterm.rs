//! Long-term integration of the short-term results over an operational profile (report §4.1):
//! each hazard's events, their expected number per operating hour and per year, the long-term
//! distribution of the wave bending moment, and the time lost to voluntary speed reduction.
//!
//! For each route leg, scatter cell (H_s, T_z), nominal speed and wave heading — weighted by
//! the cell's probability and the speed and heading shares — the master's policy picks the
//! speed (keep it, or reduce it in steps until the criteria set is met), and the short-term
//! results at that speed give:
//!
//! | event | hazard | per operating hour |
//! |---|---|---|
//! | `criterion:<name>[@point]` | injury and disorientation | probability that the hour is spent above the criterion's limit |
//! | `slamming@P`, `green_water@P` | structural failure | expected number (Ochi's rates, statistics::events) |
//! | `vbm_exceedance` | structural failure | expected up-crossings of the limit, 3600·ν₀·exp(−M²/2σ²) (Rice, Gaussian peaks) |
//! | `surf_riding`, `broaching`, `capsize` | loss of control | encounters per hour of local waves whose worst outcome is the event, in following and quartering seas (β ≤ 45°): Σ w_ij·\|1 − U cos β/c_i\|·3600/T₀₁ over the SGISC grid, classified by the two-sided band Fn_cr < Fn cos β < Fn_wb and the 4-DOF zones ([`super::loss_of_control`]) |
//!
//! **Decisions:** the T_p of a cell is T_z/(T_z/T_p)(γ) (DNV-RP-C205); with linear responses the
//! moments of every cell of one T_z are those at H_s = 1 m scaled by H_s² (exact for linear
//! roll); local waves are counted as encounters (docs/risk.md, "Loss of control"). Per year =
//! per hour × the leg's hours.
//!
//! The long-term VBM distribution and the rule moment are in [`super::bending`].

use std::collections::HashMap;

use crate::broaching::events::Zone;
use crate::broaching::sgisc::{LocalWaveWeights, WaveShape};
use crate::criteria::check::Plan;
use crate::criteria::sets::{CriteriaSet, Measure};
use crate::error::{require_in, Error, Result};
pub use crate::risk::bending::iacs_wave_moment;
use crate::risk::bending::vbm_distribution;
use crate::risk::cost::{delay_per_hour, fuel_change_per_distance};
pub use crate::risk::loss_of_control::table::{LossCondition, LossTable};
use crate::risk::loss_of_control::{events_per_hour, four_dof_zones};
pub use crate::risk::loss_of_control::{surf_riding_grid, LossModels};
use crate::risk::profile::candidates;
pub use crate::risk::profile::{Leg, LossOfControl, Policy};
use crate::seakeeping::{Quantity, ResponseId};
use crate::ship::PointId;
use crate::statistics::events::{green_water, slamming, slamming_threshold_velocity};
use crate::statistics::short_term::Moments;
use crate::statistics::{FrequencyGrid, SeaState, ShortTerm};
use crate::waves::periods::dnv_tz_over_tp;
use crate::waves::spectrum::Period;
use crate::waves::{Spectrum, Spreading};
use crate::Ship;

/// The hazards of the report (§4.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum Hazard {
    /// Crew and passenger injury and disorientation (excessive motions).
    #[serde(rename = "injury and disorientation")]
    Injury,
    /// Structural failure (wave loads, slamming, green water).
    #[serde(rename = "structural failure")]
    Structural,
    /// Loss of control (surf-riding, broaching, capsize).
    #[serde(rename = "loss of control")]
    LossOfControl,
}

impl Hazard {
    /// The name in outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Hazard::Injury => "injury and disorientation",
            Hazard::Structural => "structural failure",
            Hazard::LossOfControl => "loss of control",
        }
    }
}

/// Options of the integration.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Options {
    /// JONSWAP peak enhancement γ.
    pub gamma: f64,
    /// Directional spreading (None: long-crested).
    pub spreading: Option<Spreading>,
    /// Frequency grid.
    pub grid: FrequencyGrid,
    /// VBM limit [N·m].
    pub vbm_limit: f64,
    /// Loss-of-control models.
    pub loss_of_control: LossOfControl,
    /// The craft's operating limit on H_s [m] (a high-speed craft's permit to operate): sea
    /// states above it are not sailed; their hours are cancelled sailings (None: no limit).
    pub max_hs: Option<f64>,
}

/// One event's estimate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EventEstimate {
    /// Name (`criterion:…`, `slamming@FP`, `vbm_exceedance`, `surf_riding`, …).
    pub name: String,
    /// Hazard.
    pub hazard: Hazard,
    /// Expected number per operating hour (for criteria: probability of an hour above the limit).
    pub per_hour: f64,
    /// Expected number per year.
    pub per_year: f64,
    /// 95 % interval of `per_year` where it is estimated from simulated counts (the
    /// loss-of-control events of `loss_of_control = "dsa"`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ci95_per_year: Option<[f64; 2]>,
    /// With `dsa`: the estimate that takes, where no event was simulated, the extrapolated rate
    /// of the condition (an estimate, not an observation).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extrapolated_per_year: Option<f64>,
    /// With `dsa`: how the rate was obtained, `direct` (counts in the simulation) or
    /// `split-time` (docs/dynamic-stability.md, "Rare events").
    #[serde(skip_serializing_if = "Option::is_none")]
    pub method: Option<&'static str>,
    /// For a slamming or green-water criterion: the counted event (`slamming@P`,
    /// `green_water@P`) whose cost per event already prices what the criterion's hours measure,
    /// so the hours are not costed too (issue 24, item 6).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost_counted_by: Option<String>,
}

/// The long-term result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LongTerm {
    /// Events in a stable order.
    pub events: Vec<EventEstimate>,
    /// Operating hours per year.
    pub hours_per_year: f64,
    /// Extra sailing hours per year from speed reduction.
    pub delay_hours_per_year: f64,
    /// Share of operating time at reduced speed.
    pub reduced_share: f64,
    /// Change of fuel per year as a fraction of the fuel at nominal speeds.
    pub fuel_change: f64,
    /// VBM long-term exceedance per cycle: (level [N·m], Q).
    pub vbm_curve: Vec<(f64, f64)>,
    /// VBM at Q = 10⁻⁸ per cycle [N·m].
    pub vbm_design: f64,
    /// Wave cycles of VBM per year.
    pub vbm_cycles_per_year: f64,
    /// Operating hours a year in sea states above the operating limit, not sailed
    /// ([`Options::max_hs`]).
    pub cancelled_hours_per_year: f64,
    /// Sailings a year cancelled by the operating limit: each leg's cancelled hours over its
    /// sailing's duration ([`Leg::sailing_hours`]; legs without one count none).
    pub cancelled_sailings_per_year: f64,
    /// Share of operating time under the MSC.1/Circ.1228 guidance (`imo-guidance`: speed
    /// brought to its limit or course turned).
    pub guidance_share: f64,
    /// The conditions met in following and quartering seas (|β| < 90°) with their hours, for
    /// the direct-simulation table (`loss_of_control = "dsa"`; empty otherwise).
    #[serde(skip)]
    pub loss_conditions: Vec<LossCondition>,
    /// The simulated hours of the loss-of-control table added ([`LongTerm::add_loss_of_control`]).
    pub loss_table_hours: Option<f64>,
    /// Scatter cells that could not be evaluated (a sea state outside the spectrum's range, a
    /// failed pass): recorded and left out of the sums, which go on without them.
    pub failed_cells: Vec<FailedCell>,
}

/// A scatter cell the long-term sums could not evaluate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FailedCell {
    /// The leg.
    pub leg: String,
    /// H_s [m].
    pub hs: f64,
    /// T_z [s].
    pub tz: f64,
    /// The operating hours per year the cell stands for, left out.
    pub hours_per_year: f64,
    /// Why.
    pub error: String,
}

/// The (H_s, T_z) of every scatter cell of the legs.
fn sea_states(legs: &[Leg]) -> Vec<(f64, f64)> {
    legs.iter()
        .flat_map(|l| l.scatter.iter().map(|c| (c.hs, c.tz)))
        .collect()
}

/// The local-wave weights of every sea state of the legs for ship length L [m] (a sweep passes
/// them to every variant of that length through [`LossModels::weights`]).
pub fn local_wave_weights(
    legs: &[Leg],
    length: f64,
    g: f64,
    gamma: f64,
) -> Result<LocalWaveWeights> {
    Ok(LocalWaveWeights::with_shape(
        length,
        g,
        &sea_states(legs),
        WaveShape::jonswap(gamma)?,
    ))
}

/// The responses the integration needs: the criteria plan's, then the VBM (at the returned
/// slot), then the relative motion at every point with a freeboard or a local draught (as
/// (point, slot) pairs).
fn response_plan(ship: &Ship, plan: &Plan) -> (Vec<ResponseId>, usize, Vec<(usize, usize)>) {
    let mut responses = plan.responses().to_vec();
    let vbm_slot = responses.len();
    responses.push(ResponseId {
        quantity: Quantity::Vbm,
        point: None,
    });
    let rel = ship
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.freeboard.is_some() || p.local_draught.is_some())
        .map(|(i, _)| {
            responses.push(ResponseId {
                quantity: Quantity::RelativeMotion,
                point: Some(PointId(i)),
            });
            (i, responses.len() - 1)
        })
        .collect();
    (responses, vbm_slot, rel)
}

/// The events of an integration in output order, with their hazards.
struct EventNames {
    names: Vec<(String, Hazard)>,
    index: HashMap<String, usize>,
    /// The event of each check of the criteria plan, in the plan's order.
    checks: Vec<String>,
    /// Per event of `names`: the counted event that carries its cost, for a slamming or
    /// green-water criterion at a point whose events are counted (issue 24, item 6).
    counted_by: Vec<Option<String>>,
}

impl EventNames {
    fn new(
        ship: &Ship,
        set: &CriteriaSet,
        plan: &Plan,
        rel: &[(usize, usize)],
        surf_riding: bool,
        four_dof: bool,
    ) -> Self {
        // The plan's checks once (their names and points; the moments do not matter here).
        let evaluated = plan.evaluate(set, ship, &vec![Moments::default(); plan.responses().len()]);
        let checks: Vec<String> = evaluated
            .iter()
            .map(|c| {
                let n = &set.criteria[c.criterion].name;
                match c.point.map(|p| &ship.points[p].name) {
                    // Set criteria name their point ("… at FP"): no second mention.
                    Some(p) if !n.ends_with(p.as_str()) => format!("criterion:{n}@{p}"),
                    _ => format!("criterion:{n}"),
                }
            })
            .collect();
        // The event counts behind a slamming or green-water criterion at a point (the same
        // point's `slamming@P` / `green_water@P`), so that its hours are not costed again.
        let counted: Vec<Option<String>> = evaluated
            .iter()
            .map(|c| {
                let p = &ship.points[c.point?];
                match set.criteria[c.criterion].measure {
                    Measure::Slamming if p.local_draught.is_some() => {
                        Some(format!("slamming@{}", p.name))
                    }
                    Measure::GreenWater if p.freeboard.is_some() => {
                        Some(format!("green_water@{}", p.name))
                    }
                    _ => None,
                }
            })
            .collect();
        let mut names: Vec<(String, Hazard)> = Vec::new();
        let mut counted_by = Vec::new();
        for (n, by) in checks.iter().zip(counted) {
            if !names.iter().any(|(m, _)| m == n) {
                names.push((n.clone(), Hazard::Injury));
                counted_by.push(by);
            }
        }
        for (i, _) in rel {
            let p = &ship.points[*i];
            if p.local_draught.is_some() {
                names.push((format!("slamming@{}", p.name), Hazard::Structural));
            }
            if p.freeboard.is_some() {
                names.push((format!("green_water@{}", p.name), Hazard::Structural));
            }
        }
        names.push(("vbm_exceedance".into(), Hazard::Structural));
        if surf_riding {
            names.push(("surf_riding".into(), Hazard::LossOfControl));
        }
        if four_dof {
            names.push(("broaching".into(), Hazard::LossOfControl));
            names.push(("capsize".into(), Hazard::LossOfControl));
        }
        counted_by.resize(names.len(), None);
        let index = names
            .iter()
            .enumerate()
            .map(|(i, (n, _))| (n.clone(), i))
            .collect();
        EventNames {
            names,
            index,
            checks,
            counted_by,
        }
    }
}

/// Moments `[speed][heading][response]` of one T_z class at H_s = 1 m.
type UnitGrid = Vec<Vec<Vec<Moments>>>;

/// The integration. `set` gives both the criteria events and the policy's test.
pub fn long_term(
    ship: &Ship,
    set: &CriteriaSet,
    legs: &[Leg],
    policy: &Policy,
    opts: &Options,
    models: &LossModels<'_>,
) -> Result<LongTerm> {
    let vessel = models.vessel;
    if legs.is_empty() {
        return Err(Error::Missing {
            field: "leg".into(),
            hint: "the profile needs at least one [[leg]]".into(),
        });
    }
    require_in("VBM limit", opts.vbm_limit, 0.0, f64::INFINITY, true, "N·m")?;
    let plan = Plan::new(set, ship)?;
    let (responses, vbm_slot, rel) = response_plan(ship, &plan);
    let v_cr = slamming_threshold_velocity(ship.lpp, ship.g);
    let bands = match opts.loss_of_control {
        LossOfControl::Off => None,
        _ => models.bands,
    };
    // The local-wave weights of every sea state, with the wave shape of the profile's JONSWAP
    // spectrum: the caller's when they cover the profile (a sweep shares them between
    // variants), else computed here once.
    let own;
    let shape = WaveShape::jonswap(opts.gamma)?;
    let weights = match (bands, models.weights) {
        (None, _) => None,
        (Some(_), Some(w)) if w.covers(ship.lpp, shape, &sea_states(legs)) => Some(w),
        (Some(_), _) => {
            own = local_wave_weights(legs, ship.lpp, ship.g, opts.gamma)?;
            Some(&own)
        }
    };
    let four_dof =
        opts.loss_of_control == LossOfControl::FourDof && vessel.is_some() && bands.is_some();
    let EventNames {
        names,
        index,
        checks: check_names,
        counted_by,
    } = EventNames::new(ship, set, &plan, &rel, bands.is_some(), four_dof);
    // Every event's slot in `per_year`, looked up once.
    let check_slots: Vec<usize> = check_names.iter().map(|n| index[n]).collect();
    let point_slots: Vec<(Option<usize>, Option<usize>)> = rel
        .iter()
        .map(|(i, _)| {
            let p = &ship.points[*i];
            let slot = |kind: &str| index.get(&format!("{kind}@{}", p.name)).copied();
            (
                p.local_draught.and(slot("slamming")),
                p.freeboard.and(slot("green_water")),
            )
        })
        .collect();
    let vbm_event = index["vbm_exceedance"];
    let [surf_event, broaching_event, capsize_event] =
        ["surf_riding", "broaching", "capsize"].map(|n| index.get(n).copied());
    let mut per_year = vec![0.0; names.len()];
    // Loss-of-control events per hour per (H_s, T_z, speed, heading).
    let mut loss_rates: HashMap<(u64, u64, u64, u64), [f64; 3]> = HashMap::new();
    let total_hours: f64 = legs.iter().map(|l| l.hours_per_year).sum();
    let (mut delay, mut reduced, mut fuel) = (0.0, 0.0, 0.0);
    // (cycles per year, σ) of every condition, for the long-term VBM.
    let mut vbm_terms: Vec<(f64, f64)> = Vec::new();
    // 4-DOF zones per (speed, heading) on the coarse local-wave grid, computed up front.
    let zones: HashMap<(u64, u64), Vec<Zone>> = match (four_dof, vessel) {
        (true, Some(vs)) => four_dof_zones(vs, ship, legs, policy)?,
        _ => HashMap::new(),
    };
    // Unit-H_s moment grids, shared by legs with the same T_z, speeds and headings.
    let mut unit_cache: HashMap<(u64, Vec<u64>, Vec<u64>), UnitGrid> = HashMap::new();
    let mut failed_cells: Vec<FailedCell> = Vec::new();
    let guidance = Guidance::new(ship, policy);
    let mut loss_conditions: Vec<LossCondition> = Vec::new();
    let mut guided_hours = 0.0;
    let mut cancelled = 0.0;
    let mut cancelled_sailings = 0.0;
    for leg in legs {
        let mut headings: Vec<f64> = leg.headings.iter().map(|h| h.0).collect();
        let mut speeds: Vec<f64> = leg
            .speeds
            .iter()
            .flat_map(|(v0, _)| candidates(*v0, policy))
            .collect();
        if let Some(g) = &guidance {
            g.extend_grid(leg, &mut speeds, &mut headings);
        }
        let heading_index = |b: f64| {
            headings
                .iter()
                .position(|h| (*h - b).abs() < 1e-12)
                .unwrap_or(0)
        };
        speeds.sort_by(f64::total_cmp);
        speeds.dedup();
        let speed_index = |v: f64| {
            speeds
                .iter()
                .position(|s| (*s - v).abs() < 1e-9)
                .unwrap_or(0)
        };
        let tzs = leg.scatter.tz_classes();
        let linear = ship.roll.is_linear();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
        let sea_for = |tz: f64, hs: f64| -> Result<SeaState> {
            let sp = Spectrum::jonswap(
                hs,
                Period::Peak(tz / dnv_tz_over_tp(opts.gamma)),
                opts.gamma,
            )?;
            Ok(SeaState::new(sp, opts.spreading))
        };
        let key_of = |tz: f64| (tz.to_bits(), bits(&speeds), bits(&headings));
        // All T_z classes of the leg in one pass of the transfer functions (linear responses).
        let missing: Vec<f64> = tzs
            .iter()
            .copied()
            .filter(|tz| !unit_cache.contains_key(&key_of(*tz)))
            .collect();
        // A T_z class whose sea state cannot be built fails its cells, not the run.
        let mut failed_tz: HashMap<u64, String> = HashMap::new();
        let mut seas: Vec<(f64, SeaState)> = Vec::with_capacity(missing.len());
        for &tz in &missing {
            match sea_for(tz, 1.0) {
                Ok(s) => seas.push((tz, s)),
                Err(e) => {
                    failed_tz.insert(tz.to_bits(), e.to_string());
                }
            }
        }
        let missing: Vec<f64> = seas.iter().map(|(tz, _)| *tz).collect();
        if linear && !missing.is_empty() {
            let st = ShortTerm::new(ship, &seas[0].1, opts.grid.clone(), responses.clone())?;
            let weights: Vec<Vec<f64>> = seas
                .iter()
                .map(|(_, s)| st.spectral_weights(&s.spectrum))
                .collect();
            let refs: Vec<&[f64]> = weights.iter().map(Vec::as_slice).collect();
            let grids = st.moments_grid_multi(&refs, &speeds, &headings, |_, _| {});
            for (tz, g) in missing.iter().zip(grids) {
                unit_cache.insert(key_of(*tz), g);
            }
        }
        for &tz in &tzs {
            let sea_at = |hs: f64| sea_for(tz, hs);
            let key = key_of(tz);
            let unit = if linear { unit_cache.get(&key) } else { None };
            for cell in leg.scatter.iter().filter(|c| c.tz == tz) {
                if opts.max_hs.is_some_and(|m| cell.hs > m) {
                    cancelled += cell.probability * leg.hours_per_year;
                    if let Some(h) = leg.sailing_hours {
                        cancelled_sailings += cell.probability * leg.hours_per_year / h;
                    }
                    continue;
                }
                let mut fail = |error: String| {
                    failed_cells.push(FailedCell {
                        leg: leg.name.clone(),
                        hs: cell.hs,
                        tz: cell.tz,
                        hours_per_year: cell.probability * leg.hours_per_year,
                        error,
                    })
                };
                if let Some(e) = failed_tz.get(&tz.to_bits()) {
                    fail(e.clone());
                    continue;
                }
                // The cell's moments: the unit grid scaled by H_s² where it is used (linear
                // responses), or this sea state's own grid.
                let own_grid = match unit {
                    Some(_) => None,
                    None => {
                        let st = sea_at(cell.hs).and_then(|sea| {
                            ShortTerm::new(ship, &sea, opts.grid.clone(), responses.clone())
                        });
                        match st {
                            Ok(st) => Some(st.moments_grid(&speeds, &headings, |_, _| {})),
                            Err(e) => {
                                fail(e.to_string());
                                continue;
                            }
                        }
                    }
                };
                let hs2 = cell.hs * cell.hs;
                let moments_into = |buf: &mut Vec<Moments>, si: usize, j: usize| {
                    buf.clear();
                    match (unit, &own_grid) {
                        (Some(u), _) => buf.extend(u[si][j].iter().map(|x| x.scaled(hs2))),
                        (None, Some(g)) => buf.extend_from_slice(&g[si][j]),
                        (None, None) => {}
                    }
                };
                let mut m: Vec<Moments> = Vec::with_capacity(responses.len());
                for &(v0, wv) in &leg.speeds {
                    for (j, &(beta, wb)) in leg.headings.iter().enumerate() {
                        let w = cell.probability * wv * wb;
                        if w == 0.0 {
                            continue;
                        }
                        // MSC.1/Circ.1228 first (imo-guidance), then the criteria by speed.
                        let guided = guidance.as_ref().and_then(|g| g.apply(cell.hs, v0, beta));
                        let (v_start, beta_sail, detour) =
                            guided.map_or((v0, beta, 1.0), |g| (g.speed, g.heading, g.detour));
                        if guided.is_some() {
                            guided_hours += w * leg.hours_per_year;
                        }
                        let js = if guided.is_some() {
                            heading_index(beta_sail)
                        } else {
                            j
                        };
                        let cands: Vec<f64> = std::iter::once(v_start)
                            .chain(
                                candidates(v0, policy)
                                    .into_iter()
                                    .filter(|v| *v < v_start - 1e-9),
                            )
                            .collect();
                        let mut chosen = *cands.last().unwrap_or(&v0);
                        let mut checks = Vec::new();
                        for &v in &cands {
                            moments_into(&mut m, speed_index(v), js);
                            let c = plan.evaluate(set, ship, &m[..plan.responses().len()]);
                            let ok = c.iter().all(|x| x.passed());
                            chosen = v;
                            checks = c;
                            if ok {
                                break;
                            }
                        }
                        moments_into(&mut m, speed_index(chosen), js);
                        // The scheduled hours at v₀, and the hours actually spent in this sea:
                        // a slowed or turned ship needs (v₀/v)·detour times as long to cover the
                        // same distance, and meets its events for that long (issue 24).
                        let scheduled = w * leg.hours_per_year;
                        let hours = scheduled * (1.0 + delay_per_hour(chosen, v0)) * detour;
                        for (c, &e) in checks.iter().zip(&check_slots) {
                            if !c.passed() {
                                per_year[e] += hours;
                            }
                        }
                        for ((i, slot), &(slam, green)) in rel.iter().zip(&point_slots) {
                            let p = &ship.points[*i];
                            if let (Some(d), Some(e)) = (p.local_draught, slam) {
                                per_year[e] += hours * slamming(&m[*slot], d, v_cr).count(3600.0);
                            }
                            if let (Some(f), Some(e)) = (p.freeboard, green) {
                                per_year[e] += hours * green_water(&m[*slot], f).count(3600.0);
                            }
                        }
                        let vb = &m[vbm_slot];
                        if let Some(t) = vb.zero_crossing_period() {
                            let cycles = hours * 3600.0 / t;
                            let s2 = 2.0 * vb.m0;
                            per_year[vbm_event] +=
                                cycles * (-(opts.vbm_limit * opts.vbm_limit) / s2).exp();
                            vbm_terms.push((cycles, vb.std()));
                        }
                        // Time and fuel per distance made good: a turned course sails
                        // `detour` times the distance.
                        delay += scheduled * ((1.0 + delay_per_hour(chosen, v0)) * detour - 1.0);
                        fuel += scheduled
                            * ((1.0 + fuel_change_per_distance(chosen, v0)) * detour - 1.0);
                        if chosen < v0 || detour > 1.0 {
                            reduced += scheduled;
                        }
                        let beta = beta_sail;
                        if opts.loss_of_control == LossOfControl::Dsa
                            && beta.abs() < std::f64::consts::FRAC_PI_2 - 1e-9
                        {
                            let c = LossCondition {
                                hs: cell.hs,
                                tz: cell.tz,
                                speed: chosen,
                                heading: beta,
                                hours_per_year: hours,
                            };
                            match loss_conditions.iter_mut().find(|x| x.same(&c)) {
                                Some(x) => x.hours_per_year += hours,
                                None => loss_conditions.push(c),
                            }
                        } else if beta.abs() <= std::f64::consts::FRAC_PI_4 + 1e-9 {
                            if let (Some(w), Some(b)) = (weights, bands) {
                                // The same sea state, speed and heading recur (legs sharing a
                                // climate): each classification once.
                                let key = (
                                    cell.hs.to_bits(),
                                    cell.tz.to_bits(),
                                    chosen.to_bits(),
                                    beta.to_bits(),
                                );
                                let rates = match loss_rates.get(&key) {
                                    Some(r) => *r,
                                    None => {
                                        let z = zones
                                            .get(&(chosen.to_bits(), beta.to_bits()))
                                            .map(Vec::as_slice);
                                        let r = events_per_hour(
                                            ship, w, b, z, cell.hs, cell.tz, chosen, beta,
                                        )?;
                                        loss_rates.insert(key, r);
                                        r
                                    }
                                };
                                for (e, r) in [surf_event, broaching_event, capsize_event]
                                    .into_iter()
                                    .zip(rates)
                                {
                                    if let Some(e) = e {
                                        per_year[e] += hours * r;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    let events = names
        .iter()
        .zip(&per_year)
        .zip(counted_by)
        .map(|(((n, h), y), by)| EventEstimate {
            name: n.clone(),
            hazard: *h,
            per_hour: y / total_hours,
            per_year: *y,
            ci95_per_year: None,
            extrapolated_per_year: None,
            method: None,
            cost_counted_by: by,
        })
        .collect();
    let (vbm_curve, vbm_design, cycles) = vbm_distribution(&vbm_terms);
    Ok(LongTerm {
        events,
        hours_per_year: total_hours,
        delay_hours_per_year: delay,
        reduced_share: reduced / total_hours,
        fuel_change: fuel / total_hours,
        vbm_curve,
        vbm_design,
        vbm_cycles_per_year: cycles,
        guidance_share: guided_hours / total_hours,
        cancelled_hours_per_year: cancelled,
        cancelled_sailings_per_year: cancelled_sailings,
        loss_conditions,
        loss_table_hours: None,
        failed_cells,
    })
}

impl LongTerm {
    /// Adds the loss-of-control events of a direct-simulation table made for this result's
    /// [`LongTerm::loss_conditions`]: `surf_riding`, `broaching`, `stability_failure` and
    /// `capsize` with their yearly frequencies, 95 % intervals, methods and extrapolated estimates
    /// ([`crate::risk::loss_of_control::table`]). Errors: a table for other conditions.
    pub fn add_loss_of_control(&mut self, table: &LossTable) -> Result<()> {
        if !table.covers(&self.loss_conditions) {
            return Err(Error::Inconsistent(
                "the loss-of-control table was made for other conditions than the profile's".into(),
            ));
        }
        let yearly = table.yearly()?;
        self.loss_table_hours = Some(table.entries.iter().map(|e| e.simulated_hours).sum());
        for (name, y) in crate::risk::loss_of_control::table::EVENT_NAMES
            .iter()
            .zip(yearly)
        {
            self.events.push(EventEstimate {
                name: (*name).into(),
                hazard: Hazard::LossOfControl,
                per_hour: y.per_year / self.hours_per_year,
                per_year: y.per_year,
                ci95_per_year: Some(y.ci95_per_year),
                extrapolated_per_year: Some(y.extrapolated_per_year),
                method: Some(y.method),
                cost_counted_by: None,
            });
        }
        Ok(())
    }
}

/// The master's MSC.1/Circ.1228 §4.2.1 guidance (`imo-guidance`, [`Policy::ImoGuidance`]).
#[derive(Debug, Clone, Copy)]
struct Guidance {
    /// 1.8√L kn in m/s.
    limit: f64,
    /// Least H_s [m].
    min_hs: f64,
}

/// The course of a turned ship, |β| = 50°: 5° outside the guidance's 135°–225° encounter angles
/// (docs/decisions.md#d-dsa-7).
const GUIDANCE_HEADING_DEG: f64 = 50.0;

/// What the guidance asks in one condition.
#[derive(Debug, Clone, Copy)]
struct Guided {
    speed: f64,
    heading: f64,
    /// Distance sailed per distance made good.
    detour: f64,
}

impl Guidance {
    fn new(ship: &Ship, policy: &Policy) -> Option<Self> {
        match policy {
            Policy::ImoGuidance { min_hs, .. } => Some(Guidance {
                limit: crate::units::knots_to_ms(1.8 * ship.lpp.sqrt()),
                min_hs: min_hs.unwrap_or(0.04 * ship.lpp),
            }),
            _ => None,
        }
    }

    /// The speed limit 1.8√L/cos β [m/s] at wave heading β (None outside |β| < 45°).
    fn speed_limit(&self, beta: f64) -> Option<f64> {
        (beta.abs() < std::f64::consts::FRAC_PI_4 - 1e-9).then(|| self.limit / beta.cos())
    }

    fn turned(beta: f64) -> f64 {
        let sign = if beta < 0.0 { -1.0 } else { 1.0 };
        sign * GUIDANCE_HEADING_DEG.to_radians()
    }

    /// The speed or course the guidance asks at nominal speed v₀ [m/s] and heading β in a sea
    /// of H_s [m]: None where it does not apply.
    fn apply(&self, hs: f64, v0: f64, beta: f64) -> Option<Guided> {
        let v_lim = self.speed_limit(beta)?;
        if hs < self.min_hs || v0 <= v_lim {
            return None;
        }
        let turned = Self::turned(beta);
        let detour = 1.0 / (turned.abs() - beta.abs()).cos();
        Some(if v0 / v_lim <= detour {
            Guided {
                speed: v_lim,
                heading: beta,
                detour: 1.0,
            }
        } else {
            Guided {
                speed: v0,
                heading: turned,
                detour,
            }
        })
    }

    /// Adds the speeds and headings the guidance may ask to a leg's grid.
    fn extend_grid(&self, leg: &Leg, speeds: &mut Vec<f64>, headings: &mut Vec<f64>) {
        for (beta, _) in &leg.headings {
            if let Some(v) = self.speed_limit(*beta) {
                for (v0, _) in &leg.speeds {
                    if *v0 > v && !speeds.iter().any(|s| (*s - v).abs() < 1e-9) {
                        speeds.push(v);
                    }
                }
                let t = Self::turned(*beta);
                if !headings.iter().any(|h| (*h - t).abs() < 1e-12) {
                    headings.push(t);
                }
            }
        }
    }
}
