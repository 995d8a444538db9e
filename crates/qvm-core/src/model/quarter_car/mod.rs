//! The quarter vehicle: body and wheel masses, the element laws, a device with its control law,
//! a tire contact, on a road; its right-hand side, guards and monitor.

mod lanes;
mod variable_damper;

pub(crate) use lanes::QuarterCarLanes;

use super::actuator::Actuator;
use super::control::{ControlLaw, Measured, SlidingForce};
use super::damper::DamperRange;
use super::damper_band::DamperBand;
use super::device::{equivalent_force, on_weight, Device, DeviceState, Forces};
use super::elements::{quadratic_damper, Elements};
use super::end_stop::{EndStops, StopContact};
use super::skyhook::{Gains, Skyhook};
use super::switching::OnOffRule;
use super::system::SystemKind;
use super::tire_contact::TireContact;
use crate::ode::OdeSystem;
use crate::road::Road;
use crate::vehicle::{Vehicle, G};
use nalgebra::SVector;

/// The state `[z_s, z_u, ż_s, ż_u]`.
pub type State = SVector<f64, 4>;

/// The discrete mode of the model: the device state, whether the wheel is in the air
/// (unilateral tire), and a sampled controller's held command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// The device state.
    pub device: DeviceState,
    /// The wheel has left the road (unilateral tire only).
    pub airborne: bool,
    /// The command held since the last controller sample (sampled control only).
    pub held: f64,
    /// Index of the last controller sample.
    pub sample: u64,
    /// The end stop engaged, if any.
    pub stop: StopContact,
}

impl Mode {
    /// A smooth device with the wheel on the road.
    pub const SMOOTH: Mode = Mode {
        device: DeviceState::Smooth,
        airborne: false,
        held: 0.0,
        sample: 0,
        stop: StopContact::Free,
    };

    fn with(self, device: DeviceState) -> Mode {
        Mode { device, ..self }
    }
}

/// The quarter car's guards: each ends a mode when it turns negative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Guard {
    /// The semi-active device's switching surface.
    Device,
    /// The unilateral tire's lift-off or touch-down.
    TireContact,
    /// The sampled controller's next sample instant.
    ControllerSample,
    /// An end stop's engagement or release.
    EndStop,
}

impl Guard {
    /// Every guard, in the order the solver checks them.
    pub const ALL: [Guard; 4] = [
        Guard::Device,
        Guard::TireContact,
        Guard::ControllerSample,
        Guard::EndStop,
    ];
}

/// What a corner of a larger vehicle takes from the rest of it (zero in the quarter car): the
/// body's acceleration at the corner from everything but this corner's spring and device, and
/// a force its spring carries besides its own (an anti-roll bar's), N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Coupling {
    /// The body's acceleration at the corner from the rest of the vehicle, m/s^2.
    pub(crate) body: f64,
    /// A force in parallel with the spring, positive as the spring's, N.
    pub(crate) spring: f64,
}

impl Coupling {
    /// Nothing from the rest: the quarter car.
    pub(crate) const NONE: Coupling = Coupling {
        body: 0.0,
        spring: 0.0,
    };

    /// The body's acceleration `body` from the rest, nothing in parallel with the spring.
    pub(crate) fn body(body: f64) -> Coupling {
        Coupling { body, spring: 0.0 }
    }
}

/// Body and wheel accelerations from the spring, device and tire forces and `[1/m_s, 1/m_u]`,
/// in one lane or several.
#[inline(always)]
fn body_and_wheel<T: crate::ode::Real>(
    spring: T,
    device: T,
    tire: T,
    [inv_ms, inv_mu]: [T; 2],
) -> (T, T) {
    (
        (-spring + device) * inv_ms,
        (spring - device - tire) * inv_mu,
    )
}

