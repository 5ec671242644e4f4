//! The refined closed form (`--model refined`): the report's closed form, refined on a
//! strip-theory parametric study as its §4.3.1 plans (docs/refined-model.md).
//!
//! # Physics first: the equivalent box that has the ship's waterplane
//! The report's box (eqs. 1.1–1.13) has the breadth C_B·B₀ and the draught T: it carries the
//! displacement, but its waterplane, and so its heave stiffness ρgA_wp, is C_B/C_wp of the ship's
//! (0.67 on a Wigley hull), and its pitch stiffness and inertia are those of a homogeneous box
//! (k_yy = L/√12). The refined model keeps the report's equations and changes what they are
//! applied to (docs/decisions.md#d-rf-1):
//! - **Heave**: the box of breadth B_r = C_wp·B₀ (the waterplane area) and draught
//!   T_r = C_B·T/C_wp (so that it still carries ∇): the restoring, mass, Froude–Krylov decay
//!   e^{−kT_r} ≈ 1 − kT_r, Smith factor and radiation of eqs. (1.5)–(1.13) on that box, with the
//!   added mass μ_a times the box's (the report's box has a₃₃ equal to its mass, hence its
//!   1 − 2kTα²) and the radiation damping μ_b times the box's:
//!   H₃ = 1/[1 − (1 + μ_a)kT_rα² + iμ_b A²/(kB_rα²)], E₃ = (1 − kT_r) + iμ_b A²/(kB_rα³).
//! - **Pitch**: its own resonance, with the waterplane's inertia I_L = c_IL·B₀L³ and the ship's
//!   k_yy: C₅₅ = ρgI_L, I₅₅ = ρ∇k_yy², A₅₅ = μ_a5·ρ∇·I_L/A_wp (added mass distributed like the
//!   waterplane), so that ϖ²(I₅₅ + A₅₅)/C₅₅ = kα²T_r(C_wp k_yy²/(c_IL L²) + μ_a5). c_IL comes from
//!   C_wp alone through the waterline of the hull generator, b(ξ) ∝ 1 − |ξ|^p with
//!   p/(p + 1) = C_wp, for which c_IL = p/(12(p + 3)) (1/12 for the box). On the report's box
//!   (C_wp = C_B, c_IL = C_B/12, k_yy = L/√12, μ = 1) every refined equation is the report's.
//! - **Roll**: μ_a4 on the added inertia 0.014ρLB⁴ (R4) and μ_b4 on the Frank-fit wave damping
//!   (R7, and through Haskind on the excitation R5).
//! - **VBM**: μ_m on eq. (3.1).
//!
//! # Then smooth corrections, fitted
//! Each factor is μ = exp(θ·x) with the features x = (1, Fn, B₀/T − 4, C_B − 0.5, C_wp − 0.75,
//! cos β) ([`FEATURES`]); θ is fitted by `searisk refine` on strip-theory results of whole hull
//! families, with other whole families held out (crate::study::refine), and written to a
//! [`Refinement`] file. The factors are clamped to [`FACTOR_RANGE`] so that no extrapolation
//! can drive the model to nonsense; a ship outside the training range gets a warning.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::encounter::Kinematics;
use super::vertical::VerticalTransfer;
use crate::error::{Error, Result};
use crate::numerics::{pitch_shape, sinc};
use crate::ship::ModelCache;
use crate::Ship;

/// The keys of a refinement file's training ranges.
pub const RANGE_KEYS: [&str; 4] = ["froude", "b_over_t", "cb", "cwp"];

/// The features of the correction functions, in the order of every coefficient vector.
pub const FEATURES: [&str; 6] = [
    "1",
    "froude",
    "b_over_t - 4",
    "cb - 0.5",
    "cwp - 0.75",
    "cos_beta",
];

/// Every factor is clamped to this range (the box's value is 1).
pub const FACTOR_RANGE: (f64, f64) = (0.1, 10.0);

/// The refinement the project ships (`--model refined` without `[model] refinement`), made by
/// `searisk refine` (docs/refined-model.md; its header holds the split and the errors).
pub const BUILTIN_TOML: &str = include_str!("../../data/refinement.toml");

/// The factors of the refined model, one per physical quantity refined.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Factor {
    /// μ_a: heave added mass over the box's.
    HeaveAddedMass,
    /// μ_b: heave radiation damping (and diffraction) over the box's.
    HeaveDamping,
    /// μ_a5: pitch added inertia over the waterplane-distributed box's.
    PitchAddedInertia,
    /// μ_b5: pitch damping over the box's.
    PitchDamping,
    /// μ_a4: roll added inertia over R4's 0.014ρLB⁴.
    RollAddedInertia,
    /// μ_b4: roll wave damping over R7's.
    RollDamping,
    /// μ_m: the VBM of eq. (3.1).
    Vbm,
}

