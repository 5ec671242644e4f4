//! The `ship`, `spectrum`, `rao` and `stats` subcommands: thin adapters from arguments to the
//! library and back to tables.

use anyhow::{ensure, Result};
use searisk::seakeeping::{FrequencyResponse, Position, ResponseId, ResponseModel};
use searisk::statistics::events::slamming_threshold_velocity;
use searisk::statistics::summary::RowKind;
use searisk::statistics::{summarize, FrequencyGrid, SeaState, ShortTerm, StatRow};
use searisk::units::ms_to_knots;
use searisk::Ship;

use crate::inputs;
use crate::output::{header, Cell, Table};
use crate::{RaoArgs, ShipArgs, SpectrumArgs, StatsArgs};

/// The `point` column: the point's name, or `-`.
pub fn point_name(ship: &Ship, point: Option<usize>) -> String {
    point.map_or_else(|| "-".to_string(), |i| ship.points[i].name.clone())
}

/// `searisk ship FILE`.
pub fn ship(a: &ShipArgs) -> Result<String> {
    let s = inputs::load_ship(&a.file)?;
    let mut t = Table::new(
        header(&[format!("ship: {} (file {})", s.name, a.file.display())]),
        &["item", "value", "unit", "note"],
    );
    let mut row = |item: &str, v: f64, unit: &str, note: &str| {
        t.rows
            .push(vec![item.into(), v.into(), unit.into(), note.into()])
    };
    row("lpp", s.lpp, "m", "length between perpendiculars");
    row("breadth_waterline", s.breadth, "m", "B0");
    row("draught", s.draught, "m", "T");
    row("displacement", s.displacement / 1000.0, "t", "Delta");
    row("volume", s.volume(), "m3", "nabla = Delta/rho");
    row(
        "block_coefficient",
        s.block_coefficient,
        "-",
        "C_B = nabla/(L B0 T)",
    );
    row(
        "waterplane_coefficient",
        s.waterplane_coefficient,
        "-",
        "C_wp",
    );
    row(
        "breadth_draught_ratio",
        s.breadth_draught_ratio(),
        "-",
        "B0/T",
    );
    row(
        "box_breadth",
        s.block_coefficient * s.breadth,
        "m",
        "B = C_B B0 in heave and pitch (JMO 2004)",
    );
    row("kg", s.kg, "m", "KG");
    row("gm_t", s.gm_t, "m", "GM_T");
    row(
        "radius_gyration_pitch",
        s.radius_gyration_pitch,
        "m",
        "k_yy",
    );
    row("radius_gyration_roll", s.radius_gyration_roll, "m", "k_xx");
    row("water_density", s.rho, "kg/m3", "rho");
    row(
        "heave_pitch_natural_frequency",
        (s.g / (2.0 * s.draught)).sqrt(),
        "rad/s",
        "sqrt(g/2T), eq. 1.13",
    );
    let roll = s.roll_model();
    row(
        "roll_breadth_draught_ratio",
        s.waterplane_coefficient * s.breadth / s.draught,
        "-",
        "C_wp B0/T; the b44 fit holds for 3-6 (R7)",
    );
    row(
        "roll_natural_period",
        roll.natural_period(),
        "s",
        if s.roll.natural_period.is_some() {
            "given in [roll]"
        } else {
            "2 pi sqrt((I4 + A44)/C44), A44 = 0.014 rho L (C_wp B0)^4 (R4)"
        },
    );
    row(
        "roll_damping_fraction",
        s.roll.damping_fraction,
        "-",
        if s.roll.damping_given {
            "viscous share of critical, given"
        } else {
            "viscous share of critical, default (R9)"
        },
    );
    row(
        "roll_critical_damping",
        roll.critical_damping(),
        "N.m.s/rad",
        "2 sqrt(C44 (I4 + A44))",
    );
    row(
        "slamming_threshold_velocity",
        slamming_threshold_velocity(s.lpp, s.g),
        "m/s",
        "V_cr = 0.093 sqrt(gL)",
    );
    for (name, v) in [
        ("service_speed", s.service_speed),
        ("max_speed", s.max_speed),
    ] {
        if let Some(v) = v {
            row(
                name,
                ms_to_knots(v),
                "kn",
                &format!("Fn = {:.4}", s.froude(v)),
            );
        }
    }
    for p in &s.points {
        let mut note = format!("x {} y {} z {} m", p.x, p.y, p.z);
        if let Some(f) = p.freeboard {
            note += &format!(", freeboard {f} m");
        }
        if let Some(d) = p.local_draught {
            note += &format!(", local draught {d} m");
        }
        t.rows.push(vec![
            format!("point {}", p.name).into(),
            Cell::Empty,
            "".into(),
            note.into(),
        ]);
    }
    t.render(a.format)
}

