//! The seakeeping results of a study variant: significant amplitudes (2σ, report eq. 6.1) of the
//! motions at the CoG, the vertical accelerations at the CoG and the FP, the relative motion at
//! the FP and the VBM, over speeds × headings in one sea state; and RAO amplitudes.

use crate::error::Result;
use crate::seakeeping::response::Position;
use crate::seakeeping::{Quantity, ResponseId, ResponseModel};
use crate::ship::PointId;
use crate::statistics::{FrequencyGrid, SeaState, ShortTerm};
use crate::Ship;

/// Columns of the significant values, in order.
pub const COLUMNS: [&str; 7] = [
    "heave_sig_m",
    "pitch_sig_deg",
    "roll_sig_deg",
    "vert_acc_sig_cog_m_s2",
    "vert_acc_sig_fp_m_s2",
    "rel_motion_sig_fp_m",
    "vbm_sig_mn_m",
];

/// The responses behind [`COLUMNS`] for a ship with points `CoG` and `FP`, and the scale from
/// 2σ to the column's unit.
fn responses(ship: &Ship) -> Result<(Vec<ResponseId>, [f64; 7])> {
    let cog = ship.point_index("CoG")?;
    let fp = ship.point_index("FP")?;
    let id = |quantity, point| ResponseId { quantity, point };
    let deg = 180.0 / std::f64::consts::PI;
    Ok((
        vec![
            id(Quantity::Heave, None),
            id(Quantity::Pitch, None),
            id(Quantity::Roll, None),
            id(Quantity::VerticalAcceleration, Some(cog)),
            id(Quantity::VerticalAcceleration, Some(fp)),
            id(Quantity::RelativeMotion, Some(fp)),
            id(Quantity::Vbm, None),
        ],
        [1.0, deg, deg, 1.0, 1.0, 1.0, 1e-6],
    ))
}

/// Significant values `[speed][heading][column]` of [`COLUMNS`] in the sea `sea`.
pub fn significant_values(
    ship: &Ship,
    sea: &SeaState,
    grid: &FrequencyGrid,
    speeds: &[f64],
    headings: &[f64],
) -> Result<Vec<Vec<Vec<f64>>>> {
    let (ids, scale) = responses(ship)?;
    let st = ShortTerm::new(ship, sea, grid.clone(), ids)?;
    Ok(st
        .moments_grid(speeds, headings, |_, _| {})
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|m| {
                    m.iter()
                        .zip(scale)
                        .map(|(x, s)| 2.0 * x.std() * s)
                        .collect()
                })
                .collect()
        })
        .collect())
}

/// RAO amplitude columns, in order (per metre of wave amplitude).
pub const RAO_COLUMNS: [&str; 5] = [
    "heave_m_m",
    "pitch_deg_m",
    "vert_acc_cog_m_s2_m",
    "vert_acc_fp_m_s2_m",
    "vbm_mn_m_m",
];

/// RAO amplitudes `[omega][column]` of [`RAO_COLUMNS`] at speed V [m/s] and heading β [rad].
pub fn rao_amplitudes(ship: &Ship, omegas: &[f64], speed: f64, beta: f64) -> Result<Vec<[f64; 5]>> {
    let model = ResponseModel::new(ship);
    let pos = |i: PointId| -> Position {
        let p = &ship.points[i];
        Position {
            x: p.x,
            y: p.y,
            z: p.z,
        }
    };
    let (cog, fp) = (pos(ship.point_index("CoG")?), pos(ship.point_index("FP")?));
    let deg = 180.0 / std::f64::consts::PI;
    Ok(omegas
        .iter()
        .map(|&w| {
            let r = model.evaluate(w, speed, beta);
            [
                r.value(Quantity::Heave, &cog).norm(),
                r.value(Quantity::Pitch, &cog).norm() * deg,
                r.value(Quantity::VerticalAcceleration, &cog).norm(),
                r.value(Quantity::VerticalAcceleration, &fp).norm(),
                r.value(Quantity::Vbm, &cog).norm() * 1e-6,
            ]
        })
        .collect())
}
