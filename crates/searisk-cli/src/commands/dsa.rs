//! `searisk dsa broaching`: direct stability assessment of loss of control in one irregular sea
//! state — surf-riding, broaching and capsize per hour from simulated realisations, with exact
//! 95 % intervals and, where an event is not seen, its upper bound and a labelled extrapolation
//! (searisk::broaching::dsa; docs/dynamic-stability.md, "Irregular seas"). Heading as `broach`:
//! 0° = waves from dead astern, positive turning the bow to port.

use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, Subcommand, ValueEnum};
use searisk::broaching::dsa::{
    assess, definitions, Condition, DsaOptions, DsaResult, DIRECT, METHOD,
};
use searisk::error::require_in;
use searisk::units::knots_to_ms;
use searisk::waves::Spreading;

use crate::io::{header, Table};

/// `searisk dsa` subcommands.
#[derive(Subcommand, Debug)]
pub enum DsaCommand {
    /// Hazardous surf-riding, broaching, stability failure and capsize rates per hour in an
    /// irregular sea (4-DOF model; split-time method for stability failure and capsize).
    #[command(name = "broaching", allow_negative_numbers = true)]
    Broaching(BroachingArgs),
}

/// Output formats of `dsa broaching`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DsaFormat {
    /// Aligned columns.
    Table,
    /// One JSON object.
    Json,
}

/// Arguments of `searisk dsa broaching`.
#[derive(Args, Debug)]
pub struct BroachingArgs {
    /// Ship file with [hull] and [propulsion].
    #[arg(long, value_name = "FILE")]
    pub ship: PathBuf,
    /// Calm-water speed [kn].
    #[arg(long, value_name = "V")]
    pub speed_kn: f64,
    /// Commanded heading from the mean wave direction [deg]: 0 = waves from dead astern.
    #[arg(long, value_name = "C")]
    pub heading_deg: f64,
    /// Significant wave height [m].
    #[arg(long, value_name = "H")]
    pub hs: f64,
    /// Peak period [s].
    #[arg(long, value_name = "T")]
    pub tp: f64,
    /// JONSWAP peak enhancement γ.
    #[arg(long, value_name = "G", default_value_t = 3.3)]
    pub gamma: f64,
    /// cosⁿ spreading exponent (even, 2–100); omit for a long-crested sea.
    #[arg(long, value_name = "N")]
    pub spreading_n: Option<i64>,
    /// Simulated hours (counted time; each realisation's 60 s ramp comes on top).
    #[arg(long, value_name = "H", default_value_t = 1.0)]
    pub hours: f64,
    /// Seed of the random seas.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Wave components per realisation.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub components: usize,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: DsaFormat,
}

/// `searisk dsa …`.
pub fn run(c: &DsaCommand) -> Result<String> {
    match c {
        DsaCommand::Broaching(a) => broaching(a),
    }
}

