//! `qvm-cli clairvoyant`: the optimum with the road known in advance (the actuator's force, or
//! the variable damper's `c(t)`), one CSV row per node, and its objective and replays on
//! stderr.

use crate::args::{usage, DamperArgs, HardwareArgs, LimitArgs, ModelArgs, RoadArgs, VehicleArgs};
use crate::output::{fmt_f64, fmt_travel, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::analysis::clairvoyant::{Clairvoyant, SemiActiveClairvoyant, TravelLimit};
use qvm_core::model::DamperSetting;
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::SimulationConfig;

/// Which device the optimum drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum DeviceArg {
    /// An ideal actuator: the force F(t) (a convex QP, a lower bound for any device).
    Actuator,
    /// A variable damper: c(t) in [c_min, c_max], or the share of a measured band
    /// (--damper-tables) (non-convex; the achievable semi-active optimum).
    SemiActive,
}

#[derive(Debug, Args)]
pub struct ClairvoyantArgs {
    /// The device the optimum drives.
    #[arg(long, value_enum, default_value_t = DeviceArg::Actuator)]
    device: DeviceArg,
    #[command(flatten)]
    damper: DamperArgs,
    /// The measured hardware: of it, the optimum takes the semi-active band alone.
    #[command(flatten)]
    hardware: HardwareArgs,
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_ALPHA, allow_negative_numbers = true)]
    alpha: f64,
    /// Interval over which the force is held, s.
    #[arg(long, default_value_t = Clairvoyant::DEFAULT_DT, allow_negative_numbers = true)]
    dt: f64,
    #[command(flatten)]
    limits: LimitArgs,
    #[command(flatten)]
    road: RoadArgs,
    /// End time, s (default 4, or 1.5 s after the last bump when later; a half car: after
    /// its rear wheel's; a profile road: the time to drive it).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// The model: a model of several corners has a force at each corner and minimises the
    /// mean of its corners' objectives (the actuator only).
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(mut a: ClairvoyantArgs) -> Result<(), CliError> {
    a.vehicle.takes_hardware = true;
    let band = band_of(&a)?;
    if !a.model.is_quarter_car() {
        return of_model(&a);
    }
    let road = a.road.road(&DOUBLE_BUMP, Iso8608::default_road())?;
    // The optimum is the linear plant's and replays on the non-linear spring and tire; the
    // passive run that sets the default travel limit reads the damper, and so does a variable
    // damper's default range.
    let mut read = vec!["ms", "mu", "ks1", "ks2", "kt1", "kt2", "kt3"];
    if a.limits.travel()? == TravelLimit::PassivePeak {
        read.extend(["csh1", "csh2"]);
    } else if a.device == DeviceArg::SemiActive {
        // The default range reads it, and on a band the LQR's start's design does.
        read.push("csh1");
    }
    a.vehicle.check_read(&read)?;
    let problem = Clairvoyant {
        vehicle: a.vehicle.vehicle()?,
        alpha: a.alpha,
        t_end: SimulationConfig::end_time(&road, a.t_end),
        road,
        dt: a.dt,
        travel_limit: a.limits.travel()?,
        contact: !a.limits.no_contact,
        force_limit: a.limits.force_limit,
    };
    let damper = DamperSetting::given(a.damper.c_min, a.damper.c_max).map_err(|e| usage(&e))?;
    if a.device == DeviceArg::SemiActive {
        return semi_active(SemiActiveClairvoyant {
            problem,
            damper,
            band,
            ..Default::default()
        });
    }
    if damper != DamperSetting::default() {
        return Err(CliError::Usage(
            "--c-min and --c-max set the variable damper of --device semi-active; the actuator's optimum has no damper".into(),
        ));
    }
    let bar = crate::progress::spinner("solving the clairvoyant QP");
    // Limits that no force meets are a finding about the road, not a usage error: exit 1.
    let r = problem.solve().map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let force = |k: usize| r.force[k.min(r.force.len() - 1)];
    write_nodes(&problem.vehicle, &r.t, &r.road, &r.states, None, &force)?;
    eprintln!(
        "f_star={} travel_limit_m={} iterations={} linear_replay_f={} nonlinear_replay_f={} nonlinear_replay_peak_travel_m={} nonlinear_replay_min_contact_force_N={}",
        fmt_f64(r.f_star),
        fmt_travel(&r.travel_limit),
        r.iterations,
        fmt_f64(r.linear_replay.f),
        fmt_f64(r.nonlinear_replay.f),
        fmt_f64(r.nonlinear_replay.peak_travel),
        fmt_f64(r.nonlinear_replay.min_contact_force)
    );
    Ok(())
}

