//! Upright hydrostatics by integration over the stations (trapezoid rule in x, exact polygon
//! areas in each section): volume, displacement, LCB, KB, waterplane area and C_wp, transverse
//! BM = I_T/∇ with I_T = (2/3)∫b³dx, KM, GM, and the sectional areas.

use super::Hull;

/// Upright hydrostatics at the design draught.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Hydrostatics {
    /// Displaced volume ∇ [m³].
    pub volume: f64,
    /// Displacement ρ∇ [kg].
    pub displacement: f64,
    /// LCB from amidships, forward positive [m].
    pub lcb: f64,
    /// KB above the baseline [m].
    pub kb: f64,
    /// Transverse metacentric radius BM_T [m].
    pub bm_t: f64,
    /// KM_T = KB + BM_T [m].
    pub km_t: f64,
    /// Waterplane area [m²].
    pub waterplane_area: f64,
    /// Waterplane coefficient A_wp/(L B) [-].
    pub waterplane_coefficient: f64,
    /// Block coefficient ∇/(L B T) [-].
    pub block_coefficient: f64,
    /// Largest waterline breadth B [m].
    pub breadth: f64,
    /// Sectional areas (x, A) [m, m²].
    pub sectional_areas: Vec<(f64, f64)>,
}

/// One station's upright underwater data, for the wave-force integrals.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StationData {
    /// x from amidships [m].
    pub x: f64,
    /// Trapezoid weight of the station for ∫ dx [m].
    pub weight: f64,
    /// Submerged sectional area S [m²].
    pub area: f64,
    /// Sectional draught d (design water line to the section's lowest point) [m].
    pub draught: f64,
    /// Height of the submerged area's centroid above the baseline [m] (the design draught
    /// for an empty section).
    pub centroid_z: f64,
}

impl Hull {
    /// Upright underwater data of every station at the design draught.
    pub fn station_data(&self) -> Vec<StationData> {
        self.sections
            .iter()
            .zip(self.station_weights())
            .map(|(s, weight)| {
                let a = s.submerged(0.0, self.draught);
                let zmin = s.points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
                StationData {
                    x: s.x,
                    weight,
                    area: a.area,
                    draught: (self.draught - zmin).max(0.0),
                    centroid_z: a.centroid().map_or(self.draught, |c| c.1),
                }
            })
            .collect()
    }

    /// Upright hydrostatics at the design draught in water of density ρ [kg/m³].
    pub fn hydrostatics(&self, rho: f64) -> Hydrostatics {
        let t = self.draught;
        let w = self.station_weights();
        let (mut v, mut mx, mut mz, mut awp, mut it, mut bmax) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0f64);
        let mut sectional_areas = Vec::with_capacity(self.sections.len());
        for (s, &wi) in self.sections.iter().zip(&w) {
            let a = s.submerged(0.0, t);
            let b = s.half_breadth(t);
            sectional_areas.push((s.x, a.area));
            v += wi * a.area;
            mx += wi * a.area * s.x;
            mz += wi * a.sz;
            awp += wi * 2.0 * b;
            it += wi * 2.0 / 3.0 * b.powi(3);
            bmax = bmax.max(2.0 * b);
        }
        let l = self.length();
        let (lcb, kb, bm) = if v > 0.0 {
            (mx / v, mz / v, it / v)
        } else {
            (0.0, 0.0, 0.0)
        };
        Hydrostatics {
            volume: v,
            displacement: rho * v,
            lcb,
            kb,
            bm_t: bm,
            km_t: kb + bm,
            waterplane_area: awp,
            waterplane_coefficient: if bmax > 0.0 { awp / (l * bmax) } else { 0.0 },
            block_coefficient: if bmax > 0.0 { v / (l * bmax * t) } else { 0.0 },
            breadth: bmax,
            sectional_areas,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::hull::{Hull, Section};

    fn prism(half: &[(f64, f64)], l: f64, t: f64) -> Hull {
        let sections = (0..=10)
            .map(|i| Section::from_half(-l / 2.0 + l * i as f64 / 10.0, half))
            .collect();
        Hull::new(sections, t).unwrap()
    }

    #[test]
    fn box_and_wedge_exact_values() {
        // Box L 88, B 14.2, T 2.6, D 8: ∇ = LBT, KB = T/2, BM = B²/(12T), C_B = C_wp = 1.
        let h = prism(&[(7.1, 0.0), (7.1, 8.0)], 88.0, 2.6).hydrostatics(1025.0);
        assert!((h.volume - 88.0 * 14.2 * 2.6).abs() < 1e-9);
        assert!(
            (h.kb - 1.3).abs() < 1e-12 && (h.bm_t - 14.2f64.powi(2) / (12.0 * 2.6)).abs() < 1e-9
        );
        assert!(
            (h.block_coefficient - 1.0).abs() < 1e-12
                && (h.waterplane_coefficient - 1.0).abs() < 1e-12
        );
        assert!(h.lcb.abs() < 1e-9);
        // Wedge (V section) B 10 at T 4: ∇ = LBT/2, KB = 2T/3, BM = B²/(6T), C_B = 0.5.
        let h = prism(&[(0.0, 0.0), (5.0, 4.0), (5.0, 9.0)], 50.0, 4.0).hydrostatics(1025.0);
        assert!((h.volume - 50.0 * 10.0 * 4.0 / 2.0).abs() < 1e-9);
        assert!((h.kb - 8.0 / 3.0).abs() < 1e-12);
        assert!((h.bm_t - 100.0 / 24.0).abs() < 1e-9);
        assert!((h.block_coefficient - 0.5).abs() < 1e-12);
        assert!((h.displacement - 1025.0 * 1000.0).abs() < 1e-6);
    }
}
