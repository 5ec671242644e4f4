//! Direct stability assessment of loss of control in irregular seas: rates of hazardous
//! surf-riding, broaching, stability failure and capsize per hour from many simulated
//! realisations of one sea state, with 95 % intervals: exact Poisson intervals of the direct
//! counts, and for stability failure and capsize the split-time method ([`split_time`]), whose
//! intervals stay narrow where nothing is seen; a labelled extrapolation remains for surf-riding
//! and broaching where an event is not observed
//! (McTaggart & de Kat 2000, "Capsize risk of intact frigates in irregular seas", SNAME Trans.
//! 108; the direct stability assessment of MSC.1/Circ.1627; docs/dynamic-stability.md,
//! "Irregular seas"; docs/decisions.md#d-dsa-1 … #d-dsa-5).
//!
//! The exposure is split into realisations of at most [`DsaOptions::realisation_s`] (each its
//! own random sea from the seed's stream of that index, [`SeaRealisation`]), each preceded by a
//! wave ramp that is not counted. The events are those of the regular-wave runs and maps
//! ([`super::events`]), counted as onsets:
//!
//! - **capsize:** |φ| reaches the capsize angle; the realisation ends there (its exposure is
//!   the time up to the capsize).
//! - **broaching:** the heading deviates from the commanded one by more than the threshold with
//!   the steering saturated against it; counted again only after the deviation has fallen below
//!   half the threshold.
//! - **stability failure:** |φ| beyond the least of 40°, the downflooding angle and the angle of
//!   vanishing stability, or a lateral specific force above 9.81 m/s² at the highest location
//!   where people may be ([`hazard`]); counted again after both fall below half their limits.
//! - **hazardous surf-riding:** the ship is held on one face of a wave that can hold it, at the
//!   wave's celerity ([`hazard`]: one sign of the surge force for
//!   [`DsaOptions::surf_window_periods`] peak periods, its envelope above the critical force of
//!   the local wave length, the speed within the capture band of the local celerity). A ship
//!   that overtakes the waves above their wave-blocking threshold, or is overtaken below the
//!   surf-riding threshold, meets a crest or a trough every half encounter period and is not
//!   counted; nor is a ship that merely sails at the celerity of a long, low swell
//!   (docs/decisions.md#d-dsa-3, #d-dsa-9).

pub mod encounters;
mod hazard;
pub mod split_time;

pub use hazard::{lateral_specific_force, CaptureFloor, Hazards};
pub use split_time::SplitTime;

use rayon::prelude::*;

use hazard::{CaptureDetector, CaptureSample, Onsets};
use split_time::{choose_level, continued, critical_rate, CrossingLog, Excursion};

use super::events::{is_broaching, Thresholds};
use super::four_dof::{EffectiveWaveGz, IrregularCase, IrregularEquations, Vessel};
use super::integrate::{integrate, Dynamics, Settings};
use crate::error::{require_in, require_positive, Result};
use crate::statistics::poisson::garwood;
use crate::statistics::pot::{exceedance_rate, excursion_peaks, TailEstimate};
use crate::waves::realisation::SeaRealisation;
use crate::waves::spectrum::Period;
use crate::waves::{Spectrum, Spreading};

/// One operating condition in one sea state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Condition {
    /// Significant wave height H_s [m].
    pub hs: f64,
    /// Peak period T_p [s].
    pub tp: f64,
    /// JONSWAP γ.
    pub gamma: f64,
    /// cosⁿ spreading (None: long-crested).
    #[serde(skip)]
    pub spreading: Option<Spreading>,
    /// Nominal calm-water speed U [m/s].
    pub speed: f64,
    /// Commanded heading from the mean wave direction [rad] (0: waves from dead astern).
    pub heading: f64,
}

/// Options of an assessment.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DsaOptions {
    /// Simulated exposure [h] (counted time, ramps excluded).
    pub hours: f64,
    /// Longest realisation [s].
    pub realisation_s: f64,
    /// Wave ramp before each realisation [s] (not counted).
    pub ramp_s: f64,
    /// Wave components per realisation.
    pub components: usize,
    /// Seed of the generator.
    pub seed: u64,
    /// Event thresholds (the regular runs' defaults).
    pub thresholds: Thresholds,
    /// Surf-riding window in peak periods.
    pub surf_window_periods: f64,
    /// Output interval of the trajectory the events are found on [s].
    pub output_step: f64,
    /// The hazard definitions (surf-riding capture band, stability failure).
    pub hazards: Hazards,
    /// Whether stability failure and capsize are estimated by the split-time method (else by
    /// their direct counts only).
    pub split_time: bool,
}

impl Default for DsaOptions {
    /// One hour in realisations of 30 minutes after 60 s ramps, 200 components, seed 1, the
    /// surf-riding window 5 T_p, events sampled every 0.25 s, the default hazards and the
    /// split-time method.
    fn default() -> Self {
        DsaOptions {
            hours: 1.0,
            realisation_s: 1800.0,
            ramp_s: 60.0,
            components: 200,
            seed: 1,
            thresholds: Thresholds::default(),
            surf_window_periods: 5.0,
            output_step: 0.25,
            hazards: Hazards::default(),
            split_time: true,
        }
    }
}

