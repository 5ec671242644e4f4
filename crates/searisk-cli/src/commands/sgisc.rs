//! `searisk sgisc surf-riding`: the IMO second-generation surf-riding/broaching check, Level 1
//! and Level 2, for a ship file with `[hull]` and `[propulsion]`.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use searisk::broaching::sgisc::{critical_grid, grid, level2_on_grid, Band, R_SR};
use searisk::broaching::surf_riding::{
    level1_vulnerable, melnikov_threshold, surge_force_amplitude, surge_force_on_stations,
    wave_blocking_threshold,
};

use searisk::waves::scatter::{builtin, builtin_description, Scatter};

use crate::io::{header, write_atomic, Format, Table};

/// The scatter diagram of Level 2 when `--scatter` is not given: the IACS Rec. 34 North Atlantic
/// table, the one IMO MSC.1/Circ.1652 prescribes.
pub const DEFAULT_SCATTER: &str = "iacs-north-atlantic";

/// `searisk sgisc` subcommands.
#[derive(Subcommand, Debug)]
pub enum SgiscCommand {
    /// Surf-riding/broaching (IMO MSC.1/Circ.1652 [to verify]): Level 1 and Level 2.
    #[command(name = "surf-riding", allow_negative_numbers = true)]
    SurfRiding(SurfRidingArgs),
}

