//! The hazard definitions of the direct stability assessment (issue 24; docs/dynamic-stability.md,
//! "Hazards"; docs/decisions.md#d-dsa-9):
//!
//! - **Hazardous surf-riding** is a capture by a wave that can hold the ship. Three tests, all
//!   on the wave the ship is on, taken from the phase θ of the complex surge force F at the
//!   ship ([`crate::broaching::four_dof::IrregularWave`]):
//!   1. *held on one wave*: over the window the phase θ of the surge force at the ship moves
//!      less than half a cycle (π) from where the stretch began. This generalises the
//!      regular runs' test (ξ spans less than half a wave length) and the earlier sign test
//!      (which failed a ship held at the node of the force, the equilibrium of a ship whose
//!      nominal speed is the celerity); an overtaken or overtaking ship sees θ run through π
//!      every half encounter period;
//!   2. *a wave steep enough for its length*: over the stretch the envelope |F| reaches the
//!      critical force f_cr(λ_w, Fn cos χ_c) of the local wave length λ_w = 2πg/ω_w² (ω_w the
//!      local frequency of F, deep-water dispersion), the least force amplitude whose capture
//!      band Fn_cr(f) < Fn cos χ_c < Fn_wb(f) (Melnikov on both branches, Maki et al. 2014)
//!      holds the ship's nominal speed along the waves, and at least the force of a wave of
//!      that length as steep as the gentlest the SGISC Level 2 grid counts (H/λ 0.03,
//!      MSC.1/Circ.1652): a ship that merely sails at the celerity of a long, low swell is
//!      held by it in Melnikov's sense, but not by a wave that could broach it
//!      ([`CaptureFloor`]). The floor is set per local wave length, not once at λ/L 1;
//!   3. *at the wave's celerity*: the ship's speed u stays within the capture band
//!      |u − c_w| ≤ b·c_w of the local celerity c_w = ω_w/k_w along the track (Spyrou,
//!      Belenky, Themelis & Weems 2014, *Nonlinear Dynamics* 78: surf-riding in irregular
//!      seas as the ship held at the instantaneous celerity of the wave it rides), in the
//!      median over the stretch: at least half its samples inside the band. The instantaneous
//!      celerity of an irregular sea jumps where the envelope has a node, and a held ship
//!      surges about the celerity; demanding 90 % of the samples counted no capture at all in
//!      H_s 8 m (SuperSeaCat 3, 25–35 kn, T_p 13 s), where the ship was held on one wave for
//!      up to 5 minutes.
//! - **Stability failure** (MSC.1/Circ.1627 ch. 3 as read here): |φ| beyond the least of 40°,
//!   the downflooding angle and the calm-water angle of vanishing stability, or a lateral
//!   specific force above 9.81 m/s² at the highest location where people may be. The lateral
//!   specific force at height z above O (project axes, y to port, φ starboard down +) is
//!   f_y = v̇ + u r − z ṗ + g sin φ: the kinematic acceleration of the point and the gravity
//!   component, which add in a harmonic roll as in the Circular's (g + z ω²)φ.

use crate::broaching::four_dof::Vessel;
use crate::broaching::sgisc::Band;
use crate::broaching::surf_riding::{melnikov_threshold, wave_blocking_threshold};
use crate::error::Result;

/// The hazard settings of an assessment.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Hazards {
    /// Capture band b: |u − c_w| ≤ b·c_w (default 0.15).
    pub capture_band: f64,
    /// Least share of a stretch's samples inside the capture band (default 0.5: the median;
    /// the local celerity jumps where the envelope has a node).
    pub capture_share: f64,
    /// The stability-failure roll angle before the ship's own limits [rad] (default 40°).
    pub failure_roll: f64,
    /// The lateral specific force of a stability failure [m/s²] (default 9.81).
    pub lateral_acceleration: f64,
    /// The least steepness H/λ of a hazardous wave (default 0.03).
    pub min_steepness: f64,
}

impl Default for Hazards {
    fn default() -> Self {
        Hazards {
            capture_band: 0.15,
            capture_share: 0.5,
            failure_roll: 40f64.to_radians(),
            lateral_acceleration: 9.81,
            min_steepness: 0.03,
        }
    }
}

