//! Criteria sets: the NORDFORSK 1987 tables, NATO STANAG 4154, and user sets in TOML
//! (docs/decisions.md#d-cr-5, #d-cr-6).
//!
//! A user set (`--set FILE`):
//!
//! ```toml
//! name = "wheelhouse"
//! [[criterion]]
//! name = "vertical acceleration at bridge"   # optional; made from the others when absent
//! quantity = "vertical_acceleration"         # a response name, or slamming, green_water, msi,
//!                                            # msi_ohanlon, msi_iso, mii_lateral, mii_longitudinal
//! point = "bridge"                           # a point of the ship file, or "*" for every point
//! statistic = "rms"                          # rms (default) or significant (= 2 rms)
//! limit = 0.15
//! unit = "g"                                 # g, m/s2, deg, rad, m, m/s, N.m, 1, percent, per_minute
//! # hours = 2.0                              # exposure for msi and msi_iso (default 2)
//! # tipping_coefficient = 0.25               # l/h for mii_* (defaults 0.25 lateral, 0.17 longitudinal)
//! ```

use serde::Deserialize;

use super::interruptions::{LATERAL_TIPPING_COEFFICIENT, LONGITUDINAL_TIPPING_COEFFICIENT};
use crate::error::{require_in, require_positive, Error, Result};
use crate::seakeeping::Quantity;
use crate::units::GRAVITY;

/// What a criterion measures.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Measure {
    /// Standard deviation (RMS) of a response.
    Rms(Quantity),
    /// Significant amplitude 2σ of a response.
    Significant(Quantity),
    /// Bottom-slamming probability per relative-motion cycle (eq. 7.2, docs/decisions.md#d-st-4).
    Slamming,
    /// Deck-wetness probability per relative-motion cycle.
    GreenWater,
    /// Motion sickness incidence (McCauley et al. 1976) over an exposure [h], fraction.
    Msi {
        /// Exposure [h].
        hours: f64,
    },
    /// Motion sickness incidence after 2 hours by O'Hanlon & McCauley (1974) in Lloyd's form,
    /// fraction.
    MsiOhanlon,
    /// Motion sickness incidence by ISO 2631-1 MSDV (W_f), fraction.
    MsiIso {
        /// Exposure [h].
        hours: f64,
    },
    /// Motion-induced interruptions per minute (both sides), lateral or longitudinal.
    Mii {
        /// Lateral (true) or longitudinal tipping.
        lateral: bool,
        /// Tipping coefficient l/h.
        tipping_coefficient: f64,
    },
}

impl Measure {
    /// The response whose moments the measure needs.
    pub fn quantity(&self) -> Quantity {
        match *self {
            Measure::Rms(q) | Measure::Significant(q) => q,
            Measure::Slamming | Measure::GreenWater => Quantity::RelativeMotion,
            Measure::Msi { .. } | Measure::MsiOhanlon => Quantity::VerticalAcceleration,
            Measure::MsiIso { .. } => Quantity::VerticalAccelerationWf,
            Measure::Mii { lateral: true, .. } => Quantity::LateralAcceleration,
            Measure::Mii { lateral: false, .. } => Quantity::LongitudinalAcceleration,
        }
    }

    /// Short name for tables (`rms`, `probability`, `incidence`, `rate_per_minute`).
    pub fn statistic(&self) -> &'static str {
        match self {
            Measure::Rms(_) => "rms",
            Measure::Significant(_) => "significant",
            Measure::Slamming | Measure::GreenWater => "probability",
            Measure::Msi { .. } | Measure::MsiOhanlon | Measure::MsiIso { .. } => "incidence",
            Measure::Mii { .. } => "rate_per_minute",
        }
    }

    /// Whether the value is a probability or incidence (a fraction at most 1).
    pub fn is_probability(&self) -> bool {
        matches!(
            self,
            Measure::Slamming
                | Measure::GreenWater
                | Measure::Msi { .. }
                | Measure::MsiOhanlon
                | Measure::MsiIso { .. }
        )
    }
}

/// Where a criterion is evaluated.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub enum PointSelection {
    /// Not at a point (heave, pitch, roll, VBM).
    None,
    /// At the named point of the ship file.
    Named(String),
    /// At every point of the ship file.
    All,
}

