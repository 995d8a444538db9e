//! The full car as a fourteen-state system: a body in heave, pitch and roll on four corners,
//! each a quarter car's wheel, elements and device with its law, on its own road.
//!
//! Heave `z`, pitch `θ` (nose up) and roll `φ` (left side up), small angles, from static
//! equilibrium put the body at `(x, y)` (ahead, left of the centre of mass) at
//! `z + x θ + y φ`. With `F_i = D_i - F_s,i` the force of corner `i` on the body,
//!
//! ```text
//! m z̈ = Σ F_i,   I_y θ̈ = Σ x_i F_i,   I_x φ̈ = Σ y_i F_i,   m_u,i z̈_u,i = F_s,i - D_i - F_t,i
//! ```
//!
//! so the body at corner `i` accelerates by `Σ_j W_ij F_j`, `W_ij = 1/m + x_i x_j / I_y +
//! y_i y_j / I_x`: each corner's quarter car takes `1 / W_ii` as its body's effective mass and
//! the other corners' share `Σ_{j≠i} W_ij F_j` as its coupling, as the half car's axles do.
//!
//! The state is `[z, θ, φ, z_u,1..4, ż, θ̇, φ̇, ż_u,1..4]`, corners in [`Corner::ALL`]'s order.
//! Body coordinates keep a car on a road that is the same under both tracks symmetric: the
//! left and right forces are the same numbers and `φ̈` is exactly 0 (docs/full-car.md).

use super::vehicle::{Corner, FullCarVehicle};
use crate::half_car::Axle;
use crate::model::laws::RunLaw;
use crate::model::{
    Coupling, Device, DeviceState, Forces, Guard, Mode, QuarterCar, State, TireContact,
};
use crate::ode::OdeSystem;
use crate::road::{Road, RoadInput};
use crate::vehicle::G;
use nalgebra::{SMatrix, SVector};

/// The full car's state.
pub type FullState = SVector<f64, 14>;

/// Where an anti-roll bar with drop-link free play stands: within its play (carrying
/// nothing), or engaged beyond it. A bar without play is always `Within` and always engaged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BarMode {
    /// Within the play.
    Within,
    /// Engaged, the left corner's travel the more by more than the play.
    Above,
    /// Engaged, the right corner's travel the more by more than the play.
    Below,
}

/// Every corner's mode and each anti-roll bar's (front, rear); indexing gives a corner's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullMode {
    /// Each corner's mode, in [`Corner::ALL`]'s order.
    pub corners: [Mode; 4],
    /// Each axle's bar.
    pub bars: [BarMode; 2],
}

impl std::ops::Index<usize> for FullMode {
    type Output = Mode;
    fn index(&self, i: usize) -> &Mode {
        &self.corners[i]
    }
}

impl std::ops::IndexMut<usize> for FullMode {
    fn index_mut(&mut self, i: usize) -> &mut Mode {
        &mut self.corners[i]
    }
}

/// A guard of one corner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CornerGuard {
    /// The corner.
    pub corner: Corner,
    /// Its guard.
    pub guard: Guard,
}

const fn guards() -> [CornerGuard; 4 * Guard::ALL.len()] {
    let mut out = [CornerGuard {
        corner: Corner::FrontLeft,
        guard: Guard::Device,
    }; 4 * Guard::ALL.len()];
    let mut i = 0;
    while i < 4 * Guard::ALL.len() {
        out[i] = CornerGuard {
            corner: Corner::ALL[i / Guard::ALL.len()],
            guard: Guard::ALL[i % Guard::ALL.len()],
        };
        i += 1;
    }
    out
}

/// Every corner guard, corner after corner.
pub const CORNER_GUARDS: [CornerGuard; 4 * Guard::ALL.len()] = guards();

