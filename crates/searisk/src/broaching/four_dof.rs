//! The time-domain broaching models in a regular following or quartering wave: the
//! Umeda-type surge–sway–roll–yaw model (docs/decisions.md#d-br-9) and the report's roll–yaw
//! model (§4.2.2.2, docs/decisions.md#d-br-10) as its reduced configuration.
//!
//! States (project axes, origin O on the calm waterline at `[manoeuvring] origin_x_m`):
//! ξ (O's position in the wave frame from a trough, forward +) [m], u, v [m/s], p, r [rad/s],
//! φ (starboard down +), χ (heading from the wave direction, bow to port +) [rad], δ [rad].
//!
//! M·(u̇, v̇, ṗ, ṙ)ᵀ = F, with the inertia matrix
//!
//! ```text
//! | m + m_x   0              0               0            |
//! | 0         m − Y_v̇        −m z_G − Y_ṗ    m x_G − Y_ṙ  |
//! | 0         −m z_G − K_v̇   I_xx − K_ṗ      −I_xz − K_ṙ  |
//! | 0         m x_G − N_v̇    −I_xz − N_ṗ     I_zz − N_ṙ   |
//! ```
//!
//! with the rigid body's inertia about O: I_xx = m(k_xx² + z_G²), I_zz = m(k_zz² + x_G²),
//! I_xz = m x_G z_G (the report's cross-inertia terms; the navalvessel source omits them), and
//! F = rigid-body terms [m(rv + x_G r² − z_G pr), −mur, m z_G ur, −m x_G ur] (the navalvessel
//! structure of Blanke & Christensen 1993, the same in z-up axes) + the named hydrodynamic
//! terms + thrust T_e(u; n) − R(u) in surge + the steering side force Y_s at (x_s, z_s) with
//! moments (−z_s Y_s, x_s Y_s) + Froude–Krylov wave loads ([`super::wave_forces`]) − mg·GZ(φ)
//! in waves ([`super::gz_table`]) in roll. Kinematics ξ̇ = u cos χ − v sin χ − c, φ̇ = p, χ̇ = r,
//! and the autopilot and actuator of [`super::steering`].
//!
//! **Decisions** (docs/decisions.md#d-br-9 … #d-br-11, #d-hs-4):
//! - Surge inertia and resistance are the `[propulsion]` model's and the thrust sees the hull
//!   speed, so at χ = 0 the surge equation is exactly the surf-riding check's
//!   (docs/decisions.md#d-br-9); the wave's orbital velocity acts on the steering inflow only.
//! - GZ in waves is tabulated for the wave length along the commanded course, λ/|cos χ_c|
//!   (|cos χ_c| ≥ 0.1), with the hull's own KG; during a ramp it is blended linearly between
//!   calm water and the full wave.
//! - The roll–yaw model holds u = U (the nominal speed) and v = 0 and solves the roll and yaw
//!   rows; ξ either advances at U cos χ − c or is held at a phase (the report's device; by
//!   default the phase of the largest wave yaw moment towards the turn).
//! - Diffraction and the wave's effect on the manoeuvring derivatives are not included.

use nalgebra::{Matrix2, Matrix3};

use super::coefficients::{estimate, Coefficients, EstimateInput};
use super::events::{is_broaching, is_captured, Thresholds, Zone};
use super::gz_table::GzTable;
use super::integrate::{integrate, Settings, Trajectory};
use super::steering::Steering;
use super::surf_riding::SurgeModel;
use super::wave_forces::{RegularWaveForces, WaveForceModel};
use crate::error::{require_in, require_positive, Error, Result};
use crate::hull::stability::Stations;
use crate::hull::Hull;
use crate::ship::Ship;

mod equations;
use equations::Equations;
mod irregular;
pub(crate) use irregular::IrregularEquations;
pub use irregular::{EffectiveWaveGz, IrregularCase, IrregularWave};

/// Which equations are integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// Surge–sway–roll–yaw (Umeda type).
    FourDof,
    /// The report's roll–yaw model: constant speed, no sway.
    RollYaw,
}

