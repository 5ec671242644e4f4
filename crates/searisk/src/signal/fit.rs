//! Predictions held against measured spectra: band powers of responses in encounter-frequency
//! bins, the sea-state estimate from ship motions ("wave buoy analogy"), and the calibration
//! of the viscous roll damping.
//!
//! Predicted band power of response R in the bin of width Δf around f_k:
//! P_k = Σ_d w_d Σ_i |Φ_R(ω_i; ν − μ_d)|² S(ω_i) W_i over the ω_i with |ϖ_i|/2π in the bin.
//! Summing over ω, not ϖ, needs no Jacobian, so following seas where dϖ/dω = 0 are not
//! singular. Measured band power: the Welch density × Δf.
//!
//! Fit measure: Σ_c Σ_k (m_ck − h p_ck)²/M_c² with M_c = Σ_k m_ck (each channel weighs the
//! same whatever its unit), linear in h = H_s²; h is solved in closed form and the others by a
//! grid search refined by golden sections.

use crate::error::{Error, Result};
use crate::seakeeping::{Position, ResponseId, ResponseModel};
use crate::ship::Ship;
use crate::statistics::{FrequencyGrid, SeaState};
use crate::waves::spectrum::Period;
use crate::waves::{Spectrum, Spreading};

/// A measured response: which response, and its band powers on the bins k·Δf, k = 0…n−1.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeasuredChannel {
    /// The response.
    pub response: ResponseId,
    /// Band powers [unit²] (Welch density × Δf).
    pub power: Vec<f64>,
}

/// The standard deviation in SI units (m, rad, m/s²) below which a channel carries no power
/// worth fitting: 1e-6, two orders below the resolution of shipboard motion sensors (about
/// 0.01° = 1.7e-4 rad in roll and pitch, 1e-4 m/s² for servo accelerometers). Such a channel
/// (roll in exact head seas, a disconnected sensor) holds only round-off, and because every
/// channel weighs the same in the fit, its relative misfit would decide the estimate alone.
pub const NO_POWER_STD: f64 = 1e-6;

impl MeasuredChannel {
    /// The channel's standard deviation: the square root of its summed band powers.
    pub fn std(&self) -> f64 {
        self.power.iter().sum::<f64>().max(0.0).sqrt()
    }

    /// Whether the channel carries power above [`NO_POWER_STD`].
    pub fn has_power(&self) -> bool {
        self.std() >= NO_POWER_STD
    }
}

/// Frequency bins k·Δf, k = 0…n−1, of width Δf [Hz] (those of a Welch estimate).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bins {
    /// Width Δf [Hz].
    pub df: f64,
    /// Number of bins.
    pub n: usize,
}

/// The condition a prediction is held in: the sea, the frequency grid of the transfer
/// functions, and the ship's speed V [m/s] and heading ν [rad] to the main wave direction.
#[derive(Debug, Clone, Copy)]
pub struct Condition<'a> {
    /// The sea state.
    pub sea: &'a SeaState,
    /// Frequency grid of the predictions.
    pub grid: &'a FrequencyGrid,
    /// Speed V [m/s].
    pub speed: f64,
    /// Heading ν [rad] (180° head seas).
    pub heading: f64,
}

/// Predicted band powers of each response on the bins in the condition.
pub fn binned_power(
    ship: &Ship,
    responses: &[ResponseId],
    condition: &Condition<'_>,
    bins: Bins,
) -> Vec<Vec<f64>> {
    let Condition {
        sea,
        grid,
        speed,
        heading,
    } = *condition;
    let (df, nbins) = (bins.df, bins.n);
    let model = ResponseModel::new(ship);
    let positions: Vec<Position> = responses.iter().map(|r| r.position(ship)).collect();
    let mut out = vec![vec![0.0; nbins]; responses.len()];
    let dirs = sea.direction_weights();
    for (&omega, &wq) in grid.omega().iter().zip(grid.weight()) {
        let s = sea.spectrum.density(omega) * wq;
        if s == 0.0 {
            continue;
        }
        for &(mu, w) in &dirs {
            let fr = model.evaluate(omega, speed, heading - mu);
            let f = fr.kin.abs_omega_e() / (2.0 * std::f64::consts::PI);
            let k = (f / df).round() as usize;
            if k >= nbins {
                continue;
            }
            for ((r, p), o) in responses.iter().zip(&positions).zip(out.iter_mut()) {
                o[k] += w * s * fr.value(r.quantity, p).norm_sqr();
            }
        }
    }
    out
}

fn misfit(measured: &[MeasuredChannel], predicted: &[Vec<f64>]) -> (f64, f64) {
    // Closed-form h minimising Σ (m − h p)²/M².
    let (mut mp, mut pp, mut mm) = (0.0, 0.0, 0.0);
    for (m, p) in measured.iter().zip(predicted) {
        let total: f64 = m.power.iter().sum::<f64>().max(f64::MIN_POSITIVE);
        let w = 1.0 / (total * total);
        for (a, b) in m.power.iter().zip(p) {
            mp += w * a * b;
            pp += w * b * b;
            mm += w * a * a;
        }
    }
    if pp == 0.0 {
        return (0.0, mm);
    }
    let h = (mp / pp).max(0.0);
    (h, mm - 2.0 * h * mp + h * h * pp)
}

/// A sea-state estimate.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SeaEstimate {
    /// Significant wave height [m].
    pub hs: f64,
    /// Peak period [s].
    pub tp: f64,
    /// Heading of the ship to the main wave direction [rad], in [0, π] (port and starboard
    /// cannot be told apart from spectra).
    pub heading: f64,
    /// Residual misfit / misfit of a zero prediction (0 = perfect, 1 = nothing explained).
    pub residual: f64,
}

