//! `qvm-cli optimize --model half-car` (any model of several corners): Hooke-Jeeves on every
//! corner's law parameters at once (the skyhook's gains by default) from Table 2's starts at
//! every corner.

use super::optimize::{print_rows, progress, starts_or_table2, tuning_error, OptimizeArgs};
use crate::args::usage;
use crate::CliError;
use qvm_core::model::laws::{LawInfo, LawSpec};
use qvm_core::optimize::Bounds;
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::vehicle_model::{tune, ModelSpec};
use qvm_core::SystemKind;

pub fn run(a: &OptimizeArgs, system: SystemKind, info: &'static LawInfo) -> Result<(), CliError> {
    let (road, speed) = a
        .model
        .road(&a.road, &DOUBLE_BUMP, Iso8608::default_road())?;
    let model = a.model.build(
        &a.vehicle,
        ModelSpec {
            system,
            law: a.law.as_deref(),
            c_min: a.damper.c_min,
            c_max: a.damper.c_max,
            road,
            speed,
            t_end: a.t_end,
            solver: a.solver.options(),
            alpha: a.gain_box.alpha(),
            hardware: a.hardware.hardware(&a.vehicle)?,
            ..Default::default()
        },
    )?;
    a.vehicle.check_read(&model.vehicle_reads())?;
    // Each corner's box (the skyhook's from --bs-max and --bu-max), front first.
    let corner = a.gain_box.bounds_for(info)?;
    let n = model.corners().len().max(1);
    let bounds =
        Bounds::new(corner.lower().repeat(n), corner.upper().repeat(n)).map_err(|e| usage(&e))?;
    let names = model.parameter_names();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let starts = starts_or_table2(
        &a.start,
        &bounds,
        &names,
        "a start gives every corner's values",
    )?;
    let opts = a.search_options();
    let bar = crate::progress::bar(starts.len() as u64, "starts");
    let mut observer = progress(&bar, &names);
    let rows = tune(&*model, &starts, &bounds, &opts, Some(&mut observer))
        .map_err(|e| tuning_error(&e, LawSpec::with_defaults(info).has_gains()))?;
    bar.finish_and_clear();
    print_rows(&names, &rows, a.history)
}
