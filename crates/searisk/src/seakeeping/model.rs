//! One response model for every downstream computation: the report's closed form, or strip
//! theory on the hull's sections. Statistics, criteria, operability, risk and studies call
//! [`ResponseModel::new`] on a ship and never see which model it is; the ship carries the
//! choice ([`use_model`]).

use std::sync::Arc;

use num_complex::Complex64;

use super::response::{ClosedFormModel, FrequencyResponse};
use super::vertical::VerticalTransfer;
use crate::error::{Error, Result};
use crate::hydro::strip::{RigidBody, StripCase, StripModel, StripResponse};
use crate::ship::{ModelCache, ModelKind, Ship};
use crate::waves::Kinematics;

/// A ship's response model (the closed form unless [`use_model`] chose another).
#[derive(Debug, Clone, serde::Serialize)]
pub enum ResponseModel {
    /// The report's closed form, eqs. (1.1)–(3.2) and R1–R9.
    ClosedForm(ClosedFormModel),
    /// Strip theory (Salvesen, Tuck & Faltinsen 1970) on the hull's sections.
    Strip(StripResponses),
}

/// The strip model of a ship with its roll damping.
#[derive(Debug, Clone, serde::Serialize)]
pub struct StripResponses {
    #[serde(skip)]
    model: Arc<StripModel>,
    /// Viscous roll damping added to the strips' potential damping [N·m·s/rad] (fraction mode;
    /// 0 in Ikeda mode).
    viscous_roll_damping: f64,
    /// Ikeda's viscous law per speed (`[roll] damping = "ikeda"`), replacing the fraction.
    viscous_law: Option<super::roll::ViscousLaw>,
    /// Quadratic roll damping B₂ [N·m·s²/rad²], linearised per sea state.
    quadratic_roll_damping: f64,
    /// Height of G above the waterline [m].
    roll_axis_z: f64,
    g: f64,
}

impl StripResponses {
    /// Ikeda's viscous law the strip model applies (`[roll] damping = "ikeda"`), evaluated at
    /// its own roll frequency; None in fraction mode.
    pub fn viscous_law(&self) -> Option<&super::roll::ViscousLaw> {
        self.viscous_law.as_ref()
    }

    /// The linear viscous roll damping at speed U [m/s] [N·m·s/rad]: the fraction of critical,
    /// or Ikeda's friction + lift + linear bilge keel B₁(U) ([`super::roll::ViscousLaw::linear`]).
    fn linear_roll_damping(&self, speed: f64) -> f64 {
        self.viscous_roll_damping + self.viscous_law.map_or(0.0, |l| l.linear(speed))
    }

    /// The outputs of a strip evaluation as a [`FrequencyResponse`].
    fn response(&self, kin: Kinematics, sin_beta: f64, r: &StripResponse) -> FrequencyResponse {
        FrequencyResponse {
            kin,
            vertical: VerticalTransfer {
                heave: r.heave,
                pitch: r.pitch,
                f: 0.0,
                eta: 0.0,
                kappa: 1.0,
            },
            roll: r.roll,
            // Sway of the roll axis through G: the lateral displacement at (0, z_G).
            sway: r.sway - r.roll * self.roll_axis_z,
            yaw: r.yaw,
            vbm: r.vbm,
            sin_beta,
            g: self.g,
            roll_axis_z: self.roll_axis_z,
        }
    }
}

/// Chooses the response model of `ship`: for [`ModelKind::Strip`] it needs the ship's hull
/// (`[hull]`; the error says so) and solves its sections once (the tables are shared by the
/// ship's clones). Errors: no hull, or a section the strip theory cannot take (named).
pub fn use_model(ship: &mut Ship, kind: ModelKind) -> Result<()> {
    if kind == ModelKind::Refined {
        super::refined::prepare(ship)?;
    }
    if kind == ModelKind::Strip && strip_of(ship).is_none() {
        let hull = ship.hull_geometry().ok_or_else(|| Error::Missing {
            field: "[hull]".into(),
            hint: "--model strip needs the hull's sections: add `[hull] generator = \"v\"` (or \
                   box, round-bilge, hard-chine) or `offsets_file = \"hull.csv\"` to the ship file \
                   (docs/ship-file.md)"
                .into(),
        })?;
        let body = RigidBody {
            mass: ship.displacement(),
            z_g: ship.kg() - ship.draught(),
            k_xx: ship.radius_gyration_roll(),
            k_yy: ship.radius_gyration_pitch(),
            k_zz: ship
                .manoeuvring_table()
                .and_then(|m| m.radius_gyration_yaw_m)
                .filter(|k| k.is_finite() && *k > 0.0)
                .unwrap_or(ship.radius_gyration_pitch()),
            gm_t: ship.gm_t(),
        };
        let model = StripModel::new(hull, body, ship.rho(), ship.g())?;
        ship.model_cache = ModelCache(Some(Arc::new(model)));
    }
    ship.model = kind;
    Ok(())
}

