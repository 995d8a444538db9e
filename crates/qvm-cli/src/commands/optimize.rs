//! `qvm-cli optimize`: Hooke-Jeeves on the skyhook gains from Table 2's starts (or given ones).

use crate::args::{
    parse_pair, usage, ControlledArg, GainBoxArgs, RoadArg, RoadArgs, SolverArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::optimize::{HookeJeevesOptions, Iteration};
use qvm_core::paper::{optimize_gains, table2_starts_in, ObjectiveKind};
use qvm_core::road::Iso8608;
use qvm_core::SimulationConfig;

#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The controlled system.
    #[arg(long, value_enum, default_value_t = ControlledArg::Active)]
    system: ControlledArg,
    /// A start point BS,BU (repeatable); the three Table 2 starts by default.
    #[arg(long, value_name = "BS,BU", value_parser = parse_pair, allow_hyphen_values = true)]
    start: Vec<[f64; 2]>,
    #[command(flatten)]
    gain_box: GainBoxArgs,
    /// Stop when the improvement between successive base points is below this.
    #[arg(long, default_value_t = HookeJeevesOptions::default().f_tol, allow_negative_numbers = true)]
    f_tol: f64,
    /// Step shrink factor.
    #[arg(long, default_value_t = HookeJeevesOptions::default().shrink, allow_negative_numbers = true)]
    shrink: f64,
    /// One row per iteration (start, iteration, bs, bu, f) instead of one per start.
    #[arg(long)]
    history: bool,
    /// bump: the paper's objective on the double bump; weighted: ISO 2631-1 Wk comfort with a
    /// road-holding penalty, on an ISO 8608 road by default (class C, 15 m/s, 200 m, seed 1).
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Bump)]
    objective: ObjectiveArg,
    #[command(flatten)]
    road: RoadArgs,
    /// End time, s (default 4, or the time to drive a profile road).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

/// What `optimize` minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ObjectiveArg {
    /// The paper's objective (Eq. 24): mean of (z̈_s/g)^2 + α (z̈_u/g)^2.
    Bump,
    /// ISO 2631-1 weighted RMS body acceleration a_w plus a dynamic-tire-load penalty.
    Weighted,
}

pub fn run(a: OptimizeArgs) -> Result<(), CliError> {
    let kind = match a.objective {
        ObjectiveArg::Bump => ObjectiveKind::Bump,
        ObjectiveArg::Weighted => ObjectiveKind::Weighted,
    };
    // The objective's own road unless another is named; ISO flags apply over it.
    let (default_road, iso_base) = match kind.default_iso_road() {
        Some(iso) => (RoadArg::Iso8608, iso),
        None => (RoadArg::DoubleBump, Iso8608::default_road()),
    };
    let road = a.road.road(default_road, iso_base)?;
    let config = SimulationConfig {
        system: a.system.into(),
        vehicle: a.vehicle.vehicle()?,
        solver: a.solver.options(),
        alpha: a.gain_box.alpha,
        t_end: SimulationConfig::end_time(&road, a.t_end),
        road,
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let bounds = a.gain_box.bounds()?;
    let starts = if a.start.is_empty() {
        table2_starts_in(&bounds)
    } else {
        a.start.clone()
    };
    let opts = HookeJeevesOptions {
        f_tol: a.f_tol,
        shrink: a.shrink,
        record_history: a.history,
        ..Default::default()
    };
    let bar = crate::progress::bar(starts.len() as u64, "starts");
    let mut observer = |i: usize, it: &Iteration| {
        bar.set_position(i as u64);
        bar.set_message(format!(
            "iteration {} bs={:.1} bu={:.1} f={:.6}",
            it.iteration, it.x[0], it.x[1], it.f
        ));
    };
    let rows = optimize_gains(&config, kind, &starts, &bounds, &opts, Some(&mut observer))
        .map_err(|e| match usage(&e) {
            // The box comes from --bs-max and --bu-max: name them too.
            CliError::Usage(m) if e.field() == "start" => {
                CliError::Usage(format!("{m} (the box of --bs-max and --bu-max)"))
            }
            other => other,
        })?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    if a.history {
        out.header(&["start", "iteration", "bs", "bu", "f"])?;
        for (i, row) in rows.iter().enumerate() {
            for it in &row.result.history {
                out.row(&[
                    (i + 1).to_string(),
                    it.iteration.to_string(),
                    fmt_f64(it.x[0]),
                    fmt_f64(it.x[1]),
                    fmt_f64(it.f),
                ])?;
            }
        }
    } else {
        out.header(&[
            "start_bs",
            "start_bu",
            "bs",
            "bu",
            "f",
            "iterations",
            "evaluations",
            "stop_reason",
        ])?;
        for row in &rows {
            let r = &row.result;
            out.row(&[
                fmt_f64(row.start[0]),
                fmt_f64(row.start[1]),
                fmt_f64(r.x[0]),
                fmt_f64(r.x[1]),
                fmt_f64(r.f),
                r.iterations.to_string(),
                r.evaluations.to_string(),
                r.stop.name().to_string(),
            ])?;
        }
    }
    out.finish()?;
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| !r.result.f.is_finite())
        .map(|r| format!("{},{}", r.start[0], r.start[1]))
        .collect();
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::Runtime(format!(
            "no simulation succeeded from start(s) {}",
            failed.join(" ")
        )))
    }
}
