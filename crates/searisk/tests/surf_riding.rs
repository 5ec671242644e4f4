//! The Melnikov surf-riding threshold against a numerical threshold from the 1-DOF surge
//! equation (broaching.md §1.4 item 6): start overtaken (surging), ramp the wave slowly, and
//! bisect on the propeller rate for capture.

use searisk::broaching::integrate::{integrate, Dynamics, Settings};
use searisk::broaching::surf_riding::{melnikov_threshold, SurgeModel, Thrust};

struct Surge {
    m: SurgeModel,
    f: f64,
    k: f64,
    c: f64,
    n: f64,
    ramp: f64,
}

impl Dynamics<2> for Surge {
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let u = self.c + y[1];
        let f = self.f * (t / self.ramp).min(1.0);
        dy[0] = y[1];
        dy[1] = (self.m.thrust.at(u, self.n) - self.m.resistance(u) - f * (self.k * y[0]).sin())
            / self.m.mass;
    }
}

/// Whether the ship is captured (surf-riding) at rate n.
fn captured(m: &SurgeModel, f: f64, lambda: f64, n: f64) -> bool {
    let k = 2.0 * std::f64::consts::PI / lambda;
    let c = (9.81 / k).sqrt();
    let u0 = m.speed_for_rate(n).unwrap();
    let s = Surge {
        m: *m,
        f,
        k,
        c,
        n,
        ramp: 1500.0,
    };
    let settings = Settings {
        rtol: 1e-9,
        atol: 1e-9,
        output_step: 1.0,
        ..Settings::default()
    };
    let r = integrate(&s, 0.0, 2500.0, [0.0, u0 - c], &settings, None).unwrap();
    // Over the last 500 s: captured if never overtaken by a wave (ξ spans less than λ/2) and
    // the relative speed has settled near zero.
    let tail: Vec<&[f64; 2]> = r.y.iter().rev().take(500).collect();
    let (lo, hi) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y[0]), b.max(y[0]))
        });
    hi - lo < lambda / 2.0 && tail[0][1].abs() < 0.02 * c
}

#[test]
fn melnikov_threshold_agrees_with_a_ramped_numerical_threshold() {
    let (l, g) = (50.0, 9.81);
    let m = SurgeModel {
        mass: 550e3,
        thrust: Thrust {
            tau0: 1000.0,
            tau1: -500.0,
            tau2: -50.0,
        },
        resistance: [2000.0, 800.0, 0.0, 0.0, 0.0],
    };
    let lambda = 1.5 * l;
    let k = 2.0 * std::f64::consts::PI / lambda;
    let c = (g / k).sqrt();
    // Melnikov's method treats thrust minus resistance as a small perturbation of the wave's
    // pendulum: the gap to the numerical threshold shrinks as the surge force grows against the
    // resistance, and is about 1 % at a moderate force.
    let mut gaps = Vec::new();
    for share in [0.3, 0.6] {
        let f = share * m.resistance(c);
        let mel = melnikov_threshold(&m, f, lambda, l, g).unwrap();
        let (mut lo, mut hi) = (
            m.rate_for_speed(0.4 * c).unwrap(),
            m.rate_for_speed(c).unwrap(),
        );
        assert!(!captured(&m, f, lambda, lo) && captured(&m, f, lambda, hi));
        while hi - lo > 1e-4 * hi {
            let mid = 0.5 * (lo + hi);
            if captured(&m, f, lambda, mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let n_num = 0.5 * (lo + hi);
        let u_num = m.speed_for_rate(n_num).unwrap();
        let gap = (mel.speed / u_num - 1.0).abs();
        gaps.push(gap);
    }
    // Measured: 1.13 % at f = 0.3 R(c), 0.77 % at 0.6 R(c).
    assert!(gaps[0] < 0.015, "speed gap {}", gaps[0]);
    assert!(gaps[1] < gaps[0], "gaps {gaps:?}");
}
