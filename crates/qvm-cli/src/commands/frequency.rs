//! `qvm-cli frequency`: the frequency response of a linear model from the road, and its modes.

use crate::args::{positive_bound, usage, GainArgs, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::analysis::frequency::{frequency_response, log_frequencies, modes, DEFAULT_BAND};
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
    // Passive-linear's own laws, or the linear parts of the active system's (no damper).
    let vehicle = match system {
        SystemKind::PassiveLinear => a
            .vehicle
            .vehicle_for(&[qvm_core::model::ElementForm::Linear])?,
        _ => {
            a.vehicle.check_read(&["ms", "mu", "ks1", "kt1"])?;
            a.vehicle.vehicle()?
        }
    };
    let g = a.gains.gains_for(system)?;
    let f = log_frequencies(f_min, f_max, a.frequencies);
    let rows = frequency_response(system, &vehicle, g, &f).map_err(|e| usage(&e))?;
    for (name, m) in ["body bounce", "wheel hop"]
        .iter()
        .zip(modes(system, &vehicle, g).map_err(|e| usage(&e))?)
    {
        eprintln!(
            "{name}: natural frequency {:.4} Hz, damping ratio {:.4}",
            m.natural_frequency, m.damping_ratio
        );
    }
    let mut out = CsvOut::stdout();
    out.header(&[
        "f_Hz",
        "body_displacement_gain",
        "body_displacement_phase_deg",
        "body_acceleration_gain_1_s2",
        "body_acceleration_phase_deg",
        "suspension_travel_gain",
        "suspension_travel_phase_deg",
        "tire_force_gain_N_m",
        "tire_force_phase_deg",
    ])?;
    for p in rows {
        let mut cells = vec![fmt_f64(p.f)];
        for h in [
            p.body_displacement,
            p.body_acceleration,
            p.suspension_travel,
            p.tire_force,
        ] {
            cells.push(fmt_f64(h.norm()));
            cells.push(fmt_f64(h.arg().to_degrees()));
        }
        out.row(&cells)?;
    }
    out.finish()
}