impl ModelKind {
    /// From the command-line name `4dof` or `roll-yaw`.
    pub fn from_name(s: &str) -> Result<Self> {
        match s {
            "4dof" => Ok(ModelKind::FourDof),
            "roll-yaw" => Ok(ModelKind::RollYaw),
            _ => Err(Error::Inconsistent(format!(
                "model `{s}`: allowed `4dof` or `roll-yaw`"
            ))),
        }
    }

    /// The command-line name.
    pub fn name(&self) -> &'static str {
        match self {
            ModelKind::FourDof => "4dof",
            ModelKind::RollYaw => "roll-yaw",
        }
    }
}

/// Heel step [rad] and phases of the GZ tables.
const GZ_HEEL_STEP_DEG: f64 = 3.0;
const GZ_PHASES: usize = 24;

/// Heel steps of the GZ tables from 0 to 90°.
fn gz_heel_steps() -> usize {
    (90.0 / GZ_HEEL_STEP_DEG).round() as usize
}

/// A ship ready for the broaching models.
#[derive(Debug, Clone)]
pub struct Vessel {
    /// Ship length L [m].
    pub length: f64,
    /// Rigid-body mass m [kg].
    pub mass: f64,
    /// Surge model (m + m_x, thrust, resistance).
    pub surge: SurgeModel,
    /// x_G, z_G of the centre of gravity from O [m].
    pub centre_of_gravity: (f64, f64),
    /// x of O from amidships [m].
    pub origin_x: f64,
    /// The hydrodynamic coefficients.
    pub coefficients: Coefficients,
    /// Whether they were estimated from main particulars.
    pub estimated: bool,
    /// Steering and autopilot.
    pub steering: Steering,
    /// Calm-water angle of vanishing stability [rad] (90° when GZ stays positive).
    pub vanishing_angle: f64,
    /// Calm-water GM of the hull at the ship's KG [m].
    pub gm_hull: f64,
    /// The ship file's downflooding angle [rad] (`[hull] downflooding_angle_deg`), if given.
    pub downflooding_angle: Option<f64>,
    /// Height above the calm waterline (and O) of the highest location where people may be
    /// [m]: the highest `[[point]]`, else the depth above the draught (0 without either).
    pub crew_height: f64,
    /// The closed-form roll model behind estimated roll coefficients (none with a
    /// `[manoeuvring]` table): its speed-dependent viscous damping (Ikeda's lift) is added per run
    /// ([`Vessel::roll_speed_damping`]).
    roll: Option<crate::seakeeping::roll::RollModel>,
    /// Inverse of the (v̇, ṗ, ṙ) block; surge is decoupled (its row and column are diagonal).
    inverse: Matrix3<f64>,
    inverse_roll_yaw: Matrix2<f64>,
    waves: WaveForceModel,
    /// The calm-water GZ table (the same for every wave: computed once).
    calm_gz: GzTable,
    hull: Hull,
    kg: f64,
    rho: f64,
    g: f64,
}

