//! Validation of the wave spectra against MHKiT 1.1.2 (test-data/spectra, provenance in
//! test-data/README.md). Tolerance 0.1 % (docs/decisions.md#d-ws-8): MHKiT's JONSWAP is the
//! DNV-RP-C205 form with A_γ = 1 − 0.287 ln γ and its PM the exactly normalised two-parameter
//! form, the same definitions searisk implements, so only rounding separates them.

use searisk::waves::spectrum::Period;
use searisk::waves::Spectrum;

const MHKIT: &str = include_str!("../../../test-data/spectra/spectra_mhkit.csv");
const MOMENTS: &str = include_str!("../../../test-data/spectra/spectral_moments.csv");

/// Parses a column name like `JONSWAP_g3.3_Hs2_Tp8` or `PM_Hs4.5_Tp9`.
fn spectrum_of(name: &str) -> Spectrum {
    let parts: Vec<&str> = name.split('_').collect();
    let num = |p: &str, prefix: &str| p.strip_prefix(prefix).unwrap().parse::<f64>().unwrap();
    if parts[0] == "PM" {
        Spectrum::pierson_moskowitz(num(parts[1], "Hs"), Period::Peak(num(parts[2], "Tp"))).unwrap()
    } else {
        Spectrum::jonswap(
            num(parts[2], "Hs"),
            Period::Peak(num(parts[3], "Tp")),
            num(parts[1], "g"),
        )
        .unwrap()
    }
}

#[test]
fn densities_match_mhkit_within_0_1_percent() {
    let mut lines = MHKIT.lines();
    let names: Vec<&str> = lines.next().unwrap().split(',').skip(1).collect();
    let spectra: Vec<Spectrum> = names.iter().map(|n| spectrum_of(n)).collect();
    let mut checked = 0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let omega = v[0];
        for (s, &reference) in spectra.iter().zip(&v[1..]) {
            let ours = s.density(omega);
            if reference == 0.0 {
                // MHKiT underflows to 0 at the lowest frequencies; ours must be negligible there.
                assert!(ours < 1e-300, "ω {omega}: {ours}");
            } else {
                let rel = ours / reference - 1.0;
                assert!(
                    rel.abs() < 1e-3,
                    "{s:?} ω {omega}: {ours} vs {reference} ({rel:e})"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 2000, "only {checked} values compared");
}

#[test]
fn moments_match_mhkit_trapezoid_moments_on_the_same_grid() {
    // Trapezoid rule on the reference's 0.01 rad/s grid over [0.1, 3.0]: m0, m2, m4 within 0.1 %.
    let mut lines = MOMENTS.lines();
    let cols: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| cols.iter().position(|c| *c == name).unwrap();
    let mut checked = 0;
    for line in lines {
        let v: Vec<&str> = line.split(',').collect();
        if v[col("library")] != "mhkit" {
            continue;
        }
        let s = spectrum_of(v[col("spectrum")]);
        let grid: Vec<f64> = (0..=290).map(|i| 0.1 + 0.01 * i as f64).collect();
        let trapz = |n: i32| -> f64 {
            grid.windows(2)
                .map(|w| {
                    0.5 * (w[1] - w[0])
                        * (w[0].powi(n) * s.density(w[0]) + w[1].powi(n) * s.density(w[1]))
                })
                .sum()
        };
        for (n, name) in [(0, "m0_trapz"), (2, "m2_trapz"), (4, "m4_trapz")] {
            let reference: f64 = v[col(name)].parse().unwrap();
            let rel = trapz(n) / reference - 1.0;
            assert!(rel.abs() < 1e-3, "{} {name}: {rel:e}", v[col("spectrum")]);
            checked += 1;
        }
    }
    assert_eq!(checked, 24);
}
