//! A run on an MR damper: where the damper fits, and its solve, whose samples carry the
//! damper's force on the body and its command as the device's ON weight.

use super::execute::summarise_solve;
use super::modes::ModeRecord;
use super::sample::DrivenState;
use super::spec::SimulationConfig;
use super::summary::RunSummary;
use crate::error::{QvmError, Result};
use crate::model::laws::RunLaw;
use crate::model::{Actuator, Mode, MrDamper, MrQuarterCar, QuarterCar, State, SystemKind};
use crate::ode::{self, OdeSystem};
use crate::road::RoadInput;
use nalgebra::SVector;

/// Refuses an MR damper where it does not fit: it replaces the passive damper or the
/// semi-active device, and takes a law's force through its inverse model.
pub(super) fn check_applies(config: &SimulationConfig) -> Result<()> {
    let Some(mr) = config.hardware.mr_damper else {
        return Ok(());
    };
    let refuse = |field: &str, reason: String| {
        Err(QvmError::Inconsistent {
            field: field.into(),
            reason,
        })
    };
    match config.system {
        SystemKind::Passive | SystemKind::PassiveLinear => {}
        SystemKind::SemiActive => {
            if mr.voltage.is_some() {
                return refuse(
                    "mr_voltage",
                    format!(
                        "is the fixed command of a passive run; on the semi-active system the {} law commands the damper",
                        config.law.info.name
                    ),
                );
            }
            let law = config.control_law()?;
            if crate::model::ControlLaw::on_off(&law).is_some()
                && crate::model::ControlLaw::switches_on_acceleration(&law)
            {
                return refuse(
                    "mr_damper",
                    format!(
                        "switches its voltage on an on-off law; the {} law switches on the body's acceleration, which the voltage moves through its filter, so it would slide on its surface with a command the MR damper does not derive: give a law that switches on velocities or asks for a force ({})",
                        config.law.info.name,
                        fitting_laws(config).join(", ")
                    ),
                );
            }
        }
        other => {
            return refuse(
                "mr_damper",
                format!("is a semi-active device; {other} has an actuator: give system passive or semi-active"),
            )
        }
    }
    let a = &config.actuator;
    let ideal = Actuator::default();
    let given = [
        ("damper_table", config.hardware.damper.is_some()),
        (
            crate::model::DamperBand::FIELD,
            config.hardware.damper_band.is_some(),
        ),
        ("c_min", config.damper.c_min.is_some()),
        ("c_max", config.damper.c_max.is_some()),
        ("lag", a.lag != ideal.lag),
        ("force_limit", a.force_limit != ideal.force_limit),
        ("low_damping", a.low_damping.is_some()),
    ];
    if let Some((field, _)) = given.iter().find(|g| g.1) {
        return refuse(
            field,
            format!("does not apply with an MR damper: the damper replaces the damper and the variable damper, and its command follows its own filter (mr_damper.lag_rate); leave {field} out"),
        );
    }
    Ok(())
}

/// A comparison's run of one system keeps the MR damper where it fits, as a damper table: the
/// passive systems at its fixed voltage, the semi-active one under its law; an actuator
/// system runs its actuator.
pub(super) fn keep_where_it_fits(config: &mut SimulationConfig) {
    let Some(mr) = config.hardware.mr_damper.as_mut() else {
        return;
    };
    match config.system {
        SystemKind::Passive | SystemKind::PassiveLinear => {}
        SystemKind::SemiActive => mr.voltage = None,
        _ => config.hardware.mr_damper = None,
    }
}

/// The semi-active laws an MR damper takes (a force, or an on-off switch on velocities), by
/// name.
fn fitting_laws(config: &SimulationConfig) -> Vec<&'static str> {
    let context = crate::model::laws::LawContext {
        vehicle: config.vehicle,
        alpha: config.alpha,
    };
    crate::model::laws::LAWS
        .iter()
        .filter(|l| l.systems.contains(&SystemKind::SemiActive))
        .filter(|l| {
            let defaults: Vec<f64> = l.parameters.iter().map(|p| p.default).collect();
            (l.build)(&defaults, &context)
                .is_ok_and(|law| !crate::model::ControlLaw::switches_on_acceleration(&law))
        })
        .map(|l| l.name)
        .collect()
}

/// The output of a seven-state run as driven states to `out`.
struct Driven<'a, 'c, 'r, O> {
    car: &'a MrQuarterCar<'c, 'r, RoadInput, RunLaw>,
    out: &'a mut O,
}

impl<O: ode::Output<6, Mode>> ode::Output<7, Mode> for Driven<'_, '_, '_, O> {
    #[inline]
    fn sample(&mut self, t: f64, y: &SVector<f64, 7>, mode: Mode) -> bool {
        // The filter keeps u in the range; its interpolant may round a hair outside.
        let on = (y[4] / self.car.damper.max_voltage).clamp(0.0, 1.0);
        let f = self.car.device_force(y);
        let driven = DrivenState::from([y[0], y[1], y[2], y[3], f, on]);
        self.out.sample(t, &driven, mode)
    }
}

/// Solve `config`'s run on `mr` (the car `car` with an actuator producing its force) from
/// `start`'s state, road height and breakpoints, handing driven states to `out`.
pub(super) fn solve<O: ode::Output<6, Mode>>(
    config: &SimulationConfig,
    car: &QuarterCar<'_, RoadInput, RunLaw>,
    mr: MrDamper,
    (x0, h0, breakpoints): (State, f64, &[f64]),
    out: &mut O,
) -> Result<(RunSummary, ModeRecord)> {
    let system = MrQuarterCar {
        car,
        damper: mr,
        passive: !config.system.uses_gains(),
    };
    let y0 = system.initial_state(&x0, h0);
    let start = system.initial_mode(0.0, &y0);
    let report = ode::solve_to(
        &system,
        &ode::Problem::new(0.0, config.t_end, y0, config.dt_out).breakpoints(breakpoints),
        &config.solver,
        &mut Driven { car: &system, out },
    )?;
    Ok(summarise_solve(&report, start))
}
