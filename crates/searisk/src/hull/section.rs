//! One transverse section: a closed polygon in (y, z), y to port, z up from the baseline, and
//! the area and centroid of the part below an inclined water line.
//!
//! With the ship heeled by φ (starboard down), the earth-vertical coordinate of a section point
//! is ζ = z cos φ + y sin φ and the earth-horizontal one η = y cos φ − z sin φ. The submerged
//! part is {ζ < h}: the polygon clipped by that half-plane (Sutherland–Hodgman against one
//! edge, exact for any simple polygon), then integrated by the shoelace formula.

/// A closed section polygon (counter-clockwise or clockwise; the first point is not repeated).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Section {
    /// Longitudinal position from amidships, forward positive [m].
    pub x: f64,
    /// Vertices (y, z) [m].
    pub points: Vec<(f64, f64)>,
}

/// Area and first moments of a plane region.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct AreaMoments {
    /// Area [m²].
    pub area: f64,
    /// ∫y dA [m³].
    pub sy: f64,
    /// ∫z dA [m³].
    pub sz: f64,
}

impl AreaMoments {
    /// Centroid (y, z) [m]; `None` for zero area.
    pub fn centroid(&self) -> Option<(f64, f64)> {
        (self.area.abs() > 0.0).then(|| (self.sy / self.area, self.sz / self.area))
    }
}

/// Area and first moments of a polygon (shoelace), taken positive whatever its orientation.
pub fn polygon_moments(p: &[(f64, f64)]) -> AreaMoments {
    let n = p.len();
    if n < 3 {
        return AreaMoments::default();
    }
    let (mut a, mut sy, mut sz) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (y0, z0) = p[i];
        let (y1, z1) = p[(i + 1) % n];
        let c = y0 * z1 - y1 * z0;
        a += c;
        sy += (y0 + y1) * c;
        sz += (z0 + z1) * c;
    }
    let s = a.signum();
    AreaMoments {
        area: 0.5 * a * s,
        sy: sy / 6.0 * s,
        sz: sz / 6.0 * s,
    }
}

/// The part of polygon `p` where ζ = z cos φ + y sin φ < h.
pub fn clip_below(p: &[(f64, f64)], phi: f64, h: f64) -> Vec<(f64, f64)> {
    let (s, c) = phi.sin_cos();
    let zeta = |q: (f64, f64)| q.1 * c + q.0 * s - h;
    let mut out = Vec::with_capacity(p.len() + 2);
    let n = p.len();
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        let (da, db) = (zeta(a), zeta(b));
        if da < 0.0 {
            out.push(a);
        }
        if (da < 0.0) != (db < 0.0) {
            let t = da / (da - db);
            out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }
    out
}

/// Area (and, with `moments`, the first moments) of the part of polygon `p` where
/// ζ = z cos φ + y sin φ < h, given `(sin φ, cos φ)`: [`clip_below`] followed by
/// [`polygon_moments`] in one pass and without allocating. The clipped vertices and the
/// shoelace sums are the same operations in the same order, so the result is the same to the
/// bit; without `moments`, `sy` and `sz` are 0 (the draught search needs the area only).
pub fn clipped_moments(p: &[(f64, f64)], sc: (f64, f64), h: f64, moments: bool) -> AreaMoments {
    if moments {
        clip_integrate::<true, false>(p, sc, h).0
    } else {
        clip_integrate::<false, false>(p, sc, h).0
    }
}

/// Area of the part of polygon `p` below the water line ζ = h at heel φ (given as
/// `(sin φ, cos φ)`), and the water line's chord b = dA/dh: the length of the line ζ = h
/// inside the polygon (the sum of the signed earth-horizontal coordinates
/// η = y cos φ − z sin φ of the crossings, exact for any simple polygon).
pub fn clipped_area_chord(p: &[(f64, f64)], sc: (f64, f64), h: f64) -> (f64, f64) {
    let (m, b) = clip_integrate::<false, true>(p, sc, h);
    (m.area, b)
}

/// [`clipped_moments`] with the moments and [`clipped_area_chord`]'s chord, in one pass.
pub fn clipped_moments_chord(p: &[(f64, f64)], sc: (f64, f64), h: f64) -> (AreaMoments, f64) {
    clip_integrate::<true, true>(p, sc, h)
}

