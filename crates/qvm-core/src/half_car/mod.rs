//! The half car: bounce and pitch of a body on two axles, the rear wheel meeting the road a
//! wheelbase after the front (docs/half-car.md).
//!
//! Each axle is a quarter car's wheel, elements, device and law ([`crate::model::QuarterCar`]),
//! so every device and law of the quarter car runs on either axle; the body couples them.

mod comfort;
mod config;
mod linear;
mod model;
mod run;
mod sample;
mod setup;
mod vehicle;

pub use comfort::{seat_comfort, SeatComfort, PITCH_FACTOR};
pub use config::{AxleSetup, HalfCarConfig};
pub use linear::{half_car_frequency_response, half_car_linearisation, HalfCarResponse};
pub use model::{AxleGuard, HalfCar, HalfMode, HalfState, AXLE_GUARDS};
pub use run::{simulate_half_car, AxleSummary, HalfCarRun, HalfCarSummary};
pub use sample::HalfCarSample;
pub use setup::AxleSettings;
pub use vehicle::{Axle, HalfCarVehicle};
