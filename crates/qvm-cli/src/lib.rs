//! `qvm-cli`: quarter-vehicle simulation, optimisation and comparison, CSV on stdout.
//!
//! Exit codes: 0 success (also when stdout closes early), 1 a run-time failure after writing what
//! was computed, 2 a usage or input error naming the flag or key.
//!
//! As a library it is the binary's [`main`] and [`run`]: a program that registers its own
//! vehicle model or road kind with the core (`qvm_core::vehicle_model::register`,
//! `qvm_core::road::register_road`) before calling them runs it through every command, its
//! `--model` and `--road` and its road's flags included.

mod args;
mod commands;
mod generate;
mod output;
mod progress;
mod svg;

use clap::{CommandFactory, Parser, Subcommand};
use commands::*;
use std::ffi::OsString;

pub use output::capture;

/// Quarter-vehicle suspension simulator and optimiser (Lajqi & Pehan's terrain vehicle).
///
/// Every subcommand prints CSV on stdout; messages go to stderr. The model is specified in
/// docs/model.md.
#[derive(Debug, Parser)]
#[command(name = "qvm-cli", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Time series of one system on a road.
    Simulate(simulate::SimulateArgs),
    /// Hooke-Jeeves on a law's parameters (by default the skyhook's gains b_s, b_u: the
    /// paper's Table 2), on the quarter car or the half car.
    Optimize(optimize::OptimizeArgs),
    /// One evaluation of the objective f = (1/T) ∫ (z̈_s/g)^2 + α (z̈_u/g)^2 dt.
    Objective(objective::ObjectiveArgs),
    /// Passive vs active vs semi-active per bump (the paper's section 6).
    Compare(compare::CompareArgs),
    /// Passive linear model under 0.1 sin(2t) against the exact solution (section 3).
    Verify(verify::VerifyArgs),
    /// The objective over a regular (b_s, b_u) grid of the Eq. 25 box, in parallel.
    Landscape(landscape::LandscapeArgs),
    /// ISO 2631-1 ride comfort and road holding of each system (an ISO 8608 road by default).
    Comfort(comfort::ComfortArgs),
    /// Frequency response from the road of a linear model, and its two modes (on stderr).
    Frequency(frequency::FrequencyArgs),
    /// Every control law tuned on the paper's double bump, against passive and the clairvoyant
    /// optimum: the share of the gap each closes, comfort, road holding, travel, energy.
    Controllers(controllers::ControllersArgs),
    /// A dyno test of a suspension element: its force against displacement and velocity over
    /// a sinusoidal stroke (a damper's or spring's law or table, a variable damper's levels).
    Device(device::DeviceArgs),
    /// The clairvoyant optimum: the force trajectory that no causal law beats, with the road
    /// known in advance, on the linear active plant.
    Clairvoyant(clairvoyant::ClairvoyantArgs),
    /// A design study: metrics per point of a grid of parameters or of a design file, on all
    /// cores, one row per point.
    Sweep(sweep::SweepArgs),
    /// A markdown report with SVG figures: passive, active and semi-active on the paper's
    /// bumps and on an ISO 8608 road (comfort, road holding, travel, actuator effort).
    Report(report::ReportArgs),
    /// The completion script of a shell (bash, zsh, fish, elvish, powershell), on stdout.
    Completions(generate::CompletionsArgs),
    /// The man page in roff (of a subcommand when named), on stdout: `qvm-cli man | man -l -`.
    Man(generate::ManArgs),
}

/// What went wrong, and so the exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit 2.
    Usage(String),
    /// The computation failed after writing what it had: exit 1.
    Runtime(String),
    /// stdout was closed by the reader: exit 0 quietly.
    ClosedPipe,
}

/// The binary: the process's command line, its exit code.
pub fn main() -> u8 {
    run(std::env::args_os())
}

/// Runs one command line (the program's name first) and gives its exit code; messages go to
/// stderr, the CSV to stdout (or to [`capture`]).
pub fn run<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    let result = match cli.command {
        Command::Simulate(a) => simulate::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Objective(a) => objective::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Verify(a) => verify::run(a),
        Command::Landscape(a) => landscape::run(a),
        Command::Comfort(a) => comfort::run(a),
        Command::Frequency(a) => frequency::run(a),
        Command::Report(a) => report::run(a),
        Command::Controllers(a) => controllers::run(a),
        Command::Clairvoyant(a) => clairvoyant::run(a),
        Command::Device(a) => device::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Completions(a) => generate::completions(a, Cli::command()),
        Command::Man(a) => generate::man(a, Cli::command()),
    };
    match result {
        Ok(()) | Err(CliError::ClosedPipe) => 0,
        Err(CliError::Usage(m)) => {
            eprintln!("error: {m}");
            2
        }
        Err(CliError::Runtime(m)) => {
            eprintln!("error: {}", args::flags_of(&m));
            1
        }
    }
}