impl Factor {
    /// All factors, in file order.
    pub const ALL: [Factor; 7] = [
        Factor::HeaveAddedMass,
        Factor::HeaveDamping,
        Factor::PitchAddedInertia,
        Factor::PitchDamping,
        Factor::RollAddedInertia,
        Factor::RollDamping,
        Factor::Vbm,
    ];

    /// The fixed key in a refinement file.
    pub fn key(&self) -> &'static str {
        match self {
            Factor::HeaveAddedMass => "heave_added_mass",
            Factor::HeaveDamping => "heave_damping",
            Factor::PitchAddedInertia => "pitch_added_inertia",
            Factor::PitchDamping => "pitch_damping",
            Factor::RollAddedInertia => "roll_added_inertia",
            Factor::RollDamping => "roll_damping",
            Factor::Vbm => "vbm",
        }
    }
}

/// A refinement file: the coefficients θ of every factor's exp(θ·x) and the ranges of the
/// training set (docs/refined-model.md, "File").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Refinement {
    /// File format version (1).
    pub format: u32,
    /// The feature names, [`FEATURES`] (checked).
    pub features: Vec<String>,
    /// θ per factor ([`Factor::key`]), one per feature.
    pub coefficients: std::collections::BTreeMap<String, Vec<f64>>,
    /// The training set's range of each feature but the constant (`froude`, `b_over_t`, `cb`,
    /// `cwp`): [min, max]; outside it the model warns.
    pub range: std::collections::BTreeMap<String, [f64; 2]>,
}

/// The coefficients of a parsed refinement, in [`Factor::ALL`] order.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coefficients(pub [[f64; 6]; 7]);

impl Coefficients {
    /// The report's closed form: every factor 1 (θ = 0).
    pub const REPORT: Coefficients = Coefficients([[0.0; 6]; 7]);

    /// The factors at the features `x`, clamped to [`FACTOR_RANGE`].
    pub fn factors(&self, x: &[f64; 6]) -> Factors {
        let mut f = [1.0; 7];
        for (fi, th) in f.iter_mut().zip(&self.0) {
            let s: f64 = th.iter().zip(x).map(|(a, b)| a * b).sum();
            *fi = s.exp().clamp(FACTOR_RANGE.0, FACTOR_RANGE.1);
        }
        Factors(f)
    }
}

/// The factors at one ship, speed and heading, in [`Factor::ALL`] order.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Factors(pub [f64; 7]);

impl Factors {
    /// Every factor 1.
    pub const ONE: Factors = Factors([1.0; 7]);

    /// One factor.
    pub fn get(&self, f: Factor) -> f64 {
        self.0[f as usize]
    }
}

impl Refinement {
    /// Parses and checks a refinement file's TOML text: the format, the features, one
    /// coefficient per feature for every factor, finite values. Errors name the key.
    pub fn from_toml(text: &str) -> Result<Refinement> {
        let r: Refinement = toml::from_str(text).map_err(|e| Error::from_toml(&e))?;
        r.coefficients()?;
        Ok(r)
    }

    /// The file's TOML text (without the header the command writes above it).
    pub fn to_toml(&self) -> Result<String> {
        toml::to_string(self).map_err(|e| Error::Inconsistent(format!("refinement: {e}")))
    }

    /// The checked coefficients.
    pub fn coefficients(&self) -> Result<Coefficients> {
        if self.format != 1 {
            return Err(Error::OutOfRange {
                field: "refinement format".into(),
                value: self.format.to_string(),
                allowed: "1".into(),
            });
        }
        if self.features.iter().map(String::as_str).ne(FEATURES) {
            return Err(Error::OutOfRange {
                field: "refinement features".into(),
                value: format!("{:?}", self.features),
                allowed: format!("{FEATURES:?}"),
            });
        }
        let mut c = [[0.0; 6]; 7];
        for (row, f) in c.iter_mut().zip(Factor::ALL) {
            let v = self
                .coefficients
                .get(f.key())
                .ok_or_else(|| Error::Missing {
                    field: format!("refinement coefficients.{}", f.key()),
                    hint: format!("give {} coefficients, one per feature", FEATURES.len()),
                })?;
            if v.len() != FEATURES.len() || v.iter().any(|x| !x.is_finite()) {
                return Err(Error::OutOfRange {
                    field: format!("refinement coefficients.{}", f.key()),
                    value: format!("{v:?}"),
                    allowed: format!("{} finite numbers", FEATURES.len()),
                });
            }
            row.copy_from_slice(v);
        }
        if let Some(k) = self
            .coefficients
            .keys()
            .find(|k| !Factor::ALL.iter().any(|f| f.key() == *k))
        {
            return Err(Error::OutOfRange {
                field: format!("refinement coefficients.{k}"),
                value: k.clone(),
                allowed: Factor::ALL.map(|f| f.key()).join(", "),
            });
        }
        // A training range of NaN made every ship "inside" it (issue 25, item 8).
        for (k, [lo, hi]) in &self.range {
            if !RANGE_KEYS.contains(&k.as_str()) {
                return Err(Error::OutOfRange {
                    field: format!("refinement range.{k}"),
                    value: k.clone(),
                    allowed: RANGE_KEYS.join(", "),
                });
            }
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(Error::OutOfRange {
                    field: format!("refinement range.{k}"),
                    value: format!("[{lo}, {hi}]"),
                    allowed: "[lo, hi], finite, lo ≤ hi".into(),
                });
            }
        }
        Ok(Coefficients(c))
    }

    /// The built-in refinement ([`BUILTIN_TOML`]).
    pub fn builtin() -> Refinement {
        Refinement::from_toml(BUILTIN_TOML).expect("the built-in refinement parses")
        // invariant: tested
    }
}

