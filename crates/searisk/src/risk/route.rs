//! Routes (issue 17, item 1; docs/risk.md#routes): a profile leg given as waypoints and a speed.
//! Each segment's true course and distance by rhumb line (Mercator sailing, the default, as
//! coastal routes such as the report's Appendix 4.2 table are laid) or great circle (its initial
//! course), its hours at the route's speed, and, with a directional wave climate, the relative
//! wave headings of the leg and their weights. A great-circle segment keeps its initial course
//! for the headings: split long ocean segments into waypoints a few hundred miles apart. The
//! route's speed gives the segments' hours; the leg's `speeds_kn` (default the route's speed)
//! are the nominal speeds of the risk sums.
//!
//! **Earth:** a sphere on which one nautical mile is one minute of arc (R = 10 800/π nm); on
//! the WGS 84 ellipsoid a minute of latitude is 1843–1862 m, so distances are good to about
//! 0.5 %. Latitudes north positive, longitudes **east positive** (west negative), in degrees.
//!
//! **Relative heading:** a ship on true course C meets waves coming *from* true direction θ at
//! β = (C − θ − 180°) mod 360° in searisk's convention (180° head seas, 90° beam seas from
//! starboard, 0° following), folded onto 0–180° for the profile's headings (the vertical
//! responses and the risk sums are port–starboard symmetric; roll's sign is not needed there).

use serde::Deserialize;

use crate::error::{require_in, Error, Result};

/// Earth's radius [nm] on the sphere where 1 nm is 1′ of arc.
pub const EARTH_RADIUS_NM: f64 = 10_800.0 / std::f64::consts::PI;

/// A waypoint of a route.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointSpec {
    /// Name.
    pub name: String,
    /// Latitude [deg], north positive.
    pub lat_deg: f64,
    /// Longitude [deg], east positive (west negative).
    pub lon_deg: f64,
}

/// How a segment is sailed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sailing {
    /// Rhumb line (constant true course; Mercator sailing).
    #[default]
    Rhumb,
    /// Great circle (its initial course is the segment's course).
    GreatCircle,
}

impl Sailing {
    /// The name written in profiles and output.
    pub fn name(&self) -> &'static str {
        match self {
            Sailing::Rhumb => "rhumb",
            Sailing::GreatCircle => "great-circle",
        }
    }
}

/// A leg's `route` table.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct RouteSpec {
    /// `rhumb` (default) or `great-circle`.
    #[serde(default)]
    pub sailing: Sailing,
    /// Speed over the route [kn] (the segments' hours).
    pub speed_kn: f64,
    /// The relative headings are spread onto a grid of this step [deg] (default 15; 0: exact),
    /// each weight split between its two neighbouring grid headings in proportion to the
    /// distance, so that the mean heading is kept ([`on_grid`]).
    pub heading_step_deg: Option<f64>,
    /// The waypoints, in the order sailed (at least two).
    pub waypoints: Vec<WaypointSpec>,
}

/// One `[[leg.wave_sectors]]`: waves coming from a true direction with a probability, and
/// optionally the sector's own scatter diagram.
#[derive(Debug, Clone, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct WaveSectorSpec {
    /// The direction the waves come from [deg true], 0–360.
    pub from_deg: f64,
    /// Probability of the sector (the leg's sectors sum to 1).
    pub probability: f64,
    /// The sector's scatter (default: the leg's).
    pub scatter: Option<String>,
}

/// One segment of a route.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Segment {
    /// Start waypoint.
    pub from: String,
    /// End waypoint.
    pub to: String,
    /// True course [deg], 0–360 (great circle: the initial course).
    pub course_deg: f64,
    /// Distance [nm].
    pub distance_nm: f64,
    /// Hours at the route's speed.
    pub hours: f64,
}

/// A leg's route, as the `route` command prints it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LegRoute {
    /// The leg's name.
    pub leg: String,
    /// How it is sailed.
    pub sailing: Sailing,
    /// Speed [kn].
    pub speed_kn: f64,
    /// Its segments.
    pub segments: Vec<Segment>,
}

