//! A measured profile road.

use super::{road_subclass, PyRoad};
use crate::convert::Reals;
use crate::errors::value_error;
use pyo3::prelude::*;
use pyo3::PyClassInitializer;
use qvm_core::road::{DistanceProfile, RoadInput};

/// A measured profile (distances in m, strictly increasing; heights in m), driven at `speed`.
///
/// The profile is interpolated by a natural cubic spline.
///
/// Parameters
/// ----------
/// distance : array_like
///     Distances, m, strictly increasing (at least 2).
/// height : array_like
///     Heights, m, one per distance.
/// speed : float
///     Speed at the start, m/s.
/// speed_end : float, optional
///     Speed at the end, m/s (constant speed without it).
///
/// Raises
/// ------
/// ValueError
///     For distances that do not increase strictly, fewer than 2 points, distances and heights
///     of unequal lengths, or another invalid value.
///
/// Examples
/// --------
/// A crest 1 m in, driven at 2 m/s (the road lasts 3 m / 2 m/s):
///     >>> r = ProfileRoad([0.0, 1.0, 2.0, 3.0], [0.0, 0.1, 0.0, -0.1], 2.0)
///     >>> round(r.height([0.5]).item(), 4), r.duration
///     (0.1, 1.5)
#[pyclass(name = "ProfileRoad", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PyProfileRoad;

#[pymethods]
impl PyProfileRoad {
    #[new]
    #[pyo3(signature = (distance, height, speed, speed_end=None))]
    fn new(
        distance: Reals,
        height: Reals,
        speed: f64,
        speed_end: Option<f64>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let p = DistanceProfile::from_samples(distance.0, height.0, speed, speed_end)
            .map_err(value_error)?;
        Ok(road_subclass(PyProfileRoad, RoadInput::from(p)))
    }
}
