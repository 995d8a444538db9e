//! `qvm-cli objective`: one evaluation of the paper's objective (Eq. 24).

use crate::args::{usage, LawArgs, SolverArgs, SystemArg, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::{objective, SimulationConfig, SystemKind};

#[derive(Debug, Args)]
pub struct ObjectiveArgs {
    /// Suspension system.
    #[arg(long, value_enum)]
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
}

pub fn run(a: ObjectiveArgs) -> Result<(), CliError> {
    let system: SystemKind = a.system.into();
    let choice = a.law.choice_for(system)?;
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
        gains: choice.gains,
        law: choice.law,
        damper: choice.damper,
        solver: a.solver.options(),
        alpha: a.alpha,
        ..Default::default()
    };
    let summary = objective(&config).map_err(|e| usage(&e))?;
    if !summary.status.is_success() {
        return Err(CliError::Runtime(
            config.solver.explain(&summary.status, 0.0),
        ));
    }
    let mut out = CsvOut::stdout();
    if config.law.is_skyhook() {
        out.header(&["system", "bs", "bu", "alpha", "f"])?;
        out.row(&[
            system.name().to_string(),
            fmt_f64(config.gains.bs),
            fmt_f64(config.gains.bu),
            fmt_f64(config.alpha),
            fmt_f64(summary.objective),
        ])?;
        return out.finish();
    }
    // Another law: its name and parameters instead of the skyhook's gains.
    let params = config.law.info.parameters;
    let mut header = vec!["system", "law"];
    header.extend(params.iter().map(|p| p.name));
    header.extend(["alpha", "f"]);
    out.header(&header)?;
    let mut row = vec![system.name().to_string(), config.law.info.name.to_string()];
    row.extend(config.law.values.iter().map(|v| fmt_f64(*v)));
    row.extend([fmt_f64(config.alpha), fmt_f64(summary.objective)]);
    out.row(&row)?;
    out.finish()
}