/// The unit a limit is written in, and its factor to SI.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DisplayUnit {
    /// The unit's name.
    pub name: &'static str,
    /// SI value = written value × factor.
    pub factor: f64,
    /// The SI unit it converts to (`g` → `m/s2`, `deg` → `rad`, `percent` → `1`): a limit's
    /// unit must convert to the SI unit of its measure.
    pub si: &'static str,
}

impl DisplayUnit {
    /// Parses a unit name.
    pub fn from_name(s: &str) -> Option<Self> {
        let deg = std::f64::consts::PI / 180.0;
        let (name, factor, si) = match s {
            "g" => ("g", GRAVITY, "m/s2"),
            "m/s2" => ("m/s2", 1.0, "m/s2"),
            "deg" => ("deg", deg, "rad"),
            "rad" => ("rad", 1.0, "rad"),
            "deg/s" => ("deg/s", deg, "rad/s"),
            "rad/s" => ("rad/s", 1.0, "rad/s"),
            "deg/s2" => ("deg/s2", deg, "rad/s2"),
            "rad/s2" => ("rad/s2", 1.0, "rad/s2"),
            "m" => ("m", 1.0, "m"),
            "m/s" => ("m/s", 1.0, "m/s"),
            "N.m" => ("N.m", 1.0, "N.m"),
            "1" => ("1", 1.0, "1"),
            "percent" => ("percent", 0.01, "1"),
            "per_minute" => ("per_minute", 1.0, "per_minute"),
            _ => return None,
        };
        Some(DisplayUnit { name, factor, si })
    }
}

/// One criterion: a measure at a point with a limit (SI, and the unit it is shown in).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Criterion {
    /// Name shown in tables and as `limiting_criterion`.
    pub name: String,
    /// The measure.
    pub measure: Measure,
    /// Where.
    pub point: PointSelection,
    /// The limit in SI units (rad, m/s², fractions, per minute).
    pub limit: f64,
    /// The unit the limit was written in, for output.
    pub unit: DisplayUnit,
}

/// A named set of criteria, all of which must be met.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CriteriaSet {
    /// Set name.
    pub name: String,
    /// Source, for output headers.
    pub source: String,
    /// The criteria.
    pub criteria: Vec<Criterion>,
}

/// A user set file as written.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct SetFile {
    /// Set name.
    pub name: String,
    /// Where the limits come from.
    pub source: Option<String>,
    /// The criteria.
    #[serde(rename = "criterion", default)]
    pub criteria: Vec<CriterionSpec>,
}

/// One `[[criterion]]` as written.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct CriterionSpec {
    /// Optional name.
    pub name: Option<String>,
    /// Response name or event (`slamming`, `green_water`, `msi`, `msi_iso`, `mii_lateral`,
    /// `mii_longitudinal`).
    pub quantity: String,
    /// Point name or `*`.
    pub point: Option<String>,
    /// `rms` or `significant` for responses.
    pub statistic: Option<String>,
    /// The limit, in `unit`.
    pub limit: f64,
    /// Unit of the limit.
    pub unit: Option<String>,
    /// Exposure for MSI [h].
    pub hours: Option<f64>,
    /// Tipping coefficient l/h for MII.
    pub tipping_coefficient: Option<f64>,
}

/// Names of the built-in sets.
pub const BUILTIN_SETS: [&str; 9] = [
    "nordforsk-merchant",
    "nordforsk-naval",
    "nordforsk-fast-craft",
    "nordforsk-light-manual-work",
    "nordforsk-heavy-manual-work",
    "nordforsk-intellectual-work",
    "nordforsk-transit-passengers",
    "nordforsk-cruise-liner",
    "stanag-4154",
];

impl CriteriaSet {
    /// Parses and validates a user set (TOML text). Errors name the criterion and the key.
    pub fn from_toml(text: &str) -> Result<Self> {
        let f: SetFile = toml::from_str(text).map_err(|e| Error::from_toml(&e))?;
        if f.criteria.is_empty() {
            return Err(Error::Missing {
                field: "criterion".into(),
                hint: "a set needs at least one [[criterion]]".into(),
            });
        }
        let criteria = f
            .criteria
            .iter()
            .enumerate()
            .map(|(i, c)| criterion_from_spec(i, c))
            .collect::<Result<_>>()?;
        Ok(CriteriaSet {
            name: f.name,
            source: f.source.unwrap_or_else(|| "user set".into()),
            criteria,
        })
    }

