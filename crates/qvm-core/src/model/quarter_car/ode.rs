//! The quarter car as the solver's hybrid system: its right-hand side, guards and monitor
//! ([`OdeSystem`]).

use super::{Coupling, Guard, Mode, QuarterCar, State};
use crate::model::control::ControlLaw;
use crate::model::device::{Device, DeviceState};
use crate::model::tire_contact::TireContact;
use crate::ode::OdeSystem;
use crate::road::Road;
use crate::vehicle::G;

impl<R: Road + ?Sized, L: ControlLaw> OdeSystem<4> for QuarterCar<'_, R, L> {
    type Mode = Mode;
    type Guard = Guard;
    const GUARDS: &'static [Guard] = &Guard::ALL;

    fn initial_mode(&self, t: f64, x: &State) -> Mode {
        self.initial_mode_coupled(t, x, Coupling::NONE)
    }

    #[inline(always)]
    fn derivative(&self, _t: f64, x: &State, mode: Mode, road_height: f64) -> (State, f64) {
        let forces = self.forces(x, mode, road_height, None);
        let (a_s, a_u) = self.accelerations(&forces, mode);
        // The contact force, the monitor of the bilateral tire (a unilateral tire has none, and
        // the value goes unused).
        let contact = self.contact_force(forces.tire);
        (State::new(x[2], x[3], a_s, a_u), contact)
    }

    #[inline(always)]
    fn input(&self, t: f64) -> f64 {
        self.road.height(t)
    }

    #[inline(always)]
    fn inputs(&self, ts: &[f64], out: &mut [f64]) {
        self.road.heights(ts, out);
    }

    #[inline]
    fn integrand(&self, _t: f64, _x: &State, dx: &State, _mode: Mode) -> f64 {
        // ((z̈_s/g)^2 + α (z̈_u/g)^2), with one multiplication by 1/g^2.
        (dx[2] * dx[2] + self.alpha * dx[3] * dx[3]) * (1.0 / (G * G))
    }

    #[inline(always)]
    fn has_guards(&self, mode: Mode) -> bool {
        self.any_guard(mode)
    }

    #[inline(always)]
    fn guard(&self, t: f64, x: &State, mode: Mode, which: Guard) -> Option<f64> {
        self.guard_lagged(t, x, mode, which, None, Coupling::NONE)
    }

    #[inline(always)]
    fn guard_instant(&self, mode: Mode, which: Guard) -> Option<f64> {
        self.instant_of(mode, which)
    }

    fn transition(&self, t: f64, x: &State, mode: Mode, which: Guard) -> Mode {
        self.transition_lagged(t, x, mode, which, None, Coupling::NONE)
    }

    fn project(&self, _t: f64, x: &State, mode: Mode) -> State {
        if mode.device == DeviceState::Sliding && matches!(self.device, Device::Dissipative) {
            // Lock the suspension, conserving momentum.
            let v = &self.vehicle;
            let w = (v.ms * x[2] + v.mu * x[3]) / v.total_mass();
            State::new(x[0], x[1], w, w)
        } else {
            *x
        }
    }

    fn monitor(&self, t: f64, x: &State, _mode: Mode) -> Option<f64> {
        // Vertical contact force F_z = g (m_s + m_u) - F_t of the bilateral tire; a unilateral
        // tire never pulls, its flights are the mode changes instead.
        (self.tire_contact == TireContact::Bilateral)
            .then(|| self.contact_force(self.elements.tire(x[1] - self.road.height(t))))
    }
}