/// `searisk spectrum`.
pub fn spectrum(a: &SpectrumArgs) -> Result<String> {
    let s = inputs::spectrum(a.kind, a.hs, inputs::period(&a.period), a.gamma)?;
    let omegas = a.omega.values();
    let dens: Vec<f64> = omegas.iter().map(|&w| s.density(w)).collect();
    // Trapezoid moments on the printed grid, for the header.
    let mom = |n: i32| -> f64 {
        omegas
            .windows(2)
            .zip(dens.windows(2))
            .map(|(w, d)| 0.5 * (w[1] - w[0]) * (w[0].powi(n) * d[0] + w[1].powi(n) * d[1]))
            .sum()
    };
    let (m0, m1, m2) = (mom(0), mom(1), mom(2));
    let pi2 = 2.0 * std::f64::consts::PI;
    let mut extra = vec![format!(
        "spectrum: {}; peak period Tp = {:.4} s",
        s.describe(),
        s.peak_period()
    )];
    if m0 > 0.0 && m1 > 0.0 {
        extra.push(format!(
            "on this grid (trapezoid): m0 = {m0:.6} m2, Hm0 = 4 sqrt(m0) = {:.4} m, T1 = {:.4} s, Tz = {:.4} s",
            4.0 * m0.sqrt(),
            pi2 * m0 / m1,
            pi2 * (m0 / m2).sqrt()
        ));
    }
    let mut t = Table::new(header(&extra), &["omega_rad_s", "s_m2s_rad"]);
    for (w, d) in omegas.iter().zip(&dens) {
        t.rows.push(vec![(*w).into(), (*d).into()]);
    }
    t.render(a.format)
}

/// `searisk rao`.
pub fn rao(a: &RaoArgs) -> Result<String> {
    let c = &a.condition;
    let ship = inputs::load_ship_with_roll(&c.ship, c.roll.roll_damping_fraction)?;
    let v = inputs::speed(&ship, c.speed_kn)?;
    let beta = inputs::heading(c.heading_deg)?;
    let points = inputs::point_indices(&ship, &c.points)?;
    let responses = ResponseId::standard_set(&points);
    let model = ResponseModel::new(&ship);
    let omegas = a.omega.values();
    let extra = [
        format!("ship: {}; speed {} kn (Fn {:.4}); heading {} deg", ship.name, c.speed_kn, ship.froude(v), c.heading_deg),
        "vbm: amplitude of eq. 3.1 with quasi-static phase (0 = hogging in phase with the wave at amidships)".to_string(),
        "omega_e_rad_s is signed (negative: following seas faster than the waves); phases refer to |omega_e|".to_string(),
        roll_header(&ship),
    ];
    let mut t = Table::new(header(&extra), &RAO_COLUMNS);
    let table: Vec<_> = omegas.iter().map(|&w| model.evaluate(w, v, beta)).collect();
    for r in &responses {
        let pos = r.position(&ship);
        for fr in &table {
            t.rows.push(rao_cells(&ship, r, &pos, fr)?);
        }
    }
    t.render(a.format)
}

/// Column names of `rao` output (after any prefix).
pub const RAO_COLUMNS: [&str; 7] = [
    "omega_rad_s",
    "omega_e_rad_s",
    "quantity",
    "point",
    "amplitude",
    "phase_deg",
    "unit",
];

/// The `rao` columns from `omega_rad_s` on for one response at one frequency at the
/// response's position. Fails on a non-finite value rather than printing NaN.
pub fn rao_cells(
    ship: &Ship,
    r: &ResponseId,
    pos: &Position,
    fr: &FrequencyResponse,
) -> Result<Vec<Cell>> {
    let z = fr.value(r.quantity, pos);
    ensure!(
        z.re.is_finite() && z.im.is_finite(),
        "non-finite {} at omega {}",
        r.quantity.name(),
        fr.kin.omega
    );
    let phase = if z.norm() > 0.0 {
        z.arg().to_degrees()
    } else {
        0.0
    };
    Ok(vec![
        fr.kin.omega.into(),
        fr.kin.omega_e.into(),
        r.quantity.name().into(),
        point_name(ship, r.point).into(),
        z.norm().into(),
        phase.into(),
        r.quantity.rao_unit().into(),
    ])
}

