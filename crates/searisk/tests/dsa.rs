//! Direct stability assessment in irregular seas (searisk::broaching::dsa): reproducibility by
//! seed, the regular-wave limit of the event definitions (the upper and lower surf-riding
//! thresholds), no events in head seas, and rates that grow with the wave height.

use searisk::broaching::dsa::{
    assess, capture_floor, run_realisation, Condition, DsaOptions, DIRECT, SPLIT_TIME,
};
use searisk::broaching::events::Zone;
use searisk::broaching::four_dof::{simulate, RunOptions, Vessel};
use searisk::broaching::surf_riding::{melnikov_threshold, wave_blocking_threshold};
use searisk::ship::{Ship, SSC3_TOML};
use searisk::waves::realisation::SeaRealisation;
use searisk::waves::Spreading;

fn vessel() -> (Ship, Vessel) {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let hull = ship.generated_hull().unwrap().unwrap();
    let v = Vessel::new(&ship, &hull).unwrap();
    (ship, v)
}

fn condition(hs: f64, tp: f64, knots: f64, heading_deg: f64) -> Condition {
    Condition {
        hs,
        tp,
        gamma: 3.3,
        spreading: Spreading::cos_n(2).ok(),
        speed: knots * 0.514_444,
        heading: heading_deg.to_radians(),
    }
}

fn short(hours: f64, seed: u64) -> DsaOptions {
    DsaOptions {
        hours,
        realisation_s: 900.0,
        seed,
        ..DsaOptions::default()
    }
}

#[test]
fn the_same_seed_gives_the_same_rates_and_another_seed_other_seas() {
    let (_, v) = vessel();
    let gz = v.effective_wave_gz().unwrap();
    let c = condition(4.0, 10.0, 25.0, 0.0);
    let a = assess(&v, &gz, &c, &short(0.5, 7), &|_, _| {}).unwrap();
    let b = assess(&v, &gz, &c, &short(0.5, 7), &|_, _| {}).unwrap();
    let d = assess(&v, &gz, &c, &short(0.5, 8), &|_, _| {}).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.max_roll, d.max_roll);
    assert_eq!(a.realisations, 2);
    assert!(
        (a.simulated_hours - 0.5).abs() < 1e-3,
        "{}",
        a.simulated_hours
    );
    // Each direct count's interval is Garwood's for the simulated hours; stability failure and
    // capsize come from the split-time method.
    for e in &a.events {
        let ci = searisk::statistics::poisson::garwood(e.count, a.simulated_hours).unwrap();
        assert_eq!([e.direct_per_hour[1], e.direct_per_hour[2]], ci);
        if e.method == DIRECT {
            assert_eq!(e.ci95_per_hour, ci);
        }
        assert!(e.ci95_per_hour[0] <= e.rate_per_hour && e.rate_per_hour <= e.ci95_per_hour[1]);
    }
    assert_eq!(a.events[2].method, SPLIT_TIME);
    assert_eq!(a.events[3].method, SPLIT_TIME);
}

#[test]
fn head_seas_give_no_loss_of_control_events() {
    let (_, v) = vessel();
    let gz = v.effective_wave_gz().unwrap();
    let r = assess(
        &v,
        &gz,
        &condition(4.0, 9.0, 38.0, 180.0),
        &short(0.25, 1),
        &|_, _| {},
    )
    .unwrap();
    for e in &r.events {
        assert_eq!(e.count, 0, "{}", e.name);
        // The upper bound of a zero count: −ln(0.025)/T; the split-time bound is far below it.
        assert!((e.direct_per_hour[2] - 3.688879 / r.simulated_hours).abs() < 1e-4);
        if e.method == SPLIT_TIME {
            assert!(e.ci95_per_hour[1] < 1e-6 * e.direct_per_hour[2], "{e:?}");
        }
    }
    assert!(r.max_heading_deviation < 5f64.to_radians());
}

