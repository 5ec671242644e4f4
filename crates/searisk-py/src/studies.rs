//! Studies over a ship: operability (`searisk.operability`), risk and cost over a profile
//! (`searisk.risk`) and design sweeps (`searisk.sweep`, serial or split into tasks on a Dask
//! cluster by the Python side).

use std::path::Path;

use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use searisk::criteria::operability::PeriodRule;
use searisk::error::require_in;
use searisk_cli::args::OmegaRange;
use searisk_cli::commands::operability::Study;
use searisk_cli::commands::risk::{evaluate, json_report, load_profile, LossRun};
use searisk_cli::commands::sweep::SweepJob;

use crate::ship::PyShip;
use crate::{anyhow_error, value_error};

/// What `operability_grid` returns: speeds [kn], headings [deg], the criteria's names, the
/// limiting H_s [m] C-ordered over (speed, heading), the limiting criterion's name per cell
/// ("none" where nothing limits in the bracket), each criterion's own limit C-ordered over
/// (criterion, speed, heading), the header lines, and the percentage operability per speed
/// where a scatter diagram was given.
type OperabilityOut<'py> = (
    Vec<f64>,
    Vec<f64>,
    Vec<String>,
    Bound<'py, PyArray1<f64>>,
    Vec<String>,
    Bound<'py, PyArray1<f64>>,
    Vec<String>,
    Option<Vec<f64>>,
);

/// Limiting significant wave height over speeds × headings for a criteria set, as
/// `searisk operability` computes it (the same study type), and percentage operability over a
/// scatter diagram CSV where `scatter` is given.
#[pyfunction]
#[pyo3(signature = (ship, criteria, speeds_kn, heading_step_deg, tp, steepness, gamma, spreading_n, scatter, heading_weights))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn operability_grid<'py>(
    py: Python<'py>,
    ship: &PyShip,
    criteria: &str,
    speeds_kn: Vec<f64>,
    heading_step_deg: f64,
    tp: Option<f64>,
    steepness: Option<f64>,
    gamma: f64,
    spreading_n: Option<i64>,
    scatter: Option<String>,
    heading_weights: Option<Vec<f64>>,
) -> PyResult<OperabilityOut<'py>> {
    let s = ship.ship.clone();
    let set = searisk_cli::inputs::criteria_set(criteria, s.lpp()).map_err(anyhow_error)?;
    let rule = match (tp, steepness) {
        (Some(_), Some(_)) => {
            return Err(PyValueError::new_err(
                "tp, steepness: give one of them (or neither: T_p 8 s)",
            ))
        }
        (_, Some(st)) => PeriodRule::Steepness(
            require_in(
                "steepness",
                st,
                0.0,
                1.0 / 7.0,
                true,
                "(Hs/λp; breaking limit 1/7)",
            )
            .map_err(value_error)?,
        ),
        (tp, None) => PeriodRule::PeakPeriod(tp.unwrap_or(8.0)),
    };
    let (lo, hi) = searisk::statistics::quadrature::DEFAULT_OMEGA_RANGE;
    let sea = Study::sea(rule, gamma, spreading_n, &OmegaRange { lo, hi }).map_err(anyhow_error)?;
    let study = Study::new(s, set, sea, &speeds_kn, heading_step_deg).map_err(anyhow_error)?;
    let scatter = scatter
        .map(|p| searisk_cli::io::scatter::read_scatter(Path::new(&p)))
        .transpose()
        .map_err(anyhow_error)?;
    let weights = heading_weights.unwrap_or_default();
    let (g, percent) = py
        .allow_threads(|| -> anyhow::Result<_> {
            let g = study.compute_quietly()?;
            let percent = scatter
                .as_ref()
                .map(|cells| study.percentage(cells, &weights))
                .transpose()?;
            Ok((g, percent))
        })
        .map_err(anyhow_error)?;
    let mut hs = Vec::new();
    let mut limiting = Vec::new();
    for row in &g.limits {
        for l in row {
            if !l.hs.is_finite() {
                return Err(PyValueError::new_err("non-finite limiting Hs"));
            }
            hs.push(l.hs);
            limiting.push(
                l.criterion
                    .map_or("none".to_string(), |c| study.set.criteria[c].name.clone()),
            );
        }
    }
    let per: Vec<f64> = g
        .per_criterion
        .iter()
        .flatten()
        .flatten()
        .copied()
        .collect();
    let names = study.set.criteria.iter().map(|c| c.name.clone()).collect();
    Ok((
        study.speeds_kn.clone(),
        study.headings_deg.clone(),
        names,
        hs.into_pyarray_bound(py),
        limiting,
        per.into_pyarray_bound(py),
        study.header(),
        percent,
    ))
}

