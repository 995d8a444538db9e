//! The full car's outputs at one time sample, and their CSV columns.

use super::model::{FullCar, FullMode, FullState};
use super::vehicle::Corner;
use crate::half_car::corner_sample;
use crate::run::Sample;

/// The full car's outputs at one time sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FullCarSample {
    /// Time, s.
    pub t: f64,
    /// Heave `z`, `ż`, `z̈` of the centre of mass (m, m/s, m/s^2).
    pub heave: [f64; 3],
    /// Pitch `θ`, `θ̇`, `θ̈`, nose up (rad, rad/s, rad/s^2).
    pub pitch: [f64; 3],
    /// Roll `φ`, `φ̇`, `φ̈`, left side up (rad, rad/s, rad/s^2).
    pub roll: [f64; 3],
    /// Vertical acceleration at the seat, `z̈ + x θ̈ + y φ̈`, m/s^2.
    pub seat_acceleration: f64,
    /// The corners, in [`Corner::ALL`]'s order, each as a quarter car's sample (its body is
    /// the body at the corner).
    pub corners: [Sample; 4],
}

/// The body's columns, after `t_s`.
const BODY_COLUMNS: [&str; 10] = [
    "heave_m",
    "heave_velocity_m_s",
    "heave_acceleration_m_s2",
    "pitch_rad",
    "pitch_velocity_rad_s",
    "pitch_acceleration_rad_s2",
    "roll_rad",
    "roll_velocity_rad_s",
    "roll_acceleration_rad_s2",
    "seat_acceleration_m_s2",
];

impl FullCarSample {
    /// The CSV column names with units: time, the body's, then each corner's prefixed by its
    /// name (`front_left_tire_force_N`).
    ///
    /// ```
    /// let c = qvm_core::full_car::FullCarSample::columns();
    /// assert_eq!(c.len(), qvm_core::full_car::FullCarSample::WIDTH);
    /// assert!(c.contains(&"rear_right_contact_force_N".to_string()));
    /// ```
    pub fn columns() -> Vec<String> {
        let mut out = vec!["t_s".to_string()];
        out.extend(BODY_COLUMNS.iter().map(|c| c.to_string()));
        for c in Corner::ALL {
            out.extend(
                Sample::COLUMNS[1..]
                    .iter()
                    .map(|col| format!("{}_{col}", c.name())),
            );
        }
        out
    }

    /// The number of columns.
    pub const WIDTH: usize = 1 + BODY_COLUMNS.len() + 4 * (Sample::COLUMNS.len() - 1);

    /// The values in the order of [`FullCarSample::columns`].
    pub fn values(&self) -> [f64; Self::WIDTH] {
        let mut out = [0.0; Self::WIDTH];
        out[0] = self.t;
        out[1..4].copy_from_slice(&self.heave);
        out[4..7].copy_from_slice(&self.pitch);
        out[7..10].copy_from_slice(&self.roll);
        out[10] = self.seat_acceleration;
        let per = Sample::COLUMNS.len() - 1;
        for (i, c) in self.corners.iter().enumerate() {
            let at = 1 + BODY_COLUMNS.len() + i * per;
            out[at..at + per].copy_from_slice(&c.values()[1..]);
        }
        out
    }
}

/// The sample of `car` at `(t, y)` in `modes`, with the seat at `seat` (`x`, `y`).
pub(super) fn sample_of(
    car: &FullCar<'_>,
    seat: [f64; 2],
    t: f64,
    y: &FullState,
    modes: FullMode,
) -> FullCarSample {
    let heights = car.road_heights(t);
    let (f, _) = car.forces(y, modes, heights);
    let (q, body, wheels) = car.accelerations(&f);
    let corners = std::array::from_fn(|i| {
        let x = car.corner(y, i);
        let contact = car.corners[i].contact_force(f[i].tire);
        corner_sample(t, &x, heights[i], &f[i], [body[i], wheels[i]], contact)
    });
    FullCarSample {
        t,
        heave: [y[0], y[7], q[0]],
        pitch: [y[1], y[8], q[1]],
        roll: [y[2], y[9], q[2]],
        seat_acceleration: q[0] + seat[0] * q[1] + seat[1] * q[2],
        corners,
    }
}