/// A quarter vehicle on a road: the right-hand side and its derived outputs.
///
/// ```
/// use qvm_core::{model::QuarterCar, road::Flat, Gains, SystemKind, Vehicle};
/// let car = QuarterCar::new(SystemKind::Passive, Vehicle::paper(), Gains::paper_best(), &Flat);
/// let f = car.forces(&[0.01, 0.0, 0.0, 0.0].into(), qvm_core::Mode::SMOOTH, 0.0, None);
/// assert!((f.spring - (15302.0 * 0.01 + 2728.0 * 1e-6)).abs() < 1e-12);
/// ```
#[derive(Clone)]
pub struct QuarterCar<'r, R: Road + ?Sized, L: ControlLaw = Skyhook> {
    elements: Elements,
    device: Device,
    /// The control law the device follows.
    pub law: L,
    vehicle: Vehicle,
    /// `1/m_b`, `1/m_u`, `1/(m_s + m_u)` (the right-hand side multiplies).
    inv_mass: [f64; 3],
    /// The body's effective mass at the axle `m_b` and `m_b + m_u`: `m_s` in the quarter car,
    /// `1 / (1/m + a^2/I_y)` at a half car's axle.
    body_mass: [f64; 2],
    /// The road.
    pub road: &'r R,
    /// The weight `α` of the wheel acceleration in the objective (Eq. 24).
    pub alpha: f64,
    /// Bilateral (the paper's) or unilateral tire.
    pub tire_contact: TireContact,
    /// Tire deflection `δ0` at which the dynamic tire force equals the static load, m.
    liftoff_deflection: f64,
    /// Actuator limits, sampling and the semi-active low state.
    pub actuator: Actuator,
    /// The end stops.
    pub stops: EndStops,
}

impl<'r, R: Road + ?Sized> QuarterCar<'r, R, Skyhook> {
    /// One of the paper's systems with the skyhook gains `gains` and the objective weight
    /// `α = 5`.
    pub fn new(kind: SystemKind, vehicle: Vehicle, gains: Gains, road: &'r R) -> Self {
        QuarterCar::assemble(
            Elements::new(kind.elements(), vehicle),
            kind.device(),
            Skyhook { gains },
            vehicle,
            road,
        )
    }
}

impl<'r, R: Road + ?Sized, L: ControlLaw> QuarterCar<'r, R, L> {
    /// A quarter car from its parts, with the objective weight `α = 5`, the bilateral tire and
    /// the ideal actuator.
    pub fn assemble(
        elements: Elements,
        device: Device,
        law: L,
        vehicle: Vehicle,
        road: &'r R,
    ) -> Self {
        let liftoff_deflection = elements.free_length_deflection();
        QuarterCar {
            elements,
            device,
            law,
            vehicle,
            inv_mass: [
                1.0 / vehicle.ms,
                1.0 / vehicle.mu,
                1.0 / vehicle.total_mass(),
            ],
            body_mass: [vehicle.ms, vehicle.total_mass()],
            road,
            alpha: 5.0,
            tire_contact: TireContact::Bilateral,
            liftoff_deflection,
            actuator: Actuator::default(),
            stops: EndStops::default(),
        }
    }

