//! `searisk roll-damping`: Ikeda's roll-damping components (Kawahara's formula without a
//! `[hull]`) at the closed form's roll natural frequency, as equivalent linear fractions of
//! critical (docs/roll-damping.md, docs/decisions.md#d-ro-12).
//!
//! The wave component is the closed form's own L·b₄₄(ω_φ) (the Frank-fit R7), the one its roll
//! equation already holds; when a strip-theory model (`--model strip`) exists, it will be that
//! model's sectional b₄₄ integrated. Ikeda's (or Kawahara's) own wave value is printed in the
//! header, not summed.

use crate::inputs;
use crate::io::Format;
use crate::io::{header, Table};
use anyhow::{Context, Result};
use clap::Args;
use searisk::hydro::ikeda::Component;
use searisk::seakeeping::roll_damping::RollDampingReport;
use searisk::units::ms_to_knots;
use std::path::PathBuf;

/// Arguments of `searisk roll-damping`.
#[derive(Args, Debug)]
pub struct RollDampingArgs {
    /// Ship file (TOML; see docs/ship-file.md).
    #[arg(long)]
    pub ship: PathBuf,
    /// Ship speed [kn].
    #[arg(long)]
    pub speed_kn: f64,
    /// Roll amplitude [deg] of the amplitude-dependent terms (default: the ship file's
    /// `[roll] ikeda_amplitude_deg`, else 10).
    #[arg(long)]
    pub roll_amplitude_deg: Option<f64>,
    /// Where the wave component comes from: closed-form (its Frank fit L b44, already in its roll
    /// equation) or strip (the strips' own potential roll damping about G, with Ikeda's speed
    /// correction; needs a [hull]).
    #[arg(long, value_enum, default_value = "closed-form")]
    pub model: crate::args::ModelArg,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// One component's dimensional values in the JSON.
#[derive(serde::Serialize)]
struct Dimensional {
    linear_n_m_s: f64,
    quadratic_n_m_s2: f64,
    equivalent_n_m_s: f64,
    nondimensional: f64,
}

impl From<&Component> for Dimensional {
    fn from(c: &Component) -> Self {
        Dimensional {
            linear_n_m_s: c.linear,
            quadratic_n_m_s2: c.quadratic,
            equivalent_n_m_s: c.equivalent,
            nondimensional: c.nondimensional,
        }
    }
}

#[derive(serde::Serialize)]
struct Json<'a> {
    ship: &'a str,
    method: &'static str,
    friction: f64,
    eddy: f64,
    lift: f64,
    wave: f64,
    bilge_keel: f64,
    total: f64,
    omega_rad_s: f64,
    natural_period_s: f64,
    amplitude_deg: f64,
    speed_kn: f64,
    critical_damping_n_m_s: f64,
    method_wave_n_m_s: f64,
    wave_source: &'static str,
    dimensional: std::collections::BTreeMap<&'static str, Dimensional>,
    warnings: Vec<String>,
}

const WAVE_SOURCE: &str = "closed-form Frank fit L b44(omega_phi) (R7), already in the roll \
                           equation; Ikeda's/Kawahara's own wave value is method_wave_n_m_s";
const WAVE_SOURCE_STRIP: &str = "strip theory: the strips' potential roll damping about G at \
                                 the strip model's omega_phi, as its equations apply it (Ikeda's \
                                 wave speed factor not stacked on it; with it: \
                                 method_wave_n_m_s)";

fn parts(r: &RollDampingReport, strip: bool) -> [(&'static str, &Component, &'static str); 6] {
    let d = &r.damping;
    [
        (
            "friction",
            &d.friction,
            "skin friction (Kato), x (1 + 4.1 U/(omega L))",
        ),
        ("eddy", &d.eddy, "eddy making, quadratic, x K^2/(1 + K^2)"),
        ("lift", &d.lift, "hull lift, linear in U"),
        (
            "wave",
            &d.wave,
            if strip {
                "strip theory b44 about G at omega_phi"
            } else {
                "closed-form L b44(omega_phi)"
            },
        ),
        ("bilge_keel", &d.bilge_keel, "normal force + hull pressure"),
        ("total", &d.total, "sum"),
    ]
}

