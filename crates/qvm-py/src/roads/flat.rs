//! The flat road.

use super::{road_subclass, PyRoad};
use pyo3::prelude::*;
use pyo3::PyClassInitializer;
use qvm_core::road::RoadInput;

/// A flat road, z_r = 0.
///
/// Examples
/// --------
/// Zero at every time:
///     >>> Flat().height([0.0, 1.0]).tolist()
///     [0.0, 0.0]
#[pyclass(name = "Flat", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PyFlat;

#[pymethods]
impl PyFlat {
    #[new]
    fn new() -> PyClassInitializer<Self> {
        road_subclass(PyFlat, RoadInput::Flat)
    }
}