    /// As one axle of a body whose effective mass at the axle is `mass` (a half car's axle):
    /// sliding and acceleration-switching decisions use it, with the rest of the body's
    /// acceleration at the axle given to them as the coupling.
    pub(crate) fn at_axle_of(mut self, mass: f64) -> Self {
        self.body_mass = [mass, mass + self.vehicle.mu];
        self.inv_mass[0] = 1.0 / mass;
        self
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The element laws.
    pub fn elements(&self) -> &Elements {
        &self.elements
    }

    /// The device.
    pub fn device(&self) -> Device {
        self.device
    }

    /// Tire deflection `δ0` at which the dynamic tire force equals the static load (the
    /// tire's free length), m: where a unilateral tire leaves and meets the road.
    pub fn liftoff_deflection(&self) -> f64 {
        self.liftoff_deflection
    }

    /// With the objective weight `α`.
    pub fn with_alpha(mut self, alpha: f64) -> Self {
        self.alpha = alpha;
        self
    }

    /// With actuator limits, sampling or a semi-active low state.
    pub fn with_actuator(mut self, actuator: Actuator) -> Self {
        self.actuator = actuator;
        self
    }

    /// With end stops.
    pub fn with_stops(mut self, stops: EndStops) -> Self {
        self.stops = stops;
        self
    }

    /// With a unilateral or bilateral tire.
    pub fn with_tire_contact(mut self, contact: TireContact) -> Self {
        self.tire_contact = contact;
        self
    }

    /// The law's desired force at `x` on a road at `road_height`.
    #[inline(always)]
    pub fn desired_force(&self, x: &State, road_height: f64) -> f64 {
        self.law.desired_force(&Measured::of(x, road_height))
    }

    /// The road height a law measures at `t`: the road's for a law that reads it, else 0
    /// (spares a road evaluation in every guard of the laws that do not).
    #[inline(always)]
    fn measured_road(&self, t: f64) -> f64 {
        if self.law.uses_road_height() {
            self.road.height(t)
        } else {
            0.0
        }
    }

    /// The force the controller commands: the law's (held between samples under sampled
    /// control), saturated at the force limit.
    #[inline]
    pub fn commanded_force(&self, x: &State, mode: Mode, road_height: f64) -> f64 {
        self.actuator
            .command(mode.held, || self.desired_force(x, road_height))
    }

    /// The force the device produces when it follows its command: the lag state if any.
    #[inline]
    fn device_command(&self, x: &State, mode: Mode, road_height: f64, lagged: Option<f64>) -> f64 {
        lagged.unwrap_or_else(|| self.commanded_force(x, mode, road_height))
    }

    /// The variable damper's ends `[high, low]` on the body at `rel`: its measured band's
    /// curves where fitted, else `range`'s.
    #[inline(always)]
    pub(super) fn ends(&self, range: &DamperRange, rel: f64) -> [f64; 2] {
        match self.elements.band() {
            Some(band) => band.ends(rel),
            None => [range.high(rel), range.low(rel)],
        }
    }

    /// The variable damper's high end alone (see [`QuarterCar::ends`]).
    #[inline(always)]
    pub(super) fn high_end(&self, range: &DamperRange, rel: f64) -> f64 {
        self.elements
            .band()
            .map_or_else(|| range.high(rel), |b| b.high(rel))
    }

    /// The variable damper's low end alone (see [`QuarterCar::ends`]).
    #[inline(always)]
    pub(super) fn low_end(&self, range: &DamperRange, rel: f64) -> f64 {
        self.elements
            .band()
            .map_or_else(|| range.low(rel), |b| b.low(rel))
    }

    /// The semi-active OFF force on the body at relative velocity `rel`.
    #[inline]
    fn off_force(&self, rel: f64) -> f64 {
        match self.actuator.low_damping {
            Some((c1, c2)) => -quadratic_damper([c1, c2], rel),
            None => -self.elements.damper(rel),
        }
    }

    /// Spring force `F_s(d)`.
    #[inline]
    pub fn spring_force(&self, d: f64) -> f64 {
        self.elements.spring(d)
    }

    /// Dynamic tire force `F_t(δ)`.
    #[inline]
    pub fn tire_force(&self, delta: f64) -> f64 {
        self.elements.tire(delta)
    }

    /// Vertical contact force on the road `F_z = g (m_s + m_u) - F_t` for the dynamic tire force
    /// `tire_force` (negative: the tire would pull).
    #[inline(always)]
    pub fn contact_force(&self, tire_force: f64) -> f64 {
        self.vehicle.static_tire_load() - tire_force
    }

    /// All forces at state `x` in `mode` with the road at height `road_height`; the device
    /// force follows an actuator-lag state `lagged` instead of the command when given.
    #[inline(always)]
    pub fn forces(&self, x: &State, mode: Mode, road_height: f64, lagged: Option<f64>) -> Forces {
        self.forces_coupled(x, mode, road_height, lagged, Coupling::NONE)
    }

    /// [`QuarterCar::forces`] with `coupling`, the body's acceleration at the axle from
    /// everything but this axle's spring and device (0 in the quarter car), which the sliding
    /// forces hold against.
    #[inline(always)]
    pub(crate) fn forces_coupled(
        &self,
        x: &State,
        mode: Mode,
        road_height: f64,
        lagged: Option<f64>,
        coupling: Coupling,
    ) -> Forces {
        let mut spring = self.elements.spring(x[0] - x[1]) + coupling.spring;
        if mode.stop != StopContact::Free {
            spring += self.stops.force(mode.stop, x[0] - x[1], x[2] - x[3]);
        }
        let tire = if mode.airborne {
            self.vehicle.static_tire_load()
        } else {
            self.elements.tire(x[1] - road_height)
        };
        let rel = x[2] - x[3];
        let command = || self.device_command(x, mode, road_height, lagged);
        let (device, device_on) = match (self.device, mode.device) {
            (Device::PassiveDamper, _) => (-self.elements.damper(rel), 0.0),
            (Device::Actuator, _) => (command(), 1.0),
            (Device::PrintedSignActuator, _) => (-command(), 1.0),
            (Device::Dissipative, DeviceState::Off) => (self.off_force(rel), 0.0),
            (Device::Dissipative, DeviceState::Sliding) => {
                let [mb, total] = self.body_mass;
                let eq =
                    equivalent_force(spring, tire + self.vehicle.mu * coupling.body, mb, total);
                (eq, on_weight(eq, command(), self.off_force(rel)))
            }
            (Device::Dissipative, _) => (command(), 1.0),
            (Device::VariableDamper(range), DeviceState::Smooth) => match self.elements.band() {
                Some(band) => {
                    let ends = band.ends(rel);
                    let d = DamperBand::clip_within(command(), ends);
                    (d, band.command_within(d, rel, ends))
                }
                None => {
                    let d = range.clip(command(), rel);
                    (d, on_weight(d, range.high(rel), range.low(rel)))
                }
            },
            (Device::VariableDamper(range), DeviceState::On) => (self.high_end(&range, rel), 1.0),
            (Device::VariableDamper(range), DeviceState::Off) => (self.low_end(&range, rel), 0.0),
            (Device::VariableDamper(range), DeviceState::Sliding) => {
                let eq = match self.law.on_off() {
                    Some(SlidingForce::WheelAcceleration) => spring - tire,
                    Some(SlidingForce::BodyVelocityAndAcceleration { alpha_x }) => {
                        spring - (coupling.body + x[2] / alpha_x) * self.body_mass[0]
                    }
                    _ => spring - coupling.body * self.body_mass[0],
                };
                let on = match self.elements.band() {
                    Some(band) => band.command_within(eq, rel, band.ends(rel)),
                    None => on_weight(eq, range.high(rel), range.low(rel)),
                };
                (eq, on)
            }
        };
        Forces {
            spring,
            tire,
            device,
            device_on,
        }
    }

    /// Body and wheel accelerations `(z̈_s, z̈_u)` from the forces (equal while sliding).
    #[inline]
    pub fn accelerations(&self, forces: &Forces, mode: Mode) -> (f64, f64) {
        let [inv_ms, inv_mu, inv_total] = self.inv_mass;
        if mode.device == DeviceState::Sliding && matches!(self.device, Device::Dissipative) {
            let a = -forces.tire * inv_total;
            (a, a)
        } else {
            body_and_wheel(forces.spring, forces.device, forces.tire, [inv_ms, inv_mu])
        }
    }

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Actuator;
    use crate::road::BumpSequence;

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