    /// A built-in set by name ([`BUILTIN_SETS`]); `lpp` [m] sets the length-dependent
    /// merchant-ship limits.
    pub fn builtin(name: &str, lpp: f64) -> Option<Self> {
        let deg = DisplayUnit::from_name("deg")?;
        let g = DisplayUnit::from_name("g")?;
        let one = DisplayUnit::from_name("1")?;
        let rms = |n: &str, q: Quantity, p: PointSelection, limit: f64, u: DisplayUnit| Criterion {
            name: n.into(),
            measure: Measure::Rms(q),
            point: p,
            limit: limit * u.factor,
            unit: u,
        };
        let at = |p: &str| PointSelection::Named(p.into());
        let general = |fp_acc: f64, br_acc: f64, lat: f64, roll: f64, slam: f64| {
            vec![
                rms(
                    "vertical acceleration at FP",
                    Quantity::VerticalAcceleration,
                    at("FP"),
                    fp_acc,
                    g,
                ),
                rms(
                    "vertical acceleration at bridge",
                    Quantity::VerticalAcceleration,
                    at("bridge"),
                    br_acc,
                    g,
                ),
                rms(
                    "lateral acceleration at bridge",
                    Quantity::LateralAcceleration,
                    at("bridge"),
                    lat,
                    g,
                ),
                rms("roll", Quantity::Roll, PointSelection::None, roll, deg),
                Criterion {
                    name: "slamming at FP".into(),
                    measure: Measure::Slamming,
                    point: at("FP"),
                    limit: slam,
                    unit: one,
                },
                Criterion {
                    name: "deck wetness at FP".into(),
                    measure: Measure::GreenWater,
                    point: at("FP"),
                    limit: 0.05,
                    unit: one,
                },
            ]
        };
        let work = |v: f64, l: f64, r: f64| {
            vec![
                rms(
                    "vertical acceleration",
                    Quantity::VerticalAcceleration,
                    PointSelection::All,
                    v,
                    g,
                ),
                rms(
                    "lateral acceleration",
                    Quantity::LateralAcceleration,
                    PointSelection::All,
                    l,
                    g,
                ),
                rms("roll", Quantity::Roll, PointSelection::None, r, deg),
            ]
        };
        // Linear in L between the end points [to verify, docs/decisions.md#d-cr-5].
        let interp = |l0: f64, v0: f64, l1: f64, v1: f64| {
            v0 + (v1 - v0) * ((lpp - l0) / (l1 - l0)).clamp(0.0, 1.0)
        };
        let nordforsk = "NORDFORSK (1987) via Faltinsen (1990) ch. 8 [to verify]".to_string();
        let (criteria, source) = match name {
            "nordforsk-merchant" => (
                general(interp(100.0, 0.275, 330.0, 0.05), 0.15, 0.12, 6.0, interp(100.0, 0.03, 300.0, 0.01)),
                format!("{nordforsk}; FP acceleration and slamming interpolated linearly in L = {lpp} m"),
            ),
            "nordforsk-naval" => (general(0.275, 0.20, 0.10, 4.0, 0.03), nordforsk),
            "nordforsk-fast-craft" => (general(0.65, 0.275, 0.10, 4.0, 0.03), nordforsk),
            "nordforsk-light-manual-work" => (work(0.20, 0.10, 6.0), nordforsk),
            "nordforsk-heavy-manual-work" => (work(0.15, 0.07, 4.0), nordforsk),
            "nordforsk-intellectual-work" => (work(0.10, 0.05, 3.0), nordforsk),
            "nordforsk-transit-passengers" => (work(0.05, 0.04, 2.5), nordforsk),
            "nordforsk-cruise-liner" => (work(0.02, 0.03, 2.0), nordforsk),
            "stanag-4154" => {
                let mut c = vec![
                    rms("roll", Quantity::Roll, PointSelection::None, 4.0, deg),
                    rms("pitch", Quantity::Pitch, PointSelection::None, 1.5, deg),
                    rms("vertical acceleration at bridge", Quantity::VerticalAcceleration, at("bridge"), 0.2, g),
                    rms("lateral acceleration at bridge", Quantity::LateralAcceleration, at("bridge"), 0.1, g),
                ];
                c.push(Criterion {
                    name: "MSI at bridge (4 h)".into(),
                    measure: Measure::Msi { hours: 4.0 },
                    point: at("bridge"),
                    limit: 0.20,
                    unit: DisplayUnit::from_name("percent")?,
                });
                c.push(Criterion {
                    name: "MII at bridge".into(),
                    measure: Measure::Mii {
                        lateral: true,
                        tipping_coefficient: LATERAL_TIPPING_COEFFICIENT,
                    },
                    point: at("bridge"),
                    limit: 1.0,
                    unit: DisplayUnit::from_name("per_minute")?,
                });
                (c, "NATO STANAG 4154 basic criteria as commonly quoted [to verify]".into())
            }
            _ => return None,
        };
        Some(CriteriaSet {
            name: name.into(),
            source,
            criteria,
        })
    }
}