/// The measured band the optimum takes (the semi-active device's on the quarter car), with
/// every other piece of hardware refused by its flag.
fn band_of(
    a: &ClairvoyantArgs,
) -> Result<Option<std::sync::Arc<qvm_core::model::DamperBand>>, CliError> {
    let h = a.hardware.hardware(&a.vehicle)?;
    let other = [
        ("--damper-table", h.damper.is_some()),
        ("--spring-table", h.spring.is_some()),
        ("--bump-stop", h.stops.bump.is_some()),
        ("--rebound-stop", h.stops.rebound.is_some()),
        ("--mr-damper", h.mr_damper.is_some()),
    ];
    if let Some((flag, _)) = other.iter().find(|o| o.1) {
        return Err(CliError::Usage(format!(
            "invalid {flag} (or its vehicle file's section): the optimum is the linear plant's (k_s1, k_t1, travel limited by --travel-limit); of the measured hardware it takes the semi-active band alone (--damper-tables with --device semi-active)"
        )));
    }
    if h.damper_band.is_some() && (a.device != DeviceArg::SemiActive || !a.model.is_quarter_car()) {
        return Err(CliError::Usage(
            "invalid --damper-tables (or a vehicle file's [[damper_tables]]): a measured band is the variable damper of --device semi-active on the quarter car; the actuator's optimum and a model's of several corners have none".into(),
        ));
    }
    Ok(h.damper_band)
}

/// The semi-active optimum: its nodes with `c(t)` as CSV, its starts and checks on stderr.
fn semi_active(problem: SemiActiveClairvoyant) -> Result<(), CliError> {
    let bar = crate::progress::spinner("solving the semi-active optimum from every start");
    let r = problem.solve().map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let force = |k: usize| r.force(k);
    write_nodes(
        &problem.problem.vehicle,
        &r.t,
        &r.road,
        &r.states,
        Some((&r.damping, r.range().is_some())),
        &force,
    )?;
    for s in &r.starts {
        eprintln!(
            "start={:?} f_start={} violation_start={} f_screened={} violation_screened={}",
            s.label,
            fmt_f64(s.f_start),
            fmt_f64(s.violation_start),
            fmt_f64(s.f),
            fmt_f64(s.violation)
        );
    }
    for why in &r.skipped_starts {
        eprintln!("note: no start from the law {why}");
    }
    eprintln!(
        "f={} best_start={:?} violation={} {} travel_limit_m={} iterations={} linear_replay_f={} linear_replay_peak_travel_m={} linear_replay_min_contact_force_N={} nonlinear_replay_f={} halved_dt_f={}",
        fmt_f64(r.f),
        r.best_start,
        fmt_f64(r.violation),
        r.range().map_or("damper=band".into(), |d| format!(
            "c_min={} c_max={}",
            fmt_f64(d.c_min),
            fmt_f64(d.c_max)
        )),
        fmt_travel(&r.travel_limit),
        r.iterations,
        fmt_f64(r.linear_replay.f),
        fmt_f64(r.linear_replay.peak_travel),
        fmt_f64(r.linear_replay.min_contact_force),
        fmt_f64(r.nonlinear_replay.f),
        r.halved_f.map_or("none".into(), fmt_f64)
    );
    Ok(())
}

