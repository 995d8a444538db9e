//! One module per subcommand: its flags and what it runs.

pub mod clairvoyant;
pub mod comfort;
pub mod compare;
pub mod controllers;
pub mod device;
pub mod frequency;
pub mod landscape;
pub mod objective;
pub mod optimize;
mod optimize_model;
pub mod report;
mod report_markdown;
pub mod simulate;
pub mod sweep;
pub mod verify;
