//! `qvm-cli sweep`: a design study, one CSV row of metrics per point, streamed.

use crate::args::{
    half_car_vehicle, usage, HardwareArgs, LawArgs, ModelArgs, RoadArgs, SeatArgs, SolverArgs,
    SystemArg, TrackArgs, VehicleArgs,
};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::road::Iso8608;
use qvm_core::road::DOUBLE_BUMP;
use qvm_core::sweep::{
    grid, parameter_names_all, sweep_part, GivenLaw, HalfCarFrame, Metric, ModelFrame, Point,
    SweepBase, Value, DEFAULT_METRICS,
};
use qvm_core::SimulationConfig;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// An axis NAME=LO:HI:N (N values from LO to HI) or NAME=V1,V2,... (numbers or names:
    /// system=active,semi-active, class=A,C,E); repeatable, the grid is their product (the
    /// first axis varies slowest).
    #[arg(long, value_name = "NAME=VALUES", conflicts_with = "points")]
    param: Vec<String>,
    /// The points as a CSV file whose header names the parameters (a design, such as a Sobol
    /// sample), instead of --param; an empty cell leaves that parameter out of its point.
    #[arg(long, value_name = "FILE.csv")]
    points: Option<PathBuf>,
    /// The metrics, comma-separated: f, a_w, vdv, mtvv, tire_load_ratio,
    /// peak_body_acceleration, max_travel, contact_loss_time, device_energy, nfev (and, for a
    /// unilateral tire in Python, airborne_time).
    #[arg(long, default_value_t = DEFAULT_METRICS.map(|m| m.name()).join(","))]
    metric: String,
    /// The system of every point (a `system` parameter overrides it).
    #[arg(long, value_enum,
        default_value_t = SystemArg::default())]
    system: SystemArg,
    #[command(flatten)]
    law: LawArgs,
    #[command(flatten)]
    road: RoadArgs,
    /// End time, s (default 4, or 1.5 s after the last bump when later; a profile road: the
    /// time to drive it).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    /// Output interval, s.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_DT_OUT, allow_negative_numbers = true)]
    dt_out: f64,
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_ALPHA, allow_negative_numbers = true)]
    alpha: f64,
    /// Worker threads (all cores by default).
    #[arg(long)]
    threads: Option<usize>,
    /// SIMD lanes for the quarter car's runs of the passive damper, the actuator with the
    /// skyhook, groundhook, hybrid or LQR law, or the paper's on-off damper (no lag): auto (the
    /// widest the CPU has), 1 (each run alone), 4 or 8. Every width gives the same bits.
    /// [default: auto]
    #[arg(long, value_parser = crate::args::parse_lanes)]
    lanes: Option<qvm_core::ode::LaneWidth>,
    #[command(flatten)]
    solver: SolverArgs,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    hardware: HardwareArgs,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    seat: SeatArgs,
    #[command(flatten)]
    track: TrackArgs,
}

/// A value as given: a number where it parses as one, else a name.
fn value(s: &str) -> Value {
    s.trim()
        .parse::<f64>()
        .map_or_else(|_| Value::Name(s.trim().to_string()), Value::Number)
}

/// `NAME=LO:HI:N` or `NAME=V1,V2,...` as an axis.
fn axis(spec: &str) -> Result<(String, Vec<Value>), CliError> {
    let bad = |why: &str| CliError::Usage(format!("invalid --param '{spec}': {why}"));
    let (name, values) = spec
        .split_once('=')
        .ok_or_else(|| bad("expected NAME=LO:HI:N or NAME=V1,V2,..."))?;
    let name = name.trim().to_string();
    if !parameter_names_all().contains(&name.as_str()) {
        return Err(bad(&format!(
            "unknown parameter '{name}': expected one of {}",
            parameter_names_all().join(", ")
        )));
    }
    let parts: Vec<&str> = values.split(':').collect();
    if parts.len() == 3 {
        let num = |p: &str| {
            p.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(&format!("'{p}' is not a finite number")))
        };
        let (lo, hi) = (num(parts[0])?, num(parts[1])?);
        let n: usize = parts[2]
            .trim()
            .parse()
            .ok()
            .filter(|n| *n >= 1 && *n <= qvm_core::sweep::MAX_POINTS)
            .ok_or_else(|| bad("N must be a whole number from 1 to 2^24"))?;
        if n == 1 && lo != hi {
            return Err(bad(
                "N = 1 takes one value: give LO:LO:1, or N >= 2 to reach HI",
            ));
        }
        let values = (0..n)
            .map(|k| {
                let x = if n == 1 {
                    lo
                } else {
                    lo + (hi - lo) * k as f64 / (n - 1) as f64
                };
                Value::Number(x)
            })
            .collect();
        return Ok((name, values));
    }
    if values.trim().is_empty() {
        return Err(bad("no values"));
    }
    Ok((name, values.split(',').map(value).collect()))
}

