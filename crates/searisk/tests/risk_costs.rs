//! Issue 24, item 6: the cost model. Delay is costed as the operator's cash and the passengers'
//! time apart; cancelled sailings per sailing (the leg's hours above the operating limit over one
//! sailing's duration); and a slamming criterion's hours are not costed on top of the slams the
//! same point counts. Each number is rebuilt by hand from the long-term result.

use searisk::criteria::sets::CriteriaSet;
use searisk::risk::assessment::assess;
use searisk::risk::longterm::{long_term, LossModels, LossOfControl, Options};
use searisk::risk::profile::Profile;
use searisk::ship::{Ship, SSC3_TOML};
use searisk::statistics::FrequencyGrid;
use searisk::waves::scatter::{RawCell, Scatter};

const PROFILE: &str = r#"
[profile]
name = "t"
criteria = "nordforsk-fast-craft"
policy = "reduce-speed"
speed_step_kn = 5.0
min_speed_kn = 15.0
loss_of_control = "off"
max_hs_m = 4.0
[[leg]]
name = "a"
hours_per_year = 1000.0
sailing_hours = 2.5
scatter = "x.csv"
headings_deg = [180]
heading_weights = [1]
speeds_kn = [38]
speed_weights = [1]
[consequences.criterion]
cost = 200.0
[consequences.slamming]
cost = 10.0
[costs]
operator_cost_per_hour = 70.0
passenger_time_cost_per_hour = 30.0
cancelled_sailing_cost = 1000.0
cancelled_sailing_passenger_cost = 500.0
"#;

/// Half the year in 3.5 m seas (sailed, slowed by the criteria), half in 5 m (cancelled).
fn cells(_: &str) -> searisk::Result<Scatter> {
    Scatter::new(
        "x.csv",
        [
            RawCell {
                hs_m: 3.5,
                tz_s: 6.5,
                weight: 1.0,
            },
            RawCell {
                hs_m: 5.0,
                tz_s: 7.5,
                weight: 1.0,
            },
        ],
    )
}

fn run(
    text: &str,
) -> (
    searisk::risk::longterm::LongTerm,
    searisk::risk::assessment::RiskReport,
) {
    let p = Profile::from_toml(text, cells).unwrap();
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let set = CriteriaSet::builtin(&p.criteria, ship.lpp()).unwrap();
    let opts = Options {
        gamma: 3.3,
        spreading: None,
        grid: FrequencyGrid::simpson(0.2, 4.0, 200).unwrap(),
        vbm_limit: 1e12,
        loss_of_control: LossOfControl::Off,
        max_hs: p.max_hs,
    };
    let lt = long_term(
        &ship,
        &set,
        &p.legs,
        &p.policy,
        &opts,
        &LossModels::default(),
    )
    .unwrap();
    let r = assess(&ship, &p, &lt).unwrap();
    (lt, r)
}

#[test]
fn delay_parts_and_cancelled_sailings_are_costed_apart() {
    let (lt, r) = run(PROFILE);
    let c = &r.costs;
    // 500 h above 4 m, sailings of 2.5 h: 200 cancelled sailings, 1 500 each.
    assert!((lt.cancelled_hours_per_year - 500.0).abs() < 1e-9);
    assert!((c.cancelled_sailings_per_year - 200.0).abs() < 1e-9);
    assert!((c.cancellations - 200.0 * 1500.0).abs() < 1e-6);
    // The criteria slow the ship in 3.5 m head seas: delay hours, at 70 + 30 an hour.
    assert!(lt.delay_hours_per_year > 1.0, "{}", lt.delay_hours_per_year);
    let (op, pax) = (c.delay_operator.unwrap(), c.delay_passenger_time.unwrap());
    assert!((op - 70.0 * lt.delay_hours_per_year).abs() < 1e-6);
    assert!((pax - 30.0 * lt.delay_hours_per_year).abs() < 1e-6);
    assert!((c.delay - op - pax).abs() < 1e-6);
    let parts = c.events + c.delay + c.cancellations + c.fuel + c.building;
    assert!((c.total_per_year - parts).abs() <= 1e-9 * parts);
    // One schedule rate: the same total delay, no parts; the cancelled hours are not in it.
    let one = PROFILE
        .replace(
            "operator_cost_per_hour = 70.0",
            "schedule_cost_per_hour = 100.0",
        )
        .replace("passenger_time_cost_per_hour = 30.0\n", "");
    let (lt1, r1) = run(&one);
    assert!((r1.costs.delay - 100.0 * lt1.delay_hours_per_year).abs() < 1e-6);
    assert!(r1.costs.delay_operator.is_none() && r1.costs.delay_passenger_time.is_none());
    assert_eq!(r1.costs.cancellations, c.cancellations);
}