/// The prepared strip model of a ship, if [`use_model`] built one.
pub(crate) fn strip_of(ship: &Ship) -> Option<Arc<StripModel>> {
    ship.model_cache
        .0
        .clone()
        .and_then(|a| a.downcast::<StripModel>().ok())
}

impl ResponseModel {
    /// The model of a validated ship: the one [`use_model`] chose (the closed form by default).
    pub fn new(ship: &Ship) -> Self {
        match (ship.model(), strip_of(ship)) {
            (ModelKind::Strip, Some(model)) => {
                let r = ship.roll();
                // Ikeda mode has no fraction-of-critical part: its linear components (friction,
                // lift, linear bilge keel) are added per speed and its quadratic ones linearised,
                // all evaluated at the strip model's own roll frequency (issue 26, defect 1; until
                // then 0.05 of critical stood in for the linear part, and the peak was 2.1× low).
                // Should Ikeda's law fail (its errors are refused when the ship is validated),
                // the fraction of critical stands in, and the header says so.
                let law = match r.method {
                    crate::ship::RollDampingMethod::Ikeda => ship
                        .viscous_law_at(model.roll_natural_frequency())
                        .ok()
                        .map(|l| l.0),
                    crate::ship::RollDampingMethod::Fraction => None,
                };
                let (viscous, viscous_law) = match law {
                    Some(l) => (0.0, Some(l)),
                    None => (r.damping_fraction * model.critical_roll_damping(), None),
                };
                ResponseModel::Strip(StripResponses {
                    model,
                    viscous_roll_damping: viscous,
                    viscous_law,
                    quadratic_roll_damping: r.quadratic_damping,
                    roll_axis_z: ship.kg() - ship.draught(),
                    g: ship.g(),
                })
            }
            (ModelKind::Refined, _) => ResponseModel::ClosedForm(ClosedFormModel::refined(
                ship,
                super::refined::coefficients_of(ship),
            )),
            // Invariant: use_model sets Strip only with the tables built.
            _ => ResponseModel::ClosedForm(ClosedFormModel::new(ship)),
        }
    }

    /// Which model this is.
    pub fn kind(&self) -> ModelKind {
        match self {
            ResponseModel::ClosedForm(m) if m.is_refined() => ModelKind::Refined,
            ResponseModel::ClosedForm(_) => ModelKind::ClosedForm,
            ResponseModel::Strip(_) => ModelKind::Strip,
        }
    }

    /// A one-line description for output headers.
    pub fn description(&self) -> String {
        match self {
            ResponseModel::ClosedForm(m) if m.is_refined() => {
                "model: refined (the report's closed form on the box with the ship's waterplane, \
                 with factors fitted on strip theory; docs/refined-model.md)"
                    .into()
            }
            ResponseModel::ClosedForm(_) => {
                "model: closed-form (Jensen, Mansour & Olsen 2004; decoupled roll)".into()
            }
            ResponseModel::Strip(s) => {
                let (n, wet) = s.model.stations();
                format!(
                    "model: strip (Salvesen, Tuck & Faltinsen 1970, close-fit sections: {wet} of {n} \
                     stations{}; coupled heave-pitch and sway-roll-yaw; VBM from the sectional loads)",
                    if s.model.has_transom() { ", transom terms" } else { "" }
                )
            }
        }
    }

    /// The closed-form model, when this is it.
    pub fn closed_form(&self) -> Option<&ClosedFormModel> {
        match self {
            ResponseModel::ClosedForm(m) => Some(m),
            ResponseModel::Strip(_) => None,
        }
    }

    /// Gravity g [m/s²].
    pub fn g(&self) -> f64 {
        match self {
            ResponseModel::ClosedForm(m) => m.g(),
            ResponseModel::Strip(s) => s.g,
        }
    }

    /// Quadratic roll damping B₂ [N·m·s²/rad²] at speed V [m/s] (linearised per sea state by
    /// the statistics).
    pub fn quadratic_roll_damping(&self, speed: f64) -> f64 {
        match self {
            ResponseModel::ClosedForm(m) => m.roll().quadratic_damping(speed),
            ResponseModel::Strip(s) => {
                s.quadratic_roll_damping + s.viscous_law.map_or(0.0, |l| l.quadratic(speed))
            }
        }
    }