/// The constants of the refined vertical model of one ship (module comment).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RefinedHull {
    /// L [m].
    pub length: f64,
    /// B_r = C_wp·B₀ [m].
    pub breadth: f64,
    /// T_r = C_B·T/C_wp [m].
    pub draught: f64,
    /// C_wp·k_yy²/(c_IL·L²) [-]: the pitch inertia over the waterplane inertia, per unit
    /// kT_rα² (1 on the report's box).
    pub pitch_inertia: f64,
    /// The hull's features (B₀/T − 4, C_B − 0.5, C_wp − 0.75).
    pub hull_features: [f64; 3],
    /// √(gL) [m/s], for the Froude number.
    pub sqrt_gl: f64,
}

/// The longitudinal waterplane inertia coefficient c_IL = I_L/(B₀L³) of the generator's
/// waterline b(ξ) = (B₀/2)(1 − |ξ|^p), p = C_wp/(1 − C_wp): c_IL = p/(12(p + 3)), 1/12 for the
/// box (C_wp → 1). (I_L = B₀(L/2)³∫₋₁¹(1 − |ξ|^p)ξ²dξ = B₀L³·p/(12(p + 3)).)
pub fn waterplane_inertia_coefficient(cwp: f64) -> f64 {
    if cwp >= 1.0 {
        return 1.0 / 12.0;
    }
    let p = cwp / (1.0 - cwp);
    p / (12.0 * (p + 3.0))
}

impl RefinedHull {
    /// The constants for L, B₀, T, C_B, C_wp, k_yy [m, -] and g [m/s²].
    pub fn new(
        length: f64,
        breadth: f64,
        draught: f64,
        cb: f64,
        cwp: f64,
        k_yy: f64,
        g: f64,
    ) -> Self {
        let c_il = waterplane_inertia_coefficient(cwp);
        RefinedHull {
            length,
            breadth: cwp * breadth,
            draught: cb * draught / cwp,
            pitch_inertia: cwp * k_yy * k_yy / (c_il * length * length),
            hull_features: [breadth / draught - 4.0, cb - 0.5, cwp - 0.75],
            sqrt_gl: (g * length).sqrt(),
        }
    }

    /// The features x of the correction functions at speed V [m/s] and the kinematics' cos β.
    pub fn features(&self, speed: f64, kin: &Kinematics) -> [f64; 6] {
        let [bt, cb, cwp] = self.hull_features;
        [1.0, speed / self.sqrt_gl, bt, cb, cwp, kin.cos_beta]
    }

    /// Heave and pitch with the factors `f` (module comment), as
    /// [`super::vertical::BoxHull::transfer`] does for the report's box (same complex form,
    /// regularised at α = 0; the Smith factor κ = exp(−k_eT_r)).
    pub fn transfer(&self, kin: &Kinematics, f: &Factors) -> VerticalTransfer {
        let (l, b, t) = (self.length, self.breadth, self.draught);
        let (k, alpha) = (kin.k, kin.alpha);
        let a2 = alpha * alpha;
        let kb = k * b;
        let sc = sinc(0.5 * kb * a2);
        // A²/(kB) = kB·sinc²(½kBα²)·e^{−2kTα²}·α⁴ (regularised as in vertical.rs).
        let a_hat2_over_kb = kb * sc * sc * (-2.0 * k * t * a2).exp();
        let (mu_a, mu_b) = (f.get(Factor::HeaveAddedMass), f.get(Factor::HeaveDamping));
        let (mu_a5, mu_b5) = (
            f.get(Factor::PitchAddedInertia),
            f.get(Factor::PitchDamping),
        );
        let e3 = Complex64::new(1.0 - k * t, mu_b * a_hat2_over_kb * alpha);
        let h3 = Complex64::new(1.0 - (1.0 + mu_a) * k * t * a2, mu_b * a_hat2_over_kb * a2).inv();
        let e5 = Complex64::new(1.0 - k * t, mu_b5 * a_hat2_over_kb * alpha);
        let h5 = Complex64::new(
            1.0 - (self.pitch_inertia + mu_a5) * k * t * a2,
            mu_b5 * a_hat2_over_kb * a2,
        )
        .inv();
        let kappa = (-kin.k_e() * t).exp();
        let u = 0.5 * kin.k_e() * l;
        let f_tilde = kappa * sinc(u);
        let g_tilde = kappa * 2.0 / l * pitch_shape(u);
        let s = super::vertical::heading_sign(kin);
        VerticalTransfer {
            heave: e3 * h3 * f_tilde,
            pitch: Complex64::new(0.0, s * kin.sigma) * e5 * h5 * g_tilde,
            f: e3.norm(),
            eta: h3.norm(),
            kappa,
        }
    }
}