/// Arguments of `searisk sgisc surf-riding`.
#[derive(Args, Debug)]
pub struct SurfRidingArgs {
    /// Ship file with [hull] and [propulsion] (Level 2).
    #[arg(long, value_name = "FILE")]
    pub ship: PathBuf,
    /// Speed [kn]; default the ship file's service_speed_kn.
    #[arg(long, value_name = "V")]
    pub speed_kn: Option<f64>,
    /// Scatter table CSV `hs_m,tz_s,probability` for Level 2 (default: the built-in IACS Rec. 34
    /// North Atlantic table of MSC.1/Circ.1652, `searisk scatter --builtin iacs-north-atlantic`).
    #[arg(long, value_name = "FILE")]
    pub scatter: Option<PathBuf>,
    /// Output folder for fn_cr.csv (the critical Froude number on the Level 2 grid).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// `searisk sgisc …`.
pub fn run(c: &SgiscCommand) -> Result<String> {
    match c {
        SgiscCommand::SurfRiding(a) => surf_riding(a),
    }
}

fn surf_riding(a: &SurfRidingArgs) -> Result<String> {
    let ship = crate::inputs::load_ship(&a.ship)?;
    let v = match (a.speed_kn, ship.service_speed()) {
        (Some(kn), _) => crate::inputs::speed(&ship, kn)?,
        (None, Some(v)) => v,
        (None, None) => bail!("give --speed-kn or service_speed_kn in the ship file"),
    };
    let l = ship.lpp();
    let froude = ship.froude(v);
    let vulnerable = level1_vulnerable(l, froude);
    // Level 2 needs the hull, the surge model and a scatter table (the IACS North Atlantic
    // table unless --scatter is given), read and validated before anything is computed.
    let sea: Scatter = match &a.scatter {
        Some(p) => crate::io::scatter::read_scatter(p)?,
        None => builtin(DEFAULT_SCATTER)?.clone(),
    };
    let scatter_name = scatter_label(&sea);
    let mut reason = None;
    let mut result = None;
    match (&ship.hull(), &ship.surge_model()?) {
        (None, _) => reason = Some("no [hull] table in the ship file".to_string()),
        (_, None) => reason = Some("no [propulsion] table in the ship file".to_string()),
        (Some(_), Some(model)) => {
            let hull = crate::commands::hull::load_hull(&ship, &a.ship)?;
            let stations = hull.station_data();
            let critical = |r: f64, s: f64| -> searisk::Result<Band> {
                let lambda = r * l;
                let f =
                    surge_force_on_stations(&stations, ship.rho(), ship.g(), lambda, s * lambda)?;
                Ok(Band {
                    fn_cr: melnikov_threshold(model, f, lambda, l, ship.g())?.froude,
                    fn_wb: wave_blocking_threshold(model, f, lambda, l, ship.g())?.froude,
                })
            };
            let fn_cr = critical_grid(critical)?;
            if let Some(dir) = &a.out {
                let (rs, ss, _, _) = grid();
                let mut t = Table::new(
                    header(&[
                        "captured when fn_cr < Fn < fn_wb (wave blocking above fn_wb)".into(),
                    ]),
                    &["lambda_over_l", "h_over_lambda", "fn_cr", "fn_wb"],
                );
                for (i, r) in rs.iter().enumerate() {
                    for (j, s) in ss.iter().enumerate() {
                        t.rows.push(vec![
                            (*r).into(),
                            (*s).into(),
                            fn_cr[i][j].fn_cr.into(),
                            fn_cr[i][j].fn_wb.into(),
                        ]);
                    }
                }
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating {}", dir.display()))?;
                write_atomic(&dir.join("fn_cr.csv"), t.csv()?.as_bytes())?;
            }
            result = Some(level2_on_grid(froude, l, ship.g(), &sea, fn_cr)?);
        }
    }
    let json = SurfRidingJson {
        ship: ship.name(),
        speed_kn: searisk::units::ms_to_knots(v),
        level1: Level1Json {
            vulnerable,
            froude,
            length_m: l,
            rule: "not vulnerable if L > 200 m or Fn <= 0.3",
        },
        level2: Level2Json {
            c: result.as_ref().map(|r| r.c),
            c_two_sided: result.as_ref().map(|r| r.c_two_sided),
            pass: result.as_ref().map(|r| r.pass),
            r_sr: R_SR,
            evaluated: result.is_some(),
            scatter: sea.source(),
            scatter_description: &scatter_name,
            note: reason.as_deref(),
            method:
                "c: the Circular's C2 = 1 when Fn > Fn_cr (Melnikov threshold, Sakai & Umeda), \
                     the verdict; c_two_sided: C2 = 1 only when Fn_cr < Fn < Fn_wb (wave \
                     blocking, Maki et al. 2014); r 1-3, s 0.03-0.15 cell mid-points; \
                     Longuet-Higgins weights, nu 0.425; R_SR is a screening level for the \
                     long-term probability per wave, not an event rate",
        },
    };
    if a.format == Format::Json {
        return Ok(format!("{}\n", serde_json::to_string_pretty(&json)?));
    }
    let mut t = Table::new(
        header(&[
            format!("ship: {}; IMO SGISC surf-riding/broaching", ship.name()),
            format!("Level 2 scatter: {scatter_name}"),
        ]),
        &["level", "quantity", "value", "verdict"],
    );
    t.rows.push(vec![
        "1".into(),
        "fn".into(),
        froude.into(),
        if vulnerable {
            "vulnerable"
        } else {
            "not vulnerable"
        }
        .into(),
    ]);
    match &result {
        Some(r) => t.rows.push(vec![
            "2".into(),
            "c".into(),
            r.c.into(),
            if r.pass {
                "pass (C <= 0.005)"
            } else {
                "fail (C > 0.005)"
            }
            .into(),
        ]),
        None => t.rows.push(vec![
            "2".into(),
            "c".into(),
            None::<f64>.into(),
            reason.clone().unwrap_or_default().into(),
        ]),
    }
    match &result {
        Some(r) => t.rows.push(vec![
            "2".into(),
            "c_two_sided".into(),
            r.c_two_sided.into(),
            "capture band Fn_cr < Fn < Fn_wb (information)".into(),
        ]),
        None => t.rows.push(vec![
            "2".into(),
            "c_two_sided".into(),
            None::<f64>.into(),
            reason.unwrap_or_default().into(),
        ]),
    }
    t.render(a.format)
}

/// The JSON of `searisk sgisc surf-riding` (derived, so its keys are fixed by the types).
#[derive(serde::Serialize)]
struct SurfRidingJson<'a> {
    ship: &'a str,
    speed_kn: f64,
    level1: Level1Json,
    level2: Level2Json<'a>,
}

