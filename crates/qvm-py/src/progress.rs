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
                // A callback of the wrong shape is the argument's fault: say so.
                *error = Some(if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py) {
                    pyo3::exceptions::PyTypeError::new_err(format!(
                        "progress must be a callable progress(done, total, what): {e}"
                    ))
                } else {
                    e
                });
            }
        });
    }
}
