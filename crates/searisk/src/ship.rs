//! Ship particulars: the documented TOML ship file, its validation, and derived values.
//!
//! The file format (keys carry their unit; see `docs/ship-file.md`):
//!
//! ```toml
//! [ship]
//! name = "SuperSeaCat 3"
//! lpp_m = 88.0
//! breadth_waterline_m = 14.2
//! draught_m = 2.6
//! block_coefficient = 0.372      # or displacement_t; both given → must agree within 1 %
//! waterplane_coefficient = 0.75
//! kg_m = 6.5
//! gm_t_m = 2.0
//! radius_gyration_pitch_m = 24.2
//! radius_gyration_roll_m = 6.8
//! service_speed_kn = 38.0        # optional, like max_speed_kn
//!
//! [[point]]                      # x from amidships (forward +), y to port, z up from the calm waterline
//! name = "FP"
//! x_m = 44.0
//! y_m = 0.0
//! z_m = 8.1
//! freeboard_m = 8.1              # optional: green water is counted where it is given
//! local_draught_m = 1.2          # optional: slamming is counted where it is given
//! passenger = false              # optional: passenger positions get MSI in `assess`
//!
//! [roll]                         # optional (docs/decisions.md#roll)
//! natural_period_s = 9.0         # replaces the A₄₄ fit
//! damping_fraction = 0.05        # viscous share μ of critical (default 0.05)
//! quadratic_damping_kn_m_s2 = 0  # B₂ in B₂φ̇|φ̇|, linearised per sea state
//! # damping = "ikeda"           # Ikeda's components per speed instead (docs/roll-damping.md)
//! # ikeda_amplitude_deg = 10.0   # φ_a of the amplitude-dependent Ikeda terms
//! # bilge_keel_length_m = 30.0   # a pair of bilge keels (both keys or neither)
//! # bilge_keel_breadth_m = 0.4
//! ```
//!
//! Unknown keys are rejected so that typos are caught. Parsing a string is pure; reading the file
//! is the caller's business.

use serde::Deserialize;

use crate::error::{require_in, require_positive, Error, Result};
use crate::hull::generator::{generate, Particulars};
use crate::hull::{Hull, SectionFamily};

mod access;
mod agreement;
mod point;
pub mod spec;
use crate::units::{froude_number, knots_to_ms, GRAVITY, RHO_SEAWATER};
use point::validate_points;
pub use point::{Point, PointId, PointSpec};
pub use spec::{
    HullSpec, ManoeuvringSpec, ModelKind, ModelSpec, PropulsionSpec, RollDampingMethod,
    RollOptions, RollSpec, ShipFile, ShipSpec, SteeringSpec,
};

/// Where the hull geometry comes from.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum HullSource {
    /// An offsets file (path as written, relative to the ship file).
    Offsets(String),
    /// Generated from the main particulars.
    Generator(SectionFamily),
}

/// Which Smith correction factor κ the vertical model uses (docs/decisions.md#d-cf-3, option).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SmithFactor {
    /// κ = exp(−k_e T), k_e = |k cos β|: eq. (1.10) as printed (default).
    #[default]
    Effective,
    /// κ = exp(−kT): the full-depth decay, which gives Φ_w → 0 in short beam seas.
    Full,
}

