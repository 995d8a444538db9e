//! `qvm-cli optimize`: Hooke-Jeeves on a law's parameters (the skyhook gains by default) from
//! Table 2's starts or the box's corners and centre (or given ones).

use crate::args::{
    law_for, parse_numbers, usage, ControlledArg, DamperArgs, GainBoxArgs, HardwareArgs, ModelArgs,
    RoadArgs, SolverArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::model::laws::LawSpec;
use qvm_core::optimize::{HookeJeevesOptions, Iteration};
use qvm_core::paper::{law_starts, tune_law, ObjectiveKind, TuneRow};
use qvm_core::road::Iso8608;
use qvm_core::road::{DOUBLE_BUMP, ISO8608};
use qvm_core::SimulationConfig;

#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The controlled system.
    #[arg(long, value_enum, default_value_t = ControlledArg::default())]
    system: ControlledArg,
    /// A start point BS,BU, or one value per parameter of --law (repeatable); the three Table 2
    /// starts (the box's lower corner, centre and upper corner) by default.
    #[arg(long, value_name = "BS,BU", value_parser = parse_numbers, allow_hyphen_values = true)]
    pub(super) start: Vec<Vec<f64>>,
    /// The law to tune (its parameters over its box): skyhook (the paper's gains) by default.
    #[arg(long)]
    pub(super) law: Option<String>,
    #[command(flatten)]
    pub(super) damper: DamperArgs,
    #[command(flatten)]
    pub(super) gain_box: GainBoxArgs,
    /// Stop when the improvement between successive base points is below this.
    #[arg(long, default_value_t = HookeJeevesOptions::default().f_tol, allow_negative_numbers = true)]
    pub(super) f_tol: f64,
    /// Step shrink factor.
    #[arg(long, default_value_t = HookeJeevesOptions::default().shrink, allow_negative_numbers = true)]
    pub(super) shrink: f64,
    /// One row per iteration (start, iteration, bs, bu, f) instead of one per start.
    #[arg(long)]
    pub(super) history: bool,
    /// bump: the paper's objective on the double bump; weighted: ISO 2631-1 Wk comfort with a
    /// road-holding penalty, on an ISO 8608 road by default (class C, 15 m/s, 200 m, seed 1).
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Bump)]
    objective: ObjectiveArg,
    #[command(flatten)]
    pub(super) road: RoadArgs,
    /// End time, s (default 4, or 1.5 s after the last bump when later; a half car: after
    /// its rear wheel's; a profile road: the time to drive it).
    #[arg(long, allow_negative_numbers = true)]
    pub(super) t_end: Option<f64>,
    #[command(flatten)]
    pub(super) solver: SolverArgs,
    #[command(flatten)]
    pub(super) vehicle: VehicleArgs,
    #[command(flatten)]
    pub(super) hardware: HardwareArgs,
    /// The model: a model of several corners tunes every corner's parameters at once (a
    /// half car's four gains for the skyhook) from Table 2's starts at every corner.
    #[command(flatten)]
    pub(super) model: ModelArgs,
}

impl OptimizeArgs {
    /// The search's settings from the flags.
    pub(super) fn search_options(&self) -> HookeJeevesOptions {
        HookeJeevesOptions {
            f_tol: self.f_tol,
            shrink: self.shrink,
            record_history: self.history,
            ..Default::default()
        }
    }
}

/// What `optimize` minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ObjectiveArg {
    /// The paper's objective (Eq. 24): mean of (z̈_s/g)^2 + α (z̈_u/g)^2.
    Bump,
    /// ISO 2631-1 weighted RMS body acceleration a_w plus a dynamic-tire-load penalty.
    Weighted,
}

