//! `searisk broach-map`: zones of a broaching model over H/λ × λ/L × Fn × heading, in
//! parallel with a progress bar, as `zones.csv`, `boundaries.csv` and one SVG map per (λ/L,
//! heading); and the broaching lines of `searisk assess`.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

use searisk::broaching::broach_map::{
    boundary, broach_map_each, scan_to_zone, zone_counts, BroachCase,
};
use searisk::broaching::events::Zone;
use searisk::broaching::four_dof::{Outcome, RunOptions, Vessel};
use searisk::broaching::surf_riding::{melnikov_threshold, surge_force_amplitude};
use searisk::error::require_in;
use searisk::hull::Hull;
use searisk::ship::Ship;

use crate::args::Linspace;
use crate::commands::broach::{coefficient_note, load, wave, Loaded, ModelArgs};
use crate::commands::common::{failures_table, zones_table};
use crate::io::{header, write_files, Format, Table};
use crate::plot::{self, Series};
use crate::progress;

/// Arguments of `searisk broach-map`.
#[derive(Args, Debug)]
pub struct BroachMapArgs {
    /// Ship file with [hull] and [propulsion].
    #[arg(long, value_name = "FILE")]
    pub ship: PathBuf,
    /// Wave steepness grid H/λ, A:B:N.
    #[arg(long, value_name = "A:B:N", default_value = "0.02:0.14:13")]
    pub hs_over_lambda: Linspace,
    /// Nominal Froude number grid, A:B:N.
    #[arg(long = "fn", value_name = "A:B:N", default_value = "0.1:0.6:26")]
    pub froude: Linspace,
    /// Wave length over ship length, comma-separated.
    #[arg(long, value_name = "R,…", value_delimiter = ',', default_value = "1.5")]
    pub lambda_over_l: Vec<f64>,
    /// Commanded headings [deg], comma-separated (0 = waves from dead astern).
    #[arg(
        long,
        value_name = "DEG,…",
        value_delimiter = ',',
        default_value = "0,10,20,30"
    )]
    pub heading_deg: Vec<f64>,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Output folder for zones.csv, boundaries.csv and the maps.
    #[arg(long, value_name = "DIR", default_value = "searisk-out")]
    pub out: PathBuf,
}

