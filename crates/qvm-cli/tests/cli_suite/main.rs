//! The CLI's integration tests, one binary: each module is one concern (one binary links the
//! CLI and the core once, not once per file).

mod cli;
mod extension;
mod full_car;
mod fuzz_flags;
mod generate;
mod golden;
mod half_car;
mod inputs;
