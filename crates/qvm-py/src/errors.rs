//! Core errors as Python exceptions: invalid input (and limits no solution meets) is a
//! `ValueError`, a run that failed numerically a `RuntimeError`.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::PyErr;
use qvm_core::QvmError;

/// A core error as a `ValueError` with the core's message (it names the field), or a
/// `RuntimeError` for a numerical failure.
pub fn value_error(e: QvmError) -> PyErr {
    match e {
        QvmError::Numerical { .. } => PyRuntimeError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}
