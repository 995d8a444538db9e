//! The paper's four systems (and the printed-sign variant), by name, as element laws plus a
//! device.

use super::device::Device;
use super::elements::ElementForm;
use crate::error::{QvmError, Result};

/// Which suspension system.
///
/// ```
/// use qvm_core::SystemKind;
/// let s: SystemKind = "semi-active".parse().unwrap();
/// assert_eq!(s, SystemKind::SemiActive);
/// assert_eq!(s.name(), "semi-active");
/// assert!("hydro".parse::<SystemKind>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SystemKind {
    /// Passive, linear spring, damper and tire (Eq. 10).
    PassiveLinear,
    /// Passive, non-linear spring, damper and tire (Eq. 15).
    Passive,
    /// Active skyhook actuator `F_a` (Eq. 16), `+F_a` on the body.
    Active,
    /// Semi-active on-off skyhook (Eq. 19).
    SemiActive,
    /// The active law with the sign printed in Eq. (18), `-F_a` on the body: unstable, kept to
    /// document the sign correction.
    ActivePrintedSign,
}

impl SystemKind {
    /// All systems with their names.
    /// The system of a run that names none, in every command and function: the active, the
    /// paper's subject.
    pub const DEFAULT: SystemKind = SystemKind::Active;

    pub const ALL: [SystemKind; 5] = [
        SystemKind::PassiveLinear,
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
        SystemKind::ActivePrintedSign,
    ];

    /// The name used by the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            SystemKind::PassiveLinear => "passive-linear",
            SystemKind::Passive => "passive",
            SystemKind::Active => "active",
            SystemKind::SemiActive => "semi-active",
            SystemKind::ActivePrintedSign => "active-printed-sign",
        }
    }

    /// Whether the controller gains `b_s`, `b_u` matter.
    pub fn uses_gains(self) -> bool {
        self.device().uses_law()
    }

    /// The form of the spring, damper and tire laws.
    pub fn elements(self) -> ElementForm {
        match self {
            SystemKind::PassiveLinear => ElementForm::Linear,
            _ => ElementForm::NonLinear,
        }
    }

    /// The device between body and wheel.
    pub fn device(self) -> Device {
        match self {
            SystemKind::PassiveLinear | SystemKind::Passive => Device::PassiveDamper,
            SystemKind::Active => Device::Actuator,
            SystemKind::SemiActive => Device::Dissipative,
            SystemKind::ActivePrintedSign => Device::PrintedSignActuator,
        }
    }
}

impl std::str::FromStr for SystemKind {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        let s = s.replace('_', "-");
        SystemKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "system".into(),
                name: s.clone(),
                expected: SystemKind::ALL.map(|k| k.name()).join(", "),
            })
    }
}

impl std::fmt::Display for SystemKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
