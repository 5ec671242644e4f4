//! Ikeda's roll damping wired into the closed-form roll model (docs/decisions.md#d-ro-12,
//! docs/roll-damping.md "In the models").
//!
//! With `[roll] damping = "ikeda"` the viscous part of the roll damping is Ikeda's friction,
//! eddy, hull-lift and bilge-keel components ([`crate::hydro::ikeda::ikeda`] on the ship's
//! hull; without a hull Kawahara's formula, [`crate::hydro::ikeda::kawahara::kawahara`]),
//! evaluated once at the closed form's roll natural frequency ω_φ and the amplitude
//! `[roll] ikeda_amplitude_deg`, and carried per speed by [`ViscousLaw`]:
//!
//! B₁(U) = B_F0 (1 + 4.1U/(ω_φL)) + (B_L/U)·U + B_BK,1,
//! B₂(U) = B_E2,0 K²/(1 + K²) + B_BK,2, K = 0.04 ω_φL/U,
//!
//! which are exactly Ikeda's speed corrections (the same functions `ikeda` applies), so no
//! table and no interpolation. B₁ adds to the linear roll damping; B₂ (moment B₂φ̇|φ̇|) goes
//! through the stochastic linearisation in a sea state (statistics::short_term::linearisation)
//! and, where there is no sea (RAOs), is taken at the reference amplitude,
//! (8/3π) ω_φ φ_a B₂. The wave part is the closed form's own L·b₄₄(ϖ), already in the roll
//! equation: Ikeda's wave component is reported ([`Ship::roll_damping`]), never added.

use super::roll::RollModel;
pub use super::roll::{ViscousLaw, ViscousMethod};
use crate::error::Result;
use crate::hydro::ikeda::kawahara::{kawahara, KawaharaInput};
use crate::hydro::ikeda::{ikeda, Component, IkedaInput, RollCondition, RollDamping};
use crate::ship::Ship;

/// Kinematic viscosity of sea water at 15 °C ν [m²/s] (ITTC 2011), for the friction component.
pub const NU_SEAWATER: f64 = 1.19e-6;

/// Ikeda's (or Kawahara's) components of one ship at one speed and amplitude, with the wave
/// component replaced by the closed form's L·b₄₄(ω_φ).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RollDampingReport {
    /// Ikeda on the hull, or Kawahara without one.
    pub method: ViscousMethod,
    /// ω_φ [rad/s].
    pub omega: f64,
    /// φ_a [rad].
    pub amplitude: f64,
    /// U [m/s].
    pub speed: f64,
    /// The components; `wave` is the closed form's L·b₄₄(ω_φ) and `total` their sum.
    pub damping: RollDamping,
    /// The wave component Ikeda's (hull) or Kawahara's (fit) method would give at this speed
    /// [N·m·s/rad]: Ikeda's is the same L·b₄₄ times Ikeda's wave speed factor, Kawahara's its
    /// own zero-speed fit times that factor. Reported only.
    pub method_wave: f64,
    /// The critical damping 2√(C₄₄(I₄ + A₄₄)) the fractions are of [N·m·s/rad]: the closed
    /// form's, or the strip model's 2C₄₄/ω_φ.
    pub critical_damping: f64,
}

/// Kerlen's (1970) midship-coefficient estimate C_m = 1.006 − 0.0056 C_B^−3.56, held in
/// [0.5, 0.995] (docs/decisions.md#d-ro-12).
pub fn kerlen_midship_coefficient(cb: f64) -> f64 {
    (1.006 - 0.0056 * cb.powf(-3.56)).clamp(0.5, 0.995)
}

impl Ship {
    /// The closed-form roll model (docs/decisions.md#roll) of this ship with its `[roll]` options.
    /// With `[roll] damping = "ikeda"` its viscous damping is Ikeda's per speed
    /// (docs/decisions.md#d-ro-12).
    pub fn roll_model(&self) -> RollModel {
        let m = RollModel::new(&self.roll_hull(), &self.roll);
        // The law is computed here, from the validated ship, so that the ship does not depend
        // on the models built on it (tests/architecture.rs); `Ship::check_roll_damping`
        // surfaces its warnings and its (impossible after validation) errors at load.
        match self.roll.method {
            crate::ship::RollDampingMethod::Ikeda => match self.viscous_law() {
                Ok((law, _)) => m.with_viscous_law(law),
                Err(_) => m,
            },
            crate::ship::RollDampingMethod::Fraction => m,
        }
    }