impl Hazards {
    /// The stability-failure roll angle of a vessel [rad]: the least of the setting, its
    /// downflooding angle and its angle of vanishing stability.
    pub fn failure_angle(&self, vessel: &Vessel) -> f64 {
        self.failure_roll
            .min(vessel.vanishing_angle)
            .min(vessel.downflooding_angle.unwrap_or(f64::INFINITY))
    }
}

/// Least and largest local wave length of the floor table, as fractions of L, and its step.
const FLOOR_R: (f64, f64, f64) = (0.5, 5.0, 0.1);

/// The critical surge force amplitude f_cr(λ_w) [N] of one nominal speed along the waves, on
/// λ_w/L 0.5–5 (infinite where no wave up to the breaking steepness 1/7 holds the ship, and
/// outside the table).
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureFloor {
    length: f64,
    forces: Vec<f64>,
}

impl CaptureFloor {
    /// The floor for a ship at Froude number `froude_along` of its nominal speed along the
    /// waves (U cos χ_c), no lower than the force of a wave of steepness `min_steepness`.
    pub fn new(vessel: &Vessel, froude_along: f64, min_steepness: f64) -> Result<Self> {
        let l = vessel.length;
        let g = vessel.gravity();
        let n = ((FLOOR_R.1 - FLOOR_R.0) / FLOOR_R.2).round() as usize + 1;
        let mut forces = Vec::with_capacity(n);
        for i in 0..n {
            let lambda = (FLOOR_R.0 + FLOOR_R.2 * i as f64) * l;
            let captures = |f: f64| -> Result<bool> {
                let band = Band {
                    fn_cr: melnikov_threshold(&vessel.surge, f, lambda, l, g)?.froude,
                    fn_wb: wave_blocking_threshold(&vessel.surge, f, lambda, l, g)?.froude,
                };
                Ok(band.captures(froude_along))
            };
            let top = vessel.surge_force(lambda, lambda / 7.0)?;
            let gentlest = vessel.surge_force(lambda, min_steepness * lambda)?;
            if !captures(top)? {
                forces.push(f64::INFINITY);
                continue;
            }
            // The band widens with f on both sides: bisection in log f.
            let (mut lo, mut hi) = ((1e-6 * top).ln(), top.ln());
            if captures(lo.exp())? {
                forces.push(lo.exp().max(gentlest));
                continue;
            }
            // 24 halvings of ln 10⁶: the force to 1e-6 of itself.
            for _ in 0..24 {
                let mid = 0.5 * (lo + hi);
                if captures(mid.exp())? {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            forces.push(hi.exp().max(gentlest));
        }
        Ok(CaptureFloor { length: l, forces })
    }

    /// The floor of a ship that does not sail with the waves: no wave holds it.
    pub fn none(length: f64) -> Self {
        CaptureFloor {
            length,
            forces: vec![f64::INFINITY; 2],
        }
    }

    /// f_cr [N] at local wave length λ_w [m], linear between the nodes (infinite outside
    /// λ_w/L 0.5–5 and next to a node where no wave holds the ship).
    pub fn at(&self, wave_length: f64) -> f64 {
        let r = wave_length / self.length;
        if !(r >= FLOOR_R.0 && r <= FLOOR_R.1) {
            return f64::INFINITY;
        }
        let x = (r - FLOOR_R.0) / FLOOR_R.2;
        let i = (x.floor() as usize).min(self.forces.len() - 2);
        let t = x - i as f64;
        let (a, b) = (self.forces[i], self.forces[i + 1]);
        if a.is_infinite() || b.is_infinite() {
            return f64::INFINITY;
        }
        a + t * (b - a)
    }
}

/// One sample of the surf-riding tests.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CaptureSample {
    /// Time [s].
    pub t: f64,
    /// Phase θ of the complex surge force at the ship [rad] (any branch).
    pub phase: f64,
    /// Envelope over the critical force of the local wave, |F|/f_cr(λ_w).
    pub ratio: f64,
    /// Whether the ship's speed is inside the capture band of the local celerity.
    pub in_band: bool,
}

/// The hazardous surf-riding test over a run (module comment): a stretch over which the
/// unwrapped phase of the surge force stays within π of its start is an event once it has
/// lasted the window, its envelope ratio has reached 1 and the share of its samples inside the
/// capture band is at least `share`.
#[derive(Debug, Clone)]
pub(crate) struct CaptureDetector {
    window: f64,
    share: f64,
    stretch: Option<Stretch>,
    counted: bool,
    durations: Vec<f64>,
    last_t: f64,
    /// Unwrapped phase and the last wrapped one.
    unwrapped: f64,
    last_phase: Option<f64>,
}

#[derive(Debug, Clone, Copy)]
struct Stretch {
    t0: f64,
    phase0: f64,
    peak_ratio: f64,
    samples: usize,
    in_band: usize,
}

impl CaptureDetector {
    pub(crate) fn new(window: f64, share: f64) -> Self {
        CaptureDetector {
            window,
            share,
            stretch: None,
            counted: false,
            durations: Vec::new(),
            last_t: 0.0,
            unwrapped: 0.0,
            last_phase: None,
        }
    }

