//! The long-term integration (risk::longterm) against independent short-term computations and
//! closed forms: event rates, the H_s² scaling, hours weighting of legs, the speed policy, the
//! long-term VBM distribution and the cost breakdown.

use searisk::criteria::sets::CriteriaSet;
use searisk::risk::assessment::assess;
use searisk::risk::bending::{iacs_wave_moment, vbm_distribution};
use searisk::risk::longterm::{long_term, Leg, LossModels, LossOfControl, Options, Policy};
use searisk::risk::profile::Profile;
use searisk::seakeeping::{Quantity, ResponseId};
use searisk::ship::{Ship, SSC3_TOML};
use searisk::statistics::events::{slamming, slamming_threshold_velocity};
use searisk::statistics::{FrequencyGrid, SeaState, ShortTerm};
use searisk::units::knots_to_ms;
use searisk::waves::periods::dnv_tz_over_tp;
use searisk::waves::scatter::{RawCell, Scatter};
use searisk::waves::spectrum::Period;
use searisk::waves::Spectrum;

fn options(vbm_limit: f64) -> Options {
    Options {
        gamma: 3.3,
        spreading: None,
        grid: FrequencyGrid::simpson(0.2, 4.0, 200).unwrap(),
        vbm_limit,
        loss_of_control: LossOfControl::Off,
        max_hs: None,
    }
}

fn leg(hours: f64, cells: Vec<RawCell>, beta_deg: f64, kn: f64) -> Leg {
    Leg {
        name: "test".into(),
        hours_per_year: hours,
        scatter: Scatter::new("test", cells).unwrap(),
        headings: vec![(beta_deg.to_radians(), 1.0)],
        speeds: vec![(knots_to_ms(kn), 1.0)],
        sailing_hours: None,
    }
}

#[test]
fn one_sea_state_reproduces_the_short_term_rates() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let (hs, tz, kn, beta) = (2.0, 6.5, 30.0, 150.0);
    let cell = RawCell {
        hs_m: hs,
        tz_s: tz,
        weight: 1.0,
    };
    let lt = long_term(
        &ship,
        &set,
        &[leg(1000.0, vec![cell], beta, kn)],
        &Policy::KeepSpeed,
        &options(1e8),
        &LossModels::default(),
    )
    .unwrap();
    // Direct: the short-term sea at the actual H_s (no scaling), same grid.
    let fp = ship.point_index("FP").unwrap();
    let sea = SeaState::long_crested(
        Spectrum::jonswap(hs, Period::Peak(tz / dnv_tz_over_tp(3.3)), 3.3).unwrap(),
    );
    let st = ShortTerm::new(
        &ship,
        &sea,
        FrequencyGrid::simpson(0.2, 4.0, 200).unwrap(),
        vec![
            ResponseId {
                quantity: Quantity::RelativeMotion,
                point: Some(fp),
            },
            ResponseId {
                quantity: Quantity::Vbm,
                point: None,
            },
        ],
    )
    .unwrap();
    let m = st.moments(knots_to_ms(kn), beta.to_radians());
    let v_cr = slamming_threshold_velocity(ship.lpp(), ship.g());
    let rate = slamming(&m[0], ship.points()[fp].local_draught.unwrap(), v_cr).count(3600.0);
    let ev = |n: &str| lt.events.iter().find(|e| e.name == n).unwrap();
    let s = ev("slamming@FP");
    assert!(
        (s.per_hour / rate - 1.0).abs() < 1e-9,
        "{} vs {rate}",
        s.per_hour
    );
    assert!((s.per_year - 1000.0 * rate).abs() < 1e-6 * s.per_year);
    // VBM up-crossings of the limit: 3600/T_z·exp(−M²/2σ²).
    let (sigma, t) = (m[1].std(), m[1].zero_crossing_period().unwrap());
    let want = 3600.0 / t * (-(1e8f64.powi(2)) / (2.0 * sigma * sigma)).exp();
    let got = ev("vbm_exceedance").per_hour;
    assert!((got / want - 1.0).abs() < 1e-9, "{got} vs {want}");
    // One condition: the long-term design value is σ√(2 ln 10⁸).
    let want = sigma * (2.0 * 1e8f64.ln()).sqrt();
    assert!((lt.vbm_design / want - 1.0).abs() < 1e-9);
    assert_eq!(lt.delay_hours_per_year, 0.0);
}

