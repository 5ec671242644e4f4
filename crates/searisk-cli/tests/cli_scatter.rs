//! End-to-end tests of scatter diagrams in the commands that take one (`sgisc --scatter`,
//! `operability --scatter`): overflow-proof normalisation and bad files refused.

mod common;

use std::path::Path;
use std::process::Output;

use common::{repo, searisk, stderr, stdout};

fn ssc3() -> String {
    repo("ships/ssc3.toml")
}

fn out(o: &Output) -> (String, String) {
    (stdout(o), stderr(o))
}

/// Data rows of a CSV with `#` header lines, split into fields (column row first).
fn csv_rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

/// Writes a scatter CSV with the rows `(hs_m, tz_s, probability)` as text.
fn scatter_csv(dir: &Path, name: &str, rows: &[[&str; 3]]) -> String {
    let mut text = String::from("hs_m,tz_s,probability\n");
    for r in rows {
        text.push_str(&r.join(","));
        text.push('\n');
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn scatter_probabilities_of_1e308_give_the_answer_of_the_normalised_diagram() {
    // Before the scatter was normalised by its largest weight, 1e308 + 1e308 + 5e307 summed to
    // infinity and every weight became 0: "C = 0, pass".
    let dir = tempfile::tempdir().unwrap();
    let ship = ssc3();
    let unit = scatter_csv(
        dir.path(),
        "unit.csv",
        &[
            ["1.5", "6.5", "0.4"],
            ["2.5", "7.5", "0.4"],
            ["4.5", "8.5", "0.2"],
        ],
    );
    let huge = scatter_csv(
        dir.path(),
        "huge.csv",
        &[
            ["1.5", "6.5", "1e308"],
            ["2.5", "7.5", "1e308"],
            ["4.5", "8.5", "5e307"],
        ],
    );
    let level2 = |sc: &str| {
        let o = searisk(&[
            "sgisc",
            "surf-riding",
            "--ship",
            &ship,
            "--scatter",
            sc,
            "--format",
            "json",
        ]);
        let (s, e) = out(&o);
        assert!(o.status.success(), "{e}");
        let j: serde_json::Value = serde_json::from_str(&s).unwrap();
        (
            j["level2"]["c"].as_f64().unwrap(),
            j["level2"]["pass"].as_bool().unwrap(),
        )
    };
    let (c1, p1) = level2(&unit);
    let (c2, p2) = level2(&huge);
    assert!(c1 > 0.005 && !p1, "{c1}");
    assert!((c2 - c1).abs() <= 1e-12 * c1 && p2 == p1, "{c2} vs {c1}");
    // Percentage operability over the same two diagrams.
    let operability = |sc: &str, name: &str| {
        let o_dir = dir.path().join(name);
        let o = searisk(&[
            "operability",
            "--ship",
            &ship,
            "--set",
            "nordforsk-fast-craft",
            "--speeds-kn",
            "30",
            "--heading-step-deg",
            "90",
            "--out",
            o_dir.to_str().unwrap(),
            "--scatter",
            sc,
        ]);
        assert!(o.status.success(), "{}", out(&o).1);
        let p = std::fs::read_to_string(o_dir.join("percentage_operability.csv")).unwrap();
        csv_rows(&p)[1][1].parse::<f64>().unwrap()
    };
    let (a, b) = (operability(&unit, "unit"), operability(&huge, "huge"));
    assert!(a > 0.0 && a <= 1.0, "{a}");
    assert_eq!(a, b);
}

#[test]
fn bad_scatter_files_are_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let ship = ssc3();
    let cases: [(&str, &str, &str); 7] = [
        (
            "negative.csv",
            "hs_m,tz_s,probability\n1.5,6.5,0.5\n2.5,7.5,-0.1\n",
            "data row 2: probability = -0.1 is out of range",
        ),
        (
            "nan_p.csv",
            "hs_m,tz_s,probability\n1.5,6.5,NaN\n",
            "data row 1: probability = NaN is out of range",
        ),
        (
            "nan_hs.csv",
            "hs_m,tz_s,probability\nNaN,6.5,0.5\n",
            "data row 1: hs_m = NaN is out of range: allowed (0, 30] m",
        ),
        ("empty.csv", "", "empty scatter diagram"),
        (
            "header_only.csv",
            "# no rows\nhs_m,tz_s,probability\n",
            "scatter cells: give at least one row hs_m,tz_s,probability",
        ),
        (
            "zero.csv",
            "hs_m,tz_s,probability\n1.5,6.5,0\n",
            "probability (largest of the diagram) = 0",
        ),
        (
            "twice.csv",
            "hs_m,tz_s,probability\n1.5,6.5,1\n1.5,6.5,2\n",
            "data rows 1 and 2 are the same cell",
        ),
    ];
    for (name, text, want) in cases {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        let p = p.to_str().unwrap();
        for args in [
            vec!["sgisc", "surf-riding", "--ship", &ship, "--scatter", p],
            vec![
                "operability",
                "--ship",
                &ship,
                "--set",
                "nordforsk-fast-craft",
                "--speeds-kn",
                "30",
                "--out",
                dir.path().to_str().unwrap(),
                "--scatter",
                p,
            ],
        ] {
            let o = searisk(&args);
            let e = out(&o).1;
            assert_eq!(o.status.code(), Some(1), "{name}: {e}");
            assert!(e.contains(want) && e.contains(name), "{name}: {e}");
        }
    }
}
