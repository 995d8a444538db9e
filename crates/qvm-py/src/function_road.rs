//! A measured road given as a Python callable of distance instead of samples: each height the
//! solver asks for is the callable's, with the GIL taken for the call (samples run at native
//! speed; a callable costs a Python call per evaluation).

use pyo3::prelude::*;
use qvm_core::road::{OpenRoad, Road, RoadKind, MEASURED};
use qvm_core::{QvmError, Result, RoadInput};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// The road `f(x)` at `x = speed t - behind` metres (`f(0)` before its start).
#[derive(Clone)]
pub struct FunctionRoad {
    f: Arc<Py<PyAny>>,
    speed: f64,
    behind: f64,
    /// Whether an exception of `f` was reported already (once per road, not per evaluation).
    reported: Arc<AtomicBool>,
}

impl std::fmt::Debug for FunctionRoad {
    /// `profile=<function f at 0x...>`: the callable's repr, for the road's.
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let repr = Python::attach(|py| {
            self.f
                .bind(py)
                .repr()
                .map_or_else(|_| "<callable>".to_string(), |r| r.to_string())
        });
        write!(out, "profile={repr}")
    }
}

impl FunctionRoad {
    /// The road of `f` driven at `speed` (m/s), after a check that it gives finite heights in
    /// metres at its start and 100 m on (a `ValueError` or `TypeError` naming the profile
    /// otherwise).
    pub fn new(py: Python<'_>, f: Py<PyAny>, speed: f64) -> PyResult<FunctionRoad> {
        if !f.bind(py).is_callable() {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "profile must be (distance, height) or a callable of distance (m) giving the height (m)",
            ));
        }
        if !(speed.is_finite() && speed > 0.0) {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "invalid speed = {speed}: a road given as a callable of distance is driven at a positive speed"
            )));
        }
        for x in [0.0, 100.0] {
            let z: f64 = f.call1(py, (x,))?.extract(py).map_err(|e| {
                pyo3::exceptions::PyTypeError::new_err(format!(
                    "invalid profile: the callable's height at {x} m is not a number: {e}"
                ))
            })?;
            if !z.is_finite() {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "invalid profile: the callable's height at {x} m is {z}; it must be finite"
                )));
            }
        }
        Ok(FunctionRoad {
            f: Arc::new(f),
            speed,
            behind: 0.0,
            reported: Arc::new(AtomicBool::new(false)),
        })
    }
}

impl Road for FunctionRoad {
    fn height(&self, t: f64) -> f64 {
        let x = (self.speed * t - self.behind).max(0.0);
        Python::attach(|py| {
            match self.f.call1(py, (x,)).and_then(|z| z.extract::<f64>(py)) {
                Ok(z) => z,
                Err(e) => {
                    // It cannot propagate through the solver: Python's hook for exceptions that
                    // cannot be raised reports the first, and the NaN height fails the run.
                    if !self.reported.swap(true, Ordering::Relaxed) {
                        e.write_unraisable(py, Some(self.f.bind(py)));
                    }
                    f64::NAN
                }
            }
        })
    }

    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        // Where the wheel reaches the profile's start: the clamp before it is a kink.
        let start = self.behind / self.speed;
        if start > t0 && start < t1 {
            vec![start]
        } else {
            Vec::new()
        }
    }
}

impl OpenRoad for FunctionRoad {
    fn kind(&self) -> &'static RoadKind {
        &MEASURED
    }

    fn values(&self) -> Vec<f64> {
        vec![self.speed, f64::NAN]
    }

    fn behind(&self, distance: f64, _speed: Option<f64>) -> Result<RoadInput> {
        if !(distance.is_finite() && distance >= 0.0) {
            return Err(QvmError::invalid(
                "distance",
                distance,
                "must be finite and >= 0",
            ));
        }
        Ok(RoadInput::open(FunctionRoad {
            behind: self.behind + distance,
            ..self.clone()
        }))
    }
}
