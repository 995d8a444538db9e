//! `qvm-cli report`: one markdown file with SVG figures comparing passive, active and
//! semi-active on the paper's bumps and on an ISO 8608 road.

use crate::output::fmt_f64;
use crate::CliError;
use qvm_core::analysis::comfort::{ride_metrics, Weighting};
use qvm_core::paper::comparison::{COMFORT_LIMIT, SAFETY_LIMIT_G};
use qvm_core::{simulate, Simulation, SimulationConfig, SystemKind};
use std::fmt::Write as _;
use std::path::Path;

const SYSTEMS: [SystemKind; 3] = [
    SystemKind::Passive,
    SystemKind::Active,
    SystemKind::SemiActive,
];
const COLOURS: [&str; 3] = ["#1f77b4", "#ff7f0e", "#2ca02c"];

/// A line chart as an SVG document.
fn line_chart(
    series: &[(&str, Vec<(f64, f64)>)],
    title: &str,
    xlabel: &str,
    ylabel: &str,
) -> String {
    let (w, h, left, right, top, bottom) = (760.0, 360.0, 70.0, 20.0, 30.0, 45.0);
    let pts = series.iter().flat_map(|(_, p)| p.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in pts {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        x1 = x0 + 1.0;
    }
    if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
        y1 = y0 + 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let sx = |x: f64| left + (x - x0) / (x1 - x0) * (w - left - right);
    let sy = |y: f64| top + (y1 - y) / (y1 - y0) * (h - top - bottom);
    let mut svg = String::new();
    let _ = write!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = write!(svg, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = write!(
        svg,
        r#"<text x="{}" y="18" text-anchor="middle" font-size="14">{title}</text>"#,
        w / 2.0
    );
    for i in 0..=5 {
        let fx = x0 + (x1 - x0) * i as f64 / 5.0;
        let fy = y0 + (y1 - y0) * i as f64 / 5.0;
        let _ = write!(
            svg,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#ddd"/><text x="{0}" y="{3}" text-anchor="middle">{4:.3}</text>"##,
            sx(fx),
            top,
            h - bottom,
            h - bottom + 15.0,
            fx
        );
        let _ = write!(
            svg,
            r##"<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#ddd"/><text x="{3}" y="{4}" text-anchor="end">{5:.3}</text>"##,
            left,
            sy(fy),
            w - right,
            left - 5.0,
            sy(fy) + 4.0,
            fy
        );
    }
    let _ = write!(
        svg,
        r#"<text x="{}" y="{}" text-anchor="middle">{xlabel}</text><text x="14" y="{}" text-anchor="middle" transform="rotate(-90 14 {})">{ylabel}</text>"#,
        (left + w - right) / 2.0,
        h - 8.0,
        (top + h - bottom) / 2.0,
        (top + h - bottom) / 2.0
    );
    for (k, (name, p)) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let path: Vec<String> = p
            .iter()
            .map(|(x, y)| format!("{:.1},{:.1}", sx(*x), sy(*y)))
            .collect();
        let _ = write!(
            svg,
            r#"<polyline fill="none" stroke="{colour}" stroke-width="1.2" points="{}"/>"#,
            path.join(" ")
        );
        let ly = top + 14.0 + 16.0 * k as f64;
        let _ = write!(
            svg,
            r#"<line x1="{}" y1="{ly}" x2="{}" y2="{ly}" stroke="{colour}" stroke-width="2"/><text x="{}" y="{}">{name}</text>"#,
            w - right - 150.0,
            w - right - 125.0,
            w - right - 120.0,
            ly + 4.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}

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

/// One figure of the report: `signal` of each system's run against time (every `every`-th
/// sample), written as `<stem>_<name>.svg`.
struct Figure<'a> {
    name: &'a str,
    title: &'a str,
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
            "| {name} | {} |",
            fmt_f64(v.get(name).unwrap_or(f64::NAN))
        );
    }
    let _ = writeln!(
        md,
        "| gains b_s, b_u | {}, {} N s/m |",
        fmt_f64(bumps.gains.bs),
        fmt_f64(bumps.gains.bu)
    );
    let _ = writeln!(
        md,
        "| solver | Dormand-Prince 5(4), rtol {}, atol {} |",
        fmt_f64(bumps.solver.rtol),
        fmt_f64(bumps.solver.atol)
    );
    let a = bumps.actuator;
    let _ = writeln!(
        md,
        "| actuator | force limit {} N, sample rate {}, low damping {:?} |",
        fmt_f64(a.force_limit),
        a.sample_rate
            .map_or("continuous".into(), |f| format!("{f} Hz")),
        a.low_damping
    );
    let _ = writeln!(md, "| output interval | {} s |", fmt_f64(bumps.dt_out));
    let _ = writeln!(
        md,
        "| ISO road | {iso_description}, {} s |\n",
        fmt_f64(iso.t_end)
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
            fig.unit,
        );
        std::fs::write(dir.join(&file), svg).map_err(io)?;
        let _ = writeln!(md, "![{}]({file})\n", fig.title);
        written.push(dir.join(&file).display().to_string());
        Ok::<(), CliError>(())
    };
    let bump_figure = |name, title, unit, signal| Figure {
        name,
        title,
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