#[test]
fn motions_and_events_grow_with_the_wave_height() {
    // The same seed: the same phases and frequencies, amplitudes in proportion to H_s. Counts of
    // one kind need not grow step by step (a longer capture is one surf-ride, and a capture
    // that ends in a broach is both), so the check is on the motions, on no event in 1 m seas,
    // and on the broaching and capsize counts, which grow with the sea.
    let (_, v) = vessel();
    let gz = v.effective_wave_gz().unwrap();
    let runs: Vec<_> = [1.0, 2.5, 5.0]
        .iter()
        .map(|hs| {
            assess(
                &v,
                &gz,
                &condition(*hs, 10.0, 25.0, 0.0),
                &short(0.5, 3),
                &|_, _| {},
            )
            .unwrap()
        })
        .collect();
    for w in runs.windows(2) {
        assert!(w[1].max_roll > w[0].max_roll);
        assert!(w[1].max_heading_deviation > w[0].max_heading_deviation);
        let severe = |r: &searisk::broaching::dsa::DsaResult| r.events[1].count + r.events[3].count;
        assert!(severe(&w[1]) >= severe(&w[0]));
    }
    assert!(
        runs[0].events.iter().all(|e| e.count == 0),
        "nothing in 1 m seas"
    );
    // Hazardous surf-riding needs waves of H/λ ≥ 0.03 that can hold the ship: none in these
    // T_p 10 s seas (issue 24); see `surf_riding_comes_with_long_steep_waves`.
    assert!(
        runs[2].events[1].count > 0,
        "broaching at 25 kn in 5 m, T_p 10 s"
    );
}

/// One component is a regular wave: the irregular-sea events are then the regular runs' —
/// the ship is not counted as surf-riding above the wave-blocking threshold (it overtakes the
/// wave) nor below the surf-riding threshold (it is overtaken), and is inside the band, where
/// the regular 4-DOF run finds it captured too.
#[test]
fn in_a_regular_wave_surf_riding_is_counted_only_inside_the_capture_band() {
    let (ship, v) = vessel();
    let gz = v.effective_wave_gz().unwrap();
    let (lam, h) = (1.5 * ship.lpp(), 1.5 * ship.lpp() * 0.06);
    let f = v.surge_force(lam, h).unwrap();
    let fn_cr = melnikov_threshold(&v.surge, f, lam, ship.lpp(), ship.g())
        .unwrap()
        .froude;
    let fn_wb = wave_blocking_threshold(&v.surge, f, lam, ship.lpp(), ship.g())
        .unwrap()
        .froude;
    assert!(fn_cr < fn_wb);
    let sea = SeaRealisation::regular(lam, h, ship.g()).unwrap();
    let case = v.prepare_irregular(&sea, 0.0, &gz).unwrap();
    let period = 2.0 * std::f64::consts::PI / sea.components[0].omega;
    let regular = v.prepare(lam, h, 0.0).unwrap();
    let root_gl = (ship.g() * ship.lpp()).sqrt();
    for (froude, expected) in [
        (fn_wb + 0.08, 0),
        (0.5 * (fn_cr + fn_wb), 1),
        (fn_cr - 0.08, 0),
    ] {
        let cond = Condition {
            hs: h,
            tp: period,
            gamma: 1.0,
            spreading: None,
            speed: froude * root_gl,
            heading: 0.0,
        };
        let opts = DsaOptions {
            ramp_s: 100.0,
            ..DsaOptions::default()
        };
        let floor = capture_floor(&v, &cond, &opts).unwrap();
        let r = run_realisation(&v, &case, &cond, &opts, 400.0, &floor).unwrap();
        assert_eq!(r.counts[0], expected, "Fn {froude} (band {fn_cr}–{fn_wb})");
        let zone = simulate(&v, &regular, froude, &RunOptions::default())
            .unwrap()
            .zone;
        assert_eq!(
            zone == Zone::SurfRiding,
            expected == 1,
            "regular run at Fn {froude}: {zone:?}"
        );
    }
}

