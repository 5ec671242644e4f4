//! Calm-water manoeuvring coefficients of the broaching models (docs/decisions.md#d-br-13): the
//! `[manoeuvring]` table of the ship file, its named hydrodynamic derivatives, and the estimate
//! from main particulars used when the table gives none.
//!
//! A coefficient is named like the PMM literature names it, `AXIS_PRODUCT`: the axis is `X`,
//! `Y`, `K` or `N` (surge force, sway force, roll moment, yaw moment), and the product is a
//! string of the motion variables `u`, `v`, `p`, `r` and `phi`, where `|…|` takes the absolute
//! value of the product inside it. `Y_|u|v` multiplies |u|·v, `N_r|r|` r·|r|, `K_phi|uv|`
//! φ·|u·v|, `K_phiphiphi` φ³. Acceleration derivatives end in `dot`: `Y_vdot`, `Y_pdot`,
//! `Y_rdot`, `K_vdot`, `K_pdot`, `K_rdot`, `N_vdot`, `N_pdot`, `N_rdot`. Values are in SI.
//!
//! **Axes:** the project's (x forward, y to port, z up; p, r and φ positive by the right-hand
//! rule, so φ > 0 is starboard down and r > 0 turns the bow to port). Coefficients published in
//! the z-down frame convert by the parity rule of docs/decisions.md#d-br-13. The origin O of the
//! coefficients lies on the calm waterline at `origin_x_m` from amidships.
//!
//! ```toml
//! [manoeuvring]
//! origin_x_m = -1.96                  # O from amidships (default: the ship's lcg_m, or 0)
//! radius_gyration_yaw_m = 11.5        # k_zz (default 0.25 lpp_m)
//! [manoeuvring.coefficients]
//! "Y_vdot" = -3.93e5
//! "N_|u|r" = -4.71e6
//! ```
//!
//! Surge added mass and resistance come from `[propulsion]`, so that at χ = 0 the surge
//! equation is the surf-riding check's (docs/decisions.md#d-br-9). When the table gives no
//! coefficients, [`estimate`] supplies them (Clarke, Gedling & Hine 1983 for sway and yaw; the
//! closed-form roll model for roll).

use std::collections::BTreeMap;

use crate::error::{require_in, Error, Result};
pub use crate::ship::spec::ManoeuvringSpec;

/// Which equation a force or moment belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// Surge force X.
    X = 0,
    /// Sway force Y.
    Y = 1,
    /// Roll moment K.
    K = 2,
    /// Yaw moment N.
    N = 3,
}

/// Motion variables a coefficient can multiply, in the order of [`Motion::values`].
const VARIABLES: [&str; 5] = ["u", "v", "p", "r", "phi"];

/// One factor of a product: a variable, or the absolute value of a product of variables.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Factor {
    Var(usize),
    Abs(Vec<usize>),
}

/// A hydrodynamic term: coefficient × product of motion variables, in one equation.
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// The equation.
    pub axis: Axis,
    /// The coefficient [SI].
    pub value: f64,
    factors: Vec<Factor>,
}

/// The motion variables u, v, p, r [m/s, rad/s] and φ [rad].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Surge velocity [m/s].
    pub u: f64,
    /// Sway velocity [m/s].
    pub v: f64,
    /// Roll rate [rad/s].
    pub p: f64,
    /// Yaw rate [rad/s].
    pub r: f64,
    /// Roll angle [rad].
    pub phi: f64,
}

impl Motion {
    fn values(&self) -> [f64; 5] {
        [self.u, self.v, self.p, self.r, self.phi]
    }
}

impl Term {
    /// The term's force or moment [N or N·m] at the given motion.
    pub fn eval(&self, m: &Motion) -> f64 {
        let x = m.values();
        self.factors.iter().fold(self.value, |acc, f| {
            acc * match f {
                Factor::Var(i) => x[*i],
                Factor::Abs(ids) => ids.iter().map(|i| x[*i]).product::<f64>().abs(),
            }
        })
    }
}

/// The acceleration derivatives, rows Y, K, N and columns v̇, ṗ, ṙ: `a[0]` = (Y_v̇, Y_ṗ, Y_ṙ),
/// `a[1]` = (K_v̇, K_ṗ, K_ṙ), `a[2]` = (N_v̇, N_ṗ, N_ṙ) [SI]. The hydrodynamic force is a·(v̇, ṗ, ṙ)ᵀ,
/// so the added inertia is −a.
pub type AccelerationDerivatives = [[f64; 3]; 3];

/// A parsed coefficient set.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Coefficients {
    /// Acceleration derivatives.
    pub acceleration: AccelerationDerivatives,
    /// Velocity and angle terms.
    pub terms: Vec<Term>,
}