impl Vessel {
    /// The ship's broaching model with its hull; needs `[propulsion]`.
    pub fn new(ship: &Ship, hull: &Hull) -> Result<Self> {
        let surge = ship.surge_model()?.ok_or_else(|| Error::Missing {
            field: "[propulsion]".into(),
            hint: "the broaching models need the calm-water thrust and resistance".into(),
        })?;
        let m = ship.displacement;
        let manoeuvring = ship.manoeuvring()?;
        let man = manoeuvring.as_ref();
        let origin_x = man
            .and_then(|m| m.origin_x)
            .unwrap_or(ship.lcg.unwrap_or(0.0));
        let xg = ship.lcg.unwrap_or(0.0) - origin_x;
        let zg = ship.kg - ship.draught;
        let kzz = man
            .and_then(|m| m.radius_gyration_yaw)
            .unwrap_or(0.25 * ship.lpp);
        let mut roll_model = None;
        let (coefficients, estimated) = match man.and_then(|m| m.coefficients.clone()) {
            Some(c) => (c, false),
            None => {
                // Roll damping and added inertia from the GM the restoring uses, the hull's
                // KM − KG (issue 18, finding 6: a given `gm_t_m` that differs from the hull's
                // left the damping on one GM and the GZ on another).
                let mut one_gm = ship.clone();
                let hull_gm = hull.hydrostatics(ship.rho).km_t - ship.kg;
                if hull_gm > 0.0 {
                    one_gm.gm_t = hull_gm;
                }
                let roll = one_gm.roll_model();
                roll_model = Some(roll);
                let wn = roll.natural_frequency();
                (
                    estimate(&EstimateInput {
                        length: ship.lpp,
                        breadth: ship.breadth,
                        draught: ship.draught,
                        block_coefficient: ship.block_coefficient,
                        rho: ship.rho,
                        roll_added_inertia: (roll.virtual_inertia()
                            - m * ship.radius_gyration_roll.powi(2))
                        .max(0.0),
                        roll_damping: roll.damping(wn, 0.0, 0.0),
                        roll_quadratic_damping: roll.quadratic_damping(0.0),
                    }),
                    true,
                )
            }
        };
        let a = &coefficients.acceleration;
        let ixx = m * (ship.radius_gyration_roll.powi(2) + zg * zg);
        let izz = m * (kzz * kzz + xg * xg);
        // Product of inertia about O of a body whose G is at (x_G, 0, z_G): I_xz = m x_G z_G
        // (the report's m x_G z_G terms, §4.2.2.2).
        let ixz = m * xg * zg;
        #[rustfmt::skip]
        let mm = Matrix3::new(
            m - a[0][0], -m * zg - a[0][1], m * xg - a[0][2],
            -m * zg - a[1][0], ixx - a[1][1], -ixz - a[1][2],
            m * xg - a[2][0], -ixz - a[2][1], izz - a[2][2],
        );
        let singular = || {
            Error::Inconsistent(
                "the inertia matrix of the ship with its manoeuvring coefficients is singular"
                    .into(),
            )
        };
        let inverse = mm.try_inverse().ok_or_else(singular)?;
        let inverse_roll_yaw = Matrix2::new(mm[(1, 1)], mm[(1, 2)], mm[(2, 1)], mm[(2, 2)])
            .try_inverse()
            .ok_or_else(singular)?;
        let volume = hull.hydrostatics(1.0).volume;
        let stations = Stations::new(hull);
        // Each heel's draught search starts from the previous heel's water level.
        let mut level = None;
        let mut gz = |deg: f64| -> Result<f64> {
            let (g, h) = stations.gz_level(deg.to_radians(), ship.kg, volume, None, level)?;
            level = Some(h);
            Ok(g)
        };
        let gm_hull = hull.hydrostatics(ship.rho).km_t - ship.kg;
        if gm_hull <= 0.0 {
            return Err(Error::Inconsistent(format!(
                "the hull is unstable upright at KG {} m (GM {gm_hull:.3} m)",
                ship.kg
            )));
        }
        let mut vanishing = 90f64.to_radians();
        let mut prev = (0.0, 0.0);
        for i in 1..=90 {
            let d = i as f64;
            let v = gz(d)?;
            if v <= 0.0 {
                // Linear interpolation between the last positive and this value.
                vanishing = (prev.0 + (d - prev.0) * prev.1 / (prev.1 - v)).to_radians();
                break;
            }
            prev = (d, v);
        }
        let calm_gz = GzTable::new(
            hull,
            ship.kg,
            ship.lpp,
            0.0,
            90f64.to_radians(),
            gz_heel_steps(),
            1,
        )?;
        Ok(Vessel {
            length: ship.lpp,
            mass: m,
            surge,
            centre_of_gravity: (xg, zg),
            origin_x,
            coefficients,
            estimated,
            steering: ship.steering()?,
            vanishing_angle: vanishing,
            gm_hull,
            downflooding_angle: ship.downflooding_angle(),
            crew_height: ship
                .points()
                .iter()
                .map(|p| p.z)
                .reduce(f64::max)
                .or(ship.depth().map(|d| d - ship.draught))
                .unwrap_or(0.0)
                .max(0.0),
            roll: roll_model,
            inverse,
            inverse_roll_yaw,
            waves: WaveForceModel::new(hull, ship.rho, ship.g, origin_x, ship.draught),
            calm_gz,
            hull: hull.clone(),
            kg: ship.kg,
            rho: ship.rho,
            g: ship.g,
        })
    }

