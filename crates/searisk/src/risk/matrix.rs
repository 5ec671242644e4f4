//! The risk matrix of the IMO Formal Safety Assessment guidelines (MSC-MEPC.2/Circ.12, Appendix
//! 4): logarithmic frequency and severity indices, the risk index RI = FI + SI, and risk as
//! frequency × consequence in equivalent fatalities per ship-year.
//!
//! - Frequency index FI = log₁₀(F) + 6 for F in events per ship-year, rounded and held to 1…7:
//!   7 "frequent" (10 per year, about once a month on one ship), 5 "reasonably probable" (0.1),
//!   3 "remote" (10⁻³), 1 "extremely remote" (10⁻⁵).
//! - Severity index SI = log₁₀(equivalent fatalities) + 3: 1 minor (0.01, single or minor
//!   injuries), 2 significant (0.1, multiple or severe injuries), 3 severe (1, a single fatality
//!   or multiple severe injuries), 4 catastrophic (10, multiple fatalities).
//! - Bands (**assumed**, the guidelines give the matrix but no numerical acceptance): RI ≤ 5
//!   broadly acceptable, 6–8 ALARP (reduce as low as reasonably practicable), ≥ 9 intolerable.
//!   So frequent minor injuries (7 + 1) and a remote catastrophe (3 + 4) are ALARP, a
//!   reasonably probable catastrophe (5 + 4) is intolerable.

use serde::Deserialize;

use crate::error::{Error, Result};

/// FSA severity classes, plus `none` for events with a cost but no safety consequence of their
/// own (they get no risk index and no equivalent fatalities).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// No safety consequence (cost only).
    None,
    /// Single or minor injuries (SI 1).
    Minor,
    /// Multiple or severe injuries (SI 2).
    Significant,
    /// Single fatality or multiple severe injuries (SI 3).
    Severe,
    /// Multiple fatalities (SI 4).
    Catastrophic,
}

impl Severity {
    /// From `minor`, `significant`, `severe`, `catastrophic`.
    pub fn from_name(s: &str) -> Result<Self> {
        Ok(match s {
            "none" => Severity::None,
            "minor" => Severity::Minor,
            "significant" => Severity::Significant,
            "severe" => Severity::Severe,
            "catastrophic" => Severity::Catastrophic,
            _ => {
                return Err(Error::Inconsistent(format!(
                    "severity `{s}`: allowed none, minor, significant, severe, catastrophic"
                )))
            }
        })
    }

    /// The name.
    pub fn name(&self) -> &'static str {
        match self {
            Severity::None => "none",
            Severity::Minor => "minor",
            Severity::Significant => "significant",
            Severity::Severe => "severe",
            Severity::Catastrophic => "catastrophic",
        }
    }

    /// Severity index SI (1–4; None for `none`).
    pub fn index(&self) -> Option<u8> {
        (*self != Severity::None).then_some(*self as u8)
    }

    /// Equivalent fatalities per event: 10^(SI − 3) (0 for `none`).
    pub fn equivalent_fatalities(&self) -> f64 {
        self.index().map_or(0.0, |si| 10f64.powi(si as i32 - 3))
    }
}

/// Frequency index FI (1–7) of F events per ship-year; None for F = 0.
pub fn frequency_index(per_year: f64) -> Option<u8> {
    (per_year > 0.0).then(|| (per_year.log10() + 6.0).round().clamp(1.0, 7.0) as u8)
}

/// The acceptance band of a risk index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Band {
    /// RI ≤ 5.
    #[serde(rename = "broadly acceptable")]
    BroadlyAcceptable,
    /// 6 ≤ RI ≤ 8.
    #[serde(rename = "ALARP")]
    Alarp,
    /// RI ≥ 9.
    #[serde(rename = "intolerable")]
    Intolerable,
}

impl Band {
    /// The band of RI = FI + SI (assumed banding, see the module notes).
    pub fn of(risk_index: u8) -> Self {
        match risk_index {
            0..=5 => Band::BroadlyAcceptable,
            6..=8 => Band::Alarp,
            _ => Band::Intolerable,
        }
    }

    /// The name in outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Band::BroadlyAcceptable => "broadly acceptable",
            Band::Alarp => "ALARP",
            Band::Intolerable => "intolerable",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_follow_the_fsa_tables() {
        assert_eq!(frequency_index(10.0), Some(7));
        assert_eq!(frequency_index(0.1), Some(5));
        assert_eq!(frequency_index(1e-3), Some(3));
        assert_eq!(frequency_index(1e-5), Some(1));
        assert_eq!(frequency_index(1e-9), Some(1));
        assert_eq!(frequency_index(1e4), Some(7));
        assert_eq!(frequency_index(0.0), None);
        assert_eq!(Severity::Minor.equivalent_fatalities(), 0.01);
        assert_eq!(Severity::Catastrophic.equivalent_fatalities(), 10.0);
        assert_eq!(Severity::Severe.index(), Some(3));
        assert_eq!(Severity::None.index(), None);
        assert_eq!(Severity::None.equivalent_fatalities(), 0.0);
        // RI = FI + SI: a remote catastrophe (3 + 4) is ALARP, a frequent severe one intolerable.
        assert_eq!(Band::of(3 + 4), Band::Alarp);
        assert_eq!(Band::of(7 + 1), Band::Alarp);
        assert_eq!(Band::of(5 + 4), Band::Intolerable);
        assert_eq!(Band::of(7 + 3), Band::Intolerable);
        assert_eq!(Band::of(1 + 1), Band::BroadlyAcceptable);
        assert_eq!(Band::of(5), Band::BroadlyAcceptable);
        assert!(Severity::from_name("fatal").is_err());
    }
}
