//! `searisk risk` (event frequencies, the FSA risk table and the cost breakdown of a ship on an
//! operational profile) and `searisk scatter` (the built-in wave climates).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use searisk::broaching::four_dof::Vessel;
use searisk::broaching::sgisc::LocalWaveWeights;
use searisk::hull::Hull;
use searisk::risk::assessment::{assess, RiskReport};
use searisk::risk::bending::iacs_wave_moment;
use searisk::risk::longterm::{
    local_wave_weights, long_term, surf_riding_grid, LongTerm, LossModels, LossOfControl, Options,
    Policy,
};
use searisk::risk::longterm::{LossCondition, LossTable};
use searisk::risk::loss_of_control::table::build as build_loss_table;
use searisk::risk::profile::Profile;
use searisk::statistics::FrequencyGrid;
use searisk::Ship;

use crate::io::{header, write_files, Cell, Format, Table};

/// The example profile of the built-in ship, for `assess`.
pub const IRISH_SEA_TOML: &str = include_str!("../../../../profiles/irish-sea.toml");
const IRISH_SEA_SCATTER: &str = include_str!("../../../../profiles/irish-sea-scatter.csv");

/// Arguments of `searisk risk`.
#[derive(Args, Debug)]
pub struct RiskArgs {
    /// Ship file (default: the built-in SuperSeaCat 3).
    #[arg(long, value_name = "FILE")]
    pub ship: Option<PathBuf>,
    /// Operational profile (TOML; see docs/risk.md).
    #[arg(long, value_name = "FILE")]
    pub profile: PathBuf,
    /// Output folder for risk.csv, costs.csv, vbm_long_term.csv/.svg and risk_matrix.svg.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Recompute the loss-of-control table (`loss_of_control = "dsa"`) instead of taking the
    /// cached one.
    #[arg(long)]
    pub refresh_cache: bool,
}

/// How the loss-of-control table of `loss_of_control = "dsa"` is obtained.
#[derive(Debug, Clone, Copy, Default)]
pub struct LossRun {
    /// Show a progress bar while it is computed.
    pub progress: bool,
    /// Recompute it even where the cache has it.
    pub refresh: bool,
    /// Only a cached table: fail with [`NotCached`] rather than compute one.
    pub cached_only: bool,
}

/// The error of a [`LossRun::cached_only`] run that found no cached table.
#[derive(Debug)]
pub struct NotCached;

impl std::fmt::Display for NotCached {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("no cached loss-of-control table")
    }
}

impl std::error::Error for NotCached {}

/// Parses a profile; scatter files are read relative to `dir`. `builtin:irish-sea` is the
/// example climate shipped with the tool (profiles/irish-sea-scatter.csv, compiled in), and is
/// also used for a missing `irish-sea-scatter.csv`, so that the example profile runs from any
/// folder.
pub fn load_profile(text: &str, dir: &Path) -> Result<Profile> {
    Ok(Profile::from_toml(text, |name| {
        let path = dir.join(name);
        if name == "builtin:irish-sea" || (name == "irish-sea-scatter.csv" && !path.exists()) {
            return crate::io::scatter::parse_scatter(IRISH_SEA_SCATTER, "builtin:irish-sea")
                .map_err(|e| searisk::Error::parse(format!("{e:#}")));
        }
        if let Some(b) = name.strip_prefix("builtin:") {
            return searisk::waves::scatter::builtin(b).cloned();
        }
        crate::io::scatter::read_scatter(&path).map_err(|e| searisk::Error::parse(format!("{e:#}")))
    })?)
}

/// The frequency grid of the long-term sums: the default range with 200 Simpson intervals. On
/// the example profile every event frequency is within 0.5 % of the 800-interval result (the
/// sum over many sea states smooths the integrand), at a quarter of the cost.
pub fn risk_grid() -> FrequencyGrid {
    let (lo, hi) = searisk::statistics::quadrature::DEFAULT_OMEGA_RANGE;
    FrequencyGrid::simpson(lo, hi, 200).expect("valid grid") // invariant: fixed valid range
}

