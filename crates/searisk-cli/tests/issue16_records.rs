//! Issue 16, item 3: `analyze` on impulsive records: the whipping split of a moment record and
//! slam detection in a pressure record, on a synthetic record whose parts are known.

mod common;

use common::{assert_bad_input, searisk, stderr};

/// 600 s at 50 Hz: a 0.15 Hz moment with 2 Hz decaying bursts after each crest, and a pressure
/// with a triangular 100 kPa pulse every 100 s.
fn record(dir: &std::path::Path) -> std::path::PathBuf {
    let fs = 50.0;
    let mut text = String::from("time_s,moment[MN.m],pressure[kPa]\n");
    for i in 0..30_000 {
        let t = i as f64 / fs;
        let since = t % (1.0 / 0.15);
        let m = 10.0 * (2.0 * std::f64::consts::PI * 0.15 * t).sin()
            + 4.0 * (-since / 1.5).exp() * (2.0 * std::f64::consts::PI * 2.0 * since).sin();
        let k = i % 5000;
        let p = if k <= 5 {
            20.0 * k as f64
        } else if k <= 25 {
            100.0 - 5.0 * (k - 5) as f64
        } else {
            0.0
        };
        text.push_str(&format!("{t},{m},{p}\n"));
    }
    let p = dir.join("rec.csv");
    std::fs::write(&p, text).unwrap();
    p
}

fn rows(path: &std::path::Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

#[test]
fn analyze_splits_whipping_and_detects_slams() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path());
    let out = dir.path().join("out");
    let o = searisk(&[
        "analyze",
        rec.to_str().unwrap(),
        "--whipping",
        "moment",
        "--slams",
        "pressure:50",
        "--nperseg",
        "2048",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stats = rows(&out.join("stats.csv"));
    let names: Vec<&str> = stats[1..].iter().map(|r| r[0].as_str()).collect();
    assert!(
        names.contains(&"moment_wave") && names.contains(&"moment_whipping"),
        "{names:?}"
    );
    // The wave part's std is the sine's, 10/√2 MN.m, to the bursts' leakage.
    let std = |n: &str| -> f64 {
        stats.iter().find(|r| r[0] == n).unwrap()[2]
            .parse()
            .unwrap()
    };
    assert!(
        (std("moment_wave") / 1e6 - 10.0 / 2f64.sqrt()).abs() < 0.3,
        "{}",
        std("moment_wave")
    );
    assert!(std("moment_whipping") > 0.0);
    let w = rows(&out.join("whipping.csv"));
    assert_eq!(w[0][0], "channel");
    let split: f64 = w[1][1].parse().unwrap();
    assert!(split > 0.3 && split < 2.0, "default split {split}");
    let share: f64 = w[1][4].parse().unwrap();
    assert!(
        share > 0.0 && share < 0.6,
        "whipping share of the maximum {share}"
    );
    // Issue 25, item 8: the share of the (negative) minimum is a share, 0 to 1, never negative:
    // the bursts follow the crests, so the troughs owe nothing to whipping.
    let share_min: f64 = w[1][7].parse().unwrap();
    assert!(
        (0.0..=1.0).contains(&share_min),
        "whipping share of the minimum {share_min}"
    );
    // Six pulses of 100 kPa, each 5 samples up and 20 down.
    let s = rows(&out.join("slams.csv"));
    assert_eq!(s.len() - 1, 6);
    let peak: f64 = s[1][3].parse().unwrap();
    assert!((peak - 100e3).abs() < 1e-6);
}

#[test]
fn analyze_refuses_bad_split_and_slam_arguments() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path());
    let r = rec.to_str().unwrap();
    let out = dir.path().join("o");
    let o = out.to_str().unwrap();
    assert_bad_input(
        &searisk(&[
            "analyze",
            r,
            "--whipping",
            "moment",
            "--split-frequency-hz",
            "40",
            "--out",
            o,
        ]),
        &["split frequency", "Nyquist"],
    );
    assert_bad_input(
        &searisk(&["analyze", r, "--slams", "pressure", "--out", o]),
        &["--slams", "CH:LEVEL"],
    );
    assert_bad_input(
        &searisk(&["analyze", r, "--whipping", "nothing", "--out", o]),
        &["nothing"],
    );
}