fn criterion_from_spec(i: usize, c: &CriterionSpec) -> Result<Criterion> {
    let f = |k: &str| format!("criterion[{i}].{k}");
    let hours = c
        .hours
        .map(|h| require_in(&f("hours"), h, 0.0, 1.0e4, true, "h"))
        .transpose()?
        .unwrap_or(2.0);
    let tipping = |default: f64| -> Result<f64> {
        c.tipping_coefficient
            .map(|t| require_in(&f("tipping_coefficient"), t, 0.0, 2.0, true, "(l/h)"))
            .transpose()
            .map(|t| t.unwrap_or(default))
    };
    let statistic = c.statistic.as_deref().unwrap_or("rms");
    let measure = match c.quantity.as_str() {
        "slamming" => Measure::Slamming,
        "green_water" => Measure::GreenWater,
        "msi" => Measure::Msi { hours },
        "msi_iso" => Measure::MsiIso { hours },
        "msi_ohanlon" => {
            if c.hours.is_some_and(|h| h != 2.0) {
                return Err(Error::Inconsistent(format!(
                    "{}: msi_ohanlon is the 2-hour fit; use msi for other exposures",
                    f("hours")
                )));
            }
            Measure::MsiOhanlon
        }
        "mii_lateral" => Measure::Mii {
            lateral: true,
            tipping_coefficient: tipping(LATERAL_TIPPING_COEFFICIENT)?,
        },
        "mii_longitudinal" => Measure::Mii {
            lateral: false,
            tipping_coefficient: tipping(LONGITUDINAL_TIPPING_COEFFICIENT)?,
        },
        name => {
            let q = Quantity::from_name(name).ok_or_else(|| {
                Error::parse(format!(
                    "{}: unknown quantity `{name}`; use a response name (roll, vertical_acceleration, …) or \
                     slamming, green_water, msi, msi_ohanlon, msi_iso, mii_lateral, mii_longitudinal",
                    f("quantity")
                ))
            })?;
            match statistic {
                "rms" => Measure::Rms(q),
                "significant" => Measure::Significant(q),
                s => {
                    return Err(Error::parse(format!(
                        "{}: unknown statistic `{s}`; use rms or significant",
                        f("statistic")
                    )))
                }
            }
        }
    };
    let point = match (c.point.as_deref(), measure.quantity().at_point()) {
        (Some("*"), true) => PointSelection::All,
        (Some(p), true) => PointSelection::Named(p.into()),
        (None, true) => {
            return Err(Error::Missing {
                field: f("point"),
                hint: format!(
                    "`{}` is evaluated at a point: give a point name or \"*\"",
                    c.quantity
                ),
            })
        }
        (_, false) => PointSelection::None,
    };
    let default_unit = match measure {
        m if m.is_probability() => "1",
        Measure::Mii { .. } => "per_minute",
        Measure::Rms(q) | Measure::Significant(q) => q.unit(),
        _ => "1",
    };
    let unit_name = c.unit.as_deref().unwrap_or(default_unit);
    let unit = DisplayUnit::from_name(unit_name).ok_or_else(|| {
        Error::parse(format!(
            "{}: unknown unit `{unit_name}`; use g, m/s2, deg, rad, deg/s, rad/s, deg/s2, rad/s2, m, \
             m/s, N.m, 1, percent or per_minute",
            f("unit")
        ))
    })?;
    if unit.si != default_unit {
        return Err(Error::Invalid {
            field: f("unit"),
            value: unit_name.to_string(),
            allowed: format!(
                "a unit of {} for the {} of {} (SI {default_unit})",
                match default_unit {
                    "m/s2" => "acceleration: g or m/s2",
                    "rad" => "angle: deg or rad",
                    "rad/s" => "angular velocity: deg/s or rad/s",
                    "rad/s2" => "angular acceleration: deg/s2 or rad/s2",
                    "1" => "a fraction: 1 or percent",
                    "m" => "length: m",
                    "m/s" => "velocity: m/s",
                    "N.m" => "moment: N.m",
                    _ => "rate: per_minute",
                },
                measure.statistic(),
                c.quantity
            ),
        });
    }
    let limit = require_positive(&f("limit"), c.limit, unit.name)? * unit.factor;
    if measure.is_probability() && limit > 1.0 {
        return Err(Error::out_of_range(
            f("limit"),
            c.limit,
            "a probability: at most 1 (or 100 percent)",
        ));
    }
    let name = c.name.clone().unwrap_or_else(|| match &point {
        PointSelection::Named(p) => format!("{} {} at {p}", c.quantity, measure.statistic()),
        _ => format!("{} {}", c.quantity, measure.statistic()),
    });
    Ok(Criterion {
        name,
        measure,
        point,
        limit,
        unit,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_sets_carry_the_tables() {
        for n in BUILTIN_SETS {
            let s = CriteriaSet::builtin(n, 88.0).unwrap();
            assert!(!s.criteria.is_empty(), "{n}");
        }
        let fc = CriteriaSet::builtin("nordforsk-fast-craft", 88.0).unwrap();
        assert!((fc.criteria[0].limit - 0.65 * GRAVITY).abs() < 1e-12);
        assert!((fc.criteria[3].limit - 4f64.to_radians()).abs() < 1e-12);
        // Merchant FP acceleration: 0.275 g up to 100 m, 0.05 g from 330 m, linear between.
        let at = |l: f64| {
            CriteriaSet::builtin("nordforsk-merchant", l)
                .unwrap()
                .criteria[0]
                .limit
                / GRAVITY
        };
        assert!((at(88.0) - 0.275).abs() < 1e-12 && (at(400.0) - 0.05).abs() < 1e-12);
        assert!((at(215.0) - 0.1625).abs() < 1e-12);
        assert!(CriteriaSet::builtin("nordforsk-yacht", 88.0).is_none());
    }

    #[test]
    fn user_sets_parse_with_units_and_fail_clearly() {
        let s = CriteriaSet::from_toml(
            r#"
name = "mine"
[[criterion]]
quantity = "roll"
limit = 3.0
unit = "deg"
[[criterion]]
quantity = "msi"
point = "*"
limit = 10
unit = "percent"
hours = 4
"#,
        )
        .unwrap();
        assert!((s.criteria[0].limit - 3f64.to_radians()).abs() < 1e-12);
        assert_eq!(s.criteria[0].point, PointSelection::None);
        assert_eq!(s.criteria[1].measure, Measure::Msi { hours: 4.0 });
        assert!((s.criteria[1].limit - 0.1).abs() < 1e-12);
        let err = |t: &str| CriteriaSet::from_toml(t).unwrap_err().to_string();
        let base = "name = \"x\"\n[[criterion]]\n";
        assert!(err(&format!("{base}quantity = \"rol\"\nlimit = 1\n"))
            .contains("unknown quantity `rol`"));
        assert!(
            err(&format!("{base}quantity = \"roll\"\nlimit = -1\n")).contains("criterion[0].limit")
        );
        assert!(err(&format!(
            "{base}quantity = \"heave\"\nlimit = 1\nunit = \"ft\"\n"
        ))
        .contains("unknown unit"));
        assert!(err(&format!(
            "{base}quantity = \"vertical_acceleration\"\nlimit = 1\n"
        ))
        .contains("criterion[0].point"));
        assert!(err(&format!(
            "{base}quantity = \"slamming\"\npoint = \"FP\"\nlimit = 3\n"
        ))
        .contains("at most 1"));
        assert!(err(&format!(
            "{base}quantity = \"roll\"\nlimit = 1\ncolour = 2\n"
        ))
        .contains("colour"));
        assert!(err("name = \"x\"\n").contains("at least one"));
    }
}
