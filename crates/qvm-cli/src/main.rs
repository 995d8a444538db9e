//! `qvm-cli`: quarter-vehicle simulation, optimisation and comparison, CSV on stdout.
//!
//! Exit codes: 0 success (also when stdout closes early), 1 a run-time failure after writing what
//! was computed, 2 a usage or input error naming the flag or key.

mod args;
mod output;
mod report;

use args::{usage, ControlledArg, RoadArg, RoadArgs, SolverArgs, SystemArg, VehicleArgs};
use clap::{Args, Parser, Subcommand};
use output::{fmt_f64, CsvOut};
use qvm_core::optimize::{Bounds, HookeJeevesOptions, Iteration};
use qvm_core::paper::comparison::{compare, Statistic};
use qvm_core::paper::verification::sine_verification;
use qvm_core::paper::{optimize_gains, ObjectiveKind, TABLE2_STARTS};
use qvm_core::{objective, simulate_with, Gains, Sample, SimulationConfig, SystemKind};
use std::process::ExitCode;

/// Quarter-vehicle suspension simulator and optimiser (Lajqi & Pehan's terrain vehicle).
///
/// Every subcommand prints CSV on stdout; messages go to stderr.
#[derive(Debug, Parser)]
#[command(name = "qvm-cli", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Time series of one system on a road.
    Simulate(SimulateArgs),
    /// Hooke-Jeeves optimisation of the skyhook gains (b_s, b_u): the paper's Table 2.
    Optimize(OptimizeArgs),
    /// One evaluation of the objective f = (1/T) ∫ (z̈_s/g)^2 + α (z̈_u/g)^2 dt.
    Objective(ObjectiveArgs),
    /// Passive vs active vs semi-active per bump (the paper's section 6).
    Compare(CompareArgs),
    /// Passive linear model under 0.1 sin(2t) against the exact solution (section 3).
    Verify(VerifyArgs),
    /// The objective over a regular (b_s, b_u) grid of the Eq. 25 box, in parallel.
    Landscape(LandscapeArgs),
    /// ISO 2631-1 ride comfort and road holding of each system (an ISO 8608 road by default).
    Comfort(ComfortArgs),
    /// Frequency response from the road of a linear model, and its two modes (on stderr).
    Frequency(FrequencyArgs),
    /// A markdown report with SVG figures: passive, active and semi-active on the paper's
    /// bumps and on an ISO 8608 road (comfort, road holding, travel, actuator effort).
    Report(ReportArgs),
}

#[derive(Debug, Args)]
struct ReportArgs {
    /// The markdown file to write (figures go beside it).
    #[arg(long, default_value = "report.md")]
    out: std::path::PathBuf,
    #[command(flatten)]
    gains: GainArgs,
    /// The ISO 8608 road's settings (--road is ignored: the report uses both roads).
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

/// A linear system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum LinearArg {
    /// Passive linear (Eq. 21).
    PassiveLinear,
    /// The active law with the linear parts of the spring and tire.
    Active,
}

#[derive(Debug, Args)]
struct FrequencyArgs {
    /// The linear system.
    #[arg(long, value_enum, default_value_t = LinearArg::PassiveLinear)]
    system: LinearArg,
    #[command(flatten)]
    gains: GainArgs,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 50.0, allow_negative_numbers = true)]
    f_max: f64,
    /// Number of frequencies, logarithmically spaced.
    #[arg(long, default_value_t = 200)]
    points: usize,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

