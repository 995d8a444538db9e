//! The paper's skyhook law `F_a = -b_s ż_s + b_u ż_u` (Eq. 16).

use super::control::{ControlLaw, LawParameter, LinearFeedback, Measured};
use super::system::SystemKind;
use crate::error::{require_non_negative, QvmError, Result};

/// Eq. (16)'s force `-b_s ż_s + b_u ż_u` with the gains `[b_s, b_u]`, in one lane or several.
#[inline(always)]
pub(crate) fn skyhook_force<T: crate::ode::Real>(
    [bs, bu]: [T; 2],
    body_velocity: T,
    wheel_velocity: T,
) -> T {
    -bs * body_velocity + bu * wheel_velocity
}

/// [`skyhook_force`] with the coefficients `[b_s, b_u, _, _]`.
#[inline(always)]
fn skyhook_formula<T: crate::ode::Real>(k: &[T; 4], m: &super::Measures<T>) -> T {
    skyhook_force([k[0], k[1]], m[2], m[3])
}
super::lane_law::lane_formula!(SkyhookFormula, skyhook_formula);

/// Skyhook gains `b_s`, `b_u` of Eq. (16), N s/m.
///
/// ```
/// let g = qvm_core::Gains::new(841.0, 2512.0).unwrap();
/// assert_eq!(g, qvm_core::Gains::paper_best());
/// assert!(qvm_core::Gains::new(-5.0, 0.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Body skyhook gain `b_s`.
    pub bs: f64,
    /// Wheel skyhook gain `b_u`.
    pub bu: f64,
}

impl Gains {
    /// Validated gains: finite and `>= 0`.
    pub fn new(bs: f64, bu: f64) -> Result<Self> {
        Ok(Gains {
            bs: require_non_negative("bs", bs)?,
            bu: require_non_negative("bu", bu)?,
        })
    }

    /// The gains of `system` from those given, the paper's best for the others; a gain given to
    /// a system without a controller is refused.
    ///
    /// ```
    /// use qvm_core::{Gains, SystemKind};
    /// assert_eq!(Gains::given_for(SystemKind::Active, Some(100.0), None).unwrap().bu, 2512.0);
    /// assert!(Gains::given_for(SystemKind::Passive, Some(100.0), None).is_err());
    /// assert!(Gains::given_for(SystemKind::Passive, None, None).is_ok());
    /// ```
    pub fn given_for(system: SystemKind, bs: Option<f64>, bu: Option<f64>) -> Result<Self> {
        if !system.uses_gains() {
            if let Some(field) = [("bs", bs), ("bu", bu)]
                .iter()
                .find_map(|(f, v)| v.map(|_| *f))
            {
                return Err(QvmError::Inconsistent {
                    field: field.into(),
                    reason: format!(
                        "applies to the active and semi-active systems; {system} has no controller"
                    ),
                });
            }
        }
        let best = Gains::paper_best();
        Gains::new(bs.unwrap_or(best.bs), bu.unwrap_or(best.bu))
    }

    /// The paper's best optimum (Table 2, 2nd option): `b_s = 841`, `b_u = 2512`; the default
    /// gains everywhere.
    pub fn paper_best() -> Self {
        Gains {
            bs: SKYHOOK_PARAMETERS[0].default,
            bu: SKYHOOK_PARAMETERS[1].default,
        }
    }
}

impl Default for Gains {
    fn default() -> Self {
        Gains::paper_best()
    }
}

/// The skyhook's parameters with the box of Eq. (25).
pub const SKYHOOK_PARAMETERS: [LawParameter; 2] = [
    LawParameter {
        name: "bs",
        unit: "N s/m",
        lower: 0.0,
        upper: 5000.0,
        default: 841.0,
        log_reference: None,
    },
    LawParameter {
        name: "bu",
        unit: "N s/m",
        lower: 0.0,
        upper: 2800.0,
        default: 2512.0,
        log_reference: None,
    },
];

/// The skyhook law of Eq. (16), `D = F_a = -b_s ż_s + b_u ż_u`.
///
/// ```
/// use qvm_core::model::{ControlLaw, Measured, Skyhook};
/// let law = Skyhook { gains: qvm_core::Gains::paper_best() };
/// let m = Measured { body_displacement: 0.0, wheel_displacement: 0.0, body_velocity: 0.1, wheel_velocity: -0.1, road_height: 0.0 };
/// assert!((law.desired_force(&m) - (-84.1 - 251.2)).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Skyhook {
    /// The gains.
    pub gains: Gains,
}

impl Skyhook {
    /// The law with the gains `[b_s, b_u]` (validated).
    pub fn of(values: &[f64]) -> Result<Self> {
        Ok(Skyhook {
            gains: Gains::new(values[0], values[1])?,
        })
    }
}

impl ControlLaw for Skyhook {
    fn name(&self) -> &'static str {
        "skyhook"
    }

    #[inline(always)]
    fn desired_force(&self, m: &Measured) -> f64 {
        skyhook_force(
            [self.gains.bs, self.gains.bu],
            m.body_velocity,
            m.wheel_velocity,
        )
    }

    #[inline]
    fn force_scale(&self, m: &Measured) -> f64 {
        self.gains.bs * m.body_velocity.abs() + self.gains.bu * m.wheel_velocity.abs()
    }

    fn linear_feedback(&self) -> Option<LinearFeedback> {
        Some(LinearFeedback {
            state: [0.0, 0.0, -self.gains.bs, self.gains.bu],
            road: 0.0,
        })
    }

    fn lane_force(&self) -> Option<super::LaneForce> {
        Some(super::LaneForce {
            name: "skyhook",
            formula: &SkyhookFormula,
            coefficients: [self.gains.bs, self.gains.bu, 0.0, 0.0],
        })
    }

    fn parameters(&self) -> &'static [LawParameter] {
        &SKYHOOK_PARAMETERS
    }

    fn values(&self) -> Vec<f64> {
        vec![self.gains.bs, self.gains.bu]
    }
}
