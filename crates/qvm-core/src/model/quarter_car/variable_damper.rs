//! The variable damper under an on-off law: its switching product, its guard and the state
//! after a crossing, with Filippov sliding between its ends.

use super::{Mode, QuarterCar, State};
use crate::model::control::{ControlLaw, Measured};
use crate::model::damper::DamperRange;
use crate::model::device::DeviceState;
use crate::road::Road;

impl<R: Road + ?Sized, L: ControlLaw> QuarterCar<'_, R, L> {
    /// An on-off law's switching factor times `v` at `(t, x)`, judged with the damper force
    /// `d` (positive: `c_max` holds).
    #[inline]
    pub(crate) fn switching_product(
        &self,
        t: f64,
        x: &State,
        d: f64,
        coupling: super::Coupling,
    ) -> f64 {
        let spring = self.elements.spring(x[0] - x[1]) + coupling.spring;
        let m = Measured::of(x, self.measured_road(t));
        let accel = (-spring + d) * self.inv_mass[0] + coupling.body;
        self.law.switching_factor(&m, accel) * m.relative_velocity()
    }

    /// The variable damper's equivalent (sliding) force and its two ends at `(t, x)`.
    fn sliding_and_ends(
        &self,
        range: &DamperRange,
        t: f64,
        x: &State,
        mode: Mode,
        coupling: super::Coupling,
    ) -> [f64; 3] {
        let eq = self
            .forces_coupled(
                x,
                mode.with(DeviceState::Sliding),
                self.road.height(t),
                None,
                coupling,
            )
            .device;
        let [high, low] = self.ends(range, x[2] - x[3]);
        [eq, high, low]
    }

    /// The on-off law's guard: `a v` judged at `c_max` while ON, `-a v` judged at `c_min`
    /// while OFF, and while sliding the product of the equivalent force's distances to both
    /// ends (positive while it lies between them).
    pub(super) fn on_off_guard(
        &self,
        range: &DamperRange,
        t: f64,
        x: &State,
        mode: Mode,
        coupling: super::Coupling,
    ) -> f64 {
        let rel = x[2] - x[3];
        match mode.device {
            DeviceState::On => self.switching_product(t, x, self.high_end(range, rel), coupling),
            DeviceState::Off => -self.switching_product(t, x, self.low_end(range, rel), coupling),
            _ => {
                let [eq, high, low] = self.sliding_and_ends(range, t, x, mode, coupling);
                (eq - low) * (high - eq)
            }
        }
    }

    /// The on-off law's state after its guard crossed: sliding while the equivalent force
    /// lies strictly between the ends (both sides push onto the surface) or neither rule
    /// holds, else the state whose rule holds (the other one when both do).
    pub(super) fn on_off_transition(
        &self,
        range: &DamperRange,
        t: f64,
        x: &State,
        mode: Mode,
        coupling: super::Coupling,
    ) -> DeviceState {
        let [eq, high, low] = self.sliding_and_ends(range, t, x, mode, coupling);
        if mode.device == DeviceState::Sliding {
            return if (eq - high).abs() <= (eq - low).abs() {
                DeviceState::On
            } else {
                DeviceState::Off
            };
        }
        if (eq - low) * (high - eq) > 0.0 {
            return DeviceState::Sliding;
        }
        let on = self.switching_product(t, x, high, coupling) > 0.0;
        let off = self.switching_product(t, x, low, coupling) <= 0.0;
        match (on, off) {
            (true, false) => DeviceState::On,
            (false, true) => DeviceState::Off,
            // Neither rule holds: on a surface that moves with the damper's force (ADD's,
            // SH-ADD's) the force that holds it lies between the ends, where the test above
            // can round either way at the crossing.
            (false, false) => DeviceState::Sliding,
            _ if mode.device == DeviceState::On => DeviceState::Off,
            _ => DeviceState::On,
        }
    }
}