/// The long-term result and the risk report of a ship on a profile.
pub fn evaluate(
    ship: &Ship,
    ship_path: Option<&Path>,
    profile: &Profile,
    run: LossRun,
) -> Result<(LongTerm, RiskReport, f64)> {
    evaluate_with(ship, ship_path, profile, None, run)
}

/// The local-wave weights of a profile's sea states for ship length L (shared by a sweep's
/// variants of that length).
pub fn profile_weights(profile: &Profile, length: f64, g: f64) -> Result<LocalWaveWeights> {
    Ok(local_wave_weights(&profile.legs, length, g, profile.gamma)?)
}

/// As [`evaluate`], with local-wave weights computed beforehand.
pub fn evaluate_with(
    ship: &Ship,
    ship_path: Option<&Path>,
    profile: &Profile,
    weights: Option<&LocalWaveWeights>,
    run: LossRun,
) -> Result<(LongTerm, RiskReport, f64)> {
    let set = crate::inputs::criteria_set(&profile.criteria, ship.lpp())?;
    let hull = match (
        &ship.hull(),
        &ship.propulsion_table(),
        profile.loss_of_control,
    ) {
        (_, _, LossOfControl::Off) | (None, ..) | (_, None, _) => None,
        _ => Some(crate::commands::hull::load_hull(
            ship,
            ship_path.unwrap_or(Path::new(".")),
        )?),
    };
    evaluate_on(ship, &set, hull.as_ref(), profile, weights, run)
}

/// As [`evaluate_with`], with the criteria set resolved and the hull loaded (needed for the
/// loss-of-control events when the ship has [propulsion]).
fn evaluate_on(
    ship: &Ship,
    set: &searisk::criteria::sets::CriteriaSet,
    hull: Option<&Hull>,
    profile: &Profile,
    weights: Option<&LocalWaveWeights>,
    run: LossRun,
) -> Result<(LongTerm, RiskReport, f64)> {
    let hull = match profile.loss_of_control {
        LossOfControl::Off => None,
        _ => hull.filter(|_| ship.propulsion_table().is_some()),
    };
    let bands = match (hull, profile.loss_of_control) {
        (_, LossOfControl::Dsa) | (None, _) => None,
        (Some(h), _) => surf_riding_grid(ship, h)?,
    };
    let vessel = match (hull, profile.loss_of_control) {
        (Some(h), LossOfControl::FourDof | LossOfControl::Dsa) => Some(Vessel::new(ship, h)?),
        _ => None,
    };
    let vbm_limit = profile.vbm_limit.unwrap_or_else(|| {
        let (hog, sag) = iacs_wave_moment(
            ship.lpp(),
            ship.breadth_moulded().unwrap_or(ship.breadth()),
            ship.block_coefficient(),
        );
        hog.abs().min(sag.abs())
    });
    let opts = Options {
        gamma: profile.gamma,
        spreading: profile.spreading,
        grid: risk_grid(),
        vbm_limit,
        loss_of_control: profile.loss_of_control,
        max_hs: profile.max_hs,
    };
    let models = LossModels {
        bands: bands.as_deref(),
        vessel: vessel.as_ref(),
        weights,
    };
    let mut lt = long_term(ship, set, &profile.legs, &profile.policy, &opts, &models)?;
    if let (LossOfControl::Dsa, Some(v), Some(h)) = (profile.loss_of_control, &vessel, hull) {
        let table = loss_table(ship, h, v, profile, &lt.loss_conditions, run)?;
        lt.add_loss_of_control(&table)?;
    }
    let report = assess(ship, profile, &lt)?;
    Ok((lt, report, vbm_limit))
}