impl Coefficients {
    /// Parses named coefficients; errors name the key and say what is allowed.
    pub fn parse(named: &BTreeMap<String, f64>) -> Result<Self> {
        let mut c = Coefficients::default();
        for (name, &value) in named {
            let field = format!("manoeuvring.coefficients.\"{name}\"");
            if !value.is_finite() {
                return Err(Error::out_of_range(field, value, "a finite value"));
            }
            let (axis, product) = split_name(name)?;
            if let Some(var) = product.strip_suffix("dot") {
                let col = match var {
                    "v" => 0,
                    "p" => 1,
                    "r" => 2,
                    "u" => {
                        return Err(Error::Inconsistent(format!(
                        "{field}: the surge added mass comes from propulsion.added_mass_fraction"
                    )))
                    }
                    _ => return Err(bad_name(name)),
                };
                let row = match axis {
                    Axis::Y => 0,
                    Axis::K => 1,
                    Axis::N => 2,
                    Axis::X => return Err(bad_name(name)),
                };
                c.acceleration[row][col] = value;
            } else {
                c.terms.push(Term {
                    axis,
                    value,
                    factors: parse_product(product).ok_or_else(|| bad_name(name))?,
                });
            }
        }
        Ok(c)
    }

    /// The sum of the terms of each equation [X, Y, K, N] at the given motion.
    pub fn forces(&self, m: &Motion) -> [f64; 4] {
        let mut f = [0.0; 4];
        for t in &self.terms {
            f[t.axis as usize] += t.eval(m);
        }
        f
    }

    fn push(&mut self, name: &str, value: f64) {
        let (axis, product) = split_name(name).expect("built-in name"); // invariant: literal names
        let factors = parse_product(product).expect("built-in name"); // invariant: literal names
        self.terms.push(Term {
            axis,
            value,
            factors,
        });
    }
}

fn bad_name(name: &str) -> Error {
    Error::Inconsistent(format!(
        "manoeuvring coefficient \"{name}\" is not understood: write AXIS_PRODUCT with AXIS one of \
         X, Y, K, N and PRODUCT made of u, v, p, r, phi and |…| groups (e.g. \"Y_|u|v\", \
         \"N_r|r|\", \"K_phiphiphi\"), or an acceleration derivative such as \"N_rdot\""
    ))
}

fn split_name(name: &str) -> Result<(Axis, &str)> {
    let (a, rest) = name.split_once('_').ok_or_else(|| bad_name(name))?;
    let axis = match a {
        "X" => Axis::X,
        "Y" => Axis::Y,
        "K" => Axis::K,
        "N" => Axis::N,
        _ => return Err(bad_name(name)),
    };
    if rest.is_empty() {
        return Err(bad_name(name));
    }
    Ok((axis, rest))
}

/// Variables of a plain string ("uv", "phiu"), or None.
fn parse_vars(mut s: &str) -> Option<Vec<usize>> {
    let mut out = Vec::new();
    while !s.is_empty() {
        // The longest match, so that `phi` is not read as `p` followed by `hi`.
        let (i, n) = VARIABLES
            .iter()
            .enumerate()
            .filter(|(_, v)| s.starts_with(*v))
            .map(|(i, v)| (i, v.len()))
            .max_by_key(|&(_, n)| n)?;
        out.push(i);
        s = &s[n..];
    }
    Some(out)
}

fn parse_product(mut s: &str) -> Option<Vec<Factor>> {
    let mut out = Vec::new();
    while !s.is_empty() {
        if let Some(rest) = s.strip_prefix('|') {
            let end = rest.find('|')?;
            let ids = parse_vars(&rest[..end])?;
            if ids.is_empty() {
                return None;
            }
            out.push(Factor::Abs(ids));
            s = &rest[end + 1..];
        } else {
            let end = s.find('|').unwrap_or(s.len());
            out.extend(parse_vars(&s[..end])?.into_iter().map(Factor::Var));
            s = &s[end..];
        }
    }
    (!out.is_empty()).then_some(out)
}

/// The validated `[manoeuvring]` table.
#[derive(Debug, Clone, PartialEq)]
pub struct Manoeuvring {
    /// Source text.
    pub source: Option<String>,
    /// x of O from amidships [m] (None: at the centre of gravity).
    pub origin_x: Option<f64>,
    /// k_zz [m] (None: 0.25 L).
    pub radius_gyration_yaw: Option<f64>,
    /// The coefficients (None: estimate them).
    pub coefficients: Option<Coefficients>,
}

