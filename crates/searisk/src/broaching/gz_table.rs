//! GZ in a regular wave as a table over heel φ and the wave's phase along the ship, for the
//! time-domain models: computed once from the hull (Froude–Krylov, free sinkage,
//! `Hull::gz`), then interpolated bilinearly, periodic in the phase and odd in φ.
//!
//! The table is for the wave length *along the ship*: at heading χ a caller passes λ/|cos χ|
//! (the usual simplification for GZ in oblique following seas).

use crate::error::Result;
use crate::hull::stability::{Stations, WaveProfile};
use crate::hull::Hull;

/// GZ(φ, phase) [m] for one wave.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GzTable {
    heels: Vec<f64>,
    phases: usize,
    /// `gz[i][j]` at heel i with amidships j/phases of a wave length ahead of (forward of) the crest.
    gz: Vec<Vec<f64>>,
}

impl GzTable {
    /// The table for a hull with KG [m], wave length λ along the ship and height H [m], at
    /// heels 0…φ_max [rad] in `n_heel` steps and `phases` crest positions over one λ.
    pub fn new(
        hull: &Hull,
        kg: f64,
        wave_length: f64,
        wave_height: f64,
        phi_max: f64,
        n_heel: usize,
        phases: usize,
    ) -> Result<Self> {
        let volume = hull.hydrostatics(1.0).volume;
        let stations = Stations::new(hull);
        let heels: Vec<f64> = (0..=n_heel)
            .map(|i| phi_max * i as f64 / n_heel as f64)
            .collect();
        let mut gz = Vec::with_capacity(heels.len());
        // The water levels of the previous row, to start each draught search near its root:
        // from the previous phase, corrected by the change between the same phases one heel
        // step lower (Stations::gz_level; round-off-level differences from a cold search).
        let mut below: Option<Vec<f64>> = None;
        // A hull symmetric fore and aft has GZ(φ, phase) = GZ(φ, −phase) (the crest mirrored
        // about amidships; trim is fixed): phases 0…N/2 are computed and the others mirrored.
        // The check allows round-off (generated hulls are symmetric to about 1e-16 of L), so
        // the mirrored values differ from computed ones at round-off level only.
        let computed = if hull.is_fore_aft_symmetric(1e-12) {
            phases / 2 + 1
        } else {
            phases
        };
        for &phi in &heels {
            let mut row = Vec::with_capacity(phases);
            if phi == 0.0 {
                // Upright GZ is zero by symmetry (the computed one is round-off).
                row.resize(phases, 0.0);
                gz.push(row);
                continue;
            }
            let mut levels: Vec<f64> = Vec::with_capacity(phases);
            for j in 0..computed.min(phases) {
                // Amidships j/phases of a wave length ahead of the crest.
                let crest = -wave_length * j as f64 / phases as f64;
                let w = WaveProfile::new(wave_length, wave_height, crest)?;
                let guess = match (levels.last(), &below) {
                    (Some(&h), Some(b)) => Some(h + b[j] - b[j - 1]),
                    (Some(&h), None) => Some(h),
                    (None, Some(b)) => Some(b[0]),
                    (None, None) => None,
                };
                let (g, h) = stations.gz_level(phi, kg, volume, Some(&w), guess)?;
                row.push(g);
                levels.push(h);
            }
            for j in row.len()..phases {
                row.push(row[phases - j]);
            }
            below = Some(levels);
            gz.push(row);
        }
        Ok(GzTable { heels, phases, gz })
    }

    /// GZ [m] at heel φ [rad] with amidships `phase` wave lengths ahead of the crest (any real;
    /// periodic).
    pub fn gz(&self, phi: f64, phase: f64) -> f64 {
        let s = phi.signum();
        let a = phi.abs();
        let n = self.heels.len() - 1;
        let step = self.heels[n] / n as f64;
        let fi = (a / step).min(n as f64 - 1e-12);
        let i = fi.floor() as usize;
        let ti = fi - i as f64;
        let fp = phase.rem_euclid(1.0) * self.phases as f64;
        let j = (fp.floor() as usize) % self.phases;
        let tj = fp - fp.floor();
        let j1 = (j + 1) % self.phases;
        let v = |ii: usize, jj: usize| self.gz[ii][jj];
        let i1 = (i + 1).min(n);
        let g = (1.0 - ti) * ((1.0 - tj) * v(i, j) + tj * v(i, j1))
            + ti * ((1.0 - tj) * v(i1, j) + tj * v(i1, j1));
        s * g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::{Ship, SSC3_TOML};

    #[test]
    fn table_reproduces_direct_gz_at_nodes_and_between_them() {
        // The built-in SuperSeaCat 3 with its generated V hull.
        let h = Ship::from_toml(SSC3_TOML)
            .unwrap()
            .generated_hull()
            .unwrap()
            .unwrap();
        let (lam, hh, kg) = (88.0, 4.4, 6.5);
        let t = GzTable::new(&h, kg, lam, hh, 60f64.to_radians(), 30, 24).unwrap();
        let vol = h.hydrostatics(1.0).volume;
        let direct = |phi: f64, phase: f64| {
            let w = WaveProfile::new(lam, hh, -phase * lam).unwrap();
            h.gz(phi, kg, vol, Some(&w)).unwrap()
        };
        // The generated hull is symmetric fore and aft (to round-off): phases past 12 are
        // mirrored, and agree with direct values as well as computed ones.
        assert!(h.is_fore_aft_symmetric(1e-12));
        let mut skew = h.clone();
        skew.sections[3].points[5].0 += 1e-6;
        assert!(!skew.is_fore_aft_symmetric(1e-12));
        // Nodes.
        for (phi, j) in [
            (10f64.to_radians(), 0),
            (30f64.to_radians(), 6),
            (50f64.to_radians(), 13),
            (20f64.to_radians(), 19),
        ] {
            let ph = j as f64 / 24.0;
            assert!((t.gz(phi, ph) - direct(phi, ph)).abs() < 1e-9);
        }
        // Between nodes: within 2 % of the GZ scale.
        let scale = direct(30f64.to_radians(), 0.0).abs();
        for (phi, ph) in [(11.3f64.to_radians(), 0.13), (27.7f64.to_radians(), 0.61)] {
            assert!(
                (t.gz(phi, ph) - direct(phi, ph)).abs() < 0.02 * scale,
                "{phi} {ph}"
            );
        }
        // Odd in heel, periodic in phase.
        assert!((t.gz(-0.3, 0.2) + t.gz(0.3, 0.2)).abs() < 1e-12);
        assert!((t.gz(0.3, 1.2) - t.gz(0.3, 0.2)).abs() < 1e-9);
        assert!(t.gz(0.0, 0.4).abs() < 1e-12);
    }
}