fn broaching(a: &BroachingArgs) -> Result<String> {
    let speed = require_in("--speed-kn", a.speed_kn, 0.0, 70.0, false, "kn (0 to 70)")?;
    let heading = require_in("--heading-deg", a.heading_deg, -180.0, 180.0, false, "deg")?;
    let hs = require_in("--hs", a.hs, 0.0, 30.0, true, "m (0 to 30)")?;
    let tp = require_in("--tp", a.tp, 1.0, 30.0, false, "s (1 to 30)")?;
    let hours = require_in("--hours", a.hours, 1e-3, 1e4, false, "h (0.001 to 10 000)")?;
    if !(1..=5000).contains(&a.components) {
        anyhow::bail!("--components {}: allowed 1 to 5000", a.components);
    }
    let spreading = a.spreading_n.map(Spreading::cos_n).transpose()?;
    let l = crate::commands::broach::load(&a.ship)?;
    // The models' range (issue 25, item 8): the ship file's speeds stop at Fn 1
    // (searisk::ship::MAX_FROUDE); 70 kn on a 51 m hull is Fn 1.6.
    let froude = knots_to_ms(speed) / (l.vessel.gravity() * l.vessel.length).sqrt();
    if froude > searisk::ship::MAX_FROUDE {
        anyhow::bail!(
            "--speed-kn {speed}: Fn {froude:.3} is beyond the models' range (allowed: Fn at most \
             {}, {:.1} kn for this ship)",
            searisk::ship::MAX_FROUDE,
            searisk::units::ms_to_knots(
                searisk::ship::MAX_FROUDE * (l.vessel.gravity() * l.vessel.length).sqrt()
            )
        );
    }
    let gz = l.vessel.effective_wave_gz()?;
    let cond = Condition {
        hs,
        tp,
        gamma: a.gamma,
        spreading,
        speed: knots_to_ms(speed),
        heading: heading.to_radians(),
    };
    let opts = DsaOptions {
        hours,
        seed: a.seed,
        components: a.components,
        ..DsaOptions::default()
    };
    let total = (hours * 3600.0 / opts.realisation_s).ceil().max(1.0) as u64;
    let bar = crate::progress::bar(total, "dsa realisations");
    let r = assess(&l.vessel, &gz, &cond, &opts, &|done, _| {
        bar.set_position(done as u64)
    })?;
    bar.finish_and_clear();
    let defs = definitions(&l.vessel, &opts);
    let captures = searisk::broaching::dsa::captures_per_hour(&l.vessel, &cond, &opts)?;
    match a.format {
        DsaFormat::Json => json(&l.ship, &r, captures, &defs, a),
        DsaFormat::Table => table(&l.ship, &r, captures, &defs, a),
    }
}

/// `captures`: the hazardous captures an hour by the encounter integral.
fn json(
    ship: &searisk::Ship,
    r: &DsaResult,
    captures: f64,
    defs: &[String],
    a: &BroachingArgs,
) -> Result<String> {
    let events: Vec<serde_json::Value> = r
        .events
        .iter()
        .zip(defs)
        .map(|(e, d)| {
            let upper = (e.count == 0 && e.method == DIRECT).then_some(e.ci95_per_hour[1]);
            let split = e.split_time.as_ref().map(|st| {
                serde_json::json!({
                    "rate_per_hour": st.rate_per_hour(),
                    "ci95_per_hour": st.ci95_per_hour().ok(),
                    "excursion": st.excursion.name(),
                    "level_deg": st.level.to_degrees(),
                    "upcrossings": st.crossings,
                    "continued": st.critical.len(),
                    "continued_failing": st.failing,
                    "roll_rate_sigma_deg_s": st.sigma.to_degrees(),
                    "roll_rate_sigma_dof": st.sigma_dof,
                    "record_roll_rate_sigma_deg_s": st.record_sigma.0.to_degrees(),
                    "roll_rate_sigma_ci95_deg_s": st.sigma_ci95().ok().map(|c| c.map(f64::to_degrees)),
                    "mean_probability_per_upcrossing": st.mean_probability(),
                })
            });
            serde_json::json!({
                "name": e.name,
                "count": e.count,
                "rate_per_hour": e.rate_per_hour,
                "ci95_per_hour": e.ci95_per_hour,
                "method": e.method,
                "direct": {
                    "rate_per_hour": e.direct_per_hour[0],
                    "ci95_per_hour": [e.direct_per_hour[1], e.direct_per_hour[2]],
                },
                "split_time": split,
                "upper_bound_per_hour": upper,
                "extrapolated": e.extrapolated.map(|x| serde_json::json!({
                    "rate_per_hour": x.rate,
                    "label": "extrapolated, not observed",
                    "method": x.method,
                    "variable": e.extrapolated_from,
                    "threshold": x.threshold,
                    "exceedances": x.exceedances,
                    "gpd_scale": x.scale,
                    "gpd_shape": x.shape,
                })),
                "definition": d,
            })
        })
        .collect();
    let v = serde_json::json!({
        "ship": ship.name(),
        "speed_kn": a.speed_kn,
        "heading_deg": a.heading_deg,
        "heading_convention": "0 deg = waves from dead astern, positive = bow to port",
        "hs_m": r.condition.hs,
        "tp_s": r.condition.tp,
        "gamma": r.condition.gamma,
        "spreading_n": a.spreading_n,
        "events": events,
        "simulated_hours": r.simulated_hours,
        "realisations": r.realisations,
        "components": r.components,
        "seed": r.seed,
        "max_roll_deg": r.max_roll.to_degrees(),
        "max_heading_deviation_deg": r.max_heading_deviation.to_degrees(),
        "capsize_angle_deg": r.capsize_angle.to_degrees(),
        "stability_failure_angle_deg": r.failure_angle.to_degrees(),
        "max_lateral_acceleration_m_s2": r.max_lateral_acceleration,
        "captures_per_hour_encounter_integral": captures,
        "method": METHOD,
    });
    Ok(format!("{}\n", serde_json::to_string_pretty(&v)?))
}

