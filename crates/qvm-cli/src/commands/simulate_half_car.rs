//! `qvm-cli simulate --model half-car`: the half car's time series as CSV, its per-axle
//! report with --stats.

use super::simulate::SimulateArgs;
use crate::args::{half_car_vehicle, usage};
use crate::output::{fmt_f64, CsvOut};
use crate::progress::spinner;
use crate::CliError;
use qvm_core::half_car::{
    seat_comfort, simulate_half_car, Axle, AxleSettings, HalfCarConfig, HalfCarSample,
};
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::SystemKind;

/// Run the half car of `a`: both axles take `--system`, `--law` and the device flags, the
/// rear `--rear-system` and `--rear-law` when given; each flag applies to every axle it can.
pub fn run(a: &SimulateArgs) -> Result<(), CliError> {
    let (road, speed) = a
        .road
        .half_car_road(&DOUBLE_BUMP, Iso8608::default_road())?;
    let vehicle = half_car_vehicle(&a.vehicle)?;
    let given = a.law.given_values();
    let settings = AxleSettings {
        system: a.system.into(),
        law: a.law.law.as_deref(),
        rear_system: a.half.rear_system.map(SystemKind::from),
        rear_law: a.half.rear_law.as_deref(),
        params: &given,
        c_min: a.law.damper.c_min,
        c_max: a.law.damper.c_max,
        actuator: a.actuator(),
    };
    let [front, rear] = settings.setups().map_err(|e| usage(&e))?;
    let config = HalfCarConfig {
        vehicle,
        front,
        rear,
        t_end: a.t_end,
        road,
        speed,
        dt_out: a.dt_out,
        solver: a.solver.options(),
        alpha: HalfCarConfig::default().alpha,
        tire_contact: a.tire_contact.contact(),
        seat: a.half.model_seat.seat(),
    }
    .validated()
    .map_err(|e| usage(&e))?;
    let bar = spinner("simulating the half car");
    let run = simulate_half_car(&config).map_err(|e| usage(&e))?;
    bar.finish_and_clear();
    let mut out = CsvOut::stdout();
    let columns = HalfCarSample::columns();
    out.header(&columns.iter().map(String::as_str).collect::<Vec<_>>())?;
    for s in &run.samples {
        if !out.row_f64(&s.values()) {
            break;
        }
    }
    out.finish()?;
    let summary = &run.summary;
    if a.stats {
        eprintln!(
            "nfev={} accepted={} rejected={} objective={}",
            summary.stats.nfev,
            summary.stats.naccept,
            summary.stats.nreject,
            fmt_f64(summary.objective)
        );
        for axle in Axle::BOTH {
            let s = &summary.axles[axle.index()];
            eprintln!(
                "{name}: switches={} slides={} sliding_s={} contact_loss_s={} airborne_s={} peak_travel_m={} peak_tire_force_N={} dissipated_J={} injected_J={}",
                s.switches,
                s.slides,
                fmt_f64(s.sliding_time),
                fmt_f64(s.contact_loss.total_time),
                fmt_f64(s.airborne.total_time),
                fmt_f64(s.peak_travel),
                fmt_f64(s.peak_tire_force),
                fmt_f64(s.device.dissipated),
                fmt_f64(s.device.injected),
                name = axle.name(),
            );
        }
        match seat_comfort(&run.samples) {
            Ok(c) => eprintln!(
                "seat: a_w_vertical_m_s2={} a_w_pitch_rad_s2={} a_v_m_s2={}",
                fmt_f64(c.vertical.a_w),
                fmt_f64(c.pitch.a_w),
                fmt_f64(c.combined)
            ),
            Err(e) => eprintln!("seat: no ISO 2631 values: {e}"),
        }
    }
    for axle in Axle::BOTH {
        let loss = &summary.axles[axle.index()].contact_loss;
        if loss.episodes > 0 {
            eprintln!(
                "warning: the {} wheel's contact force F_z is negative (the tire would pull on the road) in {} episode(s), {} s in all, first at t = {} s",
                axle.name(),
                loss.episodes,
                fmt_f64(loss.total_time),
                fmt_f64(loss.first_time.unwrap_or(0.0))
            );
        }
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