/// The clip-and-integrate pass behind [`clipped_moments`], [`clipped_area_chord`] and
/// [`clipped_moments_chord`]: the area always (the same sums in every variant), the moments
/// with `MOMENTS`, the chord with `CHORD`.
fn clip_integrate<const MOMENTS: bool, const CHORD: bool>(
    p: &[(f64, f64)],
    (s, c): (f64, f64),
    h: f64,
) -> (AreaMoments, f64) {
    let n = p.len();
    if n == 0 {
        return (AreaMoments::default(), 0.0);
    }
    let zeta = |q: (f64, f64)| q.1 * c + q.0 * s - h;
    let (mut a, mut sy, mut sz, mut chord) = (0.0, 0.0, 0.0, 0.0);
    let mut count = 0usize;
    let (mut first, mut prev) = ((0.0, 0.0), (0.0, 0.0));
    // One shoelace term per edge of the clipped polygon, as the vertices come.
    let mut push = |q: (f64, f64)| {
        if count == 0 {
            first = q;
        } else {
            let cr = prev.0 * q.1 - q.0 * prev.1;
            a += cr;
            if MOMENTS {
                sy += (prev.0 + q.0) * cr;
                sz += (prev.1 + q.1) * cr;
            }
        }
        prev = q;
        count += 1;
    };
    let mut da = zeta(p[0]);
    for i in 0..n {
        let (pa, pb) = (p[i], p[(i + 1) % n]);
        let db = zeta(pb);
        if da < 0.0 {
            push(pa);
        }
        if (da < 0.0) != (db < 0.0) {
            let t = da / (da - db);
            let q = (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1));
            if CHORD {
                let eta = q.0 * c - q.1 * s;
                chord += if da < 0.0 { eta } else { -eta };
            }
            push(q);
        }
        da = db;
    }
    if count < 3 {
        return (AreaMoments::default(), chord.abs());
    }
    // The closing edge, last vertex back to the first.
    let cr = prev.0 * first.1 - first.0 * prev.1;
    a += cr;
    if MOMENTS {
        sy += (prev.0 + first.0) * cr;
        sz += (prev.1 + first.1) * cr;
    }
    let sg = a.signum();
    let m = AreaMoments {
        area: 0.5 * a * sg,
        sy: sy / 6.0 * sg,
        sz: sz / 6.0 * sg,
    };
    (m, chord.abs())
}

impl Section {
    /// Submerged area and moments below the water line ζ = h at heel φ.
    pub fn submerged(&self, phi: f64, h: f64) -> AreaMoments {
        clipped_moments(&self.points, phi.sin_cos(), h, true)
    }

    /// Half-breadth at height z [m] (the largest |y| where the polygon's boundary crosses z on
    /// the port side); 0 where the section does not reach z.
    pub fn half_breadth(&self, z: f64) -> f64 {
        let n = self.points.len();
        let mut b: f64 = 0.0;
        for i in 0..n {
            let (a, c) = (self.points[i], self.points[(i + 1) % n]);
            if (a.1 - z) * (c.1 - z) <= 0.0 && a.1 != c.1 {
                let t = (z - a.1) / (c.1 - a.1);
                b = b.max(a.0 + t * (c.0 - a.0));
            } else if a.1 == z {
                b = b.max(a.0);
            }
        }
        b
    }

