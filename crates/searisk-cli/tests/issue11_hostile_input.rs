//! Regression tests of issue 11's black-box campaign: each reproduction of a panic, an abort on
//! a huge allocation, a hang, a NaN written with exit code 0 or a silently wrong answer, now a
//! clear error (exit code 1, the field named) or the right answer.

mod common;

use std::path::Path;

use common::{assert_bad_input, repo, searisk, stderr, stdout};

/// A 20-minute, 20 Hz synthetic record of the built-in ship at 30 kn in head seas (Hs 2 m,
/// Tp 8 s): roll carries only round-off there.
fn head_sea_record(dir: &Path) -> String {
    let p = dir.join("head.csv").to_string_lossy().into_owned();
    let o = searisk(&[
        "simulate-record",
        "--speed-kn",
        "30",
        "--heading-deg",
        "180",
        "--hs",
        "2",
        "--tp",
        "8",
        "--out",
        &p,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    p
}

/// A small uniform record with one value replaced.
fn tiny_record(dir: &Path, unit: &str, value: &str) -> String {
    let mut t = format!("time_s,heave[{unit}]\n");
    for i in 0..64 {
        let v = if i == 10 {
            value.to_string()
        } else {
            format!("{}", (i as f64 * 0.3).sin())
        };
        t += &format!("{},{v}\n", i as f64 * 0.1);
    }
    let p = dir.join(format!("tiny_{unit}.csv").replace('/', "_"));
    std::fs::write(&p, t).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn issue11_start_far_outside_the_record_is_an_error_in_every_record_command() {
    let dir = tempfile::tempdir().unwrap();
    let rec = head_sea_record(dir.path());
    let runs: [&[&str]; 5] = [
        &["analyze", &rec],
        &["comfort", &rec],
        &[
            "rao-from-records",
            &rec,
            "--wave",
            "wave",
            "--response",
            "heave",
        ],
        &[
            "estimate-sea",
            &rec,
            "--speed-kn",
            "30",
            "--heading-deg",
            "180",
        ],
        &["compare", &rec, "--speed-kn", "30", "--heading-deg", "180"],
    ];
    for args in runs {
        let mut a = args.to_vec();
        a.extend(["--start", "1e30"]);
        assert_bad_input(&searisk(&a), &["--start/--end keep 0 samples"]);
        let mut a = args.to_vec();
        a.extend(["--start", "inf"]);
        assert_bad_input(&searisk(&a), &["--start"]);
    }
    let o = searisk(&["analyze", &rec, "--start", "5", "--end", "1"]);
    assert_bad_input(&o, &["--end 1 must be after --start 5"]);
}

#[test]
fn issue11_resample_and_scale_are_bounded_before_allocation() {
    let dir = tempfile::tempdir().unwrap();
    let rec = head_sea_record(dir.path());
    let o = searisk(&["analyze", &rec, "--resample", "1e12"]);
    assert_bad_input(&o, &["--resample", "at most 20000000"]);
    let o = searisk(&["analyze", &rec, "--scale", "1e300"]);
    assert_bad_input(&o, &["--scale", "between 1e-3 and 1000"]);
}

#[test]
fn issue11_huge_values_and_nan_thresholds_are_refused_not_written() {
    let dir = tempfile::tempdir().unwrap();
    for (unit, v) in [("m", "1e308"), ("m", "-1e308"), ("g", "1e307")] {
        let rec = tiny_record(dir.path(), unit, v);
        let o = searisk(&["analyze", &rec, "--nperseg", "16"]);
        assert_bad_input(&o, &["column `heave", "1e100"]);
    }
    let rec = tiny_record(dir.path(), "m", "0.5");
    let out = dir.path().join("out");
    let o = searisk(&[
        "analyze",
        &rec,
        "--nperseg",
        "16",
        "--threshold",
        "heave:nan",
        "--out",
        &out.to_string_lossy(),
    ]);
    assert_bad_input(&o, &["--threshold heave:nan", "finite"]);
    assert!(!out.exists(), "no output folder after a failed run");
}

#[test]
fn issue11_head_sea_record_gives_the_sea_it_was_made_in() {
    // Roll in exact head seas holds round-off (1e-17 deg); it weighed as much as heave in the
    // fit and drove H_s to 1e-15 m, and `compare` then printed a heave ratio of 1e15.
    let dir = tempfile::tempdir().unwrap();
    let rec = head_sea_record(dir.path());
    let o = searisk(&[
        "estimate-sea",
        &rec,
        "--speed-kn",
        "30",
        "--heading-deg",
        "180",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let hs = v["hs_m"].as_f64().unwrap();
    // 20 minutes of record: the sampling variability of H_s is a few per cent.
    assert!((hs / 2.0 - 1.0).abs() < 0.1, "Hs {hs}");
    assert_eq!(v["excluded_channels"], serde_json::json!(["roll"]));
    let o = searisk(&[
        "compare",
        &rec,
        "--speed-kn",
        "30",
        "--heading-deg",
        "180",
        "--wave",
        "none",
        "--out",
        &dir.path().join("cmp").to_string_lossy(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("left out"), "{out}");
    let heave = out
        .lines()
        .find(|l| l.trim_start().starts_with("heave "))
        .expect("a heave row");
    let ratio: f64 = heave.split_whitespace().nth(5).unwrap().parse().unwrap();
    assert!((ratio - 1.0).abs() < 0.1, "{heave}");
}

#[test]
fn issue11_grids_too_large_to_allocate_are_refused() {
    let o = searisk(&[
        "operability",
        "--set",
        "nordforsk-fast-craft",
        "--heading-step-deg",
        "1e-12",
    ]);
    assert_bad_input(&o, &["--heading-step-deg", "[0.1, 180] deg"]);

    let dir = tempfile::tempdir().unwrap();
    let profile = std::fs::read_to_string(repo("profiles/irish-sea.toml"))
        .unwrap()
        .replace("speed_step_kn = 5.0", "speed_step_kn = 1e-12")
        .replace(
            "irish-sea-scatter.csv",
            &repo("profiles/irish-sea-scatter.csv"),
        );
    let p = dir.path().join("p.toml");
    std::fs::write(&p, profile).unwrap();
    let o = searisk(&["risk", "--profile", &p.to_string_lossy()]);
    assert_bad_input(&o, &["profile.speed_step_kn", "0.1 to 50"]);

    // Seven keys of 100 values: 10¹⁴ variants.
    let list: Vec<String> = (0..100)
        .map(|i| format!("{}", 1.0 + 0.001 * i as f64))
        .collect();
    let list = format!("[{}]", list.join(", "));
    let mut study = std::fs::read_to_string(repo("studies/ssc3-sweep.toml")).unwrap();
    study = study[..study.find("[grid]").unwrap()].to_string();
    study = study
        .replace("../ships/ssc3.toml", &repo("ships/ssc3.toml"))
        .replace(
            "../profiles/irish-sea.toml",
            &repo("profiles/irish-sea.toml"),
        );
    study += "[grid]\n";
    for k in [
        "breadth_waterline_m",
        "draught_m",
        "gm_t_m",
        "block_coefficient",
        "waterplane_coefficient",
        "kg_m",
        "lpp_m",
    ] {
        study += &format!("{k} = {list}\n");
    }
    let s = dir.path().join("s.toml");
    std::fs::write(&s, study).unwrap();
    let o = searisk(&[
        "sweep",
        &s.to_string_lossy(),
        "--out",
        &dir.path().join("sw").to_string_lossy(),
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("at most 100000"), "{e}");
}

#[test]
fn issue11_ship_file_edge_cases() {
    // /dev/zero as a ship was read until memory ran out.
    let o = searisk(&["ship", "/dev/zero"]);
    assert_bad_input(&o, &["larger than the 16 MiB"]);
    // Every input file has the same bound, scatter diagrams included.
    let o = searisk(&[
        "sgisc",
        "surf-riding",
        "--ship",
        &repo("ships/ssc3.toml"),
        "--scatter",
        "/dev/zero",
    ]);
    assert_bad_input(&o, &["scatter diagram /dev/zero", "larger than the 16 MiB"]);
    let o = searisk(&["ship", &repo("ships")]);
    assert_bad_input(&o, &["folder"]);

    let dir = tempfile::tempdir().unwrap();
    let ssc3 = std::fs::read_to_string(repo("ships/ssc3.toml")).unwrap();
    // A ship name with a newline stays on its header line.
    let nl = dir.path().join("nl.toml");
    let first = ssc3.lines().position(|l| l.starts_with("name =")).unwrap();
    let text: Vec<String> = ssc3
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == first {
                "name = \"Line1\\nLine2\"".to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    std::fs::write(&nl, text.join("\n")).unwrap();
    let o = searisk(&[
        "rao",
        "--ship",
        &nl.to_string_lossy(),
        "--speed-kn",
        "20",
        "--heading-deg",
        "180",
        "--omega",
        "0.5:0.6:0.1",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("# ship: Line1\\nLine2;"), "{out}");
    assert!(
        out.lines().all(|l| l.starts_with('#') || l.contains(',')),
        "{out}"
    );

    // A point named twice (in any case) gives its rows once.
    let count = |points: &[&str]| {
        let mut a = vec![
            "rao",
            "--ship",
            &repo_ssc3(),
            "--speed-kn",
            "20",
            "--heading-deg",
            "180",
            "--omega",
            "0.5:0.6:0.1",
            "--format",
            "csv",
        ]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>();
        for p in points {
            a.push("--point".into());
            a.push(p.to_string());
        }
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let o = searisk(&a);
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o).lines().filter(|l| l.contains(",FP,")).count()
    };
    assert_eq!(count(&["FP"]), count(&["FP", "fp", "FP"]));
    assert!(count(&["fp"]) > 0);

    // More points than allowed: refused at once, not quadratic.
    let mut many = ssc3.clone();
    for i in 0..10_001 {
        many += &format!("\n[[point]]\nname = \"p{i}\"\nx_m = 0.0\ny_m = 0.0\nz_m = 1.0\n");
    }
    let m = dir.path().join("many.toml");
    std::fs::write(&m, many).unwrap();
    assert_bad_input(
        &searisk(&["ship", &m.to_string_lossy()]),
        &["at most 10000 points"],
    );
}

fn repo_ssc3() -> String {
    repo("ships/ssc3.toml")
}

#[test]
fn issue11_criteria_and_profiles_reject_what_they_do_not_know() {
    let dir = tempfile::tempdir().unwrap();
    let set = dir.path().join("set.toml");
    std::fs::write(
        &set,
        "name = \"x\"\n[[criterion]]\nquantity = \"vertical_acceleration\"\npoint = \"FP\"\n\
         limit = 2\nunit = \"deg\"\n",
    )
    .unwrap();
    let o = searisk(&[
        "criteria",
        "--ship",
        &repo_ssc3(),
        "--set",
        &set.to_string_lossy(),
        "--speed-kn",
        "20",
        "--heading-deg",
        "180",
        "--hs",
        "2",
        "--tp",
        "8",
    ]);
    assert_bad_input(&o, &["criterion[0].unit", "acceleration: g or m/s2"]);

    let profile = std::fs::read_to_string(repo("profiles/irish-sea.toml"))
        .unwrap()
        .replace("[consequences.capsize]", "[consequences.capsise]")
        .replace(
            "irish-sea-scatter.csv",
            &repo("profiles/irish-sea-scatter.csv"),
        );
    let p = dir.path().join("p.toml");
    std::fs::write(&p, profile).unwrap();
    let o = searisk(&["risk", "--profile", &p.to_string_lossy()]);
    assert_bad_input(&o, &["consequences.capsise", "capsize"]);
}

#[test]
fn issue11_exit_codes_follow_the_kind_of_error() {
    let run = |omega: &str| {
        searisk(&[
            "rao",
            "--ship",
            &repo_ssc3(),
            "--speed-kn",
            "20",
            "--heading-deg",
            "180",
            "--omega",
            omega,
        ])
    };
    // Reads, but out of range: bad input, as the same mistake in a file.
    assert_bad_input(&run("1:0.5:0.1"), &["need 0 ≤ A < B"]);
    // Does not read: a usage error.
    assert_eq!(run("a:0.5:0.1").status.code(), Some(2));
    assert_eq!(searisk(&["rao", "--no-such-option"]).status.code(), Some(2));
}

/// Each numeric option of each command, given NaN, is refused (exit 1 or 2) without a panic: the
/// class behind `--threshold heave:nan` (a black-box sweep of these options with NaN, ±inf, −1, 0,
/// ±1e308, 1e-308 and 1e12 found no NaN in any output; `rao-from-records` ignored a NaN speed
/// and heading when no probe position was given).
#[test]
fn issue11_every_numeric_option_refuses_nan() {
    let dir = tempfile::tempdir().unwrap();
    let rec = head_sea_record(dir.path());
    let ship = repo_ssc3();
    let out = dir.path().join("out").to_string_lossy().into_owned();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["spectrum", "--kind", "jonswap", "--hs", "2", "--tp", "8"],
            vec!["--hs", "--tp", "--gamma"],
        ),
        (
            vec![
                "rao",
                "--ship",
                &ship,
                "--speed-kn",
                "20",
                "--heading-deg",
                "150",
                "--omega",
                "0.3:1.5:0.3",
            ],
            vec!["--speed-kn", "--heading-deg", "--roll-damping-fraction"],
        ),
        (
            vec![
                "stats",
                "--ship",
                &ship,
                "--speed-kn",
                "20",
                "--heading-deg",
                "150",
                "--hs",
                "2.5",
                "--tp",
                "8",
            ],
            vec![
                "--speed-kn",
                "--heading-deg",
                "--hs",
                "--tp",
                "--gamma",
                "--hours",
                "--roll-damping-fraction",
            ],
        ),
        (
            vec![
                "operability",
                "--set",
                "nordforsk-fast-craft",
                "--speeds-kn",
                "20",
                "--heading-step-deg",
                "45",
                "--out",
                &out,
            ],
            vec![
                "--tp",
                "--steepness",
                "--heading-step-deg",
                "--gamma",
                "--speeds-kn",
            ],
        ),
        (
            vec!["analyze", &rec, "--out", &out],
            vec!["--resample", "--start", "--end", "--scale"],
        ),
        (
            vec![
                "rao-from-records",
                &rec,
                "--wave",
                "wave",
                "--response",
                "heave",
            ],
            vec!["--probe-x-m", "--speed-kn", "--heading-deg"],
        ),
        (
            vec![
                "simulate-record",
                "--speed-kn",
                "20",
                "--heading-deg",
                "150",
                "--hs",
                "2",
                "--tp",
                "8",
                "--duration-s",
                "60",
                "--out",
                &out,
            ],
            vec![
                "--speed-kn",
                "--heading-deg",
                "--hs",
                "--tp",
                "--gamma",
                "--duration-s",
                "--fs",
            ],
        ),
        (
            vec![
                "estimate-sea",
                &rec,
                "--speed-kn",
                "30",
                "--heading-deg",
                "180",
            ],
            vec!["--speed-kn", "--heading-deg", "--gamma"],
        ),
        (
            vec!["hull", "--ship", &ship, "--gz"],
            vec!["--wave-length-m", "--wave-height-m", "--crest-x-m"],
        ),
        (
            vec![
                "broach",
                "--ship",
                &ship,
                "--hs-over-lambda",
                "0.05",
                "--lambda-over-l",
                "1.5",
                "--fn",
                "0.4",
                "--heading-deg",
                "20",
            ],
            vec![
                "--hs-over-lambda",
                "--lambda-over-l",
                "--fn",
                "--heading-deg",
                "--duration-s",
                "--broach-deg",
                "--capsize-deg",
                "--phase",
            ],
        ),
    ];
    for (base, options) in cases {
        for opt in options {
            let mut a = base.clone();
            match a.iter().position(|x| *x == opt) {
                Some(i) => a[i + 1] = "nan",
                None => a.extend([opt, "nan"]),
            }
            let o = searisk(&a);
            let e = stderr(&o);
            assert!(
                matches!(o.status.code(), Some(1) | Some(2)) && !e.contains("panicked"),
                "{a:?}: exit {:?}, {e}",
                o.status.code()
            );
        }
    }
}

#[test]
fn issue11_a_ship_naming_its_bridge_in_capitals_uses_the_builtin_sets() {
    // The built-in sets look for `bridge`; a ship file naming it `BRIDGE` was refused.
    let dir = tempfile::tempdir().unwrap();
    let ssc3 = std::fs::read_to_string(repo("ships/ssc3.toml")).unwrap();
    assert!(ssc3.contains("name = \"bridge\""));
    let p = dir.path().join("caps.toml");
    std::fs::write(&p, ssc3.replace("name = \"bridge\"", "name = \"BRIDGE\"")).unwrap();
    let o = searisk(&[
        "criteria",
        "--ship",
        &p.to_string_lossy(),
        "--set",
        "nordforsk-fast-craft",
        "--speed-kn",
        "20",
        "--heading-deg",
        "150",
        "--hs",
        "2",
        "--tp",
        "8",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains(",BRIDGE,"), "{}", stdout(&o));
}