/// The revision of the simulation and its event definitions: part of the cache key of
/// loss-of-control tables, raised whenever a change alters their numbers.
pub const REVISION: u32 = 6;

/// The number of events.
pub const N_EVENTS: usize = 4;

/// The event names, in output order.
pub const EVENTS: [&str; N_EVENTS] = ["surf_riding", "broaching", "stability_failure", "capsize"];

/// The method of a rate counted in the simulation.
pub const DIRECT: &str = "direct";

/// Direct counts from which the count itself gives the rate of a split-time event.
pub const DIRECT_ENOUGH: u64 = 10;

/// The method of a rate from the split-time method ([`split_time`]).
pub const SPLIT_TIME: &str = "split-time";

/// What one realisation found.
#[derive(Debug, Clone, Default)]
pub struct Realisation {
    /// Counted time [s].
    pub exposure: f64,
    /// Events, in the order of [`EVENTS`].
    pub counts: [u64; N_EVENTS],
    /// Declustered peaks: heading deviation [rad], roll [rad], durations of one sign of the
    /// wave surge force [s].
    heading_peaks: Vec<f64>,
    roll_peaks: Vec<f64>,
    stall_peaks: Vec<f64>,
    /// Largest |φ| [rad].
    pub max_roll: f64,
    /// Largest heading deviation [rad].
    pub max_heading_deviation: f64,
    /// Largest lateral specific force at the highest location where people may be [m/s²].
    pub max_lateral_acceleration: f64,
    /// Upcrossings of the split-time ladders, [roll, heading deviation] (empty: the method is
    /// off).
    crossings: Vec<CrossingLog>,
    /// The rates of the same excursions over the counted samples.
    rates: Vec<RateStats>,
}

/// The rate of an excursion over a realisation's counted samples.
#[derive(Debug, Clone, Default)]
struct RateStats {
    /// Σ rate² [rad²/s²] and the number of samples.
    sum_sq: f64,
    n: usize,
    /// Σ x_t x_{t+k} for lags k = 0 … [`ACF_LAGS`] − 1 (roll only) and the products of each.
    acov: Vec<f64>,
    acov_n: Vec<usize>,
    /// Zero upcrossings of the excursion.
    zero_upcrossings: usize,
}

/// Most realisations whose prepared seas are kept for the split-time continuations.
const KEEP_CASES: usize = 8;

/// Lags of the roll rate's autocorrelation, for the degrees of freedom of its variance
/// (60 s at the default 0.25 s output step).
const ACF_LAGS: usize = 240;

/// One event's rate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EventRate {
    /// `surf_riding`, `broaching`, `stability_failure` or `capsize`.
    pub name: &'static str,
    /// Events observed.
    pub count: u64,
    /// The rate [1/h] by `method`: count / simulated hours for `direct`, the split-time
    /// estimate for `split-time`.
    pub rate_per_hour: f64,
    /// Its 95 % interval [1/h]: exact (Garwood) for `direct`, Fay & Feuer over the
    /// upcrossings' terms for `split-time`.
    pub ci95_per_hour: [f64; 2],
    /// [`DIRECT`] or [`SPLIT_TIME`].
    pub method: &'static str,
    /// The direct count's rate [1/h] and exact interval, whatever the method.
    pub direct_per_hour: [f64; 3],
    /// The split-time estimate, where it was made.
    pub split_time: Option<SplitTime>,
    /// Where no event was observed and the method is direct: the rate extrapolated from the
    /// tail of the peaks of the event's variable (heading deviation, time on one wave) to its
    /// threshold.
    pub extrapolated: Option<TailEstimate>,
    /// The variable the extrapolation used.
    pub extrapolated_from: &'static str,
}

/// The result of an assessment.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DsaResult {
    /// The condition.
    pub condition: Condition,
    /// Per event.
    pub events: Vec<EventRate>,
    /// Counted hours.
    pub simulated_hours: f64,
    /// Realisations run.
    pub realisations: usize,
    /// The seed.
    pub seed: u64,
    /// Components per realisation.
    pub components: usize,
    /// Largest |φ| seen [rad].
    pub max_roll: f64,
    /// Largest heading deviation seen [rad].
    pub max_heading_deviation: f64,
    /// The capsize angle used [rad].
    pub capsize_angle: f64,
    /// The stability-failure roll angle used [rad].
    pub failure_angle: f64,
    /// Largest lateral specific force at the highest location where people may be [m/s²].
    pub max_lateral_acceleration: f64,
}

