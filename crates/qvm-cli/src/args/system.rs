//! The systems a flag names.

use clap::ValueEnum;
use qvm_core::SystemKind;

/// A suspension system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SystemArg {
    /// Passive with linear spring, damper and tire (Eq. 10).
    PassiveLinear,
    /// Passive with the non-linear spring, damper and tire (Eq. 15).
    Passive,
    /// Active: an actuator, the skyhook (Eq. 16-18, sign as docs/model.md) or --law.
    Active,
    /// Semi-active: the paper's on-off skyhook (Eq. 19), or --law on the variable damper.
    SemiActive,
    /// Active with the sign printed in Eq. 18 (-F_a on the body): unstable, kept to show it.
    ActivePrintedSign,
}

impl From<SystemArg> for SystemKind {
    fn from(s: SystemArg) -> Self {
        match s {
            SystemArg::PassiveLinear => SystemKind::PassiveLinear,
            SystemArg::Passive => SystemKind::Passive,
            SystemArg::Active => SystemKind::Active,
            SystemArg::SemiActive => SystemKind::SemiActive,
            SystemArg::ActivePrintedSign => SystemKind::ActivePrintedSign,
        }
    }
}

impl Default for SystemArg {
    /// The core's default system.
    fn default() -> Self {
        SystemArg::of(SystemKind::DEFAULT).expect("every system has a flag")
    }
}

impl Default for ControlledArg {
    /// The core's default system.
    fn default() -> Self {
        [ControlledArg::Active, ControlledArg::SemiActive]
            .into_iter()
            .find(|s| SystemKind::from(*s) == SystemKind::DEFAULT)
            .expect("the default system has a controller")
    }
}

/// A controlled system whose gains can be optimised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ControlledArg {
    /// Active: an actuator (the skyhook, or --law where the command takes one).
    Active,
    /// Semi-active: the paper's on-off skyhook (Eq. 19), or --law (where the command takes one)
    /// on the variable damper.
    SemiActive,
}

impl From<ControlledArg> for SystemKind {
    fn from(s: ControlledArg) -> Self {
        match s {
            ControlledArg::Active => SystemKind::Active,
            ControlledArg::SemiActive => SystemKind::SemiActive,
        }
    }
}

impl SystemArg {
    /// The flag's value for a core system.
    pub fn of(kind: SystemKind) -> Option<Self> {
        [
            SystemArg::PassiveLinear,
            SystemArg::Passive,
            SystemArg::Active,
            SystemArg::SemiActive,
            SystemArg::ActivePrintedSign,
        ]
        .into_iter()
        .find(|s| SystemKind::from(*s) == kind)
    }
}

/// `linear` or `non-linear`: a plant, by its name in the core.
pub fn parse_plant(s: &str) -> Result<qvm_core::model::Plant, String> {
    s.parse().map_err(|e: qvm_core::QvmError| e.to_string())
}
