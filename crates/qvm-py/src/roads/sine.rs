//! The sine road.

use super::{road_subclass, PyRoad};
use crate::errors::value_error;
use pyo3::prelude::*;
use pyo3::PyClassInitializer;
use qvm_core::road::{RoadInput, Sine, SINE};

/// A sine road z_r = amplitude sin(omega t + phase); the default is the paper's 0.1 sin(2t).
///
/// Parameters
/// ----------
/// amplitude : float, optional
///     Amplitude, m.
/// omega : float, optional
///     Angular frequency, rad/s.
/// phase : float, optional
///     Phase, rad.
///
/// Raises
/// ------
/// ValueError
///     For an invalid value; the message names it.
///
/// Examples
/// --------
/// The paper's verification input at its first crest, t = pi/4 s:
///     >>> import math
///     >>> round(Sine().height([math.pi / 4]).item(), 4)
///     0.1
#[pyclass(name = "Sine", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PySine;

#[pymethods]
impl PySine {
    #[new]
    #[pyo3(signature = (amplitude=SINE.default_of("amplitude"), omega=SINE.default_of("omega"),
        phase=SINE.default_of("phase")))]
    fn new(amplitude: f64, omega: f64, phase: f64) -> PyResult<PyClassInitializer<Self>> {
        let s = Sine::new(amplitude, omega, phase).map_err(value_error)?;
        Ok(road_subclass(PySine, RoadInput::Sine(s)))
    }
}