/// The points of a CSV design: its header names the parameters.
fn read_points(path: &PathBuf) -> Result<(Vec<String>, Vec<Point>), CliError> {
    let where_ = |line: u64| format!("{}:{line}", path.display());
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| CliError::Usage(format!("invalid --points {}: {e}", path.display())))?;
    let names: Vec<String> = reader
        .headers()
        .map_err(|e| CliError::Usage(format!("invalid --points {}: {e}", where_(1))))?
        .iter()
        .map(str::to_string)
        .collect();
    for n in &names {
        if !parameter_names_all().contains(&n.as_str()) {
            return Err(CliError::Usage(format!(
                "invalid --points {}: unknown parameter '{n}' in the header: expected names among {}",
                where_(1),
                parameter_names_all().join(", ")
            )));
        }
    }
    let mut points = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let record = record.map_err(|e| {
            CliError::Usage(format!("invalid --points {}: {e}", where_(i as u64 + 2)))
        })?;
        points.push(
            // An empty cell is a parameter that does not apply at this point (bs where the
            // system is passive): the point leaves it out.
            names
                .iter()
                .cloned()
                .zip(record.iter())
                .filter(|(_, cell)| !cell.trim().is_empty())
                .map(|(n, cell)| (n, value(cell)))
                .collect(),
        );
        if points.len() > qvm_core::sweep::MAX_POINTS {
            return Err(CliError::Usage(format!(
                "invalid --points {}: more than 2^24 points",
                path.display()
            )));
        }
    }
    if points.is_empty() {
        return Err(CliError::Usage(format!(
            "invalid --points {}: no points",
            path.display()
        )));
    }
    Ok((names, points))
}

