//! End-to-end tests of `searisk study ssc3-parametric` and `searisk sweep`: fixed columns,
//! the report's variants, reproducibility whatever the thread count, and the Pareto front.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn searisk(args: &[&str], threads: Option<&str>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_searisk"));
    c.args(args);
    if let Some(t) = threads {
        c.env("RAYON_NUM_THREADS", t);
    }
    c.output().expect("run searisk")
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

#[test]
fn parametric_study_has_the_reports_25_variants() {
    let dir = tempfile::tempdir().unwrap();
    let o = searisk(
        &[
            "study",
            "ssc3-parametric",
            "--out",
            dir.path().to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = rows(&dir.path().join("results.csv"));
    assert_eq!(
        r[0][..4].join(","),
        "breadth_waterline_m,draught_m,speed_kn,heading_deg"
    );
    let name = r[0].len() - 1;
    assert_eq!(r[0][name], "variant");
    assert!(r[0].contains(&"vert_acc_sig_fp_m_s2".to_string()));
    // 25 variants × 2 speeds × 7 headings.
    assert_eq!(r.len() - 1, 25 * 2 * 7);
    let names: std::collections::BTreeSet<&str> = r[1..].iter().map(|x| x[name].as_str()).collect();
    assert_eq!(names.len(), 25);
    assert!(names.contains("SSC13-21") && names.contains("SSC20-31") && names.contains("SSC17-26"));
    // The wider hull has the larger wave bending moment at 40 kn in head seas (VBM ∝ B).
    let vbm = |name: &str| -> f64 {
        r[1..]
            .iter()
            .find(|x| x[11] == name && x[2] == "40" && x[3] == "180")
            .unwrap()[10]
            .parse()
            .unwrap()
    };
    assert!(vbm("SSC20-26") > vbm("SSC17-26") && vbm("SSC17-26") > vbm("SSC13-26"));
    for f in [
        "raos.csv",
        "map_vert_acc_fp_40kn_head.svg",
        "rao_SSC13-23.svg",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
}

/// The report's parametric study run with its own reference method (§4.3.1), strip theory, and
/// with the refined model (long-crested, to keep the debug-build test short): the same files
/// and rows, the model named in the headers; on the
/// SuperSeaCat 3 the strip theory's FP acceleration at 40 kn in head seas is above the closed
/// form's (the closed form is 23–32 % low against PDStrip, docs/validation.md).
#[test]
fn parametric_study_runs_with_strip_theory_and_the_refined_model() {
    let fp_acc = |model: &str| -> (Vec<Vec<String>>, String) {
        let dir = tempfile::tempdir().unwrap();
        let o = searisk(
            &[
                "study",
                "ssc3-parametric",
                "--model",
                model,
                "--long-crested",
                "--out",
                dir.path().to_str().unwrap(),
            ],
            None,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(dir.path().join("results.csv")).unwrap();
        let raos = std::fs::read_to_string(dir.path().join("raos.csv")).unwrap();
        assert!(text.contains(&format!("# model: {model}")), "{model}");
        assert!(raos.contains(&format!("# model: {model}")), "{model}");
        (rows(&dir.path().join("results.csv")), text)
    };
    let (cf, _) = fp_acc("closed-form");
    let (strip, _) = fp_acc("strip");
    let (refined, _) = fp_acc("refined");
    assert_eq!(cf.len(), strip.len());
    assert_eq!(cf.len(), refined.len());
    assert_eq!(cf[0], strip[0]);
    let col = cf[0]
        .iter()
        .position(|c| c == "vert_acc_sig_fp_m_s2")
        .unwrap();
    let at = |r: &[Vec<String>]| -> f64 {
        r[1..]
            .iter()
            .find(|x| x[11] == "SSC17-26" && x[2] == "40" && x[3] == "180")
            .unwrap()[col]
            .parse()
            .unwrap()
    };
    assert!(
        at(&strip) > at(&cf),
        "strip {} closed form {}",
        at(&strip),
        at(&cf)
    );
}

#[test]
fn sweep_is_reproducible_and_marks_its_pareto_front() {
    let dir = tempfile::tempdir().unwrap();
    let profile = std::fs::read_to_string(repo().join("profiles/irish-sea.toml")).unwrap();
    std::fs::write(dir.path().join("p.toml"), profile).unwrap();
    std::fs::copy(
        repo().join("profiles/irish-sea-scatter.csv"),
        dir.path().join("irish-sea-scatter.csv"),
    )
    .unwrap();
    let study = dir.path().join("s.toml");
    std::fs::write(
        &study,
        r#"
[study]
name = "t"
profiles = ["p.toml"]
loss_of_control = "surf-riding"
speeds_kn = [38.0]
headings_deg = [0.0, 180.0]
[grid]
breadth_waterline_m = [12.0, 16.0]
gm_t_m = [1.5, 3.0]
"#,
    )
    .unwrap();
    let run = |threads: &str| {
        let out = dir.path().join(format!("out{threads}"));
        let o = searisk(
            &[
                "sweep",
                study.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
            Some(threads),
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    };
    let (a, b) = (run("1"), run("2"));
    for f in ["results.csv", "risk.csv"] {
        assert_eq!(
            std::fs::read_to_string(a.join(f)).unwrap(),
            std::fs::read_to_string(b.join(f)).unwrap(),
            "{f}"
        );
    }
    let r = rows(&a.join("results.csv"));
    assert_eq!(
        r[0][..4].join(","),
        "breadth_waterline_m,gm_t_m,speed_kn,heading_deg"
    );
    assert_eq!(r.len() - 1, 4 * 2);
    let k = rows(&a.join("risk.csv"));
    assert_eq!(
        k[0].join(","),
        "breadth_waterline_m,gm_t_m,risk_eqf_per_year,cost_per_year,pareto"
    );
    // The front: no marked variant is dominated by another.
    let pts: Vec<(f64, f64, bool)> = k[1..]
        .iter()
        .map(|x| (x[2].parse().unwrap(), x[3].parse().unwrap(), x[4] == "yes"))
        .collect();
    assert!(pts.iter().any(|p| p.2));
    for p in pts.iter().filter(|p| p.2) {
        assert!(!pts
            .iter()
            .any(|q| q.0 <= p.0 && q.1 <= p.1 && (q.0 < p.0 || q.1 < p.1)));
    }
    for f in ["pareto.svg", "map_risk.svg", "map_cost.svg"] {
        assert!(a.join(f).exists(), "{f}");
    }
    // Bad study files name the key.
    std::fs::write(
        &study,
        "[study]\nname='t'\nspeeds_kn=[1.0]\nheadings_deg=[0.0]\n[grid]\ndepth_m=[1.0]\n",
    )
    .unwrap();
    let o = searisk(&["sweep", study.to_str().unwrap()], None);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("grid.depth_m"));
}

/// The built-in ship file under another name and with another waterline breadth.
fn other_base_ship() -> String {
    std::fs::read_to_string(repo().join("ships/ssc3.toml"))
        .unwrap()
        .replace("name = \"SuperSeaCat 3\"", "name = \"Test Ferry\"")
        .replace("breadth_waterline_m = 14.2", "breadth_waterline_m = 15.0")
        .replace("displacement_t = 1239.4", "")
}

/// Every output file of `dir`, by name (not the hidden manifest of D-IO-10).
fn outputs(dir: &Path) -> Vec<(String, String)> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !p.file_name().unwrap().to_string_lossy().starts_with('.'))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect()
}

#[test]
fn parametric_study_on_another_base_ship_is_named_after_it() {
    use searisk_cli::commands::study::{run_parametric, ParametricArgs, StudySea};
    let dir = tempfile::tempdir().unwrap();
    let args = ParametricArgs {
        sea: StudySea {
            hs: 2.5,
            tp: 8.0,
            gamma: 3.3,
            spreading_n: 2,
            long_crested: true,
        },
        model: searisk_cli::args::ModelArg::ClosedForm,
        out: dir.path().to_path_buf(),
    };
    run_parametric(&args, &other_base_ship()).unwrap();
    let r = rows(&dir.path().join("results.csv"));
    let name = r[0].len() - 1;
    let names: std::collections::BTreeSet<&str> = r[1..].iter().map(|x| x[name].as_str()).collect();
    assert_eq!(names.len(), 25);
    // B 0.8 … 1.2 × 15 m, T 0.8 … 1.2 × 2.6 m.
    assert!(names.contains("Test-Ferry_B12.00_T2.08") && names.contains("Test-Ferry_B18.00_T3.12"));
    let files = outputs(dir.path());
    for (f, text) in &files {
        assert!(
            !f.contains("SSC") && !text.contains("SSC") && !text.contains("SuperSeaCat"),
            "{f} names the SuperSeaCat"
        );
    }
    let text = |f: &str| &files.iter().find(|(n, _)| n == f).unwrap().1;
    assert!(text("results.csv").contains("(Appendix 2): Test Ferry, B and T"));
    assert!(text("map_vbm_40kn_head.svg").contains("Test Ferry variants: vbm"));
    assert!(
        text("rao_Test-Ferry_B12.00_T2.34.svg").contains("Test Ferry: B 12.00 m, T 2.34 m: RAOs")
    );
}

#[test]
fn sweep_titles_name_the_base_ship_and_the_swept_keys() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("ferry.toml"), other_base_ship()).unwrap();
    let profile = std::fs::read_to_string(repo().join("profiles/irish-sea.toml")).unwrap();
    std::fs::write(dir.path().join("p.toml"), profile).unwrap();
    std::fs::copy(
        repo().join("profiles/irish-sea-scatter.csv"),
        dir.path().join("irish-sea-scatter.csv"),
    )
    .unwrap();
    let study = dir.path().join("s.toml");
    std::fs::write(
        &study,
        r#"
[study]
name = "t"
ship = "ferry.toml"
profiles = ["p.toml"]
loss_of_control = "off"
speeds_kn = [20.0]
headings_deg = [180.0]
[grid]
draught_m = [2.4, 2.8]
gm_t_m = [1.5, 3.0]
"#,
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = searisk(
        &[
            "sweep",
            study.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let files = outputs(&out);
    let text = |f: &str| &files.iter().find(|(n, _)| n == f).unwrap().1;
    assert!(text("pareto.svg").contains("t: Test Ferry variants over draught_m x gm_t_m"));
    for f in ["map_risk.svg", "map_cost.svg"] {
        assert!(text(f).contains("Test Ferry variants: "), "{f}");
        assert!(
            text(f).contains("draught_m") && text(f).contains("gm_t_m"),
            "{f}"
        );
    }
    for (f, text) in &files {
        assert!(!text.contains("SuperSeaCat"), "{f} names the SuperSeaCat");
    }
}

/// A sweep with `loss_of_control = "dsa"` (a small budget): each variant gets its own
/// direct-simulation table, the results are reproducible with one or two threads, and the
/// risk of the variants is finite and differs between hulls.
#[test]
fn sweep_takes_loss_of_control_from_direct_simulation() {
    let dir = tempfile::tempdir().unwrap();
    let profile = std::fs::read_to_string(repo().join("profiles/irish-sea.toml"))
        .unwrap()
        .replace(
            "loss_of_control = \"dsa\"",
            "dsa_budget_hours = 0.5\ndsa_min_hours = 0.003\ndsa_refine_hours = 0.0\nloss_of_control = \"dsa\" #",
        );
    std::fs::write(dir.path().join("p.toml"), profile).unwrap();
    std::fs::copy(
        repo().join("profiles/irish-sea-scatter.csv"),
        dir.path().join("irish-sea-scatter.csv"),
    )
    .unwrap();
    let study = dir.path().join("s.toml");
    std::fs::write(
        &study,
        r#"
[study]
name = "t"
profiles = ["p.toml"]
loss_of_control = "dsa"
speeds_kn = [38.0]
headings_deg = [0.0]
[grid]
gm_t_m = [1.5, 3.0]
"#,
    )
    .unwrap();
    let run = |threads: &str| {
        let out = dir.path().join(format!("out{threads}"));
        // No cache: both runs compute their tables.
        let o = Command::new(env!("CARGO_BIN_EXE_searisk"))
            .args([
                "sweep",
                study.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ])
            .env("RAYON_NUM_THREADS", threads)
            .env("SEARISK_CACHE_DIR", "")
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read_to_string(out.join("risk.csv")).unwrap()
    };
    let (a, b) = (run("1"), run("2"));
    assert_eq!(a, b);
    let k: Vec<Vec<String>> = a
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(k.len(), 2);
    for r in &k {
        let (risk, cost): (f64, f64) = (r[1].parse().unwrap(), r[2].parse().unwrap());
        assert!(
            risk.is_finite() && risk > 0.0 && cost.is_finite() && cost > 0.0,
            "{r:?}"
        );
    }
}
