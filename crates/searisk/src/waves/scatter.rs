//! Wave scatter diagrams (H_s × T_z occurrences): the one place where a diagram is validated and
//! normalised, and the built-in North Atlantic climates.
//!
//! Every user of a diagram — percentage operability, the long-term sums of a profile, the SGISC
//! Level 2 surf-riding check — takes a [`Scatter`], and the only way to make one is
//! [`Scatter::new`], so a diagram is checked once, where it enters the library.
//!
//! **Validation:** H_s in (0, 30] m, T_z in [1, 30] s, weights finite and ≥ 0 with at least one
//! positive, each (H_s, T_z) cell once, at least one cell. Errors name the source, the data row,
//! the field (`hs_m`, `tz_s`, `probability`, the CSV columns), the value and the allowed range.
//!
//! **Normalisation** cannot overflow: every weight is divided by the largest one first (so each
//! lies in [0, 1] and their sum is at most the number of cells), then by that sum. Weights of
//! 1e308 give the same diagram as weights of 1; a sum taken first would be infinite and every
//! probability 0.
//!
//! **Built-in `iacs-north-atlantic`:** IACS Recommendation No. 34 (Standard Wave Data, Rev.1
//! 2001), the North Atlantic table (Global Wave Statistics areas 8, 9, 15 and 16): occurrences
//! per 100 000 observations, H_s classes 1 m wide with mid-points 0.5 … 16.5 m, T_z classes
//! 1 s wide with mid-points 1.5 … 18.5 s. It is the table that IMO MSC.1/Circ.1652 prescribes
//! for the surf-riding/broaching Level 2 check. The table is compiled in from
//! `crates/searisk/data/iacs-rec34-north-atlantic.csv` (its header comments give the
//! transcription and its cross-check); tests check the printed row sums and the total of
//! 100 000, and that the copy equals `test-data/scatter/iacs-rec34-north-atlantic.csv`.
//!
//! **Built-in `dnv-north-atlantic`:** the joint model of DNV-RP-C205 (2010) §3.6.3 fitted to the
//! same IACS Rec. 34 data (Bitner-Gregersen): a three-parameter Weibull for H_s,
//! F(h) = 1 − exp(−((h − γ)/α)^β), with α = 3.041 m, β = 1.484, γ = 0.661 m, and a log-normal for
//! T_z given H_s with μ = E[ln T_z] = 0.70 + 1.27 h^0.131 and σ = 0.1334 + 0.0264 e^{−0.1906 h}.
//! The coefficients are [to verify against the primary text]: they could not be checked against
//! the RP here. It is discretised on the IACS class grid (H_s classes 1 m wide with mid-points
//! 0.5 … 16.5 m, T_z classes 1 s wide with mid-points 3.5 … 18.5 s) by integrating the
//! Weibull over each H_s class and the log-normal over each T_z class at eight H_s sub-points.

use std::sync::OnceLock;

use serde::Serialize;

use crate::error::{require_in, Error, Result};

/// One cell of a scatter diagram as read, before validation: class values and an occurrence
/// weight of any scale (a probability, a percentage, a count of observations).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RawCell {
    /// Significant wave height [m] (class value).
    pub hs_m: f64,
    /// Zero up-crossing period [s] (class value).
    pub tz_s: f64,
    /// Occurrence weight, ≥ 0, any scale.
    pub weight: f64,
}

/// One cell of a validated scatter diagram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScatterCell {
    /// Significant wave height [m] (class value).
    #[serde(rename = "hs_m")]
    pub hs: f64,
    /// Zero up-crossing period [s] (class value).
    #[serde(rename = "tz_s")]
    pub tz: f64,
    /// Probability of occurrence (the cells of a [`Scatter`] sum to 1).
    pub probability: f64,
}

/// A validated wave scatter diagram: at least one cell, distinct (H_s, T_z) cells in the order
/// given, positive probabilities summing to 1 (cells of weight 0 are left out), and the source
/// it came from (a file name or `builtin:NAME`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scatter {
    source: String,
    cells: Vec<ScatterCell>,
}