/// The direct-simulation loss-of-control table of the profile's conditions: from the cache
/// when it holds one for this ship, hull, conditions and settings (and `run.refresh` is off),
/// else computed (with a progress bar when asked) and cached.
fn loss_table(
    ship: &Ship,
    hull: &Hull,
    vessel: &Vessel,
    profile: &Profile,
    conditions: &[LossCondition],
    run: LossRun,
) -> Result<LossTable> {
    #[derive(serde::Serialize)]
    struct Inputs<'a> {
        ship: &'a Ship,
        hull: &'a Hull,
        conditions: &'a [LossCondition],
        settings: &'a searisk::risk::loss_of_control::table::TableSettings,
        simulation: searisk::broaching::dsa::DsaOptions,
        revision: u32,
    }
    let key_for = |settings: &searisk::risk::loss_of_control::table::TableSettings| {
        crate::cache::fingerprint(
            "loss-of-control",
            &Inputs {
                ship,
                hull,
                conditions,
                settings,
                simulation: searisk::broaching::dsa::DsaOptions::default(),
                revision: searisk::broaching::dsa::REVISION,
            },
        )
    };
    let key = key_for(&profile.dsa)?;
    if !run.refresh {
        if let Some(t) = crate::cache::load::<LossTable>("loss-of-control", &key) {
            // The cache is input too (issue 25, D14): a table that cannot have been built is
            // recomputed, with a note.
            match t.validate() {
                Ok(()) if t.covers(conditions) && t.settings == profile.dsa => return Ok(t),
                Ok(()) => {}
                Err(e) => {
                    eprintln!("note: cached loss-of-control table refused ({e}); recomputing")
                }
            }
        }
    }
    if run.cached_only {
        return Err(NotCached.into());
    }
    let gz = vessel.effective_wave_gz()?;
    let bar = run.then_bar(conditions.len(), "loss-of-control table");
    let table = build_loss_table(vessel, &gz, conditions, &profile.dsa, &|done, _| {
        if let Some(b) = &bar {
            b.set_position(done as u64)
        }
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    crate::cache::store("loss-of-control", &key, &table);
    Ok(table)
}

impl LossRun {
    fn then_bar(&self, len: usize, what: &str) -> Option<indicatif::ProgressBar> {
        self.progress
            .then(|| crate::progress::bar(len as u64, what))
    }
}

/// Simulated hours of the quick loss-of-control table of `assess` (at least 0.02 h a
/// condition).
pub const ASSESS_DSA_HOURS: f64 = 8.0;

/// The heading grid [deg] of `assess`'s quick risk table.
pub const ASSESS_HEADING_STEP_DEG: f64 = 30.0;

/// The risk lines of `searisk assess`: the ship on the example Irish Sea climate and hours at
/// the ship's own service speed (the profile's 38 kn are the SuperSeaCat 3's), with the
/// loss-of-control events from a quick direct-simulation table ([`ASSESS_DSA_HOURS`] simulated
/// hours, cached; `searisk risk --profile profiles/irish-sea.toml` runs the profile's own
/// budget). A ship without
/// `service_speed_kn` gets one line saying why there is no risk summary. `hull`: see
/// [`crate::commands::broach_map::assess_hull`].
pub fn assess_lines(ship: &Ship, hull: Option<&Hull>) -> Result<(Vec<String>, Option<String>)> {
    let Some(service) = ship.service_speed() else {
        return Ok((
            vec![
                "risk: skipped, the ship file has no service_speed_kn (the example profile is \
                 run at the ship's own service speed; or run searisk risk with a profile of the \
                 ship's own)"
                    .to_string(),
            ],
            None,
        ));
    };
    let mut profile = load_profile(IRISH_SEA_TOML, Path::new("profiles"))?;
    // The profile's full table where `searisk risk` has cached it for these conditions, else
    // the quick table (cached too) on a coarser heading grid.
    let full = profile.dsa;
    for leg in &mut profile.legs {
        leg.speeds = vec![(service, 1.0)];
    }
    if let Policy::Reduce { min_speed, .. } = &mut profile.policy {
        *min_speed = min_speed.min(service);
    }
    let set = crate::inputs::criteria_set(&profile.criteria, ship.lpp())?;
    let cached = evaluate_on(
        ship,
        &set,
        hull,
        &profile,
        None,
        LossRun {
            progress: false,
            refresh: false,
            cached_only: true,
        },
    );
    let (lt, report, vbm_limit) = match cached {
        Err(e) if e.is::<NotCached>() => {
            profile.dsa.budget_hours = ASSESS_DSA_HOURS;
            profile.dsa.min_hours = 0.02;
            profile.dsa.refine_hours = 0.0;
            // The quick table's headings on a 30° grid (the profile's is 15°): half the
            // conditions, the weighted mean heading kept (`route::on_grid`).
            for leg in &mut profile.legs {
                let deg: Vec<(f64, f64)> = leg
                    .headings
                    .iter()
                    .map(|(b, w)| (b.to_degrees(), *w))
                    .collect();
                leg.headings = searisk::risk::route::on_grid(&deg, ASSESS_HEADING_STEP_DEG)
                    .into_iter()
                    .map(|(b, w)| (b.to_radians(), w))
                    .collect();
            }
            evaluate_on(
                ship,
                &set,
                hull,
                &profile,
                None,
                LossRun {
                    progress: true,
                    refresh: false,
                    cached_only: false,
                },
            )?
        }
        other => other?,
    };
    let mut v = vec![format!(
        "risk on the example profile's climate and hours at the ship's service speed {} kn ({}, {} \
         h/year; loss of control by direct simulation, {:.0} simulated hours{}):",
        crate::io::format_num(searisk::units::ms_to_knots(service)),
        profile.name,
        lt.hours_per_year,
        lt.loss_table_hours.unwrap_or(0.0),
        if profile.dsa == full {
            " from the profile's full table, cached by searisk risk".to_string()
        } else {
            format!(
                ", a quick table on a {ASSESS_HEADING_STEP_DEG:.0} deg heading grid; searisk risk \
                 --profile profiles/irish-sea.toml runs the profile's {} + {} h and assess then \
                 takes it",
                full.budget_hours, full.refine_hours
            )
        }
    )];
    for r in report
        .rows
        .iter()
        .filter(|r| r.event.per_year > 0.0 || r.event.ci95_per_year.is_some())
    {
        let ci = r.event.ci95_per_year.map_or(String::new(), |[lo, hi]| {
            let m = r.event.method.map_or(String::new(), |m| format!(", {m}"));
            format!(" (95 %: {lo:.2e}–{hi:.2e}{m})")
        });
        v.push(format!(
            "  {:<48} {:>11.4e}/year{ci}  {:<12} {}",
            r.event.name,
            r.event.per_year,
            r.severity.name(),
            risk_index_text(r)
        ));
    }
    v.extend(
        summary_lines(&lt, &report, vbm_limit)
            .into_iter()
            .map(|l| format!("  {l}")),
    );
    let matrix = matrix_svg(ship, &profile, &report)?;
    Ok((v, Some(matrix)))
}

/// "RI 7 (95 %: 6–8) ALARP", "RI 5–9 (unseen; 95 % interval)", "RI 7 ALARP" or "RI –" (no
/// severity): the same range as the JSON's `risk_index_range` and the matrix's bars.
pub fn risk_index_text(r: &searisk::risk::assessment::RiskRow) -> String {
    let band = |ri: u8| searisk::risk::matrix::Band::of(ri).name();
    match (r.risk_index, r.risk_index_range) {
        (Some(ri), Some([a, b])) if a != b => {
            format!(
                "RI {ri} (95 %: {a}–{b}, {}–{}) {}",
                band(a),
                band(b),
                band(ri)
            )
        }
        (Some(ri), _) => format!("RI {ri} {}", band(ri)),
        (None, Some([a, b])) => {
            format!("RI {a}–{b} (none seen; from the 95 % interval) {}", band(b))
        }
        (None, None) => "RI –".into(),
    }
}

fn num(v: Option<u8>) -> Cell {
    v.map_or(Cell::Empty, |x| (x as f64).into())
}

/// The JSON of `searisk risk`: the library's derived serialisations of the risk rows
/// (`RiskRow`: name, hazard, per_hour, per_year, severity, frequency_index, severity_index,
/// risk_index, band, risk_equivalent_fatalities_per_year, cost_per_event, cost_per_year) and of
/// the costs (`CostBreakdown`), so the keys are those of the library types wherever they appear.
#[derive(serde::Serialize)]
struct RiskJson<'a> {
    ship: &'a str,
    profile: &'a str,
    hours_per_year: f64,
    events: &'a [searisk::risk::assessment::RiskRow],
    costs: &'a searisk::risk::assessment::CostBreakdown,
    speed_reduction: SpeedReduction,
    vbm: VbmJson,
    failed_cells: &'a [searisk::risk::longterm::FailedCell],
}

