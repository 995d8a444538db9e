//! Control laws: what force a controller wants the device to produce, from what it measures.
//!
//! A law is one type behind [`ControlLaw`]: the desired device force on the body from the
//! measured state, and the law's tunable parameters with their bounds. A device (an actuator or
//! a dissipative semi-active damper, [`crate::model::Device`]) turns the wish into a force. The
//! paper's skyhook ([`crate::model::Skyhook`]) is the first law; [`crate::model::laws`] lists
//! them all.
//!
//! A law either wants a force (`desired_force`; a variable damper clips it to what it can
//! produce) or is an on-off law for a variable damper ([`ControlLaw::on_off`]): `c_max` while
//! `a v > 0` for its switching factor `a`, `c_min` otherwise.

/// What a controller measures at its axle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// Body displacement `z_s` at the axle, m.
    pub body_displacement: f64,
    /// Wheel displacement `z_u`, m.
    pub wheel_displacement: f64,
    /// Body velocity `ż_s` at the axle, m/s.
    pub body_velocity: f64,
    /// Wheel velocity `ż_u`, m/s.
    pub wheel_velocity: f64,
    /// Road height `z_r` under the wheel, m (full-state laws use the tire deflection).
    pub road_height: f64,
}

impl Measured {
    /// The measurement of the quarter car's state `[z_s, z_u, ż_s, ż_u]` on a road at
    /// `road_height`.
    #[inline(always)]
    pub fn of(x: &nalgebra::SVector<f64, 4>, road_height: f64) -> Self {
        Measured {
            body_displacement: x[0],
            wheel_displacement: x[1],
            body_velocity: x[2],
            wheel_velocity: x[3],
            road_height,
        }
    }

    /// The relative velocity `v = ż_s - ż_u`, m/s.
    #[inline(always)]
    pub fn relative_velocity(&self) -> f64 {
        self.body_velocity - self.wheel_velocity
    }
}

/// A tunable parameter of a law, with the bounds the optimiser searches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawParameter {
    /// The name in the CLI and Python.
    pub name: &'static str,
    /// The unit.
    pub unit: &'static str,
    /// The lower bound.
    pub lower: f64,
    /// The upper bound (the default search box).
    pub upper: f64,
    /// The value a run uses when none is given.
    pub default: f64,
    /// Where given, tuning searches on `log10(1 + x / r)` instead of `x`: a weight that
    /// matters by its decade (the LQR's) is searched evenly over its decades.
    pub log_reference: Option<f64>,
}

/// A control law: the desired device force on the body `D` (N) from the measured state.
///
/// A law with one gain, as a test-sized example:
///
/// ```
/// use qvm_core::model::{ControlLaw, LawParameter, Measured};
/// struct BodyDamping(f64);
/// impl ControlLaw for BodyDamping {
///     fn name(&self) -> &'static str { "body-damping" }
///     fn desired_force(&self, m: &Measured) -> f64 { -self.0 * m.body_velocity }
///     fn force_scale(&self, m: &Measured) -> f64 { self.0 * m.body_velocity.abs() }
///     fn parameters(&self) -> &'static [LawParameter] {
///         &[LawParameter { name: "c", unit: "N s/m", lower: 0.0, upper: 5000.0, default: 1000.0, log_reference: None }]
///     }
///     fn values(&self) -> Vec<f64> { vec![self.0] }
/// }
/// let m = Measured { body_displacement: 0.0, wheel_displacement: 0.0, body_velocity: 0.2, wheel_velocity: 0.0, road_height: 0.0 };
/// assert_eq!(BodyDamping(1000.0).desired_force(&m), -200.0);
/// ```
pub trait ControlLaw: Send + Sync {
    /// The law's name in the CLI and Python.
    fn name(&self) -> &'static str;
    /// The desired device force on the body, N.
    fn desired_force(&self, m: &Measured) -> f64;
    /// A magnitude of the force's terms at `m`, against which a switching decision judges
    /// whether the force or the relative velocity is at rounding level.
    fn force_scale(&self, m: &Measured) -> f64;
    /// The law as linear feedback `D = k · [z_s, z_u, ż_s, ż_u] + k_r z_r`, when it is linear.
    fn linear_feedback(&self) -> Option<LinearFeedback> {
        None
    }
    /// The law's force in SIMD lanes, bit for bit its `desired_force` (`None`: its runs go
    /// alone).
    fn lane_force(&self) -> Option<super::lane_law::LaneForce> {
        None
    }
    /// Whether the law reads [`Measured::road_height`]; a law that does not sees 0 there in
    /// its guards (the registry's test checks that each law's force ignores it).
    fn uses_road_height(&self) -> bool {
        false
    }
    /// For an on-off law on a variable damper: what the damper holds still while it slides
    /// between `c_min` and `c_max`. `None` (the default): the law wants a force.
    fn on_off(&self) -> Option<SlidingForce> {
        None
    }
    /// An on-off law's switching factor `a`: `c_max` while `a v > 0`. `body_acceleration` is
    /// `z̈_s` with the damper in the state being judged (for laws that switch on it).
    fn switching_factor(&self, _m: &Measured, _body_acceleration: f64) -> f64 {
        0.0
    }
    /// Whether the switching factor reads `z̈_s` (which a device's force moves).
    fn switches_on_acceleration(&self) -> bool {
        false
    }
    /// The tunable parameters and their bounds.
    fn parameters(&self) -> &'static [LawParameter];
    /// The parameters' values, in the order of [`ControlLaw::parameters`].
    fn values(&self) -> Vec<f64>;
}

/// A linear law `D = k · [z_s, z_u, ż_s, ż_u] + k_r z_r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearFeedback {
    /// The state gains `k`.
    pub state: [f64; 4],
    /// The road gain `k_r`.
    pub road: f64,
}

/// What a variable damper's force holds at zero while an on-off law slides on its switching
/// surface (Filippov's equivalent control).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlidingForce {
    /// The body acceleration (`ż_s` or `z̈_s` stays put): `D_eq = F_s`.
    BodyAcceleration,
    /// The wheel acceleration (`ż_u` stays put): `D_eq = F_s - F_t`.
    WheelAcceleration,
    /// SH-ADD's `s = ż_s + α_x z̈_s` (`α_x > 0`): `z̈_s = -ż_s / α_x`, so
    /// `D_eq = F_s - m_s ż_s / α_x`.
    BodyVelocityAndAcceleration {
        /// The crossover `α_x`, s.
        alpha_x: f64,
    },
}

impl<L: ControlLaw + ?Sized> ControlLaw for Box<L> {
    fn name(&self) -> &'static str {
        (**self).name()
    }
    #[inline(always)]
    fn desired_force(&self, m: &Measured) -> f64 {
        (**self).desired_force(m)
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        (**self).force_scale(m)
    }
    fn linear_feedback(&self) -> Option<LinearFeedback> {
        (**self).linear_feedback()
    }
    fn lane_force(&self) -> Option<super::lane_law::LaneForce> {
        (**self).lane_force()
    }
    fn uses_road_height(&self) -> bool {
        (**self).uses_road_height()
    }
    fn on_off(&self) -> Option<SlidingForce> {
        (**self).on_off()
    }
    #[inline(always)]
    fn switching_factor(&self, m: &Measured, body_acceleration: f64) -> f64 {
        (**self).switching_factor(m, body_acceleration)
    }
    fn switches_on_acceleration(&self) -> bool {
        (**self).switches_on_acceleration()
    }
    fn parameters(&self) -> &'static [LawParameter] {
        (**self).parameters()
    }
    fn values(&self) -> Vec<f64> {
        (**self).values()
    }
}