#[test]
fn legs_weigh_by_their_hours_and_cells_by_probability() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let a = RawCell {
        hs_m: 1.5,
        tz_s: 5.5,
        weight: 1.0,
    };
    let b = RawCell {
        hs_m: 3.0,
        tz_s: 7.5,
        weight: 1.0,
    };
    let run = |legs: &[Leg]| {
        long_term(
            &ship,
            &set,
            legs,
            &Policy::KeepSpeed,
            &options(1e8),
            &LossModels::default(),
        )
        .unwrap()
    };
    let la = run(&[leg(300.0, vec![a], 180.0, 35.0)]);
    let lb = run(&[leg(700.0, vec![b], 180.0, 35.0)]);
    let both = run(&[
        leg(300.0, vec![a], 180.0, 35.0),
        leg(700.0, vec![b], 180.0, 35.0),
    ]);
    let mixed = run(&[leg(
        1000.0,
        vec![RawCell { weight: 0.3, ..a }, RawCell { weight: 0.7, ..b }],
        180.0,
        35.0,
    )]);
    for ((x, y), (z, w)) in la
        .events
        .iter()
        .zip(&lb.events)
        .zip(both.events.iter().zip(&mixed.events))
    {
        let sum = x.per_year + y.per_year;
        assert!(
            (z.per_year - sum).abs() <= 1e-9 * sum.max(1e-300),
            "{}",
            z.name
        );
        assert!(
            (w.per_year - sum).abs() <= 1e-9 * sum.max(1e-300),
            "{}",
            w.name
        );
        assert!((z.per_hour - sum / 1000.0).abs() <= 1e-9 * sum.max(1e-300));
    }
}

#[test]
fn speed_reduction_meets_the_set_and_costs_time() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    // A rough head sea at 40 kn fails the fast-craft set.
    let cell = RawCell {
        hs_m: 3.5,
        tz_s: 7.5,
        weight: 1.0,
    };
    let keep = long_term(
        &ship,
        &set,
        &[leg(100.0, vec![cell], 180.0, 40.0)],
        &Policy::KeepSpeed,
        &options(1e12),
        &LossModels::default(),
    )
    .unwrap();
    let crit = |lt: &searisk::risk::longterm::LongTerm| -> f64 {
        lt.events
            .iter()
            .filter(|e| e.name.starts_with("criterion:"))
            .map(|e| e.per_year)
            .sum()
    };
    assert!(crit(&keep) > 0.0);
    let reduce = long_term(
        &ship,
        &set,
        &[leg(100.0, vec![cell], 180.0, 40.0)],
        &Policy::Reduce {
            step: knots_to_ms(5.0),
            min_speed: knots_to_ms(5.0),
        },
        &options(1e12),
        &LossModels::default(),
    )
    .unwrap();
    assert_eq!(reduce.reduced_share, 1.0);
    // The delay is (v0/v − 1) per hour at a speed of the 5 kn ladder.
    let ratio = 1.0 + reduce.delay_hours_per_year / 100.0;
    // The slowed ship spends v0/v times the scheduled hours in the sea (issue 24: its event
    // hours are scaled); per hour spent there it exceeds fewer limits than at 40 kn.
    assert!(ratio > 1.0);
    assert!(crit(&reduce) / ratio < crit(&keep));
    let v = 40.0 / ratio;
    assert!(
        ((v / 5.0).round() * 5.0 - v).abs() < 1e-6,
        "speed {v} kn is not on the ladder"
    );
    assert!((reduce.fuel_change - ((v / 40.0).powi(2) - 1.0)).abs() < 1e-9);
}

#[test]
fn long_term_vbm_mixes_conditions_by_their_cycles() {
    // Two conditions of equal cycles, σ 1 and 2: Q(m) = ½(e^{−m²/2} + e^{−m²/8}).
    let (curve, design, cycles) = vbm_distribution(&[(1e6, 1.0), (1e6, 2.0)]);
    assert_eq!(cycles, 2e6);
    let q = |m: f64| 0.5 * ((-m * m / 2.0).exp() + (-m * m / 8.0).exp());
    assert!((q(design) / 1e-8 - 1.0).abs() < 1e-6, "{design}");
    for (m, p) in curve {
        assert!((p - q(m)).abs() < 1e-12);
    }
    // IACS: hogging < sagging magnitude for C_B 0.6, both ∝ C L² B.
    let (h, s) = iacs_wave_moment(150.0, 25.0, 0.6);
    let c = 10.75 - 1.5f64.powf(1.5);
    assert!((h - 0.19 * c * 150.0 * 150.0 * 25.0 * 0.6 * 1e3).abs() < 1.0);
    assert!((s + 0.11 * c * 150.0 * 150.0 * 25.0 * 1.3 * 1e3).abs() < 1.0);
}

