//! Fidelity against PDStrip (test-data/pdstrip, provenance in test-data/README.md).
//!
//! These bounds document the closed-form model's measured fidelity (docs/validation.md) with a
//! margin, so that a change in the model that worsens it shows up. They are not targets that
//! the formulas were tuned to.

use searisk_cli::validation::{compare, Case};

const DATA: &str = include_str!("../../../test-data/pdstrip/pdstrip_rao_subset.csv");

fn case(hull: &str, kn: u32, heading: u32) -> Case {
    Case {
        hull: hull.into(),
        speed_kn: kn,
        heading_deg: heading,
    }
}

#[test]
fn long_wave_heave_agrees_everywhere() {
    // At ω = 0.2 rad/s (λ = 1541 m) both codes must give heave ≈ 1: measured 0.981–1.035.
    let curves = compare(DATA).unwrap();
    let mut n = 0;
    for ((c, q), curve) in &curves {
        if q == "heave" {
            assert!(
                (curve.long_wave_ratio() - 1.0).abs() < 0.05,
                "{c:?}: {}",
                curve.long_wave_ratio()
            );
            n += 1;
        }
    }
    assert_eq!(n, 7 * 3 + 7 * 2);
}

#[test]
fn box_at_zero_speed_matches_strip_theory_closely() {
    // The closed form is derived for exactly this hull: measured nRMS 0.04–0.10 for heave and
    // pitch at every heading but beam seas, peak ratios 0.99–1.01.
    let curves = compare(DATA).unwrap();
    for h in [0, 30, 60, 120, 150, 180] {
        for q in ["heave", "pitch"] {
            let c = &curves[&(case("box", 0, h), q.to_string())];
            assert!(c.nrms() < 0.12, "box 0 kn {h}° {q}: nRMS {}", c.nrms());
            assert!(
                (c.peak_ratio() - 1.0).abs() < 0.03,
                "box 0 kn {h}° {q}: peak {}",
                c.peak_ratio()
            );
        }
    }
    // Head-sea relative motion at the FP and midship bending moment (measured nRMS 0.05, 0.19).
    assert!(curves[&(case("box", 0, 180), "rel_motion_fp".into())].nrms() < 0.08);
    assert!(curves[&(case("box", 0, 180), "vbm_midship".into())].nrms() < 0.25);
}

#[test]
fn v_hull_at_low_speed_in_head_seas() {
    // Measured: heave nRMS 0.21, pitch 0.31, FP acceleration 0.47 (box zeros at λ = L/n that a
    // tapered hull does not have), VBM peak ratio 0.99.
    let curves = compare(DATA).unwrap();
    let get = |q: &str| &curves[&(case("vhull", 5, 180), q.to_string())];
    assert!(get("heave").nrms() < 0.25);
    assert!(get("pitch").nrms() < 0.36);
    assert!(get("vert_acc_fp").nrms() < 0.55);
    assert!((get("vbm_midship").peak_ratio() - 1.0).abs() < 0.1);
}
