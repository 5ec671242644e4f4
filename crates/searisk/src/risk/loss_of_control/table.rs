//! The loss-of-control table of a profile by direct simulation (issue 14; docs/risk.md, "Loss
//! of control by direct simulation"; docs/decisions.md#d-dsa-6): hazardous surf-riding,
//! broaching, stability failure and capsize per condition — sea state (H_s, T_z), speed and heading met in following or
//! quartering seas (|β| < 90°) — from [`crate::broaching::dsa`], and the yearly frequencies
//! with their 95 % intervals that come of them.
//!
//! **Exposure.** A budget B of simulated hours is shared among the N conditions as
//! T_c = max(T_min, α·h_c), h_c the condition's operating hours a year, α such that the T_c add
//! up to B (T_c = T_min for all when N·T_min ≥ B). Each count k_c then stands for h_c/T_c
//! events a year; with T_c ∝ h_c these weights are equal where most of the time is spent, so
//! that the interval of the yearly sum is not set by the calm, common sea states, while every
//! condition, however rare, is simulated for at least T_min.
//!
//! **Second stage: effort where the rate's uncertainty comes from** (issue 24, item 3). With
//! `refine_hours` R > 0, the conditions whose split-time upper ends h_c·λ_c,95 carry at least
//! [`REFINE_SHARE`] of an event's sum (at most [`REFINE_MAX`] of them, by share; events whose
//! summed upper end is below FI 1, [`DECIDED_PER_YEAR`], are decided and left) are simulated
//! again, afresh and with other seeds, for T_c + R·s_c/Σs (s_c the condition's largest share),
//! and their first entries are replaced. The re-run only lowers these conditions' weights
//! h_c/T_c, so the direct counts' intervals are never widened by it; the split-time estimates
//! of the conditions that decide the rate get more upcrossings, a higher level and more
//! continuations. The first stage's hours in those conditions are spent and not counted.
//!
//! **Yearly frequency** F = Σ_c (h_c/T_c) k_c, with the interval of Fay & Feuer (1997) for a
//! weighted sum of Poisson counts ([`crate::statistics::poisson::weighted_sum`]). Stability
//! failure and capsize come from the split-time method ([`crate::broaching::dsa::split_time`]):
//! F = Σ_c h_c λ_c, its interval by the method's bootstrap with every condition drawn
//! independently in each replicate (issue 24). Where a direct count is zero, the condition's
//! extrapolated rate ([`crate::statistics::pot`]) gives a separate, labelled estimate
//! Σ_c h_c r_c.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::broaching::dsa::split_time::interval;
use crate::broaching::dsa::{
    assess, Condition, DsaOptions, SplitTime, DIRECT, EVENTS, N_EVENTS, SPLIT_TIME,
};
use crate::broaching::four_dof::{EffectiveWaveGz, Vessel};
use crate::error::{require_in, Error, Result};
use crate::statistics::poisson::weighted_sum;
use crate::waves::periods::dnv_tz_over_tp;
use crate::waves::Spreading;

pub use crate::risk::profile::TableSettings;

/// One condition the profile meets in following or quartering seas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LossCondition {
    /// H_s [m].
    pub hs: f64,
    /// T_z [s].
    pub tz: f64,
    /// Speed [m/s] (the one the policy chose).
    pub speed: f64,
    /// Wave heading β [rad] (0 following seas).
    pub heading: f64,
    /// Operating hours a year in this condition.
    pub hours_per_year: f64,
}

impl LossCondition {
    /// Whether two conditions are the same sea state, speed and heading.
    pub fn same(&self, o: &LossCondition) -> bool {
        self.hs == o.hs && self.tz == o.tz && self.speed == o.speed && self.heading == o.heading
    }
}

/// One condition's counts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableEntry {
    /// The condition.
    pub condition: LossCondition,
    /// T_p used [s].
    pub tp: f64,
    /// Simulated hours.
    pub simulated_hours: f64,
    /// Counts, in the order of [`EVENTS`].
    pub counts: [u64; N_EVENTS],
    /// Extrapolated rates per hour where a count is zero (None: observed, or too few peaks).
    pub extrapolated_per_hour: [Option<f64>; N_EVENTS],
    /// The split-time estimates (stability failure and capsize; None: direct count).
    pub split_time: [Option<SplitTime>; N_EVENTS],
    /// Largest roll [rad] and heading deviation [rad] seen.
    pub max_roll: f64,
    /// Largest heading deviation [rad].
    pub max_heading_deviation: f64,
}

