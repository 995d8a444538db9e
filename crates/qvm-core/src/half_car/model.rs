//! The half car as an eight-state system: a pitching body on two axles, each a quarter car's
//! wheel, elements and device with its law, on its own road.
//!
//! Bounce `z` and pitch `θ` (positive nose up, small angles) from static equilibrium put the
//! body at `x` ahead of the centre of mass at `z + x θ`: the front axle at `x = a`, the rear at
//! `x = -b`. With `F_i = D_i - F_s,i` the force of axle `i` on the body,
//!
//! ```text
//! m z̈ = F_f + F_r,   I_y θ̈ = a F_f - b F_r,   m_u,i z̈_u,i = F_s,i - D_i - F_t,i
//! ```
//!
//! so the body at axle `i` accelerates by `F_i / m_i + c F_j` with `1/m_f = 1/m + a^2/I_y`,
//! `1/m_r = 1/m + b^2/I_y` and `c = 1/m - a b / I_y` (zero at dynamic index 1, where the axles
//! decouple).
//!
//! The solver's state is the body at the two axles, `y = [z_f, z_r, z_uf, z_ur, ż_f, ż_r, ż_uf,
//! ż_ur]` with `z_f = z + a θ`, `z_r = z - b θ` (an exact change of coordinates; the outputs
//! are bounce and pitch). An axle's law then reads its own state directly: from `(z, θ)` the
//! resting axle of a decoupled car would read the rounding of `ż - b θ̇`, on which an on-off
//! device chatters.
//!
//! Each axle's device, law, switching and sliding are the quarter car's
//! ([`QuarterCar`]), with the body's effective mass at the axle and the other axle's share of
//! its acceleration (the coupling) given.

use super::vehicle::{Axle, HalfCarVehicle};
use crate::model::laws::RunLaw;
use crate::model::{
    Coupling, Device, DeviceState, Forces, Guard, Mode, QuarterCar, State, TireContact,
};
use crate::ode::OdeSystem;
use crate::road::{Road, RoadInput};
use crate::vehicle::G;
use nalgebra::SVector;

/// The half car's state `[z_f, z_r, z_uf, z_ur, ż_f, ż_r, ż_uf, ż_ur]`: the body at each axle,
/// then the wheels.
pub type HalfState = SVector<f64, 8>;

/// Both axles' modes, front first.
pub type HalfMode = [Mode; 2];

/// A guard of one axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AxleGuard {
    /// The axle.
    pub axle: Axle,
    /// Its guard.
    pub guard: Guard,
}

const fn guards() -> [AxleGuard; 2 * Guard::ALL.len()] {
    let mut out = [AxleGuard {
        axle: Axle::Front,
        guard: Guard::Device,
    }; 2 * Guard::ALL.len()];
    let mut i = 0;
    while i < 2 * Guard::ALL.len() {
        out[i] = AxleGuard {
            axle: if i < Guard::ALL.len() {
                Axle::Front
            } else {
                Axle::Rear
            },
            guard: Guard::ALL[i % Guard::ALL.len()],
        };
        i += 1;
    }
    out
}

/// Every axle guard, the front's first.
pub const AXLE_GUARDS: [AxleGuard; 2 * Guard::ALL.len()] = guards();

/// The half car: a body and two axles, each a quarter car on its own road.
pub struct HalfCar<'c> {
    /// The axles, front first, each with the body's static share as its `ms`.
    pub axles: [QuarterCar<'c, RoadInput, RunLaw>; 2],
    vehicle: HalfCarVehicle,
    /// `1/m_f`, `1/m_r`: the body's inverse effective mass at each axle.
    inv_effective: [f64; 2],
    /// `c = 1/m - a b / I_y`: an axle's force's share of the other axle's acceleration.
    cross: f64,
    /// The weight `α` of the wheel accelerations in the objective.
    pub alpha: f64,
}