    /// Gravity g [m/s²].
    pub fn gravity(&self) -> f64 {
        self.g
    }

    /// The roll damping [N·m·s/rad] added to the estimated K_p at speed U [m/s]: the increase of
    /// the closed-form roll model's viscous damping from zero speed to U (Ikeda's lift and the
    /// speed corrections with `[roll] damping = "ikeda"`; zero with a fraction of critical, or
    /// with a `[manoeuvring]` table, whose K_p is the user's). Issue 18, finding 6.
    pub fn roll_speed_damping(&self, speed: f64) -> f64 {
        self.roll
            .map_or(0.0, |r| r.viscous_damping(speed) - r.viscous_damping(0.0))
    }

    /// Wave surge force amplitude f [N] of the hull in a wave of length λ and height H [m]
    /// ([`super::surf_riding::surge_force_amplitude`]).
    pub fn surge_force(&self, wave_length: f64, wave_height: f64) -> Result<f64> {
        super::surf_riding::surge_force_amplitude(
            &self.hull,
            self.rho,
            self.g,
            wave_length,
            wave_height,
        )
    }

    /// The wave-dependent parts for a regular wave of length λ and height H [m] met at the
    /// commanded heading χ_c [rad] (broaching convention: 0 = waves from dead astern).
    pub fn prepare(&self, wave_length: f64, wave_height: f64, heading: f64) -> Result<WaveCase> {
        let lambda = require_positive("wave length", wave_length, "m")?;
        let height = require_in(
            "wave height",
            wave_height,
            0.0,
            lambda / 7.0,
            false,
            "m (0 to λ/7, the breaking limit)",
        )?;
        let heading = require_in(
            "heading",
            heading,
            -std::f64::consts::PI,
            std::f64::consts::PI,
            false,
            "rad (−180° to 180°)",
        )?;
        let along = lambda / heading.cos().abs().max(0.1);
        let phi_max = 90f64.to_radians();
        let gz = GzTable::new(
            &self.hull,
            self.kg,
            along,
            height,
            phi_max,
            gz_heel_steps(),
            GZ_PHASES,
        )?;
        let k = 2.0 * std::f64::consts::PI / lambda;
        let omega = (self.g * k).sqrt();
        Ok(WaveCase {
            wave_length: lambda,
            wave_height: height,
            heading,
            forces: self.waves.in_wave(lambda, height),
            gz,
            calm: self.calm_gz.clone(),
            k,
            celerity: omega / k,
            orbital: 0.5 * height * omega,
        })
    }
}

/// A regular wave prepared for one ship and commanded heading.
#[derive(Debug, Clone, serde::Serialize)]
pub struct WaveCase {
    /// λ [m].
    pub wave_length: f64,
    /// H [m].
    pub wave_height: f64,
    /// Commanded heading χ_c [rad].
    pub heading: f64,
    forces: RegularWaveForces,
    gz: GzTable,
    calm: GzTable,
    k: f64,
    /// Celerity c [m/s].
    pub celerity: f64,
    /// Orbital velocity amplitude aω at the surface [m/s].
    orbital: f64,
}

/// Run timing [s].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Timing {
    /// Wave ramp.
    pub ramp: f64,
    /// Simulated time.
    pub duration: f64,
    /// Final window for the surf-riding test.
    pub window: f64,
    /// Output interval.
    pub output_step: f64,
}

impl Default for Timing {
    /// 300 s with a 100 s ramp and a 100 s window, output every 0.25 s. Capture close to the
    /// surf-riding threshold takes longer (docs/decisions.md#d-br-15): lengthen both for that.
    fn default() -> Self {
        Timing {
            ramp: 100.0,
            duration: 300.0,
            window: 100.0,
            output_step: 0.25,
        }
    }
}