    /// Adds a sample; true where a hazardous surf-riding event starts.
    pub(crate) fn push(&mut self, s: CaptureSample) -> bool {
        use std::f64::consts::{PI, TAU};
        if let Some(last) = self.last_phase {
            self.unwrapped += (s.phase - last + PI).rem_euclid(TAU) - PI;
        } else {
            self.unwrapped = s.phase;
        }
        self.last_phase = Some(s.phase);
        self.last_t = s.t;
        let theta = self.unwrapped;
        let fresh = Stretch {
            t0: s.t,
            phase0: theta,
            peak_ratio: s.ratio,
            samples: 1,
            in_band: s.in_band as usize,
        };
        match &mut self.stretch {
            Some(st) if (theta - st.phase0).abs() < PI => {
                st.peak_ratio = st.peak_ratio.max(s.ratio);
                st.samples += 1;
                st.in_band += s.in_band as usize;
                let held = st.in_band as f64 >= self.share * st.samples as f64;
                if !self.counted && s.t - st.t0 >= self.window && st.peak_ratio >= 1.0 && held {
                    self.counted = true;
                    return true;
                }
            }
            Some(st) => {
                if st.peak_ratio >= 1.0 {
                    self.durations.push(s.t - st.t0);
                }
                self.stretch = Some(fresh);
                self.counted = false;
            }
            None => self.stretch = Some(fresh),
        }
        false
    }

    /// The durations [s] of every stretch whose envelope reached the floor, the last one up to
    /// the last sample.
    pub(crate) fn finish(self) -> Vec<f64> {
        let mut d = self.durations;
        if let Some(st) = self.stretch {
            if st.peak_ratio >= 1.0 {
                d.push(self.last_t - st.t0);
            }
        }
        d
    }
}

/// Onsets of an exceedance: counted when the level is passed, again only after the quantity has
/// fallen below half of it (the broaching test's re-arming).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Onsets {
    active: bool,
}

impl Onsets {
    /// Adds the quantity over its level (≥ 1: exceeded); true at an onset.
    pub(crate) fn push(&mut self, ratio: f64) -> bool {
        if !self.active && ratio >= 1.0 {
            self.active = true;
            return true;
        }
        if self.active && ratio < 0.5 {
            self.active = false;
        }
        false
    }
}

