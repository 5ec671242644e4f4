//! Turning raw arguments into the library's validated inputs.

use std::path::Path;
use std::str::FromStr;

use anyhow::{Context, Result};
use searisk::criteria::sets::{CriteriaSet, BUILTIN_SETS};
use searisk::waves::spectrum::Period;
use searisk::waves::{Spectrum, Spreading};
use searisk::Ship;

use crate::cli::{PeriodArgs, SeaArgs};
use crate::commands::spectrum::SpectrumKind;
use searisk::statistics::SeaState;

/// Reads and validates a ship file; errors name the file.
pub fn load_ship(path: &Path) -> Result<Ship> {
    let text = crate::io::read_text(path, "ship file", crate::io::INPUT_FILE_LIMIT)?;
    Ship::from_toml(&text).with_context(|| format!("in ship file {}", path.display()))
}

/// Reads a ship file and applies `--roll-damping-fraction` when given.
pub fn load_ship_with_roll(path: &Path, roll_damping_fraction: Option<f64>) -> Result<Ship> {
    let mut ship = load_ship(path)?;
    apply_roll_damping(&mut ship, roll_damping_fraction)?;
    Ok(ship)
}

/// The ship file at `path`, or the built-in SuperSeaCat 3 when none is given, with
/// `--roll-damping-fraction` applied.
pub fn load_ship_or_builtin(
    path: Option<&Path>,
    roll_damping_fraction: Option<f64>,
) -> Result<Ship> {
    let mut ship = match path {
        Some(p) => load_ship(p)?,
        None => Ship::from_toml(searisk::ship::SSC3_TOML).expect("built-in ship is valid"), // invariant: tested in ship::tests
    };
    apply_roll_damping(&mut ship, roll_damping_fraction)?;
    Ok(ship)
}

/// Sets the viscous roll damping fraction μ from `--roll-damping-fraction` (0 to 1).
pub fn apply_roll_damping(ship: &mut Ship, mu: Option<f64>) -> Result<()> {
    if let Some(mu) = mu {
        ship.roll.damping_fraction = searisk::error::require_in(
            "--roll-damping-fraction",
            mu,
            0.0,
            1.0,
            false,
            "of critical",
        )?;
        ship.roll.damping_given = true;
    }
    Ok(())
}

/// The sea state of `--hs`, the period, `--gamma` and `--spreading-n`.
pub fn sea_state(a: &SeaArgs) -> Result<SeaState> {
    let spectrum = stats_spectrum(a.hs, &a.period, a.gamma)?;
    Ok(SeaState::new(spectrum, spreading(a.spreading_n)?))
}

/// Speeds [kn] checked against the ship and converted to m/s; at least one.
pub fn speeds(ship: &Ship, kn: &[f64]) -> Result<Vec<f64>> {
    anyhow::ensure!(!kn.is_empty(), "--speeds-kn: give at least one speed");
    kn.iter().map(|&v| speed(ship, v)).collect()
}

/// Headings [deg] from 0 (following seas) to 180 (head seas) every `step` degrees.
pub fn heading_grid(step: f64) -> Result<Vec<f64>> {
    // At least 0.1°: 1801 headings, finer than any polar diagram needs, and a bound on the grid
    // before it is allocated (1e-12 asked for 1.8e14 headings).
    let step = searisk::error::require_in("--heading-step-deg", step, 0.1, 180.0, false, "deg")?;
    let n = (180.0 / step + 1e-9).floor() as usize;
    Ok((0..=n).map(|i| i as f64 * step).collect())
}

/// A criteria set: a built-in name or a TOML file.
pub fn criteria_set(name_or_file: &str, lpp: f64) -> Result<CriteriaSet> {
    if let Some(s) = CriteriaSet::builtin(name_or_file, lpp) {
        return Ok(s);
    }
    let path = Path::new(name_or_file);
    if !path.exists() {
        anyhow::bail!(
            "--set {name_or_file}: neither a built-in set ({}) nor a file",
            BUILTIN_SETS.join(", ")
        );
    }
    let text = crate::io::read_text(path, "criteria set", crate::io::INPUT_FILE_LIMIT)?;
    CriteriaSet::from_toml(&text).with_context(|| format!("in criteria set {}", path.display()))
}