    /// Midship section coefficient: the `[ship] midship_coefficient`, else Kerlen's estimate
    /// from C_B ([`kerlen_midship_coefficient`]); the flag says whether it was estimated.
    pub fn midship_coefficient(&self) -> (f64, bool) {
        match self.midship_coefficient {
            Some(c) => (c, false),
            None => (kerlen_midship_coefficient(self.block_coefficient), true),
        }
    }

    /// Ikeda's components on the ship's hull ([`Ship::hull_geometry`]; Kawahara's formula
    /// without one, or with a hull of fewer than two sections) at the closed form's roll natural
    /// frequency ω_φ, the amplitude φ_a [rad] and speed U [m/s], with the bilge keels of
    /// `[roll]`. The wave component is the closed form's L·b₄₄(ω_φ), already in the closed
    /// form's roll equation; fractions of critical are of the closed form's 2√(C₄₄(I₄+A₄₄)).
    /// Out-of-range inputs give `damping.warnings`, never an error.
    pub fn roll_damping(&self, amplitude: f64, speed: f64) -> Result<RollDampingReport> {
        let model = RollModel::new(&self.roll_hull(), &self.roll);
        // With the strip model chosen (`use_model`), the components are those it applies
        // (issue 26, defects 1 and 3): at its own roll natural frequency, with the strips'
        // potential roll damping about G as the wave part. Strip theory carries the speed in its
        // own equations, so Ikeda's wave speed factor is not stacked on it (it gave ×8 at
        // 10 kn); it is reported as `method_wave` only. Else the closed form's ω_φ and
        // L·b₄₄(ω_φ), which its roll equation already has (not speed corrected).
        let strip = (self.model() == crate::ship::ModelKind::Strip)
            .then(|| super::model::strip_of(self))
            .flatten();
        let (omega, wave, restoring, inertia) = match &strip {
            Some(m) => {
                let w = m.roll_natural_frequency();
                let c44 = m.restoring()[3];
                (w, m.roll_coefficients_about_g(w).1, c44, c44 / (w * w))
            }
            None => {
                let w = model.natural_frequency();
                (
                    w,
                    self.lpp * model.sectional_damping(w),
                    model.restoring(),
                    model.virtual_inertia(),
                )
            }
        };
        let (method, mut d) = self.components(&model, omega, amplitude, speed, wave)?;
        let method_wave = d.wave.equivalent;
        // Fractions of the critical damping of the model the components serve.
        let s = crate::hydro::ikeda::Scales::new(
            omega,
            amplitude,
            self.rho,
            self.volume(),
            self.breadth,
            self.g,
            restoring,
            inertia,
        );
        let rescale = |c: Component| s.component(c.linear, c.quadratic);
        d.friction = rescale(d.friction);
        d.eddy = rescale(d.eddy);
        d.lift = rescale(d.lift);
        d.bilge_keel = rescale(d.bilge_keel);
        d.wave = s.component(wave, 0.0);
        let parts = [d.friction, d.eddy, d.lift, d.wave, d.bilge_keel];
        d.total = s.component(
            parts.iter().map(|c| c.linear).sum(),
            parts.iter().map(|c| c.quadratic).sum(),
        );
        Ok(RollDampingReport {
            method,
            omega,
            amplitude,
            speed,
            damping: d,
            method_wave,
            critical_damping: 2.0 * (restoring * inertia).sqrt(),
        })
    }

