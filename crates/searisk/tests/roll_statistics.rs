//! Roll in irregular seas: the stochastic linearisation of quadratic damping, and the heading
//! grid with points off the centreline (where port and starboard differ).

use searisk::seakeeping::{Quantity, ResponseId};
use searisk::ship::SSC3_TOML;
use searisk::statistics::quadrature::FrequencyGrid;
use searisk::statistics::{SeaState, ShortTerm};
use searisk::waves::spectrum::Period;
use searisk::waves::{Spectrum, Spreading};
use searisk::Ship;

fn ship_with(extra: &str) -> Ship {
    Ship::from_toml(&format!("{SSC3_TOML}\n{extra}")).unwrap()
}

fn roll_only() -> Vec<ResponseId> {
    vec![ResponseId {
        quantity: Quantity::Roll,
        point: None,
    }]
}

fn beam_sea(hs: f64) -> SeaState {
    SeaState::long_crested(Spectrum::jonswap(hs, Period::Peak(7.0), 3.3).unwrap())
}

#[test]
fn equivalent_damping_is_the_fixed_point_of_the_linearisation() {
    // B₂ = 2e5 kN·m·s², no linear viscous share: B_eq − B₁ = √(8/π)·B₂·σ_φ̇ must hold with the
    // σ_φ̇ that the converged damping itself produces.
    let ship = ship_with("[roll]\ndamping_fraction = 0.0\nquadratic_damping_kn_m_s2 = 2.0e5\n");
    let grid = FrequencyGrid::simpson(0.05, 4.0, 800).unwrap();
    let st = ShortTerm::new(&ship, &beam_sea(3.0), grid, roll_only()).unwrap();
    let nu = 90f64.to_radians();
    let x = st.equivalent_roll_damping(5.0, nu);
    assert!(x > 0.0);
    let mut m = [Default::default()];
    st.long_crested_into(5.0, nu, x, &mut m);
    let b2 = 2.0e8;
    let implied = (8.0 / std::f64::consts::PI).sqrt() * b2 * m[0].m2.sqrt();
    assert!((x / implied - 1.0).abs() < 1e-5, "{x} vs {implied}");
    // And `moments` uses it.
    let direct = st.moments(5.0, nu);
    assert!((direct[0].m0 / m[0].m0 - 1.0).abs() < 1e-12);
}

#[test]
fn quadratic_damping_makes_roll_grow_less_than_linearly_with_wave_height() {
    let ship = ship_with("[roll]\ndamping_fraction = 0.0\nquadratic_damping_kn_m_s2 = 2.0e5\n");
    let linear = ship_with("[roll]\ndamping_fraction = 0.0\n");
    let grid = FrequencyGrid::simpson(0.05, 4.0, 800).unwrap();
    let nu = 90f64.to_radians();
    let std_at = |s: &Ship, hs: f64| {
        ShortTerm::new(s, &beam_sea(hs), grid.clone(), roll_only())
            .unwrap()
            .moments(5.0, nu)[0]
            .std()
    };
    let (q1, q4) = (std_at(&ship, 1.0), std_at(&ship, 4.0));
    let (l1, l4) = (std_at(&linear, 1.0), std_at(&linear, 4.0));
    assert!((l4 / l1 - 4.0).abs() < 1e-9, "linear: {}", l4 / l1);
    assert!(q4 / q1 < 4.0 && q4 / q1 > 1.0, "quadratic: {}", q4 / q1);
    // Extra damping can only reduce roll.
    assert!(q1 < l1 && q4 < l4);
}

#[test]
fn heading_grid_equals_direct_sums_with_an_off_centre_point() {
    // A point 5 m to port: its vertical acceleration carries yφ, so β and 360° − β differ and
    // the grid must not fold directions.
    let text =
        format!("{SSC3_TOML}\n[[point]]\nname = \"port_seat\"\nx_m = 10.0\ny_m = 5.0\nz_m = 6.0\n");
    let ship = Ship::from_toml(&text).unwrap();
    let i = ship.point_index("port_seat").unwrap();
    let responses = vec![
        ResponseId {
            quantity: Quantity::VerticalAcceleration,
            point: Some(i),
        },
        ResponseId {
            quantity: Quantity::LateralAcceleration,
            point: Some(i),
        },
    ];
    let sea = SeaState::short_crested(
        Spectrum::jonswap(2.0, Period::Peak(7.0), 3.3).unwrap(),
        Spreading::cos_n(2).unwrap(),
    );
    let grid = FrequencyGrid::simpson(0.05, 4.0, 400).unwrap();
    let st = ShortTerm::new(&ship, &sea, grid, responses).unwrap();
    let headings: Vec<f64> = [60.0, 90.0, 270.0, 300.0]
        .iter()
        .map(|d: &f64| d.to_radians())
        .collect();
    let g = st.moments_grid(&[10.0], &headings, |_, _| {});
    for (j, &nu) in headings.iter().enumerate() {
        let d = st.moments(10.0, nu);
        for (a, b) in g[0][j].iter().zip(&d) {
            assert!((a.m0 / b.m0 - 1.0).abs() < 1e-9, "{a:?} vs {b:?}");
        }
    }
    // Port and starboard differ for the off-centre vertical acceleration …
    let (a90, a270) = (g[0][1][0].m0, g[0][2][0].m0);
    assert!((a90 / a270 - 1.0).abs() > 1e-3, "{a90} vs {a270}");
    // … but not for the lateral acceleration, which is roll times a lever.
    assert!((g[0][1][1].m0 / g[0][2][1].m0 - 1.0).abs() < 1e-9);
}

#[test]
fn roll_velocity_and_acceleration_moments_follow_from_roll() {
    // m₀ of the roll velocity is m₂ of roll, and m₀ of the roll acceleration is m₄.
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let q = |quantity| ResponseId {
        quantity,
        point: None,
    };
    let st = ShortTerm::new(
        &ship,
        &beam_sea(2.0),
        FrequencyGrid::simpson(0.05, 4.0, 800).unwrap(),
        vec![
            q(Quantity::Roll),
            q(Quantity::RollVelocity),
            q(Quantity::RollAcceleration),
        ],
    )
    .unwrap();
    let m = st.moments(8.0, 100f64.to_radians());
    assert!((m[1].m0 / m[0].m2 - 1.0).abs() < 1e-12);
    assert!((m[2].m0 / m[0].m4 - 1.0).abs() < 1e-12);
}
