//! `qvm-cli optimize --model half-car`: Hooke-Jeeves on both axles' law parameters at once (the
//! skyhook's four gains by default) from Table 2's starts on both axles.

use super::optimize::{print_rows, progress, starts_or_table2, tuning_error, OptimizeArgs};
use crate::args::{half_car_vehicle, usage};
use crate::CliError;
use qvm_core::half_car::{AxleSetup, HalfCarConfig};
use qvm_core::model::laws::{LawInfo, LawSpec};
use qvm_core::optimize::Bounds;
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::vehicle_model::tune;
use qvm_core::SystemKind;

/// The law both axles run, as `optimize` chose it.
pub struct HalfCarTuning {
    pub system: SystemKind,
    pub info: &'static LawInfo,
    pub law: LawSpec,
}

pub fn run(a: &OptimizeArgs, t: HalfCarTuning) -> Result<(), CliError> {
    let (road, speed) = a
        .road
        .half_car_road(&DOUBLE_BUMP, Iso8608::default_road())?;
    let vehicle = half_car_vehicle(&a.vehicle)?;
    let setup = AxleSetup {
        system: t.system,
        law: t.law,
        damper: a.damper.range_for(t.info, t.system)?,
        ..Default::default()
    };
    let config = HalfCarConfig {
        vehicle,
        front: setup.clone(),
        rear: setup,
        t_end: a.t_end,
        road,
        speed,
        solver: a.solver.options(),
        alpha: a.gain_box.alpha(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    // Each axle's box (the skyhook's from --bs-max and --bu-max), front first.
    let axle = a.gain_box.bounds_for(t.info)?;
    let bounds = Bounds::new(
        [axle.lower(), axle.lower()].concat(),
        [axle.upper(), axle.upper()].concat(),
    )
    .map_err(|e| usage(&e))?;
    let names = config.parameter_names();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let starts = starts_or_table2(
        &a.start,
        &bounds,
        &names,
        "a half car's start gives both axles' values",
    )?;
    let opts = a.search_options();
    let bar = crate::progress::bar(starts.len() as u64, "starts");
    let mut observer = progress(&bar, &names);
    let rows = tune(&config, &starts, &bounds, &opts, Some(&mut observer))
        .map_err(|e| tuning_error(&e, config.front.law.has_gains()))?;
    bar.finish_and_clear();
    print_rows(&names, &rows, a.history)
}
