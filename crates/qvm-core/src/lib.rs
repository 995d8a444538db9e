//! # qvm-core
//!
//! Quarter-vehicle suspension models after Lajqi & Pehan ("Designs and Optimizations of Active
//! and Semi-Active Non-linear Suspension Systems for a Terrain Vehicle"), an adaptive
//! Dormand-Prince 5(4) solver that handles the semi-active switching surface soundly, and the
//! Hooke-Jeeves optimisation of the skyhook gains.
//!
//! ## The model
//! State `x = [z_s, z_u, ż_s, ż_u]` (Eq. 20), from static equilibrium:
//!
//! ```text
//! m_s z̈_s = -F_s + D,        m_u z̈_u = F_s - D - F_t
//! F_s = k_s1 d + k_s2 d^3                      (Eq. 13),  d = z_s - z_u
//! F_t = k_t1 δ + k_t2 δ^2 - k_t3 δ^3           (Eq. 12),  δ = z_u - z_r
//! F_sh = c_sh1 v + c_sh2 v^2 sign(v)           (Eq. 14),  v = ż_s - ż_u
//! F_a = -b_s ż_s + b_u ż_u                     (Eq. 16)
//! ```
//!
//! with `D = -F_sh` (passive, Eq. 15), `D = F_a` (active, Eq. 18 with the sign corrected, see
//! [`model`]), and for the semi-active on-off skyhook (Eq. 19) `D = F_a` when `F_a F_sh <= 0`
//! (ON), `D = -F_sh` otherwise (OFF), with Filippov sliding on `ż_s = ż_u`. The passive linear
//! model (Eq. 10/21) uses `k_s d`, `c_sh v`, `k_t δ`. Contact force `F_z = g (m_s + m_u) - F_t`
//! (Eq. 26 with the sign docs/model.md explains).
//!
//! ## Quick start
//! ```
//! use qvm_core::{simulate, SimulationConfig, SystemKind};
//! let run = simulate(&SimulationConfig { system: SystemKind::SemiActive, ..Default::default() }).unwrap();
//! assert!(run.summary.status.is_success());
//! assert!(run.summary.slides >= 1);
//! ```

pub mod analysis;
pub mod batch;
pub mod error;
pub mod full_car;
pub mod half_car;
pub mod lq;
pub mod model;
pub mod ode;
pub mod optimize;
pub mod paper;
pub mod parallel;
pub mod registry;
pub mod road;
pub mod run;
pub mod sweep;
pub mod vehicle_model;

pub mod vehicle;

pub use error::{QvmError, Result};
pub use model::{Actuator, DeviceState, Gains, Mode, SystemKind, TireContact};
pub use ode::{SolverOptions, SolverStatus, StepController};
pub use road::RoadInput;
pub use run::{
    objective, objectives, simulate, simulate_states, simulate_with, ActuatorReport, ModeRecord,
    RunSummary, Sample, Simulation, SimulationConfig, StateRun,
};
pub use vehicle::Vehicle;