/// Validated ship particulars, in SI units. Construct with [`Ship::from_toml`] or
/// [`Ship::from_spec`]; every field has passed its range check, and the fields are private, so
/// it keeps what its validation passed (read them with the accessors of the same names):
///
/// ```compile_fail
/// let mut s = searisk::Ship::from_toml(searisk::ship::SSC3_TOML).unwrap();
/// s.gm_t = -1.0;
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Ship {
    /// Name.
    pub(crate) name: String,
    /// Length between perpendiculars L [m].
    pub(crate) lpp: f64,
    /// Maximum waterline breadth B₀ [m].
    pub(crate) breadth: f64,
    /// Draught T [m].
    pub(crate) draught: f64,
    /// Block coefficient C_B [-].
    pub(crate) block_coefficient: f64,
    /// Displacement Δ as a mass [kg].
    pub(crate) displacement: f64,
    /// Waterplane coefficient C_wp [-].
    pub(crate) waterplane_coefficient: f64,
    /// KG [m].
    pub(crate) kg: f64,
    /// GM_T [m].
    pub(crate) gm_t: f64,
    /// Whether GM_T is KM − KG from the hull (no `gm_t_m` given).
    pub(crate) gm_from_hull: bool,
    /// Pitch radius of gyration [m]. The closed-form box model does not use it (a homogeneous
    /// box has k_yy = L/√12); it is kept for the time-domain models.
    pub(crate) radius_gyration_pitch: f64,
    /// Roll radius of gyration [m].
    pub(crate) radius_gyration_roll: f64,
    /// Service speed [m/s].
    pub(crate) service_speed: Option<f64>,
    /// Maximum speed [m/s].
    pub(crate) max_speed: Option<f64>,
    /// Moulded breadth [m].
    pub(crate) breadth_moulded: Option<f64>,
    /// Depth [m].
    pub(crate) depth: Option<f64>,
    /// LCG from amidships, forward positive [m].
    pub(crate) lcg: Option<f64>,
    /// Water density ρ [kg/m³].
    pub(crate) rho: f64,
    /// Gravity g [m/s²].
    pub(crate) g: f64,
    /// Smith correction factor option.
    pub(crate) smith_factor: SmithFactor,
    /// Roll options (`[roll]`): natural period, viscous and quadratic damping.
    pub(crate) roll: RollOptions,
    /// Midship section coefficient C_m, if given (`[ship] midship_coefficient`).
    pub(crate) midship_coefficient: Option<f64>,
    /// Hull geometry source (`[hull]`), if given.
    pub(crate) hull: Option<HullSource>,
    /// `[hull] downflooding_angle_deg` [rad], if given.
    pub(crate) downflooding_angle: Option<f64>,
    /// The `[propulsion]` table as written, validated by the broaching models that use it
    /// (`Ship::surge_model`).
    pub(crate) propulsion_table: Option<PropulsionSpec>,
    /// The `[manoeuvring]` table as written (`Ship::manoeuvring`; none: estimated from the
    /// main particulars).
    pub(crate) manoeuvring_table: Option<ManoeuvringSpec>,
    /// The `[steering]` table as written (`Ship::steering`; none: defaults for the size).
    pub(crate) steering_table: Option<SteeringSpec>,
    /// Named points.
    pub(crate) points: Vec<Point>,
    /// The hull geometry of `[hull]`: generated from the particulars, or the offsets the caller
    /// read and passed to [`Ship::from_spec_with_hull`] (the library does no I/O).
    #[serde(skip)]
    pub(crate) hull_geometry: Option<std::sync::Arc<Hull>>,
    /// Validity warnings found while validating (a model used outside the range it was fitted
    /// on, a given GM far from the hull's): the ship is still usable, and outputs repeat them.
    pub(crate) warnings: Vec<String>,
    /// The response model the seakeeping computations use (`crate::seakeeping::use_model`).
    pub(crate) model: ModelKind,
    /// The prepared hull hydrodynamics of the model (the strip theory's section tables), built
    /// once by `crate::seakeeping::use_model` and shared by clones of the ship.
    #[serde(skip)]
    pub(crate) model_cache: ModelCache,
    /// The refinement of `--model refined` (`crate::seakeeping::refined::set_refinement`, from
    /// the file of `[model] refinement` that the caller read; none: the built-in one).
    #[serde(skip)]
    pub(crate) refinement: ModelCache,
    /// The `[model] refinement` file named in the ship file, relative to its folder.
    pub(crate) refinement_file: Option<String>,
}

/// A slot for the prepared hydrodynamics of a ship's response model, type-erased so that the
/// ship does not depend on the models built on it; clones share it. Equal whatever it holds.
#[derive(Clone, Default)]
pub struct ModelCache(pub(crate) Option<std::sync::Arc<dyn std::any::Any + Send + Sync>>);

impl PartialEq for ModelCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for ModelCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "ModelCache(prepared)"
        } else {
            "ModelCache(empty)"
        })
    }
}

impl TryFrom<&ShipFile> for Ship {
    type Error = Error;
    fn try_from(file: &ShipFile) -> Result<Ship> {
        Ship::from_spec(file)
    }
}

/// Largest Froude number the closed-form model accepts (docs/decisions.md#d-cf-12).
pub const MAX_FROUDE: f64 = 1.0;