fn wrap360(d: f64) -> f64 {
    let r = d.rem_euclid(360.0);
    if r >= 360.0 {
        0.0
    } else {
        r
    }
}

/// Rhumb line from `a` to `b` (latitude, longitude [deg]): (true course [deg], distance [nm])
/// by Mercator sailing: Δψ = ln[tan(π/4 + φ₂/2)/tan(π/4 + φ₁/2)], course = atan2(Δλ, Δψ),
/// distance = R·|Δφ|/|cos course| (R·Δλ·cos φ on an east–west course). Δλ is taken the short
/// way round (|Δλ| ≤ 180°).
pub fn rhumb(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p1, p2) = (a.0.to_radians(), b.0.to_radians());
    let dphi = p2 - p1;
    let mut dl = (b.1 - a.1).to_radians();
    if dl.abs() > std::f64::consts::PI {
        dl -= dl.signum() * 2.0 * std::f64::consts::PI;
    }
    let q4 = std::f64::consts::FRAC_PI_4;
    let dpsi = ((q4 + p2 / 2.0).tan() / (q4 + p1 / 2.0).tan()).ln();
    // q = Δφ/Δψ, → cos φ on an east–west course.
    let q = if dpsi.abs() > 1e-12 {
        dphi / dpsi
    } else {
        p1.cos()
    };
    let d = (dphi * dphi + q * q * dl * dl).sqrt() * EARTH_RADIUS_NM;
    (wrap360(dl.atan2(dpsi).to_degrees()), d)
}

/// Great circle from `a` to `b` (latitude, longitude [deg]): (initial true course [deg],
/// distance [nm]) by the haversine formula.
pub fn great_circle(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p1, p2) = (a.0.to_radians(), b.0.to_radians());
    let dl = (b.1 - a.1).to_radians();
    let h = ((p2 - p1) / 2.0).sin().powi(2) + p1.cos() * p2.cos() * (dl / 2.0).sin().powi(2);
    let d = 2.0 * h.sqrt().min(1.0).asin() * EARTH_RADIUS_NM;
    let y = dl.sin() * p2.cos();
    let x = p1.cos() * p2.sin() - p1.sin() * p2.cos() * dl.cos();
    (wrap360(y.atan2(x).to_degrees()), d)
}

/// The least speed over a route [kn].
pub const MIN_ROUTE_SPEED_KN: f64 = 0.5;

/// The segments of a route, validated; `field` names it in errors.
pub fn segments(route: &RouteSpec, field: &str) -> Result<Vec<Segment>> {
    // At least 0.5 kn (issue 25, D12): a speed of 1e-305 kn made the hours infinite and the
    // leg's risk silently 0; no ship on passage sails slower.
    let speed = require_in(
        &format!("{field}.speed_kn"),
        route.speed_kn,
        MIN_ROUTE_SPEED_KN,
        100.0,
        false,
        "kn (0.5 to 100)",
    )?;
    if let Some(st) = route.heading_step_deg {
        require_in(
            &format!("{field}.heading_step_deg"),
            st,
            0.0,
            90.0,
            false,
            "deg (0: exact, or 0.1 to 90)",
        )?;
        if st > 0.0 && st < 0.1 {
            return Err(Error::out_of_range(
                format!("{field}.heading_step_deg"),
                st,
                "0 (exact) or 0.1 to 90 deg",
            ));
        }
    }
    if route.waypoints.len() < 2 {
        return Err(Error::Missing {
            field: format!("{field}.waypoints"),
            hint: "give at least two waypoints".into(),
        });
    }
    for (i, w) in route.waypoints.iter().enumerate() {
        let f = |k: &str| format!("{field}.waypoints[{}] ({}).{k}", i + 1, w.name);
        // Mercator sailing is undefined at the poles.
        require_in(
            &f("lat_deg"),
            w.lat_deg,
            -89.0,
            89.0,
            false,
            "deg (−89 to 89)",
        )?;
        require_in(
            &f("lon_deg"),
            w.lon_deg,
            -180.0,
            180.0,
            false,
            "deg east (−180 to 180)",
        )?;
    }
    route
        .waypoints
        .windows(2)
        .map(|p| {
            let (a, b) = ((p[0].lat_deg, p[0].lon_deg), (p[1].lat_deg, p[1].lon_deg));
            let (course, dist) = match route.sailing {
                Sailing::Rhumb => rhumb(a, b),
                Sailing::GreatCircle => great_circle(a, b),
            };
            if dist.is_nan() || dist <= 1e-6 {
                return Err(Error::Inconsistent(format!(
                    "{field}: waypoints {} and {} are the same place",
                    p[0].name, p[1].name
                )));
            }
            Ok(Segment {
                from: p[0].name.clone(),
                to: p[1].name.clone(),
                course_deg: course,
                distance_nm: dist,
                hours: dist / speed,
            })
        })
        .collect()
}

