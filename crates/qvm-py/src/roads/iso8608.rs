//! The ISO 8608 random road, and its classes' limits.

use super::{py_float, road_subclass, PyRoad};
use crate::convert::Reals;
use crate::errors::value_error;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::PyClassInitializer;
use qvm_core::road::{Coherence, Iso8608, RoadClass, RoadInput};

/// An ISO 8608 random road of class A-H (or explicit gd_n0, m^3) driven at `speed` m/s.
///
/// The profile is drawn over distance by harmonic superposition, with random phases from
/// `seed`: the same arguments give the same road. Every default is the core's (the road
/// registry's, as `qvm_rs.roads()` lists them).
///
/// Parameters
/// ----------
/// road_class : str, optional
///     The class, "A" to "H".
/// speed : float, optional
///     Speed at the start, m/s.
/// length : float, optional
///     Length, m.
/// seed : int, optional
///     Seed of the random phases, an integer from 0 to 2^53 - 1.
/// gd_n0 : float, optional
///     Displacement PSD at the reference spatial frequency, Gd(n0), m^3, in place of the
///     class's.
/// waviness : float, optional
///     Waviness w of the PSD (2 in ISO 8608's classes).
/// n_min : float, optional
///     Lowest spatial frequency, cycles/m.
/// n_max : float, optional
///     Highest spatial frequency, cycles/m.
/// speed_end : float, optional
///     Speed at the end, m/s (constant speed without it).
/// harmonics : int, optional
///     Number of harmonics; by default the spacing is a multiple of 1/length, which makes the
///     harmonics orthogonal over the road, with at most 2048 of them.
///
/// Raises
/// ------
/// TypeError
///     For a `seed` that is not an integer.
/// ValueError
///     For an unknown class, a seed out of range or another invalid value; the message names
///     it.
///
/// Examples
/// --------
/// 100 m of class C driven at 15 m/s, seed 2:
///     >>> r = Iso8608Road("C", 15.0, 100.0, seed=2)
///     >>> round(r.duration, 4), r.gd_n0, round(r.rms_height, 4)
///     (6.6667, 0.000256, 0.0152)
#[pyclass(name = "Iso8608Road", module = "qvm_rs", extends = PyRoad, frozen)]
pub struct PyIso8608Road {
    /// RMS height of the realised profile, m.
    #[pyo3(get)]
    rms_height: f64,
    /// The whole specification (the getters read it, sweeps vary it, pickling rebuilds from
    /// it).
    pub spec: Iso8608,
}

