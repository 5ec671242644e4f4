//! The W_f-weighted acceleration of a synthetic record (weighted in the time and frequency
//! domains) against the spectral prediction of `vertical_acceleration_wf`.

use searisk::criteria::Weighting;
use searisk::seakeeping::{Quantity, ResponseId};
use searisk::ship::SSC3_TOML;
use searisk::signal::human::{exposure, weight_frequency_domain, weight_time_domain};
use searisk::signal::simulate::{simulate, SimulationSpec};
use searisk::statistics::{FrequencyGrid, SeaState, ShortTerm};
use searisk::waves::spectrum::Period;
use searisk::waves::Spectrum;
use searisk::Ship;

#[test]
fn record_and_spectral_weighted_rms_agree() {
    let ship = Ship::from_toml(SSC3_TOML).unwrap();
    let i = ship.point_index("saloon").unwrap();
    let acc = ResponseId {
        quantity: Quantity::VerticalAcceleration,
        point: Some(i),
    };
    let wf = ResponseId {
        quantity: Quantity::VerticalAccelerationWf,
        point: Some(i),
    };
    let sea = SeaState::long_crested(Spectrum::jonswap(2.0, Period::Peak(8.0), 3.3).unwrap());
    let (v, beta) = (15.0, 160f64.to_radians());
    let spec = SimulationSpec {
        speed: v,
        heading: beta,
        fs: 10.0,
        samples: 10 * 3600,
        components: 2000,
        omega_range: (0.1, 3.0),
        seed: 5,
    };
    let (_, series) = simulate(&ship, &sea, &[acc], &spec).unwrap();
    let st = ShortTerm::new(
        &ship,
        &sea,
        FrequencyGrid::simpson(0.1, 3.0, 800).unwrap(),
        vec![acc, wf],
    )
    .unwrap();
    let m = st.moments(v, beta);
    // A variance from one hour: relative standard error ~1/√(B_e T) ≈ 3 % here; bound 8 %.
    let fd = exposure(
        &weight_frequency_domain(&series[0], spec.fs, Weighting::Wf).unwrap(),
        spec.fs,
    );
    let td = exposure(
        &weight_time_domain(&series[0], spec.fs, Weighting::Wf).unwrap(),
        spec.fs,
    );
    let predicted = m[1].std();
    assert!(
        (fd.rms / predicted - 1.0).abs() < 0.08,
        "{} vs {predicted}",
        fd.rms
    );
    assert!(
        (td.rms / fd.rms - 1.0).abs() < 0.02,
        "time {} vs frequency {}",
        td.rms,
        fd.rms
    );
    // Weighting lowers the RMS (|W_f| ≤ 1.01 and < 1 away from 0.16 Hz).
    assert!(predicted < m[0].std());
}
