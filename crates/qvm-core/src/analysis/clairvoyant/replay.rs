//! A force or damping trajectory replayed open-loop through the adaptive solver: the force, or
//! the damper's command (`c` in `D = -c v`, a band's share), is held over each interval (a mode per interval, its ends
//! taken exactly), on the linear plant or on the non-linear elements.

use super::damper_plant::Damping;
use crate::model::Elements;
use crate::ode::OdeSystem;
use crate::road::Road;
use crate::vehicle::{Vehicle, G};
use nalgebra::SVector;

/// What is held over each interval.
#[derive(Debug, Clone, Copy)]
pub(super) enum Held<'a> {
    /// The device force on the body, N.
    Force(&'a [f64]),
    /// The damper's command `u` in `D = -F(v, u)`: its `c` (N s/m), or a band's share.
    Damping(&'a [f64], &'a Damping),
}

impl Held<'_> {
    pub(super) fn len(&self) -> usize {
        match self {
            Held::Force(v) | Held::Damping(v, _) => v.len(),
        }
    }

    /// The device force in interval `k` at relative velocity `v`.
    #[inline]
    pub(super) fn force(&self, k: usize, v: f64) -> f64 {
        match self {
            Held::Force(f) => f[k.min(f.len() - 1)],
            Held::Damping(c, damping) => -damping.force(v, c[k.min(c.len() - 1)]),
        }
    }
}

/// The quarter car driven by what is held over `[k h, (k + 1) h)`.
pub(super) struct Replay<'a, R: Road + ?Sized> {
    pub(super) vehicle: Vehicle,
    /// `None`: the linear plant (`k_s1`, `k_t1`); otherwise these element laws.
    pub(super) elements: Option<Elements>,
    pub(super) road: &'a R,
    pub(super) held: Held<'a>,
    pub(super) h: f64,
    pub(super) alpha: f64,
}

/// The interval index's only guard: the end of the interval.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct IntervalEnd;

impl<R: Road + ?Sized> Replay<'_, R> {
    fn spring_and_tire(&self, d: f64, delta: f64) -> (f64, f64) {
        match &self.elements {
            None => (self.vehicle.ks1 * d, self.vehicle.kt1 * delta),
            Some(e) => (e.spring(d), e.tire(delta)),
        }
    }

    /// Body and wheel accelerations at `x` in interval `k` with the road at `zr`.
    pub(super) fn accelerations(&self, x: &SVector<f64, 4>, k: usize, zr: f64) -> (f64, f64) {
        let (fs, ft) = self.spring_and_tire(x[0] - x[1], x[1] - zr);
        let d = self.held.force(k, x[2] - x[3]);
        ((-fs + d) / self.vehicle.ms, (fs - d - ft) / self.vehicle.mu)
    }
}

impl<R: Road + ?Sized> OdeSystem<4> for Replay<'_, R> {
    type Mode = usize;
    type Guard = IntervalEnd;
    const GUARDS: &'static [IntervalEnd] = &[IntervalEnd];

    fn initial_mode(&self, _t: f64, _y: &SVector<f64, 4>) -> usize {
        0
    }

    fn derivative(
        &self,
        _t: f64,
        x: &SVector<f64, 4>,
        k: usize,
        zr: f64,
    ) -> (SVector<f64, 4>, f64) {
        let (a_s, a_u) = self.accelerations(x, k, zr);
        (SVector::from([x[2], x[3], a_s, a_u]), 0.0)
    }

    fn input(&self, t: f64) -> f64 {
        self.road.height(t)
    }

    fn integrand(&self, _t: f64, _x: &SVector<f64, 4>, dx: &SVector<f64, 4>, _k: usize) -> f64 {
        (dx[2] * dx[2] + self.alpha * dx[3] * dx[3]) / (G * G)
    }

    fn guard_instant(&self, k: usize, _which: IntervalEnd) -> Option<f64> {
        (k + 1 < self.held.len()).then(|| (k + 1) as f64 * self.h)
    }

    fn transition(&self, _t: f64, _y: &SVector<f64, 4>, k: usize, _which: IntervalEnd) -> usize {
        k + 1
    }
}