/// `searisk broach-map`.
pub fn run(a: &BroachMapArgs) -> Result<String> {
    let l = load(&a.ship)?;
    let (opts, rule) = a.model.options(0.5)?;
    let (ss, fs) = (a.hs_over_lambda.values(), a.froude.values());
    for &s in &ss {
        wave(&l.ship, s, 1.0)?;
    }
    for &f in &fs {
        require_in("--fn", f, 0.0, 1.5, true, "(0 to 1.5)")?;
    }
    for &r in &a.lambda_over_l {
        wave(&l.ship, 0.05, r)?;
    }
    for &h in &a.heading_deg {
        require_in("--heading-deg", h, -180.0, 180.0, false, "deg")?;
    }
    let mut cases = Vec::new();
    for &r in &a.lambda_over_l {
        for &h in &a.heading_deg {
            for &s in &ss {
                for &f in &fs {
                    cases.push(BroachCase {
                        steepness: s,
                        lambda_over_l: r,
                        froude: f,
                        heading: h.to_radians(),
                    });
                }
            }
        }
    }
    let bar = progress::bar(cases.len() as u64, "broach map runs");
    let results = broach_map_each(&l.vessel, &cases, &|w| rule.apply(opts, w), &|d, _| {
        bar.set_position(d as u64)
    });
    bar.finish_and_clear();
    // A failed case is recorded (zone `failed`, failures.csv); maps and boundaries use the rest.
    let (ok_cases, outcomes): (Vec<BroachCase>, Vec<Outcome>) = cases
        .iter()
        .zip(&results)
        .filter_map(|(c, o)| o.as_ref().ok().map(|o| (*c, o.clone())))
        .unzip();
    let extra = [
        format!("ship: {}; broaching model {}; {}", l.ship.name(), opts.model.name(), coefficient_note(&l)),
        "heading_deg: commanded, 0 = waves from dead astern; fn: nominal calm-water Froude number".into(),
        format!(
            "runs of {} s, wave ramped in over {} s; broaching beyond {} deg with the steering saturated",
            opts.timing.duration, opts.timing.ramp, a.model.broach_deg
        ),
    ];
    let zones = zones_table(
        &extra,
        cases.iter().zip(&results).map(|(c, o)| {
            (
                c.steepness,
                c.lambda_over_l,
                c.froude,
                c.heading.to_degrees(),
                o.as_ref().ok().map(|o| o.zone),
            )
        }),
    );
    let failures = failures_table(
        &extra,
        cases.iter().zip(&results).filter_map(|(c, o)| {
            o.as_ref().err().map(|e| {
                (
                    c.steepness,
                    c.lambda_over_l,
                    c.froude,
                    c.heading.to_degrees(),
                    e.to_string(),
                )
            })
        }),
    );
    let bounds = boundaries_table(&ok_cases, &outcomes, &extra);
    let mut files = vec![
        ("zones.csv".to_string(), zones.csv()?),
        ("boundaries.csv".to_string(), bounds.csv()?),
    ];
    for &r in &a.lambda_over_l {
        for &h in &a.heading_deg {
            let name = format!("zones_lambda_over_l_{r}_heading_{h}.svg");
            files.push((
                name,
                map_svg(
                    &l,
                    &ok_cases,
                    &outcomes,
                    (r, h),
                    (&a.froude, &a.hs_over_lambda),
                )?,
            ));
        }
    }
    let n = zone_counts(&outcomes);
    let summary = Zone::ALL
        .iter()
        .map(|z| format!("{} {}", n[*z as usize], z.name()))
        .collect::<Vec<_>>()
        .join(", ");
    let mut text = format!("{} runs: {summary}\n", cases.len());
    if !failures.rows.is_empty() {
        text += &format!(
            "{} runs failed and are recorded in failures.csv (zone `failed` in zones.csv)\n",
            failures.rows.len()
        );
        files.push(("failures.csv".to_string(), failures.csv()?));
    }
    let refs: Vec<(&str, String)> = files.iter().map(|(n, t)| (n.as_str(), t.clone())).collect();
    write_files(&a.out, &refs, text, Format::Table)
}

fn boundaries_table(cases: &[BroachCase], outcomes: &[Outcome], extra: &[String]) -> Table {
    let mut t = Table::new(
        header(&[
            extra.to_vec(),
            vec!["each column: the lowest Fn of the grid in that zone or a worse one (empty: none)".into()],
        ]
        .concat()),
        &[
            "hs_over_lambda",
            "lambda_over_l",
            "heading_deg",
            "surf_riding_fn",
            "broaching_fn",
            "capsize_fn",
        ],
    );
    let [surf, broach, capsize] =
        [Zone::SurfRiding, Zone::Broaching, Zone::Capsize].map(|z| boundary(cases, outcomes, z));
    let cell = |v: Option<f64>| v.map_or(crate::io::Cell::Empty, Into::into);
    for ((a, b), c) in surf.iter().zip(&broach).zip(&capsize) {
        t.rows.push(vec![
            a.0.into(),
            a.1.into(),
            a.2.to_degrees().into(),
            cell(a.3),
            cell(b.3),
            cell(c.3),
        ]);
    }
    t
}

