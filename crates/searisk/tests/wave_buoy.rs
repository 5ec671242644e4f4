//! The sea state from ship motions alone, and the roll damping from a roll record, each tested
//! on synthetic records of a known sea (signal::simulate).

use searisk::seakeeping::{Quantity, ResponseId};
use searisk::ship::SSC3_TOML;
use searisk::signal::fit::{
    calibrate_roll_damping, estimate_sea, Condition, MeasuredChannel, SeaSearch,
};
use searisk::signal::simulate::{simulate, SimulationSpec};
use searisk::signal::{welch, WelchOptions, Window};
use searisk::statistics::{FrequencyGrid, SeaState};
use searisk::waves::spectrum::Period;
use searisk::waves::Spectrum;
use searisk::Ship;

fn band_powers(x: &[f64], fs: f64) -> (f64, Vec<f64>) {
    let p = welch(
        x,
        fs,
        &WelchOptions {
            window: Window::Hann,
            nperseg: 512,
            noverlap: None,
        },
    )
    .unwrap();
    let df = p.resolution();
    (df, p.real().iter().map(|v| v * df).collect())
}

#[test]
fn sea_state_is_recovered_from_heave_pitch_roll_and_bow_acceleration() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let fp = ship.point_index("FP").unwrap();
    let responses = vec![
        ResponseId {
            quantity: Quantity::Heave,
            point: None,
        },
        ResponseId {
            quantity: Quantity::Pitch,
            point: None,
        },
        ResponseId {
            quantity: Quantity::Roll,
            point: None,
        },
        ResponseId {
            quantity: Quantity::VerticalAcceleration,
            point: Some(fp),
        },
    ];
    let (hs, tp, beta) = (2.5, 9.0, 150f64.to_radians());
    let sea = SeaState::long_crested(Spectrum::jonswap(hs, Period::Peak(tp), 3.3).unwrap());
    let spec = SimulationSpec {
        speed: 12.0,
        heading: beta,
        fs: 4.0,
        samples: 4 * 3600,
        components: 1500,
        omega_range: (0.2, 2.5),
        seed: 2026,
    };
    let (_, series) = simulate(&ship, &sea, &responses, &spec).unwrap();
    let mut measured = Vec::new();
    let mut df = 0.0;
    for (r, x) in responses.iter().zip(&series) {
        let (d, p) = band_powers(x, spec.fs);
        df = d;
        measured.push(MeasuredChannel {
            response: *r,
            power: p,
        });
    }
    let search = SeaSearch {
        gamma: 3.3,
        spreading: None,
        tp_range: (5.0, 14.0),
        grid: FrequencyGrid::simpson(0.2, 2.5, 400).unwrap(),
    };
    let e = estimate_sea(&ship, &measured, df, spec.speed, &search).unwrap();
    assert!((e.hs / hs - 1.0).abs() < 0.1, "Hs {}", e.hs);
    assert!((e.tp / tp - 1.0).abs() < 0.1, "Tp {}", e.tp);
    assert!(
        (e.heading - beta).abs().to_degrees() < 15.0,
        "heading {}",
        e.heading.to_degrees()
    );
    assert!(e.residual < 0.2, "residual {}", e.residual);
}

#[test]
fn roll_damping_is_calibrated_from_a_roll_record() {
    let mut ship = Ship::from_toml(SSC3_TOML).unwrap();
    ship.set_roll_damping_fraction(0.12).unwrap();
    let roll = [ResponseId {
        quantity: Quantity::Roll,
        point: None,
    }];
    let sea = SeaState::long_crested(Spectrum::jonswap(2.0, Period::Peak(10.0), 3.3).unwrap());
    let spec = SimulationSpec {
        speed: 8.0,
        heading: 110f64.to_radians(),
        fs: 4.0,
        samples: 4 * 3600,
        components: 1500,
        omega_range: (0.2, 2.5),
        seed: 99,
    };
    let (_, series) = simulate(&ship, &sea, &roll, &spec).unwrap();
    let (df, p) = band_powers(&series[0], spec.fs);
    ship.set_roll_damping_fraction(0.05).unwrap();
    let grid = FrequencyGrid::simpson(0.2, 2.5, 400).unwrap();
    let condition = Condition {
        sea: &sea,
        grid: &grid,
        speed: spec.speed,
        heading: spec.heading,
    };
    let mu = calibrate_roll_damping(&ship, &p, df, &condition).unwrap();
    assert!((mu - 0.12).abs() < 0.03, "μ = {mu}");
}
