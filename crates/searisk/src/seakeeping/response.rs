//! The response model: every vertical-plane transfer function of a ship at one frequency, and
//! the names (`Quantity`) the command line and the statistics use for them.

use num_complex::Complex64;

use super::bending::{block_coefficient_factor, midship_moment, speed_factor};
use super::encounter::Kinematics;
use super::points::{at_point, PointTransfer};
use super::vertical::{BoxHull, VerticalTransfer};
use crate::ship::Ship;

/// A response quantity. The names are fixed: users and other tools rely on them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// Heave of the box centre (amidships) [m/m].
    Heave,
    /// Pitch, bow down positive [rad/m].
    Pitch,
    /// Vertical motion at a point [m/m].
    VerticalMotion,
    /// Vertical acceleration at a point [m/s² per m].
    VerticalAcceleration,
    /// Relative motion at a point [m/m].
    RelativeMotion,
    /// Relative velocity at a point [m/s per m].
    RelativeVelocity,
    /// Vertical wave bending moment amidships [N·m/m], positive hogging.
    Vbm,
}

impl Quantity {
    /// All quantities, in output order.
    pub const ALL: [Quantity; 7] = [
        Quantity::Heave,
        Quantity::Pitch,
        Quantity::VerticalMotion,
        Quantity::VerticalAcceleration,
        Quantity::RelativeMotion,
        Quantity::RelativeVelocity,
        Quantity::Vbm,
    ];

    /// The fixed output name (`heave`, `vertical_acceleration`, …).
    pub fn name(&self) -> &'static str {
        match self {
            Quantity::Heave => "heave",
            Quantity::Pitch => "pitch",
            Quantity::VerticalMotion => "vertical_motion",
            Quantity::VerticalAcceleration => "vertical_acceleration",
            Quantity::RelativeMotion => "relative_motion",
            Quantity::RelativeVelocity => "relative_velocity",
            Quantity::Vbm => "vbm",
        }
    }

    /// Unit of the transfer function (per metre of wave amplitude).
    pub fn rao_unit(&self) -> &'static str {
        match self {
            Quantity::Heave | Quantity::VerticalMotion | Quantity::RelativeMotion => "m/m",
            Quantity::Pitch => "rad/m",
            Quantity::VerticalAcceleration => "m/s2/m",
            Quantity::RelativeVelocity => "m/s/m",
            Quantity::Vbm => "N.m/m",
        }
    }

    /// Unit of the response itself (standard deviation, extremes).
    pub fn unit(&self) -> &'static str {
        match self {
            Quantity::Heave | Quantity::VerticalMotion | Quantity::RelativeMotion => "m",
            Quantity::Pitch => "rad",
            Quantity::VerticalAcceleration => "m/s2",
            Quantity::RelativeVelocity => "m/s",
            Quantity::Vbm => "N.m",
        }
    }

    /// Whether the quantity is evaluated at a named point.
    pub fn at_point(&self) -> bool {
        !matches!(self, Quantity::Heave | Quantity::Pitch | Quantity::Vbm)
    }
}

/// A response to evaluate: a quantity, at a point (index into [`Ship::points`]) where it needs one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ResponseId {
    /// The quantity.
    pub quantity: Quantity,
    /// The point index for point quantities, `None` for heave, pitch and VBM.
    pub point: Option<usize>,
}

impl ResponseId {
    /// The standard set: heave, pitch, then each point quantity at every point of `points`
    /// (indices into [`Ship::points`]), then VBM, in [`Quantity::ALL`] order.
    pub fn standard_set(points: &[usize]) -> Vec<ResponseId> {
        let mut v = Vec::with_capacity(3 + 4 * points.len());
        for quantity in Quantity::ALL {
            if quantity.at_point() {
                v.extend(points.iter().map(|&i| ResponseId {
                    quantity,
                    point: Some(i),
                }));
            } else {
                v.push(ResponseId {
                    quantity,
                    point: None,
                });
            }
        }
        v
    }
}

/// All transfer functions at one wave frequency, speed and heading (no allocation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyResponse {
    /// Kinematics (ω, k, α, ϖ).
    pub kin: Kinematics,
    /// Heave and pitch.
    pub vertical: VerticalTransfer,
    /// Midship bending moment [N·m/m], positive hogging.
    pub vbm: Complex64,
}

