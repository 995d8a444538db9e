//! `qvm-cli simulate`: the time series of one system on a road, streamed as CSV.

use crate::args::{
    parse_pair, parse_plant, usage, HalfCarArgs, LawArgs, RoadArgs, SolverArgs, SystemArg,
    VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::progress::TimeProgress;
use crate::CliError;
use clap::Args;
use qvm_core::model::Plant;
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::{simulate_with, Actuator, Sample, SimulationConfig, TireContact};

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub(super) half: HalfCarArgs,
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
    /// The controller samples at this rate (Hz) and holds its command (zero-order hold).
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

pub fn run(a: SimulateArgs) -> Result<(), CliError> {
    if a.half.half_car()? {
        if a.plant == Some(Plant::Linear) {
            return Err(CliError::Usage(
                "--plant linear applies to the quarter car; the half car runs on its non-linear elements"
                    .into(),
            ));
        }
        return super::simulate_half_car::run(&a);
    }
    let road = a.road.road(&DOUBLE_BUMP, Iso8608::default_road())?;
    let t_end = SimulationConfig::end_time(&road, a.t_end);
    let choice = a.law.choice_for(a.system.into())?;
    let config = SimulationConfig {
        system: a.system.into(),
        vehicle: a.vehicle.vehicle()?,
        law: choice.law,
        damper: choice.damper,
        t_end,
        road,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        tire_contact: a.tire_contact.contact(),
        actuator: a.actuator(),
        plant: a.plant.unwrap_or_default(),
        ..Default::default()
    }
    .validated()
    .map_err(|e| usage(&e))?;
    a.vehicle.check_read(&config.vehicle_fields())?;
    let mut out = CsvOut::stdout();
    out.header(&Sample::COLUMNS)?;
    let mut progress = TimeProgress::new(config.t_end, "simulated");
    let summary = simulate_with(&config, &mut |s| {
        progress.at(s.t);
        out.row_f64(&s.values())
    })
    .map_err(|e| usage(&e))?;
    progress.finish();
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
    if let (true, Some(exit)) = (summary.status.is_success(), summary.range_exit) {
        eprintln!("warning: {exit}");
    }
    if summary.status.is_success() {
        Ok(())
    } else {
        Err(CliError::Runtime(summary.explain(&config.solver)))
    }
}