/// Speed reduction of the policy over the profile.
#[derive(serde::Serialize)]
struct SpeedReduction {
    reduced_share: f64,
    delay_hours_per_year: f64,
    fuel_change: f64,
}

/// The bending-moment summary.
#[derive(serde::Serialize)]
struct VbmJson {
    limit_n_m: f64,
    #[serde(rename = "design_1e-8_n_m")]
    design_n_m: f64,
    cycles_per_year: f64,
}

/// `searisk risk`.
pub fn run(a: &RiskArgs) -> Result<String> {
    let mut ship = crate::inputs::load_ship_or_builtin(a.ship.as_deref(), None)?;
    let text = crate::io::read_text(&a.profile, "profile", crate::io::INPUT_FILE_LIMIT)?;
    let dir = a.profile.parent().unwrap_or(Path::new("."));
    let profile =
        load_profile(&text, dir).with_context(|| format!("in profile {}", a.profile.display()))?;
    crate::inputs::apply_model(&mut ship, profile.model)
        .with_context(|| format!("profile {}: model", a.profile.display()))?;
    let (lt, report, vbm_limit) = evaluate(
        &ship,
        a.ship.as_deref(),
        &profile,
        LossRun {
            progress: true,
            refresh: a.refresh_cache,
            cached_only: false,
        },
    )?;
    let extra = [
        format!("ship: {}; profile: {} ({} h/year)", ship.name(), profile.name, lt.hours_per_year),
        "per_hour: expected events per operating hour (criteria: probability of an hour above the limit); per_year over the profile".into(),
        "risk matrix: IMO FSA (MSC-MEPC.2/Circ.12) FI = log10(F/year) + 6, SI = log10(equivalent fatalities) + 3, RI = FI + SI; bands assumed (<= 5 broadly acceptable, 6-8 ALARP, >= 9 intolerable)".into(),
    ];
    // JSON prints the document (and, with --out, writes the files too: never ignores --out).
    let out = if a.format == Format::Json {
        json_report(&ship, &profile, &lt, &report, vbm_limit)?
    } else {
        let t = risk_table(&report, &extra);
        let mut out = t.render(a.format)?;
        out.push_str(&summary_lines(&lt, &report, vbm_limit).join("\n"));
        out.push('\n');
        out
    };
    match &a.out {
        None => Ok(out),
        Some(dir) => {
            let files = files(&ship, &profile, &lt, &report, &extra)?;
            let refs: Vec<(&str, String)> =
                files.iter().map(|(n, t)| (n.as_str(), t.clone())).collect();
            write_files(dir, &refs, out, a.format)
        }
    }
}

