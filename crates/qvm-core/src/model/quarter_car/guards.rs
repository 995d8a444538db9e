//! The quarter car's guards: the device's switching surface, the tire's lift-off, the sampled
//! controller's instants and the end stops; the mode after each crossing, and at the start.

use super::{Coupling, Guard, Mode, QuarterCar, State};
use crate::model::control::{ControlLaw, Measured};
use crate::model::device::{Device, DeviceState};
use crate::model::switching::OnOffRule;
use crate::model::tire_contact::TireContact;
use crate::road::Road;

impl<R: Road + ?Sized, L: ControlLaw> QuarterCar<'_, R, L> {
    /// The equivalent and OFF forces at `(t, x)`, for the switching rule.
    fn equivalent_and_off(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        lagged: Option<f64>,
        coupling: Coupling,
    ) -> (f64, f64) {
        let eq = self
            .forces_coupled(
                x,
                mode.with(DeviceState::Sliding),
                self.road.height(t),
                lagged,
                coupling,
            )
            .device;
        (eq, self.off_force(x[2] - x[3]))
    }

    /// The device's guard: positive while its state holds.
    #[inline(always)]
    fn device_guard(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        lagged: Option<f64>,
        coupling: Coupling,
    ) -> Option<f64> {
        if mode.device == DeviceState::Smooth {
            return None;
        }
        if let Device::VariableDamper(range) = self.device {
            return Some(self.on_off_guard(&range, t, x, mode, coupling));
        }
        let command = self.device_command(x, mode, self.measured_road(t), lagged);
        OnOffRule.guard(mode.device, command, x[2] - x[3], || {
            self.equivalent_and_off(t, x, mode, lagged, coupling)
        })
    }

    /// The tire's guard: the contact force on the road, or the lift above the free length.
    #[inline]
    fn contact_guard(&self, t: f64, x: &State, mode: Mode) -> Option<f64> {
        if self.tire_contact == TireContact::Bilateral {
            return None;
        }
        let delta = x[1] - self.road.height(t);
        Some(if mode.airborne {
            delta - self.liftoff_deflection
        } else {
            self.contact_force(self.elements.tire(delta))
        })
    }

    fn device_transition(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        lagged: Option<f64>,
        coupling: Coupling,
    ) -> DeviceState {
        if let Device::VariableDamper(range) = self.device {
            return self.on_off_transition(&range, t, x, mode, coupling);
        }
        let rel = x[2] - x[3];
        let road_height = self.measured_road(t);
        let command = self.device_command(x, mode, road_height, lagged);
        let eq_off = self.equivalent_and_off(t, x, mode, lagged, coupling);
        // Which factor of F v changed sign? Compare each to its own scale.
        let v_scale = x[2].abs() + x[3].abs();
        let f_scale = self.law.force_scale(&Measured::of(x, road_height));
        let rel_small = rel.abs() * f_scale <= command.abs() * v_scale;
        OnOffRule.after_crossing(mode.device, command, rel, eq_off, rel_small)
    }

    /// Whether any guard exists in `mode`: the semi-active device's, the unilateral tire's, the
    /// sampling controller's.
    #[inline(always)]
    pub(crate) fn any_guard(&self, mode: Mode) -> bool {
        mode.device != DeviceState::Smooth
            || self.tire_contact == TireContact::Unilateral
            || self.actuator.sample_rate.is_some()
            || self.stops.any()
    }

    /// Guard `which`, with the device force given by a lag state when `lagged` is set.
    #[inline(always)]
    pub(crate) fn guard_lagged(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        which: Guard,
        lagged: Option<f64>,
        coupling: Coupling,
    ) -> Option<f64> {
        match which {
            Guard::Device => self.device_guard(t, x, mode, lagged, coupling),
            Guard::TireContact => self.contact_guard(t, x, mode),
            Guard::ControllerSample => self.actuator.sample_guard(t, mode.sample),
            Guard::EndStop => self.stops.guard(mode.stop, x[0] - x[1]),
        }
    }

    /// The instant of guard `which` when it depends on time alone (the controller's sample).
    #[inline(always)]
    pub(crate) fn instant_of(&self, mode: Mode, which: Guard) -> Option<f64> {
        match which {
            Guard::ControllerSample => self.actuator.sample_instant(mode.sample),
            Guard::Device | Guard::TireContact | Guard::EndStop => None,
        }
    }

    /// The mode after guard `which` crossed.
    pub(crate) fn transition_lagged(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        which: Guard,
        lagged: Option<f64>,
        coupling: Coupling,
    ) -> Mode {
        let mut next = mode;
        match which {
            Guard::Device => next.device = self.device_transition(t, x, mode, lagged, coupling),
            Guard::TireContact => next.airborne = !mode.airborne,
            Guard::EndStop => next.stop = self.stops.after_crossing(mode.stop, x[0] - x[1]),
            Guard::ControllerSample => {
                // A controller sample: hold the new command and re-decide the device state.
                next.sample += 1;
                next.held = self.desired_force(x, self.measured_road(t));
                if matches!(self.device, Device::Dissipative)
                    && self
                        .device_guard(t, x, next, lagged, coupling)
                        .is_some_and(|g| g < 0.0)
                {
                    next.device = self.device_transition(t, x, next, lagged, coupling);
                }
            }
        }
        next
    }

    /// The mode at `(t, x)` with `coupling` (see [`QuarterCar::forces_coupled`]).
    pub(crate) fn initial_mode_coupled(&self, t: f64, x: &State, coupling: Coupling) -> Mode {
        let desired = self.desired_force(x, self.measured_road(t));
        let device = match self.device {
            Device::Dissipative => OnOffRule.initial(desired, x[2] - x[3]),
            Device::VariableDamper(range) if self.law.on_off().is_some() => {
                if self.switching_product(t, x, self.high_end(&range, x[2] - x[3]), coupling) > 0.0
                {
                    DeviceState::On
                } else {
                    DeviceState::Off
                }
            }
            _ => DeviceState::Smooth,
        };
        let airborne = self.tire_contact == TireContact::Unilateral
            && x[1] - self.road.height(t) > self.liftoff_deflection;
        Mode {
            device,
            airborne,
            held: desired,
            sample: 0,
            stop: self.stops.initial(x[0] - x[1]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Actuator, EndStops, Gains, StopContact};
    use crate::road::BumpSequence;
    use crate::{SystemKind, Vehicle};

    /// `any_guard` may only say `false` when every guard is absent: the solver then skips them.
    #[test]
    fn any_guard_is_false_only_without_guards() {
        let road = BumpSequence::paper();
        let x = State::new(0.01, 0.005, 0.2, -0.1);
        let stop = EndStops {
            bump: None,
            rebound: Some(crate::model::EndStop {
                gap: 0.05,
                k1: 1e5,
                k3: 0.0,
                damping: 0.0,
                table: None,
            }),
        };
        for kind in SystemKind::ALL {
            for contact in [TireContact::Bilateral, TireContact::Unilateral] {
                for (sample_rate, stops) in [
                    (None, EndStops::default()),
                    (Some(200.0), EndStops::default()),
                    (None, stop.clone()),
                ] {
                    let car = QuarterCar::new(kind, Vehicle::paper(), Gains::paper_best(), &road)
                        .with_tire_contact(contact)
                        .with_actuator(Actuator {
                            sample_rate,
                            ..Actuator::default()
                        })
                        .with_stops(stops);
                    for device in [
                        DeviceState::Smooth,
                        DeviceState::On,
                        DeviceState::Off,
                        DeviceState::Sliding,
                    ] {
                        for (airborne, stop_at) in [
                            (false, StopContact::Free),
                            (true, StopContact::Free),
                            (false, StopContact::Rebound),
                        ] {
                            let mode = Mode {
                                device,
                                airborne,
                                held: 10.0,
                                sample: 3,
                                stop: stop_at,
                            };
                            let some = Guard::ALL.iter().any(|&w| {
                                car.guard_lagged(0.6, &x, mode, w, None, Coupling::NONE)
                                    .is_some()
                            });
                            assert_eq!(car.any_guard(mode), some, "{kind:?} {contact:?} {mode:?}");
                        }
                    }
                }
            }
        }
    }
}
