//! A controlled quarter car whose device force follows the command through a first-order lag.

use super::control::ControlLaw;
use super::quarter_car::{Coupling, Guard, Mode, QuarterCar, State};
use crate::ode::OdeSystem;
use crate::road::Road;
use nalgebra::SVector;

/// The state with an actuator lag: `[z_s, z_u, ż_s, ż_u, F]`.
pub type LagState = SVector<f64, 5>;

/// A controlled quarter car whose device force `F` follows the command through a first-order
/// lag, `τ dF/dt = F_cmd - F` (the command saturated and, under sampled control, held). The
/// semi-active device produces `F` when ON and switches on the sign of `F v`.
pub struct LaggedQuarterCar<'c, 'r, R: Road + ?Sized, L: ControlLaw = super::Skyhook> {
    /// The underlying model.
    pub car: &'c QuarterCar<'r, R, L>,
    /// The time constant `τ`, s (> 0).
    pub tau: f64,
}

fn split(y: &LagState) -> (State, f64) {
    (State::new(y[0], y[1], y[2], y[3]), y[4])
}

impl<R: Road + ?Sized, L: ControlLaw> OdeSystem<5> for LaggedQuarterCar<'_, '_, R, L> {
    type Mode = Mode;
    type Guard = Guard;
    const GUARDS: &'static [Guard] = &Guard::ALL;

    fn initial_mode(&self, t: f64, y: &LagState) -> Mode {
        self.car.initial_mode(t, &split(y).0)
    }

    #[inline]
    fn input(&self, t: f64) -> f64 {
        self.car.road.height(t)
    }

    #[inline]
    fn inputs(&self, ts: &[f64], out: &mut [f64]) {
        self.car.road.heights(ts, out);
    }

    #[inline]
    fn derivative(&self, _t: f64, y: &LagState, mode: Mode, zr: f64) -> (LagState, f64) {
        let (x, f) = split(y);
        let forces = self.car.forces(&x, mode, zr, Some(f));
        let (a_s, a_u) = self.car.accelerations(&forces, mode);
        let target = self.car.commanded_force(&x, mode, zr);
        // The contact force from the same forces, as the quarter car's own monitor.
        let contact = self.car.contact_force(forces.tire);
        (
            LagState::from([x[2], x[3], a_s, a_u, (target - f) / self.tau]),
            contact,
        )
    }

    fn integrand(&self, t: f64, y: &LagState, dy: &LagState, mode: Mode) -> f64 {
        let dx = State::new(dy[0], dy[1], dy[2], dy[3]);
        self.car.integrand(t, &split(y).0, &dx, mode)
    }

    fn has_guards(&self, mode: Mode) -> bool {
        self.car.any_guard(mode)
    }

    fn guard(&self, t: f64, y: &LagState, mode: Mode, which: Guard) -> Option<f64> {
        let (x, f) = split(y);
        self.car
            .guard_lagged(t, &x, mode, which, Some(f), Coupling::NONE)
    }

    fn guard_instant(&self, mode: Mode, which: Guard) -> Option<f64> {
        self.car.instant_of(mode, which)
    }

    fn transition(&self, t: f64, y: &LagState, mode: Mode, which: Guard) -> Mode {
        let (x, f) = split(y);
        self.car
            .transition_lagged(t, &x, mode, which, Some(f), Coupling::NONE)
    }

    fn project(&self, t: f64, y: &LagState, mode: Mode) -> LagState {
        let (x, f) = split(y);
        let p = self.car.project(t, &x, mode);
        LagState::from([p[0], p[1], p[2], p[3], f])
    }

    fn monitor(&self, t: f64, y: &LagState, mode: Mode) -> Option<f64> {
        self.car.monitor(t, &split(y).0, mode)
    }
}
