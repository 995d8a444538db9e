//! On-off skyhook (Karnopp et al. 1974): `c_max` while `ż_s v > 0`, else `c_min`; it slides on
//! `ż_s = 0` with `D_eq = F_s`.

use super::on_off::{OnOff, SwitchingRule};
use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{Measured, SlidingForce};

/// The on-off skyhook rule.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SkyhookOnOff;

pub(super) static INFO: LawInfo = LawInfo {
    name: "skyhook-on-off",
    summary: "on-off skyhook: c_max if ż_s v > 0, else c_min (Karnopp et al. 1974)",
    systems: SEMI_ACTIVE,
    parameters: &[],
    paper_device: false,
    build: |_, _| Ok(super::RunLaw::boxed(OnOff(SkyhookOnOff))),
};

impl SwitchingRule for SkyhookOnOff {
    fn info(&self) -> &'static LawInfo {
        &INFO
    }
    #[inline]
    fn factor(&self, m: &Measured, _body_acceleration: f64) -> f64 {
        m.body_velocity
    }
    fn sliding(&self) -> SlidingForce {
        SlidingForce::BodyAcceleration
    }
}
