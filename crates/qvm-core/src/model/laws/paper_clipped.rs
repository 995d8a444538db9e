//! The paper's skyhook (Eq. 16) on the variable damper: its force `-b_s ż_s + b_u ż_u` clipped
//! to `[c_min, c_max]`, so that the paper's law runs on the hardware every other semi-active
//! law runs on (the semi-active `skyhook` keeps the paper's own, unbounded device, Eq. 19).

use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{ControlLaw, LawParameter, Measured};
use crate::model::skyhook::{Gains, Skyhook, SKYHOOK_PARAMETERS};

/// The paper's skyhook force, clipped by the variable damper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperClipped {
    /// The paper's gains.
    pub gains: Gains,
}

pub(super) static INFO: LawInfo = LawInfo {
    name: "paper-clipped",
    summary: "the paper's skyhook -b_s ż_s + b_u ż_u (Eq. 16) clipped to the variable damper's [c_min, c_max]",
    systems: SEMI_ACTIVE,
    parameters: &SKYHOOK_PARAMETERS,
    paper_device: false,
    build: |v, _| {
        Ok(super::RunLaw::boxed(PaperClipped {
            gains: Gains::new(v[0], v[1])?,
        }))
    },
};

impl PaperClipped {
    fn skyhook(&self) -> Skyhook {
        Skyhook { gains: self.gains }
    }
}

impl ControlLaw for PaperClipped {
    fn name(&self) -> &'static str {
        INFO.name
    }
    #[inline]
    fn desired_force(&self, m: &Measured) -> f64 {
        self.skyhook().desired_force(m)
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.skyhook().force_scale(m)
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &SKYHOOK_PARAMETERS
    }
    fn values(&self) -> Vec<f64> {
        vec![self.gains.bs, self.gains.bu]
    }
}
