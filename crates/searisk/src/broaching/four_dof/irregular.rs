//! The surge–sway–roll–yaw model in an irregular, long- or short-crested sea
//! (docs/dynamic-stability.md, "Irregular seas"; docs/decisions.md#d-dsa-1, #d-dsa-2).
//!
//! **Wave loads.** The Froude–Krylov loads and the wave surge force of [`super::super::wave_forces`]
//! summed over the components of a [`SeaRealisation`]: component j, met at the heading
//! χ_j = χ − μ_j, acts on a section at x (from O) with the phase ψ_j + q_j x, q_j = k_j cos χ_j,
//! ψ_j = k_j(X cos μ_j + Y sin μ_j) − ω_j t + ε_j (X, Y: O in the wave frame). Its station sums
//! are Im(e^{iψ_j} I(q_j)) with I(q) = Σ_s w_s e^{−k d_s/2} (1, x_s, z_s) e^{iq x_s}, which
//! depend on the state only through cos χ_j: they are tabulated once per realisation over
//! cos χ_j ∈ [−1, 1] (linear interpolation in phase steps of at most 1/16 rad for waves longer
//! than about half the ship, coarser for the shorter ones, whose loads are small: the summed
//! loads are within 0.1 % of the direct sums, tested) and each step costs one `sin_cos` and a
//! few products per component.
//!
//! **Restoring in waves.** GZ in the *effective wave* of Grim (1961): the least-squares fit of a
//! wave of length L along the ship to the elevation over −L/2 … L/2 about amidships,
//! ζ_eff(x) = A_c cos Kx + A_s sin Kx (K = 2π/L), whose coefficients are, per component of
//! along-ship wave number q, C(q) = sinc((q − K)L/2) + sinc((q + K)L/2) and
//! S(q) = sinc((q − K)L/2) − sinc((q + K)L/2) times its cosine and sine parts (no singular point:
//! C(K) = S(K) = 1, and a regular wave of length L dead astern is its own effective wave). GZ
//! comes from tables in regular waves of length L along the ship at effective heights
//! 0, 0.02L, …, 0.12L (interpolated linearly in the height, clamped above).
//!
//! The steering inflow takes the orbital velocity along the ship at the steering device,
//! Σ_j −a_j ω_j e^{k_j z_s} cos(ψ_j + q_j x_s) cos χ_j. As in regular waves, diffraction and the
//! waves' effect on the manoeuvring derivatives are not included.

use nalgebra::Vector3;

use super::equations::{forces, WaveTerms};
use super::{gz_heel_steps, Vessel, GZ_PHASES};
use crate::broaching::gz_table::GzTable;
use crate::broaching::integrate::Dynamics;
use crate::broaching::wave_forces::WaveLoads;
use crate::error::{require_in, Result};
use crate::waves::realisation::SeaRealisation;

/// Most table nodes on each side of cos χ_j = 0.
const MAX_HALF: usize = 128;

/// Σ_s w_s (1, x_s, z_s) e^{iq x_s} into row[0..6] as (re, im) pairs; on evenly spaced stations
/// by one rotation per station from two `sin_cos` (as [`crate::broaching::wave_forces`] does).
fn station_sums(weights: &[(f64, f64, f64)], spacing: Option<f64>, q: f64, row: &mut [f64; 12]) {
    let mut add = |x: f64, w: f64, dz: f64, s: f64, c: f64| {
        row[0] += w * c;
        row[1] += w * s;
        row[2] += w * x * c;
        row[3] += w * x * s;
        row[4] += w * dz * c;
        row[5] += w * dz * s;
    };
    match (spacing, weights.first()) {
        (Some(dx), Some(&(x0, _, _))) => {
            let (mut s, mut c) = (q * x0).sin_cos();
            let (sd, cd) = (q * dx).sin_cos();
            for &(x, w, dz) in weights {
                add(x, w, dz, s, c);
                (s, c) = (s * cd + c * sd, c * cd - s * sd);
            }
        }
        _ => {
            for &(x, w, dz) in weights {
                let (s, c) = (q * x).sin_cos();
                add(x, w, dz, s, c);
            }
        }
    }
}

/// Effective-wave heights of the GZ tables, as fractions of L.
const GZ_HEIGHT_STEP: f64 = 0.02;
const GZ_HEIGHTS: usize = 6;

/// GZ in Grim's effective wave over its height and phase, for one vessel (the same for every
/// sea state and heading: computed once).
#[derive(Debug, Clone)]
pub struct EffectiveWaveGz {
    step: f64,
    tables: Vec<GzTable>,
}

