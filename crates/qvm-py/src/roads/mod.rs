//! The roads: `Road`, the base class of every road, and its kinds, one per module.

mod bumps;
mod flat;
mod iso8608;
mod profile;
mod registry;
mod sine;

pub use bumps::{PyBumps, PyCosineBump, PyDoubleBump};
pub use flat::PyFlat;
pub use iso8608::{iso8608_class_limits, PyIso8608Road};
pub use profile::PyProfileRoad;
pub use registry::{road, roads};
pub use sine::PySine;

use crate::convert::Reals;
use crate::errors::value_error;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::{PyClass, PyClassInitializer};
use qvm_core::road::{Road, RoadInput, RoadKind};

/// A road input z_r(t), the base class of every road.
///
/// Build one with `DoubleBump`, `CosineBump`, `Bumps`, `Sine` or `Flat` (or `Iso8608Road`,
/// `ProfileRoad`, `qvm_rs.road`); `Road` itself cannot be created. Every road gives its height
/// at any times (`height`), its breakpoints and, for a profile road, its duration and knots.
///
/// Examples
/// --------
/// Every road is a `Road`:
///     >>> r = DoubleBump()
///     >>> isinstance(r, Road), round(r.height([0.625]).item(), 4)
///     (True, 0.05)
#[pyclass(name = "Road", module = "qvm_rs", subclass, frozen)]
#[derive(Clone)]
pub struct PyRoad {
    pub inner: RoadInput,
    /// The registry kind and values it was built from, by `qvm_rs.road` (its repr and
    /// pickle then come from them).
    pub spec: Option<(&'static RoadKind, Vec<f64>)>,
}

#[pymethods]
impl PyRoad {
    /// Road height at each time, m.
    fn height<'py>(&self, py: Python<'py>, t: Reals) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(self
            .inner
            .heights_checked(&t.0)
            .map_err(value_error)?
            .into_pyarray(py))
    }

    /// Instants in (t0, t1) where the road's formula changes.
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        self.inner.breakpoints(t0, t1)
    }

    /// Time to drive a profile road, s; None for roads without an end.
    #[getter]
    fn duration(&self) -> Option<f64> {
        self.inner.duration()
    }

    /// The knots (distance, height) of a profile road, m.
    fn profile<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
        match &self.inner {
            RoadInput::Profile(p) => {
                let (x, z) = p.samples();
                Ok((x.to_vec().into_pyarray(py), z.to_vec().into_pyarray(py)))
            }
            _ => Err(PyValueError::new_err(
                "only profile roads (Iso8608Road, ProfileRoad) have a distance profile",
            )),
        }
    }

    /// Pickling: the class and the arguments that rebuild the road.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let cls = slf.get_type().into_any();
        let name = slf.get_type().name()?.to_string();
        let me = slf.borrow();
        if let (RoadInput::Bumps(seq), "CosineBump") = (&me.inner, name.as_str()) {
            let b = seq.bumps()[0];
            if let Some(v) = b.speed {
                // Keyword-only speed: rebuilt by qvm_rs._pickle.cosine_bump.
                let f = py.import("qvm_rs._pickle")?.getattr("cosine_bump")?;
                let args = (b.height, b.start, b.duration, v)
                    .into_pyobject(py)?
                    .into_any();
                return Ok((f, args));
            }
        }
        if let (RoadInput::Open(r), None) = (&me.inner, &me.spec) {
            if std::ptr::eq(r.kind(), &qvm_core::road::MEASURED) {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "a road whose profile is a Python callable does not pickle; give the profile as (distance, height) samples",
                ));
            }
        }
        if let Some((kind, values)) = me.registry_spec() {
            // Rebuilt from its kind's registry entry by qvm_rs._core.road.
            let f = py.import("qvm_rs._core")?.getattr("road")?;
            // A measured road's samples are its data, beside its values.
            let profile = match &me.inner {
                RoadInput::Profile(p) if std::ptr::eq(kind, &qvm_core::road::MEASURED) => {
                    let (x, z) = p.samples();
                    Some((x.to_vec(), z.to_vec()))
                }
                _ => None,
            };
            let args = (kind.name, given_values(kind, &values), profile)
                .into_pyobject(py)?
                .into_any();
            return Ok((f, args));
        }
        let args: Bound<'py, PyAny> = match (&me.inner, name.as_str()) {
            (RoadInput::Flat, _) => ().into_pyobject(py)?.into_any(),
            (RoadInput::Sine(s), _) => (s.amplitude, s.omega, s.phase)
                .into_pyobject(py)?
                .into_any(),
            (RoadInput::Bumps(seq), "CosineBump") => {
                let b = seq.bumps()[0];
                (b.height, b.start, b.duration)
                    .into_pyobject(py)?
                    .into_any()
            }
            (RoadInput::Bumps(seq), "DoubleBump") => {
                let (a, b) = (seq.bumps()[0], seq.bumps()[1]);
                (a.height, b.height, a.start, a.duration, b.start, b.duration)
                    .into_pyobject(py)?
                    .into_any()
            }
            (RoadInput::Bumps(seq), _) => {
                let list: Vec<(f64, f64, f64)> = seq
                    .bumps()
                    .iter()
                    .map(|b| (b.height, b.start, b.duration))
                    .collect();
                (list,).into_pyobject(py)?.into_any()
            }
            (RoadInput::Profile(p), _) => {
                let (x, z) = p.samples();
                let t = p.travel();
                let end = (t.accel != 0.0).then(|| {
                    (t.speed * t.speed + 2.0 * t.accel * p.length())
                        .max(0.0)
                        .sqrt()
                });
                (x.to_vec(), z.to_vec(), t.speed, end)
                    .into_pyobject(py)?
                    .into_any()
            }
            (RoadInput::Open(_), _) => unreachable!("rebuilt from the registry above"),
        };
        Ok((cls, args))
    }

    /// The road's kind and parameters in a line (bumps as `(height, start, duration)`, a
    /// profile by its size, not its points).
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let py = slf.py();
        let name = slf.get_type().name()?;
        let me = slf.borrow();
        if let Some((kind, values)) = me.registry_spec() {
            let values: Vec<String> = given_values(kind, &values)
                .iter()
                .map(|(n, v)| format!("{n}={}", py_float(py, *v)))
                .collect();
            // A measured road given as a callable shows it (its Debug is `profile=<...>`).
            let function = match (&me.inner, &me.spec) {
                (RoadInput::Open(r), None) if std::ptr::eq(kind, &qvm_core::road::MEASURED) => {
                    Some(format!("{r:?}"))
                }
                _ => None,
            };
            let args = std::iter::once(format!("'{}'", kind.name))
                .chain(function)
                .chain(values);
            return Ok(format!("road({})", args.collect::<Vec<_>>().join(", ")));
        }
        Ok(match &me.inner {
            RoadInput::Flat => format!("{name}()"),
            RoadInput::Sine(s) => format!(
                "{name}(amplitude={}, omega={}, phase={})",
                py_float(py, s.amplitude),
                py_float(py, s.omega),
                py_float(py, s.phase)
            ),
            RoadInput::Bumps(seq) => {
                let bumps: Vec<String> = seq
                    .bumps()
                    .iter()
                    .map(|b| {
                        format!(
                            "({}, {}, {})",
                            py_float(py, b.height),
                            py_float(py, b.start),
                            py_float(py, b.duration)
                        )
                    })
                    .collect();
                // A single bump's crossing speed (the double bump's follow from the paper's
                // lengths, docs/half-car.md).
                match seq.bumps() {
                    [b] if b.speed.is_some() => format!(
                        "{name}([{}], speed={})",
                        bumps.join(", "),
                        py_float(py, b.speed.unwrap_or(f64::NAN))
                    ),
                    _ => format!("{name}([{}])", bumps.join(", ")),
                }
            }
            RoadInput::Profile(p) => format!(
                "{name}(points={}, length={}, speed={}, duration={})",
                p.samples().0.len(),
                py_float(py, p.length()),
                py_float(py, p.travel().speed),
                py_float(py, p.duration())
            ),
            RoadInput::Open(_) => unreachable!("described from the registry above"),
        })
    }
}

