//! Progress callbacks: Python's `progress(done, total, what)`, called from the core's
//! observers with the GIL taken for the call.

use pyo3::prelude::*;

/// Calls `progress` unless an earlier call raised; the first exception is kept in `error`,
/// for the caller to raise when the work returns.
pub fn report(
    progress: &Option<Py<PyAny>>,
    error: &mut Option<PyErr>,
    done: usize,
    total: usize,
    what: &str,
) {
    if let (Some(callback), None) = (progress, error.as_ref()) {
        Python::attach(|py| {
            if let Err(e) = callback.call1(py, (done, total, what)) {
                *error = Some(e);
            }
        });
    }
}
