//! The `ship`, `spectrum`, `rao` and `stats` subcommands: thin adapters from arguments to the
//! library and back to tables.

use anyhow::{ensure, Result};
use searisk::broaching::events::Zone;
use searisk::ship::PointId;
use searisk::statistics::summary::RowKind;
use searisk::statistics::{FrequencyGrid, SeaState, StatRow};
use searisk::Ship;

use crate::io::{header, Cell, Table};

/// The `point` column: the point's name, or `-`.
pub fn point_name(ship: &Ship, point: Option<PointId>) -> String {
    point.map_or_else(|| "-".to_string(), |i| ship.points()[i].name.clone())
}

/// The header lines describing a sea state and the integration.
pub fn sea_header(sea: &SeaState, grid: &FrequencyGrid, hours: f64) -> Vec<String> {
    let (lo, hi) = grid.range();
    vec![
        format!("sea: {}", sea.spectrum().describe()),
        match sea.spreading() {
            None => "long-crested".to_string(),
            Some(s) => format!("short-crested: cos^{} spreading over {} directions (weights sum to 1)", s.n(), sea.directions()),
        },
        format!(
            "omega range {lo}:{hi} rad/s ({} Simpson intervals); relative velocity and slamming depend on the upper limit",
            grid.omega().len() - 1
        ),
        format!("exposure {hours} h: mpm = most probable largest (eq. 7.1, T_R = own zero-crossing period)"),
        "slamming (7.2, V_cr = 0.093 sqrt(gL)) and green_water (7.3): probability per relative-motion cycle and rate per hour".to_string(),
        "vbm_hog_surrogate / vbm_sag_surrogate: SURROGATE split by IACS UR S11 ratio, not the JM2002 correction".to_string(),
    ]
}

/// Appends stats rows to a table whose first columns are `prefix`.
pub fn push_stat_rows(t: &mut Table, ship: &Ship, rows: &[StatRow], prefix: &[Cell]) -> Result<()> {
    for r in rows {
        for v in [r.std, r.tz, r.mpm, r.probability, r.rate_per_hour]
            .into_iter()
            .flatten()
        {
            ensure!(v.is_finite(), "non-finite statistic for {}", r.kind.name());
        }
        let mut cells = prefix.to_vec();
        cells.extend([
            r.kind.name().into(),
            point_name(ship, r.point).into(),
            r.std.into(),
            r.tz.into(),
            r.mpm.into(),
            r.probability.into(),
            r.rate_per_hour.into(),
            r.kind.unit().into(),
        ]);
        t.rows.push(cells);
    }
    Ok(())
}

/// What the `msi` rows are, for headers.
pub const MSI_NOTE: &str =
    "msi: motion sickness incidence over the exposure (McCauley et al. 1976), fraction 0-1 in \
probability; acceleration measure = mean absolute 0.798 std, frequency = sqrt(m2/m0)/2pi";

