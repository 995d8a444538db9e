//! The quarter car's right-hand side in SIMD lanes: the passive damper, the actuator with any
//! law that has a lane form, and the paper's on-off damper with the paper's skyhook, on either
//! tire, continuous or sampled; each lane in its own mode. Each lane is the lone right-hand side's arithmetic in its order (the
//! same generic element, law, device and acceleration functions, the mode's by selection).

use super::{body_and_wheel, Mode, QuarterCar};
use crate::model::actuator::saturated;
use crate::model::control::ControlLaw;
use crate::model::device::{equivalent_force_of, Device, DeviceState};
use crate::model::elements::{quadratic_damper, Coefficients, ElementForm};
use crate::model::lane_law::{LaneFormula, LaneWidthOf};
use crate::model::laws::RunLaw;
use crate::ode::{Lane, LaneSystem, Real};
use crate::road::{lane_heights, Road, RoadInput};

/// The device of a batch's runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LaneDevice {
    Passive,
    Actuator,
    /// The paper's on-off damper (semi-active): the command ON, the low state OFF, Filippov's
    /// equivalent force while sliding.
    Dissipative,
}

/// What a batch's runs share: the element form, the device, the law (by name), whether the
/// controller samples (and holds its command), and whether the OFF state has its own damping.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LaneKind {
    form: ElementForm,
    device: LaneDevice,
    law: Option<&'static str>,
    sampled: bool,
    low_damping: bool,
}

/// `L` quarter cars' parameters, roads and modes, lane by lane.
pub(crate) struct QuarterCarLanes<'r, const L: usize> {
    kind: LaneKind,
    roads: [Option<&'r RoadInput>; L],
    k: Coefficients<Lane<L>>,
    /// `1/m_s`, `1/m_u`, `1/(m_s + m_u)`.
    inv_mass: [Lane<L>; 3],
    /// `m_s` and `m_s + m_u` as the sliding force reads them, and `m_u`.
    masses: [Lane<L>; 3],
    load: Lane<L>,
    /// The law's formula and each lane's coefficients.
    formula: Option<&'static dyn LaneFormula>,
    coefficients: [Lane<L>; 4],
    limit: Lane<L>,
    low: [Lane<L>; 2],
    /// Each lane's mode: OFF, sliding, airborne, and the held command.
    off: [bool; L],
    sliding: [bool; L],
    airborne: [bool; L],
    held: Lane<L>,
}

impl<R: Road + ?Sized> QuarterCar<'_, R, RunLaw> {
    /// The kind of batch the car's runs join, or `None` for a device or law the lanes do not
    /// have (a law without a lane form, a variable damper, a measured element): those run alone.
    pub(crate) fn lane_kind(&self) -> Option<LaneKind> {
        if self.elements.has_tables() || self.stops.any() {
            return None;
        }
        let lane_law = self.law.lane_force();
        let (device, law) = match (self.device, &self.law, lane_law) {
            (Device::PassiveDamper, _, _) => (LaneDevice::Passive, None),
            (Device::Actuator, _, Some(f)) => (LaneDevice::Actuator, Some(f.name)),
            (Device::Dissipative, RunLaw::Skyhook(_), Some(f)) => {
                (LaneDevice::Dissipative, Some(f.name))
            }
            _ => return None,
        };
        Some(LaneKind {
            form: self.elements.form(),
            device,
            law,
            sampled: self.actuator.sample_rate.is_some(),
            low_damping: self.actuator.low_damping.is_some(),
        })
    }
}

impl<const L: usize> QuarterCarLanes<'_, L> {
    /// Lanes for runs of `kind`, each empty until set.
    pub(crate) fn new(kind: LaneKind) -> Self {
        let zero = Lane::splat(0.0);
        QuarterCarLanes {
            kind,
            roads: [None; L],
            k: Coefficients {
                spring: [zero; 2],
                damper: [zero; 2],
                tire: [zero; 3],
            },
            inv_mass: [zero; 3],
            masses: [zero; 3],
            load: zero,
            formula: None,
            coefficients: [zero; 4],
            limit: zero,
            low: [zero; 2],
            off: [false; L],
            sliding: [false; L],
            airborne: [false; L],
            held: zero,
        }
    }
}

