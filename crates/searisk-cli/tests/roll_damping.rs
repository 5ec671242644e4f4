//! `searisk roll-damping`: Ikeda's components as fractions of critical (docs/roll-damping.md,
//! docs/decisions.md#d-ro-12).

mod common;
use common::{assert_bad_input, repo, searisk, stdout};

const KEYS: [&str; 5] = ["friction", "eddy", "lift", "wave", "bilge_keel"];

/// A copy of ships/ssc3.toml with `roll` appended as its `[roll]` table.
fn ship_file(dir: &tempfile::TempDir, roll: &str) -> String {
    let text = std::fs::read_to_string(repo("ships/ssc3.toml")).unwrap();
    let p = dir.path().join("ship.toml");
    std::fs::write(&p, format!("{text}\n[roll]\n{roll}\n")).unwrap();
    p.to_string_lossy().into_owned()
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = searisk(args);
    assert!(o.status.success(), "{}", common::stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn json_has_the_components_and_their_sum() {
    let dir = tempfile::tempdir().unwrap();
    let f = ship_file(
        &dir,
        "bilge_keel_length_m = 30.0\nbilge_keel_breadth_m = 0.4",
    );
    let mut lift = Vec::new();
    for kn in ["0", "20", "38"] {
        let j = json(&[
            "roll-damping",
            "--ship",
            &f,
            "--speed-kn",
            kn,
            "--format",
            "json",
        ]);
        let sum: f64 = KEYS.iter().map(|k| j[k].as_f64().unwrap()).sum();
        let total = j["total"].as_f64().unwrap();
        assert!((total - sum).abs() < 1e-12, "{total} vs {sum}");
        assert!(KEYS.iter().all(|k| j[k].as_f64().unwrap() >= 0.0));
        assert_eq!(j["method"], "ikeda");
        assert!(j["bilge_keel"].as_f64().unwrap() > 0.0);
        for k in [
            "omega_rad_s",
            "natural_period_s",
            "amplitude_deg",
            "speed_kn",
        ] {
            assert!(j[k].as_f64().unwrap() >= 0.0, "{k}");
        }
        assert!(j["warnings"].is_array());
        assert!(j["dimensional"]["eddy"]["quadratic_n_m_s2"]
            .as_f64()
            .is_some());
        lift.push(j["lift"].as_f64().unwrap());
    }
    assert!(
        lift[0] == 0.0 && lift[1] > 0.0 && lift[2] > lift[1],
        "{lift:?}"
    );
    // The amplitude option is used.
    let j = json(&[
        "roll-damping",
        "--ship",
        &f,
        "--speed-kn",
        "0",
        "--roll-amplitude-deg",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(j["amplitude_deg"].as_f64().unwrap(), 5.0);
}

#[test]
fn without_a_hull_it_is_kawahara() {
    let text = std::fs::read_to_string(repo("ships/ssc3.toml")).unwrap();
    let text: String = text
        .lines()
        .filter(|l| !l.starts_with("[hull]") && !l.starts_with("generator"))
        .collect::<Vec<_>>()
        .join("\n")
        .replace("kg_m = 6.5", "kg_m = 6.5\ngm_t_m = 5.3");
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("nohull.toml");
    std::fs::write(&p, text).unwrap();
    let j = json(&[
        "roll-damping",
        "--ship",
        &p.to_string_lossy(),
        "--speed-kn",
        "20",
        "--format",
        "json",
    ]);
    assert_eq!(j["method"], "kawahara");
    let w = j["warnings"].to_string();
    assert!(
        w.contains("estimated") && w.contains("outside Kawahara's"),
        "{w}"
    );
}

#[test]
fn the_table_prints() {
    let o = searisk(&[
        "roll-damping",
        "--ship",
        &repo("ships/ssc3.toml"),
        "--speed-kn",
        "20",
    ]);
    assert!(o.status.success());
    let out = stdout(&o);
    for w in [
        "fraction_of_critical",
        "friction",
        "bilge_keel",
        "total",
        "Ikeda",
    ] {
        assert!(out.contains(w), "`{w}` not in:\n{out}");
    }
}

#[test]
fn bad_inputs_exit_1_naming_the_key() {
    let ssc3 = repo("ships/ssc3.toml");
    let o = searisk(&["roll-damping", "--ship", &ssc3, "--speed-kn", "60"]);
    assert_bad_input(&o, &["--speed-kn"]);
    let o = searisk(&[
        "roll-damping",
        "--ship",
        &ssc3,
        "--speed-kn",
        "10",
        "--roll-amplitude-deg",
        "0",
    ]);
    assert_bad_input(&o, &["--roll-amplitude-deg"]);
    let dir = tempfile::tempdir().unwrap();
    for (roll, key) in [
        ("bilge_keel_length_m = 30.0", "roll.bilge_keel_breadth_m"),
        (
            "bilge_keel_length_m = 100.0\nbilge_keel_breadth_m = 0.4",
            "roll.bilge_keel_length_m",
        ),
        (
            "bilge_keel_length_m = 30.0\nbilge_keel_breadth_m = 0",
            "roll.bilge_keel_breadth_m",
        ),
        (
            "damping = \"ikeda\"\ndamping_fraction = 0.1",
            "roll.damping_fraction",
        ),
        ("ikeda_amplitude_deg = -3", "roll.ikeda_amplitude_deg"),
    ] {
        let f = ship_file(&dir, roll);
        let o = searisk(&["roll-damping", "--ship", &f, "--speed-kn", "10"]);
        assert_bad_input(&o, &[key]);
    }
}

#[test]
fn ikeda_mode_reaches_the_model_headers() {
    let dir = tempfile::tempdir().unwrap();
    let f = ship_file(&dir, "damping = \"ikeda\"");
    let o = searisk(&[
        "rao",
        "--ship",
        &f,
        "--speed-kn",
        "20",
        "--heading-deg",
        "90",
    ]);
    assert!(o.status.success(), "{}", common::stderr(&o));
    assert!(stdout(&o).contains("viscous damping by ikeda"));
}

#[test]
fn with_the_strip_model_the_wave_part_is_the_strips_own() {
    let ssc3 = common::repo("ships/ssc3.toml");
    let closed = json(&[
        "roll-damping",
        "--ship",
        &ssc3,
        "--speed-kn",
        "0",
        "--format",
        "json",
    ]);
    let strip = json(&[
        "roll-damping",
        "--ship",
        &ssc3,
        "--speed-kn",
        "0",
        "--model",
        "strip",
        "--format",
        "json",
    ]);
    let (wc, ws) = (
        closed["wave"].as_f64().unwrap(),
        strip["wave"].as_f64().unwrap(),
    );
    // Both are potential roll damping of the same hull at ω_φ: the same order, not the same value.
    assert!(
        ws > 0.0 && (ws / wc - 1.0).abs() < 0.5 && ws != wc,
        "{ws} vs {wc}"
    );
    assert!(strip["wave_source"]
        .as_str()
        .unwrap()
        .starts_with("strip theory"));
    let sum: f64 = ["friction", "eddy", "lift", "wave", "bilge_keel"]
        .iter()
        .map(|k| strip[k].as_f64().unwrap())
        .sum();
    assert!((sum - strip["total"].as_f64().unwrap()).abs() < 1e-12);
    // Issue 26, defect 3: Ikeda's wave speed factor is not stacked on the strips' damping,
    // which carries the speed in its own equations: the same wave part at 38 kn, with Ikeda's
    // speed-corrected value reported apart.
    let fast = json(&[
        "roll-damping",
        "--ship",
        &ssc3,
        "--speed-kn",
        "38",
        "--model",
        "strip",
        "--format",
        "json",
    ]);
    assert_eq!(fast["wave"].as_f64().unwrap(), ws);
    let critical = fast["critical_damping_n_m_s"].as_f64().unwrap();
    assert!(fast["method_wave_n_m_s"].as_f64().unwrap() / critical > 1.5 * ws);
}