/// The header line naming the response model, and describing the roll model and its damping
/// (with the ship's validity warnings).
pub fn roll_header(ship: &Ship) -> String {
    let r = &ship.roll();
    let model = searisk::seakeeping::ResponseModel::new(ship);
    let gm = format!(
        "GM_T {:.3} m ({})",
        ship.gm_t(),
        if ship.gm_from_hull() {
            "KM - KG from the hull"
        } else {
            "given"
        }
    );
    let default = if r.damping_given { "" } else { " (default)" };
    let roll = match &model {
        searisk::seakeeping::ResponseModel::Strip(s) => format!(
            "roll: strip theory, coupled sway-roll-yaw about G, {gm}, potential damping of the strips plus viscous {}",
            match (r.method, s.viscous_law()) {
                (searisk::ship::RollDampingMethod::Ikeda, Some(law)) => format!(
                    "by {} at the strips' omega_phi {:.3} rad/s and {} deg per speed, no fraction of critical (friction, lift and linear bilge keel added linearly; eddy and bilge-keel B2 linearised per sea state, at {} deg in RAOs; see `searisk roll-damping --model strip`)",
                    law.method.name(),
                    law.omega,
                    law.amplitude.to_degrees(),
                    law.amplitude.to_degrees()
                ),
                (searisk::ship::RollDampingMethod::Ikeda, None) => {
                    format!("{} of the strips' critical damping: Ikeda's components could not be evaluated (see `searisk roll-damping`)", r.damping_fraction)
                }
                (searisk::ship::RollDampingMethod::Fraction, _) => {
                    format!("{} of the strips' critical damping{default}", r.damping_fraction)
                }
            },
        ),
        _ => {
            let m = ship.roll_model();
            format!(
                "roll: decoupled closed form (R1-R9), {gm}, natural period {:.2} s ({}), viscous damping {}; \
                 lateral_acceleration = (g + (z - KG + T) omega_e^2) roll about the CoG: sway and yaw neglected",
                m.natural_period(),
                match (r.natural_period.is_some(), model.kind()) {
                    (true, _) => "given",
                    (false, searisk::ship::ModelKind::Refined) => {
                        "A44 = 0.014 rho L B^4 before the refined model's factor on it, which varies with speed and heading"
                    }
                    _ => "A44 = 0.014 rho L B^4",
                },
                match m.viscous() {
                    searisk::seakeeping::roll::Viscous::Ikeda(law) => format!(
                        "by {} at omega_phi and {} deg per speed (friction, lift and linear bilge keel added linearly; eddy and \
                         bilge-keel B2 linearised per sea state, at {} deg in RAOs; see `searisk roll-damping`)",
                        law.method.name(),
                        law.amplitude.to_degrees(),
                        law.amplitude.to_degrees()
                    ),
                    _ => format!("{} of critical{default}", r.damping_fraction),
                },
            )
        }
    };
    format!(
        "{}; {roll}{}{}",
        model.description(),
        if r.quadratic_damping > 0.0 {
            format!(
                ", quadratic {} kN.m.s2 linearised per sea state",
                r.quadratic_damping / 1000.0
            )
        } else {
            String::new()
        },
        ship.warnings()
            .iter()
            .map(|w| format!(" | warning: {w}"))
            .collect::<String>()
    )
}

/// Whether a stats row is a given kind at a given point.
pub fn is(r: &StatRow, kind: RowKind, point: Option<PointId>) -> bool {
    r.kind == kind && r.point == point
}
/// The `zones.csv` table (`hs_over_lambda,lambda_over_l,fn,heading_deg,zone`, fixed names that
/// scripts rely on; docs/dynamic-stability.md), shared with `surf-riding-map`.
/// A case whose run failed is written with zone `failed` (its error goes to
/// [`failures_table`]).
pub(crate) fn zones_table(
    extra: &[String],
    rows: impl Iterator<Item = (f64, f64, f64, f64, Option<Zone>)>,
) -> Table {
    let mut t = Table::new(
        header(extra),
        &[
            "hs_over_lambda",
            "lambda_over_l",
            "fn",
            "heading_deg",
            "zone",
        ],
    );
    for (s, r, f, h, z) in rows {
        t.rows.push(vec![
            s.into(),
            r.into(),
            f.into(),
            h.into(),
            z.map_or("failed", |z| z.name()).into(),
        ]);
    }
    t
}

/// `failures.csv` of a map: the cases whose run failed and why
/// (`hs_over_lambda,lambda_over_l,fn,heading_deg,error`); a failed case is recorded, the map
/// goes on (docs/decisions.md#d-io-2).
pub(crate) fn failures_table(
    extra: &[String],
    rows: impl Iterator<Item = (f64, f64, f64, f64, String)>,
) -> Table {
    let mut t = Table::new(
        header(extra),
        &[
            "hs_over_lambda",
            "lambda_over_l",
            "fn",
            "heading_deg",
            "error",
        ],
    );
    for (s, r, f, h, e) in rows {
        t.rows
            .push(vec![s.into(), r.into(), f.into(), h.into(), e.into()]);
    }
    t
}