/// A checked refinement: its coefficients and its training ranges (what a ship carries).
#[derive(Debug, Clone, PartialEq)]
struct Checked {
    coefficients: Coefficients,
    range: std::collections::BTreeMap<String, [f64; 2]>,
}

impl Checked {
    fn new(r: &Refinement) -> Result<Checked> {
        Ok(Checked {
            coefficients: r.coefficients()?,
            range: r.range.clone(),
        })
    }
}

/// The built-in refinement, parsed and checked once.
fn builtin_checked() -> &'static Checked {
    static BUILTIN: std::sync::OnceLock<Checked> = std::sync::OnceLock::new();
    BUILTIN.get_or_init(|| {
        Checked::new(&Refinement::builtin()).expect("the built-in refinement checks")
        // invariant: tested
    })
}

/// `f` of the refinement `ship` uses: the one [`set_refinement`] gave it, else the built-in one.
fn with_checked<R>(ship: &Ship, f: impl FnOnce(&Checked) -> R) -> R {
    match ship
        .refinement
        .0
        .clone()
        .and_then(|a| a.downcast::<Checked>().ok())
    {
        Some(c) => f(&c),
        None => f(builtin_checked()),
    }
}

/// The coefficients of the refinement `ship` uses ([`set_refinement`], else the built-in one).
pub(crate) fn coefficients_of(ship: &Ship) -> Coefficients {
    with_checked(ship, |c| c.coefficients)
}

/// The built-in refinement's coefficients (parsed once).
pub fn builtin_coefficients() -> Coefficients {
    builtin_checked().coefficients
}

/// Gives `ship` the refinement `r` for `--model refined` (the file of `[model] refinement`, read
/// by the caller). Errors: a refinement that does not check ([`Refinement::coefficients`]).
pub fn set_refinement(ship: &mut Ship, r: &Refinement) -> Result<()> {
    ship.refinement = ModelCache(Some(std::sync::Arc::new(Checked::new(r)?)));
    Ok(())
}

/// Checks that `ship` can use the refined model: a `[model] refinement` file it names must have
/// been given ([`set_refinement`]).
pub(crate) fn prepare(ship: &Ship) -> Result<()> {
    if let (Some(f), None) = (ship.refinement_file(), &ship.refinement.0) {
        return Err(Error::Missing {
            field: format!("[model] refinement = \"{f}\""),
            hint: "the ship file names a refinement file that was not read: read it and pass it \
                   to seakeeping::refined::set_refinement (the command line does)"
                .into(),
        });
    }
    Ok(())
}

/// The refined model's warnings for `ship` at speeds up to `max_speed` [m/s]: the features
/// (B₀/T, C_B, C_wp, Fn) outside the training range of its refinement, with 1 % of each range's
/// width of slack (40 kn on the SuperSeaCat 3 is Fn 0.7004).
pub fn warnings(ship: &Ship, max_speed: f64) -> Vec<String> {
    let features = [
        ("b_over_t", ship.breadth / ship.draught),
        ("cb", ship.block_coefficient),
        ("cwp", ship.waterplane_coefficient),
        ("froude", max_speed / (ship.g * ship.lpp).sqrt()),
    ];
    let mut w = Vec::new();
    for (key, v) in features {
        if let Some([lo, hi]) = with_checked(ship, |c| c.range.get(key).copied()) {
            let slack = 0.01 * (hi - lo);
            if v < lo - slack || v > hi + slack {
                w.push(format!(
                    "refined model: {key} {v:.3} is outside its training range {lo:.3}–{hi:.3}: \
                     the correction is extrapolated (docs/refined-model.md)"
                ));
            }
        }
    }
    w
}

#[cfg(test)]
mod tests;
