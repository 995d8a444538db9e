//! The report's markdown: passive, active and semi-active side by side on the paper's bumps
//! and on an ISO 8608 road, with its SVG figures.

use crate::output::fmt_short;
use crate::svg::line_chart;
use crate::CliError;
use qvm_core::analysis::comfort::{ride_metrics, Weighting};
use qvm_core::paper::comparison::{COMFORT_LIMIT, SAFETY_LIMIT_G};
use qvm_core::{simulate, Simulation, SimulationConfig, SystemKind};
use std::fmt::Write as _;
use std::path::Path;

pub(super) const SYSTEMS: [SystemKind; 3] = [
    SystemKind::Passive,
    SystemKind::Active,
    SystemKind::SemiActive,
];

fn thin(run: &Simulation, every: usize, f: fn(&qvm_core::Sample) -> f64) -> Vec<(f64, f64)> {
    run.samples
        .iter()
        .step_by(every.max(1))
        .map(|s| (s.t, f(s)))
        .collect()
}

fn runs(base: &SimulationConfig) -> Result<Vec<Simulation>, CliError> {
    SYSTEMS
        .iter()
        .map(|&system| {
            let r = simulate(&SimulationConfig {
                system,
                ..base.clone()
            })
            .map_err(|e| crate::args::usage(&e))?;
            if r.summary.status.is_success() {
                Ok(r)
            } else {
                Err(CliError::Runtime(format!(
                    "{system}: {}",
                    r.summary.status.message()
                )))
            }
        })
        .collect()
}