fn map_svg(
    l: &Loaded,
    cases: &[BroachCase],
    outcomes: &[Outcome],
    (r, h): (f64, f64),
    (fgrid, sgrid): (&Linspace, &Linspace),
) -> Result<String> {
    let cells: Vec<(f64, f64, usize)> = cases
        .iter()
        .zip(outcomes)
        .filter(|(c, _)| c.lambda_over_l == r && c.heading == h.to_radians())
        .map(|(c, o)| (c.froude, c.steepness, o.zone as usize))
        .collect();
    let lam = r * l.ship.lpp();
    let melnikov: Vec<(f64, f64)> = sgrid
        .values()
        .iter()
        .map(|&s| {
            let f = surge_force_amplitude(&l.hull, l.ship.rho(), l.ship.g(), lam, s * lam)?;
            Ok((
                melnikov_threshold(&l.vessel.surge, f, lam, l.ship.lpp(), l.ship.g())?.froude,
                s,
            ))
        })
        .collect::<Result<_>>()?;
    let names: Vec<&str> = Zone::ALL.iter().map(Zone::name).collect();
    let here: Vec<(BroachCase, Outcome)> = cases
        .iter()
        .zip(outcomes)
        .filter(|(c, _)| c.lambda_over_l == r && c.heading == h.to_radians())
        .map(|(c, o)| (*c, o.clone()))
        .collect();
    let (hc, ho): (Vec<BroachCase>, Vec<Outcome>) = here.into_iter().unzip();
    let mut lines = vec![Series {
        label: "Melnikov Fn_cr (surge only, χ = 0)".into(),
        points: melnikov,
    }];
    let broaching: Vec<(f64, f64)> = boundary(&hc, &ho, Zone::Broaching)
        .iter()
        .filter_map(|b| b.3.map(|f| (f, b.0)))
        .collect();
    if !broaching.is_empty() {
        lines.push(Series {
            label: "lowest Fn of broaching or capsize".into(),
            points: broaching,
        });
    }
    plot::zone_map(
        &format!(
            "{}: λ/L = {r}, heading {h}° from dead astern",
            l.ship.name()
        ),
        ("nominal Froude number", "wave steepness H/λ"),
        &cells,
        (fgrid.step(), sgrid.step()),
        &names,
        &lines,
    )
}

/// The broaching lines of `searisk assess`: the 4-DOF model in a regular wave of λ/L = 1.5 and
/// H/λ = 1/20 at 10°, 20° and 30° from dead astern, on a Fn grid of 0.05 from 0.2 up to the
/// first broaching (or capsize), and at the service speed. Nothing when the ship has no [hull]
/// or [propulsion] (the SGISC lines say so): `hull` is the ship's hull when it has both
/// ([`assess_hull`]).
pub fn assess_lines(ship: &Ship, hull: Option<&Hull>) -> Result<Vec<String>> {
    let Some(hull) = hull else {
        return Ok(Vec::new());
    };
    let vessel = Vessel::new(ship, hull)?;
    let (r, s) = (1.5, 1.0 / 20.0);
    let service = ship.service_speed().map(|v| ship.froude(v));
    let froudes: Vec<f64> = (0..=10).map(|i| 0.2 + 0.05 * i as f64).collect();
    // The ship file keeps the service speed at Fn ≤ 1 (searisk::ship::MAX_FROUDE).
    let extra: Vec<f64> = service.filter(|f| *f <= 1.5).into_iter().collect();
    let headings = [10.0, 20.0, 30.0];
    let waves: Vec<(f64, f64, f64)> = headings
        .iter()
        .map(|h: &f64| (s, r, h.to_radians()))
        .collect();
    // Only the runs the line reports: Fn upwards to the first broaching (or capsize), and the
    // service speed.
    let scans = scan_to_zone(&vessel, &waves, &froudes, Zone::Broaching, &extra, &|_| {
        RunOptions::default()
    })?;
    let mut parts = Vec::new();
    for (scan, h) in scans.iter().zip(&headings) {
        let lowest = froudes
            .iter()
            .zip(&scan.ascending)
            .find(|(_, o)| o.zone >= Zone::Broaching)
            .map_or("none up to Fn 0.7".to_string(), |(f, o)| {
                format!("{} from Fn {f:.2}", o.zone.name())
            });
        let at_service = scan.extra.first().map_or(String::new(), |o| {
            format!(", {} at service speed", o.zone.name())
        });
        parts.push(format!("{h} deg: {lowest}{at_service}"));
    }
    Ok(vec![
        format!(
            "  4-DOF broaching model (lambda/L {r}, H/lambda 1/20, 300 s runs): {}",
            parts.join("; ")
        ),
        format!(
            "  broaching coefficients {}; maps: searisk broach-map --ship FILE",
            if vessel.estimated {
                "ESTIMATED from main particulars (Clarke et al. 1983)"
            } else {
                "from the ship file"
            }
        ),
    ])
}

/// The hull of the `assess` lines (SGISC, broaching, risk), loaded once: `None` when the ship
/// has no [hull] or no [propulsion] (the lines then need none).
pub fn assess_hull(ship: &Ship, ship_path: &std::path::Path) -> Result<Option<Hull>> {
    match (&ship.hull(), &ship.propulsion_table()) {
        (Some(_), Some(_)) => Ok(Some(crate::commands::hull::load_hull(ship, ship_path)?)),
        _ => Ok(None),
    }
}
