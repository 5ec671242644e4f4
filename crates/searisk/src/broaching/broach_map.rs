//! Maps of the broaching models' zones over wave steepness H/λ, λ/L, nominal Froude number and
//! commanded heading (docs/decisions.md#d-br-15), computed in parallel with rayon. Each wave
//! (λ/L, H/λ, χ_c) is prepared once (its GZ tables) and shared by its Froude numbers; every case
//! is computed alone, so the result is the same whatever the thread count.

use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::events::Zone;
use super::four_dof::{simulate, Outcome, RunOptions, Vessel, WaveCase};
use crate::error::Result;

/// One case of a broach map.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BroachCase {
    /// H/λ.
    pub steepness: f64,
    /// λ/L.
    pub lambda_over_l: f64,
    /// Nominal Froude number in calm water.
    pub froude: f64,
    /// Commanded heading χ_c [rad] (0 = waves from dead astern).
    pub heading: f64,
}

impl BroachCase {
    fn wave_key(&self) -> (u64, u64, u64) {
        (
            self.steepness.to_bits(),
            self.lambda_over_l.to_bits(),
            self.heading.to_bits(),
        )
    }
}

/// The outcome of every case, in the order given. `progress(done, total)` is called as cases
/// finish. `prepare` is called once per distinct wave; `run` adjusts the options per case
/// (the roll–yaw model's critical phase depends on the wave).
pub fn broach_map(
    vessel: &Vessel,
    cases: &[BroachCase],
    options: &(dyn Fn(&WaveCase) -> RunOptions + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<Outcome>> {
    broach_map_each(vessel, cases, options, progress)
        .into_iter()
        .collect()
}

/// [`broach_map`] with each case's own result: a case whose wave cannot be prepared or whose
/// run fails (a diverging integration) is recorded as its error, and the others still run.
pub fn broach_map_each(
    vessel: &Vessel,
    cases: &[BroachCase],
    options: &(dyn Fn(&WaveCase) -> RunOptions + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<Result<Outcome>> {
    let mut keys: Vec<(u64, u64, u64)> = cases.iter().map(BroachCase::wave_key).collect();
    keys.sort_unstable();
    keys.dedup();
    let waves: Vec<Result<WaveCase>> = keys
        .par_iter()
        .map(|key| {
            let c = cases
                .iter()
                .find(|c| c.wave_key() == *key)
                .expect("key from cases"); // invariant: keys come from cases
            let lambda = c.lambda_over_l * vessel.length;
            vessel.prepare(lambda, c.steepness * lambda, c.heading)
        })
        .collect();
    let done = AtomicUsize::new(0);
    cases
        .par_iter()
        .map(|c| {
            let i = keys.binary_search(&c.wave_key()).expect("key from cases"); // invariant: keys come from cases
            let out = match &waves[i] {
                Ok(w) => simulate(vessel, w, c.froude, &options(w)),
                Err(e) => Err(e.clone()),
            };
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, cases.len());
            out
        })
        .collect()
}

/// The runs of one wave that its boundary along Froude number needs: see [`scan_to_zone`].
#[derive(Debug, Clone, PartialEq)]
pub struct Scan {
    /// Outcomes at the Froude numbers in the order given, up to and including the first whose
    /// zone is at least the one asked for (all of them when none reaches it).
    pub ascending: Vec<Outcome>,
    /// Outcomes at the extra Froude numbers, in the order given.
    pub extra: Vec<Outcome>,
}

/// For each wave (H/λ, λ/L, χ_c) of `waves`: the outcomes at `froudes` in order until the first
/// in `zone` or a worse one (the later Froude numbers are not run), and at the `extra` Froude
/// numbers. Waves are prepared and run in parallel, the extra runs beside the scan; each
/// outcome is the one [`broach_map`] gives for the same case, whatever the thread count.
pub fn scan_to_zone(
    vessel: &Vessel,
    waves: &[(f64, f64, f64)],
    froudes: &[f64],
    zone: Zone,
    extra: &[f64],
    options: &(dyn Fn(&WaveCase) -> RunOptions + Sync),
) -> Result<Vec<Scan>> {
    waves
        .par_iter()
        .map(|&(steepness, lambda_over_l, heading)| {
            let lambda = lambda_over_l * vessel.length;
            let w = vessel.prepare(lambda, steepness * lambda, heading)?;
            let opts = options(&w);
            let (ascending, extra) = rayon::join(
                || -> Result<Vec<Outcome>> {
                    let mut v = Vec::new();
                    for &f in froudes {
                        let o = simulate(vessel, &w, f, &opts)?;
                        let reached = o.zone >= zone;
                        v.push(o);
                        if reached {
                            break;
                        }
                    }
                    Ok(v)
                },
                || -> Result<Vec<Outcome>> {
                    extra
                        .par_iter()
                        .map(|&f| simulate(vessel, &w, f, &opts))
                        .collect()
                },
            );
            Ok(Scan {
                ascending: ascending?,
                extra: extra?,
            })
        })
        .collect()
}

/// Counts of each zone, in the order of [`Zone::ALL`].
pub fn zone_counts(outcomes: &[Outcome]) -> [usize; 4] {
    let mut n = [0; 4];
    for o in outcomes {
        n[o.zone as usize] += 1;
    }
    n
}

/// The boundary of a zone (or worse) along Froude number: for each (H/λ, λ/L, χ_c) the lowest
/// Froude number whose zone is at least `zone`, or None where no case reaches it. Returned as
/// (steepness, λ/L, heading, Fn) in the order the waves first appear.
pub fn boundary(
    cases: &[BroachCase],
    outcomes: &[Outcome],
    zone: Zone,
) -> Vec<(f64, f64, f64, Option<f64>)> {
    let mut out: Vec<(f64, f64, f64, Option<f64>)> = Vec::new();
    for (c, o) in cases.iter().zip(outcomes) {
        let reached = (o.zone >= zone).then_some(c.froude);
        match out
            .iter_mut()
            .find(|b| (b.0, b.1, b.2) == (c.steepness, c.lambda_over_l, c.heading))
        {
            Some(b) => {
                if let Some(f) = reached {
                    b.3 = Some(b.3.map_or(f, |g: f64| g.min(f)));
                }
            }
            None => out.push((c.steepness, c.lambda_over_l, c.heading, reached)),
        }
    }
    out
}
