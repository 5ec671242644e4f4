//! Surf-riding by time-domain simulation of the surge equation in the wave frame
//! (docs/decisions.md#d-br-8), and maps of the zone over (H/λ, λ/L, nominal Fn) computed in
//! parallel.
//!
//! A run starts in the surging (overtaken) state at the nominal calm-water speed, ramps the wave
//! in over `ramp` seconds (a capture test without a ramp finds spurious early captures,
//! docs/decisions.md#d-br-8), then classifies: **surf-riding** when over the last `window`
//! seconds the ship is never overtaken (ξ_G spans less than λ/2) and the mean relative
//! speed |ξ̇_G| is below 2 % of the celerity ([`super::events::is_captured`]); otherwise
//! **none**. This is the χ = 0 reduction of the broaching models; the broaching and capsize
//! zones need the 4-DOF model.

use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

pub use super::events::Zone;
use super::events::{is_captured, Thresholds};
use super::integrate::{integrate, Dynamics, Settings};
use super::surf_riding::SurgeModel;
use crate::error::Result;

/// Timing of a classification run [s].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RunTiming {
    /// Wave ramp duration.
    pub ramp: f64,
    /// Total simulated time.
    pub duration: f64,
    /// Classification window at the end.
    pub window: f64,
}

impl Default for RunTiming {
    fn default() -> Self {
        RunTiming {
            ramp: 1500.0,
            duration: 2500.0,
            window: 500.0,
        }
    }
}

struct Surge<'a> {
    m: &'a SurgeModel,
    f: f64,
    k: f64,
    c: f64,
    n: f64,
    ramp: f64,
}

impl Dynamics<2> for Surge<'_> {
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let u = self.c + y[1];
        let f = self.f * (t / self.ramp).min(1.0);
        dy[0] = y[1];
        dy[1] = (self.m.thrust.at(u, self.n) - self.m.resistance(u) - f * (self.k * y[0]).sin())
            / self.m.mass;
    }
}

/// Classifies one run at propeller rate n [1/s] in a wave of length λ [m] with surge force
/// amplitude f [N].
pub fn classify(
    model: &SurgeModel,
    f: f64,
    wave_length: f64,
    n: f64,
    g: f64,
    timing: &RunTiming,
) -> Result<Zone> {
    let k = 2.0 * std::f64::consts::PI / wave_length;
    let c = (g / k).sqrt();
    let u0 = model.speed_for_rate(n)?;
    let s = Surge {
        m: model,
        f,
        k,
        c,
        n,
        ramp: timing.ramp,
    };
    let settings = Settings {
        rtol: 1e-8,
        atol: 1e-8,
        output_step: 1.0,
        ..Settings::default()
    };
    let r = integrate(&s, 0.0, timing.duration, [0.0, u0 - c], &settings, None)?;
    let tail: Vec<&[f64; 2]> =
        r.y.iter()
            .rev()
            .take(timing.window.round() as usize)
            .collect();
    let xi: Vec<f64> = tail.iter().map(|y| y[0]).collect();
    let xi_dot: Vec<f64> = tail.iter().map(|y| y[1]).collect();
    Ok(
        if is_captured(&Thresholds::default(), &xi, &xi_dot, wave_length, c) {
            Zone::SurfRiding
        } else {
            Zone::None
        },
    )
}

/// One case of a map: wave steepness H/λ, λ/L and nominal Froude number.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MapCase {
    /// H/λ.
    pub steepness: f64,
    /// λ/L.
    pub lambda_over_l: f64,
    /// Nominal Froude number in calm water.
    pub froude: f64,
}

/// Zones of every case, in parallel (rayon); the result is the same whatever the thread
/// count, each case being computed alone. `surge_force(λ, H)` gives f [N]; `progress(done,
/// total)` is called as cases finish.
pub fn surf_riding_map(
    setup: &MapSetup<'_>,
    cases: &[MapCase],
    surge_force: &(dyn Fn(f64, f64) -> Result<f64> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<Zone>> {
    surf_riding_map_each(setup, cases, surge_force, progress)
        .into_iter()
        .collect()
}

/// What every case of a surf-riding map shares: the surge model, the ship length L [m], g
/// [m/s²] and the run timing.
#[derive(Debug, Clone, Copy)]
pub struct MapSetup<'a> {
    /// The calm-water surge model.
    pub model: &'a SurgeModel,
    /// Ship length L [m].
    pub length: f64,
    /// Gravity g [m/s²].
    pub g: f64,
    /// Duration, ramp and window of each run.
    pub timing: &'a RunTiming,
}

/// [`surf_riding_map`] with each case's own result: a failed case is recorded as its error and
/// the others still run.
pub fn surf_riding_map_each(
    setup: &MapSetup<'_>,
    cases: &[MapCase],
    surge_force: &(dyn Fn(f64, f64) -> Result<f64> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<Result<Zone>> {
    let MapSetup {
        model,
        length,
        g,
        timing,
    } = *setup;
    let done = AtomicUsize::new(0);
    cases
        .par_iter()
        .map(|c| {
            let lambda = c.lambda_over_l * length;
            let z = surge_force(lambda, c.steepness * lambda).and_then(|f| {
                let n = model.rate_for_speed(c.froude * (g * length).sqrt())?;
                classify(model, f, lambda, n, g, timing)
            });
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, cases.len());
            z
        })
        .collect()
}