impl EffectiveWaveGz {
    /// GZ [m] at heel φ [rad] in an effective wave of height H [m] with amidships `phase` wave
    /// lengths ahead of its crest.
    pub fn gz(&self, phi: f64, height: f64, phase: f64) -> f64 {
        let n = self.tables.len() - 1;
        let f = (height / self.step).clamp(0.0, n as f64);
        let i = (f.floor() as usize).min(n - 1);
        let t = f - i as f64;
        (1.0 - t) * self.tables[i].gz(phi, phase) + t * self.tables[i + 1].gz(phi, phase)
    }

    /// The largest tabulated height [m]; higher effective waves take its GZ.
    pub fn max_height(&self) -> f64 {
        self.step * (self.tables.len() - 1) as f64
    }
}

/// One component's data for the loads.
#[derive(Debug, Clone)]
struct ComponentForces {
    k: f64,
    amplitude: f64,
    cos_mu: f64,
    sin_mu: f64,
    /// ψ at X = Y = 0 is −ωt + ε.
    omega: f64,
    phase: f64,
    /// ρgka [N/m³].
    scale: f64,
    /// aω e^{k z_s} [m/s].
    orbital: f64,
    /// Rows over cos χ_j = −1 + m·du: [I₀, I₁, I_z, e^{iqx_s}, G_c, G_s] as (re, im) pairs.
    table: Vec<[f64; 12]>,
    du: f64,
}

/// A sea realisation prepared for one vessel and commanded heading.
#[derive(Debug, Clone)]
pub struct IrregularCase<'a> {
    /// Commanded heading χ_c [rad] from the mean wave direction (0: waves from dead astern).
    pub heading: f64,
    components: Vec<ComponentForces>,
    gz: &'a EffectiveWaveGz,
    length: f64,
}

/// The wave terms at one instant before the ramp: loads, orbital velocity along the ship at the
/// steering, and the effective wave (height [m], phase of amidships ahead of its crest).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IrregularWave {
    /// Froude–Krylov loads.
    pub loads: WaveLoads,
    /// Orbital velocity along the ship at the steering device [m/s].
    pub orbital_along: f64,
    /// Effective wave height H_eff [m].
    pub effective_height: f64,
    /// Amidships this many effective wave lengths (L) ahead of the effective crest.
    pub effective_phase: f64,
    /// Envelope of the surge force [N]: |Σ_j X_j e^{i·}|, the modulus of the complex surge
    /// force whose imaginary part is X_W (for a regular wave its amplitude f, wherever the ship
    /// is on it).
    pub surge_envelope: f64,
    /// The real part of the complex surge force F whose imaginary part is X_W [N]: its phase
    /// is atan2(X_W, this).
    pub surge_re: f64,
    /// Local wave number of the surge force along the ship's heading [rad/m]: the rate of its
    /// phase θ = arg F, F = Σ_j F_j the complex surge force, along the track:
    /// ∂θ/∂s = Re(F̄ Σ_j q_j F_j)/|F|² (q_j = k_j cos χ_j). For a regular wave k cos χ; 0 where
    /// the envelope vanishes.
    pub local_wave_number: f64,
    /// Local frequency of the surge force at a fixed point [rad/s]: −∂θ/∂t = Re(F̄ Σ_j ω_j F_j)
    /// /|F|²; for a regular wave ω. The local celerity along the track is its ratio to
    /// [`Self::local_wave_number`] (Spyrou, Belenky, Themelis & Weems 2014, *Nonlinear
    /// Dynamics* 78: the instantaneous celerity of the wave the ship rides on).
    pub local_frequency: f64,
}

impl IrregularWave {
    /// The local wave length along the track [m] (infinite where it is undefined).
    pub fn local_wave_length(&self) -> f64 {
        if self.local_wave_number.abs() > 0.0 {
            2.0 * std::f64::consts::PI / self.local_wave_number.abs()
        } else {
            f64::INFINITY
        }
    }

    /// The local celerity along the track [m/s] (0 where it is undefined).
    pub fn local_celerity(&self) -> f64 {
        if self.local_wave_number.abs() > 0.0 {
            self.local_frequency / self.local_wave_number
        } else {
            0.0
        }
    }
}

fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

