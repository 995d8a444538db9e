//! The half car's outputs at one time sample, and their CSV columns.

use super::model::{HalfCar, HalfMode, HalfState};
use super::vehicle::Axle;
use crate::run::Sample;

/// The half car's outputs at one time sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HalfCarSample {
    /// Time, s.
    pub t: f64,
    /// Bounce `z`, `ż`, `z̈` of the centre of mass (m, m/s, m/s^2).
    pub bounce: [f64; 3],
    /// Pitch `θ`, `θ̇`, `θ̈`, nose up (rad, rad/s, rad/s^2).
    pub pitch: [f64; 3],
    /// Vertical acceleration at the seat, `z̈ + x_seat θ̈`, m/s^2.
    pub seat_acceleration: f64,
    /// The axles, front first, each as a quarter car's sample (its body is the body at the
    /// axle).
    pub axles: [Sample; 2],
}

/// The body's columns, after `t_s`.
const BODY_COLUMNS: [&str; 7] = [
    "bounce_m",
    "bounce_velocity_m_s",
    "bounce_acceleration_m_s2",
    "pitch_rad",
    "pitch_velocity_rad_s",
    "pitch_acceleration_rad_s2",
    "seat_acceleration_m_s2",
];

/// The body's signal names, in the order of [`BODY_COLUMNS`].
const BODY_NAMES: [&str; 7] = [
    "bounce",
    "bounce_velocity",
    "bounce_acceleration",
    "pitch",
    "pitch_velocity",
    "pitch_acceleration",
    "seat_acceleration",
];

impl HalfCarSample {
    /// The signal names (the columns without their units), in column order.
    ///
    /// ```
    /// let n = qvm_core::half_car::HalfCarSample::names();
    /// assert_eq!(n.len(), qvm_core::half_car::HalfCarSample::columns().len());
    /// assert_eq!(n[n.len() - 1], "rear_contact_force");
    /// ```
    pub fn names() -> Vec<String> {
        let mut out = vec!["t".to_string()];
        out.extend(BODY_NAMES.iter().map(|c| c.to_string()));
        for axle in Axle::BOTH {
            out.extend(
                Sample::NAMES[1..]
                    .iter()
                    .map(|c| format!("{}_{c}", axle.name())),
            );
        }
        out
    }

    /// The CSV column names with units: time, the body's, then each axle's prefixed by
    /// `front_` and `rear_`.
    ///
    /// ```
    /// let c = qvm_core::half_car::HalfCarSample::columns();
    /// assert_eq!(c.len(), 34);
    /// assert!(c.contains(&"front_tire_force_N".to_string()));
    /// ```
    pub fn columns() -> Vec<String> {
        let mut out = vec!["t_s".to_string()];
        out.extend(BODY_COLUMNS.iter().map(|c| c.to_string()));
        for axle in Axle::BOTH {
            out.extend(
                Sample::COLUMNS[1..]
                    .iter()
                    .map(|c| format!("{}_{c}", axle.name())),
            );
        }
        out
    }

    /// The values in the order of [`HalfCarSample::columns`].
    pub fn values(&self) -> Vec<f64> {
        let mut out = vec![self.t];
        out.extend(self.bounce);
        out.extend(self.pitch);
        out.push(self.seat_acceleration);
        for a in &self.axles {
            out.extend(&a.values()[1..]);
        }
        out
    }
}

/// The sample of `car` at `(t, y)` in `modes`, with the seat `seat` ahead of the centre of
/// mass.
pub(super) fn sample_of(
    car: &HalfCar<'_>,
    seat: f64,
    t: f64,
    y: &HalfState,
    modes: HalfMode,
) -> HalfCarSample {
    let heights = car.road_heights(t);
    let (f, _) = car.forces(y, modes, heights);
    let (body, wheels) = car.accelerations(&f);
    let axles = [0, 1].map(|i| {
        let x = car.corner(y, i);
        let tire_force = f[i].tire;
        Sample {
            t,
            road: heights[i],
            body_displacement: x[0],
            body_velocity: x[2],
            body_acceleration: body[i],
            wheel_displacement: x[1],
            wheel_velocity: x[3],
            wheel_acceleration: wheels[i],
            suspension_travel: x[0] - x[1],
            tire_deflection: x[1] - heights[i],
            device_force: f[i].device,
            device_on: f[i].device_on,
            tire_force,
            contact_force: car.axles[i].contact_force(tire_force),
        }
    });
    let (z, theta) = car.bounce_pitch([y[0], y[1]]);
    let (dz, dtheta) = car.bounce_pitch([y[4], y[5]]);
    let (ddz, ddtheta) = car.bounce_pitch(body);
    HalfCarSample {
        t,
        bounce: [z, dz, ddz],
        pitch: [theta, dtheta, ddtheta],
        seat_acceleration: ddz + seat * ddtheta,
        axles,
    }
}
