//! Control laws: what force a controller wants the device to produce, from what it measures.
//!
//! A law is one type behind [`ControlLaw`]: the desired device force on the body from the
//! measured state, and the law's tunable parameters with their bounds. A device (an actuator or
//! a dissipative semi-active damper, [`crate::model::Device`]) turns the wish into a force. The
//! paper's skyhook ([`crate::model::Skyhook`]) is the first law.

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
}

impl Measured {
    /// The measurement of the quarter car's state `[z_s, z_u, ż_s, ż_u]`.
    #[inline(always)]
    pub fn of(x: &nalgebra::SVector<f64, 4>) -> Self {
        Measured {
            body_displacement: x[0],
            wheel_displacement: x[1],
            body_velocity: x[2],
            wheel_velocity: x[3],
        }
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
///         &[LawParameter { name: "c", unit: "N s/m", lower: 0.0, upper: 5000.0 }]
///     }
///     fn values(&self) -> Vec<f64> { vec![self.0] }
/// }
/// let m = Measured { body_displacement: 0.0, wheel_displacement: 0.0, body_velocity: 0.2, wheel_velocity: 0.0 };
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
    /// The law as linear state feedback `D = k · [z_s, z_u, ż_s, ż_u]`, when it is linear.
    fn linear_feedback(&self) -> Option<[f64; 4]> {
        None
    }
    /// The tunable parameters and their bounds.
    fn parameters(&self) -> &'static [LawParameter];
    /// The parameters' values, in the order of [`ControlLaw::parameters`].
    fn values(&self) -> Vec<f64>;
}