    /// Whether the roll damping has a quadratic part at some speed.
    pub fn has_quadratic_roll_damping(&self) -> bool {
        match self {
            ResponseModel::ClosedForm(m) => m.roll().has_quadratic_damping(),
            ResponseModel::Strip(s) => s.quadratic_roll_damping > 0.0 || s.viscous_law.is_some(),
        }
    }

    /// All transfer functions at wave frequency ω [rad/s], speed V [m/s] and heading β [rad].
    /// Regular waves: with Ikeda's roll damping its quadratic part is taken at the reference
    /// amplitude (as the closed form does, docs/decisions.md#d-ro-12).
    pub fn evaluate(&self, omega: f64, speed: f64, beta: f64) -> FrequencyResponse {
        match self {
            ResponseModel::ClosedForm(m) => m.evaluate(omega, speed, beta),
            ResponseModel::Strip(s) => {
                let extra = s
                    .viscous_law
                    .map_or(0.0, |l| l.regular_wave_equivalent(speed));
                self.evaluate_damped(omega, speed, beta, extra)
            }
        }
    }

    /// As [`ResponseModel::evaluate`], with `extra_roll_damping` [N·m·s/rad] added to the roll
    /// damping (the linearised quadratic part in a given sea state).
    pub fn evaluate_damped(
        &self,
        omega: f64,
        speed: f64,
        beta: f64,
        extra_roll_damping: f64,
    ) -> FrequencyResponse {
        match self {
            ResponseModel::ClosedForm(m) => {
                m.evaluate_damped(omega, speed, beta, extra_roll_damping)
            }
            ResponseModel::Strip(s) => {
                let kin = Kinematics::new(omega, speed, beta, s.g);
                let sin_beta = beta.sin();
                let r = s.model.evaluate(
                    &kin,
                    speed,
                    sin_beta,
                    s.linear_roll_damping(speed) + extra_roll_damping,
                );
                s.response(kin, sin_beta, &r)
            }
        }
    }

    /// [`ResponseModel::evaluate_damped`] at several speeds for one wave frequency ω [rad/s]
    /// and heading β [rad]: `out[i]` at `speeds[i]` with `extra_roll_damping[i]` (slices of
    /// equal length). Equal to the bit to one [`ResponseModel::evaluate_damped`] per speed;
    /// the strip model shares the speed-independent wave integrals between the speeds.
    pub fn evaluate_speeds(
        &self,
        omega: f64,
        speeds: &[f64],
        beta: f64,
        extra_roll_damping: &[f64],
        out: &mut [FrequencyResponse],
    ) {
        self.evaluate_grid(omega, speeds, &[beta], extra_roll_damping, out);
    }

    /// [`ResponseModel::evaluate_damped`] at one wave frequency ω [rad/s] for every heading of
    /// `headings` [rad] and speed of `speeds` [m/s]: `out[h * speeds.len() + i]` at
    /// `headings[h]` and `speeds[i]` with `extra_roll_damping[i]` [N·m·s/rad] (one per speed).
    /// The strip model computes the incident-wave integrals once per |sin β| and shares them
    /// between speeds, between β and 180° − β and between the signs of the encounter frequency
    /// (docs/hydrodynamics.md, "Cost"): equal to one evaluation per case to rounding (10⁻¹⁴
    /// relative), to the bit within one heading.
    pub fn evaluate_grid(
        &self,
        omega: f64,
        speeds: &[f64],
        headings: &[f64],
        extra_roll_damping: &[f64],
        out: &mut [FrequencyResponse],
    ) {
        assert!(
            speeds.len() == extra_roll_damping.len() && speeds.len() * headings.len() == out.len(),
            "one damping per speed and one output per (heading, speed)"
        );
        match self {
            ResponseModel::ClosedForm(m) => {
                let cases = headings
                    .iter()
                    .flat_map(|&b| speeds.iter().zip(extra_roll_damping).map(move |c| (b, c)));
                for (o, (beta, (&v, &e))) in out.iter_mut().zip(cases) {
                    *o = m.evaluate_damped(omega, v, beta, e);
                }
            }
            ResponseModel::Strip(s) => {
                let cases: Vec<StripCase> = headings
                    .iter()
                    .flat_map(|&beta| {
                        let sin_beta = beta.sin();
                        speeds
                            .iter()
                            .zip(extra_roll_damping)
                            .map(move |(&speed, &e)| StripCase {
                                kin: Kinematics::new(omega, speed, beta, s.g),
                                speed,
                                sin_beta,
                                extra_roll_damping: s.linear_roll_damping(speed) + e,
                            })
                    })
                    .collect();
                let mut r = vec![StripResponse::default(); cases.len()];
                s.model.evaluate_cases(&cases, &mut r);
                for ((o, c), r) in out.iter_mut().zip(&cases).zip(&r) {
                    *o = s.response(c.kin, c.sin_beta, r);
                }
            }
        }
    }