/// Hazardous captures met an hour in the condition by the encounter integral ([`encounters`]):
/// local waves whose surge force reaches the capture floor, from the Longuet-Higgins density of
/// the condition's JONSWAP sea, without sampling error (issue 24, item 2a). Reported beside the
/// simulated count; not part of [`assess`], whose tables do not use it (D-DSA-11).
pub fn captures_per_hour(vessel: &Vessel, cond: &Condition, opts: &DsaOptions) -> Result<f64> {
    encounters::captures_per_hour(
        vessel,
        &capture_floor(vessel, cond, opts)?,
        cond.hs,
        cond.tp * crate::waves::periods::dnv_tz_over_tp(cond.gamma),
        crate::broaching::sgisc::WaveShape::jonswap(cond.gamma)?,
        cond.speed,
        cond.heading,
    )
}

/// Whether a split-time interval `split` [1/h] is used in place of the direct count `k` with its
/// exact interval `direct` (D-DSA-10): fewer than [`DIRECT_ENOUGH`] events, the two intervals
/// overlap, and the split-time interval is the narrower (hi/lo; an interval from 0 is
/// unbounded in that ratio).
pub fn split_time_decides(k: u64, direct: [f64; 2], split: [f64; 2]) -> bool {
    let span = |c: [f64; 2]| {
        if c[0] > 0.0 {
            c[1] / c[0]
        } else {
            f64::INFINITY
        }
    };
    k < DIRECT_ENOUGH
        && split[1] >= direct[0]
        && split[0] <= direct[1]
        && !(k > 0 && span(direct) < span(split))
}

/// The event definitions, with their numbers, for outputs.
pub fn definitions(vessel: &Vessel, opts: &DsaOptions) -> [String; N_EVENTS] {
    let th = &opts.thresholds;
    let h = &opts.hazards;
    let capsize = capsize_angle(vessel, th);
    let failure = h.failure_angle(vessel);
    let flooding = vessel
        .downflooding_angle
        .map_or("none given".to_string(), |a| {
            format!("{:.1} deg", a.to_degrees())
        });
    [
        format!(
            "surf_riding (hazardous): the wave surge force keeps one sign for {} peak periods, its envelope reaches the critical force of the local wave length (the least force whose Melnikov band Fn_cr < Fn cos(heading) < Fn_wb holds the ship, per local wave length 0.5-5 L), and the speed stays within {:.0} % of the local celerity for {:.0} % of the time",
            opts.surf_window_periods,
            100.0 * h.capture_band,
            100.0 * h.capture_share
        ),
        format!(
            "broaching: heading deviation above {:.1} deg with the steering at {:.0} % of its limit against it; counted again after the deviation falls below half that",
            th.broaching_heading.to_degrees(),
            100.0 * th.saturation
        ),
        format!(
            "stability_failure: |roll| reaches {:.1} deg (the least of {:.0} deg, the downflooding angle ({flooding}) and the angle of vanishing stability {:.1} deg), or the lateral specific force reaches {:.2} m/s2 at {:.1} m above the waterline (the highest point where people may be); MSC.1/Circ.1627 ch. 3",
            failure.to_degrees(),
            h.failure_roll.to_degrees(),
            vessel.vanishing_angle.to_degrees(),
            h.lateral_acceleration,
            vessel.crew_height
        ),
        format!("capsize: |roll| reaches {:.1} deg", capsize.to_degrees()),
    ]
}

/// The method, for outputs.
pub const METHOD: &str = "direct simulation of the surge-sway-roll-yaw model in a random sea (Froude-Krylov and wave surge force summed over the components at the hull stations, GZ in Grim's effective wave); surf-riding and broaching: events / simulated hours, exact Poisson (Garwood) 95 % intervals; stability failure and capsize: split-time method (Belenky, Weems & Lin 2016), upcrossings of an intermediate roll level counted, the probability of failure from each by perturbed runs (critical roll rate, Rayleigh roll rate at upcrossings), Fay & Feuer 95 % intervals";

