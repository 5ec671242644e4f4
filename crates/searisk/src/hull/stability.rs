//! Righting lever GZ(φ) in calm water and in a regular longitudinal wave, by integration over
//! heeled sections at fixed trim, with the draught adjusted to keep the displacement
//! (free sinkage; free trim is not modelled).
//!
//! In a wave the water surface at station x is ζ_w(x) = (H/2) cos(2π(x − x_c)/λ) above the
//! calm water line (crest at x_c), and the pressure is hydrostatic to that surface: the
//! Froude–Krylov assumption (no Smith effect, no diffraction), as in the IMO second-generation
//! pure-loss and parametric-roll checks.
//!
//! GZ = η_G − η_B with the earth-horizontal coordinate η = y cos φ − z sin φ (y to port, z up
//! from the baseline, φ starboard down): positive GZ rights the ship.

use super::section::{clipped_moments, clipped_moments_chord};
use super::Hull;
use crate::error::{require_in, require_positive, Error, Result};
use crate::numerics::illinois;

/// A regular wave along the ship for GZ in waves.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WaveProfile {
    /// Wave length λ [m].
    pub length: f64,
    /// Wave height H (crest to trough) [m].
    pub height: f64,
    /// Crest position x_c from amidships [m].
    pub crest_x: f64,
}

impl WaveProfile {
    /// Validates the wave.
    pub fn new(length: f64, height: f64, crest_x: f64) -> Result<Self> {
        let length = require_positive("wave length", length, "m")?;
        let height = require_in(
            "wave height",
            height,
            0.0,
            length / 7.0,
            false,
            "m (0 to λ/7, the breaking limit)",
        )?;
        if !crest_x.is_finite() {
            return Err(Error::out_of_range(
                "crest position",
                crest_x,
                "a finite x [m]",
            ));
        }
        Ok(WaveProfile {
            length,
            height,
            crest_x,
        })
    }

    /// Elevation above the calm water line at x [m].
    pub fn elevation(&self, x: f64) -> f64 {
        0.5 * self.height * (2.0 * std::f64::consts::PI * (x - self.crest_x) / self.length).cos()
    }
}

/// The hull's stations prepared for many GZ evaluations: the trapezoid weights are computed
/// once, and within one evaluation sin φ, cos φ and the wave elevation at each station are
/// computed once for the whole draught search (only the area is integrated during the search,
/// the moments once at the root).
#[derive(Debug, Clone)]
pub(crate) struct Stations<'a> {
    hull: &'a Hull,
    weights: Vec<f64>,
}

impl<'a> Stations<'a> {
    pub(crate) fn new(hull: &'a Hull) -> Self {
        Stations {
            hull,
            weights: hull.station_weights(),
        }
    }

    /// Immersed volume and its moments ∫y dV, ∫z dV (with `moments`; else 0) at heel φ given
    /// as (sin φ, cos φ), with the water line at ζ = h + `elevation[i]` at station i.
    fn immersed(
        &self,
        sc: (f64, f64),
        h: f64,
        elevation: &[f64],
        moments: bool,
    ) -> (f64, f64, f64) {
        let (mut v, mut sy, mut sz) = (0.0, 0.0, 0.0);
        for ((s, &wi), &e) in self.hull.sections.iter().zip(&self.weights).zip(elevation) {
            let a = clipped_moments(&s.points, sc, h + e, moments);
            v += wi * a.area;
            sy += wi * a.sy;
            sz += wi * a.sz;
        }
        (v, sy, sz)
    }

    /// GZ [m]: see [`Hull::gz`].
    pub(crate) fn gz(
        &self,
        phi: f64,
        kg: f64,
        volume: f64,
        wave: Option<&WaveProfile>,
    ) -> Result<f64> {
        Ok(self.gz_level(phi, kg, volume, wave, None)?.0)
    }

