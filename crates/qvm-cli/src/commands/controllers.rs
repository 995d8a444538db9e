//! `qvm-cli controllers`: every control law tuned on the paper's double bump under the bound's
//! limits, on both plants, against passive and the clairvoyant optimum, one row per law, system
//! and plant.

use crate::args::{
    parse_plant, usage, BandArgs, LimitArgs, ModelArgs, SolverArgs, StopArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::analysis::clairvoyant::Clairvoyant;
use qvm_core::model::DamperSetting;
use qvm_core::model::Plant;
use qvm_core::optimize::HookeJeevesOptions;
use qvm_core::paper::{
    compare_laws, ComparisonSetup, HardwareBox, LawRow, RangeChoice, LAW_COMPARISON_COLUMNS,
};
use qvm_core::vehicle_model::laws::{LawSetup, ModelLawRow, MODEL_LAW_COLUMNS};
use qvm_core::{SimulationConfig, SystemKind, Vehicle};

#[derive(Debug, Args)]
pub struct ControllersArgs {
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_ALPHA, allow_negative_numbers = true)]
    alpha: f64,
    /// The plant to tune and measure on: linear (k_s1, c_sh1, k_t1, where the bound is proven)
    /// or non-linear; repeat for both [default: both].
    #[arg(long, value_parser = parse_plant)]
    plant: Vec<Plant>,
    #[command(flatten)]
    limits: LimitArgs,
    /// Interval over which both optima hold their force or damping, s.
    #[arg(long, default_value_t = Clairvoyant::DEFAULT_DT, allow_negative_numbers = true)]
    dt: f64,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Least damping the semi-active laws may tune their range to, N s/m [default: {} c_sh1 of the vehicle, {} for Table 1's]",
        HardwareBox::LOW_FRACTION, qvm_core::error::readable(HardwareBox::LOW_FRACTION * Vehicle::paper().csh1)))]
    c_box_min: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Most damping the semi-active laws may tune their range to, N s/m [default: {} c_sh1 of the vehicle, {} for Table 1's]",
        HardwareBox::HIGH_FRACTION, qvm_core::error::readable(HardwareBox::HIGH_FRACTION * Vehicle::paper().csh1)))]
    c_box_max: Option<f64>,
    /// Fix the least damping of every semi-active law's range instead of tuning it, N s/m
    /// [default: tuned within the box].
    #[arg(long, allow_negative_numbers = true)]
    c_min: Option<f64>,
    /// Fix the most damping of every semi-active law's range instead of tuning it, N s/m
    /// [default: tuned within the box].
    #[arg(long, allow_negative_numbers = true)]
    c_max: Option<f64>,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// The laws to compare, by name, comma-separated [default: every law of the registry].
    #[arg(long, value_delimiter = ',')]
    laws: Vec<String>,
    /// The model: a model of several corners runs each law at every corner, tuned together
    /// on its non-linear plant against its own clairvoyant optimum (docs/half-car.md).
    #[command(flatten)]
    model: ModelArgs,
    /// End stops at every corner: the comparison's rattle space is then theirs (the bound
    /// keeps inside their free travel, the laws meet them; docs/hardware.md).
    #[command(flatten)]
    stops: StopArgs,
    /// A measured band as every semi-active law's damper (the laws then tune their own
    /// parameters alone, and the semi-active optimum is the band's; docs/hardware.md).
    #[command(flatten)]
    band: BandArgs,
}

/// The laws of `--laws` from the registry (`None`: every law).
fn chosen_laws(
    names: &[String],
) -> Result<Option<Vec<&'static qvm_core::model::laws::LawInfo>>, CliError> {
    if names.is_empty() {
        return Ok(None);
    }
    names
        .iter()
        .map(|n| {
            qvm_core::model::laws::law_named(n)
                .map_err(|e| CliError::Usage(format!("invalid --laws: {e}")))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// The progress of a law comparison on `bar`: the rows done and the law just done.
fn law_progress(bar: &indicatif::ProgressBar) -> impl FnMut(usize, usize, &str, SystemKind) + '_ {
    |i, n, law, system| {
        bar.set_length(n as u64);
        bar.set_position(i as u64);
        bar.set_message(format!("{law} on {system}"));
    }
}

/// Exit 1 naming the rows that failed, each with its reason in its note.
fn failures(failed: Vec<String>, rows: usize) -> Result<(), CliError> {
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::Runtime(format!(
            "{} of {rows} rows failed, each with its reason in its note: {}",
            failed.len(),
            failed.join(", ")
        )))
    }
}

