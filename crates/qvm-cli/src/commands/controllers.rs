//! `qvm-cli controllers`: every control law tuned on the paper's double bump, against passive
//! and the clairvoyant optimum, one row per law and system.

use crate::args::{usage, DamperArgs, SolverArgs, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::model::laws::SKYHOOK;
use qvm_core::optimize::HookeJeevesOptions;
use qvm_core::paper::{compare_laws, LawRow, LAW_COMPARISON_COLUMNS};
use qvm_core::{SimulationConfig, SystemKind};

#[derive(Debug, Args)]
pub struct ControllersArgs {
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_ALPHA, allow_negative_numbers = true)]
    alpha: f64,
    #[command(flatten)]
    damper: DamperArgs,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

fn cells(r: &LawRow, note: &str) -> Vec<String> {
    let params: Vec<String> = r
        .parameters
        .iter()
        .map(|(n, v)| format!("{n}={}", fmt_f64(*v)))
        .collect();
    vec![
        r.law.to_string(),
        r.system.name().to_string(),
        r.device.to_string(),
        params.join(";"),
        fmt_f64(r.f),
        fmt_f64(r.gap_closed),
        fmt_f64(r.peak_body_acceleration),
        fmt_f64(r.rms_body_acceleration),
        fmt_f64(r.peak_dynamic_tire_force),
        fmt_f64(r.max_travel),
        fmt_f64(r.dissipated),
        fmt_f64(r.injected),
        r.a_w.as_ref().map_or(String::new(), |a| fmt_f64(*a)),
        match &r.a_w {
            Err(why) if note.is_empty() => why.clone(),
            Err(why) => format!("{note}; {why}"),
            Ok(_) => note.to_string(),
        },
    ]
}

pub fn run(a: ControllersArgs) -> Result<(), CliError> {
    // The range applies to the variable damper's laws, which the comparison includes.
    let base = SimulationConfig {
        vehicle: a.vehicle.vehicle()?,
        alpha: a.alpha,
        solver: a.solver.options(),
        damper: a.damper.range()?,
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let bar = crate::progress::bar(0, "laws");
    let mut observer = |i: usize, n: usize, law: &str, system: SystemKind| {
        bar.set_length(n as u64);
        bar.set_position(i as u64);
        bar.set_message(format!("{law} on {system}"));
    };
    let c = compare_laws(&base, &HookeJeevesOptions::default(), Some(&mut observer))
        .map_err(|e| CliError::Runtime(e.to_string()))?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    out.header(&LAW_COMPARISON_COLUMNS)?;
    out.row(&cells(&c.passive, "the reference"))?;
    for r in &c.rows {
        let note = if r.law == SKYHOOK.name {
            "the paper's law"
        } else if r.parameters.is_empty() && r.system == SystemKind::SemiActive {
            "no parameters: the damper range decides"
        } else {
            ""
        };
        out.row(&cells(r, note))?;
    }
    out.row(&cells(&c.optimum_row(&base.vehicle), ""))?;
    out.finish()
}