/// The numbers of a colon-separated argument such as `0.05:4.0`.
pub(crate) fn colon_numbers(s: &str) -> std::result::Result<Vec<f64>, ArgError> {
    s.split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|e| ArgError::Syntax(format!("`{s}`: {e}")))
}

/// Why an argument value was refused: it does not read as the form asked for (a usage error,
/// exit code 2), or it reads but is out of its range (bad input, exit code 1, as the same
/// mistake in an input file).
#[derive(Debug, Clone, PartialEq)]
pub enum ArgError {
    /// The text does not have the form (`a:4` for `A:B`).
    Syntax(String),
    /// The numbers are out of range (`1:0.5` for `A:B`).
    Range(String),
}

impl std::fmt::Display for ArgError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArgError::Syntax(m) | ArgError::Range(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ArgError {}

/// `A:B:STEP` frequency grid [rad/s].
#[derive(Debug, Clone, PartialEq)]
pub struct OmegaSteps {
    /// Lower limit.
    pub lo: f64,
    /// Upper limit.
    pub hi: f64,
    /// Step.
    pub step: f64,
}

impl FromStr for OmegaSteps {
    type Err = ArgError;
    fn from_str(s: &str) -> std::result::Result<Self, ArgError> {
        let v = colon_numbers(s)?;
        let [lo, hi, step] = v[..] else {
            return Err(ArgError::Syntax(format!(
                "`{s}`: expected A:B:STEP in rad/s"
            )));
        };
        if !(lo >= 0.0 && hi > lo && step > 0.0 && hi <= 20.0)
            || !(lo.is_finite() && hi.is_finite() && step.is_finite())
        {
            return Err(ArgError::Range(format!(
                "`{s}`: need 0 ≤ A < B ≤ 20 rad/s and STEP > 0"
            )));
        }
        if (hi - lo) / step > 100_000.0 {
            return Err(ArgError::Range(format!(
                "`{s}`: more than 100000 frequencies"
            )));
        }
        Ok(OmegaSteps { lo, hi, step })
    }
}

impl OmegaSteps {
    /// The frequencies, A to B inclusive (B included when it falls on the grid to 1e-9).
    pub fn values(&self) -> Vec<f64> {
        let n = ((self.hi - self.lo) / self.step + 1e-9).floor() as usize;
        (0..=n).map(|i| self.lo + i as f64 * self.step).collect()
    }
}

/// `A:B` integration range [rad/s].
#[derive(Debug, Clone, PartialEq)]
pub struct OmegaRange {
    /// Lower limit.
    pub lo: f64,
    /// Upper limit.
    pub hi: f64,
}

impl FromStr for OmegaRange {
    type Err = ArgError;
    fn from_str(s: &str) -> std::result::Result<Self, ArgError> {
        let v = colon_numbers(s)?;
        let [lo, hi] = v[..] else {
            return Err(ArgError::Syntax(format!("`{s}`: expected A:B in rad/s")));
        };
        searisk::waves::spectrum::check_omega_range(lo, hi)
            .map_err(|e| ArgError::Range(e.to_string()))?;
        Ok(OmegaRange { lo, hi })
    }
}

/// The chosen period.
pub fn period(p: &PeriodArgs) -> Period {
    match (p.tp, p.tz, p.ts) {
        (Some(t), _, _) => Period::Peak(t),
        (_, Some(t), _) => Period::ZeroCrossing(t),
        (_, _, Some(t)) => Period::Mean(t),
        // invariant: clap's ArgGroup requires exactly one of the three.
        _ => unreachable!("clap requires one of --tp, --tz, --ts"),
    }
}

/// A spectrum of the given family.
pub fn spectrum(kind: SpectrumKind, hs: f64, p: Period, gamma: f64) -> Result<Spectrum> {
    Ok(match kind {
        SpectrumKind::JonswapSeed => Spectrum::seed_jonswap(hs, p, gamma)?,
        SpectrumKind::Jonswap => Spectrum::jonswap(hs, p, gamma)?,
        SpectrumKind::Pm => Spectrum::pierson_moskowitz(hs, p)?,
    })
}

/// `stats`' rule: --tp selects the DNV JONSWAP, --ts or --tz the report's generalized JONSWAP.
pub fn stats_spectrum(hs: f64, p: &PeriodArgs, gamma: f64) -> Result<Spectrum> {
    let per = period(p);
    let kind = if matches!(per, Period::Peak(_)) {
        SpectrumKind::Jonswap
    } else {
        SpectrumKind::JonswapSeed
    };
    spectrum(kind, hs, per, gamma)
}

/// An optional spreading.
pub fn spreading(n: Option<i64>) -> Result<Option<Spreading>> {
    n.map(Spreading::cos_n).transpose().context("--spreading-n")
}

/// Point indices for the names given (all points when none), matched ignoring case, each point
/// once in the order first named (`--point FP --point fp` is one point).
pub fn point_indices(ship: &Ship, names: &[String]) -> Result<Vec<usize>> {
    if names.is_empty() {
        return Ok((0..ship.points.len()).collect());
    }
    let mut out = Vec::with_capacity(names.len());
    for n in names {
        let i = ship.point_index(n).context("--point")?;
        if !out.contains(&i) {
            out.push(i);
        }
    }
    Ok(out)
}

/// Checks a heading [deg] (0–360) and returns radians.
pub fn heading(deg: f64) -> Result<f64> {
    Ok(searisk::error::require_in("--heading-deg", deg, 0.0, 360.0, false, "deg")?.to_radians())
}

/// Checks a speed [kn] against the ship's Froude range and returns m/s.
pub fn speed(ship: &Ship, kn: f64) -> Result<f64> {
    let v = searisk::units::knots_to_ms(kn);
    ship.check_speed("--speed-kn", v).map_err(|_| {
        anyhow::anyhow!(
            "--speed-kn = {kn} is out of range: allowed 0 to {:.1} kn (Froude number 0 to {} for Lpp {} m)",
            searisk::units::ms_to_knots(searisk::ship::MAX_FROUDE * (ship.g * ship.lpp).sqrt()),
            searisk::ship::MAX_FROUDE,
            ship.lpp
        )
    })
}

/// Checks an exposure time [h] and returns seconds.
pub fn exposure(hours: f64) -> Result<f64> {
    Ok(searisk::error::require_in("--hours", hours, 0.0, 1e5, true, "h")? * 3600.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn omega_grids_parse_and_include_the_end() {
        let g: OmegaSteps = "0.05:4.0:0.05".parse().unwrap();
        let v = g.values();
        assert_eq!(v.len(), 80);
        assert!((v[79] - 4.0).abs() < 1e-12);
        assert!("1:0.5:0.1".parse::<OmegaSteps>().is_err());
        assert!("0:1".parse::<OmegaSteps>().is_err());
        assert!("0:1:-1".parse::<OmegaSteps>().is_err());
        assert!("0.05:4".parse::<OmegaRange>().is_ok());
        assert!("a:4".parse::<OmegaRange>().is_err());
    }
}
/// `A:B:N`: N values from A to B inclusive.
#[derive(Debug, Clone, PartialEq)]
pub struct Linspace {
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values (≥ 2).
    pub n: usize,
}

impl FromStr for Linspace {
    type Err = ArgError;
    fn from_str(s: &str) -> std::result::Result<Self, ArgError> {
        let v = crate::inputs::colon_numbers(s)?;
        let [lo, hi, n] = v[..] else {
            return Err(ArgError::Syntax(format!("`{s}`: expected A:B:N")));
        };
        if !(lo.is_finite() && hi.is_finite())
            || hi <= lo
            || n.fract() != 0.0
            || !(2.0..=400.0).contains(&n)
        {
            return Err(ArgError::Range(format!(
                "`{s}`: need finite A < B and 2 ≤ N ≤ 400"
            )));
        }
        Ok(Linspace {
            lo,
            hi,
            n: n as usize,
        })
    }
}

impl Linspace {
    /// The values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n)
            .map(|i| self.lo + (self.hi - self.lo) * i as f64 / (self.n - 1) as f64)
            .collect()
    }

    /// The grid step.
    pub fn step(&self) -> f64 {
        (self.hi - self.lo) / (self.n - 1) as f64
    }
}