impl Ship {
    /// Parses and validates a ship file given as TOML text. Errors carry the line and column
    /// (syntax, unknown or missing keys) or the field, value and allowed range.
    pub fn from_toml(text: &str) -> Result<Ship> {
        Ship::from_spec(&ShipFile::from_toml(text)?)
    }

    /// Validates a ship file's tables (parsed from TOML, or built by a program) and converts them
    /// to SI. Also available as `Ship::try_from(&ShipFile)`.
    pub fn from_spec(file: &ShipFile) -> Result<Ship> {
        Ship::from_spec_with_hull(file, None)
    }

    /// As [`Ship::from_spec`], with the hull of `[hull] offsets_file` read and parsed by the
    /// caller ([`crate::hull::offsets::parse_offsets`]); a generated hull is built here. With a
    /// hull, GM_T = KM − KG from its hydrostatics when `gm_t_m` is absent, and a given `gm_t_m`
    /// more than 10 % from it is used but warned about (docs/decisions.md#d-hs-5).
    pub fn from_spec_with_hull(file: &ShipFile, offsets_hull: Option<Hull>) -> Result<Ship> {
        let s = &file.ship;
        if s.name.trim().is_empty() {
            return Err(Error::Missing {
                field: "ship.name".into(),
                hint: "give the ship a non-empty name".into(),
            });
        }
        let lpp = require_in("ship.lpp_m", s.lpp_m, 0.0, 500.0, true, "m")?;
        let breadth = require_in(
            "ship.breadth_waterline_m",
            s.breadth_waterline_m,
            0.0,
            lpp,
            true,
            "m (at most lpp_m)",
        )?;
        let draught = require_in(
            "ship.draught_m",
            s.draught_m,
            0.0,
            breadth,
            true,
            "m (at most breadth_waterline_m)",
        )?;
        let rho = match s.water_density_kg_m3 {
            Some(r) => require_in("ship.water_density_kg_m3", r, 990.0, 1050.0, false, "kg/m³")?,
            None => RHO_SEAWATER,
        };
        let box_mass = rho * lpp * breadth * draught;
        let (block_coefficient, displacement) = match (s.block_coefficient, s.displacement_t) {
            (Some(cb), None) => {
                let cb = require_in("ship.block_coefficient", cb, 0.3, 1.0, true, "")?;
                (cb, cb * box_mass)
            }
            (None, Some(d)) => {
                let d = require_positive("ship.displacement_t", d, "t")? * 1000.0;
                let cb = d / box_mass;
                require_in(
                    "ship.block_coefficient (from displacement_t)",
                    cb,
                    0.3,
                    1.0,
                    true,
                    "",
                )?;
                (cb, d)
            }
            (Some(cb), Some(d)) => {
                let cb = require_in("ship.block_coefficient", cb, 0.3, 1.0, true, "")?;
                let d = require_positive("ship.displacement_t", d, "t")? * 1000.0;
                let cb_d = d / box_mass;
                if ((cb_d - cb) / cb).abs() > 0.01 {
                    return Err(Error::Inconsistent(format!(
                        "ship.block_coefficient = {cb} and ship.displacement_t = {} give C_B = {cb_d:.4}; \
                         they must agree within 1 % (ρ = {rho} kg/m³)",
                        d / 1000.0
                    )));
                }
                (cb, d)
            }
            (None, None) => {
                return Err(Error::Missing {
                    field: "ship.block_coefficient".into(),
                    hint: "give block_coefficient or displacement_t (or both)".into(),
                })
            }
        };
        let waterplane_coefficient = require_in(
            "ship.waterplane_coefficient",
            s.waterplane_coefficient,
            0.3,
            1.0,
            true,
            "",
        )?;
        let kg = require_positive("ship.kg_m", s.kg_m, "m")?;
        let radius_gyration_pitch = require_in(
            "ship.radius_gyration_pitch_m",
            s.radius_gyration_pitch_m,
            0.0,
            lpp,
            true,
            "m (at most lpp_m)",
        )?;
        let radius_gyration_roll = require_in(
            "ship.radius_gyration_roll_m",
            s.radius_gyration_roll_m,
            0.0,
            breadth,
            true,
            "m (at most breadth_waterline_m)",
        )?;
        let g = GRAVITY;
        let vmax = MAX_FROUDE * (g * lpp).sqrt() / crate::units::KNOT;
        let speed = |field: &str, v: Option<f64>| -> Result<Option<f64>> {
            v.map(|kn| {
                require_in(
                    field,
                    kn,
                    0.0,
                    vmax,
                    false,
                    &format!("kn (Fn ≤ {MAX_FROUDE})"),
                )
                .map(knots_to_ms)
            })
            .transpose()
        };
        let service_speed = speed("ship.service_speed_kn", s.service_speed_kn)?;
        let max_speed = speed("ship.max_speed_kn", s.max_speed_kn)?;
        let breadth_moulded = s
            .breadth_moulded_m
            .map(|b| require_positive("ship.breadth_moulded_m", b, "m"))
            .transpose()?;
        let depth = s
            .depth_m
            .map(|d| {
                require_in(
                    "ship.depth_m",
                    d,
                    draught,
                    lpp,
                    true,
                    "m (more than draught_m)",
                )
            })
            .transpose()?;
        let lcg = s
            .lcg_m
            .map(|x| {
                require_in(
                    "ship.lcg_m",
                    x,
                    -lpp / 2.0,
                    lpp / 2.0,
                    false,
                    "m from amidships",
                )
            })
            .transpose()?;

        // Eq. (1.5): A = 2 sin(B/(4T)) e^{-1/2} at the undamped resonance ϖ² = g/(2T), with
        // B = C_B·B₀. A vanishes, and η (1.13) diverges, when B/T = 4πn.
        let bt = block_coefficient * breadth / draught;
        let n = (bt / (4.0 * std::f64::consts::PI)).round();
        if n >= 1.0 && (bt - 4.0 * std::f64::consts::PI * n).abs() < 0.05 * bt {
            return Err(Error::Inconsistent(format!(
                "C_B·B₀/T = {bt:.3} is within 5 % of 4π·{n}: the closed-form heave damping (1.5) vanishes at \
                 resonance and the response would be unbounded"
            )));
        }

        let hull = match &file.hull {
            None => None,
            Some(h) => Some(match (&h.offsets_file, &h.generator) {
                (Some(f), None) => HullSource::Offsets(f.clone()),
                (None, Some(g)) => {
                    if depth.is_none() {
                        return Err(Error::Missing {
                            field: "ship.depth_m".into(),
                            hint: "hull.generator builds the topsides up to the depth".into(),
                        });
                    }
                    HullSource::Generator(SectionFamily::from_name(g)?)
                }
                _ => {
                    return Err(Error::Inconsistent(
                        "[hull] needs exactly one of offsets_file and generator".into(),
                    ))
                }
            }),
        };
        let mut warnings = Vec::new();
        let hull_geometry = match (&hull, offsets_hull) {
            (Some(HullSource::Generator(family)), _) => {
                let generated = generate(
                    &Particulars {
                        length: lpp,
                        breadth,
                        draught,
                        depth: depth.unwrap_or(draught), // invariant: checked above for generators
                        deck_breadth: breadth_moulded.unwrap_or(breadth),
                        block_coefficient,
                        waterplane_coefficient,
                    },
                    *family,
                );
                match generated {
                    Ok(h) => Some(h),
                    // Only the hull-based models need it: they report the error when used.
                    Err(e) if s.gm_t_m.is_some() => {
                        warnings.push(format!("hull: the generator failed ({e}); the models that need a hull will refuse"));
                        None
                    }
                    Err(e) => return Err(e),
                }
            }
            (Some(HullSource::Offsets(_)), h) => {
                if let Some(h) = &h {
                    warnings.extend(agreement::offsets_warnings(h, lpp, displacement, rho));
                }
                h
            }
            (None, Some(_)) => {
                return Err(Error::Inconsistent(
                    "an offsets hull was given for a ship file without a [hull] table".into(),
                ))
            }
            (None, None) => None,
        };
        let gm_t = transverse_gm(s, kg, rho, &hull, hull_geometry.as_ref(), &mut warnings)?;
        let roll = RollOptions::from_spec(&file.roll, lpp)?;
        let midship_coefficient = s
            .midship_coefficient
            .map(|c| require_in("ship.midship_coefficient", c, 0.5, 1.0, false, ""))
            .transpose()?;
        if let Some(w) = roll_fit_warning(waterplane_coefficient * breadth / draught) {
            warnings.push(w);
        }

        let points = validate_points(&file.point, lpp, breadth, draught)?;
        let downflooding_angle = file
            .hull
            .as_ref()
            .and_then(|h| h.downflooding_angle_deg)
            .map(|a| require_in("hull.downflooding_angle_deg", a, 0.0, 90.0, true, "deg"))
            .transpose()?
            .map(f64::to_radians);

        let ship = Ship {
            name: s.name.clone(),
            lpp,
            breadth,
            draught,
            block_coefficient,
            displacement,
            waterplane_coefficient,
            kg,
            gm_t,
            gm_from_hull: s.gm_t_m.is_none(),
            radius_gyration_pitch,
            radius_gyration_roll,
            service_speed,
            max_speed,
            breadth_moulded,
            depth,
            lcg,
            rho,
            g,
            smith_factor: file.model.smith_factor.unwrap_or_default(),
            roll,
            midship_coefficient,
            propulsion_table: file.propulsion.clone(),
            manoeuvring_table: file.manoeuvring.clone(),
            steering_table: file.steering.clone(),
            hull,
            downflooding_angle,
            hull_geometry: hull_geometry.map(std::sync::Arc::new),
            warnings,
            model: ModelKind::ClosedForm,
            model_cache: ModelCache::default(),
            refinement: ModelCache::default(),
            refinement_file: file.model.refinement.clone(),
            points,
        };
        Ok(ship)
    }