/// Runs the assessment; `progress(done, total)` after each realisation (from worker threads).
pub fn assess(
    vessel: &Vessel,
    gz: &EffectiveWaveGz,
    cond: &Condition,
    opts: &DsaOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<DsaResult> {
    let hours = require_in(
        "hours",
        opts.hours,
        1e-3,
        1e5,
        false,
        "h (0.001 to 100 000)",
    )?;
    require_in(
        "realisation length",
        opts.realisation_s,
        60.0,
        86_400.0,
        false,
        "s (60 to 86 400)",
    )?;
    require_in("ramp", opts.ramp_s, 0.0, 3600.0, false, "s (0 to 3600)")?;
    require_in("speed", cond.speed, 0.0, 60.0, false, "m/s (0 to 60)")?;
    require_positive("output step", opts.output_step, "s")?;
    check_hazards(&opts.hazards)?;
    let spectrum = Spectrum::jonswap(cond.hs, Period::Peak(cond.tp), cond.gamma)?;
    let total = hours * 3600.0;
    let count = (total / opts.realisation_s).ceil().max(1.0) as usize;
    let length = total / count as f64;
    let capsize = capsize_angle(vessel, &opts.thresholds);
    let failure = failure_angle(vessel, opts);
    let floor = capture_floor(vessel, cond, opts)?;
    let sea = |r: usize| {
        SeaRealisation::new(
            &spectrum,
            cond.spreading,
            opts.components,
            vessel.gravity(),
            opts.seed,
            r as u64,
        )
    };
    let done = std::sync::atomic::AtomicUsize::new(0);
    // The prepared seas are kept for the split-time continuations where there are few of them
    // (about 5 MB each); more are rebuilt from their index.
    let keep = opts.split_time && count <= KEEP_CASES;
    let (runs, cases): (Vec<Realisation>, Vec<Option<IrregularCase<'_>>>) = (0..count)
        .into_par_iter()
        .map(|r| {
            let sea = sea(r)?;
            let case = vessel.prepare_irregular(&sea, cond.heading, gz)?;
            let out = run_logged(vessel, &case, cond, opts, length, &floor, Some(r))?;
            let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(d, count);
            Ok((out, keep.then_some(case)))
        })
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .unzip();
    let exposure_h: f64 = runs.iter().map(|r| r.exposure).sum::<f64>() / 3600.0;
    let gather = |f: fn(&Realisation) -> &Vec<f64>| -> Vec<f64> {
        runs.iter().flat_map(|r| f(r).iter().copied()).collect()
    };
    let window = opts.surf_window_periods * cond.tp;
    let tails = [
        (
            "time on one face of a wave [s]",
            gather(|r| &r.stall_peaks),
            window,
        ),
        (
            "heading deviation [rad]",
            gather(|r| &r.heading_peaks),
            opts.thresholds.broaching_heading,
        ),
        ("roll angle [rad]", gather(|r| &r.roll_peaks), failure),
        ("roll angle [rad]", gather(|r| &r.roll_peaks), capsize),
    ];
    // Split-time estimates by event: broaching from the heading deviation, stability failure
    // and capsize from the roll.
    let mut split: Vec<Option<SplitTime>> = vec![None; N_EVENTS];
    if opts.split_time && exposure_h > 0.0 {
        let [roll, heading] =
            split_time_rates(vessel, gz, cond, opts, &runs, &cases, exposure_h, &sea)?;
        for (slot, st) in [(2, roll.first()), (3, roll.get(1)), (1, heading.first())] {
            split[slot] = st.cloned().flatten();
        }
    }
    let mut events = Vec::with_capacity(N_EVENTS);
    for (i, name) in EVENTS.iter().enumerate() {
        let k: u64 = runs.iter().map(|r| r.counts[i]).sum();
        let (from, peaks, level) = &tails[i];
        let direct_rate = if exposure_h > 0.0 {
            k as f64 / exposure_h
        } else {
            0.0
        };
        let direct_ci = garwood(k, exposure_h.max(1e-12))?;
        let st = split[i].clone();
        // The split-time estimate unless the counts decide better or contradict it (D-DSA-10):
        // with DIRECT_ENOUGH events the exact interval spans at most a factor 3.4; an estimate
        // whose interval misses the count's is refused by the simulation itself; and of two
        // consistent estimates the one with the narrower interval (the smaller hi/lo) is used.
        let ci_st = st.as_ref().map(|s| s.ci95_per_hour()).transpose()?;
        let usable = ci_st.filter(|c| split_time_decides(k, direct_ci, *c));
        let (method, rate, ci, extrapolated) = match (&st, usable) {
            (Some(st), Some(c)) => (SPLIT_TIME, st.rate_per_hour(), c, None),
            _ => {
                let extrapolated = if k == 0 && exposure_h > 0.0 {
                    exceedance_rate(peaks, exposure_h, *level)?
                } else {
                    None
                };
                (DIRECT, direct_rate, direct_ci, extrapolated)
            }
        };
        events.push(EventRate {
            name,
            count: k,
            rate_per_hour: rate,
            ci95_per_hour: ci,
            method,
            direct_per_hour: [direct_rate, direct_ci[0], direct_ci[1]],
            split_time: st,
            extrapolated,
            extrapolated_from: from,
        });
    }
    let fold = |f: fn(&Realisation) -> f64| runs.iter().map(f).fold(0.0, f64::max);
    Ok(DsaResult {
        condition: *cond,
        events,
        simulated_hours: exposure_h,
        realisations: count,
        seed: opts.seed,
        components: opts.components,
        max_roll: fold(|r| r.max_roll),
        max_heading_deviation: fold(|r| r.max_heading_deviation),
        capsize_angle: capsize,
        failure_angle: failure,
        max_lateral_acceleration: fold(|r| r.max_lateral_acceleration),
    })
}

/// Refuses hazard settings outside their ranges.
fn check_hazards(h: &Hazards) -> Result<()> {
    require_in("capture band", h.capture_band, 0.0, 1.0, true, "(0, 1]")?;
    require_in("capture share", h.capture_share, 0.0, 1.0, true, "(0, 1]")?;
    require_in(
        "stability-failure roll",
        h.failure_roll,
        0.0,
        std::f64::consts::FRAC_PI_2,
        true,
        "rad (0 to 90°)",
    )?;
    require_positive("lateral acceleration limit", h.lateral_acceleration, "m/s²")?;
    require_in(
        "least hazardous steepness",
        h.min_steepness,
        0.0,
        0.142,
        false,
        "(0 to 1/7)",
    )?;
    Ok(())
}

/// The capture floor of a condition ([`CaptureFloor`]): none (every wave infinite) where the
/// ship does not sail with the waves.
pub fn capture_floor(vessel: &Vessel, cond: &Condition, opts: &DsaOptions) -> Result<CaptureFloor> {
    let along = cond.speed * cond.heading.cos();
    let froude = along / (vessel.gravity() * vessel.length).sqrt();
    if froude > 0.0 {
        CaptureFloor::new(vessel, froude, opts.hazards.min_steepness)
    } else {
        Ok(CaptureFloor::none(vessel.length))
    }
}

/// A failure a continued run is tested for.
#[derive(Debug, Clone, Copy)]
enum Failure {
    /// |φ| reaches the angle [rad], or (with it) the lateral specific force [m/s²] at the crew
    /// height.
    Roll { angle: f64, lateral: Option<f64> },
    /// Broaching: the heading deviation beyond the threshold with the steering saturated
    /// against it ([`is_broaching`]).
    Broach,
}

/// What one excursion's split-time estimate needs (module comment of [`split_time`]): its
/// failures, the level chosen, the upcrossings to continue, the fitted σ.
struct ExcursionPlan {
    excursion: Excursion,
    failures: Vec<Failure>,
    level: f64,
    crossings: u64,
    chosen: Vec<(split_time::Crossing, f64)>,
    sigma: f64,
    dof: f64,
    record: (f64, f64),
    duration: f64,
    top: f64,
}

/// The plan of log `which` of the realisations (roll: [stability failure, capsize]; heading:
/// [broaching]); None where it has no upcrossing or no rate.
fn excursion_plan(
    vessel: &Vessel,
    opts: &DsaOptions,
    runs: &[Realisation],
    which: usize,
    hours: f64,
) -> Option<ExcursionPlan> {
    let logs: Vec<&CrossingLog> = runs.iter().filter_map(|r| r.crossings.get(which)).collect();
    let capsize = capsize_angle(vessel, &opts.thresholds);
    let failure = failure_angle(vessel, opts);
    let excursion = logs.first()?.excursion();
    let failures = match excursion {
        Excursion::Roll => vec![
            Failure::Roll {
                angle: failure,
                lateral: Some(opts.hazards.lateral_acceleration),
            },
            Failure::Roll {
                angle: capsize,
                lateral: None,
            },
        ],
        Excursion::Heading { .. } => vec![Failure::Broach],
    };
    let k = choose_level(&logs)?;
    let level = logs[0].levels()[k];
    let crossings: u64 = logs.iter().map(|l| l.per_level[k].0).sum();
    let chosen = continued(&logs, k, opts.seed, split_time::continued_count(hours));
    // The record's rate: variance (and for roll, from its autocorrelation, the equivalent
    // degrees of freedom), for the search range and the outputs.
    let stats: Vec<&RateStats> = runs.iter().filter_map(|r| r.rates.get(which)).collect();
    let samples: usize = stats.iter().map(|s| s.n).sum();
    let var = stats.iter().map(|s| s.sum_sq).sum::<f64>() / samples.max(1) as f64;
    if var.is_nan() || var <= 0.0 || chosen.is_empty() {
        return None;
    }
    let lags = stats.iter().map(|s| s.acov.len()).max().unwrap_or(0);
    let rho: Vec<f64> = (0..lags)
        .map(|j| {
            let a: f64 = stats.iter().filter_map(|s| s.acov.get(j)).sum();
            let n: usize = stats.iter().filter_map(|s| s.acov_n.get(j)).sum();
            a / n.max(1) as f64 / var
        })
        .collect();
    let record = (var.sqrt(), split_time::variance_dof(samples, &rho));
    // The Rayleigh σ of the outward rates at the level's upcrossings (every kept one, weighted
    // by what it stands for): 2nσ̂²/σ² is χ²_2n. The rates at the upcrossings of the high
    // levels are wider than Rice's Gaussian value of the record when they come with broaching
    // (11 % at 12° of roll in 8 m seas on the SuperSeaCat 3).
    let kept: Vec<(f64, f64)> = logs
        .iter()
        .flat_map(|l| {
            let (n, kept) = &l.per_level[k];
            let w = *n as f64 / kept.len().max(1) as f64;
            kept.iter().map(move |c| (w, c.outward_rate().max(0.0)))
        })
        .collect();
    let wsum: f64 = kept.iter().map(|(w, _)| w).sum();
    let sigma_up = (kept.iter().map(|(w, p)| w * p * p).sum::<f64>() / (2.0 * wsum)).sqrt();
    let (sigma, dof) = (sigma_up.max(1e-9), 2.0 * kept.len() as f64);
    // Two periods of the excursion (its mean zero-upcrossing period), 8–60 s; the run of an
    // upcrossing ends earlier where the excursion returns through zero.
    let ups: usize = stats.iter().map(|s| s.zero_upcrossings).sum();
    let duration = (2.0 * hours * 3600.0 / ups.max(1) as f64).clamp(8.0, 60.0);
    Some(ExcursionPlan {
        excursion,
        failures,
        level,
        crossings,
        chosen,
        sigma,
        dof,
        record,
        duration,
        top: split_time::RATE_RANGE * record.0.max(sigma),
    })
}

/// The split-time estimates of the excursions' failures ([roll: stability failure, capsize],
/// [heading: broaching]): the upcrossings of every plan continued in their own seas, each sea
/// rebuilt once by its index.
#[allow(clippy::too_many_arguments)]
fn split_time_rates(
    vessel: &Vessel,
    gz: &EffectiveWaveGz,
    cond: &Condition,
    opts: &DsaOptions,
    runs: &[Realisation],
    cases: &[Option<IrregularCase<'_>>],
    hours: f64,
    sea: &(dyn Fn(usize) -> Result<SeaRealisation> + Sync),
) -> Result<[Vec<Option<SplitTime>>; 2]> {
    let plans: Vec<Option<ExcursionPlan>> = (0..2)
        .map(|w| excursion_plan(vessel, opts, runs, w, hours))
        .collect();
    // (plan, crossing) by realisation.
    let mut by_run: Vec<(usize, Vec<(usize, usize)>)> = Vec::new();
    for (j, plan) in plans.iter().enumerate() {
        for (i, (c, _)) in plan.iter().flat_map(|p| p.chosen.iter()).enumerate() {
            match by_run.iter_mut().find(|(r, _)| *r == c.realisation) {
                Some((_, v)) => v.push((j, i)),
                None => by_run.push((c.realisation, vec![(j, i)])),
            }
        }
    }
    type Found = (usize, usize, Vec<Option<f64>>);
    let results: Vec<Vec<Found>> = by_run
        .par_iter()
        .map(|(r, idx)| {
            let rebuilt;
            let case = match cases.get(*r).and_then(Option::as_ref) {
                Some(c) => c,
                None => {
                    rebuilt = vessel.prepare_irregular(&sea(*r)?, cond.heading, gz)?;
                    &rebuilt
                }
            };
            idx.iter()
                .map(|&(j, i)| {
                    let plan = plans[j].as_ref().expect("indexed plans exist"); // invariant: built from them
                    let c = &plan.chosen[i].0;
                    let mut found: Vec<Option<f64>> = Vec::with_capacity(plan.failures.len());
                    for f in &plan.failures {
                        // A capsize passes the failure angle first: none where that cannot fail.
                        if matches!(f, Failure::Roll { lateral: None, .. })
                            && found.first() == Some(&None)
                        {
                            found.push(None);
                            continue;
                        }
                        found.push(critical_rate(plan.top, |p| {
                            continuation_fails(vessel, case, cond, opts, c, p, plan.duration, *f)
                        })?);
                    }
                    Ok((j, i, found))
                })
                .collect::<Result<Vec<_>>>()
        })
        .collect::<Result<_>>()?;
    let mut out: [Vec<Option<SplitTime>>; 2] = Default::default();
    for (j, plan) in plans.iter().enumerate() {
        let Some(plan) = plan else { continue };
        let mut critical = vec![vec![None; plan.failures.len()]; plan.chosen.len()];
        for (_, i, c) in results.iter().flatten().filter(|x| x.0 == j) {
            critical[*i] = c.clone();
        }
        let weights: Vec<f64> = plan.chosen.iter().map(|c| c.1).collect();
        out[j] = (0..plan.failures.len())
            .map(|f| {
                let cr: Vec<Option<f64>> = critical.iter().map(|c| c[f]).collect();
                split_time::estimate(
                    plan.excursion,
                    plan.level,
                    plan.crossings,
                    &weights,
                    &cr,
                    hours,
                    plan.sigma,
                    plan.dof,
                    plan.record,
                )
                .map(Some)
            })
            .collect::<Result<_>>()?;
    }
    Ok(out)
}

/// Whether the run from upcrossing `c` with its outward rate replaced by `rate` [rad/s] fails
/// (`failure`) within `duration` [s].
#[allow(clippy::too_many_arguments)]
fn continuation_fails(
    vessel: &Vessel,
    case: &IrregularCase<'_>,
    cond: &Condition,
    opts: &DsaOptions,
    c: &split_time::Crossing,
    rate: f64,
    duration: f64,
    failure: Failure,
) -> Result<bool> {
    let eq = equations(vessel, case, cond, opts)?;
    let y0 = c.with_rate(rate);
    let th = &opts.thresholds;
    let heading = Excursion::Heading {
        commanded: case.heading,
    };
    let max_angle = vessel.steering.max_angle;
    let side = c.side();
    // Positive while the failure has not happened; zero where it does. The failure must be on
    // the crossing's side (a capsize or broach to the other side belongs to the next
    // upcrossing there).
    let failing = |t: f64, y: &[f64; 9]| match failure {
        Failure::Roll { angle, lateral } => {
            let roll = 1.0 - side * y[6] / angle;
            match lateral {
                Some(limit) => {
                    let mut dy = [0.0; 9];
                    eq.rhs(t, y, &mut dy);
                    roll.min(1.0 - crew_lateral_force(vessel, y, &dy).abs() / limit)
                }
                None => roll,
            }
        }
        Failure::Broach => {
            // is_broaching on this side ⇔ all three below zero.
            let err = heading.value(y);
            let deviation = 1.0 - side * err / th.broaching_heading;
            let saturated = (th.saturation * max_angle - y[8].abs()) / max_angle;
            let against = y[8] * err / (max_angle * th.broaching_heading);
            deviation.max(saturated).max(against)
        }
    };
    // The episode of this upcrossing ends where the excursion returns through zero.
    let excursion = match failure {
        Failure::Roll { .. } => Excursion::Roll,
        Failure::Broach => heading,
    };
    let x0 = (side * excursion.value(&y0)).max(1e-9);
    let margin = |t: f64, y: &[f64; 9]| failing(t, y).min(side * excursion.value(y) / x0);
    if failing(c.t, &y0) <= 0.0 {
        return Ok(true);
    }
    let settings = settings(duration);
    let traj = integrate(&eq, c.t, c.t + duration, y0, &settings, Some(&margin))?;
    let (Some(&t), Some(y)) = (traj.t.last(), traj.y.last()) else {
        return Ok(false);
    };
    Ok(traj.stopped && failing(t, y) <= 1e-6)
}

/// The capsize angle of the thresholds (default: the vanishing angle, at most 90°) [rad].
fn capsize_angle(vessel: &Vessel, th: &Thresholds) -> f64 {
    th.capsize_angle
        .unwrap_or(vessel.vanishing_angle)
        .min(90f64.to_radians())
}

/// The integrator settings of the realisations and their continuations, with output every
/// `output_step` [s].
fn settings(output_step: f64) -> Settings {
    Settings {
        rtol: 1e-5,
        atol: 1e-7,
        output_step,
        ..Settings::default()
    }
}

/// The stability-failure roll angle of the assessment [rad]: the hazards' angle, never beyond
/// the capsize angle.
fn failure_angle(vessel: &Vessel, opts: &DsaOptions) -> f64 {
    opts.hazards
        .failure_angle(vessel)
        .min(capsize_angle(vessel, &opts.thresholds))
}

/// The lateral specific force [m/s²] at the crew height in state y, from its derivatives dy.
fn crew_lateral_force(vessel: &Vessel, y: &[f64; 9], dy: &[f64; 9]) -> f64 {
    lateral_specific_force(
        dy[3],
        y[2],
        y[5],
        dy[4],
        y[6],
        vessel.crew_height,
        vessel.gravity(),
    )
}

/// The equations of a realisation at the condition's speed.
fn equations<'a>(
    vessel: &'a Vessel,
    case: &'a IrregularCase<'a>,
    cond: &Condition,
    opts: &DsaOptions,
) -> Result<IrregularEquations<'a>> {
    Ok(IrregularEquations {
        vessel,
        case,
        rate: vessel.surge.rate_for_speed(cond.speed)?,
        ramp: opts.ramp_s,
        roll_speed_damping: vessel.roll_speed_damping(cond.speed),
    })
}

/// One realisation prepared as `case` (its sea and heading; `cond` gives the speed and, for the
/// surf-riding window, the peak period), `length` [s] after the ramp, with the condition's
/// capture floor ([`CaptureFloor`]): integrate, then find the events on the output samples.
pub fn run_realisation(
    vessel: &Vessel,
    case: &IrregularCase<'_>,
    cond: &Condition,
    opts: &DsaOptions,
    length: f64,
    floor: &CaptureFloor,
) -> Result<Realisation> {
    run_logged(vessel, case, cond, opts, length, floor, None)
}

/// [`run_realisation`], logging the upcrossings of the split-time ladder as realisation
/// `index` where the method is on.
fn run_logged(
    vessel: &Vessel,
    case: &IrregularCase<'_>,
    cond: &Condition,
    opts: &DsaOptions,
    length: f64,
    floor: &CaptureFloor,
    index: Option<usize>,
) -> Result<Realisation> {
    let capsize = capsize_angle(vessel, &opts.thresholds);
    let failure = failure_angle(vessel, opts);
    let eq = equations(vessel, case, cond, opts)?;
    let stop = move |_t: f64, y: &[f64; 9]| capsize - y[6].abs();
    let settings = settings(opts.output_step);
    let y0 = [0.0, 0.0, cond.speed, 0.0, 0.0, 0.0, 0.0, cond.heading, 0.0];
    let t_end = opts.ramp_s + length;
    let traj = integrate(&eq, 0.0, t_end, y0, &settings, Some(&stop))?;
    let th = &opts.thresholds;
    let hz = &opts.hazards;
    let excursions = [
        (Excursion::Roll, failure),
        (
            Excursion::Heading {
                commanded: case.heading,
            },
            th.broaching_heading,
        ),
    ];
    let mut out = Realisation {
        crossings: match index.filter(|_| opts.split_time) {
            Some(r) => excursions
                .iter()
                .map(|(e, limit)| CrossingLog::new(*e, *limit, opts.seed, r))
                .collect(),
            None => Vec::new(),
        },
        ..Realisation::default()
    };
    let mut samples = traj
        .t
        .iter()
        .zip(&traj.y)
        .filter(|(t, _)| **t >= opts.ramp_s);
    let Some((&t0, y0)) = samples.clone().next() else {
        // Capsized during the ramp: counted (and the stability failure before it), with one
        // output step of exposure (the ramp's time is not counted; the rate is then on the
        // high side).
        out.counts[2] = 1;
        out.counts[3] = 1;
        out.exposure = opts.output_step;
        out.max_roll = traj.y.iter().map(|y| y[6].abs()).fold(0.0, f64::max);
        return Ok(out);
    };
    let wrap = |e: f64| {
        (e + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
    };
    // A deviation already past the threshold when counting starts is not a new onset.
    let mut broaching = is_broaching(
        th,
        wrap(y0[7] - case.heading),
        y0[8],
        vessel.steering.max_angle,
    );
    let mut capture = CaptureDetector::new(opts.surf_window_periods * cond.tp, hz.capture_share);
    let mut failing = Onsets::default();
    let (mut heading_dev, mut roll) = (Vec::new(), Vec::new());
    let g = vessel.gravity();
    let mut last_t = t0;
    let mut last: Vec<f64> = excursions.iter().map(|(e, _)| e.value(y0)).collect();
    let mut dy = [0.0; 9];
    let mut roll_rates = Vec::new();
    let mut stats = vec![RateStats::default(); excursions.len()];
    for (&t, y) in samples.by_ref() {
        let err = wrap(y[7] - case.heading);
        heading_dev.push(err);
        roll.push(y[6]);
        out.max_roll = out.max_roll.max(y[6].abs());
        out.max_heading_deviation = out.max_heading_deviation.max(err.abs());
        if !broaching && is_broaching(th, err, y[8], vessel.steering.max_angle) {
            broaching = true;
            out.counts[1] += 1;
        } else if broaching && err.abs() < 0.5 * th.broaching_heading {
            broaching = false;
        }
        // Stability failure: roll angle or lateral specific force at the crew height.
        // One wave evaluation serves the derivatives and the surf-riding tests.
        let w = case.wave(t, y[0], y[1], y[7]);
        eq.rhs_in_wave(t, y, &w, &mut dy);
        let fy = crew_lateral_force(vessel, y, &dy);
        out.max_lateral_acceleration = out.max_lateral_acceleration.max(fy.abs());
        if failing.push((y[6].abs() / failure).max(fy.abs() / hz.lateral_acceleration)) {
            out.counts[2] += 1;
        }
        // Hazardous surf-riding.
        let omega = w.local_frequency;
        let wave_length = if omega > 0.0 {
            2.0 * std::f64::consts::PI * g / (omega * omega)
        } else {
            f64::INFINITY
        };
        let c = w.local_celerity();
        if capture.push(CaptureSample {
            t,
            phase: w.loads.surge.atan2(w.surge_re),
            ratio: w.surge_envelope / floor.at(wave_length),
            in_band: c > 0.0 && (y[2] - c).abs() <= hz.capture_band * c,
        }) {
            out.counts[0] += 1;
        }
        for log in &mut out.crossings {
            log.push(t, y);
        }
        if !out.crossings.is_empty() {
            roll_rates.push(y[4]);
            for ((e, _), (st, x0)) in excursions.iter().zip(stats.iter_mut().zip(&mut last)) {
                let x = e.value(y);
                let r = y[e.rate_index()];
                st.sum_sq += r * r;
                st.n += 1;
                if *x0 < 0.0 && x >= 0.0 {
                    st.zero_upcrossings += 1;
                }
                *x0 = x;
            }
        }
        last_t = t;
    }
    if traj.stopped {
        out.counts[3] = 1;
    }
    // At least one output step, so that a capsize at the first counted sample keeps its count.
    out.exposure = (last_t - t0).max(opts.output_step);
    out.heading_peaks = excursion_peaks(heading_dev);
    out.roll_peaks = excursion_peaks(roll);
    out.stall_peaks = capture.finish();
    if !out.crossings.is_empty() {
        let lags = ACF_LAGS.min(roll_rates.len());
        stats[0].acov = (0..lags)
            .map(|k| {
                roll_rates
                    .iter()
                    .zip(&roll_rates[k..])
                    .map(|(a, b)| a * b)
                    .sum()
            })
            .collect();
        stats[0].acov_n = (0..lags).map(|k| roll_rates.len() - k).collect();
        out.rates = stats;
    }
    Ok(out)
}