/// The `risk --format json` document (fixed keys; docs/risk.md), also what the Python package's
/// `searisk.risk` reads.
pub fn json_report(
    ship: &Ship,
    profile: &Profile,
    lt: &LongTerm,
    report: &RiskReport,
    vbm_limit: f64,
) -> Result<String> {
    let j = RiskJson {
        ship: ship.name(),
        profile: &profile.name,
        hours_per_year: lt.hours_per_year,
        events: &report.rows,
        costs: &report.costs,
        speed_reduction: SpeedReduction {
            reduced_share: lt.reduced_share,
            delay_hours_per_year: lt.delay_hours_per_year,
            fuel_change: lt.fuel_change,
        },
        failed_cells: &lt.failed_cells,
        vbm: VbmJson {
            limit_n_m: vbm_limit,
            design_n_m: lt.vbm_design,
            cycles_per_year: lt.vbm_cycles_per_year,
        },
    };
    Ok(format!("{}\n", serde_json::to_string_pretty(&j)?))
}

fn risk_table(report: &RiskReport, extra: &[String]) -> Table {
    let mut t = Table::new(
        header(extra),
        &[
            "event",
            "hazard",
            "per_hour",
            "per_year",
            "severity",
            "fi",
            "si",
            "ri",
            "band",
            "risk_eqf_per_year",
            "cost_per_year",
        ],
    );
    for r in &report.rows {
        t.rows.push(vec![
            r.event.name.clone().into(),
            r.event.hazard.name().into(),
            r.event.per_hour.into(),
            r.event.per_year.into(),
            r.severity.name().into(),
            num(r.frequency_index),
            num(r.severity.index()),
            num(r.risk_index),
            r.band.map_or(Cell::Empty, |b| b.name().into()),
            r.risk.into(),
            r.cost_per_year.into(),
        ]);
    }
    t
}

