//! Cosine bumps: one, the paper's double bump, and a sequence.

use super::{road_subclass, PyRoad};
use crate::convert::Triples;
use crate::errors::value_error;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::PyClassInitializer;
use qvm_core::road::{BumpSequence, CosineBump, RoadInput, DOUBLE_BUMP};

fn bump(
    height: f64,
    start: f64,
    duration: Option<f64>,
    length: Option<f64>,
    speed: Option<f64>,
) -> PyResult<CosineBump> {
    match (duration, length, speed) {
        (Some(d), None, None) => CosineBump::new(height, start, d),
        (Some(d), None, Some(v)) => CosineBump::crossed_at(height, start, d, v),
        (None, Some(l), Some(v)) => CosineBump::from_length(height, start, l, v),
        _ => {
            return Err(PyValueError::new_err(
                "give a bump duration= (and optionally the speed= it is crossed at, m/s), or length= (m) and speed=",
            ))
        }
    }
    .map_err(value_error)
}

/// One cosine bump z_r = H/2 (1 - cos(2 pi (t - start)/duration)) on [start, start + duration].
///
/// Give its `duration` (and optionally the `speed` it is crossed at), or its `length` and
/// `speed`.
///
/// Parameters
/// ----------
/// height : float
///     Bump height H, m (negative for a pothole).
/// start : float
///     Start time, s.
/// duration : float, optional
///     Duration, s.
/// length : float, optional
///     Length, m, with `speed` in place of `duration`.
/// speed : float, optional
///     The speed it is crossed at, m/s: a half car's rear wheel meets it a wheelbase over this
///     speed later.
///
/// Raises
/// ------
/// ValueError
///     Unless given `duration` (with or without `speed`) or `length` and `speed`; for an
///     invalid value, naming it.
///
/// Examples
/// --------
/// A 2 cm bump from 1 s, 1 m long crossed at 4 m/s (so lasting 0.25 s), at its top:
///     >>> b = CosineBump(0.02, 1.0, length=1.0, speed=4.0)
///     >>> round(b.height([1.125]).item(), 4)
///     0.02
#[pyclass(name = "CosineBump", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PyCosineBump;

#[pymethods]
impl PyCosineBump {
    #[new]
    #[pyo3(signature = (height, start, duration=None, *, length=None, speed=None))]
    fn new(
        height: f64,
        start: f64,
        duration: Option<f64>,
        length: Option<f64>,
        speed: Option<f64>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let b = bump(height, start, duration, length, speed)?;
        let seq = BumpSequence::new(vec![b]).map_err(value_error)?;
        Ok(road_subclass(PyCosineBump, RoadInput::Bumps(seq)))
    }
}

/// The paper's double cosine bump (Eq. 23, Table 3), with adjustable heights and timing.
///
/// Each bump keeps the paper's length, so its duration sets the speed it is crossed at (a half
/// car's rear wheel meets it a wheelbase over that speed later). Every default is the paper's
/// (the core's, as `qvm_rs.roads()` lists them).
///
/// Parameters
/// ----------
/// height1 : float, optional
///     Height of bump 1, m.
/// height2 : float, optional
///     Height of bump 2, m.
/// start1 : float, optional
///     Start of bump 1, s.
/// duration1 : float, optional
///     Duration of bump 1, s.
/// start2 : float, optional
///     Start of bump 2, s.
/// duration2 : float, optional
///     Duration of bump 2, s.
///
/// Raises
/// ------
/// ValueError
///     For an invalid value or overlapping bumps; the message names the value (`start2`).
///
/// Examples
/// --------
/// The paper's road at the top of its first bump:
///     >>> r = DoubleBump()
///     >>> round(r.height([0.625]).item(), 4)
///     0.05
#[pyclass(name = "DoubleBump", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PyDoubleBump;

#[pymethods]
impl PyDoubleBump {
    #[new]
    #[pyo3(signature = (height1=DOUBLE_BUMP.default_of("height1"), height2=DOUBLE_BUMP.default_of("height2"),
        start1=DOUBLE_BUMP.default_of("start1"), duration1=DOUBLE_BUMP.default_of("duration1"),
        start2=DOUBLE_BUMP.default_of("start2"), duration2=DOUBLE_BUMP.default_of("duration2")))]
    fn new(
        height1: f64,
        height2: f64,
        start1: f64,
        duration1: f64,
        start2: f64,
        duration2: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        let seq = BumpSequence::paper_shaped(
            [height1, height2],
            [start1, start2],
            [duration1, duration2],
        )
        .map_err(value_error)?;
        Ok(road_subclass(PyDoubleBump, RoadInput::Bumps(seq)))
    }
}

/// A sequence of non-overlapping cosine bumps, each given as (height, start, duration).
///
/// Parameters
/// ----------
/// bumps : sequence of (float, float, float)
///     The bumps, each (height m, start s, duration s) as `CosineBump` takes them, in any
///     order (they are sorted by start time).
///
/// Raises
/// ------
/// ValueError
///     For overlapping bumps or an invalid value; the message names it.
///
/// Examples
/// --------
/// Two 3 cm bumps, at 1 s and at 2 s:
///     >>> r = Bumps([(0.03, 1.0, 0.2), (0.03, 2.0, 0.2)])
///     >>> [round(float(z), 4) for z in r.height([1.1, 1.5, 2.1])]
///     [0.03, 0.0, 0.03]
#[pyclass(name = "Bumps", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PyBumps;

#[pymethods]
impl PyBumps {
    #[new]
    fn new(bumps: Triples) -> PyResult<PyClassInitializer<Self>> {
        let list = bumps
            .0
            .into_iter()
            .map(|(h, s, d)| CosineBump::new(h, s, d))
            .collect::<Result<Vec<_>, _>>()
            .map_err(value_error)?;
        let seq = BumpSequence::new(list).map_err(value_error)?;
        Ok(road_subclass(PyBumps, RoadInput::Bumps(seq)))
    }
}