/// One CSV row per node: the state, the damping held from it (where given), the device force
/// `force(k)` and what follows from them on the linear plant.
fn write_nodes(
    v: &qvm_core::Vehicle,
    t: &[f64],
    road: &[f64],
    states: &[[f64; 4]],
    damping: Option<(&[f64], bool)>,
    force: &dyn Fn(usize) -> f64,
) -> Result<(), CliError> {
    let mut header = vec![
        "t_s",
        "road_m",
        "suspension_travel_m",
        "body_velocity_m_s",
        "tire_deflection_m",
        "wheel_velocity_m_s",
    ];
    // The command held: c on a range, the share of a measured band on one.
    if let Some((_, range)) = damping {
        header.push(if range { "damping_N_s_m" } else { "band_share" });
    }
    header.extend([
        "force_N",
        "body_acceleration_m_s2",
        "wheel_acceleration_m_s2",
        "contact_force_N",
    ]);
    let mut out = CsvOut::stdout();
    out.header(&header)?;
    for (k, x) in states.iter().enumerate() {
        let (f, fs) = (force(k), v.ks1 * x[0]);
        let mut row = vec![t[k], road[k], x[0], x[1], x[2], x[3]];
        if let Some((c, _)) = damping {
            row.push(c[k.min(c.len() - 1)]);
        }
        row.extend([
            f,
            (-fs + f) / v.ms,
            (fs - f - v.kt1 * x[2]) / v.mu,
            v.static_tire_load() - v.kt1 * x[2],
        ]);
        out.row(&row.into_iter().map(fmt_f64).collect::<Vec<_>>())?;
    }
    out.finish()
}

/// The optimum of a model of several corners through the door for vehicle models: one force
/// per corner, one CSV row per node with each corner's road, travel and force.
fn of_model(a: &ClairvoyantArgs) -> Result<(), CliError> {
    use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
    use qvm_core::vehicle_model::ModelSpec;
    if a.device == DeviceArg::SemiActive {
        return Err(CliError::Usage(
            "--device semi-active: the semi-active optimum is the quarter car's; a model of several corners has the actuator's".into(),
        ));
    }
    if DamperSetting::given(a.damper.c_min, a.damper.c_max).map_err(|e| usage(&e))?
        != DamperSetting::default()
    {
        return Err(CliError::Usage(
            "--c-min and --c-max set the variable damper of --device semi-active; the actuator's optimum has no damper".into(),
        ));
    }
    let (road, speed) = a
        .model
        .road(&a.road, &DOUBLE_BUMP, Iso8608::default_road())?;
    let model = a.model.build(
        &a.vehicle,
        ModelSpec {
            road,
            speed,
            t_end: a.t_end,
            alpha: a.alpha,
            ..Default::default()
        },
    )?;
    // The optimum's plant is the linear one: the masses, the springs' and tires' rates.
    a.vehicle.check_read(&["ms", "mu", "ks1", "kt1"])?;
    let limits = OptimumLimits {
        dt: a.dt,
        travel: a.limits.travel()?,
        contact: !a.limits.no_contact,
        force_limit: a.limits.force_limit,
    };
    let bar = crate::progress::spinner("solving the clairvoyant QP");
    let r = optimum(&*model, &limits).map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let mut header = vec!["t_s".to_string()];
    for what in ["road_m", "suspension_travel_m", "force_N"] {
        header.extend(model.corners().iter().map(|c| format!("{c}_{what}")));
    }
    let mut out = CsvOut::stdout();
    out.header(&header.iter().map(String::as_str).collect::<Vec<_>>())?;
    for (k, t) in r.t.iter().enumerate() {
        let mut row = vec![*t];
        row.extend(r.roads.iter().map(|z| z[k]));
        row.extend(r.travel.iter().map(|d| d[k]));
        row.extend(r.forces.iter().map(|f| f[k.min(f.len() - 1)]));
        if !out.row_f64(&row) {
            break;
        }
    }
    out.finish()?;
    eprintln!(
        "f_star={} travel_limit_m={} iterations={} replay_f={} replay_peak_travel_m={}",
        fmt_f64(r.f_star),
        fmt_travel(&r.travel_limit),
        r.iterations,
        fmt_f64(r.replay_f),
        fmt_f64(r.replay_peak_travel)
    );
    Ok(())
}
