//! `qvm-cli landscape`: the objective over a regular grid of the gain box, in parallel.

use crate::args::{
    usage, ControlledArg, GainBoxArgs, HardwareArgs, ModelArgs, SolverArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::vehicle_model::ModelSpec;

#[derive(Debug, Args)]
pub struct LandscapeArgs {
    /// The controlled system.
    #[arg(long, value_enum, default_value_t = ControlledArg::default())]
    system: ControlledArg,
    /// Number of b_s values from 0 to --bs-max.
    #[arg(long, default_value_t = qvm_core::paper::LANDSCAPE_GRID[0])]
    bs_steps: usize,
    /// Number of b_u values from 0 to --bu-max.
    #[arg(long, default_value_t = qvm_core::paper::LANDSCAPE_GRID[1])]
    bu_steps: usize,
    #[command(flatten)]
    gain_box: GainBoxArgs,
    /// Worker threads (all cores by default).
    #[arg(long)]
    threads: Option<usize>,
    /// SIMD lanes for the quarter car's runs of the passive damper, the actuator with the
    /// skyhook, groundhook, hybrid or LQR law, or the paper's on-off damper (no lag): auto (the
    /// widest the CPU has), 1 (each run alone), 4 or 8. Every width gives the same bits.
    /// [default: auto]
    #[arg(long, value_parser = crate::args::parse_lanes)]
    lanes: Option<qvm_core::ode::LaneWidth>,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    hardware: HardwareArgs,
    /// The model: a model of several corners takes the gains at every corner, its objective
    /// the mean of its corners' (docs/half-car.md).
    #[command(flatten)]
    model: ModelArgs,
}

/// `steps` values from `lower` to `upper`, both included.
fn linspace(lower: f64, upper: f64, steps: usize) -> Vec<f64> {
    (0..steps)
        .map(|i| lower + (upper - lower) * i as f64 / (steps - 1) as f64)
        .collect()
}

pub fn run(mut a: LandscapeArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let hardware = a.hardware.hardware(&a.vehicle)?;
    HardwareArgs::refuse_band(&hardware, "landscape")?;
    let model = a.model.build(
        &a.vehicle,
        ModelSpec {
            system: a.system.into(),
            solver: a.solver.options(),
            alpha: a.gain_box.alpha(),
            hardware,
            ..Default::default()
        },
    )?;
    a.vehicle.check_read(&model.vehicle_reads())?;
    for (flag, n) in [("--bs-steps", a.bs_steps), ("--bu-steps", a.bu_steps)] {
        if n < 2 {
            return Err(CliError::Usage(format!(
                "invalid {flag} = {n}: need at least 2 grid values"
            )));
        }
    }
    if a.threads == Some(0) {
        return Err(CliError::Usage(
            "invalid --threads = 0: need at least 1".into(),
        ));
    }
    qvm_core::batch::check_grid_size(a.bs_steps, a.bu_steps).map_err(|e| match e {
        qvm_core::QvmError::Inconsistent { reason, .. } => {
            CliError::Usage(format!("invalid --bs-steps/--bu-steps: {reason}"))
        }
        other => usage(&other),
    })?;
    let lanes =
        qvm_core::run::lane_width(a.lanes, || model.runs_in_lanes()).map_err(|e| usage(&e))?;
    let bounds = a.gain_box.bounds()?;
    let bs = linspace(bounds.lower()[0], bounds.upper()[0], a.bs_steps);
    let bu = linspace(bounds.lower()[1], bounds.upper()[1], a.bu_steps);
    let bar = crate::progress::bar((bs.len() * bu.len()) as u64, "grid points");
    let grid =
        qvm_core::batch::objective_grid_observed(&*model, &bs, &bu, a.threads, lanes, &|| {
            bar.inc(1)
        })
        .map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    out.header(&["bs", "bu", "f"])?;
    for (i, b_s) in bs.iter().enumerate() {
        for (j, b_u) in bu.iter().enumerate() {
            out.row(&[fmt_f64(*b_s), fmt_f64(*b_u), fmt_f64(grid.at(i, j))])?;
        }
    }
    out.finish()?;
    if grid.failures > 0 {
        return Err(CliError::Runtime(format!(
            "{} grid point(s) failed to simulate; their f is NaN",
            grid.failures
        )));
    }
    Ok(())
}