#[pymethods]
impl PyIso8608Road {
    #[new]
    #[pyo3(signature = (road_class=None, speed=Iso8608::default_road().speed,
        length=Iso8608::default_road().length, seed=None, *, gd_n0=None,
        waviness=Iso8608::default_road().waviness, n_min=Iso8608::default_road().n_min,
        n_max=Iso8608::default_road().n_max, speed_end=None, harmonics=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        road_class: Option<&str>,
        speed: f64,
        length: f64,
        seed: Option<&Bound<'_, PyAny>>,
        gd_n0: Option<f64>,
        waviness: f64,
        n_min: f64,
        n_max: f64,
        speed_end: Option<f64>,
        harmonics: Option<usize>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let class: RoadClass = match road_class {
            Some(c) => c.parse().map_err(value_error)?,
            None => Iso8608::DEFAULT_CLASS,
        };
        let spec = Iso8608 {
            gd_n0: gd_n0.unwrap_or(class.gd_n0()),
            waviness,
            n_min,
            n_max,
            speed_end,
            harmonics,
            ..Iso8608::class(class, speed, length, seed_of(seed)?)
        };
        PyIso8608Road::from_spec(&spec)
    }

    /// Speed at the start, m/s.
    #[getter]
    fn speed(&self) -> f64 {
        self.spec.speed
    }
    /// Length, m.
    #[getter]
    fn length(&self) -> f64 {
        self.spec.length
    }
    /// Seed of the random phases.
    #[getter]
    fn seed(&self) -> u64 {
        self.spec.seed
    }
    /// Displacement PSD at the reference spatial frequency, Gd(n0), m^3.
    #[getter]
    fn gd_n0(&self) -> f64 {
        self.spec.gd_n0
    }
    /// Waviness w of the PSD.
    #[getter]
    fn waviness(&self) -> f64 {
        self.spec.waviness
    }
    /// Lowest spatial frequency, cycles/m.
    #[getter]
    fn n_min(&self) -> f64 {
        self.spec.n_min
    }
    /// Highest spatial frequency, cycles/m.
    #[getter]
    fn n_max(&self) -> f64 {
        self.spec.n_max
    }

    /// The two tracks `separation` m apart (distance, left height, right height), m: the left
    /// is this road's profile, the right drawn with `coherence` (docs/full-car.md).
    #[pyo3(signature = (separation, coherence=Coherence::default().name()))]
    fn tracks<'py>(
        &self,
        py: Python<'py>,
        separation: f64,
        coherence: &str,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    )> {
        let c: Coherence = coherence.parse().map_err(value_error)?;
        let [l, r] = self
            .spec
            .realise_tracks(separation, c)
            .map_err(value_error)?;
        let (x, zl) = l.samples();
        Ok((
            x.to_vec().into_pyarray(py),
            zl.to_vec().into_pyarray(py),
            r.samples().1.to_vec().into_pyarray(py),
        ))
    }

    /// The coherence of its two tracks `separation` m apart at the wavenumbers `n`
    /// (cycles/m): the cross-spectrum over the spectrum.
    #[pyo3(signature = (n, separation, coherence=Coherence::default().name()))]
    fn coherence<'py>(
        &self,
        py: Python<'py>,
        n: Reals,
        separation: f64,
        coherence: &str,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let c: Coherence = coherence.parse().map_err(value_error)?;
        let g: Vec<f64> =
            n.0.iter()
                .map(|&n| c.checked_at(self.spec.waviness, n, separation))
                .collect::<qvm_core::Result<_>>()
                .map_err(value_error)?;
        Ok(g.into_pyarray(py))
    }

    /// Pickling: the specification, rebuilt (and realised again, identically) by
    /// `qvm_rs._pickle.iso8608`.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let s = &self.spec;
        let d = PyDict::new(py);
        d.set_item("gd_n0", s.gd_n0)?;
        d.set_item("speed", s.speed)?;
        d.set_item("length", s.length)?;
        d.set_item("seed", s.seed)?;
        d.set_item("waviness", s.waviness)?;
        d.set_item("n_min", s.n_min)?;
        d.set_item("n_max", s.n_max)?;
        d.set_item("speed_end", s.speed_end)?;
        d.set_item("harmonics", s.harmonics)?;
        let f = py.import("qvm_rs._pickle")?.getattr("iso8608")?;
        Ok((f, (d,)))
    }

    /// `Iso8608Road(class='C', speed=15.0, length=500.0, seed=1)`, with `gd_n0` for a road
    /// between the classes.
    fn __repr__(&self, py: Python<'_>) -> String {
        let s = &self.spec;
        let level = match RoadClass::of_gd_n0(s.gd_n0) {
            Some(c) => format!("class='{c:?}'"),
            None => format!("gd_n0={}", py_float(py, s.gd_n0)),
        };
        format!(
            "Iso8608Road({level}, speed={}, length={}, seed={})",
            py_float(py, s.speed),
            py_float(py, s.length),
            s.seed
        )
    }
}

impl PyIso8608Road {
    /// The road of a core specification.
    pub fn from_spec(spec: &Iso8608) -> PyResult<PyClassInitializer<Self>> {
        let profile = spec.realise().map_err(value_error)?;
        let me = PyIso8608Road {
            rms_height: spec.rms_height(),
            spec: spec.clone(),
        };
        Ok(road_subclass(me, RoadInput::from(profile)))
    }
}

/// The phases' seed: a non-negative integer (`ValueError` out of range, `TypeError` for another
/// type); the core's default when not given.
fn seed_of(seed: Option<&Bound<'_, PyAny>>) -> PyResult<u64> {
    let Some(s) = seed else {
        return Ok(Iso8608::default_road().seed);
    };
    if !s.is_instance_of::<pyo3::types::PyInt>() || s.is_instance_of::<pyo3::types::PyBool>() {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "seed must be an integer, got {}",
            s.get_type().name()?
        )));
    }
    s.extract::<u64>()
        .ok()
        .filter(|v| *v <= Iso8608::MAX_SEED)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "invalid seed = {s}: must be an integer from 0 to {}",
                Iso8608::MAX_SEED
            ))
        })
}

/// The class limits (lower, upper) of Gd(n0) of an ISO 8608 class, m^3.
#[pyfunction]
pub fn iso8608_class_limits(road_class: &str) -> PyResult<(f64, f64, f64)> {
    let c: RoadClass = road_class.parse().map_err(value_error)?;
    let (lo, hi) = c.limits();
    Ok((lo, c.gd_n0(), hi))
}
