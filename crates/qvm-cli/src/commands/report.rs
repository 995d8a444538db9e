//! `qvm-cli report`: one markdown file with SVG figures comparing passive, active and
//! semi-active on the paper's bumps and on an ISO 8608 road.

use super::report_markdown::{write_report, Settings};
use crate::args::{
    usage, GainArgs, HardwareArgs, IsoArgs, ModelArgs, SeatArgs, SolverArgs, VehicleArgs,
};
use crate::output::fmt_short;
use crate::CliError;
use clap::Args;
use qvm_core::road::{Iso8608, RoadInput};
use qvm_core::vehicle_model::ModelSpec;
use qvm_core::SystemKind;

#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The markdown file to write (figures go beside it).
    #[arg(long, default_value = "report.md")]
    out: std::path::PathBuf,
    #[command(flatten)]
    gains: GainArgs,
    /// The ISO 8608 road's settings (the report uses both the double bump and this road).
    #[command(flatten)]
    road: IsoArgs,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    seat: SeatArgs,
    #[command(flatten)]
    hardware: HardwareArgs,
}

pub fn run(mut a: ReportArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let hardware = a.hardware.hardware(&a.vehicle)?;
    HardwareArgs::refuse_band(&hardware, "report")?;
    let command = std::env::args()
        .map(|s| if s.contains(' ') { format!("'{s}'") } else { s })
        .collect::<Vec<_>>()
        .join(" ");
    let law = a.gains.skyhook()?;
    let gains = (law.values[0], law.values[1]);
    let solver = a.solver.options();
    let spec = a.road.iso(Iso8608::default_road())?;
    let road = RoadInput::from(spec.realise().map_err(|e| usage(&e))?);
    // The report runs the model on the double bump and on the ISO road (read by distance,
    // under a half car's rear wheel too).
    let given = [("bs", gains.0), ("bu", gains.1)];
    let on = |road: RoadInput| {
        a.model.build_compared(
            &a.vehicle,
            ModelSpec {
                system: SystemKind::Active,
                params: &given,
                road,
                solver,
                seat: a.seat.seat,
                seat_y: a.seat.seat_y,
                hardware: hardware.clone(),
                ..Default::default()
            },
            &super::report_markdown::SYSTEMS,
        )
    };
    let (bumps, iso) = (on(RoadInput::double_bump())?, on(road)?);
    // The vehicle flags must be read by one of the report's systems.
    let read: Vec<&str> = super::report_markdown::SYSTEMS
        .iter()
        .flat_map(|s| bumps.on_system(*s).vehicle_reads())
        .collect();
    a.vehicle.check_read(&read)?;
    let class = a
        .road
        .class
        .clone()
        .unwrap_or_else(|| format!("{:?}", Iso8608::DEFAULT_CLASS));
    let description = format!(
        "ISO 8608 class {class} (Gd(n0) {} m³, waviness {}), {} m at {} m/s{}, seed {}, band {} to {} cycles/m",
        fmt_short(spec.gd_n0),
        fmt_short(spec.waviness),
        fmt_short(spec.length),
        fmt_short(spec.speed),
        spec.speed_end
            .map_or(String::new(), |v| format!(" to {} m/s", fmt_short(v))),
        spec.seed,
        fmt_short(spec.n_min),
        fmt_short(spec.n_max)
    );
    let settings = Settings {
        gains,
        solver: &solver,
        actuator: &qvm_core::model::Actuator::default(),
        iso_description: &description,
        command: &command,
    };
    for path in write_report(&a.out, &*bumps, &*iso, &settings)? {
        eprintln!("{path}");
    }
    Ok(())
}