#[test]
fn profile_file_is_validated_and_costs_add_up() {
    let cells = |_: &str| {
        Scatter::new(
            "x.csv",
            [RawCell {
                hs_m: 2.0,
                tz_s: 6.5,
                weight: 5.0,
            }],
        )
    };
    let text = r#"
[profile]
name = "t"
criteria = "nordforsk-fast-craft"
policy = "keep-speed"
loss_of_control = "off"
[[leg]]
name = "a"
hours_per_year = 1000.0
scatter = "x.csv"
headings_deg = [180]
heading_weights = [1]
speeds_kn = [30]
speed_weights = [1]
[consequences.slamming]
cost = 10.0
[consequences."vbm_exceedance"]
severity = "catastrophic"
[costs]
schedule_cost_per_hour = 100.0
"#;
    let p = Profile::from_toml(text, cells).unwrap();
    assert_eq!(p.legs[0].scatter.cells()[0].probability, 1.0);
    // A share of the profile's hours.
    let shared = text
        .replace("hours_per_year = 1000.0", "share = 0.25")
        .replace(
            "loss_of_control = \"off\"",
            "loss_of_control = \"off\"\nhours_per_year = 4000.0",
        );
    assert_eq!(
        Profile::from_toml(&shared, cells).unwrap().legs[0].hours_per_year,
        1000.0
    );
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin(&p.criteria, ship.lpp()).unwrap();
    let lt = long_term(
        &ship,
        &set,
        &p.legs,
        &p.policy,
        &options(1e8),
        &LossModels::default(),
    )
    .unwrap();
    let r = assess(&ship, &p, &lt).unwrap();
    let slam = r
        .rows
        .iter()
        .find(|r| r.event.name == "slamming@FP")
        .unwrap();
    assert!((slam.cost_per_year - 10.0 * slam.event.per_year).abs() < 1e-9);
    let vbm = r
        .rows
        .iter()
        .find(|r| r.event.name == "vbm_exceedance")
        .unwrap();
    assert_eq!(vbm.severity.name(), "catastrophic");
    let total: f64 = r.rows.iter().map(|r| r.cost_per_year).sum();
    assert!((r.costs.events - total).abs() < 1e-9 * total.max(1.0));
    assert_eq!(
        r.costs.total_per_year,
        r.costs.events + r.costs.delay + r.costs.fuel + r.costs.building
    );
    // Errors name the field.
    for (from, to, key) in [
        (
            "policy = \"keep-speed\"",
            "policy = \"fast\"",
            "profile.policy",
        ),
        (
            "hours_per_year = 1000.0",
            "hours_per_year = -1.0",
            "hours_per_year",
        ),
        (
            "heading_weights = [1]",
            "heading_weights = [1, 2]",
            "headings_deg",
        ),
        (
            "headings_deg = [180]",
            "headings_deg = [270]",
            "headings_deg",
        ),
        (
            "[costs]",
            "[costs]\nfuel_cost_per_hour = nan",
            "fuel_cost_per_hour",
        ),
    ] {
        let e = Profile::from_toml(&text.replace(from, to), cells)
            .unwrap_err()
            .to_string();
        assert!(e.contains(key), "{key}: {e}");
    }
}

