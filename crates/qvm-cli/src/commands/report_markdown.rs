//! The report's markdown: passive, active and semi-active side by side on the paper's bumps
//! and on an ISO 8608 road, for any model through the one door, with its SVG figures.

use crate::output::fmt_short;
use crate::svg::line_chart;
use crate::CliError;
use qvm_core::analysis::comfort::Weighting;
use qvm_core::paper::comparison::{COMFORT_LIMIT, SAFETY_LIMIT_G};
use qvm_core::vehicle_model::ride::{ride_columns, ride_of, RideValue};
use qvm_core::vehicle_model::{corner_column, corner_prefixes, Stat, Table, VehicleModel};
use qvm_core::SystemKind;
use std::fmt::Write as _;
use std::path::Path;

pub(super) const SYSTEMS: [SystemKind; 3] = [
    SystemKind::Passive,
    SystemKind::Active,
    SystemKind::SemiActive,
];

/// What the report states beside the model: its law's gains, solver, actuator and output
/// interval, and the ISO road in words.
pub struct Settings<'a> {
    pub gains: (f64, f64),
    pub solver: &'a qvm_core::SolverOptions,
    pub actuator: &'a qvm_core::model::Actuator,
    pub iso_description: &'a str,
    pub command: &'a str,
}

/// The model's run on each system, with its stats; a failed run is an error naming it.
fn runs(model: &dyn VehicleModel) -> Result<Vec<Table>, CliError> {
    SYSTEMS
        .iter()
        .map(|&system| {
            let t = Table::with_stats(&*model.on_system(system), true, &mut |_| ())
                .map_err(|e| crate::args::usage(&e))?;
            match &t.report.failure {
                None => Ok(t),
                Some(why) => Err(CliError::Runtime(format!("{system}: {why}"))),
            }
        })
        .collect()
}

/// `signal` of `table` against time, every `every`-th row.
fn thin(table: &Table, every: usize, signal: usize) -> Vec<(f64, f64)> {
    table
        .rows
        .chunks_exact(table.columns.len())
        .step_by(every.max(1))
        .map(|r| (r[0], r[signal]))
        .collect()
}

/// The device's effort per system, a row per line of its report that counts the energy (one
/// per corner where the model has several).
fn effort_rows(md: &mut String, runs: &[Table]) {
    md.push_str("| system | peak device force, N | RMS device force, N | mean power, W | energy dissipated, J | energy injected, J |\n|---|---|---|---|---|---|\n");
    for (system, r) in SYSTEMS.iter().zip(runs) {
        for line in r
            .report
            .stats
            .iter()
            .filter(|l| l.values.iter().any(|(n, _)| n == "dissipated_J"))
        {
            let get = |name: &str| {
                line.values
                    .iter()
                    .find(|(n, _)| n == name)
                    .map_or(f64::NAN, |(_, v)| match v {
                        Stat::Value(x) => *x,
                        Stat::Count(n) => *n as f64,
                    })
            };
            let who = line
                .label
                .as_ref()
                .map_or(system.to_string(), |l| format!("{system}, {l}"));
            let _ = writeln!(
                md,
                "| {who} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
                get("device_peak_force_N"),
                get("device_rms_force_N"),
                get("device_mean_power_W"),
                get("dissipated_J"),
                get("injected_J")
            );
        }
    }
    md.push('\n');
}

/// The actuator's settings in words, with units: "ideal" for the paper's device.
fn actuator_settings(a: &qvm_core::model::Actuator) -> String {
    let mut parts = Vec::new();
    if a.force_limit.is_finite() {
        parts.push(format!("force limit {} N", fmt_short(a.force_limit)));
    }
    if let Some(fs) = a.sample_rate {
        parts.push(format!("sampled at {} Hz", fmt_short(fs)));
    }
    if a.lag > 0.0 {
        parts.push(format!("lag {} s", fmt_short(a.lag)));
    }
    if let Some((c1, c2)) = a.low_damping {
        parts.push(format!(
            "semi-active low state {} N s/m + {} N s²/m²",
            fmt_short(c1),
            fmt_short(c2)
        ));
    }
    if parts.is_empty() {
        "ideal (no force limit, continuous, no lag)".into()
    } else {
        parts.join(", ")
    }
}

/// A signal's name in words: its column without the unit (`seat acceleration`).
fn in_words(column: &str) -> String {
    let unit = ["_m_s2", "_rad_s2", "_N", "_m"]
        .iter()
        .find(|u| column.ends_with(*u))
        .map_or(0, |u| u.len());
    column[..column.len() - unit].replace('_', " ")
}

/// A corner's label before a heading: `front ` (nothing for a model of one corner).
fn before(corner: Option<&str>) -> String {
    corner.map_or(String::new(), |c| format!("{c} "))
}