#[derive(Debug, Args)]
struct LandscapeArgs {
    /// The controlled system.
    #[arg(long, value_enum, default_value_t = ControlledArg::Active)]
    system: ControlledArg,
    /// Number of b_s values from 0 to --bs-max.
    #[arg(long, default_value_t = 101)]
    bs_steps: usize,
    /// Number of b_u values from 0 to --bu-max.
    #[arg(long, default_value_t = 57)]
    bu_steps: usize,
    #[command(flatten)]
    gain_box: GainBoxArgs,
    /// Worker threads (all cores by default).
    #[arg(long)]
    threads: Option<usize>,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

#[derive(Debug, Args)]
struct GainArgs {
    /// Body skyhook gain b_s, N s/m.
    #[arg(long, default_value_t = 841.0, allow_negative_numbers = true)]
    bs: f64,
    /// Wheel skyhook gain b_u, N s/m.
    #[arg(long, default_value_t = 2512.0, allow_negative_numbers = true)]
    bu: f64,
}

/// The objective weight and the box of Eq. 25 the gains live in.
#[derive(Debug, Args)]
struct GainBoxArgs {
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    alpha: f64,
    /// Upper bound of b_s, N s/m.
    #[arg(long, default_value_t = 5000.0, allow_negative_numbers = true)]
    bs_max: f64,
    /// Upper bound of b_u, N s/m.
    #[arg(long, default_value_t = 2800.0, allow_negative_numbers = true)]
    bu_max: f64,
}

#[derive(Debug, Args)]
struct SimulateArgs {
    /// Suspension system.
    #[arg(long, value_enum, default_value_t = SystemArg::Passive)]
    system: SystemArg,
    #[command(flatten)]
    gains: GainArgs,
    #[command(flatten)]
    road: RoadArgs,
    /// End time, s (default 4, or the time to drive a profile road).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    /// Output interval, s.
    #[arg(long, default_value_t = 1e-3, allow_negative_numbers = true)]
    dt_out: f64,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Print solver statistics on stderr.
    #[arg(long)]
    stats: bool,
    /// bilateral: the paper's tire, which can pull (F_z < 0 is reported); unilateral: the
    /// wheel leaves the road when F_z would turn negative and flies until it touches down.
    #[arg(long, value_enum, default_value_t = TireArg::Bilateral)]
    tire_contact: TireArg,
    /// Largest actuator (active) or ON-state (semi-active) force, N.
    #[arg(long, allow_negative_numbers = true)]
    force_limit: Option<f64>,
    /// The controller samples at this rate (Hz) and holds its command (zero-order hold).
    #[arg(long, allow_negative_numbers = true)]
    sample_rate: Option<f64>,
    /// Time constant of a first-order actuator lag, s.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    lag: f64,
    /// Semi-active low state C1,C2 (c1 v + c2 v|v|) instead of the passive damper.
    #[arg(long, value_name = "C1,C2", value_parser = parse_pair, allow_hyphen_values = true)]
    low_damping: Option<[f64; 2]>,
}

/// Tire contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum TireArg {
    /// The paper's tire.
    Bilateral,
    /// The tire cannot pull.
    Unilateral,
}