impl Vessel {
    /// The GZ tables of the effective wave ([`EffectiveWaveGz`]).
    pub fn effective_wave_gz(&self) -> Result<EffectiveWaveGz> {
        let step = GZ_HEIGHT_STEP * self.length;
        let tables = (0..=GZ_HEIGHTS)
            .map(|i| {
                GzTable::new(
                    &self.hull,
                    self.kg,
                    self.length,
                    step * i as f64,
                    90f64.to_radians(),
                    gz_heel_steps(),
                    GZ_PHASES,
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(EffectiveWaveGz { step, tables })
    }

    /// The realisation `sea` met at the commanded heading χ_c [rad] (0: waves from dead astern,
    /// the mean direction).
    pub fn prepare_irregular<'a>(
        &self,
        sea: &SeaRealisation,
        heading: f64,
        gz: &'a EffectiveWaveGz,
    ) -> Result<IrregularCase<'a>> {
        let heading = require_in(
            "heading",
            heading,
            -std::f64::consts::PI,
            std::f64::consts::PI,
            false,
            "rad (−180° to 180°)",
        )?;
        let l = self.length;
        let big_k = 2.0 * std::f64::consts::PI / l;
        let st = &self.steering;
        let xs = st.x - self.origin_x;
        let stations = self.waves.stations();
        let spacing = crate::broaching::wave_forces::even_spacing(stations);
        let span = stations
            .iter()
            .map(|s| s.0.abs())
            .fold(xs.abs(), f64::max)
            .max(self.origin_x.abs() + 0.5 * l);
        let components = sea
            .components
            .iter()
            .map(|c| {
                let k = c.k;
                // Phase steps k·span·du ≤ 1/16 rad.
                // An odd count puts cos χ_j = 0 (beam seas) and ±1 on nodes. Phase steps
                // k·span·du ≤ 1/16 rad up to MAX_HALF nodes a side (waves down to about L/2
                // on the SuperSeaCat 3); shorter waves, whose loads are small (attenuated by
                // e^{−kd/2} and cancelling along the hull), take coarser steps: the test
                // `tabulated_loads_match_the_direct_sums_in_a_short_crested_sea` bounds the
                // error on the sum.
                let half = ((16.0 * k * span).ceil() as usize).clamp(16, MAX_HALF);
                let nodes = 2 * half + 1;
                let du = 1.0 / half as f64;
                let weights: Vec<(f64, f64, f64)> = stations
                    .iter()
                    .map(|&(x, sw, d, dz)| (x, sw * (-0.5 * k * d).exp(), dz))
                    .collect();
                let table = (0..nodes)
                    .map(|m| {
                        let u = (m as f64 - half as f64) / half as f64;
                        let q = k * u;
                        let mut row = [0.0; 12];
                        station_sums(&weights, spacing, q, &mut row);
                        let (s, c) = (q * xs).sin_cos();
                        row[6] = c;
                        row[7] = s;
                        // Grim's factors about amidships (x = −x_O from O).
                        let half = 0.5 * l;
                        let (a, b) = (sinc((q - big_k) * half), sinc((q + big_k) * half));
                        let (s, c) = (-q * self.origin_x).sin_cos();
                        row[8] = (a + b) * c;
                        row[9] = (a + b) * s;
                        row[10] = (a - b) * c;
                        row[11] = (a - b) * s;
                        row
                    })
                    .collect();
                let (sin_mu, cos_mu) = c.direction.sin_cos();
                ComponentForces {
                    k,
                    amplitude: c.amplitude,
                    cos_mu,
                    sin_mu,
                    omega: c.omega,
                    phase: c.phase,
                    scale: self.rho * self.g * k * c.amplitude,
                    orbital: c.amplitude * c.omega * (k * st.z).exp(),
                    table,
                    du,
                }
            })
            .collect();
        Ok(IrregularCase {
            heading,
            components,
            gz,
            length: l,
        })
    }
}

impl IrregularCase<'_> {
    /// The wave terms with O at (X, Y) [m] in the wave frame, heading χ [rad], time t [s].
    pub fn wave(&self, t: f64, x: f64, y: f64, chi: f64) -> IrregularWave {
        let (s_chi, c_chi) = chi.sin_cos();
        let (mut surge, mut sway, mut roll, mut yaw) = (0.0, 0.0, 0.0, 0.0);
        let (mut orbital, mut ac, mut as_) = (0.0, 0.0, 0.0);
        let mut surge_re = 0.0;
        // Σ q_j F_j and Σ ω_j F_j of the complex surge force F = Σ F_j (re, im).
        let (mut qf_re, mut qf_im, mut wf_re, mut wf_im) = (0.0, 0.0, 0.0, 0.0);
        for c in &self.components {
            let psi = c.k * (x * c.cos_mu + y * c.sin_mu) - c.omega * t + c.phase;
            let (sp, cp) = psi.sin_cos();
            // cos and sin of χ − μ.
            let cj = c_chi * c.cos_mu + s_chi * c.sin_mu;
            let sj = s_chi * c.cos_mu - c_chi * c.sin_mu;
            let f = ((cj + 1.0) / c.du).clamp(0.0, (c.table.len() - 1) as f64);
            let m = (f.floor() as usize).min(c.table.len() - 2);
            let w = f - m as f64;
            let (r0, r1) = (&c.table[m], &c.table[m + 1]);
            let at = |i: usize| r0[i] + w * (r1[i] - r0[i]);
            // Im(e^{iψ}(a + ib)) = a sin ψ + b cos ψ; Re = a cos ψ − b sin ψ.
            let im = |i: usize| at(i) * sp + at(i + 1) * cp;
            let re = |i: usize| at(i) * cp - at(i + 1) * sp;
            let (i0, i1, iz) = (im(0), im(2), im(4));
            let (f_im, f_re) = (-c.scale * cj * i0, -c.scale * cj * re(0));
            surge += f_im;
            surge_re += f_re;
            let q = c.k * cj;
            qf_re += q * f_re;
            qf_im += q * f_im;
            wf_re += c.omega * f_re;
            wf_im += c.omega * f_im;
            sway += c.scale * sj * i0;
            yaw += c.scale * sj * i1;
            roll -= c.scale * sj * iz;
            orbital -= c.orbital * re(6) * cj;
            ac -= c.amplitude * re(8);
            as_ += c.amplitude * im(10);
        }
        let theta = as_.atan2(ac);
        // ∂F/∂s = iQ, ∂F/∂t = −iW (ψ_j = … + q_j s − ω_j t), so ∂θ/∂s = Re(F̄Q)/|F|² and
        // −∂θ/∂t = Re(F̄W)/|F|².
        let norm = surge_re * surge_re + surge * surge;
        let (local_wave_number, local_frequency) = if norm > 0.0 {
            (
                (surge_re * qf_re + surge * qf_im) / norm,
                (surge_re * wf_re + surge * wf_im) / norm,
            )
        } else {
            (0.0, 0.0)
        };
        IrregularWave {
            loads: WaveLoads {
                surge,
                sway,
                roll,
                yaw,
            },
            orbital_along: orbital,
            effective_height: 2.0 * ac.hypot(as_),
            effective_phase: -theta / (2.0 * std::f64::consts::PI),
            surge_envelope: surge_re.hypot(surge),
            surge_re,
            local_wave_number,
            local_frequency,
        }
    }