impl ManoeuvringSpec {
    /// Validates the table for a ship of length L [m].
    pub fn validate(&self, length: f64) -> Result<Manoeuvring> {
        let origin_x = self
            .origin_x_m
            .map(|x| {
                require_in(
                    "manoeuvring.origin_x_m",
                    x,
                    -length / 2.0,
                    length / 2.0,
                    false,
                    "m from amidships (within ±lpp_m/2)",
                )
            })
            .transpose()?;
        let radius_gyration_yaw = self
            .radius_gyration_yaw_m
            .map(|k| {
                require_in(
                    "manoeuvring.radius_gyration_yaw_m",
                    k,
                    0.0,
                    length,
                    true,
                    "m (0 to lpp_m)",
                )
            })
            .transpose()?;
        let coefficients = if self.coefficients.is_empty() {
            None
        } else {
            Some(Coefficients::parse(&self.coefficients)?)
        };
        Ok(Manoeuvring {
            source: self.source.clone(),
            origin_x,
            radius_gyration_yaw,
            coefficients,
        })
    }
}

/// Main particulars the estimate needs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EstimateInput {
    /// L [m].
    pub length: f64,
    /// Waterline breadth B [m].
    pub breadth: f64,
    /// Draught T [m].
    pub draught: f64,
    /// Block coefficient C_B.
    pub block_coefficient: f64,
    /// Water density ρ [kg/m³].
    pub rho: f64,
    /// Roll added inertia A₄₄ [kg·m²] (closed-form roll model).
    pub roll_added_inertia: f64,
    /// Linear roll damping B₄₄ at the natural frequency [N·m·s/rad].
    pub roll_damping: f64,
    /// Quadratic roll damping B₂ [N·m·s²/rad²].
    pub roll_quadratic_damping: f64,
}