/// Relative wave heading [deg, 0–180] of a ship on true course C [deg] meeting waves from true
/// direction θ [deg] (module comment): (C − θ − 180) mod 360, folded onto 0–180.
pub fn relative_heading_deg(course_deg: f64, wave_from_deg: f64) -> f64 {
    let b = wrap360(course_deg - wave_from_deg - 180.0);
    if b > 180.0 {
        360.0 - b
    } else {
        b
    }
}

/// The relative headings [deg, 0–180] and their weights (summing to 1) of a route's segments
/// in waves from the sectors (from_deg, weight): each segment weighs its share of the route's
/// hours, each sector its weight (normalised); equal headings (to 10⁻⁹ deg) are merged, in
/// ascending order.
pub fn heading_weights(segments: &[Segment], sectors: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let hours: f64 = segments.iter().map(|s| s.hours).sum();
    let total: f64 = sectors.iter().map(|s| s.1).sum();
    if !(hours > 0.0 && total > 0.0) {
        return Vec::new();
    }
    // Every (segment, sector) pair, sorted, then equal headings merged in one pass: O(n log n)
    // (issue 25, D2: a search of the merged list per pair was quadratic, 15 s for 20 000
    // waypoints in 8 sectors).
    let mut all: Vec<(f64, f64)> = Vec::with_capacity(segments.len() * sectors.len());
    for s in segments {
        for &(from, w) in sectors {
            all.push((
                relative_heading_deg(s.course_deg, from),
                s.hours / hours * w / total,
            ));
        }
    }
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (beta, weight) in all {
        match out.last_mut() {
            Some(e) if (beta - e.0).abs() < 1e-9 => e.1 += weight,
            _ => out.push((beta, weight)),
        }
    }
    out
}

/// Headings [deg, 0–180] with weights spread onto the grid 0, step, 2·step, …, 180 [deg]
/// (step 0: unchanged): a heading between two grid headings gives each the share of its weight
/// in proportion to its nearness (linear interpolation, which keeps the weighted mean heading).
/// The climate's sectors are tens of degrees wide, so the grid loses nothing the climate has,
/// and it bounds the number of conditions the risk sums and the loss-of-control table visit.
pub fn on_grid(weights: &[(f64, f64)], step: f64) -> Vec<(f64, f64)> {
    if step <= 0.0 {
        return weights.to_vec();
    }
    let n = (180.0 / step).ceil() as usize;
    let node = |i: usize| (i as f64 * step).min(180.0);
    let mut acc = vec![0.0; n + 1];
    for &(b, w) in weights {
        let x = (b / step).clamp(0.0, n as f64);
        let i = (x.floor() as usize).min(n);
        if i == n || node(i + 1) <= node(i) {
            acc[i] += w;
            continue;
        }
        let t = ((b - node(i)) / (node(i + 1) - node(i))).clamp(0.0, 1.0);
        acc[i] += w * (1.0 - t);
        acc[i + 1] += w * t;
    }
    acc.iter()
        .enumerate()
        .filter(|(_, w)| **w > 0.0)
        .map(|(i, w)| (node(i), *w))
        .collect()
}