/// A guard of the full car: a corner's, or an anti-roll bar's edge of its free play.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FullGuard {
    /// A corner's guard.
    Corner(CornerGuard),
    /// Axle `axle`'s bar (0 front, 1 rear) at the upper (`+play`) or lower (`-play`) edge of
    /// its play.
    Bar {
        /// The axle.
        axle: usize,
        /// The upper edge.
        upper: bool,
    },
}

const fn full_guards() -> [FullGuard; 4 * Guard::ALL.len() + 4] {
    let mut out = [FullGuard::Bar {
        axle: 0,
        upper: true,
    }; 4 * Guard::ALL.len() + 4];
    let corners = 4 * Guard::ALL.len();
    let mut i = 0;
    while i < corners {
        out[i] = FullGuard::Corner(CORNER_GUARDS[i]);
        i += 1;
    }
    while i < corners + 4 {
        out[i] = FullGuard::Bar {
            axle: (i - corners) / 2,
            upper: i % 2 == 0,
        };
        i += 1;
    }
    out
}

/// Every guard: the corners', then the bars' edges.
pub const FULL_GUARDS: [FullGuard; 4 * Guard::ALL.len() + 4] = full_guards();

/// The other corners of each corner in an order that a left-right mirror maps onto the
/// mirror corner's: its mirror, the other axle's on its side, the other axle's opposite. Sums
/// over them in this order are exactly mirrored.
const OTHERS: [[usize; 3]; 4] = [[1, 2, 3], [0, 3, 2], [3, 0, 1], [2, 1, 0]];

/// `P = J⁺ᵀ M J⁺` of the body `J` (corner heights per heave, pitch, roll) and `M` (its mass and
/// inertias), made exactly mirror-symmetric (each entry copied to its mirror's).
fn least_forces(v: &FullCarVehicle, positions: &[(f64, f64); 4]) -> [[f64; 4]; 4] {
    let j = SMatrix::<f64, 4, 3>::from_fn(|i, k| match k {
        0 => 1.0,
        1 => positions[i].0,
        _ => positions[i].1,
    });
    let m = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::from([
        v.mass,
        v.pitch_inertia,
        v.roll_inertia,
    ]));
    let pinv = (j.transpose() * j)
        .try_inverse()
        .expect("four corners not on one line")
        * j.transpose();
    let p = pinv.transpose() * m * pinv;
    let mirror = [1, 0, 3, 2];
    std::array::from_fn(|i| {
        std::array::from_fn(|k| {
            // The left corners' rows are the canonical ones.
            if i % 2 == 0 {
                p[(i, k)]
            } else {
                p[(mirror[i], mirror[k])]
            }
        })
    })
}

/// `A x = b` solved in each axle's sum and difference of its two corners, so that a mirrored
/// system gives the exactly mirrored solution (and a symmetric one a symmetric solution): the
/// change of basis and back are exact, and partial pivoting sees the same magnitudes.
fn mirror_solve(a: &SMatrix<f64, 4, 4>, b: &SVector<f64, 4>) -> Option<SVector<f64, 4>> {
    // u = T x: [x0 + x1, x0 - x1, x2 + x3, x2 - x3]; x = T^-1 u halves the pairs back.
    let t = SMatrix::<f64, 4, 4>::new(
        1.0, 1.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, -1.0,
    );
    let t_inv = t * 0.5;
    let u = (t * a * t_inv).lu().solve(&(t * b))?;
    Some(t_inv * u)
}

/// The full car: a body and four corners, each a quarter car on its own road.
pub struct FullCar<'c> {
    /// The corners, each with the body's static share as its `ms`.
    pub corners: [QuarterCar<'c, RoadInput, RunLaw>; 4],
    vehicle: FullCarVehicle,
    /// Each corner's `(x, y)`.
    positions: [(f64, f64); 4],
    /// `W_ij`: the body's acceleration at corner `i` per unit force at corner `j`.
    w: [[f64; 4]; 4],
    /// Each axle's anti-roll bar as a rate on the difference of its corners' travels, N/m.
    bar_rates: [f64; 2],
    /// Each bar's drop-link free play in that difference, m.
    bar_plays: [f64; 2],
    /// `P = J⁺ᵀ M J⁺`: the least corner forces that give the body corner accelerations `a`
    /// (`F = P a`, exact where `a` is a rigid body's), for four corners holding their body's
    /// acceleration at once (four conditions on three degrees of freedom).
    least: [[f64; 4]; 4],
    /// Whether each corner's setup is its mirror corner's (a twin may cross with it).
    alike: [bool; 4],
    /// The weight `α` of the wheel accelerations in the objective.
    pub alpha: f64,
}

