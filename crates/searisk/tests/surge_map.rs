//! The simulated surf-riding boundary over Fn against the Melnikov threshold
//! (docs/decisions.md#k-br items 3 and 7 at χ = 0), and reproducibility of the parallel map
//! whatever the thread count.

use searisk::broaching::surf_riding::{
    melnikov_threshold, surge_force_amplitude, SurgeModel, Thrust,
};
use searisk::broaching::surge_map::{
    surf_riding_map, surf_riding_map_each, MapCase, MapSetup, RunTiming, Zone,
};
use searisk::hull::{Hull, Section};

fn boxhull() -> Hull {
    let s = (0..=80)
        .map(|i| Section::from_half(-25.0 + 50.0 * i as f64 / 80.0, &[(4.0, 0.0), (4.0, 6.0)]))
        .collect();
    Hull::new(s, 3.0).unwrap()
}

fn setup<'a>(model: &'a SurgeModel, length: f64, g: f64, timing: &'a RunTiming) -> MapSetup<'a> {
    MapSetup {
        model,
        length,
        g,
        timing,
    }
}

fn model() -> SurgeModel {
    SurgeModel {
        mass: 1.1 * 1025.0 * 50.0 * 8.0 * 3.0,
        thrust: Thrust {
            tau0: 1000.0,
            tau1: -500.0,
            tau2: -50.0,
        },
        resistance: [2000.0, 800.0, 0.0, 0.0, 0.0],
    }
}

#[test]
fn simulated_boundary_matches_melnikov_and_maps_are_reproducible() {
    let (l, g) = (50.0, 9.81);
    let hull = boxhull();
    let m = model();
    let force = |lam: f64, h: f64| surge_force_amplitude(&hull, 1025.0, g, lam, h);
    let (r, s) = (1.5, 0.04);
    let froudes: Vec<f64> = (0..16).map(|i| 0.30 + 0.01 * i as f64).collect();
    let cases: Vec<MapCase> = froudes
        .iter()
        .map(|&froude| MapCase {
            steepness: s,
            lambda_over_l: r,
            froude,
        })
        .collect();
    let timing = RunTiming::default();
    let zones = surf_riding_map(&setup(&m, l, g, &timing), &cases, &force, &|_, _| {}).unwrap();
    // Below the boundary: none; above: surf-riding; one switch.
    let first = zones
        .iter()
        .position(|z| *z == Zone::SurfRiding)
        .expect("a surf-riding case");
    assert!(
        first > 0 && zones[first..].iter().all(|z| *z == Zone::SurfRiding),
        "{zones:?}"
    );
    let fn_sim = froudes[first];
    let f = force(r * l, s * r * l).unwrap();
    let mel = melnikov_threshold(&m, f, r * l, l, g).unwrap();
    // Within one 0.01 grid step plus Melnikov's ~1 % (tests/surf_riding.rs).
    assert!(
        fn_sim >= mel.froude - 0.012 && fn_sim <= mel.froude + 0.01 + 0.015 * mel.froude,
        "simulated {fn_sim} vs Melnikov {}",
        mel.froude
    );
    // The same zones on one thread.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let single = pool.install(|| {
        surf_riding_map(&setup(&m, l, g, &timing), &cases, &force, &|_, _| {}).unwrap()
    });
    assert_eq!(zones, single);
}

#[test]
fn a_failed_case_is_recorded_and_the_map_goes_on() {
    // Issue 11: one failing case aborted the whole map. Here the surge force fails for the
    // steepest wave only; that case carries its error, the others their zones, and the strict
    // form still reports the failure.
    let (l, g) = (50.0, 9.81);
    let hull = boxhull();
    let m = model();
    let force = |lam: f64, h: f64| {
        if h / lam > 0.1 {
            Err(searisk::Error::Numerical(
                "test: no force for this wave".into(),
            ))
        } else {
            surge_force_amplitude(&hull, 1025.0, g, lam, h)
        }
    };
    let cases: Vec<MapCase> = [0.04, 0.12, 0.04]
        .iter()
        .map(|&steepness| MapCase {
            steepness,
            lambda_over_l: 1.5,
            froude: 0.4,
        })
        .collect();
    let timing = RunTiming::default();
    let each = surf_riding_map_each(&setup(&m, l, g, &timing), &cases, &force, &|_, _| {});
    assert!(each[0].is_ok() && each[2].is_ok());
    assert_eq!(each[0], each[2]);
    assert!(each[1]
        .as_ref()
        .unwrap_err()
        .to_string()
        .contains("no force"));
    assert!(surf_riding_map(&setup(&m, l, g, &timing), &cases, &force, &|_, _| {}).is_err());
}