/// How the sea is parameterised in the search.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SeaSearch {
    /// JONSWAP γ.
    pub gamma: f64,
    /// Spreading (`None`: long-crested).
    pub spreading: Option<Spreading>,
    /// Range of T_p [s].
    pub tp_range: (f64, f64),
    /// Frequency grid of the predictions.
    pub grid: FrequencyGrid,
}

fn sea_state(search: &SeaSearch, tp: f64) -> Result<SeaState> {
    let spectrum = Spectrum::jonswap(1.0, Period::Peak(tp), search.gamma)?;
    Ok(SeaState::new(spectrum, search.spreading))
}

/// Golden-section minimisation of f on [a, b] to a relative width `tol`.
fn golden(mut a: f64, mut b: f64, tol: f64, mut f: impl FnMut(f64) -> Result<f64>) -> Result<f64> {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    let (mut fc, mut fd) = (f(c)?, f(d)?);
    while (b - a).abs() > tol * (1.0 + a.abs().max(b.abs())) {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d)?;
        }
    }
    Ok(0.5 * (a + b))
}

/// Estimates H_s, T_p and the relative heading from measured response spectra at speed V
/// [m/s]: a grid over T_p (0.5 s) × heading (5°), then golden-section refinement of each.
pub fn estimate_sea(
    ship: &Ship,
    measured: &[MeasuredChannel],
    df: f64,
    speed: f64,
    search: &SeaSearch,
) -> Result<SeaEstimate> {
    if measured.is_empty() {
        return Err(Error::Missing {
            field: "response channels".into(),
            hint:
                "the record needs at least one channel named after a response (heave, pitch, roll, \
                   vertical_acceleration_<POINT>)"
                    .into(),
        });
    }
    // Channels without power are left out (see NO_POWER_STD); callers report which.
    let measured: Vec<MeasuredChannel> =
        measured.iter().filter(|m| m.has_power()).cloned().collect();
    if measured.is_empty() {
        return Err(Error::Missing {
            field: "response channels with power".into(),
            hint: format!(
                "every response channel has a standard deviation below {NO_POWER_STD:e} (SI units): \
                 the record holds no motion to estimate the sea from"
            ),
        });
    }
    let measured = measured.as_slice();
    let nbins = measured.iter().map(|m| m.power.len()).max().unwrap_or(0);
    let responses: Vec<ResponseId> = measured.iter().map(|m| m.response).collect();
    let eval = |tp: f64, beta: f64| -> Result<(f64, f64)> {
        let sea = sea_state(search, tp)?;
        let condition = Condition {
            sea: &sea,
            grid: &search.grid,
            speed,
            heading: beta,
        };
        let p = binned_power(ship, &responses, &condition, Bins { df, n: nbins });
        Ok(misfit(measured, &p))
    };
    let zero = misfit(measured, &vec![vec![0.0; nbins]; measured.len()]).1;
    let (t0, t1) = search.tp_range;
    let mut best = (f64::INFINITY, t0, 0.0);
    let mut tp = t0;
    while tp <= t1 + 1e-9 {
        for ib in 0..=36 {
            let beta = (5.0 * ib as f64).to_radians();
            let (_, c) = eval(tp, beta)?;
            if c < best.0 {
                best = (c, tp, beta);
            }
        }
        tp += 0.5;
    }
    let (_, mut tp, mut beta) = best;
    for _ in 0..2 {
        tp = golden((tp - 0.5).max(t0), (tp + 0.5).min(t1), 1e-3, |t| {
            Ok(eval(t, beta)?.1)
        })?;
        let b = golden(
            (beta - 5f64.to_radians()).max(0.0),
            (beta + 5f64.to_radians()).min(std::f64::consts::PI),
            1e-3,
            |b| Ok(eval(tp, b)?.1),
        )?;
        beta = b;
    }
    let (h, c) = eval(tp, beta)?;
    Ok(SeaEstimate {
        hs: h.sqrt(),
        tp,
        heading: beta,
        residual: if zero > 0.0 { c / zero } else { 0.0 },
    })
}

/// Least-squares viscous roll damping fraction μ ∈ [0, 1] that makes the predicted roll band
/// powers match the measured ones in the given sea, speed and heading (the sea's H_s is used
/// as given; only μ is fitted). Golden section after a 0.02-step scan.
pub fn calibrate_roll_damping(
    ship: &Ship,
    measured_roll: &[f64],
    df: f64,
    condition: &Condition<'_>,
) -> Result<f64> {
    let roll = [ResponseId {
        quantity: crate::seakeeping::Quantity::Roll,
        point: None,
    }];
    let cost = |mu: f64| -> Result<f64> {
        let mut s = ship.clone();
        s.roll.damping_fraction = mu;
        let p = binned_power(
            &s,
            &roll,
            condition,
            Bins {
                df,
                n: measured_roll.len(),
            },
        );
        Ok(measured_roll
            .iter()
            .zip(&p[0])
            .map(|(m, q)| (m - q).powi(2))
            .sum())
    };
    let mut best = (f64::INFINITY, 0.0);
    for i in 0..=50 {
        let mu = 0.02 * i as f64;
        let c = cost(mu)?;
        if c < best.0 {
            best = (c, mu);
        }
    }
    golden(
        (best.1 - 0.02).max(0.0),
        (best.1 + 0.02).min(1.0),
        1e-4,
        cost,
    )
}