pub fn run(mut a: SweepArgs) -> Result<(), CliError> {
    // The vehicle file's hardware sections are this command's.
    a.vehicle.takes_hardware = true;
    let metrics: Vec<Metric> = a
        .metric
        .split(',')
        .map(|m| {
            m.trim()
                .parse()
                .map_err(|e| CliError::Usage(format!("invalid --metric: {e}")))
        })
        .collect::<Result<_, _>>()?;
    let (names, points) = match &a.points {
        Some(path) => read_points(path)?,
        None => {
            if a.param.is_empty() {
                return Err(CliError::Usage(
                    "invalid --param: give at least one axis (or --points FILE.csv)".into(),
                ));
            }
            let axes: Vec<_> = a.param.iter().map(|p| axis(p)).collect::<Result<_, _>>()?;
            let names = axes.iter().map(|(n, _)| n.clone()).collect();
            (names, grid(&axes).map_err(|e| usage(&e))?)
        }
    };
    // One axis per parameter: a name given twice would leave one of its values unused.
    if let Some(twice) = names
        .iter()
        .enumerate()
        .find_map(|(i, n)| names[..i].contains(n).then_some(n))
    {
        let flag = if a.points.is_some() {
            "--points"
        } else {
            "--param"
        };
        return Err(CliError::Usage(format!(
            "invalid {flag}: '{twice}' is named twice; give each parameter once, with all its values"
        )));
    }
    // A road flag whose quantity is also swept would be overridden at every point (a class
    // sets gd_n0).
    let iso = &a.road.iso;
    for axis in &names {
        let sets: &[&str] = match axis.as_str() {
            "class" | "gd_n0" => &["class", "gd_n0"],
            other => &[other],
        };
        if let Some(flag) = sets.iter().find(|n| iso.is_given(n)) {
            let flag = format!("--{}", flag.replace('_', "-"));
            return Err(CliError::Usage(format!(
                "invalid {flag}: the sweep varies {axis} at every point, which replaces it; leave {flag} out, or the axis"
            )));
        }
    }
    // A sweep's points run on the quarter car, on a half car's frame (sweep::HalfCarFrame),
    // or on any other model through the one door (sweep::ModelFrame).
    let quarter = a.model.is_quarter_car();
    let half_car = a.model.model == "half-car";
    let door = !quarter && !half_car;
    if !door {
        for (given, flag) in [
            (a.seat.seat_y.is_some(), "--seat-y"),
            (a.track.track.is_some(), "--track"),
            (a.track.track_offset.is_some(), "--track-offset"),
            (a.track.coherence.is_some(), "--coherence"),
        ] {
            if given {
                return Err(CliError::Usage(format!(
                    "invalid {flag}: applies to a model with two tracks (--model full-car)"
                )));
            }
        }
    }
    if quarter && a.seat.seat.is_some() {
        return Err(CliError::Usage(
            "invalid --seat: applies to a model with a body (half-car, full-car); the quarter car has one corner".into(),
        ));
    }
    let (road_args, speed) = if a.model.info().follows {
        a.road.half_car_split(&DOUBLE_BUMP)?
    } else {
        (a.road.clone(), None)
    };
    let road = road_args.road(&DOUBLE_BUMP, Iso8608::default_road())?;
    let swept = road_args.swept(&DOUBLE_BUMP, Iso8608::default_road())?;
    let frame = if half_car {
        Some(HalfCarFrame {
            vehicle: half_car_vehicle(&a.vehicle)?,
            speed,
            seat: a.seat.seat,
        })
    } else {
        None
    };
    let model = if door {
        Some(ModelFrame {
            vehicle: a.vehicle.keys()?,
            speed,
            seat: a.seat.seat,
            seat_y: a.seat.seat_y,
            track: a.track.track,
            track_offset: a.track.track_offset,
            coherence: a.track.coherence,
            ..ModelFrame::of(a.model.info())
        })
    } else {
        None
    };
    // The law flags apply to every point they fit, and are refused if they fit none.
    let law = GivenLaw {
        law: a.law.law.clone(),
        params: a
            .law
            .given_values()
            .into_iter()
            .map(|(n, v)| (n.to_string(), v))
            .collect(),
        c_min: a.law.damper.c_min,
        c_max: a.law.damper.c_max,
    };
    let mut hardware = a.hardware.hardware(&a.vehicle)?;
    // A variable damper's band fits a point by the point's law, and is checked there.
    let band = hardware.damper_band.take();
    let mut base = SweepBase {
        config: SimulationConfig {
            system: a.system.into(),
            // A half car's or another model's vehicle is its frame's (its file was read above).
            vehicle: if !quarter {
                qvm_core::Vehicle::paper()
            } else {
                a.vehicle.vehicle()?
            },
            t_end: SimulationConfig::end_time(&road, a.t_end),
            road,
            dt_out: a.dt_out,
            alpha: a.alpha,
            solver: a.solver.options(),
            hardware,
            ..Default::default()
        }
        .validated()
        .map(|mut c| {
            c.hardware.damper_band = band;
            c
        })
        .map_err(|e| usage(&e))?,
        law,
        road: swept,
        t_end: a.t_end,
        half_car: frame,
        model,
        lanes: Default::default(),
    };
    // An error about a swept parameter names its axis (or the design's column), not a flag.
    let source = match &a.points {
        Some(path) => format!("--points {} column", path.display()),
        None => "--param".to_string(),
    };
    let named = |e: qvm_core::QvmError| match &e {
        qvm_core::QvmError::Inconsistent { field, reason }
            if names.contains(field)
                && (reason.starts_with("point ") || reason.starts_with("no point's run")) =>
        {
            CliError::Usage(format!("invalid {source} {field}: {reason}"))
        }
        _ => usage(&e),
    };
    // The vehicle flags must be read by some point's run, as the swept parameters must.
    let read = qvm_core::sweep::check(&base, &points).map_err(named)?;
    a.vehicle.check_read(&read)?;
    base.lanes = qvm_core::run::lane_width(a.lanes, || base.lanes_apply(&points, &metrics))
        .map_err(|e| usage(&e))?;
    let mut out = CsvOut::stdout();
    let columns = base.columns(&metrics);
    let mut header: Vec<&str> = names.iter().map(String::as_str).collect();
    header.extend(columns.iter().map(String::as_str));
    header.push("status");
    // The header goes out with the first rows: a point refused before any runs leaves no
    // output but the error.
    let mut header_written = false;
    let bar = crate::progress::bar(points.len() as u64, "points");
    let mut next = 0usize;
    let mut failed = 0usize;
    // A write that fails (the reader closed the pipe) stops the sweep with its own error.
    let mut write_error: Option<CliError> = None;
    // The points were checked above: they are run without a second check.
    let result = sweep_part(&base, &points, &metrics, a.threads, &mut |rows| {
        if !header_written {
            header_written = true;
            if let Err(e) = out.header(&header) {
                write_error = Some(e);
                return Err(qvm_core::QvmError::Inconsistent {
                    field: "output".into(),
                    reason: "the output stopped".into(),
                });
            }
        }
        for row in rows {
            let mut cells: Vec<String> = names
                .iter()
                .map(|n| {
                    points[next]
                        .iter()
                        .find(|(k, _)| k == n)
                        .map_or(String::new(), |(_, v)| v.to_string())
                })
                .collect();
            cells.extend(row.values.iter().map(|v| fmt_f64(*v)));
            cells.push(
                row.failure
                    .as_deref()
                    .map_or_else(|| "success".into(), crate::args::flags_of),
            );
            failed += usize::from(row.failure.is_some());
            next += 1;
            if let Err(e) = out.row(&cells) {
                write_error = Some(e);
                return Err(qvm_core::QvmError::Inconsistent {
                    field: "output".into(),
                    reason: "the output stopped".into(),
                });
            }
        }
        bar.set_position(next as u64);
        Ok(())
    });
    bar.finish_and_clear();
    if let Some(e) = write_error {
        return Err(e);
    }
    result.map_err(|e| usage(&e))?;
    out.finish()?;
    if failed > 0 {
        return Err(CliError::Runtime(format!(
            "{failed} of {} points failed numerically (their status column says why)",
            points.len()
        )));
    }
    Ok(())
}
