//! `searisk surf-riding-map`: where a ship surf-rides in following seas (χ = 0), by
//! simulation of the ramped surge equation over H/λ × Fn at one λ/L, with the Melnikov
//! threshold overlaid. The columns are those of `broach-map`.

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use searisk::broaching::surf_riding::{melnikov_threshold, surge_force_amplitude};
use searisk::broaching::surge_map::{surf_riding_map_each, MapCase, MapSetup, RunTiming, Zone};

use crate::args::Linspace;
use crate::commands::common::{failures_table, zones_table};
use crate::io::{write_files, Format};
use crate::plot::{self, Series};
use crate::progress;

/// Arguments of `searisk surf-riding-map`.
#[derive(Args, Debug)]
pub struct SurfMapArgs {
    /// Ship file with [hull] and [propulsion].
    #[arg(long, value_name = "FILE")]
    pub ship: PathBuf,
    /// Wave length over ship length λ/L.
    #[arg(long, value_name = "R", default_value_t = 1.5)]
    pub lambda_over_l: f64,
    /// Wave steepness grid H/λ, A:B:N.
    #[arg(long, value_name = "A:B:N", default_value = "0.01:0.15:15")]
    pub steepness: Linspace,
    /// Nominal Froude number grid, A:B:N.
    #[arg(long, value_name = "A:B:N", default_value = "0.15:0.6:19")]
    pub fn_range: Linspace,
    /// Output folder for zones.csv and zones.svg.
    #[arg(long, value_name = "DIR", default_value = "searisk-out")]
    pub out: PathBuf,
}

/// `searisk surf-riding-map`.
pub fn run(a: &SurfMapArgs) -> Result<String> {
    let ship = crate::inputs::load_ship(&a.ship)?;
    let Some(model) = ship.surge_model()? else {
        bail!(
            "{}: the map needs a [propulsion] table (docs/ship-file.md)",
            a.ship.display()
        );
    };
    let r = searisk::error::require_in("--lambda-over-l", a.lambda_over_l, 0.2, 10.0, false, "")?;
    let hull = crate::commands::hull::load_hull(&ship, &a.ship)?;
    let l = ship.lpp();
    let force = |lam: f64, h: f64| surge_force_amplitude(&hull, ship.rho(), ship.g(), lam, h);
    let (ss, fs) = (a.steepness.values(), a.fn_range.values());
    if ss.iter().any(|s| *s <= 0.0 || *s > 0.2) || fs.iter().any(|f| *f <= 0.0 || *f > 1.0) {
        bail!("--steepness must lie in (0, 0.2] and --fn-range in (0, 1]");
    }
    let cases: Vec<MapCase> = ss
        .iter()
        .flat_map(|&s| {
            fs.iter().map(move |&f| MapCase {
                steepness: s,
                lambda_over_l: r,
                froude: f,
            })
        })
        .collect();
    let bar = progress::bar(cases.len() as u64, "surf-riding map runs");
    let timing = RunTiming::default();
    let setup = MapSetup {
        model: &model,
        length: l,
        g: ship.g(),
        timing: &timing,
    };
    let results = surf_riding_map_each(&setup, &cases, &force, &|d, _| bar.set_position(d as u64));
    bar.finish_and_clear();
    let zones: Vec<Option<Zone>> = results.iter().map(|z| z.as_ref().ok().copied()).collect();
    let extra = [
        format!("ship: {}; surf-riding by simulation of the ramped surge equation, heading 0 (waves from dead astern)", ship.name()),
        "zone: none or surf-riding (surge only; broaching and capsize: searisk broach-map)".into(),
        "columns as broach-map: hs_over_lambda = H/lambda, fn = nominal calm-water Froude number".into(),
    ];
    let t = zones_table(
        &extra,
        cases
            .iter()
            .zip(&zones)
            .map(|(c, z)| (c.steepness, r, c.froude, 0.0, *z)),
    );
    let failures = failures_table(
        &extra,
        cases.iter().zip(&results).filter_map(|(c, z)| {
            z.as_ref()
                .err()
                .map(|e| (c.steepness, r, c.froude, 0.0, e.to_string()))
        }),
    );
    let cells: Vec<(f64, f64, usize)> = cases
        .iter()
        .zip(&zones)
        .filter_map(|(c, z)| z.map(|z| (c.froude, c.steepness, usize::from(z == Zone::SurfRiding))))
        .collect();
    let melnikov: Vec<(f64, f64)> = ss
        .iter()
        .map(|&s| {
            let lam = r * l;
            Ok((
                melnikov_threshold(&model, force(lam, s * lam)?, lam, l, ship.g())?.froude,
                s,
            ))
        })
        .collect::<Result<_>>()?;
    let svg = plot::zone_map(
        &format!("{}: surf-riding in following seas, λ/L = {r}", ship.name()),
        ("nominal Froude number", "wave steepness H/λ"),
        &cells,
        (a.fn_range.step(), a.steepness.step()),
        &["none", "surf-riding"],
        &[Series {
            label: "Melnikov Fn_cr".into(),
            points: melnikov,
        }],
    )?;
    let surf = zones
        .iter()
        .filter(|z| **z == Some(Zone::SurfRiding))
        .count();
    let mut out = format!("{surf} of {} runs surf-ride (λ/L = {r})\n", zones.len());
    let mut files = vec![("zones.csv", t.csv()?), ("zones.svg", svg)];
    if !failures.rows.is_empty() {
        out += &format!(
            "{} runs failed and are recorded in failures.csv (zone `failed` in zones.csv)\n",
            failures.rows.len()
        );
        files.push(("failures.csv", failures.csv()?));
    }
    write_files(&a.out, &files, out, Format::Table)
}
