//! Hybrid skyhook-groundhook (Ahmadian & Pare 2000): `D = G (-β ż_s + (1 - β) ż_u)`, the blend
//! `β = α_h` from pure groundhook (0) to pure skyhook (1). On a variable damper the force is
//! clipped to what the damper can produce.

use super::{LawInfo, BOTH};
use crate::model::control::{ControlLaw, LawParameter, LinearFeedback, Measured};

/// `G (-β ż_s + (1 - β) ż_u)` with the coefficients `[G, β, _, _]`, in one lane or several.
#[inline(always)]
fn hybrid_force<T: crate::ode::Real>(k: &[T; 4], m: &crate::model::Measures<T>) -> T {
    k[0] * (-k[1] * m[2] + (T::splat(1.0) - k[1]) * m[3])
}
crate::model::lane_law::lane_formula!(HybridFormula, hybrid_force);

/// The hybrid law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hybrid {
    /// The overall gain `G`, N s/m.
    pub gain: f64,
    /// The blend `β` (skyhook share), 0 to 1.
    pub blend: f64,
}

// The defaults give the paper's best skyhook: G = 841 + 2512, β = 841 / 3353.
const PARAMETERS: [LawParameter; 2] = [
    LawParameter {
        name: "gain",
        unit: "N s/m",
        lower: 0.0,
        upper: 8000.0,
        default: 3353.0,
        log_reference: None,
    },
    LawParameter {
        name: "blend",
        unit: "-",
        lower: 0.0,
        upper: 1.0,
        default: 0.25,
        log_reference: None,
    },
];

pub(super) static INFO: LawInfo = LawInfo {
    name: "hybrid",
    summary: "hybrid skyhook-groundhook D = G (-β ż_s + (1 - β) ż_u) (Ahmadian & Pare 2000); semi-active: clipped",
    systems: BOTH,
    parameters: &PARAMETERS,
    paper_device: false,
    build: |v, _| {
        if v[1] > 1.0 {
            return Err(crate::QvmError::invalid("blend", v[1], "must be from 0 to 1"));
        }
        Ok(super::RunLaw::boxed(Hybrid {
            gain: v[0],
            blend: v[1],
        }))
    },
};

impl ControlLaw for Hybrid {
    fn name(&self) -> &'static str {
        INFO.name
    }
    #[inline]
    fn desired_force(&self, m: &Measured) -> f64 {
        hybrid_force(&[self.gain, self.blend, 0.0, 0.0], &m.measures())
    }
    fn lane_force(&self) -> Option<crate::model::LaneForce> {
        Some(crate::model::LaneForce {
            name: INFO.name,
            formula: &HybridFormula,
            coefficients: [self.gain, self.blend, 0.0, 0.0],
        })
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.gain
            * (self.blend * m.body_velocity.abs() + (1.0 - self.blend) * m.wheel_velocity.abs())
    }
    fn linear_feedback(&self) -> Option<LinearFeedback> {
        Some(LinearFeedback {
            state: [
                0.0,
                0.0,
                -self.gain * self.blend,
                self.gain * (1.0 - self.blend),
            ],
            road: 0.0,
        })
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &PARAMETERS
    }
    fn values(&self) -> Vec<f64> {
        vec![self.gain, self.blend]
    }
}
