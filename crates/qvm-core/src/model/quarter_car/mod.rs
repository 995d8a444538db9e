//! The quarter vehicle: body and wheel masses, the element laws, a device with its control law,
//! a tire contact, on a road, and its forces; its mode and guards (`mode`, `guards`) and the
//! solver's view of it (`ode`) are beside it.

mod guards;
mod lanes;
mod mode;
mod ode;
mod variable_damper;

pub(crate) use lanes::QuarterCarLanes;
pub(crate) use mode::Coupling;
pub use mode::{Guard, Mode, State};

use super::actuator::Actuator;
use super::control::{ControlLaw, Measured, SlidingForce};
use super::damper::{clip_between, DamperRange};
use super::device::{equivalent_force, on_weight, Device, DeviceState, Forces};
use super::elements::{quadratic_damper, Elements};
use super::end_stop::{EndStops, StopContact};
use super::skyhook::{Gains, Skyhook};
use super::system::SystemKind;
use super::tire_contact::TireContact;
use crate::road::Road;
use crate::vehicle::Vehicle;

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
                    let d = clip_between(command(), ends);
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
}