    /// The generated hull of a `[hull] generator = …` ship (offsets files are read by the
    /// caller and parsed with [`crate::hull::offsets::parse_offsets`]).
    pub fn generated_hull(&self) -> Result<Option<Hull>> {
        let Some(HullSource::Generator(family)) = &self.hull else {
            return Ok(None);
        };
        if let Some(h) = &self.hull_geometry {
            return Ok(Some(Hull::clone(h)));
        }
        let depth = self.depth.ok_or_else(|| Error::Missing {
            field: "ship.depth_m".into(),
            hint: "hull.generator builds the topsides up to the depth".into(),
        })?;
        generate(
            &Particulars {
                length: self.lpp,
                breadth: self.breadth,
                draught: self.draught,
                depth,
                deck_breadth: self.breadth_moulded.unwrap_or(self.breadth),
                block_coefficient: self.block_coefficient,
                waterplane_coefficient: self.waterplane_coefficient,
            },
            *family,
        )
        .map(Some)
    }

    /// The hull geometry: generated, or the offsets passed to [`Ship::from_spec_with_hull`];
    /// `None` without a `[hull]` (or with offsets the caller did not read).
    pub fn hull_geometry(&self) -> Option<&Hull> {
        self.hull_geometry.as_deref()
    }

    /// The response model the seakeeping computations use (set by
    /// `crate::seakeeping::use_model`; the closed form by default).
    pub fn model(&self) -> ModelKind {
        self.model
    }

