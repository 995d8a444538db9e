//! `qvm-cli`: the command line of [`qvm_cli`].

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(qvm_cli::main())
}