    /// GZ [m] and the water level h [m] found for it. With a `guess` of h (the level at a
    /// neighbouring heel or wave phase), the draught search takes Newton steps with
    /// dV/dh = Σ w·b (b the water line's chord in each section), kept inside the bracket, to the
    /// same tolerance as the Illinois search (1e-10 relative in volume), and falls back to it
    /// when the steps leave the bracket or do not converge in a few steps. The two searches stop
    /// at different points within the tolerance, so GZ differs between them at round-off level.
    pub(crate) fn gz_level(
        &self,
        phi: f64,
        kg: f64,
        volume: f64,
        wave: Option<&WaveProfile>,
        guess: Option<f64>,
    ) -> Result<(f64, f64)> {
        let sc = phi.sin_cos();
        let (s, c) = sc;
        let (lo0, hi0) = self
            .hull
            .sections
            .iter()
            .flat_map(|s| s.points.iter())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(y, z)| {
                let zeta = z * c + y * s;
                (lo.min(zeta), hi.max(zeta))
            });
        let amp = wave.map_or(0.0, |w| w.height);
        let (lo, hi) = (lo0 - amp, hi0 + amp);
        // The water line at ζ = h + ζ_w(x): the elevation of each station, once.
        let elevation: Vec<f64> = self
            .hull
            .sections
            .iter()
            .map(|s| wave.map_or(0.0, |wv| wv.elevation(s.x)))
            .collect();
        let tol = 1e-10 * volume;
        let newton = guess.and_then(|g| self.newton(sc, &elevation, volume, (lo, hi), g, tol));
        let (h, (v, sy, sz)) = match newton {
            Some(root) => root,
            None => {
                let volume_at = |h: f64| self.immersed(sc, h, &elevation, false).0;
                let v_hi = volume_at(hi);
                if v_hi < volume {
                    return Err(Error::Inconsistent(format!(
                        "the hull cannot float {volume:.1} m³ at heel {:.1}°: it is submerged",
                        phi.to_degrees()
                    )));
                }
                // V(h) − ∇ increases with h: Illinois regula falsi on the bracket (a few
                // iterations instead of bisection's forty), to 1e-10 relative in volume.
                let f = |h: f64| volume_at(h) - volume;
                let h = illinois(f, (lo, f(lo)), (hi, v_hi - volume), 200, |_, fh, lo, hi| {
                    fh.abs() <= tol || hi - lo < 1e-12
                });
                (h, self.immersed(sc, h, &elevation, true))
            }
        };
        let eta_b = (sy * c - sz * s) / v;
        Ok((-kg * s - eta_b, h))
    }

    /// Newton's method for V(h) = ∇ from `h` inside (lo, hi): the root and the immersed
    /// volume and moments there (integrated with each step, as [`Stations::immersed`] would);
    /// None when a step leaves the bracket (narrowed as it goes), the slope vanishes or 8 steps
    /// do not reach `tol`.
    fn newton(
        &self,
        sc: (f64, f64),
        elevation: &[f64],
        volume: f64,
        (mut lo, mut hi): (f64, f64),
        mut h: f64,
        tol: f64,
    ) -> Option<(f64, (f64, f64, f64))> {
        for _ in 0..8 {
            if !(h > lo && h < hi) {
                return None;
            }
            let (mut v, mut sy, mut sz, mut dv) = (0.0, 0.0, 0.0, 0.0);
            for ((s, &wi), &e) in self.hull.sections.iter().zip(&self.weights).zip(elevation) {
                let (a, b) = clipped_moments_chord(&s.points, sc, h + e);
                v += wi * a.area;
                sy += wi * a.sy;
                sz += wi * a.sz;
                dv += wi * b;
            }
            let f = v - volume;
            if f.abs() <= tol {
                return Some((h, (v, sy, sz)));
            }
            if f < 0.0 {
                lo = h;
            } else {
                hi = h;
            }
            if dv.is_nan() || dv <= 0.0 {
                return None;
            }
            h -= f / dv;
        }
        None
    }
}

impl Hull {
    /// GZ [m] at heel φ [rad] for a centre of gravity KG [m] above the baseline and the
    /// displaced volume `volume` [m³], in calm water or in `wave`.
    pub fn gz(&self, phi: f64, kg: f64, volume: f64, wave: Option<&WaveProfile>) -> Result<f64> {
        Stations::new(self).gz(phi, kg, volume, wave)
    }

