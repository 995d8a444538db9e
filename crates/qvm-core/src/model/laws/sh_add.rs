//! SH-ADD (Savaresi & Spelta 2007): the on-off skyhook rule where `ż_s² > α_x² z̈_s²` (slow
//! motion), the ADD rule elsewhere; `α_x` sets the crossover, `1 / (2π α_x)` Hz. Both branches
//! together are `c_max` while `(ż_s + α_x z̈_s) v > 0`: ADD's kind of surface with
//! `s = ż_s + α_x z̈_s`, on which the damper slides with `z̈_s = -ż_s / α_x` (docs/laws.md).
//! It is the on-off skyhook at `α_x = 0` and tends to ADD as `α_x → ∞`.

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
    log_reference: None,
}];

/// The least positive `α_x`, s: the slide follows `z̈_s = -ż_s / α_x`, which an explicit
/// solver resolves at steps of order `α_x`, and below this the crossover is above 1.6 kHz, where
/// the law is the on-off skyhook (`α_x = 0`) but for that boundary layer (benchmarks/sh_add.md).
pub const ALPHA_X_MIN: f64 = 1e-4;

pub(super) static INFO: LawInfo = LawInfo {
    name: "sh-add",
    summary: "SH-ADD: on-off skyhook where ż_s² > α_x² z̈_s², ADD elsewhere, i.e. c_max if (ż_s + α_x z̈_s) v > 0 (Savaresi & Spelta 2007)",
    systems: SEMI_ACTIVE,
    parameters: &PARAMETERS,
    paper_device: false,
    build: |v, _| {
        if v[0] > 0.0 && v[0] < ALPHA_X_MIN {
            return Err(crate::QvmError::invalid(
                "alpha_x",
                v[0],
                &format!("must be 0 (the on-off skyhook) or at least {ALPHA_X_MIN} s: below it the slide is stiffer than the solver follows, and the law is the on-off skyhook above 1.6 kHz"),
            ));
        }
        Ok(super::RunLaw::boxed(OnOff(ShAdd { alpha_x: v[0] })))
    },
};

impl SwitchingRule for ShAdd {
    fn info(&self) -> &'static LawInfo {
        &INFO
    }
    #[inline]
    fn factor(&self, m: &Measured, body_acceleration: f64) -> f64 {
        m.body_velocity + self.alpha_x * body_acceleration
    }
    fn sliding(&self) -> SlidingForce {
        if self.alpha_x > 0.0 {
            SlidingForce::BodyVelocityAndAcceleration {
                alpha_x: self.alpha_x,
            }
        } else {
            // s = ż_s: the on-off skyhook's surface.
            SlidingForce::BodyAcceleration
        }
    }
    fn reads_acceleration(&self) -> bool {
        self.alpha_x > 0.0
    }
    fn values(&self) -> Vec<f64> {
        vec![self.alpha_x]
    }
}
