//! Ikeda's roll damping in the strip model (issue 26, defect 1 and 3): in Ikeda mode there is no
//! fraction-of-critical part; the linear components (friction, lift, linear bilge keel) are
//! added per speed and the quadratic ones at the reference amplitude, all evaluated at the strip
//! model's roll frequency; the report gives the components the model applies.
//!
//! The independent check: an Ikeda-mode strip RAO at speed U equals the fraction-mode strip RAO
//! whose μ is the sum of the reported viscous components' fractions of the strip's critical
//! damping at U — the report and the model agree, and nothing else (no 0.05) is added.

use searisk::seakeeping::model::use_model;
use searisk::seakeeping::{Position, Quantity, ResponseModel};
use searisk::ship::{ModelKind, SSC3_TOML};
use searisk::units::knots_to_ms;
use searisk::Ship;

const CENTRE: Position = Position {
    x: 0.0,
    y: 0.0,
    z: 0.0,
};

const KEELS: &str = "bilge_keel_length_m = 30.0\nbilge_keel_breadth_m = 0.4\n";

fn strip(roll: &str) -> Ship {
    let mut s = Ship::from_toml(&format!("{SSC3_TOML}\n[roll]\n{roll}")).unwrap();
    use_model(&mut s, ModelKind::Strip).unwrap();
    s
}

fn roll_at(ship: &Ship, w: f64, v: f64) -> (f64, f64) {
    let z = ResponseModel::new(ship)
        .evaluate(w, v, 90f64.to_radians())
        .value(Quantity::Roll, &CENTRE);
    (z.re, z.im)
}

/// Peak of |Φ_φ| over ω in beam seas at speed V [m/s].
fn peak(ship: &Ship, v: f64) -> f64 {
    let m = ResponseModel::new(ship);
    (1..=500)
        .map(|i| {
            m.evaluate(i as f64 * 0.006, v, 90f64.to_radians())
                .value(Quantity::Roll, &CENTRE)
                .norm()
        })
        .fold(0.0, f64::max)
}

#[test]
fn ikeda_strip_rao_is_the_fraction_rao_of_the_reported_components() {
    let ik = strip(&format!("damping = \"ikeda\"\n{KEELS}"));
    let amplitude = ik.roll().ikeda_amplitude;
    for kn in [0.0, 10.0, 20.0] {
        let v = knots_to_ms(kn);
        let d = ik.roll_damping(amplitude, v).unwrap().damping;
        let mu: f64 = [d.friction, d.eddy, d.lift, d.bilge_keel]
            .iter()
            .map(|c| c.fraction_of_critical)
            .sum();
        assert!(mu > 0.0 && mu < 1.0, "{kn} kn: mu {mu}");
        let twin = strip(&format!("damping_fraction = {mu:e}\n"));
        for w in [0.5, 0.9, 1.1, 1.3, 2.0] {
            let (a, b) = (roll_at(&ik, w, v), roll_at(&twin, w, v));
            let diff = (a.0 - b.0).hypot(a.1 - b.1);
            assert!(
                diff <= 1e-9 * b.0.hypot(b.1),
                "{kn} kn, ω {w}: {a:?} vs {b:?}"
            );
        }
    }
}

#[test]
fn bilge_keel_hull_roll_peak_falls_with_speed_in_ikeda_mode() {
    let ik = strip(&format!("damping = \"ikeda\"\n{KEELS}"));
    let peaks: Vec<f64> = [0.0, 10.0, 20.0]
        .iter()
        .map(|kn| peak(&ik, knots_to_ms(*kn)))
        .collect();
    assert!(peaks[1] < peaks[0] && peaks[2] < peaks[1], "{peaks:?}");
}

#[test]
fn strip_wave_damping_is_not_stacked_with_ikedas_speed_factor() {
    let ik = strip(&format!("damping = \"ikeda\"\n{KEELS}"));
    let a = ik.roll().ikeda_amplitude;
    let (r0, r10) = (
        ik.roll_damping(a, 0.0).unwrap(),
        ik.roll_damping(a, knots_to_ms(10.0)).unwrap(),
    );
    // The strips' own potential damping at their roll frequency, the same at every speed.
    assert_eq!(r0.damping.wave.linear, r10.damping.wave.linear);
    assert!(r0.damping.wave.linear > 0.0);
    // Ikeda's speed factor is reported apart, not applied.
    assert!(r10.method_wave > 1.5 * r10.damping.wave.linear);
    // The components are evaluated at the strip model's roll frequency, not the closed form's
    // (the fraction twin of the first test agrees only at that frequency).
    assert!((r0.omega / ik.roll_model().natural_frequency() - 1.0).abs() > 1e-3);
}