/// The ride columns the report shows, with their headings and decimals.
fn ride_heading(
    column: &str,
    axes: &[qvm_core::vehicle_model::ComfortAxis],
    corners: &[&str],
) -> Option<(String, usize)> {
    let unit = |u: &str| {
        match u {
            "m_s2" => "m/s²",
            "rad_s2" => "rad/s²",
            other => other,
        }
        .to_string()
    };
    for a in axes {
        let weighting = format!("{:?}", a.weighting);
        if column == format!("a_w_{}", a.unit) {
            return Some((format!("a_w ({weighting}), {}", unit(a.unit)), 3));
        }
        if column == format!("a_w_{}_{}", a.name, a.unit) {
            return Some((format!("a_w {} ({weighting}), {}", a.name, unit(a.unit)), 3));
        }
        if column == format!("mtvv_{}", a.unit) {
            return Some((format!("MTVV, {}", unit(a.unit)), 3));
        }
    }
    let (corner, rest) = corners
        .iter()
        .find_map(|c| {
            let r = column.strip_prefix(c)?.strip_prefix('_')?;
            Some((format!("{} ", c.replace('_', " ")), r))
        })
        .unwrap_or((String::new(), column));
    let heading = match rest {
        "vdv_m_s1_75" => "VDV, m/s^1.75",
        "a_v_m_s2" => "a_v, m/s²",
        "comfort_band" => "comfort band",
        "dynamic_load_ratio" => "RMS dynamic tire load / static",
        "max_suspension_travel_m" => return Some((format!("{corner}max suspension travel, m"), 4)),
        _ => return None,
    };
    Some((format!("{corner}{heading}"), 3))
}