pub fn run(mut a: OptimizeArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let kind = match a.objective {
        ObjectiveArg::Bump => ObjectiveKind::Bump,
        ObjectiveArg::Weighted => ObjectiveKind::Weighted,
    };
    // The objective's own road unless another is named; ISO flags apply over it.
    let (default_road, iso_base) = match kind.default_iso_road() {
        Some(iso) => (&ISO8608, iso),
        None => (&DOUBLE_BUMP, Iso8608::default_road()),
    };
    let system = a.system.into();
    let info = law_for(a.law.as_deref(), system)?;
    let law = LawSpec::with_defaults(info);
    law.check_system(system).map_err(|e| usage(&e))?;
    if !a.model.is_quarter_car() {
        if kind != ObjectiveKind::Bump {
            return Err(CliError::Usage(
                "--objective weighted applies to the quarter car; a half car is tuned on the paper's objective (--objective bump)".into(),
            ));
        }
        return super::optimize_model::run(&a, system, info);
    }
    if kind == ObjectiveKind::Weighted && a.gain_box.alpha_given.is_some() {
        return Err(CliError::Usage(
            "invalid --alpha: it weighs the wheel acceleration in the paper's objective (--objective bump); the weighted objective (ISO 2631-1 a_w with a road-holding penalty) has none: leave --alpha out".into(),
        ));
    }
    let road = a.road.road(default_road, iso_base)?;
    let config = SimulationConfig {
        system,
        vehicle: a.vehicle.vehicle()?,
        solver: a.solver.options(),
        alpha: a.gain_box.alpha(),
        t_end: SimulationConfig::end_time(&road, a.t_end),
        road,
        damper: a.damper.range_for(info, system)?,
        law,
        hardware: a.hardware.hardware(&a.vehicle)?,
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    a.vehicle.check_read(&config.vehicle_fields())?;
    let bounds = a.gain_box.bounds_for(info)?;
    let names: Vec<&str> = info.parameters.iter().map(|p| p.name).collect();
    let what = format!("the {} law takes {} values", info.name, names.len());
    let starts = starts_or_table2(&a.start, &bounds, &names, &what)?;
    let opts = a.search_options();
    let bar = crate::progress::bar(starts.len() as u64, "starts");
    let mut observer = progress(&bar, &names);
    let rows = tune_law(&config, kind, &starts, &bounds, &opts, Some(&mut observer))
        .map_err(|e| tuning_error(&e, config.law.has_gains()))?;
    bar.finish_and_clear();
    print_rows(&names, &rows, a.history)
}

/// A tuning's error as the CLI's: a start outside the box of a law with gains names the flags
/// the box comes from, --bs-max and --bu-max, too.
pub(super) fn tuning_error(e: &qvm_core::QvmError, gains: bool) -> CliError {
    match usage(e) {
        CliError::Usage(m) if e.field() == "start" && gains => {
            CliError::Usage(format!("{m} (the box of --bs-max and --bu-max)"))
        }
        other => other,
    }
}

/// The tuning's rows as CSV: one per start, or with `history` one per iteration; a start from
/// which no simulation succeeded is a failure (exit 1) after the rows.
pub(super) fn print_rows(names: &[&str], rows: &[TuneRow], history: bool) -> Result<(), CliError> {
    let mut out = CsvOut::stdout();
    let numbers = |v: &[f64]| v.iter().map(|x| fmt_f64(*x)).collect::<Vec<_>>();
    if history {
        let mut header = vec!["start", "iteration"];
        header.extend(names);
        header.push("f");
        out.header(&header)?;
        for (i, row) in rows.iter().enumerate() {
            for it in &row.result.history {
                let mut cells = vec![(i + 1).to_string(), it.iteration.to_string()];
                cells.extend(numbers(&it.x));
                cells.push(fmt_f64(it.f));
                out.row(&cells)?;
            }
        }
    } else {
        let starts: Vec<String> = names.iter().map(|n| format!("start_{n}")).collect();
        let mut header: Vec<&str> = starts.iter().map(String::as_str).collect();
        header.extend(names);
        header.extend(["f", "iterations", "evaluations", "stop_reason"]);
        out.header(&header)?;
        for row in rows {
            let r = &row.result;
            let mut cells = numbers(&row.start);
            cells.extend(numbers(&r.x));
            cells.extend([
                fmt_f64(r.f),
                r.iterations.to_string(),
                r.evaluations.to_string(),
                r.stop.name().to_string(),
            ]);
            out.row(&cells)?;
        }
    }
    out.finish()?;
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| !r.result.f.is_finite())
        .map(|r| numbers(&r.start).join(","))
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

/// The progress of a tuning on `bar`: the start, the iteration, the point and its objective.
pub(super) fn progress<'a>(
    bar: &'a indicatif::ProgressBar,
    names: &'a [&'a str],
) -> impl FnMut(usize, &Iteration) + 'a {
    move |i: usize, it: &Iteration| {
        bar.set_position(i as u64);
        let at: Vec<String> = names
            .iter()
            .zip(&it.x)
            .map(|(n, v)| format!("{n}={v:.4}"))
            .collect();
        bar.set_message(format!(
            "iteration {} {} f={:.6}",
            it.iteration,
            at.join(" "),
            it.f
        ));
    }
}

/// The starts given (each of `names.len()` values, else a usage error saying `what` a start
/// holds), or Table 2's: the box's lower corner, centre and upper corner.
pub(super) fn starts_or_table2(
    given: &[Vec<f64>],
    bounds: &qvm_core::optimize::Bounds,
    names: &[&str],
    what: &str,
) -> Result<Vec<Vec<f64>>, CliError> {
    if given.is_empty() {
        return Ok(law_starts(bounds));
    }
    for s in given {
        if s.len() != names.len() {
            return Err(CliError::Usage(format!(
                "invalid --start: {what} ({}), got {}",
                names.join(","),
                s.len()
            )));
        }
    }
    Ok(given.to_vec())
}
