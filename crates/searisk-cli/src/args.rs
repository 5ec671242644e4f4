//! The values of command-line arguments that clap parses from text: frequency grids and ranges,
//! linearly spaced lists, the spectrum families. Syntax errors are usage errors (exit 2); values
//! that read but are out of range are bad input (exit 1), see [`ArgError`].

use std::str::FromStr;

/// Spectrum families.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SpectrumKind {
    /// The report's generalized JONSWAP, eqs. (6.2)–(6.5), in (Hs, Ts, γ).
    JonswapSeed,
    /// DNV-RP-C205 JONSWAP in (Hs, Tp, γ).
    Jonswap,
    /// Two-parameter Pierson–Moskowitz (ITTC), exactly normalised.
    Pm,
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
        let v = colon_numbers(s)?;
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
