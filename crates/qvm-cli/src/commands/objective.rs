//! `qvm-cli objective`: one evaluation of the paper's objective (Eq. 24).

use crate::args::{usage, GainArgs, SolverArgs, SystemArg, VehicleArgs};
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
    gains: GainArgs,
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
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
        gains: a.gains.gains_for(system)?,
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
    out.header(&["system", "bs", "bu", "alpha", "f"])?;
    out.row(&[
        system.name().to_string(),
        fmt_f64(config.gains.bs),
        fmt_f64(config.gains.bu),
        fmt_f64(config.alpha),
        fmt_f64(summary.objective),
    ])?;
    out.finish()
}
