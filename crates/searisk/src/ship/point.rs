//! Named points of the ship file (`[[point]]`): where point responses, slamming, green water
//! and passenger criteria are evaluated.

use serde::Deserialize;

use crate::error::{require_in, require_positive, Error, Result};

/// A `[[point]]` entry as written in the file.
#[derive(Debug, Clone, PartialEq, serde::Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    /// Name used on the command line (`--point NAME`) and in outputs.
    pub name: String,
    /// x from amidships, forward positive [m].
    pub x_m: f64,
    /// y from the centreline, to port positive [m].
    pub y_m: f64,
    /// z above the calm waterline [m].
    pub z_m: f64,
    /// Local freeboard for green water [m].
    pub freeboard_m: Option<f64>,
    /// Local draught for bottom slamming [m].
    pub local_draught_m: Option<f64>,
    /// Whether passengers sit here (`assess` reports their motion sickness incidence).
    pub passenger: Option<bool>,
}

/// A validated point on the ship (SI).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Point {
    /// Name.
    pub name: String,
    /// x from amidships, forward positive [m].
    pub x: f64,
    /// y to port [m].
    pub y: f64,
    /// z above the calm waterline [m].
    pub z: f64,
    /// Local freeboard [m], if given.
    pub freeboard: Option<f64>,
    /// Local draught [m], if given.
    pub local_draught: Option<f64>,
    /// A passenger position.
    pub passenger: bool,
}

/// A handle to one of a ship's points, from [`crate::Ship::point_index`] or
/// [`crate::Ship::point_ids`]: it indexes that ship's `points` (`ship.points[id]`), and only
/// the library makes one, so it cannot be a stray number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(transparent)]
pub struct PointId(pub(crate) usize);

impl PointId {
    /// The position in the ship's `points`.
    pub fn index(self) -> usize {
        self.0
    }
}

impl std::ops::Index<PointId> for Vec<Point> {
    type Output = Point;
    fn index(&self, id: PointId) -> &Point {
        &self[id.0]
    }
}

impl std::ops::Index<PointId> for [Point] {
    type Output = Point;
    fn index(&self, id: PointId) -> &Point {
        &self[id.0]
    }
}

/// The most `[[point]]` entries a ship file may have.
pub const MAX_POINTS: usize = 10_000;

/// Validates the `[[point]]` entries against the main dimensions [m].
pub(super) fn validate_points(
    specs: &[PointSpec],
    lpp: f64,
    breadth: f64,
    draught: f64,
) -> Result<Vec<Point>> {
    if specs.len() > MAX_POINTS {
        return Err(Error::out_of_range(
            "point",
            specs.len() as f64,
            format!("at most {MAX_POINTS} points"),
        ));
    }
    let mut points: Vec<Point> = Vec::with_capacity(specs.len());
    let mut seen = std::collections::HashSet::with_capacity(specs.len());
    for (i, p) in specs.iter().enumerate() {
        let f = |key: &str| format!("point[{i}].{key}");
        if p.name.trim().is_empty() {
            return Err(Error::Missing {
                field: f("name"),
                hint: "give each point a non-empty name".into(),
            });
        }
        if p.name.chars().any(char::is_control) {
            return Err(Error::Invalid {
                field: f("name"),
                value: p.name.escape_debug().to_string(),
                allowed: "a name without control characters (newlines, tabs)".into(),
            });
        }
        // Names are matched case-insensitively (`--point fp`), so they must differ in more
        // than case.
        if !seen.insert(p.name.to_lowercase()) {
            return Err(Error::Inconsistent(format!(
                "point name `{}` is used twice (names are compared ignoring case)",
                p.name
            )));
        }
        let x = require_in(
            &f("x_m"),
            p.x_m,
            -lpp / 2.0,
            lpp / 2.0,
            false,
            "m from amidships (within the hull length)",
        )?;
        let y = require_in(
            &f("y_m"),
            p.y_m,
            -breadth,
            breadth,
            false,
            "m from the centreline",
        )?;
        let z = require_in(
            &f("z_m"),
            p.z_m,
            -draught,
            lpp,
            false,
            "m above the waterline",
        )?;
        let freeboard = p
            .freeboard_m
            .map(|v| require_positive(&f("freeboard_m"), v, "m"))
            .transpose()?;
        let local_draught = p
            .local_draught_m
            .map(|v| {
                require_in(
                    &f("local_draught_m"),
                    v,
                    0.0,
                    draught * 4.0,
                    false,
                    "m (0 to 4·draught_m)",
                )
            })
            .transpose()?;
        points.push(Point {
            name: p.name.clone(),
            x,
            y,
            z,
            freeboard,
            local_draught,
            passenger: p.passenger.unwrap_or(false),
        });
    }
    Ok(points)
}