/// Coefficients estimated from main particulars, origin O on the waterline above G:
///
/// - sway and yaw, the linear regressions of Clarke, Gedling & Hine (1983), Trans. RINA 125,
///   in the prime system (forces on ½ρU²L², moments on ½ρU²L³, v′ = v/U, r′ = rL/U):
///   −Y′_v̇/π(T/L)² = 1 + 0.16C_B B/T − 5.1(B/L)²; −Y′_ṙ/π(T/L)² = 0.67B/L − 0.0033(B/T)²;
///   −N′_v̇/π(T/L)² = 1.1B/L − 0.041B/T; −N′_ṙ/π(T/L)² = 1/12 + 0.017C_B B/T − 0.33B/L;
///   −Y′_v/π(T/L)² = 1 + 0.4C_B B/T; −Y′_r/π(T/L)² = −1/2 + 2.2B/L − 0.08B/T;
///   −N′_v/π(T/L)² = 1/2 + 2.4T/L; −N′_r/π(T/L)² = 1/4 + 0.039B/T − 0.56B/L.
///   The velocity derivatives are linear in speed, so they become `Y_|u|v` = ½ρL²Y′_v,
///   `Y_|u|r` = ½ρL³Y′_r, `N_|u|v` = ½ρL³N′_v, `N_|u|r` = ½ρL⁴N′_r. The signs are unchanged by
///   the change of axes (each couples two sign-changing quantities). Some copies print 0.04
///   for the 0.041 of N′_v̇.
/// - roll, from the closed-form roll model: K_ṗ = −A₄₄, K_p = −B₄₄, K_p|p| = −B₂; and the sway
///   hull force acting at half draught below O, so each sway term has a roll twin
///   K = (T/2)·Y (K = −z·Y with z = −T/2).
///
/// The regressions are for displacement hulls at small drift; for a fast monohull and at
/// broaching yaw rates they are extrapolations, which the outputs say.
pub fn estimate(h: &EstimateInput) -> Coefficients {
    let (l, b, t, cb) = (h.length, h.breadth, h.draught, h.block_coefficient);
    let base = std::f64::consts::PI * (t / l).powi(2);
    let half_rho = 0.5 * h.rho;
    let yvdot = -base * (1.0 + 0.16 * cb * b / t - 5.1 * (b / l).powi(2)) * half_rho * l.powi(3);
    let yrdot = -base * (0.67 * b / l - 0.0033 * (b / t).powi(2)) * half_rho * l.powi(4);
    let nvdot = -base * (1.1 * b / l - 0.041 * b / t) * half_rho * l.powi(4);
    let nrdot = -base * (1.0 / 12.0 + 0.017 * cb * b / t - 0.33 * b / l) * half_rho * l.powi(5);
    let yv = -base * (1.0 + 0.4 * cb * b / t) * half_rho * l * l;
    let yr = -base * (-0.5 + 2.2 * b / l - 0.08 * b / t) * half_rho * l.powi(3);
    let nv = -base * (0.5 + 2.4 * t / l) * half_rho * l.powi(3);
    let nr = -base * (0.25 + 0.039 * b / t - 0.56 * b / l) * half_rho * l.powi(4);
    let lever = 0.5 * t;
    let mut c = Coefficients {
        acceleration: [
            [yvdot, 0.0, yrdot],
            [lever * yvdot, -h.roll_added_inertia, lever * yrdot],
            [nvdot, 0.0, nrdot],
        ],
        terms: Vec::new(),
    };
    for (name, v) in [
        ("Y_|u|v", yv),
        ("Y_|u|r", yr),
        ("K_|u|v", lever * yv),
        ("K_|u|r", lever * yr),
        ("N_|u|v", nv),
        ("N_|u|r", nr),
        ("K_p", -h.roll_damping),
        ("K_p|p|", -h.roll_quadratic_damping),
    ] {
        c.push(name, v);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn named(pairs: &[(&str, f64)]) -> BTreeMap<String, f64> {
        pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
    }

    #[test]
    fn names_parse_into_their_products() {
        let c = Coefficients::parse(&named(&[
            ("Y_|u|v", 2.0),
            ("N_r|r|", 3.0),
            ("K_phi|uv|", 5.0),
            ("K_phiphiphi", 7.0),
            ("X_vr", 11.0),
            ("N_phiu|r|", 13.0),
            ("K_phiuu", 23.0),
            ("N_rdot", -17.0),
            ("K_vdot", 19.0),
        ]))
        .unwrap();
        assert_eq!(c.acceleration[2][2], -17.0);
        assert_eq!(c.acceleration[1][0], 19.0);
        let m = Motion {
            u: 2.0,
            v: -3.0,
            p: 0.5,
            r: -0.25,
            phi: 0.1,
        };
        let f = c.forces(&m);
        assert!((f[0] - 11.0 * (-3.0) * (-0.25)).abs() < 1e-12);
        assert!((f[1] - 2.0 * 2.0 * (-3.0)).abs() < 1e-12);
        let k = 5.0 * 0.1 * 6.0 + 7.0 * 0.001 + 23.0 * 0.1 * 4.0;
        assert!((f[2] - k).abs() < 1e-12, "{} vs {k}", f[2]);
        let n = 3.0 * (-0.25) * 0.25 + 13.0 * 0.1 * 2.0 * 0.25;
        assert!((f[3] - n).abs() < 1e-12);
    }

    #[test]
    fn bad_names_and_values_are_refused_with_the_key() {
        for bad in ["Z_v", "Y_", "Y_w", "Y_|u", "Y_||", "X_vdot", "Y_udot", "Yv"] {
            let e = Coefficients::parse(&named(&[(bad, 1.0)])).unwrap_err();
            assert!(e.to_string().contains(bad), "{bad}: {e}");
        }
        let e = Coefficients::parse(&named(&[("Y_v", f64::NAN)])).unwrap_err();
        assert!(e.to_string().contains("Y_v"), "{e}");
    }

    #[test]
    fn clarke_estimate_matches_a_hand_calculation() {
        // L 100, B 16, T 5, C_B 0.6: π(T/L)² = 7.854e-3; Y′_v = −7.854e-3·(1 + 0.4·0.6·3.2)
        // = −1.3886e-2; N′_r = −7.854e-3·(0.25 + 0.1248 − 0.0896) = −2.23995e-3.
        let h = EstimateInput {
            length: 100.0,
            breadth: 16.0,
            draught: 5.0,
            block_coefficient: 0.6,
            rho: 1025.0,
            roll_added_inertia: 1e6,
            roll_damping: 2e5,
            roll_quadratic_damping: 0.0,
        };
        let c = estimate(&h);
        let q = 0.5 * 1025.0;
        let m = Motion {
            u: 1.0,
            v: 1.0,
            ..Motion::default()
        };
        let f = c.forces(&m);
        assert!(
            (f[1] / (-1.3886e-2 * q * 1e4) - 1.0).abs() < 1e-4,
            "{}",
            f[1]
        );
        // Roll twin at half draught.
        assert!((f[2] - 2.5 * f[1]).abs() < 1e-6 * f[1].abs());
        let r = Motion {
            u: 1.0,
            r: 1.0,
            ..Motion::default()
        };
        assert!((c.forces(&r)[3] / (-2.23995e-3 * q * 1e8) - 1.0).abs() < 1e-4);
        // Straight-line stability of the estimate: C = Y_v N_r − N_v (Y_r − m u) > 0 needs the
        // usual signs (Y_v, N_r < 0, N_v < 0 destabilising Munk moment).
        assert!(f[3] < 0.0 && c.acceleration[2][2] < 0.0 && c.acceleration[0][0] < 0.0);
        assert_eq!(c.acceleration[1][1], -1e6);
    }
}
