//! The objective weight and the search box of the gains.

use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::model::laws::{LawInfo, SKYHOOK};
use qvm_core::model::SKYHOOK_PARAMETERS;
use qvm_core::optimize::Bounds;
use qvm_core::SimulationConfig;

/// The objective weight and the box of Eq. 25 the gains live in.
#[derive(Debug, Args)]
pub struct GainBoxArgs {
    #[arg(long = "alpha", value_name = "ALPHA", allow_negative_numbers = true, help = format!(
        "Weight α of the wheel acceleration in the paper's objective [default: {}]",
        SimulationConfig::DEFAULT_ALPHA))]
    pub alpha_given: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Upper bound of b_s, N s/m [default: {}]", SKYHOOK_PARAMETERS[0].upper))]
    pub bs_max: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Upper bound of b_u, N s/m [default: {}]", SKYHOOK_PARAMETERS[1].upper))]
    pub bu_max: Option<f64>,
}

impl GainBoxArgs {
    /// The weight α: as given, or the core's default.
    pub fn alpha(&self) -> f64 {
        self.alpha_given.unwrap_or(SimulationConfig::DEFAULT_ALPHA)
    }

    /// The box `[0, bs_max] x [0, bu_max]`.
    pub fn bounds(&self) -> Result<Bounds, CliError> {
        Bounds::new(
            vec![SKYHOOK_PARAMETERS[0].lower, SKYHOOK_PARAMETERS[1].lower],
            vec![
                positive_bound(
                    "--bs-max",
                    self.bs_max.unwrap_or(SKYHOOK_PARAMETERS[0].upper),
                )?,
                positive_bound(
                    "--bu-max",
                    self.bu_max.unwrap_or(SKYHOOK_PARAMETERS[1].upper),
                )?,
            ],
        )
        .map_err(|e| usage(&e))
    }

    /// The search box of `law`: the gain box for the skyhook, the law's own box otherwise
    /// (where `--bs-max` and `--bu-max` do not apply).
    pub fn bounds_for(&self, law: &LawInfo) -> Result<Bounds, CliError> {
        if std::ptr::eq(law, &SKYHOOK) {
            return self.bounds();
        }
        for (flag, v) in [("--bs-max", self.bs_max), ("--bu-max", self.bu_max)] {
            if v.is_some() {
                return Err(CliError::Usage(format!(
                    "invalid {flag}: applies to the skyhook's gains; the {} law is tuned over its own box",
                    law.name
                )));
            }
        }
        qvm_core::paper::law_box(law).map_err(|e| usage(&e))
    }
}

/// A finite bound greater than 0, or a usage error naming `flag`.
pub fn positive_bound(flag: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CliError::Usage(format!(
            "invalid {flag} = {v}: must be a finite number greater than 0"
        )))
    }
}