impl<'c> FullCar<'c> {
    /// The full car of `vehicle` with its corners (each assembled on its road with the
    /// body's static share as `ms`).
    pub fn new(
        vehicle: FullCarVehicle,
        corners: [QuarterCar<'c, RoadInput, RunLaw>; 4],
        alpha: f64,
        alike: [bool; 2],
    ) -> Self {
        let positions = Corner::ALL.map(|c| vehicle.position(c));
        let w = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let ((xi, yi), (xj, yj)) = (positions[i], positions[j]);
                1.0 / vehicle.mass
                    + xi * xj / vehicle.pitch_inertia
                    + yi * yj / vehicle.roll_inertia
            })
        });
        let mut i = 0;
        let corners = corners.map(|c| {
            let out = c.at_axle_of(1.0 / w[i][i]);
            i += 1;
            out
        });
        FullCar {
            corners,
            vehicle,
            positions,
            w,
            bar_rates: [vehicle.bar_rate(Axle::Front), vehicle.bar_rate(Axle::Rear)],
            bar_plays: [vehicle.bar_play(Axle::Front), vehicle.bar_play(Axle::Rear)],
            least: least_forces(&vehicle, &positions),
            alike: [alike[0], alike[0], alike[1], alike[1]],
            alpha,
        }
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &FullCarVehicle {
        &self.vehicle
    }

    /// Each wheel's static tire load, N.
    pub fn static_loads(&self) -> [f64; 4] {
        std::array::from_fn(|i| self.corners[i].vehicle().static_tire_load())
    }

    /// The body at corner `i`: `z + x θ + y φ` of the body coordinates (or their rates) `q`.
    #[inline(always)]
    fn at(&self, q: [f64; 3], i: usize) -> f64 {
        let (x, y) = self.positions[i];
        q[0] + x * q[1] + y * q[2]
    }

    /// Corner `i`'s quarter-car state `[z_i, z_u,i, ż_i, ż_u,i]`.
    #[inline(always)]
    pub fn corner(&self, y: &FullState, i: usize) -> State {
        State::new(
            self.at([y[0], y[1], y[2]], i),
            y[3 + i],
            self.at([y[7], y[8], y[9]], i),
            y[10 + i],
        )
    }

    /// Every road's height at `t`.
    #[inline(always)]
    pub fn road_heights(&self, t: f64) -> [f64; 4] {
        std::array::from_fn(|i| self.corners[i].road.height(t))
    }

    /// The state at rest on roads at `heights`: each wheel on its road, the body on the plane
    /// nearest to them (least squares; exact when they lie in one plane, as on a level start).
    pub fn at_rest(&self, heights: [f64; 4]) -> FullState {
        let j = SMatrix::<f64, 4, 3>::from_fn(|i, k| match k {
            0 => 1.0,
            1 => self.positions[i].0,
            _ => self.positions[i].1,
        });
        let h = SVector::<f64, 4>::from(heights);
        let q = (j.transpose() * j)
            .lu()
            .solve(&(j.transpose() * h))
            .unwrap_or_else(SVector::zeros);
        let mut y = FullState::zeros();
        y[0] = q[0];
        y[1] = q[1];
        y[2] = q[2];
        for i in 0..4 {
            y[3 + i] = heights[i];
        }
        y
    }

    /// The difference of an axle's travels, its left corner `l`'s less its right's `r`, m.
    #[inline(always)]
    fn bar_travel(l: &State, r: &State) -> f64 {
        (l[0] - l[1]) - (r[0] - r[1])
    }

    /// The anti-roll bars' forces at the corners `x` in the bars' `modes`, in parallel with
    /// their springs: `κ Δ` on an axle's left corner and its negation on the right, `Δ` the
    /// difference of the travels taken beyond the free play (`Δ ∓ play` engaged, none within).
    #[inline(always)]
    fn bars(&self, x: &[State; 4], modes: [BarMode; 2]) -> [f64; 4] {
        let pair = |k: usize| {
            let rate = self.bar_rates[k];
            if rate == 0.0 {
                return 0.0;
            }
            let (d, play) = (
                Self::bar_travel(&x[2 * k], &x[2 * k + 1]),
                self.bar_plays[k],
            );
            match modes[k] {
                BarMode::Within if play > 0.0 => 0.0,
                BarMode::Within => rate * d,
                BarMode::Above => rate * (d - play),
                BarMode::Below => rate * (d + play),
            }
        };
        let (front, rear) = (pair(0), pair(1));
        [front, -front, rear, -rear]
    }

    /// Each bar's mode at the corners `x`: within its play or engaged beyond it.
    fn bar_modes(&self, x: &[State; 4]) -> [BarMode; 2] {
        std::array::from_fn(|k| {
            let (d, play) = (
                Self::bar_travel(&x[2 * k], &x[2 * k + 1]),
                self.bar_plays[k],
            );
            if play > 0.0 && d > play {
                BarMode::Above
            } else if play > 0.0 && d < -play {
                BarMode::Below
            } else {
                BarMode::Within
            }
        })
    }

    /// Every corner's state and the bars' forces at `y` in the bars' `modes`.
    #[inline(always)]
    fn corners_at(&self, y: &FullState, modes: [BarMode; 2]) -> ([State; 4], [f64; 4]) {
        let x: [State; 4] = std::array::from_fn(|i| self.corner(y, i));
        let bars = self.bars(&x, modes);
        (x, bars)
    }

    /// The coupling of corner `i` from the other corners' forces `f`: `Σ_{j≠i} W_ij F_j`,
    /// summed in a mirror-symmetric order.
    #[inline(always)]
    fn coupling(&self, f: &[Forces; 4], i: usize) -> f64 {
        let [m, s, o] = OTHERS[i].map(|j| self.w[i][j] * (f[j].device - f[j].spring));
        m + (s + o)
    }

    /// Every corner's forces in `modes`, with the sliding corners' equivalent forces held
    /// against each other (Filippov's equivalent control of every sliding surface at once),
    /// and the coupling each corner's decisions see.
    #[inline]
    pub fn forces(
        &self,
        y: &FullState,
        modes: FullMode,
        heights: [f64; 4],
    ) -> ([Forces; 4], [f64; 4]) {
        let (x, bars) = self.corners_at(y, modes.bars);
        let at = |i: usize, coupling: f64| {
            let c = Coupling {
                body: coupling,
                spring: bars[i],
            };
            self.corners[i].forces_coupled(&x[i], modes[i], heights[i], None, c)
        };
        let mut f: [Forces; 4] = std::array::from_fn(|i| at(i, 0.0));
        let sliding: [bool; 4] = std::array::from_fn(|i| modes[i].device == DeviceState::Sliding);
        if self.all_hold_their_body(&sliding, &f, &at) {
            // Four corners each holding its body's acceleration: four conditions on three
            // degrees of freedom, met by a one-parameter family of forces (a warp that moves
            // the wheels alone). The least forces F = P a meet them; a_i = (p_i - S_i) W_ii is
            // each corner's target (its D_i = p_i - k_i / W_ii).
            let a: [f64; 4] = std::array::from_fn(|i| (f[i].device - f[i].spring) * self.w[i][i]);
            let mut held = f;
            for i in 0..4 {
                let [m, s, o] = OTHERS[i].map(|j| self.least[i][j] * a[j]);
                held[i].device = f[i].spring + (self.least[i][i] * a[i] + (m + (s + o)));
            }
            f = std::array::from_fn(|i| at(i, self.coupling(&held, i)));
        } else if sliding.iter().any(|s| *s) {
            // A sliding corner's force is affine in its coupling, D_i = p_i + q_i k_i, and its
            // coupling is the other corners' forces: one linear system for the sliding ones.
            let mut a = SMatrix::<f64, 4, 4>::identity();
            let mut rhs = SVector::<f64, 4>::zeros();
            for i in 0..4 {
                if !sliding[i] {
                    rhs[i] = f[i].device;
                    continue;
                }
                let q = at(i, 1.0).device - f[i].device;
                rhs[i] = f[i].device;
                for j in OTHERS[i] {
                    rhs[i] -= q * self.w[i][j] * f[j].spring;
                    if sliding[j] {
                        a[(i, j)] = -q * self.w[i][j];
                    } else {
                        rhs[i] += q * self.w[i][j] * f[j].device;
                    }
                }
            }
            let d = mirror_solve(&a, &rhs).unwrap_or(rhs);
            let mut held = f;
            for i in (0..4).filter(|&i| sliding[i]) {
                held[i].device = d[i];
            }
            for i in (0..4).filter(|&i| sliding[i]) {
                f[i] = at(i, self.coupling(&held, i));
            }
        }
        let k = std::array::from_fn(|i| self.coupling(&f, i));
        (f, k)
    }

    /// Whether all four corners slide holding their body's acceleration (a variable damper's
    /// sliding force `p_i - k_i / W_ii`: its coupling's coefficient is minus the effective mass).
    #[inline]
    fn all_hold_their_body(
        &self,
        sliding: &[bool; 4],
        f: &[Forces; 4],
        at: &impl Fn(usize, f64) -> Forces,
    ) -> bool {
        sliding.iter().all(|s| *s)
            && (0..4).all(|i| {
                let mass = 1.0 / self.w[i][i];
                let q = at(i, 1.0).device - f[i].device;
                (q + mass).abs() <= 1e-9 * mass
            })
    }

    /// The body's heave, pitch and roll accelerations, the body's at each corner and the
    /// wheels', from the corners' forces.
    #[inline(always)]
    pub fn accelerations(&self, f: &[Forces; 4]) -> ([f64; 3], [f64; 4], [f64; 4]) {
        let v = &self.vehicle;
        let on_body: [f64; 4] = std::array::from_fn(|i| f[i].device - f[i].spring);
        // Each axle's pair first, so that a mirror exactly negates the roll and keeps the rest.
        let moment = |lever: &dyn Fn(usize) -> f64| {
            let pair = |l: usize, r: usize| lever(l) * on_body[l] + lever(r) * on_body[r];
            pair(0, 1) + pair(2, 3)
        };
        let q = [
            moment(&|_| 1.0) / v.mass,
            moment(&|i| self.positions[i].0) / v.pitch_inertia,
            moment(&|i| self.positions[i].1) / v.roll_inertia,
        ];
        let body = std::array::from_fn(|i| self.at(q, i));
        let wheels = std::array::from_fn(|i| {
            (f[i].spring - f[i].device - f[i].tire) / self.corners[i].vehicle().mu
        });
        (q, body, wheels)
    }

    /// The couplings at `(t, y)` in `modes`.
    #[inline]
    fn couplings(&self, t: f64, y: &FullState, modes: FullMode) -> [f64; 4] {
        self.forces(y, modes, self.road_heights(t)).1
    }

    /// The coupling corner `i`'s decisions see, as [`FullCar::couplings`] gives it: from the
    /// other corners' own forces unless one of them slides (then all are solved together).
    #[inline]
    fn coupling_of(&self, t: f64, y: &FullState, modes: FullMode, i: usize) -> f64 {
        if (0..4).any(|j| j != i && modes[j].device == DeviceState::Sliding) {
            return self.couplings(t, y, modes)[i];
        }
        let (x, bars) = self.corners_at(y, modes.bars);
        let [m, s, o] = OTHERS[i].map(|j| {
            let car = &self.corners[j];
            let c = Coupling {
                body: 0.0,
                spring: bars[j],
            };
            let f = car.forces_coupled(&x[j], modes[j], car.road.height(t), None, c);
            self.w[i][j] * (f.device - f.spring)
        });
        m + (s + o)
    }
}

