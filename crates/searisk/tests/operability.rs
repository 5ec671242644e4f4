//! Limiting wave heights and percentage operability: the root search, the H_s² scaling of the
//! fast path against direct computation, and the scatter-diagram weighting.

use searisk::criteria::check::Plan;
use searisk::criteria::operability::{
    limiting_hs, operability_grid, percentage_operability, Climate, OperatingPattern, PeriodRule,
    SeaModel, HS_BRACKET,
};
use searisk::criteria::sets::CriteriaSet;
use searisk::ship::SSC3_TOML;
use searisk::statistics::{FrequencyGrid, ShortTerm};
use searisk::units::knots_to_ms;
use searisk::waves::scatter::{RawCell, Scatter};
use searisk::waves::Spreading;
use searisk::Ship;

fn max_ratio(ship: &Ship, set: &CriteriaSet, sea: &SeaModel, hs: f64, v: f64, nu: f64) -> f64 {
    let plan = Plan::new(set, ship).unwrap();
    let st = ShortTerm::new(
        ship,
        &sea.sea_state(hs, ship.g()).unwrap(),
        sea.grid.clone(),
        plan.responses().to_vec(),
    )
    .unwrap();
    plan.evaluate(set, ship, &st.moments(v, nu))
        .iter()
        .map(|r| r.ratio())
        .fold(0.0, f64::max)
}

#[test]
fn root_search_on_known_functions() {
    let l = limiting_hs(|hs| Ok((hs / 3.0, 7))).unwrap();
    assert!((l.hs / 3.0 - 1.0).abs() < 2e-4 && l.criterion == Some(7));
    let l = limiting_hs(|_| Ok((2.0, 1))).unwrap();
    assert_eq!((l.hs, l.criterion), (0.0, Some(1)));
    let l = limiting_hs(|_| Ok((0.5, 1))).unwrap();
    assert_eq!((l.hs, l.criterion), (HS_BRACKET.1, None));
    // A step function (a probability criterion can be steep): still bracketed.
    let l = limiting_hs(|hs| Ok((if hs > 4.2 { 10.0 } else { 0.0 }, 0))).unwrap();
    assert!((l.hs - 4.2).abs() < 4.2 * 2e-4);
}

#[test]
fn scaled_fast_path_agrees_with_direct_computation_at_the_limit() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let sea = SeaModel {
        period: PeriodRule::PeakPeriod(7.0),
        gamma: 3.3,
        spreading: Some(Spreading::cos_n(2).unwrap()),
        grid: FrequencyGrid::simpson(0.05, 4.0, 400).unwrap(),
    };
    let speeds = [knots_to_ms(20.0), knots_to_ms(38.0)];
    let headings: Vec<f64> = [180.0f64, 120.0, 60.0]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let g = operability_grid(&ship, &set, &sea, &speeds, &headings, |_, _| {}).unwrap();
    for (i, &v) in speeds.iter().enumerate() {
        for (j, &nu) in headings.iter().enumerate() {
            let l = g.limits[i][j];
            assert!(l.hs > 0.05 && l.hs < HS_BRACKET.1, "{l:?}");
            let r = max_ratio(&ship, &set, &sea, l.hs, v, nu);
            assert!(
                (r - 1.0).abs() < 1e-3,
                "cell {i},{j}: ratio {r} at {}",
                l.hs
            );
            // The set's limit is the lowest of the single-criterion limits, and it names it.
            let (cmin, hmin) = g
                .per_criterion
                .iter()
                .enumerate()
                .map(|(c, p)| (c, p[i][j]))
                .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            assert!((hmin / l.hs - 1.0).abs() < 1e-3);
            assert_eq!(l.criterion, Some(cmin));
        }
    }
}

#[test]
fn steepness_rule_and_quadratic_damping_use_the_direct_path() {
    let text = format!("{SSC3_TOML}\n[roll]\nquadratic_damping_kn_m_s2 = 5.0e4\n");
    let ship = Ship::from_toml(&text).unwrap();
    let set = CriteriaSet::builtin("nordforsk-transit-passengers", ship.lpp()).unwrap();
    let sea = SeaModel {
        period: PeriodRule::Steepness(1.0 / 30.0),
        gamma: 3.3,
        spreading: None,
        grid: FrequencyGrid::simpson(0.05, 4.0, 200).unwrap(),
    };
    assert!(!sea.is_linear(&ship));
    let (v, nu) = (knots_to_ms(30.0), 90f64.to_radians());
    let g = operability_grid(&ship, &set, &sea, &[v], &[nu], |_, _| {}).unwrap();
    let l = g.limits[0][0];
    assert!(l.hs > 0.05 && l.hs < HS_BRACKET.1, "{l:?}");
    let r = max_ratio(&ship, &set, &sea, l.hs, v, nu);
    assert!((r - 1.0).abs() < 1e-3, "{r}");
}

#[test]
fn percentage_operability_weights_the_scatter_diagram() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let grid = FrequencyGrid::simpson(0.05, 4.0, 200).unwrap();
    let speeds = [knots_to_ms(38.0)];
    let headings = [180f64.to_radians(), 90f64.to_radians()];
    let percentage = |s: &Scatter, w: &[f64]| {
        let climate = Climate {
            scatter: s,
            gamma: 3.3,
            spreading: None,
            grid: &grid,
        };
        let pattern = OperatingPattern {
            speeds: &speeds,
            headings: &headings,
            heading_weights: w,
        };
        percentage_operability(&ship, &set, &climate, &pattern)
    };
    let run = |cells: &[RawCell], w: &[f64]| {
        let s = Scatter::new("test", cells.to_vec()).unwrap();
        percentage(&s, w).unwrap()[0]
    };
    let calm = [RawCell {
        hs_m: 0.1,
        tz_s: 5.0,
        weight: 3.0,
    }];
    let storm = [RawCell {
        hs_m: 15.0,
        tz_s: 10.0,
        weight: 1.0,
    }];
    assert!((run(&calm, &[1.0, 1.0]) - 1.0).abs() < 1e-12);
    assert_eq!(run(&storm, &[1.0, 1.0]), 0.0);
    let both = [calm[0], storm[0]];
    // Probabilities are normalised: 3 : 1.
    assert!((run(&both, &[1.0, 0.0]) - 0.75).abs() < 1e-12);
    // Weights of 1e308 and more (their plain sum overflows) give the answer of the same diagram scaled
    // to sum 1, not 0.
    let huge = [
        RawCell {
            weight: 1.5e308,
            ..calm[0]
        },
        RawCell {
            weight: 0.5e308,
            ..storm[0]
        },
    ];
    assert!((run(&huge, &[1.0, 0.0]) - 0.75).abs() < 1e-12);
    let both = Scatter::new("test", both).unwrap();
    let err = percentage(&both, &[1.0]).unwrap_err().to_string();
    assert!(err.contains("heading weights"), "{err}");
}
