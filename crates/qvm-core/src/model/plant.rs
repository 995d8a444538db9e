//! Which plant a run's elements form: the paper's non-linear elements, or their tangent at
//! equilibrium, the linear plant on which the LQR is designed and the clairvoyant bound proven.

use super::elements::ElementForm;
use super::system::SystemKind;
use crate::error::{QvmError, Result};

/// The plant of a system with the paper's non-linear elements.
///
/// ```
/// use qvm_core::model::{ElementForm, Plant};
/// use qvm_core::SystemKind;
/// assert_eq!(Plant::Linear.elements(SystemKind::Active).unwrap(), ElementForm::Tangent);
/// assert_eq!("linear".parse::<Plant>().unwrap(), Plant::Linear);
/// assert!(Plant::Linear.elements(SystemKind::PassiveLinear).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Plant {
    /// The system's own elements (Eq. 12-14; Eq. 7-9 for passive-linear).
    #[default]
    NonLinear,
    /// The tangent of Eq. 12-14 at equilibrium: `k_s1`, `c_sh1`, `k_t1`.
    Linear,
}

impl Plant {
    /// Both plants, the linear first (the one the bound is proven on).
    pub const ALL: [Plant; 2] = [Plant::Linear, Plant::NonLinear];

    /// The name in the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            Plant::NonLinear => "non-linear",
            Plant::Linear => "linear",
        }
    }

    /// The element form of `system` on this plant; the linear plant of passive-linear, which
    /// has Eq. 7-9's own rates, is refused.
    pub fn elements(self, system: SystemKind) -> Result<ElementForm> {
        match (self, system) {
            (Plant::NonLinear, s) => Ok(s.elements()),
            (Plant::Linear, SystemKind::PassiveLinear) => Err(QvmError::Inconsistent {
                field: "plant".into(),
                reason: "passive-linear has the paper's linear elements (Eq. 7-9); the linear plant (k_s1, c_sh1, k_t1) applies to passive, active and semi-active".into(),
            }),
            (Plant::Linear, _) => Ok(ElementForm::Tangent),
        }
    }
}

impl std::str::FromStr for Plant {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        Plant::ALL
            .into_iter()
            .find(|p| p.name() == s.replace('_', "-"))
            .ok_or_else(|| QvmError::UnknownName {
                kind: "plant".into(),
                name: s.into(),
                expected: "linear, non-linear".into(),
            })
    }
}

impl std::fmt::Display for Plant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