#[derive(Debug, Args)]
struct OptimizeArgs {
    /// The controlled system.
    #[arg(long, value_enum, default_value_t = ControlledArg::Active)]
    system: ControlledArg,
    /// A start point BS,BU (repeatable); the three Table 2 starts by default.
    #[arg(long, value_name = "BS,BU", value_parser = parse_pair, allow_hyphen_values = true)]
    start: Vec<[f64; 2]>,
    #[command(flatten)]
    gain_box: GainBoxArgs,
    /// Stop when the improvement between successive base points is below this.
    #[arg(long, default_value_t = 1e-9, allow_negative_numbers = true)]
    f_tol: f64,
    /// Step shrink factor.
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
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

#[derive(Debug, Args)]
struct ComfortArgs {
    #[command(flatten)]
    gains: GainArgs,
    #[command(flatten)]
    road: RoadArgs,
    /// End time, s (default: the time to drive the road).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    /// Output interval, s (at most 4 ms for the 100 Hz band limit of Wk).
    #[arg(long, default_value_t = 1e-3, allow_negative_numbers = true)]
    dt_out: f64,
    /// ISO 2631-1 weighting of the body acceleration.
    #[arg(long, default_value = "wk")]
    weighting: String,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

#[derive(Debug, Args)]
struct ObjectiveArgs {
    /// Suspension system.
    #[arg(long, value_enum)]
    system: SystemArg,
    #[command(flatten)]
    gains: GainArgs,
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    alpha: f64,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

#[derive(Debug, Args)]
struct CompareArgs {
    #[command(flatten)]
    gains: GainArgs,
    /// Output interval for the peaks, s.
    #[arg(long, default_value_t = 1e-4, allow_negative_numbers = true)]
    dt_out: f64,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

#[derive(Debug, Args)]
struct VerifyArgs {
    /// Relative tolerances to check (comma separated).
    #[arg(long, value_delimiter = ',', default_values_t = [1e-4, 1e-6, 1e-8, 1e-10])]
    rtol: Vec<f64>,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

fn parse_pair(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 2 {
        return Err(format!("expected BS,BU (two numbers), got '{s}'"));
    }
    let num = |p: &str| {
        p.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{p}' is not a number"))
    };
    Ok([num(parts[0])?, num(parts[1])?])
}

/// What went wrong, and so the exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit 2.
    Usage(String),
    /// The computation failed after writing what it had: exit 1.
    Runtime(String),
    /// stdout was closed by the reader: exit 0 quietly.
    ClosedPipe,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    let result = match cli.command {
        Command::Simulate(a) => run_simulate(a),
        Command::Optimize(a) => run_optimize(a),
        Command::Objective(a) => run_objective(a),
        Command::Compare(a) => run_compare(a),
        Command::Verify(a) => run_verify(a),
        Command::Landscape(a) => run_landscape(a),
        Command::Comfort(a) => run_comfort(a),
        Command::Frequency(a) => run_frequency(a),
        Command::Report(a) => run_report(a),
    };
    match result {
        Ok(()) | Err(CliError::ClosedPipe) => ExitCode::SUCCESS,
        Err(CliError::Usage(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(CliError::Runtime(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(1)
        }
    }
}

fn gains(g: &GainArgs) -> Result<Gains, CliError> {
    Gains::new(g.bs, g.bu).map_err(|e| usage(&e))
}

/// The end time: given, or the time to drive a profile road, or the paper's 4 s.
fn end_time(t_end: Option<f64>, road: &qvm_core::RoadInput) -> f64 {
    t_end.or_else(|| road.duration()).unwrap_or(4.0)
}

fn run_simulate(a: SimulateArgs) -> Result<(), CliError> {
    let road = a.road.road(RoadArg::DoubleBump)?;
    let config = SimulationConfig {
        system: a.system.into(),
        vehicle: a.vehicle.vehicle()?,
        gains: gains(&a.gains)?,
        t_end: end_time(a.t_end, &road),
        road,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        tire_contact: match a.tire_contact {
            TireArg::Bilateral => qvm_core::TireContact::Bilateral,
            TireArg::Unilateral => qvm_core::TireContact::Unilateral,
        },
        actuator: qvm_core::Actuator {
            force_limit: a.force_limit.unwrap_or(f64::INFINITY),
            sample_rate: a.sample_rate,
            low_damping: a.low_damping.map(|[c1, c2]| (c1, c2)),
            lag: a.lag,
        },
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let mut out = CsvOut::stdout();
    out.header(&Sample::COLUMNS)?;
    let summary =
        simulate_with(&config, &mut |s| out.row_f64(&s.values())).map_err(|e| usage(&e))?;
    out.finish()?;
    if a.stats {
        eprintln!(
            "nfev={} accepted={} rejected={} switches={} slides={} sliding_s={} contact_loss_s={}",
            summary.stats.nfev,
            summary.stats.naccept,
            summary.stats.nreject,
            summary.switches,
            summary.slides,
            fmt_f64(summary.sliding_time),
            fmt_f64(summary.contact_loss.total_time)
        );
        let e = summary
            .actuator
            .expect("a simulated run reports its effort");
        eprintln!(
            "device_peak_force_N={} device_rms_force_N={} device_energy_J={} device_mean_power_W={} dissipated_J={} injected_J={}",
            fmt_f64(e.peak_force),
            fmt_f64(e.rms_force),
            fmt_f64(e.energy),
            fmt_f64(e.mean_power),
            fmt_f64(e.dissipated),
            fmt_f64(e.injected)
        );
        if a.tire_contact == TireArg::Unilateral {
            eprintln!(
                "airborne={} airborne_s={} longest_flight_s={}",
                summary.airborne.episodes,
                fmt_f64(summary.airborne.total_time),
                fmt_f64(summary.airborne.longest)
            );
        }
    }
    if summary.contact_loss.episodes > 0 {
        eprintln!(
            "warning: the contact force F_z is negative (the tire would pull on the road) in {} \
             episode(s), {} s in all, first at t = {} s",
            summary.contact_loss.episodes,
            fmt_f64(summary.contact_loss.total_time),
            fmt_f64(summary.contact_loss.first_time.unwrap_or(0.0))
        );
    }
    if summary.status.is_success() {
        Ok(())
    } else {
        Err(CliError::Runtime(summary.status.message()))
    }
}

fn positive_bound(flag: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CliError::Usage(format!(
            "invalid {flag} = {v}: must be a finite number greater than 0"
        )))
    }
}

fn linspace(max: f64, steps: usize) -> Vec<f64> {
    (0..steps)
        .map(|i| max * i as f64 / (steps - 1) as f64)
        .collect()
}

fn run_landscape(a: LandscapeArgs) -> Result<(), CliError> {
    let config = SimulationConfig {
        system: a.system.into(),
        vehicle: a.vehicle.vehicle()?,
        solver: a.solver.options(),
        alpha: a.gain_box.alpha,
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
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
    let bs = linspace(positive_bound("--bs-max", a.gain_box.bs_max)?, a.bs_steps);
    let bu = linspace(positive_bound("--bu-max", a.gain_box.bu_max)?, a.bu_steps);
    let grid =
        qvm_core::batch::objective_grid(&config, &bs, &bu, a.threads).map_err(|e| usage(&e))?;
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

fn run_optimize(a: OptimizeArgs) -> Result<(), CliError> {
    let (kind, default_road) = match a.objective {
        ObjectiveArg::Bump => (ObjectiveKind::Bump, RoadArg::DoubleBump),
        ObjectiveArg::Weighted => (ObjectiveKind::Weighted, RoadArg::Iso8608),
    };
    let mut road_args = a.road.clone();
    if a.objective == ObjectiveArg::Weighted
        && road_args.road.is_none()
        && road_args.length == 500.0
    {
        // The weighted objective's default road: 200 m of class C at 15 m/s.
        road_args.length = 200.0;
    }
    let road = road_args.road(default_road)?;
    let config = SimulationConfig {
        system: a.system.into(),
        vehicle: a.vehicle.vehicle()?,
        solver: a.solver.options(),
        alpha: a.gain_box.alpha,
        t_end: end_time(a.t_end, &road),
        road,
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let bounds = Bounds::new(
        vec![0.0, 0.0],
        vec![
            positive_bound("--bs-max", a.gain_box.bs_max)?,
            positive_bound("--bu-max", a.gain_box.bu_max)?,
        ],
    )
    .map_err(|e| usage(&e))?;
    let starts: Vec<[f64; 2]> = if a.start.is_empty() {
        TABLE2_STARTS
            .iter()
            .map(|s| [s[0].min(a.gain_box.bs_max), s[1].min(a.gain_box.bu_max)])
            .collect()
    } else {
        a.start.clone()
    };
    for s in &starts {
        if !bounds.contains(s) {
            return Err(CliError::Usage(format!(
                "invalid --start {},{}: must lie within [0, {}] x [0, {}]",
                s[0], s[1], a.gain_box.bs_max, a.gain_box.bu_max
            )));
        }
    }
    let opts = HookeJeevesOptions {
        f_tol: a.f_tol,
        shrink: a.shrink,
        record_history: a.history,
        ..Default::default()
    };
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(starts.len() as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:20} start {pos}/{len} {msg}")
            .expect("valid template"),
    );
    let mut observer = |i: usize, it: &Iteration| {
        bar.set_position(i as u64);
        bar.set_message(format!(
            "iteration {} bs={:.1} bu={:.1} f={:.6}",
            it.iteration, it.x[0], it.x[1], it.f
        ));
    };
    let rows = optimize_gains(&config, kind, &starts, &bounds, &opts, Some(&mut observer))
        .map_err(|e| usage(&e))?;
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

fn run_objective(a: ObjectiveArgs) -> Result<(), CliError> {
    let system: SystemKind = a.system.into();
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
        gains: gains(&a.gains)?,
        solver: a.solver.options(),
        alpha: a.alpha,
        ..Default::default()
    };
    let summary = objective(&config).map_err(|e| usage(&e))?;
    if !summary.status.is_success() {
        return Err(CliError::Runtime(summary.status.message()));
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

fn run_compare(a: CompareArgs) -> Result<(), CliError> {
    let config = SimulationConfig {
        vehicle: a.vehicle.vehicle()?,
        gains: gains(&a.gains)?,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let c = compare(&config).map_err(|e| match e {
        qvm_core::QvmError::Inconsistent { field, reason } => {
            CliError::Runtime(format!("{field}: {reason}"))
        }
        other => usage(&other),
    })?;
    let mut out = CsvOut::stdout();
    out.header(&[
        "signal",
        "bump",
        "passive_peak",
        "active_peak",
        "semi_active_peak",
        "active_reduction_pct",
        "semi_active_reduction_pct",
    ])?;
    for r in &c.rows {
        let name = match r.statistic {
            Statistic::Peak => r.signal.name().to_string(),
            Statistic::Rms => format!("{}_rms", r.signal.name()),
        };
        out.row(&[
            name,
            r.bump.to_string(),
            fmt_f64(r.passive),
            fmt_f64(r.active),
            fmt_f64(r.semi_active),
            fmt_f64(r.reduction_pct(r.active)),
            fmt_f64(r.reduction_pct(r.semi_active)),
        ])?;
    }
    let flag = |b: bool| if b { "1" } else { "0" }.to_string();
    for l in &c.limits {
        out.row(&[
            format!("{}_ok", l.limit),
            l.bump.to_string(),
            flag(l.passive),
            flag(l.active),
            flag(l.semi_active),
            String::new(),
            String::new(),
        ])?;
    }
    out.finish()
}

fn run_comfort(a: ComfortArgs) -> Result<(), CliError> {
    let weighting: qvm_core::analysis::comfort::Weighting = a
        .weighting
        .parse()
        .map_err(|e: qvm_core::QvmError| CliError::Usage(format!("invalid --weighting: {e}")))?;
    let road = a.road.road(RoadArg::Iso8608)?;
    let config = SimulationConfig {
        vehicle: a.vehicle.vehicle()?,
        gains: gains(&a.gains)?,
        t_end: end_time(a.t_end, &road),
        road,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    weighting
        .check_rate(1.0 / config.dt_out)
        .map_err(|e| usage(&e))?;
    // Inputs are valid from here on: what fails now is a run.
    let rows = qvm_core::analysis::comfort::ride_comparison(&config, weighting)
        .map_err(|e| CliError::Runtime(e.to_string()))?;
    let mut out = CsvOut::stdout();
    out.header(&[
        "system",
        "a_w_m_s2",
        "vdv_m_s1_75",
        "mtvv_m_s2",
        "crest_factor",
        "comfort_band",
        "rms_dynamic_tire_load_N",
        "dynamic_load_ratio",
        "max_suspension_travel_m",
    ])?;
    for (system, m) in rows {
        out.row(&[
            system.name().to_string(),
            fmt_f64(m.comfort.a_w),
            fmt_f64(m.comfort.vdv),
            fmt_f64(m.comfort.mtvv),
            fmt_f64(m.comfort.crest_factor),
            m.comfort.band.to_string(),
            fmt_f64(m.rms_dynamic_tire_load),
            fmt_f64(m.dynamic_load_ratio),
            fmt_f64(m.max_suspension_travel),
        ])?;
    }
    out.finish()
}

fn run_frequency(a: FrequencyArgs) -> Result<(), CliError> {
    let system = match a.system {
        LinearArg::PassiveLinear => SystemKind::PassiveLinear,
        LinearArg::Active => SystemKind::Active,
    };
    let f_min = positive_bound("--f-min", a.f_min)?;
    let f_max = positive_bound("--f-max", a.f_max)?;
    if f_max <= f_min || a.points < 2 {
        return Err(CliError::Usage(format!(
            "invalid --f-min/--f-max/--points: need f_min < f_max and at least 2 points, got {f_min}, {f_max}, {}",
            a.points
        )));
    }
    let vehicle = a.vehicle.vehicle()?;
    let g = gains(&a.gains)?;
    let f: Vec<f64> = (0..a.points)
        .map(|i| f_min * (f_max / f_min).powf(i as f64 / (a.points - 1) as f64))
        .collect();
    let rows = qvm_core::analysis::frequency::frequency_response(system, &vehicle, g, &f)
        .map_err(|e| usage(&e))?;
    for (name, m) in ["body bounce", "wheel hop"]
        .iter()
        .zip(qvm_core::analysis::frequency::modes(system, &vehicle, g).map_err(|e| usage(&e))?)
    {
        eprintln!(
            "{name}: natural frequency {:.4} Hz, damping ratio {:.4}",
            m.natural_frequency, m.damping_ratio
        );
    }
    let mut out = CsvOut::stdout();
    out.header(&[
        "f_Hz",
        "body_displacement_gain",
        "body_displacement_phase_deg",
        "body_acceleration_gain_1_s2",
        "body_acceleration_phase_deg",
        "suspension_travel_gain",
        "suspension_travel_phase_deg",
        "tire_force_gain_N_m",
        "tire_force_phase_deg",
    ])?;
    for p in rows {
        let mut cells = vec![fmt_f64(p.f)];
        for h in [
            p.body_displacement,
            p.body_acceleration,
            p.suspension_travel,
            p.tire_force,
        ] {
            cells.push(fmt_f64(h.norm()));
            cells.push(fmt_f64(h.arg().to_degrees()));
        }
        out.row(&cells)?;
    }
    out.finish()
}

fn run_report(a: ReportArgs) -> Result<(), CliError> {
    let command = std::env::args()
        .map(|s| if s.contains(' ') { format!("'{s}'") } else { s })
        .collect::<Vec<_>>()
        .join(" ");
    let bumps = SimulationConfig {
        vehicle: a.vehicle.vehicle()?,
        gains: gains(&a.gains)?,
        solver: a.solver.options(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let mut road_args = a.road.clone();
    road_args.road = None;
    let road = road_args.road(RoadArg::Iso8608)?;
    let iso = SimulationConfig {
        t_end: end_time(None, &road),
        road,
        ..bumps.clone()
    };
    let r = &a.road;
    let description = format!(
        "ISO 8608 class {} (Gd(n0) {} m³, w {}), {} m at {} m/s{}, seed {}, band {}-{} cycles/m",
        r.class,
        fmt_f64(r.gd_n0.unwrap_or_else(|| {
            r.class
                .parse::<qvm_core::road::RoadClass>()
                .map_or(f64::NAN, |c| c.gd_n0())
        })),
        fmt_f64(r.waviness),
        fmt_f64(r.length),
        fmt_f64(r.speed),
        r.speed_end
            .map_or(String::new(), |v| format!(" to {} m/s", fmt_f64(v))),
        r.seed,
        fmt_f64(r.n_min),
        fmt_f64(r.n_max)
    );
    for path in report::write_report(&a.out, &bumps, &iso, &description, &command)? {
        eprintln!("{path}");
    }
    Ok(())
}

fn run_verify(a: VerifyArgs) -> Result<(), CliError> {
    let vehicle = a.vehicle.vehicle()?;
    for r in &a.rtol {
        if !(r.is_finite() && *r > 0.0) {
            return Err(CliError::Usage(format!(
                "invalid --rtol = {r}: must be a finite number greater than 0"
            )));
        }
    }
    let rows = sine_verification(&vehicle, &a.rtol).map_err(|e| usage(&e))?;
    let mut out = CsvOut::stdout();
    out.header(&[
        "rtol",
        "max_abs_error_body_m",
        "max_abs_error_wheel_m",
        "nfev",
    ])?;
    for r in rows {
        out.row(&[
            fmt_f64(r.rtol),
            fmt_f64(r.max_abs_error_body),
            fmt_f64(r.max_abs_error_wheel),
            r.nfev.to_string(),
        ])?;
    }
    out.finish()
}