impl FrequencyResponse {
    /// Point responses at x [m] from amidships.
    pub fn at(&self, x: f64) -> PointTransfer {
        at_point(&self.kin, &self.vertical, x)
    }

    /// The complex transfer function of one response; `x` is the point's x [m] (ignored for
    /// heave, pitch and VBM).
    pub fn value(&self, quantity: Quantity, x: f64) -> Complex64 {
        match quantity {
            Quantity::Heave => self.vertical.heave,
            Quantity::Pitch => self.vertical.pitch,
            Quantity::Vbm => self.vbm,
            Quantity::VerticalMotion => self.at(x).motion,
            Quantity::VerticalAcceleration => self.at(x).acceleration,
            Quantity::RelativeMotion => self.at(x).relative_motion,
            Quantity::RelativeVelocity => self.at(x).relative_velocity,
        }
    }
}

/// A ship's closed-form vertical response model, with its constants computed once.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseModel {
    hull: BoxHull,
    g: f64,
    rho_g_b_l2: f64,
    f_c: f64,
}

impl ResponseModel {
    /// The model of a validated ship.
    pub fn new(ship: &Ship) -> Self {
        ResponseModel {
            hull: BoxHull {
                length: ship.lpp,
                breadth: ship.block_coefficient * ship.breadth,
                draught: ship.draught,
                smith: ship.smith_factor,
            },
            g: ship.g,
            rho_g_b_l2: ship.rho * ship.g * ship.breadth * ship.lpp * ship.lpp,
            f_c: block_coefficient_factor(ship.block_coefficient),
        }
    }

    /// The equivalent box.
    pub fn hull(&self) -> &BoxHull {
        &self.hull
    }

    /// All transfer functions at wave frequency ω [rad/s], speed V [m/s] and heading β [rad].
    pub fn evaluate(&self, omega: f64, speed: f64, beta: f64) -> FrequencyResponse {
        let kin = Kinematics::new(omega, speed, beta, self.g);
        let vertical = self.hull.transfer(&kin);
        let froude = speed / (self.g * self.hull.length).sqrt();
        let vbm = midship_moment(
            &kin,
            vertical.kappa,
            self.hull.draught,
            self.hull.length,
            self.rho_g_b_l2,
            speed_factor(froude) * self.f_c,
        );
        FrequencyResponse { kin, vertical, vbm }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::SSC3_TOML;
    use std::f64::consts::PI;

    #[test]
    fn port_and_starboard_headings_give_the_same_responses() {
        let ship = Ship::from_toml(SSC3_TOML).unwrap();
        let m = ResponseModel::new(&ship);
        for b in [0.0, 30.0, 60.0, 90.0, 135.0, 180.0] {
            for w in [0.2, 0.6, 1.0, 1.5, 3.0] {
                let a = m.evaluate(w, 15.0, f64::to_radians(b));
                let c = m.evaluate(w, 15.0, f64::to_radians(360.0 - b));
                for q in Quantity::ALL {
                    assert!(
                        (a.value(q, 44.0) - c.value(q, 44.0)).norm()
                            <= 1e-9 * (1.0 + a.value(q, 44.0).norm())
                    );
                }
            }
        }
    }

    #[test]
    fn nothing_is_nan_over_the_valid_input_space() {
        // ω → 0, β = 90°, α → 0 and α < 0, speeds 0 … Fn 1.0.
        let ship = Ship::from_toml(SSC3_TOML).unwrap();
        let m = ResponseModel::new(&ship);
        let vmax = (ship.g * ship.lpp).sqrt();
        for iv in 0..=10 {
            let v = vmax * iv as f64 / 10.0;
            for ib in 0..=72 {
                let b = ib as f64 * 5.0 * PI / 180.0;
                for iw in 0..=400 {
                    let w = iw as f64 * 0.01;
                    let r = m.evaluate(w, v, b);
                    for q in Quantity::ALL {
                        for x in [-44.0, 0.0, 44.0] {
                            let z = r.value(q, x);
                            assert!(
                                z.re.is_finite() && z.im.is_finite(),
                                "{q:?} ω {w} V {v} β {b}"
                            );
                        }
                    }
                }
            }
        }
    }
}