    /// The GZ curve at the given heel angles [deg] at the design displacement.
    pub fn gz_curve(
        &self,
        kg: f64,
        heels_deg: &[f64],
        wave: Option<&WaveProfile>,
    ) -> Result<Vec<(f64, f64)>> {
        let volume = self.hydrostatics(1.0).volume;
        heels_deg
            .iter()
            .map(|&d| Ok((d, self.gz(d.to_radians(), kg, volume, wave)?)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::Section;

    fn boxhull() -> Hull {
        let s = (0..=20)
            .map(|i| Section::from_half(-44.0 + 4.4 * i as f64, &[(7.1, 0.0), (7.1, 8.0)]))
            .collect();
        Hull::new(s, 2.6).unwrap()
    }

    #[test]
    fn box_gz_follows_the_wall_sided_formula() {
        // GZ = sin φ (GM + ½ BM tan² φ), exact for a wall-sided box before bilge emergence (20°).
        let h = boxhull();
        let hs = h.hydrostatics(1025.0);
        let kg = 4.0;
        let gm = hs.km_t - kg;
        for d in [1.0, 5.0, 10.0, 15.0, 19.0] {
            let phi = f64::to_radians(d);
            let gz = h.gz(phi, kg, hs.volume, None).unwrap();
            let exact = phi.sin() * (gm + 0.5 * hs.bm_t * phi.tan().powi(2));
            assert!((gz - exact).abs() < 1e-8, "{d}°: {gz} vs {exact}");
        }
        assert!(h.gz(0.0, kg, hs.volume, None).unwrap().abs() < 1e-12);
    }

    #[test]
    fn zero_height_wave_is_calm_water_and_a_crest_amidships_reduces_gz() {
        // A typical fine hull, built section by section: a wall-sided midbody over the middle
        // 40 % (B 25 m) and V-shaped ends below the waterline with 35° flare above, tapering
        // to the ends. T 8 m, D 15 m, L 150 m.
        let (l, t, d) = (150.0, 8.0, 15.0);
        let sections = (0..=40)
            .map(|i| {
                let xi: f64 = -1.0 + i as f64 / 20.0;
                let b = 12.5 * (1.0 - ((xi.abs() - 0.4).max(0.0) / 0.6).powi(2)).max(0.02);
                let half = if xi.abs() <= 0.4 {
                    vec![(0.0, 0.0), (b, 0.0), (b, d)]
                } else {
                    let flare = 35f64.to_radians().tan() * (xi.abs() - 0.4) / 0.6;
                    vec![(0.0, 0.0), (b, t), (b + flare * (d - t), d)]
                };
                Section::from_half(0.5 * l * xi, &half)
            })
            .collect();
        let h = Hull::new(sections, t).unwrap();
        let kg = 9.0;
        let heels = [5.0, 15.0, 30.0];
        let calm = h.gz_curve(kg, &heels, None).unwrap();
        let flat = h
            .gz_curve(
                kg,
                &heels,
                Some(&WaveProfile::new(150.0, 0.0, 0.0).unwrap()),
            )
            .unwrap();
        for (a, b) in calm.iter().zip(&flat) {
            assert!((a.1 - b.1).abs() < 1e-12);
        }
        let crest = h
            .gz_curve(
                kg,
                &heels,
                Some(&WaveProfile::new(150.0, 150.0 / 20.0, 0.0).unwrap()),
            )
            .unwrap();
        for (c, w) in calm.iter().zip(&crest) {
            assert!(
                w.1 < c.1,
                "crest amidships {}°: {} vs calm {}",
                c.0,
                w.1,
                c.1
            );
        }
        // Moving the crest by a whole wave length changes nothing.
        let shifted = h
            .gz_curve(
                kg,
                &heels,
                Some(&WaveProfile::new(150.0, 150.0 / 20.0, 150.0).unwrap()),
            )
            .unwrap();
        for (a, b) in crest.iter().zip(&shifted) {
            assert!((a.1 - b.1).abs() < 1e-9);
        }
        assert!(WaveProfile::new(88.0, 20.0, 0.0).is_err());
    }
}
