//! The limits of the clairvoyant optima and of the law comparison: the rattle space, the
//! contact force and the device force.

use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::analysis::clairvoyant::TravelLimit;

/// `--travel-limit`, `--no-travel-limit`, `--no-contact`, `--force-limit`.
#[derive(Debug, Args)]
pub struct LimitArgs {
    /// Travel limit, m [default: the passive non-linear system's peak travel on the road].
    #[arg(
        long,
        allow_negative_numbers = true,
        conflicts_with = "no_travel_limit"
    )]
    pub travel_limit: Option<f64>,
    /// No travel limit.
    #[arg(long)]
    pub no_travel_limit: bool,
    /// Let the contact force F_z go negative (the bilateral tire's idealisation).
    #[arg(long)]
    pub no_contact: bool,
    /// Largest device force magnitude, N (none by default).
    #[arg(long, allow_negative_numbers = true)]
    pub force_limit: Option<f64>,
}

impl LimitArgs {
    /// The travel limit given.
    pub fn travel(&self) -> Result<TravelLimit, CliError> {
        TravelLimit::given(self.travel_limit, self.no_travel_limit).map_err(|e| usage(&e))
    }
}