/// A float as Python prints it (`15.0`, `0.05`, `3e-05`).
pub fn py_float(py: Python<'_>, x: f64) -> String {
    pyo3::types::PyFloat::new(py, x)
        .repr()
        .map_or_else(|_| x.to_string(), |r| r.to_string())
}

pub(crate) fn road_subclass<T: PyClass<BaseType = PyRoad>>(
    t: T,
    road: RoadInput,
) -> PyClassInitializer<T> {
    PyClassInitializer::from(PyRoad {
        inner: road,
        spec: None,
    })
    .add_subclass(t)
}

impl PyRoad {
    /// The registry kind and values of a road built by `qvm_rs.road`, or of a road of a kind
    /// beyond the classes (which knows its own).
    pub fn registry_spec(&self) -> Option<(&'static RoadKind, Vec<f64>)> {
        match (&self.spec, &self.inner) {
            (Some(spec), _) => Some(spec.clone()),
            (None, RoadInput::Open(r)) => Some((r.kind(), r.values())),
            _ => None,
        }
    }
}

/// A kind's parameter values by name (those left out omitted).
pub(crate) fn given_values(kind: &RoadKind, values: &[f64]) -> Vec<(&'static str, f64)> {
    kind.parameters
        .iter()
        .zip(values)
        .filter(|(_, v)| !v.is_nan())
        .map(|(p, v)| (p.name, *v))
        .collect()
}