/// Issue 24: a gentle sea cannot make hazardous surf-riding. A long, low swell (H/λ 0.01 at
/// λ/L 2) dead astern gives none at any speed, at its celerity (where the old force floor let
/// it in) and at the service speed; a steep wave of the same length at its celerity does.
#[test]
fn a_long_low_swell_gives_no_hazardous_surf_riding() {
    let (ship, v) = vessel();
    let gz = v.effective_wave_gz().unwrap();
    let lam = 2.0 * ship.lpp();
    let celerity = (ship.g() * lam / (2.0 * std::f64::consts::PI)).sqrt();
    let opts = DsaOptions {
        ramp_s: 100.0,
        split_time: false,
        ..DsaOptions::default()
    };
    let run = |steepness: f64, speed: f64| {
        let h = steepness * lam;
        let sea = SeaRealisation::regular(lam, h, ship.g()).unwrap();
        let case = v.prepare_irregular(&sea, 0.0, &gz).unwrap();
        let cond = Condition {
            hs: h,
            tp: 2.0 * std::f64::consts::PI / sea.components[0].omega,
            gamma: 1.0,
            spreading: None,
            speed,
            heading: 0.0,
        };
        let floor = capture_floor(&v, &cond, &opts).unwrap();
        run_realisation(&v, &case, &cond, &opts, 600.0, &floor)
            .unwrap()
            .counts[0]
    };
    let service = ship.service_speed().unwrap();
    for speed in [0.8 * celerity, celerity, 1.05 * celerity, service] {
        assert_eq!(run(0.01, speed), 0, "swell at {speed:.1} m/s");
    }
    assert_eq!(
        run(0.08, celerity),
        1,
        "a steep wave at its celerity captures"
    );
}

/// Hazardous surf-riding in long, high following seas (T_p 13 s, λ_p about 3 L, H_s 6 m) at
/// 25 kn, where the ship is held on single waves; none in the same sea at 38 kn dead astern
/// of short waves (T_p 7 s).
#[test]
fn surf_riding_comes_with_long_steep_waves() {
    let (_, v) = vessel();
    let gz = v.effective_wave_gz().unwrap();
    let long = assess(
        &v,
        &gz,
        &condition(6.0, 13.0, 25.0, 0.0),
        &short(1.0, 3),
        &|_, _| {},
    )
    .unwrap();
    assert!(long.events[0].count > 0, "{:?}", long.events[0]);
    let short_waves = assess(
        &v,
        &gz,
        &condition(3.0, 7.0, 38.0, 0.0),
        &short(0.5, 3),
        &|_, _| {},
    )
    .unwrap();
    assert_eq!(short_waves.events[0].count, 0);
}

/// The downflooding angle of `[hull]` sets the stability-failure angle where it is the least of
/// the limits, and an angle outside (0, 90] is refused, naming the field.
#[test]
fn the_downflooding_angle_is_read_and_checked() {
    use searisk::broaching::dsa::Hazards;
    let with = |a: &str| {
        SSC3_TOML.replace(
            "generator = \"v\"",
            &format!("generator = \"v\"\ndownflooding_angle_deg = {a}"),
        )
    };
    let ship = Ship::from_toml(&with("25.0")).unwrap();
    let hull = ship.generated_hull().unwrap().unwrap();
    let v = Vessel::new(&ship, &hull).unwrap();
    let angle = Hazards::default().failure_angle(&v);
    assert!(
        (angle.to_degrees() - 25.0).abs() < 1e-9,
        "{}",
        angle.to_degrees()
    );
    for bad in ["120.0", "0.0", "nan"] {
        let e = Ship::from_toml(&with(bad)).unwrap_err().to_string();
        assert!(e.contains("hull.downflooding_angle_deg"), "{e}");
    }
}

/// D-DSA-10 as revised in issue 24 (item 3): of two consistent estimates the narrower interval
/// decides; a count of DIRECT_ENOUGH or more, or intervals that miss, keep the count.
#[test]
fn the_narrower_consistent_interval_decides_between_count_and_split_time() {
    use searisk::broaching::dsa::{split_time_decides, DIRECT_ENOUGH};
    // 8 events in 54 h: Garwood [3.45, 15.76]/54 per hour, a span of 4.6.
    let direct = [3.45 / 54.0, 15.76 / 54.0];
    // A consistent split-time interval spanning 50×: the count is the better estimate.
    assert!(!split_time_decides(8, direct, [0.01, 0.5]));
    // One spanning 2× inside the count's: the split-time estimate decides.
    assert!(split_time_decides(8, direct, [0.1, 0.2]));
    // Nothing counted: the count's interval starts at 0, any consistent estimate is narrower.
    assert!(split_time_decides(0, [0.0, 3.69], [1e-9, 1e-3]));
    // Intervals that miss each other, or enough events: the count.
    assert!(!split_time_decides(8, direct, [1e-4, 1e-3]));
    assert!(!split_time_decides(DIRECT_ENOUGH, direct, [0.1, 0.2]));
}