/// Options of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// The equations.
    pub model: ModelKind,
    /// Timing.
    pub timing: Timing,
    /// Event thresholds.
    pub thresholds: Thresholds,
    /// Initial position of O from a trough, in wave lengths (default 0).
    pub initial_phase: f64,
    /// Roll–yaw model: hold ξ at this phase [wave lengths]; None: let it advance. Ignored by
    /// the 4-DOF model.
    pub hold_phase: Option<f64>,
    /// Keep the time history.
    pub keep_trace: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            model: ModelKind::FourDof,
            timing: Timing::default(),
            thresholds: Thresholds::default(),
            initial_phase: 0.0,
            hold_phase: None,
            keep_trace: false,
        }
    }
}

/// What a run found.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The classification.
    pub zone: Zone,
    /// Nominal calm-water speed [m/s].
    pub speed: f64,
    /// Propeller (impeller) rate that gives it [1/s].
    pub rate: f64,
    /// Largest |φ| [rad].
    pub max_roll: f64,
    /// Largest |χ − χ_c| [rad].
    pub max_heading_deviation: f64,
    /// Largest |r| [rad/s].
    pub max_yaw_rate: f64,
    /// Largest |δ| [rad].
    pub max_deflection: f64,
    /// Mean ξ̇ over the final window [m/s] (negative: overtaken by the waves).
    pub mean_relative_speed: f64,
    /// Mean surge speed over the final window [m/s].
    pub mean_speed: f64,
    /// Time of the first broaching state or of capsize [s].
    pub event_time: Option<f64>,
    /// The capsize angle used [rad].
    pub capsize_angle: f64,
    /// Time history: states (ξ, u, v, p, r, φ, χ, δ) at the output times.
    pub trace: Option<Trajectory<8>>,
}

/// The phase [wave lengths] of the largest wave yaw moment towards the commanded turn (the
/// roll–yaw model's default critical phase).
pub fn critical_phase(case: &WaveCase) -> f64 {
    let sign = if case.heading < 0.0 { -1.0 } else { 1.0 };
    let chi = if case.heading == 0.0 {
        1f64.to_radians()
    } else {
        case.heading
    };
    (0..72)
        .map(|i| i as f64 / 72.0)
        .max_by(|a, b| {
            let n = |ph: f64| sign * case.forces.loads(chi, ph * case.wave_length).yaw;
            n(*a).total_cmp(&n(*b))
        })
        .unwrap_or(0.0) // invariant: 72 candidates
}

