//! The loss-of-control events of the long-term integration: which models are used, the
//! surf-riding threshold on the SGISC grid, and the 4-DOF zones of the profile's following and
//! quartering conditions on a coarse local-wave grid.

use std::collections::HashMap;

use super::profile::{candidates, Leg, Policy};
use crate::broaching::broach_map::{broach_map, BroachCase};
use crate::broaching::events::Zone;
use crate::broaching::four_dof::{RunOptions, Vessel};
use crate::broaching::sgisc::LocalWaveWeights;
use crate::broaching::surf_riding::SurgeForceSums;
use crate::error::Result;
use crate::Ship;

/// What the loss-of-control events need: the surf-riding threshold on the SGISC grid
/// ([`surf_riding_grid`]) and, for broaching and capsize, the 4-DOF model.
#[derive(Debug, Clone, Copy, Default)]
pub struct LossModels<'a> {
    /// Fn_cr(r_i, s_j) on the SGISC grid.
    pub fn_cr: Option<&'a [Vec<f64>]>,
    /// The broaching model.
    pub vessel: Option<&'a Vessel>,
    /// Local-wave weights computed beforehand (a sweep shares them between variants).
    pub weights: Option<&'a LocalWaveWeights>,
}

/// Fn_cr(r_i, s_j) of the ship's surge model on the SGISC Level 2 grid, from its hull.
pub fn surf_riding_grid(ship: &Ship, hull: &crate::hull::Hull) -> Result<Option<Vec<Vec<f64>>>> {
    let Some(surge) = &ship.surge_model()? else {
        return Ok(None);
    };
    let stations = hull.station_data();
    // The grid runs over s for each r: the station sums once per wave length.
    let mut sums: Option<(f64, SurgeForceSums)> = None;
    crate::broaching::sgisc::critical_grid(|r, s| {
        let lambda = r * ship.lpp;
        let per_length = match sums {
            Some((at, q)) if at == lambda => q,
            _ => {
                let q = SurgeForceSums::new(&stations, lambda)?;
                sums = Some((lambda, q));
                q
            }
        };
        let f = per_length.amplitude(ship.rho, ship.g, s * lambda)?;
        Ok(
            crate::broaching::surf_riding::melnikov_threshold(surge, f, lambda, ship.lpp, ship.g)?
                .froude,
        )
    })
    .map(Some)
}

/// The coarse local-wave grid of the 4-DOF loss-of-control events: λ/L 1–3 (step 0.5) × H/λ
/// 0.03–0.14 (5 values), cell sizes (Δs, Δr).
pub(crate) fn coarse_grid() -> (Vec<f64>, Vec<f64>, f64, f64) {
    let r: Vec<f64> = (0..5).map(|i| 1.0 + 0.5 * i as f64).collect();
    let s: Vec<f64> = (0..5).map(|j| 0.03 + 0.0275 * j as f64).collect();
    (r, s, 0.0275, 0.5)
}

/// 4-DOF zones of every candidate speed and following/quartering heading of the profile on the
/// coarse local-wave grid.
pub(crate) fn four_dof_zones(
    vessel: &Vessel,
    ship: &Ship,
    legs: &[Leg],
    policy: &Policy,
) -> Result<HashMap<(u64, u64), Vec<Zone>>> {
    let (r, s, _, _) = coarse_grid();
    let mut keys: Vec<(f64, f64)> = Vec::new();
    for leg in legs {
        for (v0, _) in &leg.speeds {
            for v in candidates(*v0, policy) {
                for (beta, _) in &leg.headings {
                    if beta.abs() <= std::f64::consts::FRAC_PI_4 + 1e-9
                        && !keys.iter().any(|k| k.0 == v && k.1 == *beta)
                    {
                        keys.push((v, *beta));
                    }
                }
            }
        }
    }
    let mut cases = Vec::new();
    for &(v, beta) in &keys {
        for ri in &r {
            for sk in &s {
                cases.push(BroachCase {
                    steepness: *sk,
                    lambda_over_l: *ri,
                    froude: ship.froude(v),
                    heading: beta,
                });
            }
        }
    }
    let out = broach_map(vessel, &cases, &|_| RunOptions::default(), &|_, _| {})?;
    let n = r.len() * s.len();
    Ok(keys
        .iter()
        .enumerate()
        .map(|(k, (v, b))| {
            (
                (v.to_bits(), b.to_bits()),
                out[k * n..(k + 1) * n].iter().map(|o| o.zone).collect(),
            )
        })
        .collect())
}
