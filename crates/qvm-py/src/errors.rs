//! Core errors as Python exceptions: invalid input is a `ValueError`.

use pyo3::exceptions::PyValueError;
use pyo3::PyErr;
use qvm_core::QvmError;

/// A core input error as a `ValueError` with the core's message (it names the field).
pub fn value_error(e: QvmError) -> PyErr {
    PyValueError::new_err(e.to_string())
}