    /// The ship length L of the effective wave [m].
    pub fn effective_wave_length(&self) -> f64 {
        self.length
    }
}

/// The equations of one irregular-sea run; states (X, Y, u, v, p, r, φ, χ, δ): O's position in
/// the wave frame [m], the motions and deflection as in the regular model.
pub(crate) struct IrregularEquations<'a> {
    pub(crate) vessel: &'a Vessel,
    pub(crate) case: &'a IrregularCase<'a>,
    pub(crate) rate: f64,
    pub(crate) ramp: f64,
    pub(crate) roll_speed_damping: f64,
}

impl IrregularEquations<'_> {
    /// The right-hand side with the wave terms `w` at (t, y) already evaluated
    /// ([`IrregularCase::wave`]), for callers that need the wave themselves (the event tests of
    /// the direct stability assessment): one evaluation serves both.
    pub(crate) fn rhs_in_wave(&self, t: f64, y: &[f64; 9], w: &IrregularWave, dy: &mut [f64; 9]) {
        let [_, _, u, v, p, r, phi, chi, delta] = *y;
        let vs = self.vessel;
        let s = if self.ramp > 0.0 {
            (t / self.ramp).min(1.0)
        } else {
            1.0
        };
        let terms = WaveTerms {
            loads: WaveLoads {
                surge: s * w.loads.surge,
                sway: s * w.loads.sway,
                roll: s * w.loads.roll,
                yaw: s * w.loads.yaw,
            },
            orbital_along: s * w.orbital_along,
            gz: self
                .case
                .gz
                .gz(phi, s * w.effective_height, w.effective_phase),
        };
        let [fx, fy, fk, fn_] = forces(
            vs,
            self.rate,
            self.roll_speed_damping,
            [u, v, p, r, phi],
            delta,
            &terms,
        );
        let a = vs.inverse * Vector3::new(fy, fk, fn_);
        let (sc, cc) = chi.sin_cos();
        dy[0] = u * cc - v * sc;
        dy[1] = u * sc + v * cc;
        dy[2] = fx / vs.surge.mass;
        dy[3] = a[0];
        dy[4] = a[1];
        dy[5] = a[2];
        dy[6] = p;
        dy[7] = r;
        let st = &vs.steering;
        dy[8] = st.rate(delta, st.command(chi - self.case.heading, r));
    }
}