/// The summary lines under the table (and in `assess`).
pub fn summary_lines(lt: &LongTerm, report: &RiskReport, vbm_limit: f64) -> Vec<String> {
    let c = &report.costs;
    // The highest point RI (else the highest upper end of a range); ties broken by the expected
    // harm, equivalent fatalities a year.
    let key =
        |r: &&searisk::risk::assessment::RiskRow| r.risk_index.or(r.risk_index_range.map(|x| x[1]));
    let worst = report
        .rows
        .iter()
        .filter(|r| key(r).is_some())
        .max_by(|a, b| key(a).cmp(&key(b)).then(a.risk.total_cmp(&b.risk)));
    let mut v = Vec::new();
    if let Some(first) = lt.failed_cells.first() {
        let hours: f64 = lt.failed_cells.iter().map(|c| c.hours_per_year).sum();
        v.push(format!(
            "{} scatter cells ({:.1} h/year) could not be evaluated and are left out of the sums \
             (JSON: failed_cells); the first, Hs {} m Tz {} s on {}: {}",
            lt.failed_cells.len(),
            hours,
            first.hs,
            first.tz,
            first.leg,
            first.error
        ));
    }
    if lt.cancelled_hours_per_year > 0.0 {
        v.push(format!(
            "{:.0} h/year above the operating limit are cancelled sailings: {:.1} sailings/year, \
             costed per sailing ({:.4e}/year)",
            lt.cancelled_hours_per_year, c.cancelled_sailings_per_year, c.cancellations
        ));
    }
    if lt.guidance_share > 0.0 {
        v.push(format!(
            "MSC.1/Circ.1228 guidance (slowed or turned in following seas) {:.1} % of the time",
            100.0 * lt.guidance_share
        ));
    }
    v.extend([
        format!(
            "speed reduced or course turned {:.1} % of the time: {:.0} h/year of delay, fuel {:+.1} %",
            100.0 * lt.reduced_share,
            lt.delay_hours_per_year,
            100.0 * lt.fuel_change
        ),
        format!(
            "VBM: limit {:.4} MN·m exceeded {:.3e} times/year; long-term value at 1e-8 per cycle {:.4} MN·m ({:.3e} cycles/year)",
            vbm_limit / 1e6,
            report
                .rows
                .iter()
                .find(|r| r.event.name == "vbm_exceedance")
                .map_or(0.0, |r| r.event.per_year),
            lt.vbm_design / 1e6,
            lt.vbm_cycles_per_year
        ),
        format!(
            "expected cost per year: {:.4e} (events {:.4e}, delay {:.4e}{}, cancelled sailings {:.4e}, fuel {:.4e}, building annuity {:.4e} on {:.0} t of structure)",
            c.total_per_year,
            c.events,
            c.delay,
            match (c.delay_operator, c.delay_passenger_time) {
                (Some(o), Some(p)) => format!(" = operator {o:.4e} + passengers' time {p:.4e}"),
                _ => String::new(),
            },
            c.cancellations,
            c.fuel,
            c.building,
            c.structural_weight_t
        ),
    ]);
    if let Some(w) = worst {
        v.push(format!(
            "highest risk index: {} ({}; ties broken by expected harm, {:.3e} equivalent fatalities/year)",
            w.event.name,
            risk_index_text(w),
            w.risk
        ));
    }
    v
}

