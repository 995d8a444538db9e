//! Errors for invalid input.
//!
//! Invalid input (a negative mass, `rtol <= 0`, an unknown system name) is an [`Err`]. A numerical
//! breakdown during a solve is not an error: it is a [`crate::ode::SolverStatus`] carried by the
//! result together with the trajectory computed up to that point.

/// `value` as a person reads it: plain decimals for ordinary magnitudes, exponent notation for
/// very small or large ones (`1e-300`, not 300 digits).
///
/// ```
/// use qvm_core::error::readable;
/// assert_eq!(readable(0.5), "0.5");
/// assert_eq!(readable(1e-300), "1e-300");
/// assert_eq!(readable(1e-9), "1e-9");
/// assert_eq!(readable(2.5e20), "2.5e20");
/// assert_eq!(readable(-3.0), "-3");
/// ```
pub fn readable(value: f64) -> String {
    let a = value.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

/// An input that cannot be used, naming the field, the value and the fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QvmError {
    /// A numeric parameter outside its valid range.
    #[error("invalid {field} = {}: {reason}", readable(*.value))]
    InvalidParameter {
        /// The parameter's name as the user spells it (`ms`, `rtol`, `bs`, ...).
        field: String,
        /// The rejected value.
        value: f64,
        /// What the value must be.
        reason: String,
    },
    /// A name (system, road, key) that is not known.
    #[error("unknown {kind} '{name}': expected one of {expected}")]
    UnknownName {
        /// What kind of name it is (`system`, `road`, `vehicle key`).
        kind: String,
        /// The rejected name.
        name: String,
        /// The accepted names.
        expected: String,
    },
    /// A combination of otherwise valid inputs that does not fit together.
    #[error("invalid {field}: {reason}")]
    Inconsistent {
        /// The parameter's name.
        field: String,
        /// What is wrong.
        reason: String,
    },
    /// A run that a computation depends on failed numerically (valid inputs, no result).
    #[error("{reason}")]
    Numerical {
        /// What failed, and where.
        reason: String,
    },
    /// An optimisation problem whose constraints no solution meets (valid inputs, no answer).
    #[error("infeasible: {reason}")]
    Infeasible {
        /// The first constraint that cannot hold, as a field name.
        field: String,
        /// Which constraints cannot hold together, and what to loosen.
        reason: String,
    },
}

impl QvmError {
    /// Shorthand for [`QvmError::InvalidParameter`].
    pub fn invalid(field: &str, value: f64, reason: &str) -> Self {
        QvmError::InvalidParameter {
            field: field.to_string(),
            value,
            reason: reason.to_string(),
        }
    }

    /// The same error with its field named inside `prefix` (`front.` + `ks1`).
    pub fn in_field(self, prefix: &str) -> Self {
        match self {
            QvmError::UnknownName {
                kind,
                name,
                expected,
            } => QvmError::UnknownName {
                kind,
                name: format!("{prefix}{name}"),
                expected,
            },
            other => other.renamed(|field| format!("{prefix}{field}")),
        }
    }

    /// The same error with the field of an invalid or inconsistent value renamed by `rename`
    /// (`start` to `start1`).
    pub fn renamed(self, rename: impl Fn(&str) -> String) -> Self {
        match self {
            QvmError::InvalidParameter {
                field,
                value,
                reason,
            } => QvmError::InvalidParameter {
                field: rename(&field),
                value,
                reason,
            },
            QvmError::Inconsistent { field, reason } => QvmError::Inconsistent {
                field: rename(&field),
                reason,
            },
            other => other,
        }
    }

    /// The name of the offending field or key.
    pub fn field(&self) -> &str {
        match self {
            QvmError::InvalidParameter { field, .. }
            | QvmError::Inconsistent { field, .. }
            | QvmError::Infeasible { field, .. } => field,
            QvmError::UnknownName { kind, .. } => kind,
            QvmError::Numerical { .. } => "run",
        }
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, QvmError>;

/// `value` must be finite and strictly positive.
pub(crate) fn require_positive(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(QvmError::invalid(
            field,
            value,
            "must be a finite number greater than 0",
        ))
    }
}

/// The magnitudes a vehicle parameter may take in SI units: beyond them the model's products
/// and the eigenvalue solver overflow double precision (a stiffness of 1e300 N/m has no
/// representable natural frequency).
pub const PHYSICAL_RANGE: (f64, f64) = (1e-30, 1e30);

/// `value` must be a vehicle parameter qvm can compute with: finite, greater than 0 where
/// `positive` (else at least 0), and within [`PHYSICAL_RANGE`].
pub(crate) fn require_physical(field: &str, value: f64, positive: bool) -> Result<f64> {
    let value = if positive {
        require_positive(field, value)?
    } else {
        require_non_negative(field, value)?
    };
    let (lo, hi) = PHYSICAL_RANGE;
    if value > hi || (positive && value < lo) {
        return Err(QvmError::invalid(
            field,
            value,
            &format!(
                "is outside the {} to {} (in SI units) a vehicle parameter may take: beyond, the model's products overflow double precision",
                readable(if positive { lo } else { 0.0 }),
                readable(hi)
            ),
        ));
    }
    Ok(value)
}

/// `value` must be finite and at least 0.
pub(crate) fn require_non_negative(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(QvmError::invalid(
            field,
            value,
            "must be a finite number greater than or equal to 0",
        ))
    }
}

/// Every one of `values` must pass `rule` (one of the `require_*` checks); the error names
/// `field[i]`. The name is formatted for a failure only, since validation runs on every run.
pub(crate) fn require_each(
    field: &str,
    values: &[f64],
    rule: fn(&str, f64) -> Result<f64>,
) -> Result<()> {
    match values.iter().position(|&v| rule(field, v).is_err()) {
        None => Ok(()),
        Some(i) => rule(&format!("{field}[{i}]"), values[i]).map(|_| ()),
    }
}

/// `value` must be finite.
pub(crate) fn require_finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(QvmError::invalid(field, value, "must be a finite number"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn require_each_names_the_first_failing_item() {
        assert!(require_each("y0", &[0.0, -1.0, 2.5], require_finite).is_ok());
        assert!(require_each("y0", &[], require_finite).is_ok());
        let e = require_each("y0", &[0.0, f64::NAN, f64::INFINITY], require_finite).unwrap_err();
        assert_eq!(e.field(), "y0[1]");
        assert!(e.to_string().contains("finite"), "{e}");
        let e = require_each("initial_step", &[1.0, 2.0, 0.0], require_positive).unwrap_err();
        assert_eq!(e.field(), "initial_step[2]");
        match e {
            QvmError::InvalidParameter { value, .. } => assert_eq!(value, 0.0),
            other => panic!("unexpected {other:?}"),
        }
    }
}