/// Issue 18, findings 2, 4 and 5: the loss-of-control events of one sea state, rebuilt here
/// from the public pieces. Every local wave of the SGISC grid (λ/L 1–3, H/λ 0.03–0.15) is met
/// at |1 − U cos β/c| times 3600/T₀₁ an hour (T₀₁ of the JONSWAP spectrum), weighted by the
/// Longuet-Higgins density integrated over its cell, and counted once, as its worst outcome of
/// the 4-DOF zone of the coarse cell that holds it and the two-sided surf-riding band.
#[test]
fn loss_of_control_counts_each_encountered_wave_once_on_one_grid() {
    use searisk::broaching::broach_map::{broach_map, BroachCase};
    use searisk::broaching::events::Zone;
    use searisk::broaching::four_dof::{RunOptions, Vessel};
    use searisk::broaching::sgisc::{grid, weight_shaped, WaveShape};
    use searisk::risk::longterm::surf_riding_grid;
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let hull = ship.generated_hull().unwrap().unwrap();
    let vessel = Vessel::new(&ship, &hull).unwrap();
    let bands = surf_riding_grid(&ship, &hull).unwrap().unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let (hs, tz, kn) = (3.0, 7.5, 30.0);
    let cell = RawCell {
        hs_m: hs,
        tz_s: tz,
        weight: 1.0,
    };
    let mut o = options(1e12);
    o.loss_of_control = LossOfControl::FourDof;
    let models = LossModels {
        bands: Some(&bands),
        vessel: Some(&vessel),
        weights: None,
    };
    let run = |beta: f64| {
        let lt = long_term(
            &ship,
            &set,
            &[leg(1000.0, vec![cell], beta, kn)],
            &Policy::KeepSpeed,
            &o,
            &models,
        )
        .unwrap();
        let ev = |n: &str| lt.events.iter().find(|e| e.name == n).unwrap().per_year;
        [ev("surf_riding"), ev("broaching"), ev("capsize")]
    };
    // Head seas: no loss of control at all.
    assert_eq!(run(180.0), [0.0; 3]);
    let got = run(45.0);
    // The coarse 4-DOF grid: mid-points of 5 × 5 cells tiling λ/L 1–3 × H/λ 0.03–0.15.
    let (cr, cs) = (
        [1.2, 1.6, 2.0, 2.4, 2.8],
        [0.042, 0.066, 0.09, 0.114, 0.138],
    );
    let (speed, beta) = (knots_to_ms(kn), 45f64.to_radians());
    let froude = ship.froude(speed);
    let cases: Vec<BroachCase> = cr
        .iter()
        .flat_map(|&lambda_over_l| {
            cs.iter().map(move |&steepness| BroachCase {
                steepness,
                lambda_over_l,
                froude,
                heading: beta,
            })
        })
        .collect();
    let zones = broach_map(&vessel, &cases, &|_| RunOptions::default(), &|_, _| {}).unwrap();
    let shape = WaveShape::jonswap(3.3).unwrap();
    let (r, s, dr, ds) = grid();
    let fn_along = ship.froude(speed) * beta.cos();
    let mut want = [0.0; 3];
    for (i, ri) in r.iter().enumerate() {
        let c = (ship.g() * ri * ship.lpp() / (2.0 * std::f64::consts::PI)).sqrt();
        let met = (1.0 - speed * beta.cos() / c).abs();
        for (j, sj) in s.iter().enumerate() {
            let ci = (((ri - 1.0) / 0.4) as usize).min(4);
            let cj = (((sj - 0.03) / 0.024) as usize).min(4);
            let slot = match zones[ci * 5 + cj].zone {
                Zone::Capsize => 2,
                Zone::Broaching => 1,
                Zone::SurfRiding => 0,
                Zone::None if bands[i][j].captures(fn_along) => 0,
                Zone::None => continue,
            };
            want[slot] += weight_shaped(*sj, *ri, hs, tz, ship.lpp(), ship.g(), (ds, dr), shape)
                * met
                * 1000.0
                * 3600.0
                / (shape.t01_over_tz * tz);
        }
    }
    for k in 0..3 {
        assert!(
            (got[k] - want[k]).abs() <= 1e-9 * want[k].max(1e-12),
            "{k}: {} vs {}",
            got[k],
            want[k]
        );
    }
    assert!(
        got[1] + got[2] > 0.0,
        "the estimated SuperSeaCat 3 broaches at 30 kn in quartering seas"
    );
}