    /// Ikeda (with a hull of ≥ 2 sections) or Kawahara at ω_φ, φ_a and U, with the given
    /// zero-speed wave damping for Ikeda's wave component.
    fn components(
        &self,
        model: &RollModel,
        omega: f64,
        amplitude: f64,
        speed: f64,
        wave: f64,
    ) -> Result<(ViscousMethod, RollDamping)> {
        let bk = self.roll.bilge_keel;
        let mut notes = Vec::new();
        if let Some(hull) = self.hull_geometry() {
            match IkedaInput::from_hull(hull, self.kg, self.rho, NU_SEAWATER, self.g, bk) {
                Ok(input) => {
                    let cond = RollCondition {
                        omega,
                        amplitude,
                        speed,
                        wave_damping_zero_speed: wave,
                        restoring: model.restoring(),
                        inertia: model.virtual_inertia(),
                    };
                    return Ok((ViscousMethod::Ikeda, ikeda(&input, &cond)?));
                }
                Err(e) => notes.push(format!(
                    "Ikeda's method cannot use the hull ({e}); Kawahara's formula used"
                )),
            }
        }
        let (cm, estimated) = self.midship_coefficient();
        if estimated {
            notes.push(format!(
                "C_m = {cm:.3} estimated from C_B = {:.3} (Kerlen 1970); give [ship] \
                 midship_coefficient",
                self.block_coefficient
            ));
        }
        let input = KawaharaInput {
            length: self.lpp,
            breadth: self.breadth,
            draught: self.draught,
            block_coefficient: self.block_coefficient,
            midship_coefficient: cm,
            og: self.draught - self.kg,
            rho: self.rho,
            nu: NU_SEAWATER,
            g: self.g,
            bilge_keel: bk,
        };
        let mut d = kawahara(
            &input,
            omega,
            amplitude,
            speed,
            model.restoring(),
            model.virtual_inertia(),
        )?;
        notes.append(&mut d.warnings);
        d.warnings = notes;
        Ok((ViscousMethod::Kawahara, d))
    }

    /// The viscous law of `[roll] damping = "ikeda"` at the `[roll]` amplitude, and the
    /// warnings of its evaluation (each prefixed "roll damping (ikeda|kawahara):").
    /// With `[roll] damping = "ikeda"`: the warnings of Ikeda's (or Kawahara's) method for this
    /// ship (inputs outside their ranges, prefixed `roll damping (…):`), or its error. Empty
    /// otherwise. The command line calls it when it loads a ship.
    pub fn check_roll_damping(&self) -> Result<Vec<String>> {
        if self.roll.method != crate::ship::RollDampingMethod::Ikeda {
            return Ok(Vec::new());
        }
        self.viscous_law().map(|(_, w)| w)
    }

    pub(crate) fn viscous_law(&self) -> Result<(ViscousLaw, Vec<String>)> {
        let model = RollModel::new(&self.roll_hull(), &self.roll);
        self.viscous_law_at(model.natural_frequency())
    }

    /// [`Ship::viscous_law`] evaluated at the roll natural frequency ω_φ [rad/s] of the model
    /// it serves: the closed form's, or the strip model's (issue 26, defect 1).
    pub(crate) fn viscous_law_at(&self, omega: f64) -> Result<(ViscousLaw, Vec<String>)> {
        let model = RollModel::new(&self.roll_hull(), &self.roll);
        let phi = self.roll.ikeda_amplitude;
        let (method, zero) = self.components(&model, omega, phi, 0.0, 0.0)?;
        // Lift is ∝ U: its value at 1 m/s is the slope.
        let (_, unit) = self.components(&model, omega, phi, 1.0, 0.0)?;
        let law = ViscousLaw {
            method,
            omega,
            amplitude: phi,
            length: self.lpp,
            friction: zero.friction.linear,
            lift_per_speed: unit.lift.linear,
            bilge_keel_linear: zero.bilge_keel.linear,
            eddy_quadratic: zero.eddy.quadratic,
            bilge_keel_quadratic: zero.bilge_keel.quadratic,
        };
        let warnings = zero
            .warnings
            .iter()
            .map(|w| format!("roll damping ({}): {w}", method.name()))
            .collect();
        Ok((law, warnings))
    }
}

#[cfg(test)]
mod tests;
