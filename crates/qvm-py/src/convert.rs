//! Sequence arguments of the native classes, refused with a `TypeError` that says what was
//! expected instead of PyO3's `Can't extract ... to Vec` (PyO3 adds the argument's name as
//! the exception's note).

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyString};

/// A real number: a bool, which Python counts as an int, is refused rather than taken as 0 or 1.
pub struct Real(pub f64);

impl<'a, 'py> FromPyObject<'a, 'py> for Real {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let kind = || {
            obj.get_type()
                .name()
                .map_or_else(|_| "object".to_string(), |n| n.to_string())
        };
        if obj.is_instance_of::<PyBool>() {
            return Err(PyTypeError::new_err("must be a real number, got bool"));
        }
        obj.extract::<f64>()
            .map(Real)
            .map_err(|_| PyTypeError::new_err(format!("must be a real number, got {}", kind())))
    }
}

/// A sequence or 1-D array of real numbers.
pub struct Reals(pub Vec<f64>);

/// A sequence of `(height, start, duration)` bumps.
pub struct Triples(pub Vec<(f64, f64, f64)>);

/// `obj` as a `Vec<T>`; a string, or anything else that is not a sequence of `what`, is a
/// `TypeError` saying so.
fn sequence<T>(obj: Borrowed<'_, '_, PyAny>, what: &str) -> PyResult<Vec<T>>
where
    for<'a, 'py> T: FromPyObject<'a, 'py>,
{
    let refuse = || {
        let kind = obj
            .get_type()
            .name()
            .map_or_else(|_| "object".to_string(), |n| n.to_string());
        PyTypeError::new_err(format!("must be a sequence of {what}, got {kind}"))
    };
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(refuse());
    }
    obj.extract::<Vec<T>>().map_err(|_| refuse())
}

impl<'a, 'py> FromPyObject<'a, 'py> for Reals {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        sequence(obj, "real numbers").map(Reals)
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for Triples {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        sequence(obj, "(height, start, duration) triples of real numbers").map(Triples)
    }
}

/// A keyword's name parsed by the core (`track`, `coherence`), where given; a name it does not
/// know is a `ValueError` naming the keyword.
pub fn parsed<T: std::str::FromStr<Err = qvm_core::QvmError>>(
    keyword: &str,
    given: Option<&str>,
) -> PyResult<Option<T>> {
    given
        .map(str::parse)
        .transpose()
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(format!("invalid {keyword}: {e}")))
}
