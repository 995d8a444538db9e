//! `qvm-cli comfort`: ISO 2631-1 ride comfort and road holding of each system.

use crate::args::{
    half_car_vehicle, usage, LawArgs, ModelSeatArgs, RoadArgs, SolverArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::progress::TimeProgress;
use crate::CliError;
use clap::Args;
use qvm_core::analysis::comfort::{
    comfort_band, ride_comparison_observed, Weighting, RIDE_SYSTEMS,
};
use qvm_core::half_car::{half_car_ride_comparison, Axle, HalfCarConfig};
use qvm_core::road::Iso8608;
use qvm_core::road::ISO8608;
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
    half: ModelSeatArgs,
}

pub fn run(a: ComfortArgs) -> Result<(), CliError> {
    if a.half.half_car()? {
        return half_car(&a);
    }
    let road = a.road.road(&ISO8608, Iso8608::default_road())?;
    let (choice, system) = a.law.choice_for_comparison()?;
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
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
    // A column says which law each system ran (the paper's skyhook where --law does not run),
    // with or without --law: one schema.
    let mut header = vec!["system", "law"];
    header.extend([
        "a_w_m_s2",
        "vdv_m_s1_75",
        "mtvv_m_s2",
        "crest_factor",
        "comfort_band",
        "rms_dynamic_tire_load_N",
        "dynamic_load_ratio",
        "max_suspension_travel_m",
        "status",
    ]);
    out.header(&header)?;
    // A system whose run failed keeps its row, NaN with its status; the others are printed.
    let mut failed = Vec::new();
    for (system, outcome) in rows {
        let mut cells = vec![system.name().to_string()];
        let cfg = config.for_system(system);
        cells.push(if system.uses_gains() {
            cfg.law.info.name.to_string()
        } else {
            String::new()
        });
        for w in &outcome.warnings {
            eprintln!("warning: {system}: {w}");
        }
        match outcome.metrics {
            Ok(m) => cells.extend([
                fmt_f64(m.comfort.a_w),
                fmt_f64(m.comfort.vdv),
                fmt_f64(m.comfort.mtvv),
                fmt_f64(m.comfort.crest_factor),
                m.comfort.band.to_string(),
                fmt_f64(m.rms_dynamic_tire_load),
                fmt_f64(m.dynamic_load_ratio),
                fmt_f64(m.max_suspension_travel),
                "success".into(),
            ]),
            Err(why) => {
                let nan = fmt_f64(f64::NAN);
                cells.extend([
                    nan.clone(),
                    nan.clone(),
                    nan.clone(),
                    nan.clone(),
                    String::new(),
                ]);
                cells.extend([nan.clone(), nan.clone(), nan, why.clone()]);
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

/// The half car's comfort at the seat and each axle's road holding, for each system.
fn half_car(a: &ComfortArgs) -> Result<(), CliError> {
    if a.weighting != Weighting::Wk {
        return Err(CliError::Usage(
            "--weighting applies to the quarter car; a half car's seat is weighted by ISO 2631-1's Wk (vertical) and We (pitch)".into(),
        ));
    }
    let (road, speed) = a.road.half_car_road(&ISO8608, Iso8608::default_road())?;
    let vehicle = half_car_vehicle(&a.vehicle)?;
    let (_, system) = a.law.choice_for_comparison()?;
    let [front, rear] = a.law.half_car_setups(system)?;
    let config = HalfCarConfig {
        vehicle,
        front,
        rear,
        t_end: a.t_end,
        road,
        speed,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        seat: a.half.seat(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    Weighting::Wk
        .check_rate(1.0 / config.dt_out)
        .map_err(|e| usage(&e))?;
    let bar = crate::progress::spinner("simulating the half cars");
    let rows = half_car_ride_comparison(&config).map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    let mut header: Vec<String> = [
        "system",
        "law",
        "a_w_vertical_m_s2",
        "a_w_pitch_rad_s2",
        "a_v_m_s2",
        "comfort_band",
    ]
    .map(String::from)
    .to_vec();
    for axle in Axle::BOTH {
        for c in [
            "rms_dynamic_tire_load_N",
            "dynamic_load_ratio",
            "max_suspension_travel_m",
        ] {
            header.push(format!("{}_{c}", axle.name()));
        }
    }
    out.header(&header.iter().map(String::as_str).collect::<Vec<_>>())?;
    for (system, ride) in rows {
        let law = if system.uses_gains() {
            config.front.for_system(system).law.info.name
        } else {
            ""
        };
        let mut cells = vec![
            system.name().to_string(),
            law.to_string(),
            fmt_f64(ride.seat.vertical.a_w),
            fmt_f64(ride.seat.pitch.a_w),
            fmt_f64(ride.seat.combined),
            comfort_band(ride.seat.combined).to_string(),
        ];
        for m in &ride.axles {
            cells.extend([
                fmt_f64(m.rms_dynamic_tire_load),
                fmt_f64(m.dynamic_load_ratio),
                fmt_f64(m.max_suspension_travel),
            ]);
        }
        out.row(&cells)?;
    }
    out.finish()
}