    /// The refinement file named by `[model] refinement` (relative to the ship file's folder),
    /// for the caller to read and set (`crate::seakeeping::refined::set_refinement`).
    pub fn refinement_file(&self) -> Option<&str> {
        self.refinement_file.as_deref()
    }

    /// Whether GM_T is KM − KG from the hull's hydrostatics (no `gm_t_m` in the ship file).
    pub fn gm_from_hull(&self) -> bool {
        self.gm_from_hull
    }

    /// Validity warnings found while validating: models used outside their fitted range, a
    /// given GM far from the hull's (docs/decisions.md#d-hs-5). Outputs repeat them.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Displaced volume ∇ = Δ/ρ [m³].
    pub fn volume(&self) -> f64 {
        self.displacement / self.rho
    }

    /// Breadth-to-draught ratio B₀/T [-].
    pub fn breadth_draught_ratio(&self) -> f64 {
        self.breadth / self.draught
    }

    /// Froude number at speed V [m/s].
    pub fn froude(&self, speed: f64) -> f64 {
        froude_number(speed, self.lpp, self.g)
    }

    /// Checks a speed [m/s] against 0 ≤ Fn ≤ [`MAX_FROUDE`]; `field` names the input.
    pub fn check_speed(&self, field: &str, speed: f64) -> Result<f64> {
        let vmax = MAX_FROUDE * (self.g * self.lpp).sqrt();
        require_in(
            field,
            speed,
            0.0,
            vmax,
            false,
            &format!("m/s (0 ≤ Fn ≤ {MAX_FROUDE})"),
        )
    }