impl Dynamics<9> for IrregularEquations<'_> {
    fn rhs(&self, t: f64, y: &[f64; 9], dy: &mut [f64; 9]) {
        let w = self.case.wave(t, y[0], y[1], y[7]);
        self.rhs_in_wave(t, y, &w, dy);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::broaching::four_dof::ssc3_vessel as vessel;

    /// One component is a regular wave: the loads equal the regular model's at every heading
    /// and position (ξ = X cos μ + … − ct + ε/k is the regular model's position from a trough),
    /// within the table's interpolation error.
    #[test]
    fn one_component_gives_the_regular_wave_loads() {
        let v = vessel();
        let gz = v.effective_wave_gz().unwrap();
        let (lam, h) = (132.0, 6.0);
        let sea = SeaRealisation::regular(lam, h, v.g).unwrap();
        let regular = v.waves.in_wave(lam, h);
        let big = regular.loads(0.0, 0.25 * lam).surge.abs();
        for chi in [0.0, 0.3, -0.7, 1.2, 2.5] {
            let case = v.prepare_irregular(&sea, chi, &gz).unwrap();
            for (t, x, y) in [(0.0, 10.0, 3.0), (17.0, 250.0, -40.0), (3.3, -77.0, 0.0)] {
                let c = (v.g / sea.components[0].k).sqrt();
                let xi = x - c * t;
                let a = case.wave(t, x, y, chi).loads;
                let b = regular.loads(chi, xi);
                for (p, q) in [
                    (a.surge, b.surge),
                    (a.sway, b.sway),
                    (a.yaw / 88.0, b.yaw / 88.0),
                    (a.roll, b.roll),
                ] {
                    assert!((p - q).abs() < 2e-3 * big, "χ {chi}, t {t}: {p} vs {q}");
                }
            }
        }
    }

    /// The tabulated loads against the direct sums over components and stations, in a
    /// short-crested sea of short waves (T_p 6 s: most components shorter than L/3) at
    /// several headings and instants: within 0.1 % of the largest load of each kind.
    #[test]
    fn tabulated_loads_match_the_direct_sums_in_a_short_crested_sea() {
        use crate::waves::spectrum::Period;
        let v = vessel();
        let gz = v.effective_wave_gz().unwrap();
        let sp = crate::waves::Spectrum::jonswap(3.0, Period::Peak(6.0), 3.3).unwrap();
        let sea = SeaRealisation::new(&sp, crate::waves::Spreading::cos_n(2).ok(), 200, v.g, 3, 0)
            .unwrap();
        let direct = |t: f64, x: f64, y: f64, chi: f64| {
            let mut out = [0.0; 4];
            for c in &sea.components {
                let f = v
                    .waves
                    .in_wave(2.0 * std::f64::consts::PI / c.k, 2.0 * c.amplitude);
                let xi = c.psi(x, y, t) / c.k;
                let w = f.loads(chi - c.direction, xi);
                out[0] += w.surge;
                out[1] += w.sway;
                out[2] += w.roll;
                out[3] += w.yaw;
            }
            out
        };
        let mut worst = [0.0f64; 4];
        let mut big = [0.0f64; 4];
        for chi in [0.0, 0.4, 1.1, 2.0] {
            let case = v.prepare_irregular(&sea, chi, &gz).unwrap();
            for i in 0..40 {
                let (t, x, y) = (7.3 * i as f64, 11.0 * i as f64, -3.0 * i as f64);
                let a = case.wave(t, x, y, chi).loads;
                let b = direct(t, x, y, chi);
                for (k, (p, q)) in [a.surge, a.sway, a.roll, a.yaw].iter().zip(b).enumerate() {
                    worst[k] = worst[k].max((p - q).abs());
                    big[k] = big[k].max(q.abs());
                }
            }
        }
        for k in 0..4 {
            assert!(
                worst[k] < 1e-3 * big[k],
                "load {k}: {} of {}",
                worst[k],
                big[k]
            );
        }
    }

    /// In a regular wave dead astern the surge envelope is the wave's surge force amplitude f,
    /// wherever the ship is on the wave.
    #[test]
    fn the_surge_envelope_of_a_regular_wave_is_its_amplitude() {
        let v = vessel();
        let gz = v.effective_wave_gz().unwrap();
        let (lam, h) = (132.0, 6.0);
        let f = v.surge_force(lam, h).unwrap();
        let case = v
            .prepare_irregular(&SeaRealisation::regular(lam, h, v.g).unwrap(), 0.0, &gz)
            .unwrap();
        for x in [0.0, 17.0, 40.0, 99.0] {
            let w = case.wave(3.0, x, 0.0, 0.0);
            assert!(
                (w.surge_envelope / f - 1.0).abs() < 2e-3,
                "{} vs {f}",
                w.surge_envelope
            );
            assert!(w.loads.surge.abs() <= w.surge_envelope * (1.0 + 1e-12));
        }
    }

    /// The local wave number and frequency of the surge force are those of the wave in a
    /// regular sea, at any heading (k cos χ along the track, ω at a point: the apparent celerity
    /// c/cos χ); in two waves they follow the larger one's phase, and they are finite where
    /// the force vanishes.
    #[test]
    fn the_local_wave_of_a_regular_sea_is_the_wave() {
        let v = vessel();
        let gz = v.effective_wave_gz().unwrap();
        let (lam, h) = (176.0, 6.0);
        let sea = SeaRealisation::regular(lam, h, v.g).unwrap();
        let k = 2.0 * std::f64::consts::PI / lam;
        let omega = (v.g * k).sqrt();
        for chi in [0.0, 0.4, -0.9] {
            let case = v.prepare_irregular(&sea, chi, &gz).unwrap();
            for (t, x) in [(0.0, 0.0), (3.1, 40.0), (11.0, -70.0)] {
                let w = case.wave(t, x, 5.0, chi);
                assert!((w.local_wave_number - k * f64::cos(chi)).abs() < 1e-9 * k);
                assert!((w.local_frequency - omega).abs() < 1e-9 * omega);
                let c = omega / k / f64::cos(chi);
                assert!((w.local_celerity() - c).abs() < 1e-6 * c);
                assert!((w.local_wave_length() - lam / f64::cos(chi)).abs() < 1e-6 * lam);
            }
        }
        let calm = IrregularWave {
            loads: WaveLoads::default(),
            orbital_along: 0.0,
            effective_height: 0.0,
            effective_phase: 0.0,
            surge_envelope: 0.0,
            surge_re: 0.0,
            local_wave_number: 0.0,
            local_frequency: 0.0,
        };
        assert_eq!(calm.local_celerity(), 0.0);
        assert!(calm.local_wave_length().is_infinite());
    }

    /// Grim's effective wave of a regular wave of length L dead astern is the wave itself:
    /// height H and the crest where the wave has it.
    #[test]
    fn a_wave_of_ship_length_is_its_own_effective_wave() {
        let v = vessel();
        let gz = v.effective_wave_gz().unwrap();
        let sea = SeaRealisation::regular(v.length, 5.0, v.g).unwrap();
        let case = v.prepare_irregular(&sea, 0.0, &gz).unwrap();
        for x in [0.0, 20.0, 61.0] {
            let w = case.wave(0.0, x, 0.0, 0.0);
            assert!(
                (w.effective_height - 5.0).abs() < 1e-9,
                "{}",
                w.effective_height
            );
            // The regular model's phase: amidships (ξ − x_O) from the trough, minus one half.
            let expected = ((x - v.origin_x) / v.length - 0.5).rem_euclid(1.0);
            let got = w.effective_phase.rem_euclid(1.0);
            let d = (got - expected).abs();
            assert!(d.min(1.0 - d) < 1e-9, "x {x}: {got} vs {expected}");
        }
        // Beam seas: the elevation is uniform along the ship; no effective wave of length L.
        let beam = v
            .prepare_irregular(&sea, std::f64::consts::FRAC_PI_2, &gz)
            .unwrap();
        let h = beam
            .wave(0.0, 0.0, 13.0, std::f64::consts::FRAC_PI_2)
            .effective_height;
        assert!(h < 1e-9, "{h}");
    }
}