/// Allowed H_s: (0, HS_MAX_M] m.
pub const HS_MAX_M: f64 = 30.0;
/// Allowed T_z: [TZ_MIN_S, TZ_MAX_S] s.
pub const TZ_MIN_S: f64 = 1.0;
/// Allowed T_z: [TZ_MIN_S, TZ_MAX_S] s.
pub const TZ_MAX_S: f64 = 30.0;

impl Scatter {
    /// Validates `cells` and normalises their weights to probabilities summing to 1 (see the
    /// module documentation). `source` names the diagram in errors and outputs; errors give
    /// the 1-based data row of the cell in the order given.
    pub fn new(
        source: impl Into<String>,
        cells: impl IntoIterator<Item = RawCell>,
    ) -> Result<Self> {
        let source = source.into();
        let cells: Vec<RawCell> = cells.into_iter().collect();
        if cells.is_empty() {
            return Err(Error::Missing {
                field: format!("{source}: scatter cells"),
                hint: "give at least one row hs_m,tz_s,probability".into(),
            });
        }
        let field = |k: usize, name: &str| format!("{source}, data row {}: {name}", k + 1);
        for (k, c) in cells.iter().enumerate() {
            require_in(&field(k, "hs_m"), c.hs_m, 0.0, HS_MAX_M, true, "m")?;
            require_in(&field(k, "tz_s"), c.tz_s, TZ_MIN_S, TZ_MAX_S, false, "s")?;
            if !(c.weight.is_finite() && c.weight >= 0.0) {
                return Err(Error::out_of_range(
                    field(k, "probability"),
                    c.weight,
                    "a finite value >= 0 (any scale: normalised to sum 1)",
                ));
            }
        }
        let mut order: Vec<usize> = (0..cells.len()).collect();
        let key = |k: usize| (cells[k].hs_m, cells[k].tz_s);
        order.sort_by(|&a, &b| {
            let ((ha, ta), (hb, tb)) = (key(a), key(b));
            ha.total_cmp(&hb).then(ta.total_cmp(&tb)).then(a.cmp(&b))
        });
        if let Some(w) = order.windows(2).find(|w| key(w[0]) == key(w[1])) {
            let (h, t) = key(w[0]);
            return Err(Error::Inconsistent(format!(
                "{source}: data rows {} and {} are the same cell (hs_m = {h}, tz_s = {t}); give \
                 each sea state once",
                w[0] + 1,
                w[1] + 1
            )));
        }
        // Divide by the largest weight first: the scaled weights are in [0, 1] and their sum
        // is at most the number of cells, so nothing overflows.
        let max = cells.iter().map(|c| c.weight).fold(0.0, f64::max);
        if max <= 0.0 {
            return Err(Error::out_of_range(
                format!("{source}: probability (largest of the diagram)"),
                max,
                "> 0: at least one cell with a positive probability",
            ));
        }
        let total: f64 = cells.iter().map(|c| c.weight / max).sum();
        Ok(Scatter {
            source,
            cells: cells
                .iter()
                .filter(|c| c.weight > 0.0)
                .map(|c| ScatterCell {
                    hs: c.hs_m,
                    tz: c.tz_s,
                    probability: c.weight / max / total,
                })
                .collect(),
        })
    }

    /// Where the diagram came from: a file name, or `builtin:NAME`.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The cells (probabilities summing to 1).
    pub fn cells(&self) -> &[ScatterCell] {
        &self.cells
    }

    /// The cells, in order.
    pub fn iter(&self) -> std::slice::Iter<'_, ScatterCell> {
        self.cells.iter()
    }

    /// Number of cells (at least 1).
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Always false: a diagram has at least one cell.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// The distinct T_z class values, ascending.
    pub fn tz_classes(&self) -> Vec<f64> {
        let mut tzs: Vec<f64> = self.cells.iter().map(|c| c.tz).collect();
        tzs.sort_by(f64::total_cmp);
        tzs.dedup();
        tzs
    }
}

impl<'a> IntoIterator for &'a Scatter {
    type Item = &'a ScatterCell;
    type IntoIter = std::slice::Iter<'a, ScatterCell>;
    fn into_iter(self) -> Self::IntoIter {
        self.cells.iter()
    }
}

/// A built-in diagram: its name (`builtin:NAME` in profiles, `--builtin NAME` on the command
/// line) and its provenance in one line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Builtin {
    /// Name.
    pub name: &'static str,
    /// Source, for output headers.
    pub description: &'static str,
}

