//! Groundhook (Valášek et al. 1997): a damper between the wheel and the ground,
//! `D = b_g ż_u` on the body (the wheel receives `-b_g ż_u`).

use super::{LawInfo, ACTIVE};
use crate::model::control::{ControlLaw, LawParameter, LinearFeedback, Measured};

/// `b_g ż_u` with the coefficients `[b_g, _, _, _]`, in one lane or several.
#[inline(always)]
fn groundhook_force<T: crate::ode::Real>(k: &[T; 4], m: &crate::model::Measures<T>) -> T {
    k[0] * m[3]
}
crate::model::lane_law::lane_formula!(GroundhookFormula, groundhook_force);

/// The groundhook law `D = b_g ż_u`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// The ground gain `b_g`, N s/m.
    pub bg: f64,
}

const PARAMETERS: [LawParameter; 1] = [LawParameter {
    name: "bg",
    unit: "N s/m",
    lower: 0.0,
    upper: 5000.0,
    default: 2500.0,
    log_reference: None,
}];

pub(super) static INFO: LawInfo = LawInfo {
    name: "groundhook",
    summary: "groundhook D = b_g ż_u (Valášek et al. 1997)",
    systems: ACTIVE,
    parameters: &PARAMETERS,
    paper_device: false,
    build: |v, _| Ok(super::RunLaw::boxed(Groundhook { bg: v[0] })),
};

impl ControlLaw for Groundhook {
    fn name(&self) -> &'static str {
        INFO.name
    }
    #[inline]
    fn desired_force(&self, m: &Measured) -> f64 {
        groundhook_force(&[self.bg, 0.0, 0.0, 0.0], &m.measures())
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.bg * m.wheel_velocity.abs()
    }
    fn linear_feedback(&self) -> Option<LinearFeedback> {
        Some(LinearFeedback {
            state: [0.0, 0.0, 0.0, self.bg],
            road: 0.0,
        })
    }
    fn lane_force(&self) -> Option<crate::model::LaneForce> {
        Some(crate::model::LaneForce {
            name: INFO.name,
            formula: &GroundhookFormula,
            coefficients: [self.bg, 0.0, 0.0, 0.0],
        })
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &PARAMETERS
    }
    fn values(&self) -> Vec<f64> {
        vec![self.bg]
    }
}
