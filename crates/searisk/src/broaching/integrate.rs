//! Time integration behind a small trait of our own: adaptive Dormand–Prince 5(4) (DOPRI5)
//! from the `differential-equations` crate, with event location (Brent–Dekker on the dense
//! output) for stopping on capsize, broaching or capture.
//!
//! Keeping the trait ours means the equations of motion never see the crate's types, and the
//! integrator can be swapped (DOP853, a fixed step) without touching the models.

use differential_equations::prelude::*;

use crate::error::{Error, Result};

/// A first-order system ẏ = f(t, y) with N states.
pub trait Dynamics<const N: usize> {
    /// Writes f(t, y) into `dy`.
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
}

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Output interval [s] of the returned trajectory.
    pub output_step: f64,
    /// Largest step [s] (0: unlimited).
    pub max_step: f64,
    /// Most steps before giving up.
    pub max_steps: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            rtol: 1e-8,
            atol: 1e-10,
            output_step: 0.1,
            max_step: 0.0,
            max_steps: 10_000_000,
        }
    }
}

/// The result of an integration.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<const N: usize> {
    /// Output times [s].
    pub t: Vec<f64>,
    /// States at those times.
    pub y: Vec<[f64; N]>,
    /// Whether the stop condition ended the run (its time and state are the last output).
    pub stopped: bool,
}

struct Wrap<'a, const N: usize, D: Dynamics<N>>(&'a D);

impl<const N: usize, D: Dynamics<N>> ODE<f64, [f64; N]> for Wrap<'_, N, D> {
    fn diff(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        self.0.rhs(t, y, dydt);
    }
}

/// A stop condition g(t, y): the run ends where it first crosses zero.
pub type StopFn<'a, const N: usize> = &'a dyn Fn(f64, &[f64; N]) -> f64;

struct Stop<'a, const N: usize>(StopFn<'a, N>);

impl<const N: usize> Event<f64, [f64; N]> for Stop<'_, N> {
    fn config(&self) -> EventConfig {
        EventConfig::default().terminal()
    }
    fn event(&self, t: f64, y: &[f64; N]) -> f64 {
        (self.0)(t, y)
    }
}

/// Integrates from t₀ to t₁, stopping where `stop(t, y)` first crosses zero (any direction).
pub fn integrate<const N: usize, D: Dynamics<N>>(
    model: &D,
    t0: f64,
    t1: f64,
    y0: [f64; N],
    settings: &Settings,
    stop: Option<StopFn<'_, N>>,
) -> Result<Trajectory<N>> {
    if t1 <= t0 || !t0.is_finite() || !t1.is_finite() {
        return Err(Error::Inconsistent(format!(
            "integration from {t0} s to {t1} s"
        )));
    }
    if let Some(v) = y0.iter().find(|v| !v.is_finite()) {
        return Err(Error::out_of_range("initial state", *v, "finite values"));
    }
    let mut method = ExplicitRungeKutta::dopri5()
        .rtol(settings.rtol)
        .atol(settings.atol)
        .max_steps(settings.max_steps);
    if settings.max_step > 0.0 {
        method = method.h_max(settings.max_step);
    }
    let wrap = Wrap(model);
    let ivp = IVP::ode(&wrap, t0, t1, y0)
        .method(method)
        .even(settings.output_step);
    let sol = match stop {
        Some(g) => {
            let ev = Stop(g);
            ivp.event(&ev).solve()
        }
        None => ivp.solve(),
    }
    .map_err(|e| Error::Numerical(format!("time integration failed: {e:?}")))?;
    let stopped = matches!(sol.status, Status::Interrupted);
    let (t, y): (Vec<f64>, Vec<[f64; N]>) = sol.iter().map(|(t, y)| (*t, *y)).unzip();
    if let Some(bad) = y.iter().flatten().find(|v| !v.is_finite()) {
        return Err(Error::Numerical(format!("the simulation diverged ({bad})")));
    }
    Ok(Trajectory { t, y, stopped })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    struct Oscillator(f64);
    impl Dynamics<2> for Oscillator {
        fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -self.0 * self.0 * y[0];
        }
    }

    /// Undamped roll with a nonlinear restoring moment: φ̈ = −ω²(sin φ)(1 − φ²/φ_v²).
    struct Roll {
        w: f64,
        phi_v: f64,
    }
    impl Roll {
        fn potential(&self, phi: f64) -> f64 {
            // ∫ ω² sin φ (1 − φ²/φv²) dφ.
            let w2 = self.w * self.w;
            let a = self.phi_v * self.phi_v;
            w2 * ((1.0 - phi.cos())
                - (2.0 * phi * phi.sin() - (phi * phi - 2.0) * phi.cos() - 2.0) / a)
        }
    }
    impl Dynamics<2> for Roll {
        fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -self.w * self.w * y[0].sin() * (1.0 - y[0] * y[0] / (self.phi_v * self.phi_v));
        }
    }

    #[test]
    fn harmonic_oscillator_matches_the_exact_solution() {
        let w = 0.7;
        let r = integrate(
            &Oscillator(w),
            0.0,
            100.0,
            [1.0, 0.0],
            &Settings::default(),
            None,
        )
        .unwrap();
        for (t, y) in r.t.iter().zip(&r.y) {
            assert!((y[0] - (w * t).cos()).abs() < 1e-6, "t {t}: {}", y[0]);
        }
        assert!(!r.stopped && (r.t.last().unwrap() - 100.0).abs() < 1e-9);
    }

    #[test]
    fn undamped_nonlinear_roll_conserves_energy() {
        let m = Roll { w: 0.6, phi_v: 1.2 };
        let y0 = [0.8, 0.0];
        let e0 = m.potential(y0[0]);
        // DOPRI5 is not symplectic: the drift over ~95 roll periods shrinks with the tolerance.
        for (rtol, bound) in [(1e-8, 1e-5), (1e-10, 2e-7)] {
            let s = Settings {
                rtol,
                atol: rtol * 1e-2,
                ..Settings::default()
            };
            let r = integrate(&m, 0.0, 1000.0, y0, &s, None).unwrap();
            for y in &r.y {
                let e = 0.5 * y[1] * y[1] + m.potential(y[0]);
                assert!((e - e0).abs() < bound * e0, "rtol {rtol}: {e} vs {e0}");
            }
        }
    }

    #[test]
    fn events_stop_at_the_located_crossing() {
        // cos(ωt) first reaches 0 at t = π/(2ω).
        let w = 0.7;
        let stop = |_t: f64, y: &[f64; 2]| y[0];
        let r = integrate(
            &Oscillator(w),
            0.0,
            100.0,
            [1.0, 0.0],
            &Settings::default(),
            Some(&stop),
        )
        .unwrap();
        assert!(r.stopped);
        assert!(
            (r.t.last().unwrap() - PI / (2.0 * w)).abs() < 1e-6,
            "{}",
            r.t.last().unwrap()
        );
        assert!(integrate(
            &Oscillator(w),
            1.0,
            0.0,
            [1.0, 0.0],
            &Settings::default(),
            None
        )
        .is_err());
    }
}
