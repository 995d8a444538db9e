//! Continuous (clipped) skyhook (Karnopp et al. 1974, in its continuous form): the damper
//! produces the skyhook force `-b_s ż_s` where it can, and the nearest force it can otherwise.

use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{ControlLaw, LawParameter, Measured};

/// The clipped skyhook law: desired `D = -b_s ż_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClippedSkyhook {
    /// The skyhook gain `b_s`, N s/m.
    pub bs: f64,
}

const PARAMETERS: [LawParameter; 1] = [LawParameter {
    name: "bs",
    unit: "N s/m",
    lower: 0.0,
    upper: 10000.0,
    default: 3000.0,
    log_reference: None,
}];

pub(super) static INFO: LawInfo = LawInfo {
    name: "skyhook-clipped",
    summary: "continuous skyhook: -b_s ż_s clipped to [c_min, c_max] (Karnopp et al. 1974)",
    systems: SEMI_ACTIVE,
    parameters: &PARAMETERS,
    paper_device: false,
    build: |v, _| Ok(super::RunLaw::boxed(ClippedSkyhook { bs: v[0] })),
};

impl ControlLaw for ClippedSkyhook {
    fn name(&self) -> &'static str {
        INFO.name
    }
    #[inline]
    fn desired_force(&self, m: &Measured) -> f64 {
        -self.bs * m.body_velocity
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.bs * m.body_velocity.abs()
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &PARAMETERS
    }
    fn values(&self) -> Vec<f64> {
        vec![self.bs]
    }
}