fn cells(r: &LawRow) -> Vec<String> {
    let params: Vec<String> = r
        .parameters
        .iter()
        .map(|(n, v)| format!("{n}={}", fmt_f64(*v)))
        .collect();
    let edges: Vec<String> = r.at_edge.iter().map(|(n, e)| format!("{n}={e}")).collect();
    vec![
        r.law.to_string(),
        r.system.name().to_string(),
        r.device.to_string(),
        r.plant.name().to_string(),
        params.join(";"),
        edges.join(";"),
        fmt_f64(r.f),
        fmt_f64(r.gap_closed),
        r.semi_active_gap_closed.map_or(String::new(), fmt_f64),
        fmt_f64(r.peak_body_acceleration),
        fmt_f64(r.rms_body_acceleration),
        fmt_f64(r.peak_dynamic_tire_force),
        fmt_f64(r.max_travel),
        fmt_f64(r.min_contact_force),
        fmt_f64(r.peak_device_force),
        fmt_f64(r.dissipated),
        fmt_f64(r.injected),
        r.active_constraints.join(";"),
        r.a_w.as_ref().map_or(String::new(), |a| fmt_f64(*a)),
        r.full_note(),
    ]
}

pub fn run(a: ControllersArgs) -> Result<(), CliError> {
    if !a.model.is_quarter_car() {
        return of_model(&a);
    }
    // The rows run on the plants asked for (passive's reads every element there), the optima
    // replay on the non-linear spring and tire, and passive's non-linear run sets the default
    // travel limit.
    let plants = if a.plant.is_empty() {
        ComparisonSetup::default().plants
    } else {
        a.plant.clone()
    };
    let mut read = vec!["ms", "mu", "ks1", "ks2", "kt1", "kt2", "kt3"];
    for p in &plants {
        let form = p.elements(SystemKind::Passive).map_err(|e| usage(&e))?;
        read.extend(form.fields());
    }
    if a.limits.travel()? == qvm_core::analysis::clairvoyant::TravelLimit::PassivePeak {
        read.extend(["csh1", "csh2"]);
    }
    a.vehicle.check_read(&read)?;
    let base = SimulationConfig {
        vehicle: a.vehicle.vehicle()?,
        alpha: a.alpha,
        solver: a.solver.options(),
        hardware: qvm_core::model::Hardware {
            stops: a.stops.stops()?,
            ..Default::default()
        },
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    // The band is fitted by the comparison to each run with a variable damper.
    let base = SimulationConfig {
        hardware: qvm_core::model::Hardware {
            damper_band: a.band.band()?,
            ..base.hardware
        },
        ..base
    };
    let damper =
        RangeChoice::given(a.c_min, a.c_max, a.c_box_min, a.c_box_max).map_err(|e| usage(&e))?;
    let defaults = ComparisonSetup::default();
    let setup = ComparisonSetup {
        plants: if a.plant.is_empty() {
            defaults.plants
        } else {
            a.plant
        },
        travel_limit: a.limits.travel()?,
        contact: !a.limits.no_contact,
        force_limit: a.limits.force_limit,
        damper,
        dt: a.dt,
        laws: chosen_laws(&a.laws)?,
    }
    .validated(&base.vehicle)
    .map_err(|e| usage(&e))?;
    let bar = crate::progress::bar(0, "laws");
    let mut observer = law_progress(&bar);
    // Bad settings found only while comparing (an interval too coarse for the road) exit 2;
    // numerical failures and infeasible limits exit 1.
    let c = compare_laws(
        &base,
        &setup,
        &HookeJeevesOptions::default(),
        Some(&mut observer),
    )
    .map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    out.header(&LAW_COMPARISON_COLUMNS)?;
    for r in c.passive.iter().chain(&c.rows) {
        out.row(&cells(r))?;
    }
    out.row(&cells(&c.semi_active_optimum_row(&base.vehicle)))?;
    out.row(&cells(&c.optimum_row(&base.vehicle)))?;
    out.finish()?;
    let failed: Vec<String> = c
        .rows
        .iter()
        .filter(|r| r.is_failed())
        .map(|r| format!("{} on {} ({} plant)", r.law, r.system, r.plant))
        .collect();
    failures(failed, c.rows.len())
}

/// A row of a model's comparison through the door.
fn model_cells(r: &ModelLawRow) -> Vec<String> {
    let params: Vec<String> = r
        .parameters
        .iter()
        .map(|(n, v)| format!("{n}={}", fmt_f64(*v)))
        .collect();
    let edges: Vec<String> = r.at_edge.iter().map(|(n, e)| format!("{n}={e}")).collect();
    let m = &r.measure;
    let infeasible = if r.feasible || m.f.is_nan() {
        ""
    } else {
        "infeasible: its best point breaks a limit"
    };
    vec![
        r.law.to_string(),
        r.system.name().to_string(),
        params.join(";"),
        edges.join(";"),
        fmt_f64(m.f),
        fmt_f64(r.gap_closed),
        fmt_f64(m.peak_travel),
        // The optimum keeps F_z >= 0 at its nodes and reports no contact force.
        if m.min_contact_force.is_nan() && !m.f.is_nan() {
            String::new()
        } else {
            fmt_f64(m.min_contact_force)
        },
        fmt_f64(m.peak_force),
        r.active_constraints.join(";"),
        qvm_core::paper::join_note(infeasible, &r.note),
    ]
}

/// The law comparison of a model of several corners: each law at every corner through the one
/// door.
fn of_model(a: &ControllersArgs) -> Result<(), CliError> {
    if a.band.damper_tables.is_some() {
        return Err(CliError::Usage(
            "invalid --damper-tables: a model of several corners compares its semi-active laws on a fixed range (--c-min, --c-max); a measured band is compared on the quarter car".into(),
        ));
    }
    if a.c_box_min.is_some() || a.c_box_max.is_some() {
        return Err(CliError::Usage(
            "--c-box-min and --c-box-max apply to the quarter car, which tunes its semi-active range; a model of several corners runs its semi-active laws on a fixed range (--c-min, --c-max)".into(),
        ));
    }
    let plant = if a.plant.contains(&Plant::Linear) {
        Plant::Linear
    } else {
        Plant::NonLinear
    };
    let model = a.model.build(
        &a.vehicle,
        qvm_core::vehicle_model::ModelSpec {
            alpha: a.alpha,
            solver: a.solver.options(),
            plant,
            hardware: qvm_core::model::Hardware {
                stops: a.stops.stops()?,
                ..Default::default()
            },
            ..Default::default()
        },
    )?;
    a.vehicle
        .check_forms(&[qvm_core::model::ElementForm::NonLinear])?;
    let limits = LawSetup {
        travel: a.limits.travel()?,
        contact: !a.limits.no_contact,
        force_limit: a.limits.force_limit,
        dt: a.dt,
        laws: chosen_laws(&a.laws)?,
        damper: DamperSetting {
            c_min: a.c_min,
            c_max: a.c_max,
        },
    };
    let bar = crate::progress::bar(0, "laws");
    let mut observer = law_progress(&bar);
    let c = qvm_core::vehicle_model::laws::compare_laws(
        &*model,
        &limits,
        &HookeJeevesOptions::default(),
        Some(&mut observer),
    )
    .map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    out.header(&MODEL_LAW_COLUMNS)?;
    for r in std::iter::once(&c.passive)
        .chain(&c.rows)
        .chain(std::iter::once(&c.optimum_row))
    {
        out.row(&model_cells(r))?;
    }
    out.finish()?;
    let failed: Vec<String> = c
        .rows
        .iter()
        .filter(|r| r.measure.f.is_nan())
        .map(|r| format!("{} on {}", r.law, r.system))
        .collect();
    failures(failed, c.rows.len())
}