impl OdeSystem<14> for FullCar<'_> {
    type Mode = FullMode;
    type Guard = FullGuard;
    const GUARDS: &'static [FullGuard] = &FULL_GUARDS;

    fn initial_mode(&self, t: f64, y: &FullState) -> FullMode {
        let x: [State; 4] = std::array::from_fn(|i| self.corner(y, i));
        let smooth = FullMode {
            corners: [Mode::SMOOTH; 4],
            bars: self.bar_modes(&x),
        };
        let k = self.couplings(t, y, smooth);
        let bars = self.bars(&x, smooth.bars);
        FullMode {
            corners: std::array::from_fn(|i| {
                let c = Coupling {
                    body: k[i],
                    spring: bars[i],
                };
                self.corners[i].initial_mode_coupled(t, &x[i], c)
            }),
            bars: smooth.bars,
        }
    }

    #[inline(always)]
    fn derivative(&self, t: f64, y: &FullState, modes: FullMode, _input: f64) -> (FullState, f64) {
        let heights = self.road_heights(t);
        let (f, _) = self.forces(y, modes, heights);
        let (q, _, wheels) = self.accelerations(&f);
        let mut dy = FullState::zeros();
        for k in 0..7 {
            dy[k] = y[7 + k];
        }
        dy[7] = q[0];
        dy[8] = q[1];
        dy[9] = q[2];
        for i in 0..4 {
            dy[10 + i] = wheels[i];
        }
        // Any wheel's contact force changing sign changes the product's.
        let contact = (0..4)
            .map(|i| self.corners[i].contact_force(f[i].tire))
            .product();
        (dy, contact)
    }

    #[inline]
    fn integrand(&self, _t: f64, _y: &FullState, dy: &FullState, _modes: FullMode) -> f64 {
        // The mean of the corners' objectives (Eq. 24 at each corner).
        let q = [dy[7], dy[8], dy[9]];
        let corner = |i: usize| {
            let body = self.at(q, i);
            body * body + self.alpha * dy[10 + i] * dy[10 + i]
        };
        0.25 * ((corner(0) + corner(1)) + (corner(2) + corner(3))) * (1.0 / (G * G))
    }

    #[inline(always)]
    fn has_guards(&self, modes: FullMode) -> bool {
        (0..4).any(|i| self.corners[i].any_guard(modes[i]))
            || self.bar_plays.iter().any(|p| *p > 0.0)
    }

    #[inline]
    fn guard(&self, t: f64, y: &FullState, modes: FullMode, which: FullGuard) -> Option<f64> {
        let which = match which {
            FullGuard::Corner(c) => c,
            FullGuard::Bar { axle, upper } => {
                let play = self.bar_plays[axle];
                if play == 0.0 {
                    return None;
                }
                // The axle's two corners alone.
                let (l, r) = (self.corner(y, 2 * axle), self.corner(y, 2 * axle + 1));
                let d = Self::bar_travel(&l, &r);
                // Positive while the bar stays on its side of the edge.
                return match (modes.bars[axle], upper) {
                    (BarMode::Within, true) => Some(play - d),
                    (BarMode::Within, false) => Some(d + play),
                    (BarMode::Above, true) => Some(d - play),
                    (BarMode::Below, false) => Some(-play - d),
                    _ => None,
                };
            }
        };
        let i = which.corner.index();
        // Only a switching device's guard depends on the other corners.
        let k = if which.guard == Guard::Device && modes[i].device != DeviceState::Smooth {
            self.coupling_of(t, y, modes, i)
        } else {
            0.0
        };
        let (x, bars) = self.corners_at(y, modes.bars);
        let c = Coupling {
            body: k,
            spring: bars[i],
        };
        self.corners[i].guard_lagged(t, &x[i], modes[i], which.guard, None, c)
    }

    fn guard_instant(&self, modes: FullMode, which: FullGuard) -> Option<f64> {
        match which {
            FullGuard::Corner(c) => {
                let i = c.corner.index();
                self.corners[i].instant_of(modes[i], c.guard)
            }
            FullGuard::Bar { .. } => None,
        }
    }

    fn transition(&self, t: f64, y: &FullState, modes: FullMode, which: FullGuard) -> FullMode {
        let which = match which {
            FullGuard::Corner(c) => c,
            FullGuard::Bar { axle, upper } => {
                // Across an edge of the play: engaged from within, within from engaged.
                let mut next = modes;
                next.bars[axle] = match (modes.bars[axle], upper) {
                    (BarMode::Within, true) => BarMode::Above,
                    (BarMode::Within, false) => BarMode::Below,
                    _ => BarMode::Within,
                };
                return next;
            }
        };
        let i = which.corner.index();
        let k = self.couplings(t, y, modes);
        let mut next = modes;
        let (x, bars) = self.corners_at(y, modes.bars);
        let to = |c: usize| {
            let coupling = Coupling {
                body: k[c],
                spring: bars[c],
            };
            self.corners[c].transition_lagged(t, &x[c], modes[c], which.guard, None, coupling)
        };
        next[i] = to(i);
        // A mirror corner in exactly this corner's state crosses at this very instant: both
        // change together (one after the other, a projection between them would tell them
        // apart).
        let m = OTHERS[i][0];
        let twin = self.alike[i]
            && modes[m] == modes[i]
            && k[m] == k[i]
            && x[m] == x[i]
            && bars[m] == bars[i]
            && self.corners[m].road.height(t) == self.corners[i].road.height(t);
        if twin {
            next[m] = to(m);
        }
        next
    }

    fn project(&self, _t: f64, y: &FullState, modes: FullMode) -> FullState {
        // A sliding dissipative device locks its corner: internal impulses J that zero the
        // locked corners' relative velocities together, conserving the momenta.
        let locked: [bool; 4] = std::array::from_fn(|i| {
            modes[i].device == DeviceState::Sliding
                && matches!(self.corners[i].device(), Device::Dissipative)
        });
        if !locked.iter().any(|l| *l) {
            return *y;
        }
        let mut a = SMatrix::<f64, 4, 4>::identity();
        let mut rhs = SVector::<f64, 4>::zeros();
        for i in (0..4).filter(|&i| locked[i]) {
            let x = self.corner(y, i);
            rhs[i] = -(x[2] - x[3]);
            for j in (0..4).filter(|&j| locked[j]) {
                a[(i, j)] = self.w[i][j];
            }
            a[(i, i)] += 1.0 / self.corners[i].vehicle().mu;
        }
        let j = mirror_solve(&a, &rhs).unwrap_or_else(SVector::zeros);
        let v = &self.vehicle;
        let mut out = *y;
        for i in (0..4).filter(|&i| locked[i]) {
            let (x, side) = self.positions[i];
            out[7] += j[i] / v.mass;
            out[8] += x * j[i] / v.pitch_inertia;
            out[9] += side * j[i] / v.roll_inertia;
            out[10 + i] -= j[i] / self.corners[i].vehicle().mu;
        }
        out
    }

    fn monitor(&self, t: f64, y: &FullState, _modes: FullMode) -> Option<f64> {
        (self.corners[0].tire_contact == TireContact::Bilateral).then(|| {
            let h = self.road_heights(t);
            (0..4)
                .map(|i| {
                    let car = &self.corners[i];
                    car.contact_force(car.tire_force(y[3 + i] - h[i]))
                })
                .product()
        })
    }
}
