//! Closed sets of words on the command line are clap value enums (issue 11, item 1): an unknown
//! word is a usage error (exit 2) that names the allowed values, before any file is read.

use std::process::{Command, Output};

fn searisk(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_searisk"))
        .args(args)
        .output()
        .expect("run searisk")
}

/// Runs `args`, expects exit 2 and a message naming `option`, the bad word and every allowed
/// value in `allowed`.
fn refused(args: &[&str], option: &str, allowed: &[&str]) {
    let o = searisk(args);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
    let bad = args[args.iter().position(|a| *a == option).unwrap() + 1];
    assert!(
        e.contains(option) && e.contains(&format!("'{bad}'")),
        "{args:?}: {e}"
    );
    for a in allowed {
        assert!(e.contains(a), "{args:?}: `{a}` not named in {e}");
    }
}

#[test]
fn analyze_window() {
    refused(
        &["analyze", "trial.csv", "--window", "kaiser"],
        "--window",
        &["[possible values: flattop, hann, boxcar]"],
    );
}

#[test]
fn rao_from_records_window() {
    refused(
        &[
            "rao-from-records",
            "trial.csv",
            "--wave",
            "wave",
            "--response",
            "heave",
            "--window",
            "Hann",
        ],
        "--window",
        &["[possible values: flattop, hann, boxcar]"],
    );
}

#[test]
fn comfort_weighting() {
    refused(
        &["comfort", "trial.csv", "--weighting", "wz"],
        "--weighting",
        &["[possible values: wf, wk, wd, wc, we, wb]"],
    );
}

#[test]
fn comfort_weighting_keeps_ignoring_case() {
    // `WF` was accepted before the value enum (the library's parser ignores case): it still
    // is, so the run gets as far as reading the (missing) record.
    let o = searisk(&["comfort", "missing.csv", "--weighting", "WF"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("missing.csv"), "{e}");
}

#[test]
fn comfort_domain() {
    refused(
        &["comfort", "trial.csv", "--domain", "space"],
        "--domain",
        &["[possible values: frequency, time]"],
    );
}

#[test]
fn comfort_bands() {
    refused(
        &["comfort", "trial.csv", "--bands", "third_octave"],
        "--bands",
        &["[possible values: octave, third-octave]"],
    );
}

#[test]
fn broach_model() {
    for command in ["broach", "broach-map"] {
        refused(
            &[command, "--model", "6dof"],
            "--model",
            &["[possible values: 4dof, roll-yaw]"],
        );
    }
}

#[test]
fn broach_phase() {
    // `--phase` takes `critical`, `advance` or a number of wave lengths: not a pure value enum,
    // but a bad word is refused the same way, with the three forms named.
    for command in ["broach", "broach-map"] {
        for bad in ["sideways", "nan", "inf"] {
            refused(
                &[command, "--phase", bad],
                "--phase",
                &["critical", "advance", "a number of wave lengths"],
            );
        }
    }
}

#[test]
fn scatter_builtin() {
    refused(
        &["scatter", "--builtin", "nowhere"],
        "--builtin",
        &["[possible values: iacs-north-atlantic, dnv-north-atlantic]"],
    );
}

#[test]
fn phase_keeps_its_three_forms() {
    use searisk_cli::commands::broach::PhaseRule;
    assert_eq!("critical".parse(), Ok(PhaseRule::Critical));
    assert_eq!("advance".parse(), Ok(PhaseRule::Advance));
    assert_eq!("0.25".parse(), Ok(PhaseRule::Hold(0.25)));
    assert_eq!("-1e-1".parse(), Ok(PhaseRule::Hold(-0.1)));
    assert!("Critical".parse::<PhaseRule>().is_err());
}
