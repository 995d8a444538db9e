//! ADD, the acceleration-driven damper (Savaresi et al. 2005): `c_max` while `z̈_s v > 0`, else
//! `c_min`. `z̈_s` jumps with the damper force, so between the two rules the damper slides on
//! `z̈_s = 0` with `D_eq = F_s`.

use super::on_off::{OnOff, SwitchingRule};
use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{Measured, SlidingForce};

/// The ADD rule.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Add;

pub(super) static INFO: LawInfo = LawInfo {
    name: "add",
    summary: "acceleration-driven damper: c_max if z̈_s v > 0, else c_min (Savaresi et al. 2005)",
    systems: SEMI_ACTIVE,
    parameters: &[],
    paper_device: false,
    build: |_, _| Ok(super::RunLaw::boxed(OnOff(Add))),
};

impl SwitchingRule for Add {
    fn info(&self) -> &'static LawInfo {
        &INFO
    }
    #[inline]
    fn factor(&self, _m: &Measured, body_acceleration: f64) -> f64 {
        body_acceleration
    }
    fn sliding(&self) -> SlidingForce {
        SlidingForce::BodyAcceleration
    }
    fn reads_acceleration(&self) -> bool {
        true
    }
}
