//! The quarter-vehicle model in the paper's four forms.
//!
//! State `x = [z_s, z_u, ż_s, ż_u]` measured from static equilibrium (Eq. 20). Every element
//! force is a *dynamic* force that acts with a minus sign on the body and a plus sign on the
//! wheel, like `F_s` in Eq. (10):
//!
//! ```text
//! m_s z̈_s = -F_s + D            m_u z̈_u = F_s - D - F_t
//! ```
//!
//! where `D` is the force of the damper or actuator **on the body** (the wheel receives `-D`):
//!
//! | system | spring `F_s`, tire `F_t` | device force on the body `D` |
//! |---|---|---|
//! | passive linear (Eq. 10/21) | `k_s d`, `k_t δ` | `-c_sh v` |
//! | passive non-linear (Eq. 15) | Eq. 13, Eq. 12 | `-F_sh = -(c_sh1 v + c_sh2 v^2 sign v)` |
//! | active (Eq. 16-18) | Eq. 13, Eq. 12 | `F_a = -b_s ż_s + b_u ż_u` |
//! | semi-active on-off skyhook (Eq. 19/22) | Eq. 13, Eq. 12 | `F_a` if `F_a F_sh <= 0` (ON), else `-F_sh` (OFF) |
//!
//! with `d = z_s - z_u`, `v = ż_s - ż_u`, `δ = z_u - z_r`.
//!
//! **The sign of `F_a`.** The paper prints `m_s z̈_s = -F_s - F_a` (Eq. 18 and 22). Taken
//! literally that feeds `+b_s ż_s` back to the body, which is negative damping: at the paper's
//! own optimum (`b_s = 841`, `b_u = 2512`) the linearised system has an eigenvalue with real part
//! about +33 1/s and blows up. Here `F_a` acts `+F_a` on the body, so the body receives the
//! skyhook force `-b_s ż_s` of Fig. 3, the system is stable, and the paper's switching rule
//! `F_a F_sh <= 0` becomes exactly "a damper can produce this force" (`D v <= 0`). The printed
//! sign stays available as [`SystemKind::ActivePrintedSign`] to show the instability.
//!
//! **Sliding.** The semi-active right-hand side jumps on the surface `F_a v = 0`. Crossings are
//! located and restarted (see [`crate::ode`]). On `v = 0` both vector fields can push the state
//! onto the surface; the device then locks the suspension and the force is Filippov's equivalent
//! control `D_eq = F_s - F_t m_s / (m_s + m_u)` (both masses share one acceleration), which lies
//! between the OFF force (0 at `v = 0`) and the ON force `F_a` for as long as sliding lasts. The
//! ON weight `λ = (D_eq - D_off)/(D_on - D_off)` is reported as `device_on`.
//!
//! ## The parts
//! A system is element laws ([`Elements`]: spring, damper, tire) plus a [`Device`] between body
//! and wheel. A device that is controlled follows a [`ControlLaw`] (the paper's [`Skyhook`]),
//! through an [`Actuator`]'s limit, lag and sampling; a dissipative semi-active device switches
//! by the paper's on-off rule ([`switching`]). [`QuarterCar`] assembles them on a road.
//! [`SystemKind`] names the paper's four systems as such assemblies.

mod actuator;
mod control;
mod damper;
mod damper_band;
mod device;
mod device_states;
mod elements;
mod end_stop;
mod hardware;
mod lagged;
pub(crate) mod lane_law;
pub mod laws;
mod linear;
mod mr_damper;
mod mr_quarter_car;
mod pchip;
mod plant;
mod quarter_car;
mod skyhook;
pub mod switching;
mod system;
mod tire_contact;

pub use actuator::Actuator;
pub use control::{ControlLaw, LawParameter, LinearFeedback, Measured, SlidingForce};
pub use damper::{DamperRange, DamperSetting};
pub use damper_band::DamperBand;
pub use device::{equivalent_force, on_weight, Device, DeviceState, Forces};
pub use device_states::DeviceStates;
pub use elements::{ElementForm, Elements};
pub use end_stop::{EndStop, EndStops, StopContact};
pub use hardware::{ElementTable, Hardware, TableKind};
pub use lagged::{LagState, LaggedQuarterCar};
pub use lane_law::{LaneForce, LaneFormula, Measures};
pub use mr_damper::{BoucWen, MrDamper, MrModel, MrState, TanhModel};
pub use mr_quarter_car::{MrCarState, MrQuarterCar};
pub use pchip::{Pchip, PchipError};
pub use plant::Plant;
pub(crate) use quarter_car::Coupling;
pub(crate) use quarter_car::QuarterCarLanes;
pub use quarter_car::{Guard, Mode, QuarterCar, State};
pub use skyhook::{Gains, Skyhook, SKYHOOK_PARAMETERS};
pub use system::SystemKind;
pub use tire_contact::TireContact;
