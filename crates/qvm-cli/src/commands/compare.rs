//! `qvm-cli compare`: the paper's section 6 comparison, per bump.

use crate::args::{usage, HardwareArgs, LawArgs, ModelArgs, SeatArgs, SolverArgs, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::paper::comparison::{ComparisonRow, LimitRow, COMPARISON_COLUMNS, COMPARISON_DT_OUT};
use qvm_core::vehicle_model::comparison::compare;
use qvm_core::vehicle_model::ModelSpec;
use qvm_core::SystemKind;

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
    hardware: HardwareArgs,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    seat: SeatArgs,
}

pub fn run(mut a: CompareArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let (_, system) = a.law.choice_for_comparison()?;
    let model = a.model.build_compared(
        &a.vehicle,
        ModelSpec {
            dt_out: a.dt_out,
            solver: a.solver.options(),
            seat: a.seat.seat,
            seat_y: a.seat.seat_y,
            hardware: a.hardware.hardware(&a.vehicle)?,
            ..a.law.spec(system)
        },
        &qvm_core::vehicle_model::comparison::COMPARED_SYSTEMS,
    )?;
    // Passive, active and semi-active, all on the non-linear elements: a flag that none of
    // them reads (a table's element's keys among them) is refused.
    let reads: Vec<&str> = [
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
    ]
    .into_iter()
    .flat_map(|s| model.on_system(s).vehicle_reads())
    .collect();
    a.vehicle.check_read(&reads)?;
    let bar = crate::progress::spinner("simulating passive, active and semi-active");
    let c = compare(&*model).map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    if a.law.law.is_some() {
        // Which law each controlled column ran: the law where it runs, the skyhook elsewhere.
        for system in [SystemKind::Active, SystemKind::SemiActive] {
            let mut laws: Vec<&str> = model
                .on_system(system)
                .laws()
                .into_iter()
                .flatten()
                .collect();
            laws.dedup();
            eprintln!("{system}: {}", laws.join(", "));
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