/// Write the report of `bumps` (the model on the paper's double bump) and `iso` (the same
/// model on the ISO road) to `path`, its figures as `<stem>_*.svg` beside it.
pub fn write_report(
    path: &Path,
    bumps: &dyn VehicleModel,
    iso: &dyn VehicleModel,
    settings: &Settings<'_>,
) -> Result<Vec<String>, CliError> {
    let io = |e: std::io::Error| CliError::Runtime(format!("cannot write {}: {e}", path.display()));
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(io)?;
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("report")
        .to_string();
    let mut written = Vec::new();
    let mut md = String::new();
    let kind = bumps.name().trim_end_matches("-car");
    let _ = writeln!(md, "# qvm comparison report\n");
    let _ = writeln!(md, "Passive (non-linear), active and semi-active suspensions of the {kind} vehicle, on the paper's double cosine bump and on an ISO 8608 random road.\n");
    let _ = writeln!(
        md,
        "## Settings\n\nRepeat with:\n\n```bash\n{}\n```\n",
        settings.command
    );
    let _ = writeln!(md, "| setting | value |\n|---|---|");
    for (name, value, unit) in bumps.vehicle_parameters() {
        let _ = writeln!(md, "| {name} | {} {unit} |", fmt_short(value));
    }
    let _ = writeln!(
        md,
        "| gains b_s, b_u | {}, {} N s/m |",
        fmt_short(settings.gains.0),
        fmt_short(settings.gains.1)
    );
    let _ = writeln!(
        md,
        "| solver | Dormand-Prince 5(4), rtol {}, atol {} |",
        fmt_short(settings.solver.rtol),
        fmt_short(settings.solver.atol)
    );
    let _ = writeln!(
        md,
        "| actuator | {} |",
        actuator_settings(settings.actuator)
    );
    let _ = writeln!(md, "| output interval | {} s |", fmt_short(bumps.dt_out()));
    let iso_end = iso.wheel_roads().map_err(|e| crate::args::usage(&e))?.1;
    let _ = writeln!(
        md,
        "| ISO road | {}, {} s |\n",
        settings.iso_description,
        fmt_short(iso_end)
    );

    // The paper's bumps: the comfort signal's peak and each wheel's road holding.
    let bump_runs = runs(bumps)?;
    let comfort = bumps
        .comfort_axes(Weighting::Wk)
        .map_err(|e| crate::args::usage(&e))?
        .remove(0)
        .column;
    let corners: Vec<(Option<&str>, f64)> = corner_prefixes(bumps)
        .into_iter()
        .zip(bumps.static_loads())
        .collect();
    let _ = writeln!(md, "## The paper's double bump\n");
    let _ = write!(
        md,
        "| system | peak {}, m/s² | comfort (< 4 m/s²) |",
        in_words(&comfort)
    );
    for (c, _) in &corners {
        let c = before(*c);
        let _ = write!(md, " {c}peak dynamic tire force, N | {c}road holding (< 1.4 g static) | {c}RMS dynamic tire load / static | {c}max suspension travel, m |");
    }
    let _ = writeln!(
        md,
        "\n|---|---|---|{}",
        "---|---|---|---|".repeat(corners.len())
    );
    let index = |t: &Table, name: &str| t.index(name).map_err(|e| crate::args::usage(&e));
    let ok = |b: bool| if b { "yes" } else { "no" };
    for (system, r) in SYSTEMS.iter().zip(&bump_runs) {
        let peak = |k: usize| r.column_at(k).iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let acc = peak(index(r, &comfort)?);
        let _ = write!(md, "| {system} | {acc:.3} | {} |", ok(acc < COMFORT_LIMIT));
        for (c, load) in &corners {
            let tire = r.column_at(index(r, &corner_column(*c, "tire_force_N"))?);
            let ft = tire.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let rms = (tire.iter().map(|x| x.powi(2)).sum::<f64>() / tire.len() as f64).sqrt();
            let travel = peak(index(r, &corner_column(*c, "suspension_travel_m"))?);
            let _ = write!(
                md,
                " {ft:.0} | {} | {:.3} | {travel:.4} |",
                ok(ft < SAFETY_LIMIT_G * load),
                rms / load
            );
        }
        md.push('\n');
    }
    md.push('\n');
    effort_rows(&mut md, &bump_runs);
    let names: Vec<&str> = SYSTEMS.iter().map(|s| s.name()).collect();
    let mut figure =
        |md: &mut String,
         runs: &[Table],
         every: usize,
         (name, title, quantity, unit, column): (String, String, String, &str, &str)|
         -> Result<(), CliError> {
            let mut lines = Vec::with_capacity(runs.len());
            for (n, r) in names.iter().zip(runs) {
                lines.push((*n, thin(r, every, index(r, column)?)));
            }
            let file = format!("{stem}_{name}.svg");
            let svg = line_chart(&lines, &title, "time [s]", &format!("{quantity} [{unit}]"));
            std::fs::write(dir.join(&file), svg).map_err(io)?;
            let _ = writeln!(md, "![{title}]({file})\n");
            written.push(dir.join(&file).display().to_string());
            Ok(())
        };
    let every = (bump_runs[0].rows.len() / bump_runs[0].columns.len() / 2000).max(1);
    let words = in_words(&comfort);
    figure(
        &mut md,
        &bump_runs,
        every,
        (
            "bumps_acceleration".into(),
            format!("{words} on the double bump"),
            words.clone(),
            "m/s²",
            &comfort,
        ),
    )?;
    for (c, _) in &corners {
        let column = corner_column(*c, "contact_force_N");
        let file = corner_column(*c, "tire_force");
        figure(
            &mut md,
            &bump_runs,
            every,
            (
                format!("bumps_{file}"),
                format!("{}vertical tire force on the double bump", before(*c)),
                "vertical tire force F_z".into(),
                "N",
                &column,
            ),
        )?;
    }

    // The ISO road.
    let iso_runs = runs(iso)?;
    let axes = iso
        .comfort_axes(Weighting::Wk)
        .map_err(|e| crate::args::usage(&e))?;
    let columns = ride_columns(iso, &axes);
    let shown: Vec<(usize, String, usize)> = columns
        .iter()
        .enumerate()
        .filter_map(|(k, c)| ride_heading(c, &axes, &iso.corners()).map(|(h, d)| (k, h, d)))
        .collect();
    let _ = writeln!(md, "## ISO 8608 road, ISO 2631-1 comfort\n");
    let _ = writeln!(
        md,
        "| system |{}\n|---|{}",
        shown
            .iter()
            .map(|(_, h, _)| format!(" {h} |"))
            .collect::<String>(),
        "---|".repeat(shown.len())
    );
    for (system, run) in SYSTEMS.iter().zip(&iso_runs) {
        let values = ride_of(&*iso.on_system(*system), &axes, run)
            .values
            .map_err(|why| CliError::Runtime(format!("{system}: {why}")))?;
        let _ = write!(md, "| {system} |");
        for (k, _, decimals) in &shown {
            let _ = match values[*k] {
                RideValue::Number(x) => write!(md, " {x:.decimals$} |"),
                RideValue::Band(b) => write!(md, " {b} |"),
            };
        }
        md.push('\n');
    }
    md.push('\n');
    effort_rows(&mut md, &iso_runs);
    let every = (iso_runs[0].rows.len() / iso_runs[0].columns.len() / 3000).max(1);
    figure(
        &mut md,
        &iso_runs,
        every,
        (
            "iso_acceleration".into(),
            format!("{words} on the ISO 8608 road"),
            words.clone(),
            "m/s²",
            &comfort,
        ),
    )?;

    std::fs::write(path, md).map_err(io)?;
    written.insert(0, path.display().to_string());
    Ok(written)
}