    /// The point called `name` (matched ignoring case, docs/decisions.md#d-io-5).
    pub fn point_index(&self, name: &str) -> Result<PointId> {
        self.points
            .iter()
            .position(|p| p.name == name || p.name.to_lowercase() == name.to_lowercase())
            .map(PointId)
            .ok_or_else(|| Error::UnknownPoint {
                name: name.to_string(),
                available: if self.points.is_empty() {
                    "no points".to_string()
                } else {
                    self.points
                        .iter()
                        .map(|p| p.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                },
            })
    }
}

impl Ship {
    /// The handles of all the ship's points, in file order.
    pub fn point_ids(&self) -> impl Iterator<Item = PointId> + '_ {
        (0..self.points.len()).map(PointId)
    }

    /// The point of a handle.
    pub fn point(&self, id: PointId) -> &Point {
        &self.points[id]
    }
}

/// The built-in default ship: the report's SuperSeaCat 3 (`ships/ssc3.toml`, embedded).
pub const SSC3_TOML: &str = include_str!("../../../ships/ssc3.toml");

/// GM_T [m]: the ship file's `gm_t_m`, or KM − KG from the hull's upright hydrostatics at the
/// design draught (docs/decisions.md#d-hs-5). A given value more than 10 % away from the hull's
/// is used, with a warning.
fn transverse_gm(
    s: &ShipSpec,
    kg: f64,
    rho: f64,
    source: &Option<HullSource>,
    hull: Option<&Hull>,
    warnings: &mut Vec<String>,
) -> Result<f64> {
    let hull_gm = hull.map(|h| h.hydrostatics(rho).km_t - kg);
    // A hull whose KM is not finite cannot be stable or compared (issue 25, D5).
    if let Some(h) = hull_gm.filter(|h| !h.is_finite()) {
        return Err(Error::OutOfRange {
            field: "ship.gm_t_m (KM − KG from the hull)".into(),
            value: format!("{h}"),
            allowed: "finite: the hull's waterplane or volume is degenerate at the design \
                      draught; check its offsets"
                .into(),
        });
    }
    match (s.gm_t_m, hull_gm) {
        (Some(g), hull_gm) => {
            let g = require_positive("ship.gm_t_m", g, "m")?;
            if let Some(h) = hull_gm {
                if h <= 0.0 || ((g - h) / h).abs() > GM_TOLERANCE {
                    warnings.push(format!(
                        "hydrostatics: ship.gm_t_m = {g} m differs by more than {:.0} % from the hull's \
                         KM − KG = {h:.3} m at kg_m = {kg} m; the given value is used (docs/decisions.md#d-hs-5)",
                        GM_TOLERANCE * 100.0
                    ));
                }
            }
            Ok(g)
        }
        (None, Some(h)) if h > 0.0 => Ok(h),
        (None, Some(h)) => Err(Error::OutOfRange {
            field: "ship.gm_t_m (KM − KG from the hull)".into(),
            value: format!("{h:.3} m"),
            allowed: format!(
                "> 0 m: at kg_m = {kg} m the hull is unstable upright; lower kg_m or give gm_t_m"
            ),
        }),
        (None, None) => Err(Error::Missing {
            field: "ship.gm_t_m".into(),
            hint: match source {
                Some(HullSource::Offsets(_)) => {
                    "the offsets hull was not loaded (library callers: \
                    Ship::from_spec_with_hull), so GM cannot come from it: give gm_t_m"
                        .into()
                }
                _ => {
                    "give gm_t_m, or a [hull] (generator or offsets_file) from which GM = KM − KG \
                      is computed"
                        .into()
                }
            },
        }),
    }
}

/// A given GM more than this fraction away from the hull's KM − KG is warned about.
pub const GM_TOLERANCE: f64 = 0.10;

