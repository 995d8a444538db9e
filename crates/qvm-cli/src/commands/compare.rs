//! `qvm-cli compare`: the paper's section 6 comparison, per bump.

use crate::args::{half_car_vehicle, usage, LawArgs, ModelSeatArgs, SolverArgs, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::half_car::{half_car_compare, HalfCarConfig};
use qvm_core::paper::comparison::{
    compare, ComparisonRow, LimitRow, COMPARISON_COLUMNS, COMPARISON_DT_OUT,
};
use qvm_core::{SimulationConfig, SystemKind};

#[derive(Debug, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    law: LawArgs,
    /// Output interval for the peaks, s.
    #[arg(long, default_value_t = COMPARISON_DT_OUT, allow_negative_numbers = true)]
    dt_out: f64,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    half: ModelSeatArgs,
}

pub fn run(a: CompareArgs) -> Result<(), CliError> {
    if a.half.half_car()? {
        return half_car(&a);
    }
    let (choice, system) = a.law.choice_for_comparison()?;
    // Passive, active and semi-active, all on the non-linear elements.
    let config = SimulationConfig {
        system,
        vehicle: a
            .vehicle
            .vehicle_for(&[qvm_core::model::ElementForm::NonLinear])?,
        law: choice.law,
        damper: choice.damper,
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
    if a.law.law.is_some() {
        // Which law each controlled column ran: the law where it runs, the skyhook elsewhere.
        for system in [SystemKind::Active, SystemKind::SemiActive] {
            eprintln!("{system}: {}", config.for_system(system).law.info.name);
        }
    }
    print(&c.rows, &c.limits)
}

/// The comparison's rows and its limits' rows as CSV.
fn print(rows: &[ComparisonRow], limits: &[LimitRow]) -> Result<(), CliError> {
    let mut out = CsvOut::stdout();
    out.header(&COMPARISON_COLUMNS)?;
    for r in rows {
        out.row(&[
            r.label(),
            r.bump.to_string(),
            fmt_f64(r.passive),
            fmt_f64(r.active),
            fmt_f64(r.semi_active),
            fmt_f64(r.reduction_pct(r.active)),
            fmt_f64(r.reduction_pct(r.semi_active)),
        ])?;
    }
    let flag = |b: bool| if b { "1" } else { "0" }.to_string();
    for l in limits {
        out.row(&[
            l.label(),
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

/// The half car's comparison.
fn half_car(a: &CompareArgs) -> Result<(), CliError> {
    let (_, system) = a.law.choice_for_comparison()?;
    let [front, rear] = a.law.half_car_setups(system)?;
    let config = HalfCarConfig {
        vehicle: half_car_vehicle(&a.vehicle)?,
        front,
        rear,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        seat: a.half.seat(),
        ..Default::default()
    };
    let bar = crate::progress::spinner("simulating the half cars");
    let c = half_car_compare(&config).map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    print(&c.rows, &c.limits)
}
