//! The outputs at one time sample, their CSV columns, and what drives the device there.

use crate::model::{ControlLaw, Mode, QuarterCar, State};
use crate::road::Road;
use nalgebra::SVector;

/// A sample's state with what drives the device: `[z_s, z_u, ż_s, ż_u, D, on]`.
pub(crate) type DrivenState = SVector<f64, 6>;

/// What the states do not tell about the device at a sample: the force on the body of a
/// lagged actuator or an MR damper, and the MR damper's command as a share of its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Drive {
    /// The device's force on the body, N.
    pub(crate) force: f64,
    /// The device's ON weight, where the state gives it.
    pub(crate) on: Option<f64>,
}

impl Drive {
    /// A lag's force.
    pub(crate) fn force(force: f64) -> Drive {
        Drive { force, on: None }
    }

    /// The force and weight of a driven state.
    pub(crate) fn of(y: &DrivenState) -> Drive {
        Drive {
            force: y[4],
            on: Some(y[5]),
        }
    }
}

/// The outputs at one time sample (docs/model.md, Outputs). Accelerations come from the model's own
/// right-hand side; `device_force` is the force of the damper or actuator on the body (the
/// wheel receives its opposite).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Road height `z_r`, m.
    pub road: f64,
    /// `z_s`, m.
    pub body_displacement: f64,
    /// `ż_s`, m/s.
    pub body_velocity: f64,
    /// `z̈_s`, m/s^2.
    pub body_acceleration: f64,
    /// `z_u`, m.
    pub wheel_displacement: f64,
    /// `ż_u`, m/s.
    pub wheel_velocity: f64,
    /// `z̈_u`, m/s^2.
    pub wheel_acceleration: f64,
    /// `z_s - z_u`, m.
    pub suspension_travel: f64,
    /// `z_u - z_r`, m.
    pub tire_deflection: f64,
    /// Device force on the body, N.
    pub device_force: f64,
    /// 1 active / ON, 0 passive / OFF, the ON weight while sliding.
    pub device_on: f64,
    /// Dynamic tire force `F_t`, N.
    pub tire_force: f64,
    /// Vertical contact force `F_z = g (m_s + m_u) - F_t`, N.
    pub contact_force: f64,
}

impl Sample {
    /// The CSV column names (with units), in field order.
    pub const COLUMNS: [&'static str; 14] = [
        "t_s",
        "road_m",
        "body_displacement_m",
        "body_velocity_m_s",
        "body_acceleration_m_s2",
        "wheel_displacement_m",
        "wheel_velocity_m_s",
        "wheel_acceleration_m_s2",
        "suspension_travel_m",
        "tire_deflection_m",
        "device_force_N",
        "device_on",
        "tire_force_N",
        "contact_force_N",
    ];

    /// The signal names (the columns without their units), in field order.
    pub const NAMES: [&'static str; 14] = [
        "t",
        "road",
        "body_displacement",
        "body_velocity",
        "body_acceleration",
        "wheel_displacement",
        "wheel_velocity",
        "wheel_acceleration",
        "suspension_travel",
        "tire_deflection",
        "device_force",
        "device_on",
        "tire_force",
        "contact_force",
    ];

    /// The values in [`Sample::COLUMNS`] order.
    pub fn values(&self) -> [f64; 14] {
        [
            self.t,
            self.road,
            self.body_displacement,
            self.body_velocity,
            self.body_acceleration,
            self.wheel_displacement,
            self.wheel_velocity,
            self.wheel_acceleration,
            self.suspension_travel,
            self.tire_deflection,
            self.device_force,
            self.device_on,
            self.tire_force,
            self.contact_force,
        ]
    }
}

/// The sample of `car` at `(t, x)` in `mode` (with the device's force and weight `drive`
/// where the states do not give them).
pub(super) fn sample_at<R: Road + ?Sized, L: ControlLaw>(
    car: &QuarterCar<'_, R, L>,
    t: f64,
    x: &State,
    mode: Mode,
    drive: Option<Drive>,
) -> Sample {
    sample_on_road(car, t, car.road.height(t), x, mode, drive)
}

/// [`sample_at`] with the road's height at `t` given.
#[inline(always)]
pub(super) fn sample_on_road<R: Road + ?Sized, L: ControlLaw>(
    car: &QuarterCar<'_, R, L>,
    t: f64,
    road: f64,
    x: &State,
    mode: Mode,
    drive: Option<Drive>,
) -> Sample {
    let forces = car.forces(x, mode, road, drive.map(|d| d.force));
    let (body_acceleration, wheel_acceleration) = car.accelerations(&forces, mode);
    Sample {
        t,
        road,
        body_displacement: x[0],
        body_velocity: x[2],
        body_acceleration,
        wheel_displacement: x[1],
        wheel_velocity: x[3],
        wheel_acceleration,
        suspension_travel: x[0] - x[1],
        tire_deflection: x[1] - road,
        device_force: forces.device,
        device_on: drive.and_then(|d| d.on).unwrap_or(forces.device_on),
        tire_force: forces.tire,
        contact_force: car.contact_force(forces.tire),
    }
}
