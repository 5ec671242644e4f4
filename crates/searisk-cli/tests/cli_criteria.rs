//! End-to-end tests of roll, criteria and operability on the command line.

use std::path::Path;
use std::process::{Command, Output};

fn searisk(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_searisk"))
        .args(args)
        .output()
        .expect("run searisk")
}

fn ssc3() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../ships/ssc3.toml")
        .to_string_lossy()
        .into_owned()
}

fn out(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// Data rows of a CSV with `#` header lines, split into fields (column row first).
fn csv_rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

fn roll_peak(mu: &str) -> f64 {
    let ship = ssc3();
    let o = searisk(&[
        "rao",
        "--ship",
        &ship,
        "--speed-kn",
        "0",
        "--heading-deg",
        "90",
        "--omega",
        "0.3:1.2:0.01",
        "--roll-damping-fraction",
        mu,
        "--format",
        "csv",
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    csv_rows(&s)
        .iter()
        .skip(1)
        .filter(|r| r[2] == "roll")
        .map(|r| r[4].parse::<f64>().unwrap())
        .fold(0.0, f64::max)
}

#[test]
fn roll_damping_fraction_lowers_the_beam_sea_peak() {
    let (p0, p5, p20) = (roll_peak("0"), roll_peak("0.05"), roll_peak("0.2"));
    assert!(p0 > p5 && p5 > p20, "{p0} {p5} {p20}");
    let ship = ssc3();
    for bad in ["-0.1", "1.5", "NaN"] {
        let o = searisk(&[
            "rao",
            "--ship",
            &ship,
            "--speed-kn",
            "0",
            "--heading-deg",
            "90",
            "--roll-damping-fraction",
            bad,
        ]);
        let (_, e) = out(&o);
        assert_eq!(o.status.code(), Some(1), "{bad}: {e}");
        assert!(e.contains("--roll-damping-fraction"), "{e}");
    }
    let help = out(&searisk(&["rao", "--help"])).0;
    assert!(help.contains("--roll-damping-fraction") && help.contains("0.05"));
}

#[test]
fn stats_gives_roll_lateral_acceleration_and_msi_rows() {
    let ship = ssc3();
    let o = searisk(&[
        "stats",
        "--ship",
        &ship,
        "--speed-kn",
        "30",
        "--heading-deg",
        "120",
        "--hs",
        "2",
        "--tp",
        "8",
        "--hours",
        "2",
        "--format",
        "csv",
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let rows = csv_rows(&s);
    let cols = &rows[0];
    let q = cols.iter().position(|c| c == "quantity").unwrap();
    let p = cols.iter().position(|c| c == "point").unwrap();
    let prob = cols.iter().position(|c| c == "probability").unwrap();
    assert!(rows.iter().any(|r| r[q] == "roll" && r[p] == "-"));
    for point in ["CoG", "FP", "bridge"] {
        assert!(rows
            .iter()
            .any(|r| r[q] == "lateral_acceleration" && r[p] == point));
        let msi = rows
            .iter()
            .find(|r| r[q] == "msi" && r[p] == point)
            .unwrap();
        let v: f64 = msi[prob].parse().unwrap();
        assert!((0.0..=1.0).contains(&v) && v > 0.0, "{point}: {v}");
    }
}

#[test]
fn criteria_prints_pass_fail_with_margins() {
    let ship = ssc3();
    let base = [
        "criteria",
        "--ship",
        &ship,
        "--speed-kn",
        "38",
        "--heading-deg",
        "150",
        "--hs",
        "2",
        "--tp",
        "8",
    ];
    let o = searisk(
        &[
            &base[..],
            &["--set", "nordforsk-fast-craft", "--format", "csv"],
        ]
        .concat(),
    );
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let rows = csv_rows(&s);
    assert_eq!(
        rows[0].join(","),
        "criterion,point,statistic,value,limit,unit,margin,result,quantity"
    );
    assert_eq!(rows.len(), 1 + 6);
    for r in &rows[1..] {
        let (v, l, m): (f64, f64, f64) = (
            r[3].parse().unwrap(),
            r[4].parse().unwrap(),
            r[6].parse().unwrap(),
        );
        assert!((m - (1.0 - v / l)).abs() < 1e-5 * (1.0 + m.abs()), "{r:?}");
        assert_eq!(r[7], if v <= l { "pass" } else { "FAIL" });
    }
    // JSON too, and a user set from a file.
    let dir = tempfile::tempdir().unwrap();
    let set = dir.path().join("mine.toml");
    std::fs::write(
        &set,
        "name = \"mine\"\n[[criterion]]\nquantity = \"roll\"\nlimit = 0.01\nunit = \"deg\"\n\
         [[criterion]]\nquantity = \"mii_lateral\"\npoint = \"bridge\"\nlimit = 1\n",
    )
    .unwrap();
    let o = searisk(
        &[
            &base[..],
            &["--set", set.to_str().unwrap(), "--format", "json"],
        ]
        .concat(),
    );
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let j: serde_json::Value = serde_json::from_str(&s).unwrap();
    assert!(
        s.contains("FAIL") && j.to_string().contains("mii_lateral"),
        "{s}"
    );
    // Unknown set, bad file, missing point.
    let o = searisk(&[&base[..], &["--set", "nordforsk-yacht"]].concat());
    let e = out(&o).1;
    assert_eq!(o.status.code(), Some(1));
    assert!(
        e.contains("nordforsk-fast-craft") && e.contains("nordforsk-yacht"),
        "{e}"
    );
    std::fs::write(
        &set,
        "name = \"x\"\n[[criterion]]\nquantity = \"roll\"\nlimit = -2\n",
    )
    .unwrap();
    let e = out(&searisk(
        &[&base[..], &["--set", set.to_str().unwrap()]].concat(),
    ))
    .1;
    assert!(e.contains("criterion[0].limit"), "{e}");
    std::fs::write(
        &set,
        "name = \"x\"\n[[criterion]]\nquantity = \"roll\"\nlimit = 2\nunit = \"deg\"\n[[criterion]]\n\
         quantity = \"vertical_acceleration\"\npoint = \"galley\"\nlimit = 0.1\nunit = \"g\"\n",
    )
    .unwrap();
    let e = out(&searisk(
        &[&base[..], &["--set", set.to_str().unwrap()]].concat(),
    ))
    .1;
    assert!(e.contains("galley"), "{e}");
}

#[test]
fn operability_writes_the_fixed_csv_and_polars() {
    let dir = tempfile::tempdir().unwrap();
    let ship = ssc3();
    let scatter = dir.path().join("scatter.csv");
    std::fs::write(
        &scatter,
        "hs_m,tz_s,probability\n0.5,5,0.4\n1.5,6,0.4\n4.5,8,0.2\n",
    )
    .unwrap();
    let o = searisk(&[
        "operability",
        "--ship",
        &ship,
        "--set",
        "nordforsk-fast-craft",
        "--tp",
        "8",
        "--speeds-kn",
        "10,20,30,40",
        "--out",
        dir.path().to_str().unwrap(),
        "--scatter",
        scatter.to_str().unwrap(),
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    assert!(s.contains("wrote"), "{s}");
    let csv = std::fs::read_to_string(dir.path().join("operability.csv")).unwrap();
    let rows = csv_rows(&csv);
    assert_eq!(
        rows[0].join(","),
        "speed_kn,heading_deg,limiting_hs_m,limiting_criterion"
    );
    assert_eq!(rows.len(), 1 + 4 * 13);
    for r in &rows[1..] {
        let hs: f64 = r[2].parse().unwrap();
        assert!(hs > 0.0 && hs <= 20.0, "{r:?}");
        assert!(!r[3].is_empty());
    }
    for f in [
        "operability_polar.svg",
        "operability_roll.svg",
        "operability_slamming_at_fp.svg",
    ] {
        let svg = std::fs::read_to_string(dir.path().join(f)).unwrap();
        assert!(svg.starts_with("<svg"), "{f}");
    }
    let p = std::fs::read_to_string(dir.path().join("percentage_operability.csv")).unwrap();
    let rows = csv_rows(&p);
    assert_eq!(rows[0].join(","), "speed_kn,operability");
    for r in &rows[1..] {
        let v: f64 = r[1].parse().unwrap();
        assert!((0.0..=1.0).contains(&v), "{r:?}");
    }
    // Bad input: no partial files in a fresh folder.
    let fresh = dir.path().join("fresh");
    let o = searisk(&[
        "operability",
        "--ship",
        &ship,
        "--steepness",
        "0.5",
        "--out",
        fresh.to_str().unwrap(),
    ]);
    let e = out(&o).1;
    assert_eq!(o.status.code(), Some(1));
    assert!(e.contains("--steepness"), "{e}");
    assert!(!fresh.exists());
}

#[test]
fn hull_prints_hydrostatics_and_gz() {
    let ship = ssc3();
    let o = searisk(&["hull", "--ship", &ship, "--format", "csv"]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let rows = csv_rows(&s);
    assert_eq!(rows[0].join(","), "quantity,value,unit");
    for q in [
        "displacement_t",
        "lcb_m",
        "kb_m",
        "bm_t_m",
        "gm_t_m",
        "waterplane_coefficient",
    ] {
        assert!(rows.iter().any(|r| r[0] == q), "{q}");
    }
    let get = |q: &str| {
        rows.iter().find(|r| r[0] == q).unwrap()[1]
            .parse::<f64>()
            .unwrap()
    };
    // The generated V hull has the ship's displacement and C_wp within 1 %.
    assert!((get("displacement_t") / 1239.4 - 1.0).abs() < 0.01);
    assert!((get("waterplane_coefficient") / 0.75 - 1.0).abs() < 0.01);
    let dir = tempfile::tempdir().unwrap();
    let o = searisk(&[
        "hull",
        "--ship",
        &ship,
        "--gz",
        "--wave-length-m",
        "88",
        "--wave-height-m",
        "4.4",
        "--crest-x-m",
        "0",
        "--out",
        dir.path().to_str().unwrap(),
        "--format",
        "csv",
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    assert!(s.contains("heel_deg,gz_m,gz_calm_m"));
    assert!(std::fs::read_to_string(dir.path().join("gz.svg"))
        .unwrap()
        .starts_with("<svg"));
    // A wave over the breaking limit is refused.
    let o = searisk(&[
        "hull",
        "--ship",
        &ship,
        "--wave-length-m",
        "88",
        "--wave-height-m",
        "20",
        "--crest-x-m",
        "0",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(out(&o).1.contains("wave height"));
}

#[test]
fn sgisc_surf_riding_gives_both_levels() {
    let ship = ssc3();
    let dir = tempfile::tempdir().unwrap();
    let sc = dir.path().join("scatter.csv");
    std::fs::write(
        &sc,
        "hs_m,tz_s,probability\n1.5,6.5,0.4\n2.5,7.5,0.4\n4.0,8.5,0.2\n",
    )
    .unwrap();
    let o = searisk(&[
        "sgisc",
        "surf-riding",
        "--ship",
        &ship,
        "--scatter",
        sc.to_str().unwrap(),
        "--out",
        dir.path().to_str().unwrap(),
        "--format",
        "json",
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let j: serde_json::Value = serde_json::from_str(&s).unwrap();
    // 38 kn on 88 m: Fn 0.665 > 0.3 and L < 200 m.
    assert!((j["level1"]["fn"].as_f64().unwrap() - 0.6653).abs() < 1e-3);
    assert_eq!(j["level1"]["vulnerable"], true);
    let c = j["level2"]["c"].as_f64().unwrap();
    assert!(c > 0.0 && c < 1.0);
    assert_eq!(j["level2"]["pass"].as_bool().unwrap(), c <= 0.005);
    // Issue 24, item 5: `c` is the Circular's one-sided sum; the band's is beside it and, at
    // 38 kn where the ship overtakes the shorter waves, smaller.
    let two = j["level2"]["c_two_sided"].as_f64().unwrap();
    assert!(two > 0.0 && two < c, "{two} vs {c}");
    let grid = std::fs::read_to_string(dir.path().join("fn_cr.csv")).unwrap();
    assert_eq!(csv_rows(&grid).len(), 1 + 80 * 100);
    assert_eq!(j["level2"]["scatter"], sc.to_str().unwrap());
    // A slower service speed passes Level 1; without --scatter Level 2 is evaluated on the
    // IACS Rec. 34 North Atlantic table (MSC.1/Circ.1652), and the output says so.
    let o = searisk(&[
        "sgisc",
        "surf-riding",
        "--ship",
        &ship,
        "--speed-kn",
        "15",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&out(&o).0).unwrap();
    assert_eq!(j["level1"]["vulnerable"], false);
    assert_eq!(j["level2"]["scatter"], "builtin:iacs-north-atlantic");
    assert!(j["level2"]["scatter_description"]
        .as_str()
        .unwrap()
        .contains("IACS Rec. 34"));
    let c = j["level2"]["c"].as_f64().unwrap();
    assert!(c > 0.0 && c <= 0.005, "{c}");
    assert_eq!(j["level2"]["pass"], true);
    // At 15 kn the ship is slower than every wave of the grid: the two sums agree.
    let two = j["level2"]["c_two_sided"].as_f64().unwrap();
    assert!((two - c).abs() <= 1e-12 * c, "{two} vs {c}");
    // The table says which scatter too.
    let o = searisk(&["sgisc", "surf-riding", "--ship", &ship]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    assert!(
        s.lines()
            .any(|l| l.starts_with("# Level 2 scatter: builtin:iacs-north-atlantic")),
        "{s}"
    );
}

#[test]
fn surf_riding_map_writes_zones_with_the_broach_map_columns() {
    let dir = tempfile::tempdir().unwrap();
    let o = searisk(&[
        "surf-riding-map",
        "--ship",
        &ssc3(),
        "--steepness",
        "0.02:0.12:6",
        "--fn-range",
        "0.2:0.5:7",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    assert!(s.contains("surf-ride"), "{s}");
    let rows = csv_rows(&std::fs::read_to_string(dir.path().join("zones.csv")).unwrap());
    assert_eq!(
        rows[0].join(","),
        "hs_over_lambda,lambda_over_l,fn,heading_deg,zone"
    );
    assert_eq!(rows.len(), 1 + 6 * 7);
    // Steeper waves and higher speeds surf-ride; the slowest, gentlest case does not.
    let zone = |s: f64, f: f64| {
        rows[1..]
            .iter()
            .find(|r| {
                (r[0].parse::<f64>().unwrap() - s).abs() < 1e-9
                    && (r[2].parse::<f64>().unwrap() - f).abs() < 1e-9
            })
            .unwrap()[4]
            .clone()
    };
    assert_eq!(zone(0.02, 0.2), "none");
    assert_eq!(zone(0.12, 0.45), "surf-riding");
    assert!(std::fs::read_to_string(dir.path().join("zones.svg"))
        .unwrap()
        .starts_with("<svg"));
    let e = out(&searisk(&[
        "surf-riding-map",
        "--ship",
        &ssc3(),
        "--steepness",
        "0.1:0.05:3",
    ]))
    .1;
    assert!(e.contains("A < B"), "{e}");
}