/// The built-in diagrams.
pub const BUILTINS: [Builtin; 2] = [
    Builtin {
        name: "iacs-north-atlantic",
        description: "IACS Rec. 34 Rev.1 (2001) standard wave data, North Atlantic (GWS areas 8, 9, 15, 16), \
                      the table of IMO MSC.1/Circ.1652; occurrences per 100 000 normalised to 1",
    },
    Builtin {
        name: "dnv-north-atlantic",
        description: "DNV-RP-C205 North Atlantic joint model (Weibull Hs, log-normal Tz|Hs) on the IACS \
                      class grid; coefficients [to verify against the primary text]",
    },
];

/// The IACS Rec. 34 North Atlantic table as compiled in (CSV: `hs_m` then one column per T_z
/// class mid-point, occurrences per 100 000; `#` lines are provenance comments).
pub const IACS_NORTH_ATLANTIC_CSV: &str = include_str!("../../data/iacs-rec34-north-atlantic.csv");

/// A built-in diagram by name ([`BUILTINS`]), made on first use.
pub fn builtin(name: &str) -> Result<&'static Scatter> {
    static IACS: OnceLock<Result<Scatter>> = OnceLock::new();
    static DNV: OnceLock<Result<Scatter>> = OnceLock::new();
    let made = match name {
        "iacs-north-atlantic" => IACS.get_or_init(|| {
            Scatter::new(
                "builtin:iacs-north-atlantic",
                parse_matrix(IACS_NORTH_ATLANTIC_CSV, "builtin:iacs-north-atlantic")?,
            )
        }),
        "dnv-north-atlantic" => DNV.get_or_init(|| {
            let (h, t) = iacs_class_edges();
            Scatter::new(
                "builtin:dnv-north-atlantic",
                DNV_NORTH_ATLANTIC.discretise(&h, &t),
            )
        }),
        other => {
            let names: Vec<&str> = BUILTINS.iter().map(|b| b.name).collect();
            return Err(Error::Inconsistent(format!(
                "built-in scatter `{other}`: allowed {}",
                names.join(", ")
            )));
        }
    };
    made.as_ref().map_err(Clone::clone)
}

/// The one-line provenance of a built-in diagram.
pub fn builtin_description(name: &str) -> Option<&'static str> {
    BUILTINS
        .iter()
        .find(|b| b.name == name)
        .map(|b| b.description)
}

/// Parses a diagram printed as a matrix: a column row `hs_m,<T_z>,<T_z>,…` and one row per H_s
/// class (`<H_s>,<weight>,…`); `#` lines and blank lines are skipped.
fn parse_matrix(text: &str, source: &str) -> Result<Vec<RawCell>> {
    let num = |s: &str, what: &str, line: usize| -> Result<f64> {
        s.trim().parse::<f64>().map_err(|_| {
            Error::parse(format!(
                "{source}: line {line}: {what} `{}` is not a number",
                s.trim()
            ))
        })
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (n, head) = lines
        .next()
        .ok_or_else(|| Error::parse(format!("{source}: no column row hs_m,<tz_s>,…")))?;
    let mut cols = head.split(',');
    if cols.next().map(str::trim) != Some("hs_m") {
        return Err(Error::parse(format!(
            "{source}: line {}: the first column must be hs_m",
            n + 1
        )));
    }
    let tzs = cols
        .map(|c| num(c, "tz_s", n + 1))
        .collect::<Result<Vec<f64>>>()?;
    let mut cells = Vec::new();
    for (n, l) in lines {
        let mut f = l.split(',');
        let hs = num(f.next().unwrap_or(""), "hs_m", n + 1)?;
        let w: Vec<f64> = f
            .map(|c| num(c, "probability", n + 1))
            .collect::<Result<_>>()?;
        if w.len() != tzs.len() {
            return Err(Error::parse(format!(
                "{source}: line {}: {} values for {} tz_s columns",
                n + 1,
                w.len(),
                tzs.len()
            )));
        }
        cells.extend(tzs.iter().zip(w).map(|(&tz, weight)| RawCell {
            hs_m: hs,
            tz_s: tz,
            weight,
        }));
    }
    Ok(cells)
}

/// The DNV-RP-C205 North Atlantic joint model parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct JointModel {
    /// Weibull scale α [m].
    pub alpha: f64,
    /// Weibull shape β.
    pub beta: f64,
    /// Weibull location γ [m].
    pub gamma: f64,
    /// μ = a0 + a1 h^a2.
    pub a: [f64; 3],
    /// σ = b0 + b1 e^{b2 h}.
    pub b: [f64; 3],
}

