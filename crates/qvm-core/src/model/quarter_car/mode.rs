//! The quarter car's state, its discrete mode and its guards, and the coupling of a half car's
//! axle to the rest of the body.

use crate::model::device::DeviceState;
use crate::model::end_stop::StopContact;
use nalgebra::SVector;

/// The state `[z_s, z_u, ż_s, ż_u]`.
pub type State = SVector<f64, 4>;

/// The discrete mode of the model: the device state, whether the wheel is in the air
/// (unilateral tire), and a sampled controller's held command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// The device state.
    pub device: DeviceState,
    /// The wheel has left the road (unilateral tire only).
    pub airborne: bool,
    /// The command held since the last controller sample (sampled control only).
    pub held: f64,
    /// Index of the last controller sample.
    pub sample: u64,
    /// The end stop engaged, if any.
    pub stop: StopContact,
}

impl Mode {
    /// A smooth device with the wheel on the road.
    pub const SMOOTH: Mode = Mode {
        device: DeviceState::Smooth,
        airborne: false,
        held: 0.0,
        sample: 0,
        stop: StopContact::Free,
    };

    pub(super) fn with(self, device: DeviceState) -> Mode {
        Mode { device, ..self }
    }
}

/// The quarter car's guards: each ends a mode when it turns negative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Guard {
    /// The semi-active device's switching surface.
    Device,
    /// The unilateral tire's lift-off or touch-down.
    TireContact,
    /// The sampled controller's next sample instant.
    ControllerSample,
    /// An end stop's engagement or release.
    EndStop,
}

impl Guard {
    /// Every guard, in the order the solver checks them.
    pub const ALL: [Guard; 4] = [
        Guard::Device,
        Guard::TireContact,
        Guard::ControllerSample,
        Guard::EndStop,
    ];
}

/// What a corner of a larger vehicle takes from the rest of it (zero in the quarter car): the
/// body's acceleration at the corner from everything but this corner's spring and device, and
/// a force its spring carries besides its own (an anti-roll bar's), N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Coupling {
    /// The body's acceleration at the corner from the rest of the vehicle, m/s^2.
    pub(crate) body: f64,
    /// A force in parallel with the spring, positive as the spring's, N.
    pub(crate) spring: f64,
}

impl Coupling {
    /// Nothing from the rest: the quarter car.
    pub(crate) const NONE: Coupling = Coupling {
        body: 0.0,
        spring: 0.0,
    };

    /// The body's acceleration `body` from the rest, nothing in parallel with the spring.
    pub(crate) fn body(body: f64) -> Coupling {
        Coupling { body, spring: 0.0 }
    }
}
