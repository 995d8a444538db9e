//! `qvm-cli frequency`: the frequency response of a linear vehicle model from the road, and
//! its modes (any model through [`VehicleModel::linear_model`]).

use crate::args::{positive_bound, usage, GainArgs, ModelArgs, SeatArgs, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::analysis::frequency::{log_frequencies, DEFAULT_BAND};
use qvm_core::vehicle_model::ModelSpec;
use qvm_core::SystemKind;

/// A linear system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum LinearArg {
    /// Passive linear (Eq. 21).
    PassiveLinear,
    /// The active law with the linear parts of the spring and tire.
    Active,
}

#[derive(Debug, Args)]
pub struct FrequencyArgs {
    /// The linear system.
    #[arg(long, value_enum, default_value_t = LinearArg::PassiveLinear)]
    system: LinearArg,
    #[command(flatten)]
    gains: GainArgs,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = DEFAULT_BAND.0, allow_negative_numbers = true)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = DEFAULT_BAND.1, allow_negative_numbers = true)]
    f_max: f64,
    /// Number of frequencies, logarithmically spaced.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_BAND.2)]
    frequencies: usize,
    /// The old name of --frequencies, refused with a pointer to it.
    #[arg(long, hide = true)]
    points: Option<String>,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    seat: SeatArgs,
    /// A model whose wheels follow one another (half-car): the speed, m/s, at which the rear
    /// wheel meets the front's road a wheelbase later.
    #[arg(long, allow_negative_numbers = true)]
    speed: Option<f64>,
}

pub fn run(a: FrequencyArgs) -> Result<(), CliError> {
    let system = match a.system {
        LinearArg::PassiveLinear => SystemKind::PassiveLinear,
        LinearArg::Active => SystemKind::Active,
    };
    if a.points.is_some() {
        return Err(CliError::Usage(
            "invalid --points: frequency counts its frequencies with --frequencies N (--points is sweep's design file)".into(),
        ));
    }
    let f_min = positive_bound("--f-min", a.f_min)?;
    let f_max = positive_bound("--f-max", a.f_max)?;
    if f_max <= f_min || a.frequencies < 2 {
        return Err(CliError::Usage(format!(
            "invalid --f-min/--f-max/--frequencies: need f_min < f_max and at least 2 frequencies, got {f_min}, {f_max}, {}",
            a.frequencies
        )));
    }
    qvm_core::analysis::frequency::check_frequency_count(a.frequencies).map_err(|e| usage(&e))?;
    let g = a.gains.gains_for(system)?;
    // Passive-linear's own laws, or the linear parts of the active system's (no damper).
    match system {
        SystemKind::PassiveLinear => a
            .vehicle
            .check_forms(&[qvm_core::model::ElementForm::Linear])?,
        _ => a.vehicle.check_read(&["ms", "mu", "ks1", "kt1"])?,
    }
    let gains = [("bs", g.bs), ("bu", g.bu)];
    let model = a.model.build(
        &a.vehicle,
        ModelSpec {
            system,
            params: if system.uses_gains() { &gains } else { &[] },
            seat: a.seat.seat,
            seat_y: a.seat.seat_y,
            ..Default::default()
        },
    )?;
    let linear = model.linear_model().map_err(|e| usage(&e))?;
    let f = log_frequencies(f_min, f_max, a.frequencies);
    let rows = linear.response(a.speed, &f).map_err(|e| usage(&e))?;
    for m in linear.modes() {
        eprintln!(
            "{}: natural frequency {:.4} Hz, damping ratio {:.4}",
            m.name, m.natural_frequency, m.damping_ratio
        );
    }
    let mut header = vec!["f_Hz".to_string()];
    for o in &linear.outputs {
        header.push(format!("{}_gain{}", o.name, o.gain_unit));
        header.push(format!("{}_phase_deg", o.name));
    }
    let mut out = CsvOut::stdout();
    out.header(&header.iter().map(String::as_str).collect::<Vec<_>>())?;
    for p in rows {
        let mut cells = vec![fmt_f64(p.f)];
        for h in p.gains {
            cells.push(fmt_f64(h.norm()));
            cells.push(fmt_f64(h.arg().to_degrees()));
        }
        out.row(&cells)?;
    }
    out.finish()
}
