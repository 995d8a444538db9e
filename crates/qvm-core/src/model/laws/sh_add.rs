//! SH-ADD (Savaresi & Spelta 2007): the on-off skyhook rule where `ż_s² - α_x² z̈_s² > 0`
//! (slow motion), the ADD rule elsewhere; `α_x` sets the crossover, `1 / (2π α_x)` Hz. The
//! choice of rule judges `z̈_s` with the damper at `c_min`: judged in the state it chooses, the
//! choice can contradict itself on both sides of its surface (a relay in an algebraic loop).

use super::on_off::{OnOff, SwitchingRule};
use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{LawParameter, Measured, SlidingForce};

/// The SH-ADD rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShAdd {
    /// The crossover `α_x`, s.
    pub alpha_x: f64,
}

const PARAMETERS: [LawParameter; 1] = [LawParameter {
    name: "alpha_x",
    unit: "s",
    lower: 0.0,
    upper: 1.0,
    default: 0.1,
}];

pub(super) static INFO: LawInfo = LawInfo {
    name: "sh-add",
    summary:
        "SH-ADD: on-off skyhook where ż_s² > α_x² z̈_s², ADD elsewhere (Savaresi & Spelta 2007)",
    systems: SEMI_ACTIVE,
    parameters: &PARAMETERS,
    paper_device: false,
    build: |v, _| Ok(Box::new(OnOff(ShAdd { alpha_x: v[0] }))),
};

impl SwitchingRule for ShAdd {
    fn info(&self) -> &'static LawInfo {
        &INFO
    }
    #[inline]
    fn factor(&self, m: &Measured, body_acceleration: f64, low_acceleration: f64) -> f64 {
        // The rule is chosen on z̈_s at c_min (docs/laws.md).
        let (v, a) = (m.body_velocity, self.alpha_x * low_acceleration);
        if v * v > a * a {
            v
        } else {
            body_acceleration
        }
    }
    fn sliding(&self) -> SlidingForce {
        SlidingForce::BodyAcceleration
    }
    fn values(&self) -> Vec<f64> {
        vec![self.alpha_x]
    }
}
