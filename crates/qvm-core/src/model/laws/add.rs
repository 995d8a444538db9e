//! ADD, the acceleration-driven damper (Savaresi et al. 2005): `c_max` while `z̈_s v > 0`, else
//! `c_min`. `z̈_s` jumps with the damper force, so between the two rules the damper slides on
//! `z̈_s = 0` with `D_eq = F_s`.

use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{ControlLaw, LawParameter, Measured, SlidingForce};

/// The ADD law.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Add;

pub(super) static INFO: LawInfo = LawInfo {
    name: "add",
    summary: "acceleration-driven damper: c_max if z̈_s v > 0, else c_min (Savaresi et al. 2005)",
    systems: SEMI_ACTIVE,
    parameters: &[],
    paper_device: false,
    build: |_, _| Ok(Box::new(Add)),
};

impl ControlLaw for Add {
    fn name(&self) -> &'static str {
        INFO.name
    }
    fn desired_force(&self, _m: &Measured) -> f64 {
        0.0
    }
    fn force_scale(&self, _m: &Measured) -> f64 {
        0.0
    }
    fn on_off(&self) -> Option<SlidingForce> {
        Some(SlidingForce::BodyAcceleration)
    }
    #[inline]
    fn switching_factor(&self, _m: &Measured, body_acceleration: f64, _low: f64) -> f64 {
        body_acceleration
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &[]
    }
    fn values(&self) -> Vec<f64> {
        Vec::new()
    }
}
