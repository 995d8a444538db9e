//! `qvm-cli comfort`: ISO 2631-1 ride comfort and road holding of each system.

use crate::args::{usage, LawArgs, RoadArg, RoadArgs, SolverArgs, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::progress::TimeProgress;
use crate::CliError;
use clap::Args;
use qvm_core::analysis::comfort::{ride_comparison_observed, Weighting, RIDE_SYSTEMS};
use qvm_core::road::Iso8608;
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
}

pub fn run(a: ComfortArgs) -> Result<(), CliError> {
    let road = a.road.road(RoadArg::Iso8608, Iso8608::default_road())?;
    let (choice, system) = a.law.choice_for_comparison()?;
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
        gains: choice.gains,
        law: choice.law,
        damper: choice.damper,
        t_end: SimulationConfig::end_time(&road, a.t_end),
        road,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    a.weighting
        .check_rate(1.0 / config.dt_out)
        .map_err(|e| usage(&e))?;
    // Inputs are valid from here on: what fails now is a run.
    let mut progress = TimeProgress::new(RIDE_SYSTEMS.len() as f64 * config.t_end, "simulated");
    let t_end = config.t_end;
    let rows = ride_comparison_observed(&config, a.weighting, &mut |i, t| {
        progress.at(i as f64 * t_end + t)
    })
    .map_err(|e| CliError::Runtime(e.to_string()))?;
    progress.finish();
    let mut out = CsvOut::stdout();
    // With --law, a column says which law each system ran (the paper's skyhook where the law
    // does not run).
    let law_column = a.law.law.is_some();
    let mut header = vec!["system"];
    if law_column {
        header.push("law");
    }
    header.extend([
        "a_w_m_s2",
        "vdv_m_s1_75",
        "mtvv_m_s2",
        "crest_factor",
        "comfort_band",
        "rms_dynamic_tire_load_N",
        "dynamic_load_ratio",
        "max_suspension_travel_m",
    ]);
    out.header(&header)?;
    for (system, m) in rows {
        let mut cells = vec![system.name().to_string()];
        if law_column {
            let cfg = config.for_system(system);
            cells.push(if system.uses_gains() {
                cfg.law.info.name.to_string()
            } else {
                String::new()
            });
        }
        cells.extend([
            fmt_f64(m.comfort.a_w),
            fmt_f64(m.comfort.vdv),
            fmt_f64(m.comfort.mtvv),
            fmt_f64(m.comfort.crest_factor),
            m.comfort.band.to_string(),
            fmt_f64(m.rms_dynamic_tire_load),
            fmt_f64(m.dynamic_load_ratio),
            fmt_f64(m.max_suspension_travel),
        ]);
        out.row(&cells)?;
    }
    out.finish()
}