/// `a` where `pick`, else `b`, lane by lane.
#[inline(always)]
fn select<const L: usize>(pick: &[bool; L], a: Lane<L>, b: Lane<L>) -> Lane<L> {
    Lane(std::array::from_fn(
        |i| if pick[i] { a.0[i] } else { b.0[i] },
    ))
}

impl<'r, const L: usize> LaneSystem<QuarterCar<'r, RoadInput, RunLaw>, 4, L>
    for QuarterCarLanes<'r, L>
where
    Lane<L>: LaneWidthOf,
{
    fn set(&mut self, i: usize, car: &QuarterCar<'r, RoadInput, RunLaw>) {
        debug_assert_eq!(
            car.lane_kind(),
            Some(self.kind),
            "a car of the batch's kind"
        );
        self.roads[i] = Some(car.road);
        let k = car.elements.coefficients();
        let put = |lanes: &mut [Lane<L>], values: &[f64]| {
            for (lane, v) in lanes.iter_mut().zip(values) {
                lane.0[i] = *v;
            }
        };
        put(&mut self.k.spring, &k.spring);
        put(&mut self.k.damper, &k.damper);
        put(&mut self.k.tire, &k.tire);
        put(&mut self.inv_mass, &car.inv_mass);
        put(
            &mut self.masses,
            &[car.body_mass[0], car.body_mass[1], car.vehicle.mu],
        );
        self.load.0[i] = car.vehicle.static_tire_load();
        let law = car.law.lane_force().filter(|_| self.kind.law.is_some());
        self.formula = law.map(|f| f.formula);
        put(
            &mut self.coefficients,
            &law.map_or([0.0; 4], |f| f.coefficients),
        );
        self.limit.0[i] = car.actuator.force_limit;
        put(
            &mut self.low,
            &car.actuator.low_damping.map_or([0.0; 2], |(a, b)| [a, b]),
        );
    }

    fn clear(&mut self, i: usize) {
        self.roads[i] = None;
    }

    fn mode(&mut self, i: usize, mode: Mode) {
        self.off[i] = mode.device == DeviceState::Off;
        self.sliding[i] = mode.device == DeviceState::Sliding;
        self.airborne[i] = mode.airborne;
        self.held.0[i] = mode.held;
    }

    #[inline(always)]
    fn inputs(&self, times: &[Lane<L>; 6], out: &mut [Lane<L>; 6]) {
        lane_heights(&self.roads, times, out);
    }

    /// `forces_coupled` and `accelerations` with no coupling, lane by lane in each lane's mode.
    #[inline(always)]
    fn derivative(&self, y: &[Lane<L>; 4], road: Lane<L>) -> ([Lane<L>; 4], Lane<L>) {
        let form = self.kind.form;
        // The spring carries `+ 0.0` from the rest of the vehicle, as in the lone car.
        let spring = form.spring(&self.k, y[0] - y[1]) + Lane::splat(0.0);
        let tire = select(&self.airborne, self.load, form.tire(&self.k, y[1] - road));
        let rel = y[2] - y[3];
        let command = || {
            let wanted = match (self.kind.sampled, self.formula) {
                (false, Some(formula)) => {
                    Lane::force(formula, &self.coefficients, &[y[0], y[1], y[2], y[3], road])
                }
                _ => self.held,
            };
            saturated(wanted, self.limit)
        };
        let normal =
            |device| body_and_wheel(spring, device, tire, [self.inv_mass[0], self.inv_mass[1]]);
        let (a_s, a_u) = match self.kind.device {
            LaneDevice::Passive => normal(-form.damper(&self.k, rel)),
            LaneDevice::Actuator => normal(command()),
            LaneDevice::Dissipative => {
                let off = if self.kind.low_damping {
                    -quadratic_damper(self.low, rel)
                } else {
                    -form.damper(&self.k, rel)
                };
                let [mb, total, mu] = self.masses;
                let equivalent =
                    equivalent_force_of(spring, tire + mu * Lane::splat(0.0), mb, total);
                let device = select(&self.off, off, select(&self.sliding, equivalent, command()));
                let (a_s, a_u) = normal(device);
                // Sliding: both masses share `-F_t / (m_s + m_u)`.
                let shared = -tire * self.inv_mass[2];
                (
                    select(&self.sliding, shared, a_s),
                    select(&self.sliding, shared, a_u),
                )
            }
        };
        ([y[2], y[3], a_s, a_u], self.load - tire)
    }
}