/// The wave sectors of a leg, validated: (from_deg, probability) with the probabilities summing
/// to 1 (within 10⁻⁶; then normalised).
pub fn sectors(specs: &[WaveSectorSpec], field: &str) -> Result<Vec<(f64, f64)>> {
    if specs.is_empty() {
        return Err(Error::Missing {
            field: field.to_string(),
            hint: "a route needs the directions the waves come from: [[leg.wave_sectors]] from_deg, probability"
                .into(),
        });
    }
    let mut out = Vec::with_capacity(specs.len());
    for (i, s) in specs.iter().enumerate() {
        let f = |k: &str| format!("{field}[{}].{k}", i + 1);
        let from = require_in(
            &f("from_deg"),
            s.from_deg,
            0.0,
            360.0,
            false,
            "deg true (0 to 360)",
        )?;
        let p = require_in(
            &f("probability"),
            s.probability,
            0.0,
            1.0,
            false,
            "(0 to 1)",
        )?;
        out.push((from, p));
    }
    let total: f64 = out.iter().map(|s| s.1).sum();
    if (total - 1.0).abs() > 1e-6 {
        return Err(Error::Inconsistent(format!(
            "{field}: the probabilities sum to {total}, not 1"
        )));
    }
    Ok(out.into_iter().map(|(f, p)| (f, p / total)).collect())
}

/// One profile leg made from a route: its name, share of the route's hours, scatter (None: the
/// leg's) and relative headings [rad] with weights.
#[derive(Debug, Clone, PartialEq)]
pub struct RoutePart {
    /// Name.
    pub name: String,
    /// Share of the leg's hours (1 unless the sectors have their own scatters).
    pub share: f64,
    /// The sector's scatter, None for the leg's.
    pub scatter: Option<String>,
    /// Headings [rad] and weights.
    pub headings: Vec<(f64, f64)>,
}

