//! Regression tests of issue 25's black-box campaign (round two), one per defect class D1–D15,
//! each building its own input. See docs/decisions.md for the bounds they check.

mod common;

use common::{searisk, stderr};

/// `simulate-record` at 20 kn in head seas (H_s 2 m, T_p 8 s) into `out`, with `extra` options.
fn simulate_record(out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let out = out.to_str().unwrap();
    let mut args = vec![
        "simulate-record",
        "--speed-kn",
        "20",
        "--heading-deg",
        "180",
        "--hs",
        "2",
        "--tp",
        "8",
        "--out",
        out,
    ];
    args.extend_from_slice(extra);
    searisk(&args)
}

/// D1: the temporary output name was `.<name>.tmp<PID>` opened with `File::create`, so a link
/// planted under the next process ids was written through. Now the temporary is created
/// exclusively under an unpredictable name, and a link at the target itself is replaced.
#[test]
fn d1_planted_links_are_never_written_through() {
    let dir = tempfile::tempdir().unwrap();
    let victim = dir.path().join("victim.txt");
    std::fs::write(&victim, "VICTIM").unwrap();
    let out = dir.path().join("d1");
    std::fs::create_dir(&out).unwrap();
    let next: u32 = std::fs::read_to_string("/proc/sys/kernel/ns_last_pid")
        .ok()
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(std::process::id());
    for pid in next + 1..next + 400 {
        let _ = std::os::unix::fs::symlink(&victim, out.join(format!(".rec.csv.tmp{pid}")));
    }
    std::os::unix::fs::symlink(&victim, out.join("rec.csv")).unwrap();
    let rec = out.join("rec.csv");
    let o = simulate_record(&rec, &["--duration-s", "10"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "VICTIM");
    let m = std::fs::symlink_metadata(&rec).unwrap();
    assert!(m.file_type().is_file(), "the link was followed");
    assert!(std::fs::read_to_string(&rec).unwrap().contains("time_s"));
}

/// D1: an output folder that cannot be one is refused before the work starts, naming `--out`.
#[test]
fn d1_an_unusable_out_is_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let f = file.to_str().unwrap();
    for args in [
        &["assess", "--out", f][..],
        &["risk", "--profile", "no-such-profile.toml", "--out", f][..],
    ] {
        let o = searisk(args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let e = stderr(&o);
        assert!(e.contains("--out") && e.contains("not a folder"), "{e}");
        // Refused before the work: the profile was never read.
        assert!(!e.contains("no-such-profile"), "{e}");
    }
    let missing = dir.path().join("no").join("rec.csv");
    let o = simulate_record(&missing, &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
}

/// A route leg from the Equator to 100° W with the given route and leg speeds [kn].
fn slow_route(dir: &std::path::Path, route_kn: &str, leg_kn: &str) -> std::path::PathBuf {
    let scatter = common::repo("profiles/irish-sea-scatter.csv");
    let text = format!(
        "[profile]\nname = \"q\"\ncriteria = \"nordforsk-fast-craft\"\npolicy = \"keep-speed\"\n\
         loss_of_control = \"off\"\n[[leg]]\nname = \"L\"\nhours_per_year = 1000.0\n\
         scatter = \"{scatter}\"\nspeeds_kn = [{leg_kn}]\nspeed_weights = [1.0]\n[leg.route]\n\
         speed_kn = {route_kn}\nwaypoints = [{{name = \"a\", lat_deg = 0.0, lon_deg = 0.0}}, \
         {{name = \"b\", lat_deg = 0.0, lon_deg = -100.0}}]\n[[leg.wave_sectors]]\n\
         from_deg = 270.0\nprobability = 1.0\n"
    );
    let p = dir.join("slow.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// D12: a route speed of 1e-305 kn made the segments' hours infinite and the leg's risk
/// silently 0. Route and leg speeds below 0.5 kn are refused, naming the key and the range.
#[test]
fn d12_a_route_speed_too_small_for_its_hours_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (route_kn, leg_kn, key) in [
        ("1e-305", "30.0", "route.speed_kn"),
        ("0.4", "30.0", "route.speed_kn"),
        ("30.0", "1e-305", "speeds_kn"),
    ] {
        let p = slow_route(dir.path(), route_kn, leg_kn);
        for cmd in ["route", "risk"] {
            let o = searisk(&[cmd, "--profile", p.to_str().unwrap(), "--format", "csv"]);
            common::assert_bad_input(&o, &[key, "0.5 to 100"]);
        }
    }
    // 0.5 kn is the least speed allowed: the route's hours are finite.
    let p = slow_route(dir.path(), "0.5", "30.0");
    let o = searisk(&["route", "--profile", p.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!common::stdout(&o).contains("inf"));
}

/// D13: `climate --detrend-linear` read a 23 °C cabin as 0 °C, 100 % outside the band; a
/// temperature is an absolute level, and neither detrending nor Froude scaling applies to it.
#[test]
fn d13_climate_refuses_detrending_and_scaling() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("cl.csv");
    let mut text = String::from("time_s,T[degC]\n");
    for i in 0..3600 {
        text.push_str(&format!("{i},{}\n", 23.0 + 4.0 * (i as f64 / 100.0).sin()));
    }
    std::fs::write(&rec, text).unwrap();
    let r = rec.to_str().unwrap();
    for extra in [
        vec!["--detrend-linear"],
        vec!["--scale", "20"],
        vec!["--fresh-water"],
    ] {
        let mut args = vec!["climate", r, "--format", "csv"];
        args.extend(extra.iter().copied());
        common::assert_bad_input(&searisk(&args), &[extra[0], "not allowed for climate"]);
    }
    // As measured: the mean is about the cabin's 23 °C (5.7 cycles of the swing: 23.13).
    let o = searisk(&["climate", r, "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let row = common::stdout(&o)
        .lines()
        .find(|l| l.starts_with("T,"))
        .unwrap()
        .to_string();
    let mean: f64 = row.split(',').nth(2).unwrap().parse().unwrap();
    assert!((mean - 23.0).abs() < 0.5, "{row}");
}

/// D5: an offsets hull was never checked against the particulars: a 400 m box, or one measured
/// from the aft perpendicular, under the 88 m, 1239 t SuperSeaCat 3 gave strip results with no
/// word. Each disagreement above 5 % is now a warning on stderr and in the output's header,
/// naming both values; a hull that agrees gives none.
#[test]
fn d5_an_offsets_hull_that_disagrees_with_the_particulars_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let ship = std::fs::read_to_string(common::repo("ships/ssc3.toml")).unwrap();
    assert!(ship.contains("generator = \"v\""));
    let run = |name: &str, x0: f64, l: f64| {
        let mut csv = String::from("x_m,z_m,y_m\n");
        for k in 0..=10 {
            let x = x0 + l * k as f64 / 10.0;
            csv.push_str(&format!("{x},0,0\n{x},0,7.1\n{x},10.7,7.1\n"));
        }
        std::fs::write(dir.path().join(format!("{name}.csv")), csv).unwrap();
        let toml = dir.path().join(format!("{name}.toml"));
        let text = ship.replace(
            "generator = \"v\"",
            &format!("offsets_file = \"{name}.csv\""),
        );
        std::fs::write(&toml, text).unwrap();
        let t = toml.to_str().unwrap().to_string();
        let args = [
            "stats",
            "--ship",
            &t,
            "--speed-kn",
            "20",
            "--heading-deg",
            "150",
            "--hs",
            "2.5",
            "--tp",
            "8",
            "--format",
            "csv",
        ];
        searisk(&args)
    };
    let o = run("b400", -200.0, 400.0);
    assert!(o.status.success(), "{}", stderr(&o));
    let (out, err) = (common::stdout(&o), stderr(&o));
    for text in [&out, &err] {
        assert!(text.contains("wetted length 400.00 m"), "{text}");
        assert!(text.contains("ship.lpp_m = 88 m"), "{text}");
    }
    let o = run("bap", 0.0, 88.0);
    assert!(
        stderr(&o).contains("+44.00 m from amidships"),
        "{}",
        stderr(&o)
    );
    // 88 m from amidships: no word on the hull's length or origin.
    let o = run("b88", -44.0, 88.0);
    let err = stderr(&o);
    assert!(
        !err.contains("wetted length") && !err.contains("from amidships"),
        "{err}"
    );
}

/// A record CSV `time_s,<channel>` of `n` samples at `fs` [Hz] of a sine of amplitude `a` at
/// `f` [Hz].
fn sine_record(path: &std::path::Path, channel: &str, n: usize, fs: f64, f: f64, a: f64) {
    let mut text = format!("time_s,{channel}\n");
    for i in 0..n {
        let t = i as f64 / fs;
        text.push_str(&format!(
            "{t},{}\n",
            a * (2.0 * std::f64::consts::PI * f * t).sin()
        ));
    }
    std::fs::write(path, text).unwrap();
}

/// D6: 16 samples at 48 kHz of a 1 kHz, 1 Pa tone gave −inf dB bands and the tone in the 4 kHz
/// octave. A noise record shorter than one period of its lowest band's lower edge is refused,
/// naming the band and the least duration; a long enough one measures the tone.
#[test]
fn d6_a_noise_record_too_short_for_its_bands_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let short = dir.path().join("n16.csv");
    sine_record(&short, "p[Pa]", 16, 48_000.0, 1000.0, 1.0);
    let s = short.to_str().unwrap();
    for range in ["31.5:8000", "4000:8000"] {
        let o = searisk(&["noise", s, "--band-range", range, "--format", "csv"]);
        common::assert_bad_input(
            &o,
            &[
                "noise record",
                "shorter than the longest period",
                "needs at least",
            ],
        );
    }
    // 0.5 s: the 1 kHz octave holds the tone, 1 Pa amplitude = 91.0 dB, and no level is -inf.
    let long = dir.path().join("n05.csv");
    sine_record(&long, "p[Pa]", 24_000, 48_000.0, 1000.0, 1.0);
    let o = searisk(&["noise", long.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = common::stdout(&o);
    assert!(!out.contains("inf") && !out.contains("NaN"), "{out}");
    let row = out
        .lines()
        .find(|l| l.starts_with("p,1000,"))
        .unwrap()
        .to_string();
    let leq: f64 = row.split(',').nth(3).unwrap().parse().unwrap();
    assert!((leq - 90.97).abs() < 0.2, "{row}");
}

/// D7: an 8 ms vibration record read as 0 mm/s, "adverse comments not probable". A vibration
/// record shorter than one period of the 1 Hz band's lower edge is refused; 4 s of a 12.5 Hz,
/// 0.3 m/s² vibration reads its 2.70 mm/s RMS velocity (0.3/(2π·12.5)/√2).
#[test]
fn d7_a_vibration_record_too_short_for_the_evaluation_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let short = dir.path().join("v16.csv");
    sine_record(&short, "a[m/s2]", 16, 2000.0, 12.5, 0.3);
    let o = searisk(&["vibration", short.to_str().unwrap(), "--area-class", "A"]);
    common::assert_bad_input(&o, &["vibration record", "1 Hz band needs at least"]);
    let long = dir.path().join("v4.csv");
    sine_record(&long, "a[m/s2]", 8000, 2000.0, 12.5, 0.3);
    let o = searisk(&["vibration", long.to_str().unwrap(), "--area-class", "A"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        common::stdout(&o).contains("RMS velocity 2.70"),
        "{}",
        common::stdout(&o)
    );
}

/// Issue 25, item 8: the smaller ones, each with its own input.
#[test]
fn item8_offsets_errors_do_not_echo_the_file_named() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("secret.csv"),
        "root:x:0:0:SECRET:/root:/bin/bash\n",
    )
    .unwrap();
    let ship = std::fs::read_to_string(common::repo("ships/ssc3.toml"))
        .unwrap()
        .replace("generator = \"v\"", "offsets_file = \"secret.csv\"");
    let p = dir.path().join("s.toml");
    std::fs::write(&p, ship).unwrap();
    let o = searisk(&["ship", p.to_str().unwrap()]);
    common::assert_bad_input(&o, &["offsets line 1", "x_m,z_m,y_m"]);
    assert!(!stderr(&o).contains("SECRET"), "{}", stderr(&o));
}

#[test]
fn item8_climate_refuses_impossible_temperatures_and_humidities() {
    let dir = tempfile::tempdir().unwrap();
    for (channel, value, allowed) in [("T[degC]", -300.0, "-273.15"), ("RH[%]", 150.0, "0 to 100")]
    {
        let p = dir.path().join("c.csv");
        let mut text = format!("time_s,{channel}\n");
        for i in 0..100 {
            let v = if i == 50 { value } else { 20.0 };
            text.push_str(&format!("{i},{v}\n"));
        }
        std::fs::write(&p, text).unwrap();
        let o = searisk(&["climate", p.to_str().unwrap()]);
        common::assert_bad_input(&o, &["climate record", "sample 51", allowed]);
    }
}

#[test]
fn item8_a_window_of_eight_samples_is_kept_as_the_message_says() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("c.csv");
    let mut text = String::from("time_s,T[degC]\n");
    for i in 0..100 {
        text.push_str(&format!("{i},21\n"));
    }
    std::fs::write(&p, text).unwrap();
    let f = p.to_str().unwrap();
    // Seconds 10 to 17: 8 samples, the least a window may keep.
    let o = searisk(&[
        "climate", f, "--start", "10", "--end", "17", "--format", "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = searisk(&["climate", f, "--start", "10", "--end", "16"]);
    common::assert_bad_input(&o, &["keep 7 samples", "at least 8"]);
}

#[test]
fn item8_dsa_refuses_a_froude_number_beyond_the_models() {
    // 70 kn on the 88 m SuperSeaCat 3 is Fn 1.23.
    let o = searisk(&[
        "dsa",
        "broaching",
        "--ship",
        &common::repo("ships/ssc3.toml"),
        "--speed-kn",
        "70",
        "--heading-deg",
        "0",
        "--hs",
        "2",
        "--tp",
        "8",
        "--hours",
        "0.01",
    ]);
    common::assert_bad_input(&o, &["--speed-kn 70", "Fn 1.2", "at most 1"]);
}

#[test]
fn item8_a_refinement_range_of_nan_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let refinement =
        std::fs::read_to_string(common::root().join("crates/searisk/data/refinement.toml"))
            .unwrap()
            .replace("froude = [0.1, 0.7]", "froude = [nan, 0.7]");
    assert!(refinement.contains("nan"));
    std::fs::write(dir.path().join("r.toml"), refinement).unwrap();
    let ship = format!(
        "{}\n[model]\nrefinement = \"r.toml\"\n",
        std::fs::read_to_string(common::repo("ships/ssc3.toml")).unwrap()
    );
    let p = dir.path().join("s.toml");
    std::fs::write(&p, ship).unwrap();
    let o = searisk(&["ship", p.to_str().unwrap()]);
    common::assert_bad_input(&o, &["refinement range.froude", "finite"]);
}

#[test]
fn item8_compare_refuses_a_wave_channel_it_does_not_have() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("rec.csv");
    let o = simulate_record(&rec, &["--duration-s", "600"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = rec.to_str().unwrap();
    let out = dir.path().join("cmp");
    let base = [
        "compare",
        r,
        "--speed-kn",
        "20",
        "--heading-deg",
        "180",
        "--out",
        out.to_str().unwrap(),
    ];
    let mut a = base.to_vec();
    a.extend(["--wave", "no_such_channel"]);
    common::assert_bad_input(&searisk(&a), &["--wave no_such_channel", "no such channel"]);
    // `none` asks for the estimate from the motions, and says so.
    let mut a = base.to_vec();
    a.extend(["--wave", "none"]);
    let o = searisk(&a);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(common::stdout(&o).contains("estimated from the motions"));
}

/// Item 8: the whipping share of a negative moment was negative (−0.048 for a sine clipped at
/// −8: the low-passed wave part overshoots the flat trough). A share is 0 to 1.
#[test]
fn item8_the_whipping_share_of_a_negative_moment_is_not_negative() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("clip.csv");
    let mut text = String::from("time_s,moment[MN.m]\n");
    for i in 0..30_000 {
        let t = i as f64 / 50.0;
        let m = (10.0 * (2.0 * std::f64::consts::PI * 0.15 * t).sin()).max(-8.0);
        text.push_str(&format!("{t},{m}\n"));
    }
    std::fs::write(&rec, text).unwrap();
    let out = dir.path().join("o");
    let o = searisk(&[
        "analyze",
        rec.to_str().unwrap(),
        "--whipping",
        "moment",
        "--split-frequency-hz",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("whipping.csv")).unwrap();
    let row: Vec<f64> = csv
        .lines()
        .find(|l| l.starts_with("moment,"))
        .unwrap()
        .split(',')
        .filter_map(|v| v.parse().ok())
        .collect();
    // split, max, max_wave, share_max, min, min_wave, share_min.
    let (min, min_wave, share_min) = (row[4], row[5], row[6]);
    assert!(min_wave < min && min < 0.0, "{row:?}");
    assert_eq!(share_min, 0.0, "{row:?}");
    assert!((0.0..=1.0).contains(&row[3]), "{row:?}");
}

/// D15: `resistance_coefficients = [1e12]` kept `dsa` busy for many minutes (a surge time
/// constant of 1.4 µs for an explicit integrator). Such a `[propulsion]` is refused at once,
/// naming the key, by every command that reads it.
#[test]
fn d15_a_propulsion_too_stiff_to_simulate_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let ship = std::fs::read_to_string(common::repo("ships/ssc3.toml")).unwrap();
    let stiff = ship.replace(
        "resistance_coefficients = [0.0, 1570.0]",
        "resistance_coefficients = [1e12]",
    );
    assert_ne!(stiff, ship);
    let p = dir.path().join("stiff.toml");
    std::fs::write(&p, stiff).unwrap();
    let s = p.to_str().unwrap();
    let started = std::time::Instant::now();
    for args in [
        vec![
            "dsa",
            "broaching",
            "--ship",
            s,
            "--speed-kn",
            "38",
            "--heading-deg",
            "30",
            "--hs",
            "3",
            "--tp",
            "8",
            "--hours",
            "0.05",
        ],
        vec!["ship", s],
    ] {
        common::assert_bad_input(
            &searisk(&args),
            &[
                "propulsion.resistance_coefficients",
                "surge time constant",
                "at least 1 s",
            ],
        );
    }
    assert!(started.elapsed().as_secs() < 10, "{:?}", started.elapsed());
}

/// D2: the route's heading merge searched the merged list for every (segment, sector) pair:
/// 20 000 waypoints in 8 sectors took 15 s. Sorted and merged in one pass, it is linear after
/// the sort: the same route runs in well under the old time, even unoptimised.
#[test]
fn d2_a_route_of_many_waypoints_is_merged_in_linear_time() {
    let dir = tempfile::tempdir().unwrap();
    let n = 20_000;
    let mut w = String::new();
    for i in 0..n {
        // A zig-zag westwards: courses alternate, so the relative headings are many.
        let lat = 50.0 + if i % 2 == 0 { 0.01 } else { -0.01 } * (1 + i % 7) as f64;
        let lon = -10.0 + i as f64 * 20.0 / n as f64;
        w.push_str(&format!(
            "{{name = \"w{i}\", lat_deg = {lat:.5}, lon_deg = {lon:.5}}},\n"
        ));
    }
    let mut text = format!(
        "[profile]\nname = \"q\"\ncriteria = \"nordforsk-fast-craft\"\npolicy = \"keep-speed\"\n\
         loss_of_control = \"off\"\n[[leg]]\nname = \"L\"\nhours_per_year = 1000.0\n\
         scatter = \"{}\"\n[leg.route]\nspeed_kn = 30.0\nheading_step_deg = 0\nwaypoints = [\n{w}]\n",
        common::repo("profiles/irish-sea-scatter.csv")
    );
    for k in 0..8 {
        text.push_str(&format!(
            "[[leg.wave_sectors]]\nfrom_deg = {}\nprobability = 0.125\n",
            45 * k
        ));
    }
    let p = dir.path().join("route20k.toml");
    std::fs::write(&p, text).unwrap();
    let started = std::time::Instant::now();
    let o = searisk(&["route", "--profile", p.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        started.elapsed().as_secs_f64() < 10.0,
        "{:?}",
        started.elapsed()
    );
}

/// D3: a record's duplicate-name check scanned the earlier columns for each column: 60 000
/// columns took 5 s, 200 000 about 50 s. A set makes it linear.
#[test]
fn d3_a_record_of_many_columns_is_checked_in_linear_time() {
    let dir = tempfile::tempdir().unwrap();
    let k = 60_000;
    let mut text = String::from("time_s");
    for i in 0..k {
        text.push_str(&format!(",c{i}[degC]"));
    }
    text.push('\n');
    let row = vec!["20"; k].join(",");
    for j in 0..10 {
        text.push_str(&format!("{j},{row}\n"));
    }
    let p = dir.path().join("wide.csv");
    std::fs::write(&p, &text).unwrap();
    let started = std::time::Instant::now();
    let o = searisk(&["climate", p.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        started.elapsed().as_secs_f64() < 10.0,
        "{:?}",
        started.elapsed()
    );
    // A duplicate is still found.
    let dup = text.replacen("c1[degC]", "c0[degC]", 1);
    std::fs::write(&p, dup).unwrap();
    common::assert_bad_input(
        &searisk(&["climate", p.to_str().unwrap()]),
        &["channel `c0` appears twice"],
    );
}

/// D10: two records of the same file name in different folders gave duplicate merged columns
/// (`x_heave` twice). Where the stems are shared, the file's place prefixes the name.
#[test]
fn d10_merged_channel_names_are_unique() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for d in ["d1x", "d2x"] {
        std::fs::create_dir(dir.path().join(d)).unwrap();
        let mut text = String::from("time_s,heave[m]\n");
        for i in 0..400 {
            text.push_str(&format!("{},{}\n", i as f64 / 20.0, i % 7));
        }
        let p = dir.path().join(d).join("x.csv");
        std::fs::write(&p, text).unwrap();
        files.push(p.to_str().unwrap().to_string());
    }
    let out = dir.path().join("mx.csv");
    let o = searisk(&[
        "merge",
        &files[0],
        &files[1],
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let header = std::fs::read_to_string(&out)
        .unwrap()
        .lines()
        .find(|l| l.starts_with("time_s"))
        .unwrap()
        .to_string();
    assert_eq!(header, "time_s,r1_heave[m],r2_heave[m]");
}

/// D11: records whose time stamps step by 1e299 s overflowed the merged sample count (the cast
/// of inf and the +1), writing 0 samples with exit 0. The count is checked in floating point,
/// and a result too large or empty is an error naming the cause.
#[test]
fn d11_the_merged_sample_count_cannot_overflow() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for k in 1..=2 {
        let mut text = format!("time_s,x{k}[m]\n");
        for i in 0..10 {
            text.push_str(&format!("{:e},{}\n", i as f64 * 1e299, i % 3));
        }
        let p = dir.path().join(format!("h{k}.csv"));
        std::fs::write(&p, text).unwrap();
        files.push(p.to_str().unwrap().to_string());
    }
    let out = dir.path().join("mh.csv");
    let o = searisk(&[
        "merge",
        &files[0],
        &files[1],
        "--rate",
        "1e6",
        "--out",
        out.to_str().unwrap(),
    ]);
    common::assert_bad_input(&o, &["merged record would hold", "lower --rate"]);
    assert!(!out.exists());
}

/// D4: an offsets file of 2 000 stations took the strip model 15 s and 80 MB (20 000, over a
/// minute). Stations are bounded at 400, and the bound is named.
#[test]
fn d4_offsets_stations_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let n = 2000;
    let mut csv = String::from("x_m,z_m,y_m\n");
    for k in 0..n {
        let x = -44.0 + 88.0 * k as f64 / (n - 1) as f64;
        csv.push_str(&format!("{x},0,0\n{x},0,7.1\n{x},10.7,7.1\n"));
    }
    std::fs::write(dir.path().join("off2000.csv"), csv).unwrap();
    let ship = std::fs::read_to_string(common::repo("ships/ssc3.toml"))
        .unwrap()
        .replace("generator = \"v\"", "offsets_file = \"off2000.csv\"");
    let p = dir.path().join("st2000.toml");
    std::fs::write(&p, ship).unwrap();
    let started = std::time::Instant::now();
    let o = searisk(&[
        "rao",
        "--ship",
        p.to_str().unwrap(),
        "--speed-kn",
        "20",
        "--heading-deg",
        "150",
        "--model",
        "strip",
        "--format",
        "csv",
    ]);
    common::assert_bad_input(&o, &["offsets stations", "at most 400"]);
    assert!(started.elapsed().as_secs() < 5, "{:?}", started.elapsed());
}

/// A 1PPS sync record: 5 V pulses of 0.1 s falling on the whole seconds, the one at `mark` s
/// at 8 V, a `period` [s] apart; sampled at `fs` for `seconds`, with a sine channel `name`.
fn pps_record(
    path: &std::path::Path,
    fs: f64,
    seconds: f64,
    period: f64,
    name: &str,
    glitch: Option<usize>,
) {
    let mut text = format!("time_s,sync[V],{name}[m]\n");
    for i in 0..(fs * seconds) as usize {
        let t = i as f64 / fs;
        let next = (t / period).ceil() * period;
        let mut v = if next - t > 0.0 && next - t < 0.1 * period {
            if ((next / period).round() as i64) == 10 {
                8.0
            } else {
                5.0
            }
        } else {
            0.0
        };
        if glitch == Some(i) {
            v = 100.0;
        }
        text.push_str(&format!("{t},{v},{}\n", t.sin()));
    }
    std::fs::write(path, text).unwrap();
}

/// D8: one 100 V sample on the sync channel became the GPS mark (a 2 s slip, exit 0). The mark
/// must repeat the pulses' shape, and an edge off the second grid is left out of the fit: the
/// records merge with no slip.
#[test]
fn d8_a_glitch_is_not_taken_for_the_gps_mark() {
    let dir = tempfile::tempdir().unwrap();
    let (a, g) = (dir.path().join("A.csv"), dir.path().join("G.csv"));
    pps_record(&a, 200.0, 30.0, 1.0, "heave", None);
    pps_record(&g, 1000.0, 30.0, 1.0, "acc", Some(12_345));
    let out = dir.path().join("m.csv");
    let o = searisk(&[
        "merge",
        a.to_str().unwrap(),
        g.to_str().unwrap(),
        "--sync-channel",
        "sync",
        "--out",
        out.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Both channels are sin(t) on their own time: merged on GPS time they agree.
    let text = std::fs::read_to_string(&out).unwrap();
    let mut worst = 0.0_f64;
    for l in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("time_s"))
    {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        worst = worst.max((v[1] - v[2]).abs());
    }
    assert!(
        worst < 0.02,
        "heave and acc differ by up to {worst}: the records slipped"
    );
}

/// D9: a 0.7 s pulse train was taken as 1PPS (drift −300 000 ppm, exit 0). The pulse period
/// must be 1 s within 1 %.
#[test]
fn d9_a_pulse_train_that_is_not_1pps_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (a, p7) = (dir.path().join("A.csv"), dir.path().join("P7.csv"));
    pps_record(&a, 200.0, 30.0, 1.0, "heave", None);
    pps_record(&p7, 1000.0, 30.0, 0.7, "acc", None);
    let out = dir.path().join("m7.csv");
    let o = searisk(&[
        "merge",
        a.to_str().unwrap(),
        p7.to_str().unwrap(),
        "--sync-channel",
        "sync",
        "--out",
        out.to_str().unwrap(),
    ]);
    common::assert_bad_input(&o, &["sync pulse period", "1 s within 1 %"]);
    assert!(!out.exists());
}