#[test]
fn slamming_criterion_hours_are_not_costed_on_top_of_the_slams() {
    let (_, r) = run(PROFILE);
    let row = |n: &str| r.rows.iter().find(|x| x.event.name == n);
    let slams = row("slamming@FP").expect("slams counted at FP");
    assert!(slams.event.per_year > 0.0);
    assert!((slams.cost_per_year - 10.0 * slams.event.per_year).abs() < 1e-9);
    let criterion = r
        .rows
        .iter()
        .find(|x| x.event.name.starts_with("criterion:slamming"))
        .expect("a slamming criterion");
    assert_eq!(
        criterion.event.cost_counted_by.as_deref(),
        Some("slamming@FP")
    );
    assert!(criterion.event.per_year > 0.0);
    assert_eq!(
        (criterion.cost_per_event, criterion.cost_per_year),
        (0.0, 0.0)
    );
    // So are the deck-wetness hours (green water counted at FP); every other criterion keeps
    // its cost per hour.
    let wet = row("criterion:deck wetness at FP").expect("a deck-wetness criterion");
    assert_eq!(wet.event.cost_counted_by.as_deref(), Some("green_water@FP"));
    assert_eq!(wet.cost_per_year, 0.0);
    let mut others = 0;
    for x in r
        .rows
        .iter()
        .filter(|x| x.event.name.starts_with("criterion:") && x.event.cost_counted_by.is_none())
    {
        assert!((x.cost_per_year - 200.0 * x.event.per_year).abs() < 1e-9);
        others += 1;
    }
    assert!(others >= 3, "{others}");
}

#[test]
fn cost_inputs_that_contradict_or_are_missing_name_the_field() {
    for (from, to, key) in [
        (
            "[costs]",
            "[costs]\nschedule_cost_per_hour = 100.0",
            "schedule_cost_per_hour",
        ),
        (
            "sailing_hours = 2.5",
            "sailing_hours = -1.0",
            "sailing_hours",
        ),
        (
            "sailing_hours = 2.5",
            "sailing_hours = 2000.0",
            "sailing_hours",
        ),
        ("sailing_hours = 2.5\n", "", "sailing_hours"),
        (
            "cancelled_sailing_cost = 1000.0",
            "cancelled_sailing_cost = nan",
            "cancelled_sailing_cost",
        ),
        (
            "passenger_time_cost_per_hour = 30.0",
            "passenger_time_cost_per_hour = -3.0",
            "passenger_time_cost_per_hour",
        ),
    ] {
        let text = PROFILE.replace(from, to);
        assert_ne!(text, PROFILE, "{from}");
        let e = Profile::from_toml(&text, cells).unwrap_err().to_string();
        assert!(e.contains(key), "{key}: {e}");
    }
    // Without an operating limit nothing is cancelled, and no sailing duration is needed.
    let free = PROFILE
        .replace("max_hs_m = 4.0\n", "")
        .replace("sailing_hours = 2.5\n", "");
    assert!(Profile::from_toml(&free, cells).is_ok());
}