/// Runs one case at nominal Froude number Fn (calm-water speed Fn√(gL), reached by the
/// propeller rate that gives it) and classifies it.
pub fn simulate(
    vessel: &Vessel,
    case: &WaveCase,
    froude: f64,
    opts: &RunOptions,
) -> Result<Outcome> {
    let froude = require_in("Froude number", froude, 0.0, 1.5, true, "(0 to 1.5)")?;
    let tm = &opts.timing;
    if !(tm.duration > 0.0 && tm.duration.is_finite()) || tm.ramp < 0.0 || tm.window <= 0.0 {
        return Err(Error::Inconsistent(format!(
            "timing: duration {} s, ramp {} s, window {} s (all positive, ramp may be 0)",
            tm.duration, tm.ramp, tm.window
        )));
    }
    let u0 = froude * (vessel.g * vessel.length).sqrt();
    let rate = vessel.surge.rate_for_speed(u0)?;
    let hold = opts.model == ModelKind::RollYaw && opts.hold_phase.is_some();
    let xi0 = case.wave_length
        * opts
            .hold_phase
            .filter(|_| hold)
            .unwrap_or(opts.initial_phase);
    let eq = Equations {
        vessel,
        case,
        rate,
        kind: opts.model,
        hold,
        ramp: tm.ramp,
        roll_speed_damping: vessel.roll_speed_damping(u0),
    };
    let capsize = opts
        .thresholds
        .capsize_angle
        .unwrap_or(vessel.vanishing_angle)
        .min(90f64.to_radians());
    let stop = move |_t: f64, y: &[f64; 8]| capsize - y[5].abs();
    let settings = Settings {
        rtol: 1e-6,
        atol: 1e-8,
        output_step: tm.output_step,
        ..Settings::default()
    };
    let y0 = [xi0, u0, 0.0, 0.0, 0.0, 0.0, case.heading, 0.0];
    let traj = integrate(&eq, 0.0, tm.duration, y0, &settings, Some(&stop))?;
    let th = &opts.thresholds;
    let mut out = Outcome {
        zone: Zone::None,
        speed: u0,
        rate,
        max_roll: 0.0,
        max_heading_deviation: 0.0,
        max_yaw_rate: 0.0,
        max_deflection: 0.0,
        mean_relative_speed: 0.0,
        mean_speed: 0.0,
        event_time: None,
        capsize_angle: capsize,
        trace: None,
    };
    for (t, y) in traj.t.iter().zip(&traj.y) {
        let err = y[6] - case.heading;
        out.max_roll = out.max_roll.max(y[5].abs());
        out.max_heading_deviation = out.max_heading_deviation.max(err.abs());
        out.max_yaw_rate = out.max_yaw_rate.max(y[4].abs());
        out.max_deflection = out.max_deflection.max(y[7].abs());
        if out.zone == Zone::None && is_broaching(th, err, y[7], vessel.steering.max_angle) {
            out.zone = Zone::Broaching;
            out.event_time = Some(*t);
        }
    }
    let t_end = traj.t.last().copied().unwrap_or(0.0);
    let window: Vec<&[f64; 8]> = traj
        .t
        .iter()
        .zip(&traj.y)
        .filter(|(t, _)| **t >= t_end - tm.window)
        .map(|(_, y)| y)
        .collect();
    let xi: Vec<f64> = window.iter().map(|y| y[0]).collect();
    let xi_dot: Vec<f64> = window
        .iter()
        .map(|y| {
            if hold {
                0.0
            } else {
                y[1] * y[6].cos() - y[2] * y[6].sin() - case.celerity
            }
        })
        .collect();
    out.mean_relative_speed = xi_dot.iter().sum::<f64>() / xi_dot.len().max(1) as f64;
    out.mean_speed = window.iter().map(|y| y[1]).sum::<f64>() / window.len().max(1) as f64;
    if traj.stopped {
        out.zone = Zone::Capsize;
        out.event_time = Some(t_end);
    } else if out.zone == Zone::None
        && opts.model == ModelKind::FourDof
        && is_captured(th, &xi, &xi_dot, case.wave_length, case.celerity)
    {
        out.zone = Zone::SurfRiding;
    }
    if opts.keep_trace {
        out.trace = Some(traj);
    }
    Ok(out)
}

/// The built-in SuperSeaCat 3's 4-DOF model on its generated hull, for tests.
#[cfg(test)]
pub(crate) fn ssc3_vessel() -> Vessel {
    let ship = Ship::from_toml(crate::ship::SSC3_TOML).unwrap();
    let hull = ship.generated_hull().unwrap().unwrap();
    Vessel::new(&ship, &hull).unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::broaching::integrate::Dynamics;

    #[test]
    fn equations_are_odd_under_port_starboard_mirroring() {
        // Mirroring (v, p, r, φ, χ, δ) → −(…) at the mirrored heading must give exactly the
        // mirrored derivatives: a sign slip in a wave load, GZ, steering or coefficient term
        // would break it.
        let v = ssc3_vessel();
        let a = v.prepare(132.0, 6.0, 0.3).unwrap();
        let b = v.prepare(132.0, 6.0, -0.3).unwrap();
        for kind in [ModelKind::FourDof, ModelKind::RollYaw] {
            let eq = |case| Equations {
                vessel: &v,
                case,
                rate: 8.0,
                kind,
                hold: false,
                ramp: 10.0,
                roll_speed_damping: 1e5,
            };
            let y = [12.0, 10.0, 0.3, 0.02, 0.01, 0.1, 0.35, -0.1];
            let mirror = |y: &[f64; 8]| {
                let mut m = *y;
                for x in m.iter_mut().skip(2) {
                    *x = -*x;
                }
                m
            };
            let (mut da, mut db) = ([0.0; 8], [0.0; 8]);
            eq(&a).rhs(5.0, &y, &mut da);
            eq(&b).rhs(5.0, &mirror(&y), &mut db);
            assert_eq!(mirror(&da), db, "{kind:?}");
            assert!(da[2..].iter().all(|d| *d != 0.0) || kind == ModelKind::RollYaw);
        }
    }
}