#[test]
fn a_cell_that_cannot_be_evaluated_is_recorded_and_the_sums_go_on() {
    // Issue 11: one failing case aborted a whole risk run. With γ = 1 a T_z of 30 s asks for
    // T_p = T_z/0.71 = 42 s, beyond the spectrum's 40 s: that cell is recorded with its hours,
    // and the other cell's events are those of a run on it alone, scaled by its share.
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let mut opts = options(1e8);
    opts.gamma = 1.0;
    let good = RawCell {
        hs_m: 2.0,
        tz_s: 6.5,
        weight: 3.0,
    };
    let bad = RawCell {
        hs_m: 2.0,
        tz_s: 30.0,
        weight: 1.0,
    };
    let run = |cells: Vec<RawCell>| {
        long_term(
            &ship,
            &set,
            &[leg(1000.0, cells, 150.0, 30.0)],
            &Policy::KeepSpeed,
            &opts,
            &LossModels::default(),
        )
        .unwrap()
    };
    let both = run(vec![good, bad]);
    let alone = run(vec![good]);
    assert_eq!(both.failed_cells.len(), 1);
    let f = &both.failed_cells[0];
    assert_eq!((f.hs, f.tz), (2.0, 30.0));
    assert!(
        (f.hours_per_year - 250.0).abs() < 1e-9,
        "{}",
        f.hours_per_year
    );
    assert!(f.error.contains("peak period"), "{}", f.error);
    assert!(alone.failed_cells.is_empty());
    for (a, b) in both.events.iter().zip(&alone.events) {
        // The good cell has 3/4 of the leg's hours in `both`, all of them in `alone`.
        assert!(
            (a.per_year - 0.75 * b.per_year).abs() <= 1e-9 * b.per_year.abs().max(1e-300),
            "{}: {} vs 0.75 × {}",
            a.name,
            a.per_year,
            b.per_year
        );
    }
}

/// MSC.1/Circ.1228 (`imo-guidance`): at 38 kn dead astern in a sea above 0.04 L the limit
/// 1.8√L kn = 16.9 kn would more than double the time, so the ship turns to 50° and sails
/// 1/cos 50° = 1.556 times the distance (delay 0.556 h an hour); at 45° from astern, on the edge
/// of the 135°–225° range, the guidance does not apply; below 0.04 L (3.5 m) neither does it; and
/// the loss-of-control conditions are those of the course actually sailed.
#[test]
fn imo_guidance_turns_or_slows_the_ship_out_of_the_surf_riding_zone() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin("nordforsk-fast-craft", ship.lpp()).unwrap();
    let guidance = Policy::ImoGuidance {
        step: knots_to_ms(5.0),
        min_speed: knots_to_ms(5.0),
        min_hs: None,
    };
    let opts = Options {
        loss_of_control: LossOfControl::Dsa,
        ..options(1e12)
    };
    let run = |hs: f64, beta: f64, kn: f64, policy: &Policy| {
        let cell = RawCell {
            hs_m: hs,
            tz_s: 6.5,
            weight: 1.0,
        };
        long_term(
            &ship,
            &CriteriaSet {
                criteria: vec![],
                ..set.clone()
            },
            &[leg(1000.0, vec![cell], beta, kn)],
            policy,
            &opts,
            &LossModels::default(),
        )
        .unwrap()
    };
    let turned = run(4.0, 0.0, 38.0, &guidance);
    assert!((turned.guidance_share - 1.0).abs() < 1e-12);
    let detour = 1.0 / 50f64.to_radians().cos();
    assert!((turned.delay_hours_per_year - 1000.0 * (detour - 1.0)).abs() < 1e-6);
    assert_eq!(turned.loss_conditions.len(), 1);
    assert!((turned.loss_conditions[0].heading - 50f64.to_radians()).abs() < 1e-12);
    assert!((turned.loss_conditions[0].speed - knots_to_ms(38.0)).abs() < 1e-12);
    // Just above the limit the slower speed costs less time than the turn: slowed to it.
    let v_lim = 1.8 * ship.lpp().sqrt();
    let slowed = run(4.0, 0.0, v_lim * 1.2, &guidance);
    assert!((slowed.loss_conditions[0].speed - knots_to_ms(v_lim)).abs() < 1e-9);
    assert_eq!(slowed.loss_conditions[0].heading, 0.0);
    assert!((slowed.delay_hours_per_year - 1000.0 * 0.2).abs() < 1e-6);
    // Outside its range or below its wave height: as reduce-speed with no criteria.
    for (hs, beta) in [(4.0, 45.0), (3.0, 0.0), (4.0, 180.0)] {
        let g = run(hs, beta, 38.0, &guidance);
        let k = run(hs, beta, 38.0, &Policy::KeepSpeed);
        assert_eq!(g.guidance_share, 0.0, "Hs {hs}, β {beta}");
        assert_eq!(g.delay_hours_per_year, k.delay_hours_per_year);
        assert_eq!(g.loss_conditions, k.loss_conditions);
    }
    // Head seas give no loss-of-control conditions.
    assert!(run(4.0, 180.0, 38.0, &guidance).loss_conditions.is_empty());
}
