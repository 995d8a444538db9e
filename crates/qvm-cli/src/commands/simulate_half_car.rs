//! `qvm-cli simulate --model half-car`: the half car of simulate's flags (its run and report
//! go through the door for vehicle models, as the quarter car's do).

use super::simulate::SimulateArgs;
use crate::args::{half_car_vehicle, usage};
use crate::CliError;
use qvm_core::half_car::{AxleSettings, HalfCarConfig};
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::SystemKind;

/// The half car of `a`: both axles take `--system`, `--law` and the device flags, the rear
/// `--rear-system` and `--rear-law` when given; each flag applies to every axle it can.
pub fn config(a: &SimulateArgs) -> Result<HalfCarConfig, CliError> {
    let (road, speed) = a
        .road
        .half_car_road(&DOUBLE_BUMP, Iso8608::default_road())?;
    let vehicle = half_car_vehicle(&a.vehicle)?;
    let given = a.law.given_values();
    let settings = AxleSettings {
        system: a.system.into(),
        law: a.law.law.as_deref(),
        rear_system: a.half.rear_system.map(SystemKind::from),
        rear_law: a.half.rear_law.as_deref(),
        params: &given,
        c_min: a.law.damper.c_min,
        c_max: a.law.damper.c_max,
        actuator: a.actuator(),
    };
    let [front, rear] = settings.setups().map_err(|e| usage(&e))?;
    let config = HalfCarConfig {
        vehicle,
        front,
        rear,
        t_end: a.t_end,
        road,
        speed,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        alpha: HalfCarConfig::default().alpha,
        tire_contact: a.tire_contact.contact(),
        seat: a.half.model_seat.seat(),
    }
    .validated()
    .map_err(|e| usage(&e))?;
    Ok(config)
}
