//! The switching rule of a dissipative semi-active device: when it is ON (produces the
//! command), OFF (its low state) or sliding.
//!
//! The paper's on-off rule (Eq. 19) is ON when `F_a F_sh <= 0`, which with `D = F_a` is
//! `D v <= 0`: exactly "the device can produce this force". Its surface is `F_a v = 0`; on the
//! `v = 0` part both vector fields can push the state onto it, and the device slides.

use super::device::DeviceState;

/// The paper's on-off rule (Eq. 19).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OnOffRule;

impl OnOffRule {
    /// The state at the start, from the law's desired force and `v = ż_s - ż_u`.
    pub fn initial(self, desired: f64, rel: f64) -> DeviceState {
        if desired * rel <= 0.0 {
            DeviceState::On
        } else {
            DeviceState::Off
        }
    }

    /// The guard of `state`, positive while it holds: `-F v` ON, `F v` OFF, and while sliding
    /// the product of the equivalent force's distances to the OFF and ON forces (`eq` is asked
    /// for only then).
    #[inline]
    pub fn guard(
        self,
        state: DeviceState,
        command: f64,
        rel: f64,
        eq_and_off: impl FnOnce() -> (f64, f64),
    ) -> Option<f64> {
        match state {
            DeviceState::Smooth => None,
            DeviceState::On => Some(-command * rel),
            DeviceState::Off => Some(command * rel),
            DeviceState::Sliding => {
                let (eq, off) = eq_and_off();
                Some(-(eq - off) * (eq - command))
            }
        }
    }

    /// The state after the guard of `state` crossed zero. `rel_small`: `v` is at rounding level
    /// against the force (the crossing is on `v = 0`), where the device slides when the
    /// equivalent force lies between the OFF and ON forces.
    pub fn after_crossing(
        self,
        state: DeviceState,
        command: f64,
        rel: f64,
        (eq, off): (f64, f64),
        rel_small: bool,
    ) -> DeviceState {
        match state {
            DeviceState::Sliding => {
                if (eq - command).abs() <= (eq - off).abs() {
                    DeviceState::On
                } else {
                    DeviceState::Off
                }
            }
            DeviceState::On | DeviceState::Off => {
                if rel_small && (eq - off) * (eq - command) < 0.0 {
                    return DeviceState::Sliding;
                }
                let product = command * rel;
                // On the surface itself (product exactly 0) the crossing flips the state.
                let flipped = if state == DeviceState::On {
                    DeviceState::Off
                } else {
                    DeviceState::On
                };
                if product < 0.0 {
                    DeviceState::On
                } else if product > 0.0 {
                    DeviceState::Off
                } else {
                    flipped
                }
            }
            DeviceState::Smooth => DeviceState::Smooth,
        }
    }
}
