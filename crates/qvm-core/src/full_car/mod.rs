//! The full car: heave, pitch and roll of a body on four corners, the rear wheels meeting the
//! road a wheelbase after the front, each track with its own road (docs/full-car.md).
//!
//! Each corner is a quarter car's wheel, elements, device and law
//! ([`crate::model::QuarterCar`]), so every device and law of the quarter car runs at any
//! corner; the body couples them.

mod comfort;
mod config;
mod linear;
mod model;
mod run;
mod sample;
mod vehicle;

pub use comfort::{full_car_seat_comfort, FullCarSeatComfort, ROLL_FACTOR};
pub use config::{FullCarConfig, Track};
pub use linear::full_car_linear_model;
pub use model::{
    BarMode, CornerGuard, FullCar, FullGuard, FullMode, FullState, CORNER_GUARDS, FULL_GUARDS,
};
pub use run::{
    full_car_objective, simulate_full_car, FullCarRun, FullCarSummary, MAX_FULL_CAR_SAMPLES,
};
pub use sample::FullCarSample;
pub use vehicle::{Corner, FullCarVehicle};
