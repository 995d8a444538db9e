//! `qvm-cli objective`: one evaluation of the paper's objective (Eq. 24).

use crate::args::{
    parse_plant, usage, HardwareArgs, LawArgs, ModelArgs, SolverArgs, SystemArg, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::model::Plant;
use qvm_core::vehicle_model::ModelSpec;
use qvm_core::{objective, SimulationConfig, SystemKind};

#[derive(Debug, Args)]
pub struct ObjectiveArgs {
    /// Suspension system.
    #[arg(long, value_enum, default_value_t = SystemArg::default())]
    system: SystemArg,
    #[command(flatten)]
    law: LawArgs,
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_ALPHA, allow_negative_numbers = true)]
    alpha: f64,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    hardware: HardwareArgs,
    #[arg(long, value_parser = parse_plant, help = format!(
        "The plant: non-linear (Eq. 12-14) or linear (their tangent k_s1, c_sh1, k_t1) [default: {}]",
        Plant::default()))]
    plant: Option<Plant>,
    /// The model: a model of several corners has the mean of its corners' objectives (each
    /// takes --system and --law; the columns name each corner's parameters).
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(mut a: ObjectiveArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    if !a.model.is_quarter_car() {
        return of_model(&a);
    }
    let system: SystemKind = a.system.into();
    let choice = a.law.choice_for(system)?;
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
        law: choice.law,
        damper: choice.damper,
        solver: a.solver.options(),
        alpha: a.alpha,
        plant: a.plant.unwrap_or_default(),
        hardware: a.hardware.hardware(&a.vehicle)?,
        ..Default::default()
    };
    a.vehicle.check_read(&config.vehicle_fields())?;
    let summary = objective(&config).map_err(|e| usage(&e))?;
    if !summary.status.is_success() {
        return Err(CliError::Runtime(summary.explain(&config.solver)));
    }
    let mut out = CsvOut::stdout();
    if !system.uses_gains() {
        // A passive system has no law and no gains to print.
        out.header(&["system", "alpha", "f"])?;
        out.row(&[
            system.name().to_string(),
            fmt_f64(config.alpha),
            fmt_f64(summary.objective),
        ])?;
        return out.finish();
    }
    // The law's parameters, after its name where one was named, and the variable damper's
    // range where it runs on one (a measured band or an MR damper has no such range).
    let named = !config.law.is_default_law();
    let params = config.law.info.parameters;
    let range = config.damper_range();
    let mut header = vec!["system"];
    if named {
        header.push("law");
    }
    header.extend(params.iter().map(|p| p.name));
    if range.is_some() {
        header.extend(["c_min", "c_max"]);
    }
    header.extend(["alpha", "f"]);
    out.header(&header)?;
    let mut row = vec![system.name().to_string()];
    if named {
        row.push(config.law.info.name.to_string());
    }
    row.extend(config.law.values.iter().map(|v| fmt_f64(*v)));
    if let Some(r) = range {
        row.extend([fmt_f64(r.c_min), fmt_f64(r.c_max)]);
    }
    row.extend([fmt_f64(config.alpha), fmt_f64(summary.objective)]);
    out.row(&row)?;
    out.finish()
}

/// The objective of a model of several corners, each on `--system` and `--law`, with the
/// corners' parameters named after them.
fn of_model(a: &ObjectiveArgs) -> Result<(), CliError> {
    let system: SystemKind = a.system.into();
    let model = a.model.build(
        &a.vehicle,
        ModelSpec {
            solver: a.solver.options(),
            alpha: a.alpha,
            plant: a.plant.unwrap_or_default(),
            hardware: a.hardware.hardware(&a.vehicle)?,
            ..a.law.spec(system)
        },
    )?;
    a.vehicle.check_read(&model.vehicle_reads())?;
    let (f, status) = model.objective_at(&model.values()).map_err(|e| usage(&e))?;
    if !status.is_success() {
        return Err(CliError::Runtime(a.solver.options().explain(&status, 0.0)));
    }
    let names = model.parameter_names();
    let mut header = vec!["model", "system", "law"];
    header.extend(names.iter().map(String::as_str));
    header.extend(["alpha", "f"]);
    let mut out = CsvOut::stdout();
    out.header(&header)?;
    let law = model.laws().first().copied().flatten();
    let mut row = vec![
        model.name().to_string(),
        system.name().to_string(),
        law.unwrap_or(qvm_core::model::laws::DEFAULT_LAW.name)
            .to_string(),
    ];
    row.extend(model.values().iter().map(|v| fmt_f64(*v)));
    row.extend([fmt_f64(model.alpha()), fmt_f64(f)]);
    out.row(&row)?;
    out.finish()
}
