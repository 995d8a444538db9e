//! How the tire meets the road: the paper's bilateral tire, or one that cannot pull.

use crate::error::{QvmError, Result};

/// How the tire meets the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireContact {
    /// The paper's tire: it can pull on the road (`F_z < 0` is reported as contact loss).
    #[default]
    Bilateral,
    /// The tire cannot pull: when `F_z` would drop below zero the wheel leaves the road and
    /// flies (no tire force) until the tire touches down again at its free length.
    Unilateral,
}

impl std::str::FromStr for TireContact {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "bilateral" => Ok(TireContact::Bilateral),
            "unilateral" => Ok(TireContact::Unilateral),
            _ => Err(QvmError::UnknownName {
                kind: "tire_contact".into(),
                name: s.into(),
                expected: "bilateral, unilateral".into(),
            }),
        }
    }
}
