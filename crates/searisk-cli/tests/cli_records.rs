//! End-to-end tests of the record commands on a synthetic trial record.

use std::path::Path;
use std::process::{Command, Output};

fn searisk(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_searisk"))
        .args(args)
        .output()
        .expect("run searisk")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn rows(s: &str) -> Vec<Vec<String>> {
    s.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

/// A 30-minute, 5 Hz record of the built-in ship at 20 kn in bow seas (Hs 2.5 m, Tp 9 s).
fn record(dir: &Path) -> String {
    let p = dir.join("trial.csv");
    let o = searisk(&[
        "simulate-record",
        "--speed-kn",
        "20",
        "--heading-deg",
        "150",
        "--hs",
        "2.5",
        "--tp",
        "9",
        "--duration-s",
        "1800",
        "--fs",
        "5",
        "--seed",
        "3",
        "--out",
        p.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    p.to_string_lossy().into_owned()
}

#[test]
fn analyze_writes_scipy_style_spectra_and_statistics() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path());
    let out = dir.path().join("an");
    let o = searisk(&[
        "analyze",
        &rec,
        "--channel",
        "wave",
        "--channel",
        "pitch",
        "--window",
        "flattop",
        "--nperseg",
        "512",
        "--out",
        out.to_str().unwrap(),
        "--format",
        "csv",
    ]);
    let (s, e) = text(&o);
    assert!(o.status.success(), "{e}");
    let st = rows(&s);
    assert_eq!(
        st[0].join(","),
        "channel,mean,std,hm0,h13,tz_s,max,min,unit"
    );
    assert_eq!(st.len(), 3);
    let hm0: f64 = st[1][3].parse().unwrap();
    assert!((hm0 / 2.5 - 1.0).abs() < 0.15, "wave Hm0 {hm0}");
    assert_eq!(st[2][8], "rad");
    let psd = std::fs::read_to_string(out.join("psd.csv")).unwrap();
    let p = rows(&psd);
    assert_eq!(p[0].join(","), "frequency_hz,channel,psd,unit");
    // 257 frequencies per channel (nperseg 512, one-sided).
    assert_eq!(p.len(), 1 + 2 * 257);
    assert!(p.iter().any(|r| r[1] == "pitch" && r[3] == "rad2/Hz"));
    assert!(std::fs::read_to_string(out.join("psd.svg"))
        .unwrap()
        .starts_with("<svg"));
    let ex = rows(&std::fs::read_to_string(out.join("extremes.csv")).unwrap());
    assert_eq!(
        ex[0].join(","),
        "channel,waves,crest_max,crest_mpm_rayleigh,exceed_2std_observed,exceed_2std_rayleigh,unit"
    );
    // Events above a level given in the channel's written unit (pitch in deg).
    let o = searisk(&[
        "analyze",
        &rec,
        "--channel",
        "pitch",
        "--threshold",
        "pitch:1.0",
        "--threshold",
        "wave:1.0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    let ev = rows(&std::fs::read_to_string(out.join("events.csv")).unwrap());
    assert_eq!(
        ev[0].join(","),
        "channel,level,upcrossings,peaks_over,rate_per_hour,unit"
    );
    let level: f64 = ev[1][1].parse().unwrap();
    assert!((level / 1f64.to_radians() - 1.0).abs() < 1e-5, "{ev:?}");
    let n: f64 = ev[2][2].parse().unwrap();
    let rate: f64 = ev[2][4].parse().unwrap();
    assert!(n > 0.0 && (rate - n / 0.5).abs() < 1e-6, "{ev:?}");
    // Bad input names the problem.
    let e = text(&searisk(&["analyze", &rec, "--window", "kaiser"])).1;
    assert!(e.contains("kaiser"), "{e}");
    let e = text(&searisk(&["analyze", &rec, "--channel", "sway"])).1;
    assert!(e.contains("no channel `sway`"), "{e}");
}

#[test]
fn rao_from_records_recovers_the_heave_transfer_function() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path());
    let o = searisk(&[
        "rao-from-records",
        &rec,
        "--wave",
        "wave",
        "--response",
        "heave",
        "--nperseg",
        "512",
        "--format",
        "csv",
    ]);
    let (s, e) = text(&o);
    assert!(o.status.success(), "{e}");
    let r = rows(&s);
    assert_eq!(r[0].join(","), "frequency_hz,amplitude,phase_deg,coherence");
    // The synthetic record is linear and noise-free: coherence near 1 where the sea has energy.
    let strong: Vec<&Vec<String>> = r[1..]
        .iter()
        .filter(|x| {
            let f: f64 = x[0].parse().unwrap();
            (0.12..0.2).contains(&f)
        })
        .collect();
    assert!(!strong.is_empty());
    for x in strong {
        let c: f64 = x[3].parse().unwrap();
        assert!(c > 0.9, "{x:?}");
    }
}

#[test]
fn estimate_sea_and_compare_against_the_known_sea() {
    let dir = tempfile::tempdir().unwrap();
    let rec = record(dir.path());
    let o = searisk(&[
        "estimate-sea",
        &rec,
        "--speed-kn",
        "20",
        "--heading-deg",
        "150",
        "--format",
        "json",
    ]);
    let (s, e) = text(&o);
    assert!(o.status.success(), "{e}");
    let j: serde_json::Value = serde_json::from_str(&s).unwrap();
    let (hs, tp, h) = (
        j["hs_m"].as_f64().unwrap(),
        j["tp_s"].as_f64().unwrap(),
        j["heading_deg"].as_f64().unwrap(),
    );
    assert!(
        (hs / 2.5 - 1.0).abs() < 0.1 && (tp / 9.0 - 1.0).abs() < 0.1 && (h - 150.0).abs() < 15.0,
        "{s}"
    );
    // The port-side log puts the estimate on the port side.
    let o = searisk(&[
        "estimate-sea",
        &rec,
        "--speed-kn",
        "20",
        "--heading-deg",
        "210",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&text(&o).0).unwrap();
    assert!((j["heading_deg"].as_f64().unwrap() - 210.0).abs() < 15.0);
    // compare with the true sea: every significant value within 15 %.
    let out = dir.path().join("cmp");
    let o = searisk(&[
        "compare",
        &rec,
        "--speed-kn",
        "20",
        "--heading-deg",
        "150",
        "--hs",
        "2.5",
        "--tp",
        "9",
        "--out",
        out.to_str().unwrap(),
        "--format",
        "csv",
    ]);
    let (s, e) = text(&o);
    assert!(o.status.success(), "{e}");
    let r = rows(&s);
    assert_eq!(
        r[0].join(","),
        "channel,quantity,point,measured_std,predicted_std,ratio,measured_max,predicted_mpm,unit"
    );
    assert_eq!(r.len(), 1 + 8, "header and eight response channels");
    for x in &r[1..] {
        let ratio: f64 = x[5].parse().unwrap();
        assert!((ratio - 1.0).abs() < 0.15, "{x:?}");
        // The observed largest within ±40 % of the most probable largest (its scatter is wide).
        let (mx, mpm): (f64, f64) = (x[6].parse().unwrap(), x[7].parse().unwrap());
        assert!((mx / mpm - 1.0).abs() < 0.4, "{x:?}");
    }
    assert!(out.join("comparison.svg").exists() && out.join("comparison.csv").exists());
    // Transfer functions against the wave channel where the coherence is high, and the keel
    // emergence rate at the FP (relative motion above its local draught) against the prediction.
    let rao = rows(&std::fs::read_to_string(out.join("rao_comparison.csv")).unwrap());
    let mut checked = 0;
    for x in &rao[1..] {
        let (f, m, p, c): (f64, f64, f64, f64) = (
            x[1].parse().unwrap(),
            x[3].parse().unwrap(),
            x[4].parse().unwrap(),
            x[5].parse().unwrap(),
        );
        // Where the sea has energy (encounter 0.1–0.5 Hz); beyond, the estimate rests on leakage.
        if c > 0.95 && p > 0.0 && (0.1..0.5).contains(&f) {
            assert!((m / p - 1.0).abs() < 0.15, "{x:?}");
            checked += 1;
        }
    }
    assert!(checked > 20, "{checked}");
    let ev = rows(&std::fs::read_to_string(out.join("events_comparison.csv")).unwrap());
    let em = ev.iter().find(|x| x[1] == "keel_emergence").unwrap();
    let (m, p): (f64, f64) = (em[3].parse().unwrap(), em[4].parse().unwrap());
    assert!(p > 0.0 && (m / p - 1.0).abs() < 0.25, "{em:?}");
    // A record without response channels is refused with the names it would accept.
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "time_s,sway[m]\n0,0\n0.1,1\n0.2,0\n0.3,1\n0.4,0\n0.5,1\n0.6,0\n0.7,1\n0.8,0\n",
    )
    .unwrap();
    let e = text(&searisk(&[
        "estimate-sea",
        bad.to_str().unwrap(),
        "--speed-kn",
        "20",
        "--heading-deg",
        "150",
    ]))
    .1;
    assert!(e.contains("vertical_acceleration_<POINT>"), "{e}");
}

#[test]
fn regular_wave_runs_are_fitted_and_referred_to_amidships() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("regular.csv");
    // 0.2 Hz, wave 1.2 m, heave 0.9 m lagging 40°.
    let mut s = String::from("time_s,wave[cm],heave[m]\n");
    for i in 0..6000 {
        let t = i as f64 / 20.0;
        let ph = 2.0 * std::f64::consts::PI * 0.2 * t + 0.3;
        s += &format!(
            "{t},{},{}\n",
            120.0 * ph.cos(),
            0.9 * (ph - 40f64.to_radians()).cos()
        );
    }
    std::fs::write(&p, s).unwrap();
    let base = [
        "rao-from-records",
        p.to_str().unwrap(),
        "--wave",
        "wave",
        "--response",
        "heave",
        "--regular",
        "--format",
        "csv",
    ];
    let o = searisk(&base);
    let (out, e) = text(&o);
    assert!(o.status.success(), "{e}");
    let r = rows(&out);
    assert_eq!(r.len(), 2);
    let (f, a, ph, c): (f64, f64, f64, f64) = (
        r[1][0].parse().unwrap(),
        r[1][1].parse().unwrap(),
        r[1][2].parse().unwrap(),
        r[1][3].parse().unwrap(),
    );
    assert!(
        (f - 0.2).abs() < 1e-4 && (a - 0.75).abs() < 1e-4 && (ph + 40.0).abs() < 0.2 && c > 0.999,
        "{r:?}"
    );
    // A probe 30 m forward in head seas at 0 kn: the wave there leads the wave at amidships by
    // k·30 m, so against the amidships wave the response lags 40° − k·30 m.
    let o = searisk(
        &[
            &base[..],
            &[
                "--probe-x-m",
                "30",
                "--speed-kn",
                "0",
                "--heading-deg",
                "180",
            ],
        ]
        .concat(),
    );
    let r = rows(&text(&o).0);
    let shifted: f64 = r[1][2].parse().unwrap();
    let k = (2.0 * std::f64::consts::PI * 0.2f64).powi(2) / 9.81;
    let expect = -40.0 + (k * 30.0).to_degrees();
    let d = (shifted - expect + 180.0).rem_euclid(360.0) - 180.0;
    assert!(d.abs() < 0.3, "{shifted} vs {expect}");
}