/// The lateral specific force [m/s²] at height z [m] above O: v̇ + u r − z ṗ + g sin φ
/// (module comment).
pub fn lateral_specific_force(
    vdot: f64,
    u: f64,
    r: f64,
    pdot: f64,
    phi: f64,
    z: f64,
    g: f64,
) -> f64 {
    vdot + u * r - z * pdot + g * phi.sin()
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::broaching::four_dof::ssc3_vessel as vessel;

    /// The floor is the least force whose band holds the ship: just above it the band
    /// captures, just below it does not; a ship faster than every wave of the table up to the
    /// breaking steepness is never held.
    #[test]
    fn the_capture_floor_is_the_edge_of_the_band() {
        let v = vessel();
        let (l, g) = (v.length, v.gravity());
        let fn_along = 0.4;
        let floor = CaptureFloor::new(&v, fn_along, 0.0).unwrap();
        let mut finite = 0;
        for r in [1.0, 1.5, 2.0, 3.0] {
            let lambda = r * l;
            let f = floor.at(lambda);
            if f.is_infinite() {
                continue;
            }
            finite += 1;
            let band = |f: f64| Band {
                fn_cr: melnikov_threshold(&v.surge, f, lambda, l, g)
                    .unwrap()
                    .froude,
                fn_wb: wave_blocking_threshold(&v.surge, f, lambda, l, g)
                    .unwrap()
                    .froude,
            };
            assert!(band(1.01 * f).captures(fn_along), "r {r}");
            assert!(!band(0.99 * f).captures(fn_along), "r {r}");
        }
        assert!(finite >= 2, "some waves hold the ship at Fn 0.4");
        assert!(floor.at(0.3 * l).is_infinite() && floor.at(6.0 * l).is_infinite());
        let fast = CaptureFloor::new(&v, 3.0, 0.0).unwrap();
        assert!(fast.at(2.0 * l).is_infinite());
        // The least steepness sets the floor where the band alone would let a gentle wave in.
        let steep = CaptureFloor::new(&v, fn_along, 0.03).unwrap();
        for r in [1.0, 2.0, 3.0] {
            let lambda = r * l;
            let gentlest = v.surge_force(lambda, 0.03 * lambda).unwrap();
            assert!(steep.at(lambda) >= gentlest * (1.0 - 1e-9) || steep.at(lambda).is_infinite());
        }
    }

    /// A stretch counts once, after the window, only when steep enough and at the celerity.
    #[test]
    fn a_capture_needs_the_window_the_floor_and_the_celerity() {
        let run = |ratio: f64, in_band: bool| {
            let mut d = CaptureDetector::new(20.0, 0.5);
            let mut n = 0;
            for i in 0..400 {
                let t = i as f64 * 0.25;
                n += d.push(CaptureSample {
                    t,
                    phase: 0.3 + 0.5 * (0.2 * t).sin(),
                    ratio,
                    in_band,
                }) as usize;
            }
            n
        };
        assert_eq!(run(1.2, true), 1);
        assert_eq!(run(0.8, true), 0, "below the floor");
        assert_eq!(run(1.2, false), 0, "not at the celerity");
        // A phase running at an encounter frequency of π/6 rad/s (the ship overtaken every
        // 12 s) never holds the ship: stretches last half a period, across the branch cuts.
        let mut d = CaptureDetector::new(20.0, 0.5);
        for i in 0..4000 {
            let t = i as f64 * 0.25;
            let phase = (std::f64::consts::FRAC_PI_6 * t + 0.1).rem_euclid(std::f64::consts::TAU);
            assert!(!d.push(CaptureSample {
                t,
                phase,
                ratio: 2.0,
                in_band: true,
            }));
        }
        assert!(d.finish().iter().all(|r| *r < 6.6));
    }

    #[test]
    fn onsets_rearm_below_half_the_level() {
        let mut o = Onsets::default();
        let seq = [0.2, 1.1, 1.3, 0.7, 1.2, 0.4, 1.0];
        let n: Vec<bool> = seq.iter().map(|r| o.push(*r)).collect();
        assert_eq!(n, [false, true, false, false, false, false, true]);
    }

    /// In a harmonic roll φ = A sin ωt without sway and yaw the two roll terms add:
    /// (g + z ω²) φ for small φ, as the Circular's excessive-acceleration estimate.
    #[test]
    fn the_lateral_force_of_a_harmonic_roll_adds_gravity_and_inertia() {
        let (a, w, z, g) = (0.1_f64, 0.8, 10.0, 9.81);
        let phi = a;
        let pdot = -w * w * phi;
        let f = lateral_specific_force(0.0, 0.0, 0.0, pdot, phi, z, g);
        let expected = (g * phi.sin() / phi + z * w * w) * phi;
        assert!((f - expected).abs() < 1e-12, "{f} vs {expected}");
        assert!(f > g * phi);
    }

    #[test]
    fn the_failure_angle_is_the_least_of_the_limits() {
        let mut v = vessel();
        let h = Hazards::default();
        v.vanishing_angle = 60f64.to_radians();
        assert!((h.failure_angle(&v) - 40f64.to_radians()).abs() < 1e-12);
        v.downflooding_angle = Some(30f64.to_radians());
        assert!((h.failure_angle(&v) - 30f64.to_radians()).abs() < 1e-12);
        v.vanishing_angle = 25f64.to_radians();
        assert!((h.failure_angle(&v) - 25f64.to_radians()).abs() < 1e-12);
    }
}