/// The warning for C_wp·B₀/T outside the b₄₄ fit's range (docs/decisions.md#d-ro-4): the fit is
/// evaluated at the nearest end of the range, never refused.
fn roll_fit_warning(bt: f64) -> Option<String> {
    let (lo, hi) = crate::ship::spec::FIT_BT_RANGE;
    (!(lo..=hi).contains(&bt)).then(|| {
        format!(
            "roll: C_wp·B₀/T = {bt:.3} is outside the closed-form b₄₄ fit's range {lo} to {hi}; \
             the fit is evaluated at {} (docs/decisions.md#d-ro-4)",
            bt.clamp(lo, hi)
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(key: &str, value: &str) -> String {
        // Replace one `key = …` line of the built-in ship (gm_t_m, absent there, is added).
        let base = SSC3_TOML.replace("kg_m = 6.5", "kg_m = 6.5\ngm_t_m = 5.3");
        base.lines()
            .map(|l| {
                if l.trim_start().starts_with(&format!("{key} ")) {
                    format!("{key} = {value}")
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    #[test]
    fn builtin_ship_is_valid_and_matches_the_report() {
        let s = Ship::from_toml(SSC3_TOML).unwrap();
        // Model-test table: Δ = 1239.4 t with L 88, B_WL 14.2, T 2.6 → C_B = 1239.4e3/(1025·88·14.2·2.6).
        // Both are given in the file; they must agree (here within 0.1 %).
        let cb = 1239.4e3 / (1025.0 * 88.0 * 14.2 * 2.6);
        assert!(
            (s.block_coefficient / cb - 1.0).abs() < 1e-3,
            "{} vs {cb}",
            s.block_coefficient
        );
        assert!((s.displacement - 1239.4e3).abs() < 1.0);
        assert!(s.point_index("FP").is_ok());
    }

    #[test]
    fn gm_comes_from_the_hull_when_not_given() {
        // Box sections: KB = T/2 and BM = B²/(12T) exactly, so GM = T/2 + B²/(12T) − KG.
        let boxed = SSC3_TOML
            .replace("generator = \"v\"", "generator = \"box\"")
            .replace("block_coefficient = 0.372", "block_coefficient = 1.0")
            .replace("displacement_t = 1239.4", "")
            .replace(
                "waterplane_coefficient = 0.75",
                "waterplane_coefficient = 1.0",
            );
        let s = Ship::from_toml(&boxed).unwrap();
        let (b, t) = (14.2, 2.6);
        let gm = t / 2.0 + b * b / (12.0 * t) - 6.5;
        assert!((s.gm_t() - gm).abs() < 1e-9 * gm, "{} vs {gm}", s.gm_t());
        assert!(
            s.gm_from_hull() && s.warnings().is_empty(),
            "{:?}",
            s.warnings()
        );
        // The built-in ship: GM from its V hull at the report's KG 6.5 m.
        let s = Ship::from_toml(SSC3_TOML).unwrap();
        let h = s.hull_geometry().unwrap().hydrostatics(s.rho());
        assert!(s.gm_from_hull() && (s.gm_t() - (h.km_t - 6.5)).abs() < 1e-12);
        assert!((s.gm_t() - 5.306).abs() < 0.01, "{}", s.gm_t());
    }

    #[test]
    fn a_given_gm_far_from_the_hull_is_used_and_warned_about() {
        let s = Ship::from_toml(&with("gm_t_m", "2.0")).unwrap();
        assert_eq!(s.gm_t(), 2.0);
        assert!(!s.gm_from_hull());
        let w = s.warnings().join("\n");
        assert!(
            w.contains("ship.gm_t_m = 2 m") && w.contains("KM − KG = 5.306"),
            "{w}"
        );
        // Within 10 %: no warning.
        assert!(Ship::from_toml(&with("gm_t_m", "5.0"))
            .unwrap()
            .warnings()
            .is_empty());
    }

    #[test]
    fn gm_without_a_hull_is_required_and_an_unstable_hull_is_refused() {
        let no_hull = SSC3_TOML.replace("[hull]\ngenerator = \"v\"", "");
        let no_hull: String = no_hull
            .lines()
            .filter(|l| !l.starts_with("generator"))
            .collect::<Vec<_>>()
            .join("\n");
        let e = Ship::from_toml(&no_hull).unwrap_err().to_string();
        assert!(e.contains("ship.gm_t_m") && e.contains("[hull]"), "{e}");
        let e = Ship::from_toml(&SSC3_TOML.replace("kg_m = 6.5", "kg_m = 12.5"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("KM − KG") && e.contains("unstable"), "{e}");
    }

    #[test]
    fn bad_values_name_the_field() {
        for (key, value, needle) in [
            ("lpp_m", "-88.0", "ship.lpp_m = -88"),
            ("lpp_m", "0.0", "ship.lpp_m = 0"),
            ("draught_m", "nan", "ship.draught_m = NaN"),
            ("gm_t_m", "-1.0", "ship.gm_t_m"),
            (
                "waterplane_coefficient",
                "1.2",
                "ship.waterplane_coefficient = 1.2",
            ),
        ] {
            let e = Ship::from_toml(&with(key, value)).unwrap_err().to_string();
            assert!(e.contains(needle) && e.contains("allowed"), "{key}: {e}");
        }
    }

    #[test]
    fn block_coefficient_outside_0_3_to_1_is_rejected() {
        let text = with("displacement_t", "1239.4")
            .replace("block_coefficient = 0.372", "block_coefficient = 0.25");
        let e = Ship::from_toml(&text).unwrap_err().to_string();
        assert!(
            e.contains("ship.block_coefficient = 0.25") && e.contains("(0.3, 1]"),
            "{e}"
        );
        let text = SSC3_TOML.replace("block_coefficient = 0.372", "block_coefficient = 1.01");
        assert!(Ship::from_toml(&text).is_err());
    }

    #[test]
    fn displacement_and_block_coefficient_must_agree() {
        let text = SSC3_TOML.replace("block_coefficient = 0.372", "block_coefficient = 0.40");
        let e = Ship::from_toml(&text).unwrap_err().to_string();
        assert!(e.contains("within 1 %"), "{e}");
    }

    #[test]
    fn unknown_keys_and_syntax_errors_report_line_and_column() {
        let text = SSC3_TOML.replace("lpp_m = 88.0", "lpp_m = 88.0\nlength_m = 88.0");
        let e = Ship::from_toml(&text).unwrap_err().to_string();
        assert!(
            e.contains("unknown field `length_m`") && e.contains("line"),
            "{e}"
        );
        let e = Ship::from_toml("[ship]\nname = \"x\"\nlpp_m = = 3\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3"), "{e}");
    }

    #[test]
    fn missing_keys_are_named() {
        let text: String = SSC3_TOML
            .lines()
            .filter(|l| !l.starts_with("kg_m"))
            .collect::<Vec<_>>()
            .join("\n");
        let e = Ship::from_toml(&text).unwrap_err().to_string();
        assert!(e.contains("missing field `kg_m`"), "{e}");
        let text: String = SSC3_TOML
            .lines()
            .filter(|l| !l.starts_with("block_coefficient") && !l.starts_with("displacement_t"))
            .collect::<Vec<_>>()
            .join("\n");
        let e = Ship::from_toml(&text).unwrap_err().to_string();
        assert!(e.contains("block_coefficient or displacement_t"), "{e}");
    }

    #[test]
    fn a_point_outside_the_hull_length_is_rejected() {
        let text = SSC3_TOML.replacen("x_m = 44.0", "x_m = 50.0", 1);
        let e = Ship::from_toml(&text).unwrap_err().to_string();
        assert!(e.contains(".x_m = 50") && e.contains("[-44, 44]"), "{e}");
    }

    #[test]
    fn unknown_point_lists_the_available_ones() {
        let s = Ship::from_toml(SSC3_TOML).unwrap();
        let e = s.point_index("wheelhouse").unwrap_err().to_string();
        assert!(e.contains("`wheelhouse`") && e.contains("FP"), "{e}");
    }

    #[test]
    fn speed_beyond_froude_one_is_rejected() {
        let s = Ship::from_toml(SSC3_TOML).unwrap();
        assert!(s.check_speed("--speed-kn", 29.0).is_ok());
        assert!(s.check_speed("--speed-kn", 29.5).is_err());
        assert!(s.check_speed("--speed-kn", -1.0).is_err());
    }

    #[test]
    fn point_handles_come_from_the_ship_and_match_names_ignoring_case() {
        let s = Ship::from_toml(SSC3_TOML).unwrap();
        let fp = s.point_index("fp").unwrap();
        assert_eq!(fp, s.point_index("FP").unwrap());
        assert_eq!(s.point(fp).name, "FP");
        assert_eq!(s.points[fp].name, "FP");
        assert_eq!(s.point_ids().nth(fp.index()), Some(fp));
        assert_eq!(s.point_ids().count(), s.points.len());
        // A handle serialises as the point's position in the file.
        assert_eq!(serde_json::to_string(&fp).unwrap(), fp.index().to_string());
    }
}
