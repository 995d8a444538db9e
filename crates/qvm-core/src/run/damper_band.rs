//! Where a variable damper's measured band fits: on the variable damper alone, in place of its
//! range.

use super::spec::SimulationConfig;
use crate::error::{QvmError, Result};
use crate::model::{DamperBand, Device};

/// Refuses a band where the run has no variable damper, or with the range it replaces.
pub(super) fn check_applies(config: &SimulationConfig) -> Result<()> {
    if config.hardware.damper_band.is_none() {
        return Ok(());
    }
    let refuse = |field: &str, reason: String| {
        Err(QvmError::Inconsistent {
            field: field.into(),
            reason,
        })
    };
    let law = config.law.info.name;
    match config.device() {
        Device::VariableDamper(_) => {}
        Device::Dissipative => {
            return refuse(
                DamperBand::FIELD,
                format!(
                    "are a variable damper's curves; the {law} law runs on the paper's own device (Eq. 19), whose force is unbounded: give a variable-damper law ({})",
                    variable_damper_laws().join(", ")
                ),
            )
        }
        d => {
            return refuse(
                DamperBand::FIELD,
                format!(
                    "are a variable damper's curves; {} has {}: give system semi-active with a variable-damper law",
                    config.system,
                    if d == Device::PassiveDamper { "a passive damper (a damper table sets it)" } else { "an actuator" }
                ),
            )
        }
    }
    // On the linear plant the band stays the device (the tangents are of the spring and the
    // tire, the plant's elements), as the range's `c v` does.
    for (field, given) in [
        ("c_min", config.damper.c_min.is_some()),
        ("c_max", config.damper.c_max.is_some()),
    ] {
        if given {
            return refuse(
                field,
                format!(
                    "sets a linear range, which the {} replace: leave {field} out",
                    DamperBand::FIELD
                ),
            );
        }
    }
    Ok(())
}

/// A run of one system of a comparison (or one corner) keeps the band where it has a variable
/// damper.
pub(super) fn keep_where_it_fits(config: &mut SimulationConfig) {
    if !matches!(config.device(), Device::VariableDamper(_)) {
        config.hardware.damper_band = None;
    }
}

/// The semi-active laws that run on a variable damper, by name.
fn variable_damper_laws() -> Vec<&'static str> {
    crate::model::laws::LAWS
        .iter()
        .filter(|l| !l.paper_device && l.systems.contains(&crate::SystemKind::SemiActive))
        .map(|l| l.name)
        .collect()
}