/// The risk matrix figure of a report, with the intervals of the simulated events.
fn matrix_svg(ship: &Ship, profile: &Profile, report: &RiskReport) -> Result<String> {
    let points: Vec<crate::plot::RiskPoint> = report
        .rows
        .iter()
        .filter_map(|r| {
            let si = r.severity.index()?;
            (r.frequency_index.is_some() || r.event.ci95_per_year.is_some()).then(|| {
                crate::plot::RiskPoint {
                    name: r.event.name.clone(),
                    frequency_index: r.frequency_index,
                    severity_index: si,
                    per_year: Some(r.event.per_year),
                    interval: r.event.ci95_per_year.map(|[a, b]| (a, b)),
                }
            })
        })
        .collect();
    crate::plot::risk_matrix(
        &format!("{}: risk matrix on {}", ship.name(), profile.name),
        &points,
    )
}

fn files(
    ship: &Ship,
    profile: &Profile,
    lt: &LongTerm,
    report: &RiskReport,
    extra: &[String],
) -> Result<Vec<(String, String)>> {
    let c = &report.costs;
    let mut costs = Table::new(header(extra), &["item", "value", "unit"]);
    for (k, v, u) in [
        ("events_per_year", c.events, "currency/year"),
        ("delay_per_year", c.delay, "currency/year"),
        ("cancellations_per_year", c.cancellations, "currency/year"),
        ("fuel_per_year", c.fuel, "currency/year"),
        ("building_per_year", c.building, "currency/year"),
        ("total_per_year", c.total_per_year, "currency/year"),
        ("building_capital", c.building_capital, "currency"),
        ("structural_weight_t", c.structural_weight_t, "t"),
        ("delay_hours_per_year", lt.delay_hours_per_year, "h/year"),
        (
            "cancelled_sailings_per_year",
            c.cancelled_sailings_per_year,
            "1/year",
        ),
        ("reduced_speed_share", lt.reduced_share, "-"),
        ("fuel_change", lt.fuel_change, "-"),
    ] {
        costs.rows.push(vec![k.into(), v.into(), u.into()]);
    }
    // The delay's two parts, where they were given apart (one schedule rate has none).
    for (k, v) in [
        ("delay_operator_per_year", c.delay_operator),
        ("delay_passenger_time_per_year", c.delay_passenger_time),
    ] {
        if let Some(v) = v {
            costs
                .rows
                .push(vec![k.into(), v.into(), "currency/year".into()]);
        }
    }
    let mut vbm = Table::new(
        header(&[format!(
            "long-term VBM of {} on {}: probability of exceedance per cycle",
            ship.name(),
            profile.name
        )]),
        &["vbm_n_m", "exceedance_per_cycle"],
    );
    for (m, q) in &lt.vbm_curve {
        vbm.rows.push(vec![(*m).into(), (*q).into()]);
    }
    let svg = matrix_svg(ship, profile, report)?;
    let curve: Vec<(f64, f64)> = lt.vbm_curve.iter().map(|(m, q)| (m / 1e6, *q)).collect();
    let vbm_svg = crate::plot::exceedance(
        &format!("{}: long-term VBM on {}", ship.name(), profile.name),
        "VBM amplitude [MN·m]",
        &curve,
        Some((lt.vbm_design / 1e6, 1e-8)),
    )?;
    Ok(vec![
        ("risk.csv".into(), risk_table(report, extra).csv()?),
        ("costs.csv".into(), costs.csv()?),
        ("vbm_long_term.csv".into(), vbm.csv()?),
        ("vbm_long_term.svg".into(), vbm_svg),
        ("risk_matrix.svg".into(), svg),
    ])
}