/// The profile legs of a leg sailed as `route` in the wave sectors `specs` (module comment; the
/// headings spread onto the route's grid): one leg, or one per sector where the sectors carry
/// their own scatters; and the route for `searisk route`. `field(key)` names a key in errors.
pub fn expand(
    name: &str,
    route: &RouteSpec,
    specs: &[WaveSectorSpec],
    field: &dyn Fn(&str) -> String,
) -> Result<(Vec<RoutePart>, LegRoute)> {
    let segs = segments(route, &field("route"))?;
    let secs = sectors(specs, &field("wave_sectors"))?;
    let step = route.heading_step_deg.unwrap_or(15.0);
    let to_rad = |v: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
        on_grid(&v, step)
            .into_iter()
            .map(|(b, w)| (b.to_radians(), w))
            .collect()
    };
    let parts = if specs.iter().all(|s| s.scatter.is_none()) {
        vec![RoutePart {
            name: name.to_string(),
            share: 1.0,
            scatter: None,
            headings: to_rad(heading_weights(&segs, &secs)),
        }]
    } else {
        secs.iter()
            .zip(specs)
            .filter(|((_, p), _)| *p > 0.0)
            .map(|(&(from, p), spec)| RoutePart {
                name: format!("{name} (waves from {from} deg)"),
                share: p,
                scatter: spec.scatter.clone(),
                headings: to_rad(heading_weights(&segs, &[(from, 1.0)])),
            })
            .collect()
    };
    Ok((
        parts,
        LegRoute {
            leg: name.to_string(),
            sailing: route.sailing,
            speed_kn: route.speed_kn,
            segments: segs,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dm(d: f64, m: f64) -> f64 {
        d.signum() * (d.abs() + m / 60.0)
    }

    /// An east–west rhumb line on the equator is Δλ minutes of arc; due north Δφ minutes;
    /// the great circle and the rhumb line agree on a meridian; courses by quadrant.
    #[test]
    fn sailings_by_hand() {
        let (c, d) = rhumb((0.0, 0.0), (0.0, 1.0));
        assert!(
            (c - 90.0).abs() < 1e-9 && (d - 60.0).abs() < 1e-9,
            "{c} {d}"
        );
        let (c, d) = rhumb((10.0, 5.0), (11.0, 5.0));
        assert!(c.abs() < 1e-9 && (d - 60.0).abs() < 1e-9);
        let (c, d) = great_circle((10.0, 5.0), (11.0, 5.0));
        assert!(c.abs() < 1e-9 && (d - 60.0).abs() < 1e-9);
        // On a parallel at 60°N a degree of longitude is 30 nm by rhumb line (cos 60°), and
        // the great circle is shorter.
        let (c, d) = rhumb((60.0, 0.0), (60.0, -1.0));
        assert!(
            (c - 270.0).abs() < 1e-9 && (d - 30.0).abs() < 1e-9,
            "{c} {d}"
        );
        assert!(great_circle((60.0, 0.0), (60.0, -1.0)).1 < 30.0);
        // South-west.
        let (c, _) = rhumb((50.0, 0.0), (49.0, -1.0));
        assert!(c > 180.0 && c < 270.0, "{c}");
        // Across the antimeridian the short way.
        let (c, d) = rhumb((0.0, 179.5), (0.0, -179.5));
        assert!(
            (c - 90.0).abs() < 1e-9 && (d - 60.0).abs() < 1e-9,
            "{c} {d}"
        );
    }

    /// The report's route (Appendix 4.2; longitudes printed "E", read as west): courses
    /// within a degree and leg distances within a few per cent of its table.
    #[test]
    fn the_reports_liverpool_dublin_route() {
        let w = |name: &str, la: (f64, f64), lo: (f64, f64)| WaypointSpec {
            name: name.into(),
            lat_deg: dm(la.0, la.1),
            lon_deg: -dm(lo.0, lo.1),
        };
        let r = RouteSpec {
            sailing: Sailing::Rhumb,
            speed_kn: 38.0,
            heading_step_deg: None,
            waypoints: vec![
                w("Liverpool Bar", (53.0, 31.0), (3.0, 21.0)),
                w("Douglas Oil Field", (53.0, 31.2), (3.0, 34.5)),
                w("Anglesey Sep. Scheme Point 1", (53.0, 33.2), (4.0, 32.0)),
                w("Anglesey Sep. Scheme Point 2", (53.0, 32.2), (4.0, 42.7)),
                w("Point C Dublin", (53.0, 21.0), (6.0, 1.3)),
            ],
        };
        let s = segments(&r, "leg").unwrap();
        let table = [(270.0, 8.3), (274.0, 34.2), (262.0, 6.7), (257.0, 48.5)];
        for (seg, (course, dist)) in s.iter().zip(table) {
            assert!((seg.course_deg - course).abs() < 1.6, "{seg:?} vs {course}");
            assert!(
                (seg.distance_nm / dist - 1.0).abs() < 0.06,
                "{seg:?} vs {dist}"
            );
            assert!((seg.hours - seg.distance_nm / 38.0).abs() < 1e-12);
        }
        let total: f64 = s.iter().map(|x| x.distance_nm).sum();
        assert!((total - 97.7).abs() < 2.0, "{total}");
    }

    #[test]
    fn relative_headings_follow_the_convention() {
        // Course 270 (west): waves from the west are head seas, from the east following, from
        // the north (starboard side of a westbound ship) beam seas.
        assert!((relative_heading_deg(270.0, 270.0) - 180.0).abs() < 1e-12);
        assert!(relative_heading_deg(270.0, 90.0).abs() < 1e-12);
        assert!((relative_heading_deg(270.0, 0.0) - 90.0).abs() < 1e-12);
        assert!((relative_heading_deg(270.0, 180.0) - 90.0).abs() < 1e-12);
        // Bow quartering from 30° off the bow.
        assert!((relative_heading_deg(270.0, 300.0) - 150.0).abs() < 1e-12);
    }

    #[test]
    fn heading_weights_by_hours_and_sectors() {
        let seg = |c: f64, h: f64| Segment {
            from: "a".into(),
            to: "b".into(),
            course_deg: c,
            distance_nm: h * 10.0,
            hours: h,
        };
        // 3 h west, 1 h east; waves from the west 0.75, from the north 0.25.
        let w = heading_weights(
            &[seg(270.0, 3.0), seg(90.0, 1.0)],
            &[(270.0, 0.75), (0.0, 0.25)],
        );
        let get = |b: f64| {
            w.iter()
                .find(|x| (x.0 - b).abs() < 1e-9)
                .map_or(0.0, |x| x.1)
        };
        assert!((get(180.0) - 0.75 * 0.75).abs() < 1e-12);
        assert!((get(0.0) - 0.25 * 0.75).abs() < 1e-12);
        assert!((get(90.0) - 0.25).abs() < 1e-12);
        assert!((w.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn headings_on_a_grid_keep_the_weight_and_the_mean() {
        let w = [(10.0, 0.5), (172.0, 0.3), (45.0, 0.2)];
        let g = on_grid(&w, 15.0);
        let sum: f64 = g.iter().map(|x| x.1).sum();
        assert!((sum - 1.0).abs() < 1e-12);
        let mean = |v: &[(f64, f64)]| v.iter().map(|x| x.0 * x.1).sum::<f64>();
        assert!((mean(&g) - mean(&w)).abs() < 1e-12);
        assert!(g
            .iter()
            .all(|x| (x.0 / 15.0 - (x.0 / 15.0).round()).abs() < 1e-12));
        // 10° splits 1/3 : 2/3 between 0° and 15°; 45° stays.
        let get = |b: f64| {
            g.iter()
                .find(|x| (x.0 - b).abs() < 1e-9)
                .map_or(0.0, |x| x.1)
        };
        assert!((get(0.0) - 0.5 / 3.0).abs() < 1e-12 && (get(15.0) - 1.0 / 3.0).abs() < 1e-12);
        assert!((get(45.0) - 0.2).abs() < 1e-12);
        assert_eq!(on_grid(&w, 0.0), w.to_vec());
        // A step that does not divide 180: the last node is 180.
        let g = on_grid(&[(179.0, 1.0)], 50.0);
        assert!(
            g.iter().all(|x| x.0 <= 180.0)
                && (g.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-12
        );
    }

    #[test]
    fn bad_routes_name_the_field() {
        let mut r = RouteSpec {
            sailing: Sailing::Rhumb,
            speed_kn: 38.0,
            heading_step_deg: None,
            waypoints: vec![WaypointSpec {
                name: "A".into(),
                lat_deg: 53.0,
                lon_deg: -3.0,
            }],
        };
        assert!(segments(&r, "leg[1].route")
            .unwrap_err()
            .to_string()
            .contains("waypoints"));
        r.waypoints.push(WaypointSpec {
            name: "B".into(),
            lat_deg: 95.0,
            lon_deg: -3.0,
        });
        let e = segments(&r, "leg[1].route").unwrap_err().to_string();
        assert!(e.contains("waypoints[2] (B).lat_deg"), "{e}");
        r.waypoints[1].lat_deg = 53.0;
        assert!(segments(&r, "x")
            .unwrap_err()
            .to_string()
            .contains("same place"));
        r.waypoints[1].lat_deg = 54.0;
        r.speed_kn = 0.0;
        assert!(segments(&r, "x")
            .unwrap_err()
            .to_string()
            .contains("speed_kn"));
        let s = [WaveSectorSpec {
            from_deg: 270.0,
            probability: 0.5,
            scatter: None,
        }];
        assert!(sectors(&s, "leg")
            .unwrap_err()
            .to_string()
            .contains("sum to"));
        assert!(sectors(&[], "leg").is_err());
    }
}
