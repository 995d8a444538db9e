//! `qvm-cli device`: a dyno test of a suspension element, its force against displacement and
//! velocity as CSV.

use crate::args::{parse_numbers, usage, HardwareArgs, SystemArg, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::analysis::dyno::{dyno, DynoElement, Stroke};
use qvm_core::SimulationConfig;

#[derive(Debug, Args)]
pub struct DeviceArgs {
    /// The element: damper, spring, variable-damper or mr-damper (the run's --mr-damper).
    #[arg(long, default_value = DynoElement::DEFAULT.name())]
    element: String,
    /// The system whose element laws the element follows (passive-linear: Eq. 7-9; the others
    /// Eq. 12-14).
    #[arg(long, value_enum, default_value_t = SystemArg::of(DynoElement::DEFAULT_SYSTEM).expect("every system has a flag"))]
    system: SystemArg,
    /// The stroke's amplitude, m.
    #[arg(long, default_value_t = Stroke::default().amplitude, allow_negative_numbers = true)]
    amplitude: f64,
    /// The stroke's frequency, Hz.
    #[arg(long, default_value_t = Stroke::default().frequency, allow_negative_numbers = true)]
    frequency: f64,
    /// Cycles driven.
    #[arg(long, default_value_t = Stroke::default().cycles, allow_negative_numbers = true)]
    cycles: f64,
    /// Samples per cycle.
    #[arg(long, default_value_t = Stroke::default().points)]
    points: usize,
    /// Command levels: a variable damper's damping, N s/m, or an MR damper's voltage, V (default
    /// the range's ends).
    #[arg(long, value_name = "C,C,...", value_parser = parse_numbers, allow_hyphen_values = true)]
    levels: Option<std::vec::Vec<f64>>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "The variable damper's least damping, N s/m [default: {} c_sh1]",
        qvm_core::model::DamperRange::LOW_FRACTION))]
    c_min: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "The variable damper's most damping, N s/m [default: {} c_sh1]",
        qvm_core::model::DamperRange::HIGH_FRACTION))]
    c_max: Option<f64>,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    hardware: HardwareArgs,
}

pub fn run(mut a: DeviceArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let element: DynoElement = a.element.parse().map_err(|e| usage(&e))?;
    let hardware = a.hardware.hardware(&a.vehicle)?;
    let config = SimulationConfig {
        system: a.system.into(),
        vehicle: a.vehicle.vehicle()?,
        damper: qvm_core::model::DamperSetting {
            c_min: a.c_min,
            c_max: a.c_max,
        },
        hardware,
        ..Default::default()
    };
    let reads: Vec<&str> = match element {
        DynoElement::Spring => config
            .vehicle_fields()
            .into_iter()
            .filter(|k| k.starts_with("ks"))
            .collect(),
        DynoElement::Damper => config
            .vehicle_fields()
            .into_iter()
            .filter(|k| k.starts_with("csh"))
            .collect(),
        DynoElement::VariableDamper => vec!["csh1"],
        DynoElement::MrDamper | DynoElement::DamperBand => vec![],
    };
    a.vehicle.check_read(&reads)?;
    let stroke = Stroke {
        amplitude: a.amplitude,
        frequency: a.frequency,
        cycles: a.cycles,
        points: a.points,
    };
    let rows = dyno(
        &config,
        element,
        stroke,
        a.levels.as_deref().unwrap_or_default(),
    )
    .map_err(|e| usage(&e))?;
    let mut header = vec!["time_s", "displacement_m", "velocity_m_s", "force_N"];
    header.extend(element.level_column());
    let mut out = CsvOut::stdout();
    out.header(&header)?;
    for r in &rows {
        let mut row = vec![r.time, r.displacement, r.velocity, r.force];
        row.extend(r.level);
        out.row(&row.iter().map(|v| fmt_f64(*v)).collect::<Vec<_>>())?;
    }
    out.finish()
}