    /// Roll transfer function [rad/m] at wave frequency ω [rad/s], speed V [m/s] and heading
    /// β [rad] with `extra` linear damping [N·m·s/rad], for the stochastic linearisation.
    pub fn roll_transfer(&self, omega: f64, speed: f64, beta: f64, extra: f64) -> Complex64 {
        match self {
            ResponseModel::ClosedForm(m) => {
                let kin = Kinematics::new(omega, speed, beta, m.g());
                m.roll().transfer(&kin, speed, beta.sin(), extra)
            }
            ResponseModel::Strip(_) => self.evaluate_damped(omega, speed, beta, extra).roll,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::knots_to_ms;

    /// The batch over speeds equals one evaluation per speed to the bit, for both models, in
    /// head and following seas (where the fastest speed outruns the waves, ϖ < 0).
    #[test]
    fn evaluate_speeds_equals_evaluate_damped() {
        let base = Ship::from_toml(crate::ship::SSC3_TOML).unwrap();
        let mut strip = base.clone();
        use_model(&mut strip, ModelKind::Strip).unwrap();
        let speeds = [0.0, 5.0, 20.0, 40.0].map(knots_to_ms);
        let extra = [0.0, 1e6, 0.0, 3e5];
        for ship in [&base, &strip] {
            let m = ResponseModel::new(ship);
            for beta in [0.0_f64, 0.7, 2.0, std::f64::consts::PI] {
                for omega in [0.1, 0.4, 0.9, 2.5] {
                    let first = m.evaluate_damped(omega, 0.0, beta, 0.0);
                    let mut out = vec![first; speeds.len()];
                    m.evaluate_speeds(omega, &speeds, beta, &extra, &mut out);
                    for (i, o) in out.iter().enumerate() {
                        assert_eq!(*o, m.evaluate_damped(omega, speeds[i], beta, extra[i]));
                    }
                }
            }
        }
    }

    /// The grid over headings equals one evaluation per case: exactly for the closed form, to
    /// 10⁻¹² relative for the strip model, which shares the wave integrals of β and 180° − β
    /// (sin β equal to rounding) and of the two signs of ϖ (port and starboard headings, and
    /// following seas where the faster speeds outrun the waves).
    #[test]
    fn evaluate_grid_equals_evaluate_damped() {
        let base = Ship::from_toml(crate::ship::SSC3_TOML).unwrap();
        let mut strip = base.clone();
        use_model(&mut strip, ModelKind::Strip).unwrap();
        let speeds = [0.0, 5.0, 20.0, 40.0].map(knots_to_ms);
        let extra = [0.0, 1e6, 0.0, 3e5];
        let headings =
            [0.0, 15.0, 45.0, 90.0, 135.0, 165.0, 180.0, -45.0, 315.0].map(f64::to_radians);
        for (ship, exact) in [(&base, true), (&strip, false)] {
            let m = ResponseModel::new(ship);
            for omega in [0.1, 0.4, 0.9, 2.5] {
                let mut out = vec![FrequencyResponse::default(); speeds.len() * headings.len()];
                m.evaluate_grid(omega, &speeds, &headings, &extra, &mut out);
                // Per response: (grid, single, case) and the largest single value, the scale of
                // the round-off (roll in head seas is 10⁻¹⁹ of noise around zero).
                let mut cmp: [Vec<(Complex64, Complex64, String)>; 6] = Default::default();
                for (h, &beta) in headings.iter().enumerate() {
                    for (i, &v) in speeds.iter().enumerate() {
                        let one = m.evaluate_damped(omega, v, beta, extra[i]);
                        let got = &out[h * speeds.len() + i];
                        if exact {
                            assert_eq!(*got, one);
                            continue;
                        }
                        let pairs = [
                            (got.vertical.heave, one.vertical.heave),
                            (got.vertical.pitch, one.vertical.pitch),
                            (got.roll, one.roll),
                            (got.sway, one.sway),
                            (got.yaw, one.yaw),
                            (got.vbm, one.vbm),
                        ];
                        for (c, (a, b)) in cmp.iter_mut().zip(pairs) {
                            c.push((a, b, format!("ω {omega} β {beta} V {v}")));
                        }
                    }
                }
                for (j, c) in cmp.iter().enumerate() {
                    let scale = c.iter().map(|(_, b, _)| b.norm()).fold(0.0, f64::max);
                    for (a, b, case) in c {
                        assert!(
                            (a - b).norm() <= 1e-12 * scale,
                            "{case} response {j}: {a} vs {b}"
                        );
                    }
                }
            }
        }
    }
}