    /// A symmetric section from its port half: (half-breadth y ≥ 0, z) from the keel up to
    /// the deck, mirrored to starboard and closed across the deck.
    pub fn from_half(x: f64, half: &[(f64, f64)]) -> Self {
        let mut points: Vec<(f64, f64)> = half.iter().map(|&(y, z)| (-y, z)).collect();
        points.reverse();
        // Starboard from deck down to keel, then port from keel up to deck.
        let mut port: Vec<(f64, f64)> = half.to_vec();
        if let (Some(first), Some(last)) = (points.last(), port.first()) {
            if first.0 == -last.0 && first.1 == last.1 && last.0 == 0.0 {
                port.remove(0);
            }
        }
        points.extend(port);
        Section { x, points }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(b: f64, d: f64) -> Section {
        Section::from_half(0.0, &[(b / 2.0, 0.0), (b / 2.0, d)])
    }

    #[test]
    fn rectangle_and_triangle_by_hand() {
        let r = rect(10.0, 6.0);
        let m = polygon_moments(&r.points);
        assert!((m.area - 60.0).abs() < 1e-12);
        assert!(m.centroid().unwrap().0.abs() < 1e-12);
        assert!((m.centroid().unwrap().1 - 3.0).abs() < 1e-12);
        // Upright, draught 2: area 20, centroid 1.
        let s = r.submerged(0.0, 2.0);
        assert!((s.area - 20.0).abs() < 1e-12 && (s.centroid().unwrap().1 - 1.0).abs() < 1e-12);
        // V section of half-breadth 4 at z = 4: below z = 2 area 2·2 = 4, centroid 4/3.
        let v = Section::from_half(0.0, &[(0.0, 0.0), (4.0, 4.0), (4.0, 8.0)]);
        let s = v.submerged(0.0, 2.0);
        assert!((s.area - 4.0).abs() < 1e-12);
        assert!((s.centroid().unwrap().1 - 4.0 / 3.0).abs() < 1e-12);
        assert!(
            (v.half_breadth(2.0) - 2.0).abs() < 1e-12 && (v.half_breadth(6.0) - 4.0).abs() < 1e-12
        );
    }

    #[test]
    fn streaming_clip_is_clip_then_shoelace_to_the_bit() {
        // A flared hard-chine section, cut at many heels and levels (including lines that miss
        // it and ones that leave one or two vertices).
        let sec = Section::from_half(0.0, &[(0.0, 0.0), (3.1, 0.9), (4.2, 2.7), (5.9, 7.3)]);
        for i in 0..=40 {
            let phi = -1.6 + 0.08 * i as f64;
            for j in 0..=30 {
                let h = -7.0 + 0.5 * j as f64;
                let full = polygon_moments(&clip_below(&sec.points, phi, h));
                let fast = clipped_moments(&sec.points, phi.sin_cos(), h, true);
                assert_eq!(full, fast, "φ {phi} h {h}");
                let area = clipped_moments(&sec.points, phi.sin_cos(), h, false);
                assert_eq!(area.area.to_bits(), full.area.to_bits());
            }
        }
    }

    #[test]
    fn the_chord_is_the_derivative_of_the_area() {
        let sec = Section::from_half(0.0, &[(0.0, 0.0), (3.1, 0.9), (4.2, 2.7), (5.9, 7.3)]);
        for phi in [0.0, 0.2, -0.5, 0.9, 1.4] {
            let sc = f64::sin_cos(phi);
            for h in [0.4, 1.3, 2.2, 4.0, 6.1] {
                let (a, b) = clipped_area_chord(&sec.points, sc, h);
                assert_eq!(a, clipped_moments(&sec.points, sc, h, false).area);
                let d = 1e-6;
                let num = (clipped_moments(&sec.points, sc, h + d, false).area
                    - clipped_moments(&sec.points, sc, h - d, false).area)
                    / (2.0 * d);
                assert!(
                    (b - num).abs() < 1e-6 * b.max(1.0),
                    "φ {phi} h {h}: {b} vs {num}"
                );
            }
        }
        // Upright box of breadth 10: the chord is the breadth.
        let r = rect(10.0, 6.0);
        assert!((clipped_area_chord(&r.points, (0.0, 1.0), 2.0).1 - 10.0).abs() < 1e-12);
    }

    #[test]
    fn heeled_rectangle_keeps_area_and_shifts_the_centroid() {
        // Box B 10, T 2 heeled by φ with the water line through the centre of the waterplane
        // (wall-sided, no emergence): area 20, centroid shifted to starboard by B² tanφ / (12 T).
        let r = rect(10.0, 6.0);
        let phi = 5f64.to_radians();
        let h = 2.0 * phi.cos();
        let s = r.submerged(phi, h);
        assert!((s.area - 20.0).abs() < 1e-9, "{}", s.area);
        let (y, _) = s.centroid().unwrap();
        assert!((y + 100.0 * phi.tan() / 24.0).abs() < 1e-9, "{y}");
    }
}