fn effort_rows(md: &mut String, runs: &[Simulation]) {
    md.push_str("| system | peak device force, N | RMS device force, N | mean power, W | energy dissipated, J | energy injected, J |\n|---|---|---|---|---|---|\n");
    for (system, r) in SYSTEMS.iter().zip(runs) {
        let a = r
            .summary
            .actuator
            .expect("a simulated run reports its effort");
        let _ = writeln!(
            md,
            "| {system} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
            a.peak_force, a.rms_force, a.mean_power, a.dissipated, a.injected
        );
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

/// One figure of the report: `signal` of each system's run against time (every `every`-th
/// sample), written as `<stem>_<name>.svg`.
struct Figure<'a> {
    name: &'a str,
    title: &'a str,
    quantity: &'a str,
    unit: &'a str,
    signal: fn(&qvm_core::Sample) -> f64,
    runs: &'a [Simulation],
    every: usize,
}

/// Write the report to `path` (figures as `<stem>_*.svg` beside it).
pub fn write_report(
    path: &Path,
    bumps: &SimulationConfig,
    iso: &SimulationConfig,
    iso_description: &str,
    command: &str,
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
    let v = bumps.vehicle;
    let _ = writeln!(md, "# qvm comparison report\n");
    let _ = writeln!(md, "Passive (non-linear), active and semi-active suspensions of the quarter vehicle, on the paper's double cosine bump and on an ISO 8608 random road.\n");
    let _ = writeln!(
        md,
        "## Settings\n\nRepeat with:\n\n```bash\n{command}\n```\n"
    );
    let _ = writeln!(md, "| setting | value |\n|---|---|");
    for name in qvm_core::Vehicle::field_names() {
        let _ = writeln!(
            md,
            "| {name} | {} {} |",
            fmt_short(v.get(name).unwrap_or(f64::NAN)),
            qvm_core::Vehicle::unit(name).unwrap_or("")
        );
    }
    let _ = writeln!(
        md,
        "| gains b_s, b_u | {}, {} N s/m |",
        fmt_short(bumps.law.values[0]),
        fmt_short(bumps.law.values[1])
    );
    let _ = writeln!(
        md,
        "| solver | Dormand-Prince 5(4), rtol {}, atol {} |",
        fmt_short(bumps.solver.rtol),
        fmt_short(bumps.solver.atol)
    );
    let _ = writeln!(md, "| actuator | {} |", actuator_settings(&bumps.actuator));
    let _ = writeln!(md, "| output interval | {} s |", fmt_short(bumps.dt_out));
    let _ = writeln!(
        md,
        "| ISO road | {iso_description}, {} s |\n",
        fmt_short(iso.t_end)
    );

    // The paper's bumps.
    let bump_runs = runs(bumps)?;
    let static_load = v.static_tire_load();
    let _ = writeln!(md, "## The paper's double bump\n");
    md.push_str("| system | peak body acceleration, m/s² | comfort (< 4 m/s²) | peak dynamic tire force, N | road holding (< 1.4 g static) | RMS dynamic tire load / static | max suspension travel, m |\n|---|---|---|---|---|---|---|\n");
    for (system, r) in SYSTEMS.iter().zip(&bump_runs) {
        let acc = r
            .samples
            .iter()
            .map(|s| s.body_acceleration.abs())
            .fold(0.0, f64::max);
        let ft = r
            .samples
            .iter()
            .map(|s| s.tire_force.abs())
            .fold(0.0, f64::max);
        let rms = (r.samples.iter().map(|s| s.tire_force.powi(2)).sum::<f64>()
            / r.samples.len() as f64)
            .sqrt();
        let travel = r
            .samples
            .iter()
            .map(|s| s.suspension_travel.abs())
            .fold(0.0, f64::max);
        let ok = |b: bool| if b { "yes" } else { "no" };
        let _ = writeln!(
            md,
            "| {system} | {acc:.3} | {} | {ft:.0} | {} | {:.3} | {travel:.4} |",
            ok(acc < COMFORT_LIMIT),
            ok(ft < SAFETY_LIMIT_G * static_load),
            rms / static_load
        );
    }
    md.push('\n');
    effort_rows(&mut md, &bump_runs);
    let names: Vec<&str> = SYSTEMS.iter().map(|s| s.name()).collect();
    let every = (bump_runs[0].samples.len() / 2000).max(1);
    let figure = |md: &mut String, written: &mut Vec<String>, fig: Figure<'_>| {
        let file = format!("{stem}_{}.svg", fig.name);
        let svg = line_chart(
            &names
                .iter()
                .zip(fig.runs)
                .map(|(n, r)| (*n, thin(r, fig.every, fig.signal)))
                .collect::<Vec<_>>(),
            fig.title,
            "time [s]",
            &format!("{} [{}]", fig.quantity, fig.unit),
        );
        std::fs::write(dir.join(&file), svg).map_err(io)?;
        let _ = writeln!(md, "![{}]({file})\n", fig.title);
        written.push(dir.join(&file).display().to_string());
        Ok::<(), CliError>(())
    };
    let bump_figure = |name, title, quantity, unit, signal| Figure {
        name,
        title,
        quantity,
        unit,
        signal,
        runs: &bump_runs,
        every,
    };
    figure(
        &mut md,
        &mut written,
        bump_figure(
            "bumps_acceleration",
            "body acceleration on the double bump",
            "body acceleration",
            "m/s²",
            |s| s.body_acceleration,
        ),
    )?;
    figure(
        &mut md,
        &mut written,
        bump_figure(
            "bumps_tire_force",
            "vertical tire force on the double bump",
            "vertical tire force F_z",
            "N",
            |s| s.contact_force,
        ),
    )?;

    // The ISO road.
    let iso_runs = runs(iso)?;
    let _ = writeln!(md, "## ISO 8608 road, ISO 2631-1 comfort\n");
    md.push_str("| system | a_w (Wk), m/s² | VDV, m/s^1.75 | MTVV, m/s² | comfort band | RMS dynamic tire load / static | max suspension travel, m |\n|---|---|---|---|---|---|---|\n");
    for (system, r) in SYSTEMS.iter().zip(&iso_runs) {
        let m = ride_metrics(&r.samples, static_load, Weighting::Wk)
            .map_err(|e| crate::args::usage(&e))?;
        let _ = writeln!(
            md,
            "| {system} | {:.3} | {:.3} | {:.3} | {} | {:.3} | {:.4} |",
            m.comfort.a_w,
            m.comfort.vdv,
            m.comfort.mtvv,
            m.comfort.band,
            m.dynamic_load_ratio,
            m.max_suspension_travel
        );
    }
    md.push('\n');
    effort_rows(&mut md, &iso_runs);
    let every = (iso_runs[0].samples.len() / 3000).max(1);
    let fig = Figure {
        name: "iso_acceleration",
        title: "body acceleration on the ISO 8608 road",
        quantity: "body acceleration",
        unit: "m/s²",
        signal: |s| s.body_acceleration,
        runs: &iso_runs,
        every,
    };
    figure(&mut md, &mut written, fig)?;

    std::fs::write(path, md).map_err(io)?;
    written.insert(0, path.display().to_string());
    Ok(written)
}