/// The table of a profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LossTable {
    /// The settings it was made with.
    pub settings: TableSettings,
    /// One entry per condition.
    pub entries: Vec<TableEntry>,
}

/// One event's yearly frequency from a table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct YearlyFrequency {
    /// Point estimate [1/year]: Σ (h_c/T_c) k_c for `direct`, Σ h_c λ_c for `split-time`.
    pub per_year: f64,
    /// 95 % interval [1/year] (Fay & Feuer).
    pub ci95_per_year: [f64; 2],
    /// `direct` or `split-time` (a condition without upcrossings adds its direct count).
    pub method: &'static str,
    /// Σ h_c × (observed rate, or the extrapolated one where nothing was seen) [1/year]: an
    /// estimate, labelled as such in outputs.
    pub extrapolated_per_year: f64,
    /// Events seen in the simulations.
    pub count: u64,
}

/// The simulated hours T_c of each condition (module comment).
pub fn exposures(hours: &[f64], budget: f64, min: f64) -> Result<Vec<f64>> {
    let budget = require_in("dsa budget", budget, 1e-3, 1e6, false, "h (0.001 to 10⁶)")?;
    let min = require_in(
        "dsa least hours",
        min,
        1e-3,
        1e4,
        false,
        "h (0.001 to 10 000)",
    )?;
    if let Some(h) = hours.iter().find(|h| !(h.is_finite() && **h >= 0.0)) {
        return Err(Error::out_of_range("condition hours", *h, "finite, ≥ 0"));
    }
    let total = |a: f64| hours.iter().map(|h| (a * h).max(min)).sum::<f64>();
    if total(0.0) >= budget {
        return Ok(vec![min; hours.len()]);
    }
    let (mut lo, mut hi) = (0.0, 1.0);
    while total(hi) < budget {
        hi *= 2.0;
        if hi > 1e30 {
            break;
        }
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if total(mid) < budget {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hours.iter().map(|h| (lo * h).max(min)).collect())
}

/// The seed of condition i of a table of seed s: SplitMix64 of (s, i), so that the conditions
/// of different table seeds draw different seas (s + i would give condition i at seed s + 1
/// the sea of condition i + 1 at seed s).
fn condition_seed(seed: u64, i: usize) -> u64 {
    let mut z = seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Mixed into the seed of a refined condition, so that its second run draws new seas.
const REFINE_SALT: u64 = 0x5EC0_17D5_7A6E;

/// Least share of an event's summed split-time upper end for a condition to be refined.
pub const REFINE_SHARE: f64 = 0.05;
/// Most conditions refined.
pub const REFINE_MAX: usize = 6;
/// The yearly frequency below which an event's upper end needs no refining: the lower edge of
/// the FSA frequency index 1 (FI = log₁₀ F + 6, docs/risk.md).
pub const DECIDED_PER_YEAR: f64 = 1e-5;

/// The conditions of a first-stage table to refine and their shares s_c (module comment), by
/// share, largest first.
pub fn refine_targets(entries: &[TableEntry]) -> Result<Vec<(usize, f64)>> {
    let mut share = vec![0.0_f64; entries.len()];
    for k in 0..N_EVENTS {
        let mut upper = Vec::with_capacity(entries.len());
        for e in entries {
            upper.push(match &e.split_time[k] {
                Some(st) => e.condition.hours_per_year * st.ci95_per_hour()?[1],
                None => 0.0,
            });
        }
        // An event whose whole upper end lies below FI 1 (10⁻⁵ a year) is decided already.
        let total: f64 = upper.iter().sum();
        if total >= DECIDED_PER_YEAR && total.is_finite() {
            for (s, u) in share.iter_mut().zip(&upper) {
                *s = s.max(u / total);
            }
        }
    }
    let mut chosen: Vec<(usize, f64)> = share
        .into_iter()
        .enumerate()
        .filter(|(_, s)| *s >= REFINE_SHARE)
        .collect();
    chosen.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    chosen.truncate(REFINE_MAX);
    Ok(chosen)
}

/// Builds the table; `progress(done, total)` after each condition (the second stage's
/// conditions are added to the total when it starts).
pub fn build(
    vessel: &Vessel,
    gz: &EffectiveWaveGz,
    conditions: &[LossCondition],
    settings: &TableSettings,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LossTable> {
    let hours: Vec<f64> = conditions.iter().map(|c| c.hours_per_year).collect();
    let t = exposures(&hours, settings.budget_hours, settings.min_hours)?;
    let spreading = settings
        .spreading_n
        .map(|n| Spreading::cos_n(n as i64))
        .transpose()?;
    let ratio = dnv_tz_over_tp(settings.gamma);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let total = std::sync::atomic::AtomicUsize::new(conditions.len());
    let run = |c: &LossCondition, hours: f64, seed: u64| -> Result<TableEntry> {
        let tp = c.tz / ratio;
        let cond = Condition {
            hs: c.hs,
            tp,
            gamma: settings.gamma,
            spreading,
            speed: c.speed,
            heading: c.heading,
        };
        let opts = DsaOptions {
            hours,
            seed,
            components: settings.components,
            ..DsaOptions::default()
        };
        let r = assess(vessel, gz, &cond, &opts, &|_, _| {}).map_err(|e| {
            Error::Numerical(format!(
                "loss of control at H_s {} m, T_z {} s, {:.1} kn, heading {:.0}°: {e}",
                c.hs,
                c.tz,
                crate::units::ms_to_knots(c.speed),
                c.heading.to_degrees()
            ))
        })?;
        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(d, total.load(std::sync::atomic::Ordering::Relaxed));
        let mut counts = [0; N_EVENTS];
        let mut extrapolated = [None; N_EVENTS];
        let mut split: [Option<SplitTime>; N_EVENTS] = Default::default();
        for (k, e) in r.events.iter().enumerate() {
            counts[k] = e.count;
            extrapolated[k] = e.extrapolated.map(|x| x.rate);
            // Where the counts decided (D-DSA-10), the condition enters by its count.
            split[k] = e.split_time.clone().filter(|_| e.method == SPLIT_TIME);
        }
        Ok(TableEntry {
            condition: *c,
            tp,
            simulated_hours: r.simulated_hours,
            counts,
            extrapolated_per_hour: extrapolated,
            split_time: split,
            max_roll: r.max_roll,
            max_heading_deviation: r.max_heading_deviation,
        })
    };
    let mut entries = conditions
        .par_iter()
        .zip(&t)
        .enumerate()
        .map(|(i, (c, &hours))| run(c, hours, condition_seed(settings.seed, i)))
        .collect::<Result<Vec<_>>>()?;
    if settings.refine_hours > 0.0 {
        let targets = refine_targets(&entries)?;
        let sum: f64 = targets.iter().map(|(_, s)| s).sum();
        total.fetch_add(targets.len(), std::sync::atomic::Ordering::Relaxed);
        // Each target's realisations run in parallel inside `assess`; the targets one by one.
        for (i, share) in targets {
            let hours = t[i] + settings.refine_hours * share / sum;
            entries[i] = run(
                &conditions[i],
                hours,
                condition_seed(settings.seed ^ REFINE_SALT, i),
            )?;
        }
    }
    Ok(LossTable {
        settings: *settings,
        entries,
    })
}

impl LossTable {
    /// Whether the table holds exactly these conditions (the cache check).
    pub fn covers(&self, conditions: &[LossCondition]) -> bool {
        self.entries.len() == conditions.len()
            && self
                .entries
                .iter()
                .zip(conditions)
                .all(|(e, c)| e.condition == *c)
    }

    /// The yearly frequencies of the events, in the order of [`EVENTS`] (module comment).
    pub fn yearly(&self) -> Result<[YearlyFrequency; N_EVENTS]> {
        let mut out = [YearlyFrequency {
            per_year: 0.0,
            ci95_per_year: [0.0, 0.0],
            method: DIRECT,
            extrapolated_per_year: 0.0,
            count: 0,
        }; N_EVENTS];
        let live = || self.entries.iter().filter(|e| e.simulated_hours > 0.0);
        for (k, o) in out.iter_mut().enumerate() {
            let mut split = Vec::new();
            let mut direct = Vec::new();
            for e in live() {
                let h = e.condition.hours_per_year;
                match &e.split_time[k] {
                    Some(st) => split.push((h, st)),
                    None => direct.push((h / e.simulated_hours, e.counts[k])),
                }
            }
            if split.is_empty() {
                o.method = DIRECT;
                o.per_year = direct.iter().map(|(w, n)| w * *n as f64).sum();
                o.ci95_per_year = weighted_sum(&direct)?;
            } else {
                o.method = SPLIT_TIME;
                o.per_year = split
                    .iter()
                    .map(|(h, st)| h * st.rate_per_hour())
                    .sum::<f64>()
                    + direct.iter().map(|(w, n)| w * *n as f64).sum::<f64>();
                o.ci95_per_year = interval(&split, &direct, self.settings.seed ^ k as u64)?;
            }
            o.count = self.entries.iter().map(|e| e.counts[k]).sum();
            o.extrapolated_per_year = live()
                .map(|e| {
                    let observed = e.counts[k] as f64 / e.simulated_hours;
                    let rate = match (&e.split_time[k], e.counts[k]) {
                        (Some(st), _) => st.rate_per_hour(),
                        (None, 0) => e.extrapolated_per_hour[k].unwrap_or(0.0),
                        (None, _) => observed,
                    };
                    e.condition.hours_per_year * rate
                })
                .sum();
        }
        Ok(out)
    }

    /// Refuses a table that cannot have come from [`build`] (issue 25, D14: the cache is input
    /// too): non-finite or non-positive simulated hours, negative or non-finite hours a year or
    /// extrapolated rates, split-time moments that are not finite and non-negative.
    pub fn validate(&self) -> Result<()> {
        for (i, e) in self.entries.iter().enumerate() {
            let bad = |what: &str, v: f64| {
                Err(Error::Inconsistent(format!(
                    "loss-of-control table entry {i}: {what} = {v} (allowed: finite, > 0)"
                )))
            };
            if !(e.simulated_hours.is_finite() && e.simulated_hours > 0.0) {
                return bad("simulated_hours", e.simulated_hours);
            }
            let h = e.condition.hours_per_year;
            if !(h.is_finite() && h >= 0.0) {
                return bad("hours_per_year", h);
            }
            for r in e.extrapolated_per_hour.iter().flatten() {
                if !(r.is_finite() && *r >= 0.0) {
                    return bad("extrapolated_per_hour", *r);
                }
            }
            for st in e.split_time.iter().flatten() {
                for (what, v) in [
                    ("split-time hours", st.hours),
                    ("split-time roll-rate sigma", st.sigma),
                    ("split-time degrees of freedom", st.sigma_dof - 1.0),
                ] {
                    if !(v.is_finite() && v > 0.0) {
                        return bad(what, v);
                    }
                }
                let values = st.weights.iter().chain(&st.critical);
                if st.weights.len() != st.critical.len()
                    || st.weights.is_empty()
                    || values.clone().any(|v| !(v.is_finite() && *v >= 0.0))
                {
                    return Err(Error::Inconsistent(format!(
                        "loss-of-control table entry {i}: split-time upcrossings not finite and non-negative, or of unequal lengths"
                    )));
                }
            }
        }
        Ok(())
    }
}

/// The event names of the table, in its order.
pub const EVENT_NAMES: [&str; N_EVENTS] = EVENTS;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exposures_share_the_budget_in_proportion_with_a_floor() {
        let h = [100.0, 10.0, 1.0, 0.0];
        let t = exposures(&h, 60.0, 1.0).unwrap();
        let sum: f64 = t.iter().sum();
        assert!((sum - 60.0).abs() < 1e-6, "{sum}");
        assert!(t[2] == 1.0 && t[3] == 1.0);
        assert!((t[0] / t[1] - 10.0).abs() < 1e-6, "{t:?}");
        // A budget below the floors: every condition gets the floor.
        assert_eq!(exposures(&h, 2.0, 1.0).unwrap(), vec![1.0; 4]);
        assert!(exposures(&[f64::NAN], 10.0, 1.0).is_err());
        assert!(exposures(&h, 0.0, 1.0).is_err());
    }

    #[test]
    fn yearly_frequencies_weight_counts_by_hours_over_simulated_hours() {
        let entry = |hours: f64, sim: f64, counts: [u64; 3], ex: [Option<f64>; 3]| TableEntry {
            counts: [counts[0], counts[1], 0, counts[2]],
            extrapolated_per_hour: [ex[0], ex[1], None, ex[2]],
            split_time: Default::default(),
            condition: LossCondition {
                hs: 3.0,
                tz: 7.0,
                speed: 10.0,
                heading: 0.0,
                hours_per_year: hours,
            },
            tp: 9.0,
            simulated_hours: sim,
            max_roll: 0.1,
            max_heading_deviation: 0.1,
        };
        let t = LossTable {
            settings: TableSettings::default(),
            entries: vec![
                entry(100.0, 2.0, [3, 0, 0], [None, Some(0.01), Some(1e-6)]),
                entry(10.0, 1.0, [1, 1, 0], [None, None, Some(1e-5)]),
            ],
        };
        let y = t.yearly().unwrap();
        // Surf-riding: 50·3 + 10·1 = 160 a year.
        assert!((y[0].per_year - 160.0).abs() < 1e-9);
        assert_eq!(y[0].count, 4);
        assert!(y[0].ci95_per_year[0] < 160.0 && y[0].ci95_per_year[1] > 160.0);
        // Broaching: only the second condition saw one (10 a year); the first extrapolates
        // 100 h × 0.01/h = 1 a year.
        assert!((y[1].per_year - 10.0).abs() < 1e-9);
        assert!((y[1].extrapolated_per_year - 11.0).abs() < 1e-9);
        // Capsize: none seen; the upper end is the largest weight's zero-count bound.
        assert_eq!(y[3].per_year, 0.0);
        assert_eq!(y[3].method, DIRECT);
        assert!((y[3].ci95_per_year[1] - 50.0 * 3.688879).abs() < 1e-3);
        assert!((y[3].extrapolated_per_year - (100.0 * 1e-6 + 10.0 * 1e-5)).abs() < 1e-12);
        t.validate().unwrap();
        let mut poisoned = t.clone();
        poisoned.entries[0].simulated_hours = 0.0;
        assert!(poisoned.validate().is_err());
    }

    /// A split-time estimate of `crossings` upcrossings in `hours`, every continued one with
    /// critical rate `p` σ (σ 0.01 rad/s, 100 of them).
    fn split(crossings: u64, hours: f64, p: f64) -> SplitTime {
        let sigma = 0.01;
        serde_json::from_value(serde_json::json!({
            "excursion": "Roll",
            "level": 0.1,
            "crossings": crossings,
            "hours": hours,
            "sigma": sigma,
            "sigma_dof": 2.0 * crossings as f64,
            "record_sigma": [sigma, 2.0 * crossings as f64],
            "weights": vec![1.0; 100],
            "critical": vec![p * sigma; 100],
            "failing": 100
        }))
        .unwrap()
    }

    /// The second stage refines the conditions that carry an event's upper end, by share, at
    /// most REFINE_MAX of them, and leaves an event decided below FI 1.
    #[test]
    fn refinement_targets_the_upper_ends_of_undecided_events() {
        let entry = |hours: f64, st: Option<SplitTime>, k: usize| {
            let mut split: [Option<SplitTime>; N_EVENTS] = Default::default();
            split[k] = st;
            TableEntry {
                counts: [0; N_EVENTS],
                extrapolated_per_hour: [None; N_EVENTS],
                split_time: split,
                condition: LossCondition {
                    hs: 3.0,
                    tz: 7.0,
                    speed: 10.0,
                    heading: 0.0,
                    hours_per_year: hours,
                },
                tp: 9.0,
                simulated_hours: 1.0,
                max_roll: 0.1,
                max_heading_deviation: 0.1,
            }
        };
        // Broaching (slot 1): P = e^{-2} per upcrossing, 50 an hour: 6.8 an hour. Condition 0
        // meets it 100 h a year, condition 1 10 h, condition 2 0.01 h (below 5 % of the sum).
        let b = || Some(split(50, 1.0, 2.0));
        let mut entries = vec![
            entry(100.0, b(), 1),
            entry(10.0, b(), 1),
            entry(0.01, b(), 1),
        ];
        // Capsize (slot 3): P = e^{-200}: decided, whatever its share.
        entries.push(entry(100.0, Some(split(50, 1.0, 20.0)), 3));
        let t = refine_targets(&entries).unwrap();
        let picked: Vec<usize> = t.iter().map(|(i, _)| *i).collect();
        assert_eq!(picked, vec![0, 1], "{t:?}");
        assert!((t[0].1 / t[1].1 - 10.0).abs() < 1e-9, "{t:?}");
        // At most REFINE_MAX, the largest shares first.
        let many: Vec<TableEntry> = (0..10).map(|i| entry(10.0 + i as f64, b(), 1)).collect();
        let t = refine_targets(&many).unwrap();
        assert_eq!(t.len(), REFINE_MAX);
        assert_eq!(t[0].0, 9);
        assert!(t.windows(2).all(|w| w[0].1 >= w[1].1));
    }
}