/// The header lines describing a sea state and the integration.
pub fn sea_header(sea: &SeaState, grid: &FrequencyGrid, hours: f64) -> Vec<String> {
    let (lo, hi) = grid.range();
    vec![
        format!("sea: {}", sea.spectrum.describe()),
        match sea.spreading {
            None => "long-crested".to_string(),
            Some(s) => format!("short-crested: cos^{} spreading over {} directions (weights sum to 1)", s.n(), sea.directions),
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

/// Stats column names after any prefix.
pub const STATS_COLUMNS: [&str; 8] = [
    "quantity",
    "point",
    "std",
    "tz_s",
    "mpm",
    "probability",
    "rate_per_hour",
    "unit",
];

/// `searisk stats`.
pub fn stats(a: &StatsArgs) -> Result<String> {
    let c = &a.condition;
    let ship = inputs::load_ship_with_roll(&c.ship, c.roll.roll_damping_fraction)?;
    let v = inputs::speed(&ship, c.speed_kn)?;
    let beta = inputs::heading(c.heading_deg)?;
    let points = inputs::point_indices(&ship, &c.points)?;
    let exposure = inputs::exposure(a.hours)?;
    let sea = inputs::sea_state(&a.sea)?;
    let grid = FrequencyGrid::simpson(
        a.omega_range.lo,
        a.omega_range.hi,
        searisk::statistics::quadrature::DEFAULT_INTERVALS,
    )?;
    let mut extra = vec![format!(
        "ship: {}; speed {} kn (Fn {:.4}); heading {} deg",
        ship.name,
        c.speed_kn,
        ship.froude(v),
        c.heading_deg
    )];
    extra.extend(sea_header(&sea, &grid, a.hours));
    extra.push(roll_header(&ship));
    extra.push(MSI_NOTE.to_string());
    let st = ShortTerm::new(&ship, &sea, grid, ResponseId::standard_set(&points))?;
    if ship.roll.quadratic_damping > 0.0 {
        let x = st.equivalent_roll_damping(v, beta);
        extra.push(format!(
            "roll quadratic damping linearised in this sea: B_eq - B_1 = sqrt(8/pi) B_2 std(roll rate) = {x:.6e} N.m.s/rad \
             ({:.4} of critical)",
            x / ship.roll_model().critical_damping()
        ));
    }
    let moments = st.moments(v, beta);
    let rows = summarize(&ship, st.responses(), &moments, exposure)?;
    let mut t = Table::new(header(&extra), &STATS_COLUMNS);
    push_stat_rows(&mut t, &ship, &rows, &[])?;
    t.render(a.format)
}

/// What the `msi` rows are, for headers.
pub const MSI_NOTE: &str =
    "msi: motion sickness incidence over the exposure (McCauley et al. 1976), fraction 0-1 in \
probability; acceleration measure = mean absolute 0.798 std, frequency = sqrt(m2/m0)/2pi";

/// The header line describing the roll model and its damping.
pub fn roll_header(ship: &Ship) -> String {
    let m = ship.roll_model();
    let r = &ship.roll;
    format!(
        "roll: decoupled closed form (R1-R9), natural period {:.2} s ({}), viscous damping {} of critical{}{}; \
         lateral_acceleration = (g + (z - KG + T) omega_e^2) roll about the CoG: sway and yaw neglected",
        m.natural_period(),
        if r.natural_period.is_some() { "given" } else { "A44 = 0.014 rho L B^4" },
        r.damping_fraction,
        if r.damping_given { "" } else { " (default)" },
        if r.quadratic_damping > 0.0 {
            format!(", quadratic {} kN.m.s2 linearised per sea state", r.quadratic_damping / 1000.0)
        } else {
            String::new()
        }
    )
}

/// Whether a stats row is a given kind at a given point.
pub fn is(r: &StatRow, kind: RowKind, point: Option<usize>) -> bool {
    r.kind == kind && r.point == point
}