/// Risk and cost of the ship over an operational profile: the `searisk risk --format json`
/// document (the profile's model applied to the ship, its loss-of-control table from the cache
/// unless `refresh_cache`).
#[pyfunction]
#[pyo3(signature = (ship, profile_path, refresh_cache=false))]
pub(crate) fn risk_json(
    py: Python<'_>,
    ship: &PyShip,
    profile_path: &str,
    refresh_cache: bool,
) -> PyResult<String> {
    let mut s = ship.ship.clone();
    let path = Path::new(profile_path);
    py.allow_threads(|| -> anyhow::Result<String> {
        use anyhow::Context;
        let text = searisk_cli::io::read_text(path, "profile", searisk_cli::io::INPUT_FILE_LIMIT)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let profile =
            load_profile(&text, dir).with_context(|| format!("in profile {}", path.display()))?;
        searisk_cli::inputs::apply_model(&mut s, profile.model)
            .with_context(|| format!("profile {}: model", path.display()))?;
        let (lt, report, vbm_limit) = evaluate(
            &s,
            Some(&ship.path),
            &profile,
            LossRun {
                progress: true,
                refresh: refresh_cache,
                cached_only: false,
            },
        )?;
        json_report(&s, &profile, &lt, &report, vbm_limit)
    })
    .map_err(anyhow_error)
}

/// A sweep's size: (number of variants, grid keys, profile names).
#[pyfunction]
pub(crate) fn sweep_plan(
    py: Python<'_>,
    study_path: &str,
) -> PyResult<(usize, Vec<String>, Vec<String>)> {
    let job = py
        .allow_threads(|| SweepJob::load(Path::new(study_path)))
        .map_err(anyhow_error)?;
    Ok((
        job.variants.len(),
        job.keys().iter().map(|k| k.to_string()).collect(),
        job.profiles.iter().map(|p| p.name.clone()).collect(),
    ))
}

/// What `sweep_part` returns: the `results.csv` columns, their rows (one per variant, speed
/// and heading) flattened row by row, and per variant the (risk [equivalent fatalities/year],
/// cost [/year]) of each profile.
type SweepPartOut<'py> = (Vec<String>, Bound<'py, PyArray1<f64>>, Vec<Vec<(f64, f64)>>);

/// Evaluates the variants `start..stop` of a study file, as `searisk sweep` evaluates them.
/// One task of `searisk.sweep`: each loads the study itself (the file must be readable where
/// the task runs).
#[pyfunction]
pub(crate) fn sweep_part<'py>(
    py: Python<'py>,
    study_path: &str,
    start: usize,
    stop: usize,
) -> PyResult<SweepPartOut<'py>> {
    let (cols, rows, risk) = py
        .allow_threads(|| -> anyhow::Result<_> {
            let job = SweepJob::load(Path::new(study_path))?;
            let res = job.evaluate(start..stop, &|_, _| {})?;
            let rows: Vec<f64> = job.result_rows(start, &res).into_iter().flatten().collect();
            anyhow::ensure!(
                rows.iter().all(|x| x.is_finite()),
                "sweep {study_path}: a non-finite significant value in variants {start}..{stop}"
            );
            let risk: Vec<Vec<(f64, f64)>> = res.iter().map(|r| r.risk.clone()).collect();
            Ok((job.result_columns(), rows, risk))
        })
        .map_err(anyhow_error)?;
    Ok((cols, rows.into_pyarray_bound(py), risk))
}

/// Indices of the Pareto front of (risk, cost) points, both to be minimised (the `pareto`
/// column of `risk.csv`).
#[pyfunction]
pub(crate) fn pareto_front(points: Vec<(f64, f64)>) -> Vec<usize> {
    searisk::study::pareto::front(&points)
}