/// DNV-RP-C205 (2010) §3.6.3 North Atlantic coefficients [to verify against the primary text].
pub const DNV_NORTH_ATLANTIC: JointModel = JointModel {
    alpha: 3.041,
    beta: 1.484,
    gamma: 0.661,
    a: [0.70, 1.27, 0.131],
    b: [0.1334, 0.0264, -0.1906],
};

impl JointModel {
    /// Weibull CDF of H_s.
    pub fn hs_cdf(&self, h: f64) -> f64 {
        if h <= self.gamma {
            0.0
        } else {
            1.0 - (-((h - self.gamma) / self.alpha).powf(self.beta)).exp()
        }
    }

    /// (μ, σ) of ln T_z given H_s = h.
    pub fn tz_log_params(&self, h: f64) -> (f64, f64) {
        (
            self.a[0] + self.a[1] * h.powf(self.a[2]),
            self.b[0] + self.b[1] * (self.b[2] * h).exp(),
        )
    }

    /// CDF of T_z given H_s = h.
    pub fn tz_cdf(&self, t: f64, h: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        let (mu, sigma) = self.tz_log_params(h);
        0.5 * libm::erfc(-(t.ln() - mu) / (sigma * std::f64::consts::SQRT_2))
    }

    /// The model on class grids: H_s classes [h, h + dh) from `hs_edges`, T_z classes from
    /// `tz_edges`; each cell's probability integrated (not normalised: the sum is the share of
    /// the model inside the grid). Cells of probability 0 are left out.
    pub fn discretise(&self, hs_edges: &[f64], tz_edges: &[f64]) -> Vec<RawCell> {
        const SUB: usize = 8;
        let mut cells = Vec::new();
        for hw in hs_edges.windows(2) {
            let (h0, h1) = (hw[0], hw[1]);
            // Split the H_s class into SUB equal slices, each weighted by its probability.
            let mut tz_p = vec![0.0; tz_edges.len() - 1];
            for k in 0..SUB {
                let a = h0 + (h1 - h0) * k as f64 / SUB as f64;
                let b = h0 + (h1 - h0) * (k + 1) as f64 / SUB as f64;
                let ph = self.hs_cdf(b) - self.hs_cdf(a);
                if ph <= 0.0 {
                    continue;
                }
                let hm = 0.5 * (a + b);
                for (p, tw) in tz_p.iter_mut().zip(tz_edges.windows(2)) {
                    *p += ph * (self.tz_cdf(tw[1], hm) - self.tz_cdf(tw[0], hm));
                }
            }
            for (p, tw) in tz_p.iter().zip(tz_edges.windows(2)) {
                if *p > 0.0 {
                    cells.push(RawCell {
                        hs_m: 0.5 * (h0 + h1),
                        tz_s: 0.5 * (tw[0] + tw[1]),
                        weight: *p,
                    });
                }
            }
        }
        cells
    }
}

