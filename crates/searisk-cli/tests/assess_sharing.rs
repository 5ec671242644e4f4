//! `assess` takes the operability study's moments at H_s = 1 m from the statistics'
//! transfer-function pass (Assessment::compute_sharing): both must be the same to the bit as
//! from separate passes.

use clap::Parser;
use searisk::criteria::check::Plan;
use searisk::criteria::operability::{operability_grid_from_unit_moments, PeriodRule};
use searisk_cli::cli::{Cli, Command};
use searisk_cli::commands::assess::Assessment;
use searisk_cli::commands::operability::Study;

#[test]
fn one_pass_gives_the_statistics_and_the_operability_of_separate_passes() {
    let cli = Cli::parse_from([
        "searisk",
        "assess",
        "--speeds-kn",
        "20,40",
        "--heading-step-deg",
        "45",
    ]);
    let Command::Assess(a) = &cli.command else {
        unreachable!("parsed as assess")
    };
    let cfg = Assessment::from_args(a).unwrap();
    let set = searisk_cli::inputs::criteria_set(&a.set, cfg.ship.lpp()).unwrap();
    let sea = Study::sea(
        PeriodRule::PeakPeriod(a.tp),
        a.gamma,
        Some(a.spreading_n),
        &a.omega_range,
    )
    .unwrap();
    let study = Study::new(cfg.ship.clone(), set, sea, &a.speeds_kn, a.heading_step_deg).unwrap();
    let plan = Plan::new(&study.set, &cfg.ship).unwrap();
    let unit_sea = study.sea.sea_state(1.0, cfg.ship.g()).unwrap();
    let (rows, unit) = cfg
        .compute_sharing(Some((plan.responses(), &unit_sea)), |_, _| {})
        .unwrap();
    assert_eq!(rows, cfg.compute(|_, _| {}).unwrap());
    let shared = operability_grid_from_unit_moments(
        &study.ship,
        &study.set,
        &study.sea,
        &study.speeds,
        &study.headings(),
        unit.expect("linear roll damping: the moments are shared"),
        |_, _| {},
    )
    .unwrap();
    assert_eq!(shared, study.compute_quietly().unwrap());
}
