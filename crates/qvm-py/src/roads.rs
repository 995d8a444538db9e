//! The roads: `Road` and its kinds.

use crate::convert::{Reals, Triples};
use crate::errors::value_error;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::{PyClass, PyClassInitializer};
use qvm_core::road::{
    road_named, BumpSequence, Coherence, CosineBump, DistanceProfile, Iso8608, Road, RoadClass,
    RoadData, RoadInput, RoadKind, Sine, DOUBLE_BUMP, SINE,
};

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

fn road_subclass<T: PyClass<BaseType = PyRoad>>(t: T, road: RoadInput) -> PyClassInitializer<T> {
    PyClassInitializer::from(PyRoad {
        inner: road,
        spec: None,
    })
    .add_subclass(t)
}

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

/// The class limits (lower, upper) of Gd(n0) of an ISO 8608 class, m^3.
#[pyfunction]
pub fn iso8608_class_limits(road_class: &str) -> PyResult<(f64, f64, f64)> {
    let c: RoadClass = road_class.parse().map_err(value_error)?;
    let (lo, hi) = c.limits();
    Ok((lo, c.gd_n0(), hi))
}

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
fn given_values(kind: &RoadKind, values: &[f64]) -> Vec<(&'static str, f64)> {
    kind.parameters
        .iter()
        .zip(values)
        .filter(|(_, v)| !v.is_nan())
        .map(|(p, v)| (p.name, *v))
        .collect()
}

/// The road of the registry's kind `kind` with its parameters by name (the others at their
/// defaults), and a measured road's `profile` as (distance, height).
#[pyfunction]
#[pyo3(signature = (kind, params=None, profile=None, function=None))]
pub fn road(
    py: Python<'_>,
    kind: &str,
    params: Option<Vec<(String, f64)>>,
    profile: Option<(Vec<f64>, Vec<f64>)>,
    function: Option<Py<PyAny>>,
) -> PyResult<PyRoad> {
    let kind = road_named(kind).map_err(value_error)?;
    let params = params.unwrap_or_default();
    let given: Vec<(&str, f64)> = params.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    if let Some(f) = function {
        return function_road(py, kind, &given, f);
    }
    let data = RoadData {
        profile: profile.as_ref().map(|(x, z)| (x.as_slice(), z.as_slice())),
    };
    if data.profile.is_some() && !std::ptr::eq(kind, &qvm_core::road::MEASURED) {
        return Err(PyValueError::new_err(format!(
            "invalid profile: applies to the measured road, not to {}",
            kind.name
        )));
    }
    let values = kind.values(&given, None).map_err(value_error)?;
    Ok(PyRoad {
        inner: (kind.build)(&values, &data).map_err(value_error)?,
        spec: Some((kind, values)),
    })
}

/// A measured road whose profile is the callable `f` of distance, at the kind's speed (no
/// `speed_end`: a callable has no length to slow down over).
fn function_road(
    py: Python<'_>,
    kind: &'static RoadKind,
    given: &[(&str, f64)],
    f: Py<PyAny>,
) -> PyResult<PyRoad> {
    if !std::ptr::eq(kind, &qvm_core::road::MEASURED) {
        return Err(PyValueError::new_err(format!(
            "invalid profile: applies to the measured road, not to {}",
            kind.name
        )));
    }
    if given.iter().any(|(n, _)| *n == "speed_end") {
        return Err(PyValueError::new_err(
            "invalid speed_end: a profile given as a callable has no length to slow down over; give the profile as (distance, height) samples",
        ));
    }
    let values = kind.values(given, None).map_err(value_error)?;
    let road = crate::function_road::FunctionRoad::new(py, f, values[0])?;
    Ok(PyRoad {
        inner: RoadInput::open(road),
        spec: None,
    })
}

/// The registry's road kinds: name, summary, whether a wheel behind reads it by distance, and
/// each parameter's name, unit, summary, default and span (what a study or a slider covers).
#[pyfunction]
pub fn roads(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    qvm_core::road::roads()
        .iter()
        .map(|k| {
            let d = PyDict::new(py);
            d.set_item("name", k.name)?;
            d.set_item("summary", k.summary)?;
            d.set_item("by_distance", k.by_distance)?;
            let params = k
                .parameters
                .iter()
                .map(|p| {
                    let x = PyDict::new(py);
                    x.set_item("name", p.name)?;
                    x.set_item("unit", p.unit)?;
                    x.set_item("summary", p.summary)?;
                    x.set_item("default", p.default)?;
                    x.set_item("span", p.span)?;
                    Ok(x)
                })
                .collect::<PyResult<Vec<_>>>()?;
            d.set_item("parameters", params)?;
            Ok(d)
        })
        .collect()
}
