//! The quarter car's right-hand side in SIMD lanes, for the runs that never switch: the passive
//! damper, and the ideal continuous actuator with the paper's skyhook, on the bilateral tire.
//! Each lane is the lone right-hand side's arithmetic, in its order (the same generic element,
//! law and acceleration functions).

use super::{body_and_wheel, QuarterCar};
use crate::model::actuator::saturated;
use crate::model::device::Device;
use crate::model::elements::{Coefficients, ElementForm};
use crate::model::laws::RunLaw;
use crate::model::skyhook::skyhook_force;
use crate::model::tire_contact::TireContact;
use crate::ode::{Lane, LaneSystem, Real};
use crate::road::{lane_heights, Road, RoadInput};

/// What the lanes' runs share, which a batch must hold alike: the element form and whether an
/// actuator (rather than the passive damper) acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LaneKind {
    form: ElementForm,
    active: bool,
}

/// `L` quarter cars' parameters and roads, lane by lane.
pub(crate) struct QuarterCarLanes<'r, const L: usize> {
    kind: LaneKind,
    roads: [Option<&'r RoadInput>; L],
    k: Coefficients<Lane<L>>,
    inv_mass: [Lane<L>; 2],
    load: Lane<L>,
    gains: [Lane<L>; 2],
    limit: Lane<L>,
}

impl<R: Road + ?Sized> QuarterCar<'_, R, RunLaw> {
    /// The kind of batch the car's runs join, or `None` when they may switch (a semi-active
    /// device, a unilateral tire, a sampled controller) or follow another law than the paper's
    /// skyhook: those run alone.
    pub(crate) fn lane_kind(&self) -> Option<LaneKind> {
        let active = match (self.device, &self.law) {
            (Device::PassiveDamper, _) => false,
            (Device::Actuator, RunLaw::Skyhook(_)) => true,
            _ => return None,
        };
        (self.tire_contact == TireContact::Bilateral && self.actuator.sample_rate.is_none())
            .then_some(LaneKind {
                form: self.elements.form(),
                active,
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
            inv_mass: [zero; 2],
            load: zero,
            gains: [zero; 2],
            limit: zero,
        }
    }
}

impl<'r, const L: usize> LaneSystem<QuarterCar<'r, RoadInput, RunLaw>, 4, L>
    for QuarterCarLanes<'r, L>
{
    fn set(&mut self, i: usize, car: &QuarterCar<'r, RoadInput, RunLaw>) {
        debug_assert_eq!(
            car.lane_kind(),
            Some(self.kind),
            "a car of the batch's kind"
        );
        self.roads[i] = Some(car.road);
        let k = car.elements.coefficients();
        for (lane, v) in self.k.spring.iter_mut().zip(k.spring) {
            lane.0[i] = v;
        }
        for (lane, v) in self.k.damper.iter_mut().zip(k.damper) {
            lane.0[i] = v;
        }
        for (lane, v) in self.k.tire.iter_mut().zip(k.tire) {
            lane.0[i] = v;
        }
        self.inv_mass[0].0[i] = car.inv_mass[0];
        self.inv_mass[1].0[i] = car.inv_mass[1];
        self.load.0[i] = car.vehicle.static_tire_load();
        if let RunLaw::Skyhook(s) = &car.law {
            self.gains[0].0[i] = s.gains.bs;
            self.gains[1].0[i] = s.gains.bu;
        }
        self.limit.0[i] = car.actuator.force_limit;
    }

    fn clear(&mut self, i: usize) {
        self.roads[i] = None;
    }

    #[inline(always)]
    fn inputs(&self, times: &[Lane<L>; 6], out: &mut [Lane<L>; 6]) {
        lane_heights(&self.roads, times, out);
    }

    #[inline(always)]
    fn derivative(&self, y: &[Lane<L>; 4], road: Lane<L>) -> ([Lane<L>; 4], Lane<L>) {
        let form = self.kind.form;
        // As `forces_coupled` with no coupling: the spring carries `+ 0.0` from the rest.
        let spring = form.spring(&self.k, y[0] - y[1]) + Lane::splat(0.0);
        let tire = form.tire(&self.k, y[1] - road);
        let device = if self.kind.active {
            saturated(skyhook_force(self.gains, y[2], y[3]), self.limit)
        } else {
            -form.damper(&self.k, y[2] - y[3])
        };
        let (a_s, a_u) = body_and_wheel(spring, device, tire, self.inv_mass);
        ([y[2], y[3], a_s, a_u], self.load - tire)
    }
}