/// The IACS class grid of the DNV model: H_s 0–17 m in 1 m classes, T_z 3–19 s in 1 s classes.
pub fn iacs_class_edges() -> (Vec<f64>, Vec<f64>) {
    (
        (0..=17).map(f64::from).collect(),
        (3..=19).map(f64::from).collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn raw(hs_m: f64, tz_s: f64, weight: f64) -> RawCell {
        RawCell { hs_m, tz_s, weight }
    }

    #[test]
    fn dnv_model_discretises_to_its_analytic_moments() {
        let m = DNV_NORTH_ATLANTIC;
        let (h, t) = iacs_class_edges();
        let raw = m.discretise(&h, &t);
        // The grid holds almost all of the model: the share outside (H_s > 17 m, T_z outside
        // 3–19 s) is small.
        let total: f64 = raw.iter().map(|c| c.weight).sum();
        assert!((total - 1.0).abs() < 2e-3, "{total}");
        // Mean H_s against the Weibull mean γ + αΓ(1 + 1/β) (class mid-points: within 0.02 m).
        let mean_h: f64 = raw.iter().map(|c| c.hs_m * c.weight).sum::<f64>() / total;
        let exact = m.gamma + m.alpha * libm::tgamma(1.0 + 1.0 / m.beta);
        assert!((mean_h - exact).abs() < 0.02, "{mean_h} vs {exact}");
        // T_z given H_s = 3 m: median e^μ.
        let (mu, _) = m.tz_log_params(3.0);
        assert!((m.tz_cdf(mu.exp(), 3.0) - 0.5).abs() < 1e-12);
        let n = builtin("dnv-north-atlantic").unwrap();
        assert_eq!(n.source(), "builtin:dnv-north-atlantic");
        let s: f64 = n.iter().map(|c| c.probability).sum();
        assert!((s - 1.0).abs() < 1e-12);
        // Most common sea state of the North Atlantic: H_s 1.5–2.5 m, T_z 6.5–8.5 s.
        let top = n
            .iter()
            .max_by(|a, b| a.probability.total_cmp(&b.probability))
            .unwrap();
        assert!(
            (1.5..=2.5).contains(&top.hs) && (6.5..=8.5).contains(&top.tz),
            "{top:?}"
        );
    }

    #[test]
    fn iacs_table_matches_its_printed_row_sums_and_total() {
        let cells = parse_matrix(IACS_NORTH_ATLANTIC_CSV, "iacs").unwrap();
        assert_eq!(cells.len(), 17 * 18);
        // Row sums as printed in the table (rounded to whole occurrences per 100 000).
        let printed = [
            3050.0, 22575.0, 23810.0, 19128.0, 13289.0, 8328.0, 4806.0, 2586.0, 1309.0, 626.0,
            285.0, 124.0, 51.0, 21.0, 8.0, 3.0, 1.0,
        ];
        for (k, want) in printed.iter().enumerate() {
            let hs = 0.5 + k as f64;
            let got: f64 = cells
                .iter()
                .filter(|c| c.hs_m == hs)
                .map(|c| c.weight)
                .sum();
            assert!((got - want).abs() <= 1.0, "Hs {hs}: {got} vs {want}");
        }
        // The total is 100 000 within the 0.1 the cells are printed to.
        let total: f64 = cells.iter().map(|c| c.weight).sum();
        assert!((total - 100_000.0).abs() <= 0.1, "{total}");
        // T_z classes 1.5 … 18.5 s.
        let tzs: Vec<f64> = cells[..18].iter().map(|c| c.tz_s).collect();
        assert_eq!(tzs, (0..18).map(|k| 1.5 + k as f64).collect::<Vec<_>>());
        // The built-in: normalised, the zero cells left out, the commonest cell H_s 1.5 m,
        // T_z 7.5 s (7738.0 per 100 000).
        let s = builtin("iacs-north-atlantic").unwrap();
        assert_eq!(s.source(), "builtin:iacs-north-atlantic");
        assert_eq!(s.len(), cells.iter().filter(|c| c.weight > 0.0).count());
        let sum: f64 = s.iter().map(|c| c.probability).sum();
        assert!((sum - 1.0).abs() < 1e-12, "{sum}");
        let top = s
            .iter()
            .max_by(|a, b| a.probability.total_cmp(&b.probability))
            .unwrap();
        assert_eq!((top.hs, top.tz), (1.5, 7.5));
        assert!((top.probability - 7738.0 / total).abs() < 1e-15);
        assert!(builtin_description("iacs-north-atlantic")
            .unwrap()
            .contains("Rec. 34"));
    }

    #[test]
    fn the_compiled_table_is_the_test_data_copy() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../test-data/scatter/iacs-rec34-north-atlantic.csv"
        );
        let copy = std::fs::read(path).expect("test-data copy of the IACS table");
        assert!(
            copy == IACS_NORTH_ATLANTIC_CSV.as_bytes(),
            "crates/searisk/data/iacs-rec34-north-atlantic.csv and test-data/scatter/ differ"
        );
    }

    #[test]
    fn huge_weights_normalise_as_small_ones() {
        let w = [0.4, 0.35, 0.2, 0.05];
        let at = |k: usize| (0.5 + k as f64, 5.5 + k as f64);
        // Weights p / 0.4 × scale: with scale 1e308 they are 1e308 … 1.25e307 and their plain
        // sum (2.5e308) overflows.
        let make = |scale: f64| {
            Scatter::new(
                "t",
                w.iter()
                    .enumerate()
                    .map(|(k, p)| raw(at(k).0, at(k).1, p / 0.4 * scale)),
            )
            .unwrap()
        };
        let one = make(0.4);
        assert_eq!(
            w.iter().map(|p| p / 0.4 * 1e308).sum::<f64>(),
            f64::INFINITY
        );
        for scale in [1e308, f64::MAX, 1e-300] {
            let big = make(scale);
            for (a, b) in one.iter().zip(big.iter()) {
                assert!(
                    (a.probability - b.probability).abs() <= 1e-12,
                    "{scale}: {a:?} vs {b:?}"
                );
            }
        }
        // All equal: exactly the same as weights of 1.
        let same = |v: f64| Scatter::new("t", (0..4).map(|k| raw(at(k).0, at(k).1, v))).unwrap();
        assert_eq!(same(1e308).cells(), same(1.0).cells());
        assert_eq!(same(f64::MAX).cells()[0].probability, 0.25);
    }

    #[test]
    fn bad_scatter_is_refused_naming_row_field_value_and_range() {
        let ok = raw(1.5, 6.5, 2.0);
        let err = |cells: &[RawCell]| Scatter::new("s.csv", cells.to_vec()).unwrap_err();
        let e = err(&[
            ok,
            RawCell {
                hs_m: f64::NAN,
                ..ok
            },
        ])
        .to_string();
        assert_eq!(
            e,
            "s.csv, data row 2: hs_m = NaN is out of range: allowed (0, 30] m"
        );
        let e = err(&[RawCell { hs_m: 0.0, ..ok }]).to_string();
        assert!(e.contains("hs_m = 0"), "{e}");
        let e = err(&[RawCell { tz_s: -1.0, ..ok }]).to_string();
        assert!(
            e.contains("data row 1: tz_s = -1") && e.contains("[1, 30] s"),
            "{e}"
        );
        for bad in [-1.0, f64::NAN, f64::INFINITY] {
            let e = err(&[ok, RawCell { weight: bad, ..ok }]).to_string();
            assert!(
                e.contains("data row 2: probability") && e.contains(">= 0"),
                "{e}"
            );
        }
        let e = err(&[RawCell { weight: 0.0, ..ok }]).to_string();
        assert!(e.contains("probability") && e.contains("> 0"), "{e}");
        let e = err(&[ok, raw(2.5, 6.5, 1.0), ok]).to_string();
        assert!(e.contains("data rows 1 and 3"), "{e}");
        let e = err(&[]).to_string();
        assert!(e.contains("s.csv: scatter cells"), "{e}");
        let e = builtin("nowhere").unwrap_err().to_string();
        assert!(
            e.contains("iacs-north-atlantic") && e.contains("dnv-north-atlantic"),
            "{e}"
        );
        // Zero cells are left out; the rest keep their order.
        let s = Scatter::new("t", [raw(2.5, 7.5, 1.0), raw(3.5, 8.5, 0.0), ok]).unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(
            (s.cells()[1].hs, s.cells()[1].probability),
            (1.5, 2.0 / 3.0)
        );
        assert_eq!(s.tz_classes(), vec![6.5, 7.5]);
    }

    #[test]
    fn matrix_parser_names_the_line() {
        let e = parse_matrix("# c\nhs_m,5.5,6.5\n1.5,1,x\n", "m").unwrap_err();
        assert!(
            e.to_string().contains("line 3") && e.to_string().contains("`x`"),
            "{e}"
        );
        let e = parse_matrix("hs_m,5.5\n1.5,1,2\n", "m").unwrap_err();
        assert!(e.to_string().contains("2 values for 1"), "{e}");
        assert!(parse_matrix("tz,5.5\n", "m").is_err());
        assert!(parse_matrix("", "m").is_err());
    }
}
