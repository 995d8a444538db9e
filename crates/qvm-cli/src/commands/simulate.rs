//! `qvm-cli simulate`: the time series of one system on a road, streamed as CSV.

use crate::args::{
    parse_pair, parse_plant, usage, HardwareArgs, LawArgs, ModelArgs, RearArgs, RoadArgs, SeatArgs,
    SolverArgs, SystemArg, TrackArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::progress::TimeProgress;
use crate::CliError;
use clap::Args;
use qvm_core::model::Plant;
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::vehicle_model::{ModelSpec, ReportLine, Stat};
use qvm_core::{Actuator, SimulationConfig, TireContact};

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub(super) model: ModelArgs,
    #[command(flatten)]
    pub(super) seat: SeatArgs,
    #[command(flatten)]
    pub(super) track: TrackArgs,
    #[command(flatten)]
    pub(super) rear: RearArgs,
    /// Suspension system.
    #[arg(long, value_enum, default_value_t = SystemArg::default())]
    pub(super) system: SystemArg,
    #[command(flatten)]
    pub(super) law: LawArgs,
    #[command(flatten)]
    pub(super) road: RoadArgs,
    /// End time, s (default 4, or 1.5 s after the last bump when later; a half car: after
    /// its rear wheel's; a profile road: the time to drive it).
    #[arg(long, allow_negative_numbers = true)]
    pub(super) t_end: Option<f64>,
    /// Output interval, s.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_DT_OUT, allow_negative_numbers = true)]
    pub(super) dt_out: f64,
    #[command(flatten)]
    pub(super) solver: SolverArgs,
    #[command(flatten)]
    pub(super) vehicle: VehicleArgs,
    #[command(flatten)]
    pub(super) hardware: HardwareArgs,
    /// Print solver statistics on stderr.
    #[arg(long)]
    pub(super) stats: bool,
    /// bilateral: the paper's tire, which can pull (F_z < 0 is reported); unilateral: the
    /// wheel leaves the road when F_z would turn negative and flies until it touches down.
    #[arg(long, value_enum, default_value_t = TireArg::Bilateral)]
    pub(super) tire_contact: TireArg,
    /// Largest actuator (active) or ON-state (semi-active) force, N (no limit by default).
    #[arg(long, allow_negative_numbers = true)]
    pub(super) force_limit: Option<f64>,
    /// The controller samples at this rate (Hz) and holds its command (zero-order hold); an
    /// on-off law on an MR damper decides its voltage at each sample.
    #[arg(long, allow_negative_numbers = true)]
    pub(super) sample_rate: Option<f64>,
    /// Time constant of a first-order actuator lag, s.
    #[arg(long, default_value_t = Actuator::default().lag, allow_negative_numbers = true)]
    pub(super) lag: f64,
    /// Semi-active low state C1,C2 (c1 v + c2 v|v|) instead of the passive damper.
    #[arg(long, value_name = "C1,C2", value_parser = parse_pair, allow_hyphen_values = true)]
    pub(super) low_damping: Option<[f64; 2]>,
    #[arg(long, value_parser = parse_plant, help = format!(
        "The plant: non-linear (Eq. 12-14) or linear (their tangent k_s1, c_sh1, k_t1) [default: {}]",
        Plant::default()))]
    pub(super) plant: Option<Plant>,
}

/// Tire contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(super) enum TireArg {
    /// The paper's tire.
    Bilateral,
    /// The tire cannot pull.
    Unilateral,
}

impl TireArg {
    pub(super) fn contact(self) -> TireContact {
        match self {
            TireArg::Bilateral => TireContact::Bilateral,
            TireArg::Unilateral => TireContact::Unilateral,
        }
    }
}

impl SimulateArgs {
    /// The actuator flags.
    pub(super) fn actuator(&self) -> Actuator {
        Actuator {
            force_limit: self.force_limit.unwrap_or(Actuator::default().force_limit),
            sample_rate: self.sample_rate,
            low_damping: self.low_damping.map(|[c1, c2]| (c1, c2)),
            lag: self.lag,
        }
    }
}

/// A report line as `label: name=value ...` (or `label: note`).
fn report_line(line: &ReportLine) -> String {
    let values: Vec<String> = line
        .values
        .iter()
        .map(|(n, v)| match v {
            Stat::Count(c) => format!("{n}={c}"),
            Stat::Value(x) => format!("{n}={}", fmt_f64(*x)),
        })
        .chain(line.note.clone())
        .collect();
    match &line.label {
        Some(l) => format!("{l}: {}", values.join(" ")),
        None => values.join(" "),
    }
}

pub fn run(mut a: SimulateArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let (road, speed, road_right) =
        a.model
            .road_tracks(&a.road, &DOUBLE_BUMP, Iso8608::default_road())?;
    let corner_laws = a.rear.corner_laws()?;
    let base = a.law.spec(a.system.into());
    let mut params = base.params.to_vec();
    params.extend(a.rear.corner_params()?);
    let model = a.model.build(
        &a.vehicle,
        ModelSpec {
            actuator: a.actuator(),
            corner_laws: &corner_laws,
            road,
            speed,
            t_end: a.t_end,
            dt_out: a.dt_out,
            solver: a.solver.options(),
            tire_contact: a.tire_contact.contact(),
            hardware: a.hardware.hardware(&a.vehicle)?,
            plant: a.plant.unwrap_or_default(),
            seat: a.seat.seat,
            seat_y: a.seat.seat_y,
            track: a.track.track,
            track_offset: a.track.track_offset,
            coherence: a.track.coherence,
            road_right,
            params: &params,
            ..base
        },
    )?;
    a.vehicle.check_read(&model.vehicle_reads())?;
    let (_, t_end) = model.wheel_roads().map_err(|e| usage(&e))?;
    let columns = model.columns();
    let mut out = CsvOut::stdout();
    out.header(&columns.iter().map(String::as_str).collect::<Vec<_>>())?;
    let mut progress = TimeProgress::new(t_end, "simulated");
    let report = model
        .stream(
            &mut |row| {
                progress.at(row[0]);
                out.row_f64(row)
            },
            a.stats,
        )
        .map_err(|e| usage(&e))?;
    progress.finish();
    out.finish()?;
    if a.stats {
        for line in &report.stats {
            eprintln!("{}", report_line(line));
        }
    }
    for (corner, loss) in &report.contact_loss {
        if loss.episodes > 0 {
            let whose = corner.map_or("the contact force F_z".to_string(), |c| {
                format!("the {c} wheel's contact force F_z")
            });
            eprintln!(
                "warning: {whose} is negative (the tire would pull on the road) in {} episode(s), {} s in all, first at t = {} s",
                loss.episodes,
                fmt_f64(loss.total_time),
                fmt_f64(loss.first_time.unwrap_or(0.0))
            );
        }
    }
    if let (None, Some(exit)) = (&report.failure, &report.range_exit) {
        eprintln!("warning: {exit}");
    }
    match report.failure {
        None => Ok(()),
        Some(why) => Err(CliError::Runtime(why)),
    }
}
