//! A quarter car whose device has states of its own (an actuator's lag, an MR damper's voltage
//! and hysteresis): the car's four states first and the device's after them, and the car's
//! forces, guards and transitions with the device's force in place of the law's, and a
//! switching rule of the device's own where it has one.

use super::control::ControlLaw;
use super::device::DeviceState;
use super::quarter_car::{Coupling, Guard, Mode, QuarterCar, State};
use crate::ode::OdeSystem;
use crate::road::Road;
use nalgebra::SVector;

/// A device with states of its own beside a quarter car's four, of `N` states in all.
pub trait DeviceStates<const N: usize> {
    /// The road the car runs on.
    type Road: Road + ?Sized;
    /// The car's control law.
    type Law: ControlLaw;

    /// The car.
    fn car(&self) -> &QuarterCar<'_, Self::Road, Self::Law>;

    /// The device's force on the body at `y`, N.
    fn force(&self, y: &SVector<f64, N>) -> f64;

    /// The rates of the device's own states (entries 4 and up; the car's entries are unused)
    /// at `y` in `mode` on the road at `zr`.
    fn rates(&self, y: &SVector<f64, N>, mode: Mode, zr: f64) -> SVector<f64, N>;

    /// The device's own on-off rule at `(t, y)`, positive where it is ON (`None`: it has
    /// none). It is mode-free, so each crossing is transversal and no first-order sliding
    /// arises (a second-order slide chatters: docs/hardware.md).
    fn switching(&self, _t: f64, _y: &SVector<f64, N>) -> Option<f64> {
        None
    }
}

/// The car's state within `y`.
#[inline(always)]
pub fn car_state<const N: usize>(y: &SVector<f64, N>) -> State {
    State::new(y[0], y[1], y[2], y[3])
}

impl<D: DeviceStates<N>, const N: usize> OdeSystem<N> for D {
    type Mode = Mode;
    type Guard = Guard;
    const GUARDS: &'static [Guard] = &Guard::ALL;

    fn initial_mode(&self, t: f64, y: &SVector<f64, N>) -> Mode {
        let mut mode = self.car().initial_mode(t, &car_state(y));
        if let Some(p) = self.switching(t, y) {
            mode.device = if p > 0.0 {
                DeviceState::On
            } else {
                DeviceState::Off
            };
        }
        mode
    }

    #[inline]
    fn input(&self, t: f64) -> f64 {
        self.car().road.height(t)
    }

    #[inline]
    fn inputs(&self, ts: &[f64], out: &mut [f64]) {
        self.car().road.heights(ts, out);
    }

    #[inline]
    fn derivative(
        &self,
        _t: f64,
        y: &SVector<f64, N>,
        mode: Mode,
        zr: f64,
    ) -> (SVector<f64, N>, f64) {
        let car = self.car();
        let x = car_state(y);
        let forces = car.forces(&x, mode, zr, Some(self.force(y)));
        let (a_s, a_u) = car.accelerations(&forces, mode);
        let mut dy = self.rates(y, mode, zr);
        (dy[0], dy[1], dy[2], dy[3]) = (x[2], x[3], a_s, a_u);
        // The contact force from the same forces, as the quarter car's own monitor.
        (dy, car.contact_force(forces.tire))
    }

    fn integrand(&self, t: f64, y: &SVector<f64, N>, dy: &SVector<f64, N>, mode: Mode) -> f64 {
        let dx = car_state(dy);
        self.car().integrand(t, &car_state(y), &dx, mode)
    }

    fn has_guards(&self, mode: Mode) -> bool {
        self.car().any_guard(mode)
    }

    fn guard(&self, t: f64, y: &SVector<f64, N>, mode: Mode, which: Guard) -> Option<f64> {
        if which == Guard::Device {
            if let Some(p) = self.switching(t, y) {
                // A sampled controller decides at its samples alone.
                let sampled = self.car().actuator.sample_rate.is_some();
                return (!sampled).then_some(if mode.device == DeviceState::On {
                    p
                } else {
                    -p
                });
            }
        }
        let f = self.force(y);
        self.car()
            .guard_lagged(t, &car_state(y), mode, which, Some(f), Coupling::NONE)
    }

    fn guard_instant(&self, mode: Mode, which: Guard) -> Option<f64> {
        self.car().instant_of(mode, which)
    }

    fn transition(&self, t: f64, y: &SVector<f64, N>, mode: Mode, which: Guard) -> Mode {
        if which == Guard::Device && self.switching(t, y).is_some() {
            let device = match mode.device {
                DeviceState::On => DeviceState::Off,
                _ => DeviceState::On,
            };
            return Mode { device, ..mode };
        }
        let f = self.force(y);
        if which == Guard::ControllerSample {
            if let Some(p) = self.switching(t, y) {
                // The sampled decision: ON while the product is positive at the sample.
                let next = self.car().transition_lagged(
                    t,
                    &car_state(y),
                    mode,
                    which,
                    Some(f),
                    Coupling::NONE,
                );
                let device = if p > 0.0 {
                    DeviceState::On
                } else {
                    DeviceState::Off
                };
                return Mode { device, ..next };
            }
        }
        self.car()
            .transition_lagged(t, &car_state(y), mode, which, Some(f), Coupling::NONE)
    }

    fn project(&self, t: f64, y: &SVector<f64, N>, mode: Mode) -> SVector<f64, N> {
        let p = self.car().project(t, &car_state(y), mode);
        let mut out = *y;
        (out[0], out[1], out[2], out[3]) = (p[0], p[1], p[2], p[3]);
        out
    }

    fn monitor(&self, t: f64, y: &SVector<f64, N>, mode: Mode) -> Option<f64> {
        self.car().monitor(t, &car_state(y), mode)
    }
}