impl<'c> HalfCar<'c> {
    /// The half car of `vehicle` with its axles `[front, rear]` (each assembled on its road
    /// with the body's static share as `ms`).
    pub fn new(
        vehicle: HalfCarVehicle,
        axles: [QuarterCar<'c, RoadInput, RunLaw>; 2],
        alpha: f64,
    ) -> Self {
        let (m, iy, a, b) = (vehicle.mass, vehicle.pitch_inertia, vehicle.a, vehicle.b);
        let inv_effective = [1.0 / m + a * a / iy, 1.0 / m + b * b / iy];
        let [front, rear] = axles;
        HalfCar {
            axles: [
                front.at_axle_of(1.0 / inv_effective[0]),
                rear.at_axle_of(1.0 / inv_effective[1]),
            ],
            vehicle,
            inv_effective,
            // Exactly 0 at dynamic index 1 (I_y = m a b, as given).
            cross: (iy - m * a * b) / (m * iy),
            alpha,
        }
    }

    /// Each wheel's static tire load, front first, N.
    pub fn static_loads(&self) -> [f64; 2] {
        [0, 1].map(|i| self.axles[i].vehicle().static_tire_load())
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &HalfCarVehicle {
        &self.vehicle
    }

    /// Axle `i`'s quarter-car state `[z_i, z_u,i, ż_i, ż_u,i]`.
    #[inline(always)]
    pub fn corner(&self, y: &HalfState, i: usize) -> State {
        State::new(y[i], y[2 + i], y[4 + i], y[6 + i])
    }

    /// Bounce and pitch `(z, θ)` of body heights (or their rates) `[front, rear]` at the axles.
    #[inline(always)]
    pub fn bounce_pitch(&self, at_axles: [f64; 2]) -> (f64, f64) {
        let v = &self.vehicle;
        let l = v.wheelbase();
        (
            (v.b * at_axles[0] + v.a * at_axles[1]) / l,
            (at_axles[0] - at_axles[1]) / l,
        )
    }

    /// The state at rest in static equilibrium on roads at heights `[front, rear]`.
    pub fn at_rest(&self, heights: [f64; 2]) -> HalfState {
        let [f, r] = heights;
        HalfState::from([f, r, f, r, 0.0, 0.0, 0.0, 0.0])
    }

    /// Both roads' heights at `t`.
    #[inline(always)]
    pub fn road_heights(&self, t: f64) -> [f64; 2] {
        [self.axles[0].road.height(t), self.axles[1].road.height(t)]
    }

    /// Both axles' forces in `modes`, with the sliding axles' equivalent forces held against
    /// each other (Filippov's equivalent control of both surfaces at once when both slide),
    /// and the coupling each axle's decisions see.
    #[inline]
    pub fn forces(
        &self,
        y: &HalfState,
        modes: HalfMode,
        heights: [f64; 2],
    ) -> ([Forces; 2], [f64; 2]) {
        let x = [self.corner(y, 0), self.corner(y, 1)];
        let at = |i: usize, coupling: f64| {
            self.axles[i].forces_coupled(
                &x[i],
                modes[i],
                heights[i],
                None,
                Coupling::body(coupling),
            )
        };
        let mut f = [at(0, 0.0), at(1, 0.0)];
        let sliding = [0, 1].map(|i| modes[i].device == DeviceState::Sliding);
        let c = self.cross;
        let coupling = |f: &[Forces; 2], j: usize| c * (f[j].device - f[j].spring);
        match sliding {
            [true, true] if c != 0.0 => {
                // D_i = p_i + q_i c (D_j - F_s,j): the sliding forces are affine in the coupling.
                let q = [
                    at(0, 1.0).device - f[0].device,
                    at(1, 1.0).device - f[1].device,
                ];
                let (p0, p1) = (f[0].device, f[1].device);
                let (s0, s1) = (f[0].spring, f[1].spring);
                let d0 = (p0 + q[0] * c * (p1 - s1 - q[1] * c * s0)) / (1.0 - q[0] * q[1] * c * c);
                let d1 = p1 + q[1] * c * (d0 - s0);
                let k = [c * (d1 - s1), c * (d0 - s0)];
                f = [at(0, k[0]), at(1, k[1])];
                (f, k)
            }
            [true, false] => {
                let k0 = coupling(&f, 1);
                f[0] = at(0, k0);
                (f, [k0, coupling(&f, 0)])
            }
            [false, true] => {
                let k1 = coupling(&f, 0);
                f[1] = at(1, k1);
                (f, [coupling(&f, 1), k1])
            }
            _ => {
                let k = [coupling(&f, 1), coupling(&f, 0)];
                (f, k)
            }
        }
    }

    /// The body's accelerations at the axles and the wheels' from the axles' forces.
    #[inline(always)]
    pub fn accelerations(&self, f: &[Forces; 2]) -> ([f64; 2], [f64; 2]) {
        let on_body = [f[0].device - f[0].spring, f[1].device - f[1].spring];
        let c = self.cross;
        let body = [
            self.inv_effective[0] * on_body[0] + c * on_body[1],
            c * on_body[0] + self.inv_effective[1] * on_body[1],
        ];
        let wheels =
            [0, 1].map(|i| (f[i].spring - f[i].device - f[i].tire) / self.axles[i].vehicle().mu);
        (body, wheels)
    }

    /// The couplings at `(t, y)` in `modes`.
    #[inline]
    fn couplings(&self, t: f64, y: &HalfState, modes: HalfMode) -> [f64; 2] {
        self.forces(y, modes, self.road_heights(t)).1
    }

    /// The coupling axle `i`'s decisions see at `(t, y)`, as [`HalfCar::couplings`] gives it:
    /// from the other axle's own forces alone unless that axle slides too (its force then
    /// depends on this axle's, and both are solved together).
    #[inline]
    fn coupling_of(&self, t: f64, y: &HalfState, modes: HalfMode, i: usize) -> f64 {
        let j = 1 - i;
        if self.cross == 0.0 {
            return 0.0;
        }
        if modes[j].device == DeviceState::Sliding {
            return self.couplings(t, y, modes)[i];
        }
        let car = &self.axles[j];
        let f = car.forces_coupled(
            &self.corner(y, j),
            modes[j],
            car.road.height(t),
            None,
            Coupling::NONE,
        );
        self.cross * (f.device - f.spring)
    }
}

impl OdeSystem<8> for HalfCar<'_> {
    type Mode = HalfMode;
    type Guard = AxleGuard;
    const GUARDS: &'static [AxleGuard] = &AXLE_GUARDS;

    fn initial_mode(&self, t: f64, y: &HalfState) -> HalfMode {
        let k = self.couplings(t, y, [Mode::SMOOTH; 2]);
        [0, 1].map(|i| {
            self.axles[i].initial_mode_coupled(t, &self.corner(y, i), Coupling::body(k[i]))
        })
    }

    #[inline(always)]
    fn derivative(&self, t: f64, y: &HalfState, modes: HalfMode, _input: f64) -> (HalfState, f64) {
        let heights = self.road_heights(t);
        let (f, _) = self.forces(y, modes, heights);
        let ([bf, br], [wf, wr]) = self.accelerations(&f);
        let dy = HalfState::from([y[4], y[5], y[6], y[7], bf, br, wf, wr]);
        // Either wheel's contact force changing sign changes the product's (the run tells
        // which wheel it was).
        let contact =
            self.axles[0].contact_force(f[0].tire) * self.axles[1].contact_force(f[1].tire);
        (dy, contact)
    }

    #[inline]
    fn integrand(&self, _t: f64, _y: &HalfState, dy: &HalfState, _modes: HalfMode) -> f64 {
        // The mean of the two axles' objectives (Eq. 24 at each axle).
        let corner = |i: usize| dy[4 + i] * dy[4 + i] + self.alpha * dy[6 + i] * dy[6 + i];
        0.5 * (corner(0) + corner(1)) * (1.0 / (G * G))
    }

    #[inline(always)]
    fn has_guards(&self, modes: HalfMode) -> bool {
        self.axles[0].any_guard(modes[0]) || self.axles[1].any_guard(modes[1])
    }

    #[inline]
    fn guard(&self, t: f64, y: &HalfState, modes: HalfMode, which: AxleGuard) -> Option<f64> {
        let i = which.axle.index();
        // Only a switching device's guard depends on the other axle.
        let k = if which.guard == Guard::Device && modes[i].device != DeviceState::Smooth {
            self.coupling_of(t, y, modes, i)
        } else {
            0.0
        };
        self.axles[i].guard_lagged(
            t,
            &self.corner(y, i),
            modes[i],
            which.guard,
            None,
            Coupling::body(k),
        )
    }

    fn guard_instant(&self, modes: HalfMode, which: AxleGuard) -> Option<f64> {
        let i = which.axle.index();
        self.axles[i].instant_of(modes[i], which.guard)
    }

    fn transition(&self, t: f64, y: &HalfState, modes: HalfMode, which: AxleGuard) -> HalfMode {
        let i = which.axle.index();
        let k = self.couplings(t, y, modes);
        let mut next = modes;
        next[i] = self.axles[i].transition_lagged(
            t,
            &self.corner(y, i),
            modes[i],
            which.guard,
            None,
            Coupling::body(k[i]),
        );
        next
    }

    fn project(&self, _t: f64, y: &HalfState, modes: HalfMode) -> HalfState {
        // A sliding dissipative device locks its axle: internal impulses J_i that zero the
        // axles' relative velocities, conserving the momenta.
        let locked = [0, 1].map(|i| {
            modes[i].device == DeviceState::Sliding
                && matches!(self.axles[i].device(), Device::Dissipative)
        });
        if !locked[0] && !locked[1] {
            return *y;
        }
        let rel = [0, 1].map(|i| {
            let x = self.corner(y, i);
            x[2] - x[3]
        });
        let diag = [0, 1].map(|i| self.inv_effective[i] + 1.0 / self.axles[i].vehicle().mu);
        let c = self.cross;
        let j = match locked {
            [true, true] => {
                let det = diag[0] * diag[1] - c * c;
                [
                    (-rel[0] * diag[1] + c * rel[1]) / det,
                    (-rel[1] * diag[0] + c * rel[0]) / det,
                ]
            }
            [true, false] => [-rel[0] / diag[0], 0.0],
            _ => [0.0, -rel[1] / diag[1]],
        };
        let mut out = *y;
        out[4] += self.inv_effective[0] * j[0] + c * j[1];
        out[5] += c * j[0] + self.inv_effective[1] * j[1];
        for i in 0..2 {
            out[6 + i] -= j[i] / self.axles[i].vehicle().mu;
        }
        out
    }

    fn monitor(&self, t: f64, y: &HalfState, _modes: HalfMode) -> Option<f64> {
        (self.axles[0].tire_contact == TireContact::Bilateral).then(|| {
            let h = self.road_heights(t);
            let fz = |i: usize| {
                let car = &self.axles[i];
                car.contact_force(car.tire_force(y[2 + i] - h[i]))
            };
            fz(0) * fz(1)
        })
    }
}
