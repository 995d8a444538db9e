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
mod states;
mod tuning;
mod vehicle;

pub use comfort::{half_car_ride, seat_comfort, HalfCarRide, SeatComfort, PITCH_FACTOR};
pub use config::{AxleSetup, HalfCarConfig};
pub use linear::{
    half_car_frequency_response, half_car_linear_model, half_car_linearisation, HalfCarResponse,
};
pub use model::{AxleGuard, HalfCar, HalfMode, HalfState, AXLE_GUARDS};
pub(crate) use run::corner_summaries;
pub use run::{simulate_half_car, AxleSummary, HalfCarRun, HalfCarSummary, MAX_HALF_CAR_SAMPLES};
pub(crate) use sample::corner_sample;
pub use sample::HalfCarSample;
pub use setup::{own_param_field, AxleSettings, Unit, OWN_PARAM_FIELD};
pub use states::{simulate_half_car_states, HalfCarRecord, HalfCarStates};
pub use tuning::half_car_objective;
pub use vehicle::{Axle, HalfCarVehicle};
