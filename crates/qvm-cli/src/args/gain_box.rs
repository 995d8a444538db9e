//! The objective weight and the search box of the gains.

use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::model::laws::{LawInfo, DEFAULT_LAW, LAWS};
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

    /// The box `[0, bs_max] x [0, bu_max]` (the default law's, Eq. 25).
    pub fn bounds(&self) -> Result<Bounds, CliError> {
        self.bounds_for(DEFAULT_LAW)
    }

    /// The search box of `law`: its own box, with `--bs-max` and `--bu-max` as the upper
    /// bounds of its gains `b_s`, `b_u` where given (refused for a law without that gain).
    pub fn bounds_for(&self, law: &LawInfo) -> Result<Bounds, CliError> {
        let own = qvm_core::paper::law_box(law).map_err(|e| usage(&e))?;
        let mut upper = own.upper().to_vec();
        for (flag, name, v) in [
            ("--bs-max", "bs", self.bs_max),
            ("--bu-max", "bu", self.bu_max),
        ] {
            let Some(v) = v else { continue };
            let Some(i) = law.parameters.iter().position(|p| p.name == name) else {
                let owners: Vec<&str> = LAWS
                    .iter()
                    .filter(|l| l.parameters.iter().any(|p| p.name == name))
                    .map(|l| l.name)
                    .collect();
                return Err(CliError::Usage(format!(
                    "invalid {flag}: applies to the laws with the gain {name} ({}); the {} law is tuned over its own box",
                    owners.join(", "),
                    law.name
                )));
            };
            upper[i] = positive_bound(flag, v)?;
        }
        Bounds::new(own.lower().to_vec(), upper).map_err(|e| usage(&e))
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
