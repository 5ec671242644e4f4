//! End-to-end tests of `searisk risk` and `searisk scatter`: fixed keys and columns, files, and
//! bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn searisk(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_searisk"))
        .args(args)
        .output()
        .expect("run searisk")
}

fn out(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The example profile with the quick loss-of-control model, written to `dir`.
fn quick_profile(dir: &Path) -> String {
    let text = std::fs::read_to_string(repo().join("profiles/irish-sea.toml")).unwrap();
    let p = dir.join("profile.toml");
    std::fs::write(
        &p,
        text.replace(
            "loss_of_control = \"dsa\"",
            "loss_of_control = \"surf-riding\" #",
        ),
    )
    .unwrap();
    std::fs::copy(
        repo().join("profiles/irish-sea-scatter.csv"),
        dir.join("irish-sea-scatter.csv"),
    )
    .unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn risk_json_has_events_and_costs_and_files_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let profile = quick_profile(dir.path());
    let o = searisk(&["risk", "--profile", &profile, "--format", "json"]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let j: serde_json::Value = serde_json::from_str(&s).unwrap();
    let events = j["events"].as_array().unwrap();
    assert!(events.len() >= 5);
    for ev in events {
        for k in ["name", "hazard", "per_hour", "per_year"] {
            assert!(!ev[k].is_null(), "{k} in {ev}");
        }
        let (h, y) = (
            ev["per_hour"].as_f64().unwrap(),
            ev["per_year"].as_f64().unwrap(),
        );
        assert!(
            h >= 0.0 && (y - 2400.0 * h).abs() <= 1e-6 * y.max(1e-12),
            "{ev}"
        );
    }
    let names: Vec<&str> = events.iter().map(|e| e["name"].as_str().unwrap()).collect();
    for n in [
        "slamming@FP",
        "green_water@FP",
        "vbm_exceedance",
        "surf_riding",
    ] {
        assert!(names.contains(&n), "{n} in {names:?}");
    }
    let hazards: Vec<&str> = events
        .iter()
        .map(|e| e["hazard"].as_str().unwrap())
        .collect();
    for h in [
        "injury and disorientation",
        "structural failure",
        "loss of control",
    ] {
        assert!(hazards.contains(&h), "{h}");
    }
    let c = &j["costs"];
    let parts = [
        "events_per_year",
        "delay_per_year",
        "cancellations_per_year",
        "fuel_per_year",
        "building_per_year",
    ]
    .iter()
    .map(|k| c[*k].as_f64().unwrap())
    .sum::<f64>();
    let total = c["total_per_year"].as_f64().unwrap();
    assert!((total - parts).abs() < 1e-6 * total.abs());
    assert!(j["vbm"]["design_1e-8_n_m"].as_f64().unwrap() > 0.0);
    // Table output with files.
    let outdir = dir.path().join("out");
    let o = searisk(&[
        "risk",
        "--profile",
        &profile,
        "--out",
        outdir.to_str().unwrap(),
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    assert!(s.contains("expected cost per year"), "{s}");
    for f in [
        "risk.csv",
        "costs.csv",
        "vbm_long_term.csv",
        "risk_matrix.svg",
    ] {
        assert!(outdir.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(outdir.join("risk.csv")).unwrap();
    assert!(csv.lines().any(|l| {
        l == "event,hazard,per_hour,per_year,severity,fi,si,ri,band,risk_eqf_per_year,cost_per_year"
    }));
}

#[test]
fn risk_refuses_bad_profiles_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let profile = quick_profile(dir.path());
    let text = std::fs::read_to_string(&profile).unwrap();
    for (from, to, key) in [
        (
            "policy = \"imo-guidance\"",
            "policy = \"slow\"",
            "profile.policy",
        ),
        (
            "hours_per_year = 1200.0",
            "hours_per_year = 9000.0",
            "hours_per_year",
        ),
        (
            "scatter = \"irish-sea-scatter.csv\"",
            "scatter = \"builtin:nowhere\"",
            "nowhere",
        ),
        (
            "scatter = \"irish-sea-scatter.csv\"",
            "scatter = \"missing.csv\"",
            "missing.csv",
        ),
    ] {
        let p = dir.path().join("bad.toml");
        std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
        let o = searisk(&["risk", "--profile", p.to_str().unwrap()]);
        let (_, e) = out(&o);
        assert!(!o.status.success() && e.contains(key), "{key}: {e}");
    }
}

#[test]
fn scatter_prints_the_builtin_climate_summing_to_one() {
    let o = searisk(&[
        "scatter",
        "--builtin",
        "dnv-north-atlantic",
        "--format",
        "csv",
    ]);
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    let rows: Vec<&str> = s.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "hs_m,tz_s,probability");
    let total: f64 = rows[1..]
        .iter()
        .map(|l| l.split(',').nth(2).unwrap().parse::<f64>().unwrap())
        .sum();
    assert!((total - 1.0).abs() < 1e-4, "{total}");
    // The IACS Rec. 34 North Atlantic table: its 197 non-zero cells, the commonest H_s 1.5 m,
    // T_z 7.5 s, with 7738.0 of 100 000 occurrences.
    for format in [None, Some("csv")] {
        let mut args = vec!["scatter", "--builtin", "iacs-north-atlantic"];
        args.extend(format.iter().flat_map(|f| ["--format", *f]));
        let o = searisk(&args);
        let (s, e) = out(&o);
        assert!(o.status.success(), "{e}");
        assert!(s.contains("IACS Rec. 34"), "{s}");
        let rows: Vec<Vec<&str>> = s
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(|l| l.split(',').collect())
            .collect();
        assert_eq!(rows[0], ["hs_m", "tz_s", "probability"]);
        assert_eq!(rows.len(), 1 + 197);
        let p: Vec<f64> = rows[1..].iter().map(|r| r[2].parse().unwrap()).collect();
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-4);
        let top = rows[1..]
            .iter()
            .max_by(|a, b| {
                a[2].parse::<f64>()
                    .unwrap()
                    .total_cmp(&b[2].parse().unwrap())
            })
            .unwrap();
        assert_eq!((top[0], top[1]), ("1.5", "7.5"));
        // 7738.0 of 100 000 (CSV numbers carry every digit of the f64).
        assert!(
            (top[2].parse::<f64>().unwrap() - 0.07738).abs() < 1e-12,
            "{}",
            top[2]
        );
    }
    // An unknown name is a usage error listing the built-in diagrams.
    let o = searisk(&["scatter", "--builtin", "nowhere"]);
    let (_, e) = out(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(e.contains("iacs-north-atlantic, dnv-north-atlantic"), "{e}");
}

#[test]
fn risk_runs_a_profile_on_the_iacs_table() {
    let dir = tempfile::tempdir().unwrap();
    let profile = quick_profile(dir.path());
    let text = std::fs::read_to_string(&profile).unwrap();
    let p = dir.path().join("iacs.toml");
    std::fs::write(
        &p,
        text.replace(
            "scatter = \"irish-sea-scatter.csv\"",
            "scatter = \"builtin:iacs-north-atlantic\"",
        ),
    )
    .unwrap();
    let delay = |profile: &str| {
        let o = searisk(&["risk", "--profile", profile, "--format", "json"]);
        let (s, e) = out(&o);
        assert!(o.status.success(), "{e}");
        let j: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert!(j["events"].as_array().unwrap().len() >= 5);
        j["costs"]["delay_per_year"].as_f64().unwrap()
    };
    // The open North Atlantic costs more time to speed reduction than the Irish Sea.
    let (ocean, irish) = (delay(p.to_str().unwrap()), delay(&profile));
    assert!(ocean > irish && irish > 0.0, "{ocean} vs {irish}");
}

/// `loss_of_control = "dsa"` with a small budget: every loss-of-control event carries its
/// 95 % interval and extrapolated estimate, the second run takes the cached table (the same
/// output, no simulation), and `--refresh-cache` recomputes it to the same numbers (seeded).
#[test]
fn risk_with_direct_simulation_carries_intervals_and_caches_its_table() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(repo().join("profiles/irish-sea.toml")).unwrap();
    assert!(
        text.contains("loss_of_control = \"dsa\""),
        "the example profile uses dsa"
    );
    let p = dir.path().join("profile.toml");
    std::fs::write(
        &p,
        text.replace(
            "loss_of_control = \"dsa\"",
            "dsa_budget_hours = 1.0\ndsa_min_hours = 0.004\ndsa_refine_hours = 0.5\nloss_of_control = \"dsa\" #",
        ),
    )
    .unwrap();
    std::fs::copy(
        repo().join("profiles/irish-sea-scatter.csv"),
        dir.path().join("irish-sea-scatter.csv"),
    )
    .unwrap();
    let cache = dir.path().join("cache");
    let run = |extra: &[&str]| {
        let mut args = vec!["risk", "--profile", p.to_str().unwrap(), "--format", "json"];
        args.extend_from_slice(extra);
        let o = Command::new(env!("CARGO_BIN_EXE_searisk"))
            .args(&args)
            .env("SEARISK_CACHE_DIR", &cache)
            .output()
            .unwrap();
        let (s, e) = out(&o);
        assert!(o.status.success(), "{e}");
        s
    };
    let first = run(&[]);
    let j: serde_json::Value = serde_json::from_str(&first).unwrap();
    let events = j["events"].as_array().unwrap();
    for name in ["surf_riding", "broaching", "stability_failure", "capsize"] {
        let e = events.iter().find(|e| e["name"] == name).expect(name);
        let method = e["method"].as_str().expect("method");
        assert!(method == "direct" || method == "split-time", "{e}");
        let ci = e["ci95_per_year"].as_array().expect("ci95_per_year");
        let (lo, hi, y) = (
            ci[0].as_f64().unwrap(),
            ci[1].as_f64().unwrap(),
            e["per_year"].as_f64().unwrap(),
        );
        assert!(lo <= y && y <= hi && hi > 0.0, "{e}");
        assert!(e["extrapolated_per_year"].as_f64().unwrap() >= 0.0);
    }
    // Other events carry no interval.
    let slam = events.iter().find(|e| e["name"] == "slamming@FP").unwrap();
    assert!(slam.get("ci95_per_year").is_none());
    let files: Vec<_> = std::fs::read_dir(&cache)
        .unwrap()
        .map(|f| f.unwrap().path())
        .collect();
    assert_eq!(files.len(), 1, "one cached table");
    // The second run reads the table: a count changed in the cached file (its fingerprint
    // kept) shows in the output; `--refresh-cache` recomputes the seeded original.
    let mut cached: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    let entry = &mut cached["value"]["entries"][0];
    entry["counts"][0] = serde_json::json!(entry["counts"][0].as_u64().unwrap() + 1000);
    std::fs::write(&files[0], serde_json::to_string(&cached).unwrap()).unwrap();
    let surf = |text: &str| -> f64 {
        let j: serde_json::Value = serde_json::from_str(text).unwrap();
        j["events"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["name"] == "surf_riding")
            .unwrap()["per_year"]
            .as_f64()
            .unwrap()
    };
    let from_cache = run(&[]);
    assert!(
        surf(&from_cache) > surf(&first) + 1.0,
        "the cached table was read"
    );
    assert_eq!(run(&["--refresh-cache"]), first);
    assert_eq!(run(&[]), first, "the refreshed table was cached");
    // Issue 25, D14: the cache is input too. A poisoned table (simulated hours 0) is refused
    // with a note and recomputed, not read as "none seen".
    let mut cached: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    for e in cached["value"]["entries"].as_array_mut().unwrap() {
        e["simulated_hours"] = serde_json::json!(0.0);
    }
    std::fs::write(&files[0], serde_json::to_string(&cached).unwrap()).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_searisk"))
        .args(["risk", "--profile", p.to_str().unwrap(), "--format", "json"])
        .env("SEARISK_CACHE_DIR", &cache)
        .output()
        .unwrap();
    let (s, e) = out(&o);
    assert!(o.status.success(), "{e}");
    assert!(
        e.contains("cached loss-of-control table refused") && e.contains("simulated_hours"),
        "{e}"
    );
    assert_eq!(s, first, "recomputed");
}