fn table(
    ship: &searisk::Ship,
    r: &DsaResult,
    captures: f64,
    defs: &[String],
    a: &BroachingArgs,
) -> Result<String> {
    let sea = match a.spreading_n {
        Some(n) => format!("short-crested, cos^{n} spreading"),
        None => "long-crested".into(),
    };
    let mut lines = vec![
        format!(
            "ship: {}; {} kn at heading {} deg (0 = waves from dead astern, + = bow to port)",
            ship.name(),
            a.speed_kn,
            a.heading_deg
        ),
        format!(
            "sea: JONSWAP Hs {} m, Tp {} s, gamma {}, {sea}",
            r.condition.hs, r.condition.tp, r.condition.gamma
        ),
        format!(
            "simulated {:.3} h in {} realisations of {} components, seed {}",
            r.simulated_hours, r.realisations, r.components, r.seed
        ),
        format!("method: {METHOD}"),
    ];
    lines.extend(defs.iter().map(|d| format!("event {d}")));
    lines.push(
        "method direct: count / simulated hours with the exact 95 % interval (where no event is seen, ci95 high is the upper bound; `extrapolated` is an estimate, not an observation); split-time: upcrossings of the intermediate level x P(failure | upcrossing) by perturbed runs, Fay & Feuer 95 % interval"
            .into(),
    );
    let mut t = Table::new(
        header(&lines),
        &[
            "event",
            "method",
            "count",
            "rate_per_hour",
            "ci95_low_per_hour",
            "ci95_high_per_hour",
            "level_deg",
            "upcrossings",
            "extrapolated_per_hour",
            "extrapolated_from",
        ],
    );
    for e in &r.events {
        let level = e
            .split_time
            .as_ref()
            .map_or(crate::io::Cell::Empty, |s| s.level.to_degrees().into());
        let ups = e
            .split_time
            .as_ref()
            .map_or(crate::io::Cell::Empty, |s| (s.crossings as f64).into());
        t.rows.push(vec![
            e.name.into(),
            e.method.into(),
            (e.count as f64).into(),
            e.rate_per_hour.into(),
            e.ci95_per_hour[0].into(),
            e.ci95_per_hour[1].into(),
            level,
            ups,
            e.extrapolated
                .map_or(crate::io::Cell::Empty, |x| x.rate.into()),
            if e.extrapolated.is_some() {
                e.extrapolated_from.into()
            } else {
                crate::io::Cell::Empty
            },
        ]);
    }
    let mut out = t.render(crate::io::Format::Table)?;
    out.push_str(&format!(
        "largest roll {:.1} deg (stability failure at {:.1} deg, capsize at {:.1} deg), largest lateral specific force {:.2} m/s2, largest heading deviation {:.1} deg\n",
        r.max_roll.to_degrees(),
        r.failure_angle.to_degrees(),
        r.capsize_angle.to_degrees(),
        r.max_lateral_acceleration,
        r.max_heading_deviation.to_degrees()
    ));
    out.push_str(&format!(
        "hazardous captures by the encounter integral (Longuet-Higgins waves above the capture floor, no sampling error): {captures:.4e}/h\n"
    ));
    Ok(out)
}
