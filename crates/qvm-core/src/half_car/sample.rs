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

    /// The number of columns.
    pub const WIDTH: usize = 1 + BODY_COLUMNS.len() + 2 * (Sample::COLUMNS.len() - 1);

    /// The values in the order of [`HalfCarSample::columns`].
    pub fn values(&self) -> [f64; Self::WIDTH] {
        let mut out = [0.0; Self::WIDTH];
        out[0] = self.t;
        out[1..4].copy_from_slice(&self.bounce);
        out[4..7].copy_from_slice(&self.pitch);
        out[7] = self.seat_acceleration;
        let per_axle = Sample::COLUMNS.len() - 1;
        for (i, a) in self.axles.iter().enumerate() {
            let at = 1 + BODY_COLUMNS.len() + i * per_axle;
            out[at..at + per_axle].copy_from_slice(&a.values()[1..]);
        }
        out
    }

    /// The values of `samples`, row after row.
    pub fn rows(samples: &[HalfCarSample]) -> Vec<f64> {
        let mut out = Vec::with_capacity(samples.len() * Self::WIDTH);
        for s in samples {
            out.extend_from_slice(&s.values());
        }
        out
    }
}

/// A corner's sample at `t`: its state `x` on a road at `height`, its forces `f`, its body's and
/// wheel's accelerations and its contact force.
pub(crate) fn corner_sample(
    t: f64,
    x: &crate::model::State,
    height: f64,
    f: &crate::model::Forces,
    [body, wheel]: [f64; 2],
    contact_force: f64,
) -> Sample {
    Sample {
        t,
        road: height,
        body_displacement: x[0],
        body_velocity: x[2],
        body_acceleration: body,
        wheel_displacement: x[1],
        wheel_velocity: x[3],
        wheel_acceleration: wheel,
        suspension_travel: x[0] - x[1],
        tire_deflection: x[1] - height,
        device_force: f.device,
        device_on: f.device_on,
        tire_force: f.tire,
        contact_force,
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
        let contact = car.axles[i].contact_force(f[i].tire);
        corner_sample(t, &x, heights[i], &f[i], [body[i], wheels[i]], contact)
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
