//! Running a model: the run specification, per-sample outputs, statistics, derived signals and
//! the objective.

mod damper_band;
mod execute;
mod lanes;
mod modes;
mod mr;
mod range;
mod sample;
mod simulate;
mod spec;
mod state_rows;
mod states;
pub(crate) mod summary;

pub use lanes::{lane_width, objectives, runs_in_lanes};
pub use modes::ModeRecord;
pub use range::RangeExit;
pub use sample::Sample;
pub use simulate::{objective, simulate, simulate_observed, simulate_with, Simulation, GRAVITY};
pub use spec::SimulationConfig;
pub use states::{simulate_states, StateRun};
pub use summary::{ActuatorReport, Airborne, ContactLoss, RunSummary, StopContacts, StopReport};