/// `searisk roll-damping`.
pub fn run(a: &RollDampingArgs) -> Result<String> {
    let mut ship = inputs::load_ship(&a.ship)?;
    inputs::apply_model(&mut ship, a.model.into())?;
    let v = inputs::speed(&ship, a.speed_kn)?;
    let amplitude = match a.roll_amplitude_deg {
        Some(d) => searisk::error::require_in("--roll-amplitude-deg", d, 0.0, 45.0, true, "deg")?
            .to_radians(),
        None => ship.roll().ikeda_amplitude,
    };
    let r = ship
        .roll_damping(amplitude, v)
        .with_context(|| format!("roll damping of ship file {}", a.ship.display()))?;
    let critical = r.critical_damping;
    let strip = ship.model() == searisk::ship::ModelKind::Strip;
    let wave_source = if strip {
        WAVE_SOURCE_STRIP
    } else {
        WAVE_SOURCE
    };
    // The ship's own Ikeda warnings (at the file's amplitude) are replaced by this evaluation's.
    let mut warnings: Vec<String> = ship
        .warnings()
        .iter()
        .filter(|w| !w.starts_with("roll damping ("))
        .cloned()
        .collect();
    warnings.extend(
        r.damping
            .warnings
            .iter()
            .map(|w| format!("roll damping ({}): {w}", r.method.name())),
    );
    let period = 2.0 * std::f64::consts::PI / r.omega;
    if a.format == Format::Json {
        let d = &r.damping;
        let json = Json {
            ship: ship.name(),
            method: r.method.name(),
            friction: d.friction.fraction_of_critical,
            eddy: d.eddy.fraction_of_critical,
            lift: d.lift.fraction_of_critical,
            wave: d.wave.fraction_of_critical,
            bilge_keel: d.bilge_keel.fraction_of_critical,
            total: d.total.fraction_of_critical,
            omega_rad_s: r.omega,
            natural_period_s: period,
            amplitude_deg: amplitude.to_degrees(),
            speed_kn: ms_to_knots(v),
            critical_damping_n_m_s: critical,
            method_wave_n_m_s: r.method_wave,
            wave_source,
            dimensional: parts(&r, strip)
                .iter()
                .map(|(n, c, _)| (*n, (*c).into()))
                .collect(),
            warnings,
        };
        return Ok(format!("{}\n", serde_json::to_string_pretty(&json)?));
    }
    let mut extra = vec![
        format!(
            "ship: {}; roll damping by {} at omega_phi {:.4} rad/s (natural period {:.3} s), \
             amplitude {} deg, speed {} kn (Fn {:.4})",
            ship.name(),
            match r.method {
                searisk::seakeeping::roll_damping::ViscousMethod::Ikeda =>
                    "Ikeda's components on the [hull] sections",
                searisk::seakeeping::roll_damping::ViscousMethod::Kawahara =>
                    "Kawahara, Maekawa & Ikeda (2011) from the main particulars (no [hull])",
            },
            r.omega,
            period,
            amplitude.to_degrees(),
            a.speed_kn,
            ship.froude(v)
        ),
        format!(
            "fraction = B_eq / (2 sqrt(C44 (I4 + A44))), critical {critical:.6e} N.m.s/rad; \
             B_eq = B1 + (8/3pi) omega phi_a B2"
        ),
        format!(
            "wave: {wave_source} = {:.6e} N.m.s/rad (here {:.6e})",
            r.method_wave, r.damping.wave.equivalent
        ),
        format!(
            "in the models (docs/decisions.md#d-ro-12): [roll] damping = \"{}\"",
            ship.roll().method.name()
        ),
    ];
    extra.extend(warnings.iter().map(|w| format!("warning: {w}")));
    let mut t = Table::new(
        header(&extra),
        &[
            "component",
            "fraction_of_critical",
            "b1_n_m_s",
            "b2_n_m_s2",
            "b_eq_n_m_s",
            "note",
        ],
    );
    for (name, c, note) in parts(&r, strip) {
        t.rows.push(vec![
            name.into(),
            c.fraction_of_critical.into(),
            c.linear.into(),
            c.quadratic.into(),
            c.equivalent.into(),
            note.into(),
        ]);
    }
    t.render(a.format)
}
