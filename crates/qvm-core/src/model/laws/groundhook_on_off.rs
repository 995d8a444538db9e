//! On-off groundhook (Valášek et al. 1997): `c_max` while `-ż_u v > 0`, else `c_min`; it
//! slides on `ż_u = 0` with `D_eq = F_s - F_t`.

use super::on_off::{OnOff, SwitchingRule};
use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{Measured, SlidingForce};

/// The on-off groundhook rule.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GroundhookOnOff;

pub(super) static INFO: LawInfo = LawInfo {
    name: "groundhook-on-off",
    summary: "on-off groundhook: c_max if -ż_u v > 0, else c_min (Valášek et al. 1997)",
    systems: SEMI_ACTIVE,
    parameters: &[],
    paper_device: false,
    build: |_, _| Ok(super::RunLaw::boxed(OnOff(GroundhookOnOff))),
};

impl SwitchingRule for GroundhookOnOff {
    fn info(&self) -> &'static LawInfo {
        &INFO
    }
    #[inline]
    fn factor(&self, m: &Measured, _body_acceleration: f64) -> f64 {
        -m.wheel_velocity
    }
    fn sliding(&self) -> SlidingForce {
        SlidingForce::WheelAcceleration
    }
}
