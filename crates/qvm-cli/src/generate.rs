//! Shell completions and man pages of the command line, generated from its clap definitions
//! (clap_complete, clap_mangen), so that they cannot drift from the flags.

use crate::CliError;
use clap::Args;
use clap_complete::Shell;
use std::io::Write;

/// `qvm-cli completions`: the completion script of a shell.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell.
    #[arg(value_enum)]
    shell: Shell,
}

/// `qvm-cli man`: a man page in roff.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// The subcommand whose page to print (`qvm-cli-simulate(1)`); the main page without.
    subcommand: Option<String>,
}

fn written(r: std::io::Result<()>) -> Result<(), CliError> {
    r.map_err(|e| match e.kind() {
        std::io::ErrorKind::BrokenPipe => CliError::ClosedPipe,
        _ => CliError::Runtime(format!("cannot write to stdout: {e}")),
    })
}

/// Prints the completion script of `a.shell` for `cmd`.
pub fn completions(a: CompletionsArgs, mut cmd: clap::Command) -> Result<(), CliError> {
    let mut out = Vec::new();
    clap_complete::generate(a.shell, &mut cmd, "qvm-cli", &mut out);
    written(std::io::stdout().write_all(&out))
}

/// Prints the man page of `cmd`, or of its subcommand `a.subcommand`.
pub fn man(a: ManArgs, cmd: clap::Command) -> Result<(), CliError> {
    let page = match &a.subcommand {
        None => cmd,
        Some(name) => {
            let names: Vec<String> = cmd
                .get_subcommands()
                .map(|s| s.get_name().to_string())
                .collect();
            let sub = cmd.find_subcommand(name).cloned().ok_or_else(|| {
                CliError::Usage(format!(
                    "invalid subcommand '{name}': expected one of {}",
                    names.join(", ")
                ))
            })?;
            sub.name(format!("qvm-cli-{name}"))
                .version(env!("CARGO_PKG_VERSION"))
        }
    };
    let mut out = Vec::new();
    written(clap_mangen::Man::new(page).render(&mut out))?;
    written(std::io::stdout().write_all(&out))
}
