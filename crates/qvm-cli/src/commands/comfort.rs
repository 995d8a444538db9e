//! `qvm-cli comfort`: ISO 2631-1 ride comfort and road holding of each system.

use crate::args::{
    usage, HardwareArgs, LawArgs, ModelArgs, RoadArgs, SeatArgs, SolverArgs, TrackArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::progress::TimeProgress;
use crate::CliError;
use clap::Args;
use qvm_core::analysis::comfort::{Weighting, RIDE_SYSTEMS};
use qvm_core::road::Iso8608;
use qvm_core::road::ISO8608;
use qvm_core::vehicle_model::ride::{ride_columns, ride_comparison, RideValue};
use qvm_core::vehicle_model::ModelSpec;
use qvm_core::SimulationConfig;

#[derive(Debug, Args)]
pub struct ComfortArgs {
    #[command(flatten)]
    law: LawArgs,
    #[command(flatten)]
    road: RoadArgs,
    /// End time, s (default: the time to drive the road).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    /// Output interval, s (at most 4 ms for the 100 Hz band limit of Wk).
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_DT_OUT, allow_negative_numbers = true)]
    dt_out: f64,
    /// ISO 2631-1 weighting of the body acceleration.
    #[arg(long, default_value_t = Weighting::default())]
    weighting: Weighting,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    hardware: HardwareArgs,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    seat: SeatArgs,
    #[command(flatten)]
    track: TrackArgs,
}

pub fn run(mut a: ComfortArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let (_, system) = a.law.choice_for_comparison()?;
    let (road, speed, road_right) =
        a.model
            .road_tracks(&a.road, &ISO8608, Iso8608::default_road())?;
    let model = a.model.build_compared(
        &a.vehicle,
        ModelSpec {
            t_end: a.t_end,
            road,
            speed,
            dt_out: a.dt_out,
            solver: a.solver.options(),
            seat: a.seat.seat,
            seat_y: a.seat.seat_y,
            track: a.track.track,
            track_offset: a.track.track_offset,
            coherence: a.track.coherence,
            road_right,
            hardware: a.hardware.hardware(&a.vehicle)?,
            ..a.law.spec(system)
        },
        &RIDE_SYSTEMS,
    )?;
    let axes = model.comfort_axes(a.weighting).map_err(|e| usage(&e))?;
    let t_end = model.wheel_roads().map_err(|e| usage(&e))?.1;
    let mut progress = TimeProgress::new(RIDE_SYSTEMS.len() as f64 * t_end, "simulated");
    // The comparison checks its inputs (the sampling rate for each axis's weighting) before it
    // runs; a run that fails is its system's row.
    let rows = ride_comparison(&*model, a.weighting, &mut |i, t| {
        progress.at(i as f64 * t_end + t)
    })
    .map_err(|e| usage(&e))?;
    progress.finish();
    let mut out = CsvOut::stdout();
    // A column says which law each system ran (the paper's skyhook where --law does not run),
    // with or without --law: one schema.
    let columns = ride_columns(&*model, &axes);
    let mut header = vec!["system", "law"];
    header.extend(columns.iter().map(String::as_str));
    header.push("status");
    out.header(&header)?;
    // A system whose run failed keeps its row, NaN with its status; the others are printed.
    let mut failed = Vec::new();
    for (system, ride) in rows {
        let mut laws: Vec<&str> = model
            .on_system(system)
            .laws()
            .into_iter()
            .flatten()
            .collect();
        laws.dedup();
        let mut cells = vec![system.name().to_string(), laws.join(", ")];
        for w in &ride.warnings {
            eprintln!("warning: {system}: {w}");
        }
        match ride.values {
            Ok(values) => {
                cells.extend(values.iter().map(|v| match v {
                    RideValue::Number(x) => fmt_f64(*x),
                    RideValue::Band(b) => b.to_string(),
                }));
                cells.push("success".into());
            }
            Err(why) => {
                cells.extend(columns.iter().map(|c| {
                    if c == "comfort_band" {
                        String::new()
                    } else {
                        fmt_f64(f64::NAN)
                    }
                }));
                cells.push(why.clone());
                failed.push(format!("{system}: {why}"));
            }
        }
        out.row(&cells)?;
    }
    out.finish()?;
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::Runtime(format!(
            "{} of {} systems failed (their status column says why): {}",
            failed.len(),
            RIDE_SYSTEMS.len(),
            failed.join("; ")
        )))
    }
}