/// Level 1 (MSC.1/Circ.1652): vulnerable when L ≤ 200 m and Fn > 0.3.
#[derive(serde::Serialize)]
struct Level1Json {
    vulnerable: bool,
    #[serde(rename = "fn")]
    froude: f64,
    length_m: f64,
    rule: &'static str,
}

/// Level 2: the long-term probability C of surf-riding and its verdict.
#[derive(serde::Serialize)]
struct Level2Json<'a> {
    /// The Circular's C (one-sided, Fn > Fn_cr); `pass` is on it.
    c: Option<f64>,
    /// C counted only in the capture band Fn_cr < Fn < Fn_wb.
    c_two_sided: Option<f64>,
    pass: Option<bool>,
    r_sr: f64,
    evaluated: bool,
    scatter: &'a str,
    scatter_description: &'a str,
    note: Option<&'a str>,
    method: &'static str,
}

/// The scatter diagram in words: a built-in's name and provenance, or the file.
fn scatter_label(sea: &Scatter) -> String {
    match sea
        .source()
        .strip_prefix("builtin:")
        .and_then(|n| builtin_description(n).map(|d| (n, d)))
    {
        Some((n, d)) => format!("builtin:{n} ({d})"),
        None => format!("{} (from --scatter)", sea.source()),
    }
}

/// Lines for `assess`: Level 1 at the service speed and the Melnikov critical speeds in waves
/// of steepness 1/20 over λ/L = 1…3, when the ship has a hull and a surge model (`hull`: see
/// [`crate::commands::broach_map::assess_hull`]).
pub fn assess_lines(
    ship: &searisk::Ship,
    hull: Option<&searisk::hull::Hull>,
) -> Result<Vec<String>> {
    let mut lines =
        vec!["surf-riding/broaching (IMO SGISC, docs/dynamic-stability.md):".to_string()];
    let Some(v) = ship.service_speed() else {
        lines.push("  no service_speed_kn in the ship file".into());
        return Ok(lines);
    };
    let froude = ship.froude(v);
    lines.push(format!(
        "  Level 1 at {:.1} kn: Fn {froude:.3} -> {}",
        searisk::units::ms_to_knots(v),
        if level1_vulnerable(ship.lpp(), froude) {
            "vulnerable (Fn > 0.3, L <= 200 m)"
        } else {
            "not vulnerable"
        }
    ));
    let (Some(model), Some(hull)) = (&ship.surge_model()?, hull) else {
        lines.push("  Level 2 needs [hull] and [propulsion] in the ship file".into());
        return Ok(lines);
    };
    let mut parts = Vec::new();
    for r in [1.0, 1.5, 2.0, 3.0] {
        let lambda = r * ship.lpp();
        let f = surge_force_amplitude(hull, ship.rho(), ship.g(), lambda, lambda / 20.0)?;
        let c = melnikov_threshold(model, f, lambda, ship.lpp(), ship.g())?;
        let wb = wave_blocking_threshold(model, f, lambda, ship.lpp(), ship.g())?;
        parts.push(format!(
            "lambda/L {r}: {:.1}-{:.1} kn (Fn {:.3}-{:.3})",
            searisk::units::ms_to_knots(c.speed),
            searisk::units::ms_to_knots(wb.speed),
            c.froude,
            wb.froude
        ));
    }
    lines.push(format!(
        "  surf-riding possible between (H/lambda 1/20, Melnikov; above: wave blocking): {}",
        parts.join("; ")
    ));
    lines.push(
        "  propulsion coefficients of the built-in ship are ESTIMATED; Level 2 C on the IACS North \
         Atlantic table: searisk sgisc surf-riding (--scatter FILE for another climate)"
            .into(),
    );
    Ok(lines)
}
