//! Sweeps: the core's, with the GIL released, as a 2-D array of metrics and the statuses.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::half_car::PyHalfCar;
use crate::progress::report;
use crate::roads::{PyDoubleBump, PyFlat, PyIso8608Road, PyRoad, PySine};
use numpy::{IntoPyArray, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use qvm_core::sweep::{
    check, sweep as run_sweep, sweep_part, GivenLaw, HalfCarFrame, Metric, ModelFrame, Point,
    SweepBase, SweptRoad, Value,
};
use qvm_core::vehicle_model::{model_named, VehicleKey};

/// A column of points: numbers (a float array) or names.
#[derive(FromPyObject)]
pub enum Column {
    Numbers(Vec<f64>),
    Names(Vec<String>),
}

/// The points of columns `names` (each as long as the others), point by point.
fn points_of_columns(names: Vec<String>, columns: Vec<Column>) -> PyResult<Vec<Point>> {
    let n = columns.first().map_or(0, |c| match c {
        Column::Numbers(v) => v.len(),
        Column::Names(v) => v.len(),
    });
    let mut points: Vec<Point> = (0..n).map(|_| Vec::with_capacity(names.len())).collect();
    for (name, column) in names.into_iter().zip(columns) {
        let values: Vec<Value> = match column {
            Column::Numbers(v) => v.into_iter().map(Value::Number).collect(),
            Column::Names(v) => v.into_iter().map(Value::Name).collect(),
        };
        if values.len() != n {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "the column {name} has {} values, the first has {n}",
                values.len()
            )));
        }
        for (p, v) in points.iter_mut().zip(values) {
            p.push((name.clone(), v));
        }
    }
    Ok(points)
}

/// The settings given for every point: the law, its parameters by name, the range, and the
/// end time (where given; a point whose road is built again takes it).
#[derive(FromPyObject, Default)]
pub struct Given {
    #[pyo3(item)]
    law: Option<String>,
    #[pyo3(item)]
    params: Vec<(String, f64)>,
    #[pyo3(item)]
    c_min: Option<f64>,
    #[pyo3(item)]
    c_max: Option<f64>,
    #[pyo3(item)]
    t_end: Option<f64>,
    /// The half car the points run on, if they run on one.
    #[pyo3(item)]
    half_car: Option<HalfFrame>,
    /// Another model the points run on through the one door, if they run on one.
    #[pyo3(item)]
    model: Option<DoorFrame>,
    /// A variable damper's band, checked at each point (whose law decides its device).
    #[pyo3(item)]
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    #[pyo3(item)]
    damper_levels: Option<Vec<f64>>,
}

/// A model of the registry a sweep runs on: its name, vehicle keys and settings.
#[derive(FromPyObject)]
pub struct DoorFrame {
    #[pyo3(item)]
    name: String,
    #[pyo3(item)]
    vehicle: Vec<(String, f64)>,
    #[pyo3(item)]
    speed: Option<f64>,
    #[pyo3(item)]
    seat: Option<f64>,
    #[pyo3(item)]
    seat_y: Option<f64>,
    #[pyo3(item)]
    track: Option<String>,
    #[pyo3(item)]
    track_offset: Option<f64>,
    #[pyo3(item)]
    coherence: Option<String>,
}

impl DoorFrame {
    /// The core's frame; an unknown model, track or coherence is a `ValueError`.
    fn frame(self) -> PyResult<ModelFrame> {
        Ok(ModelFrame {
            vehicle: self
                .vehicle
                .iter()
                .map(|(k, v)| VehicleKey::given(k, *v))
                .collect(),
            speed: self.speed,
            seat: self.seat,
            seat_y: self.seat_y,
            track: crate::convert::parsed("track", self.track.as_deref())?,
            track_offset: self.track_offset,
            coherence: crate::convert::parsed("coherence", self.coherence.as_deref())?,
            ..ModelFrame::of(model_named(&self.name).map_err(value_error)?)
        })
    }
}

/// A half car a sweep runs on: its vehicle, its speed on a road given in time, its seat.
#[derive(FromPyObject)]
pub struct HalfFrame {
    #[pyo3(item)]
    vehicle: Py<PyHalfCar>,
    #[pyo3(item)]
    speed: Option<f64>,
    #[pyo3(item)]
    seat: Option<f64>,
}

fn base_of(
    config: &PyConfig,
    given: Option<Given>,
    road: Option<&Bound<'_, PyRoad>>,
) -> PyResult<SweepBase> {
    let mut g = given.unwrap_or_default();
    let model = g.model.take().map(DoorFrame::frame).transpose()?;
    let mut config = config.inner.clone();
    config.hardware.damper_band = crate::config::band(g.damper_tables, g.damper_levels)?;
    Ok(SweepBase {
        config,
        law: GivenLaw {
            law: g.law,
            params: g.params,
            c_min: g.c_min,
            c_max: g.c_max,
        },
        // A run that names no road takes the core's default, whose values are known.
        road: road.map_or_else(|| Some(SweptRoad::default_road()), swept_road),
        t_end: g.t_end,
        half_car: g.half_car.map(|h| {
            let d = HalfCarFrame::default();
            HalfCarFrame {
                vehicle: h.vehicle.get().inner,
                speed: h.speed.or(d.speed),
                seat: h.seat,
            }
        }),
        model,
        lanes: Default::default(),
    })
}

/// Checks every point without running any, and that every given law setting reaches one (a
/// `ValueError` naming the first that fails): what a distributed sweep does before it sends
/// its chunks. Returns the vehicle keys the points' runs read.
#[pyfunction]
#[pyo3(signature = (config, names, columns, *, given=None, road=None))]
pub fn sweep_check(
    config: PyRef<'_, PyConfig>,
    names: Vec<String>,
    columns: Vec<Column>,
    given: Option<Given>,
    road: Option<Bound<'_, PyRoad>>,
) -> PyResult<Vec<&'static str>> {
    let base = base_of(&config, given, road.as_ref())?;
    check(&base, &points_of_columns(names, columns)?).map_err(value_error)
}

/// Every point of the columns `names` (numbers or names, one value per point) from `config` (whose road `road`, if
/// given, the road parameters vary): the metrics as an array of shape (points, columns), each
/// point's failure (None for success) and the columns' names (a half car's corner metrics
/// once per corner).
#[pyfunction]
#[pyo3(signature = (config, names, columns, metrics, *, given=None, road=None, threads=None, lanes=None, part=false, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    names: Vec<String>,
    columns: Vec<Column>,
    metrics: Vec<String>,
    given: Option<Given>,
    road: Option<Bound<'_, PyRoad>>,
    threads: Option<usize>,
    lanes: Option<String>,
    part: bool,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Vec<Option<String>>, Vec<String>)> {
    let metrics: Vec<Metric> = metrics
        .iter()
        .map(|m| m.parse())
        .collect::<Result<_, _>>()
        .map_err(value_error)?;
    let points = points_of_columns(names, columns)?;
    let mut base = base_of(&config, given, road.as_ref())?;
    // A part of a distributed sweep takes the width the whole was given.
    let lanes = crate::convert::parsed("lanes", lanes.as_deref())?;
    base.lanes = qvm_core::run::lane_width(lanes, || part || base.lanes_apply(&points, &metrics))
        .map_err(value_error)?;
    let columns = base.columns(&metrics);
    let n_metrics = columns.len();
    let total = points.len();
    let mut callback_error: Option<PyErr> = None;
    let (values, failures) = py
        .detach(|| {
            let (mut values, mut failures) = (Vec::new(), Vec::new());
            let run = if part { sweep_part } else { run_sweep };
            run(&base, &points, &metrics, threads, &mut |rows| {
                for r in rows {
                    values.extend_from_slice(&r.values);
                    failures.push(r.failure.clone());
                }
                report(
                    &progress,
                    &mut callback_error,
                    failures.len(),
                    total,
                    "points",
                );
                Ok(())
            })
            .map(|()| (values, failures))
        })
        .map_err(value_error)?;
    if let Some(e) = callback_error {
        return Err(e);
    }
    let n = failures.len();
    Ok((
        values.into_pyarray(py).reshape([n, n_metrics])?,
        failures,
        columns,
    ))
}

/// A road's kind and values, for a sweep that varies them: those of a road made by
/// `qvm_rs.road`, or of the classes that are one kind at their values (`Iso8608Road`,
/// `DoubleBump`, `Sine`, `Flat`); `None` for a measured profile and for bumps of any shape.
fn swept_road(road: &Bound<'_, PyRoad>) -> Option<SweptRoad> {
    use qvm_core::road::{DOUBLE_BUMP, FLAT, SINE};
    use qvm_core::RoadInput;
    if let Ok(iso) = road.cast::<PyIso8608Road>() {
        return Some(SweptRoad::iso(&iso.borrow().spec));
    }
    // A class's road is taken as its kind's at these values where they build it again exactly.
    let inner = &road.borrow().inner;
    let of = |kind: &'static qvm_core::road::RoadKind, values: Vec<f64>| {
        let again = (kind.build)(&values, &Default::default()).ok()?;
        (again == *inner).then_some(SweptRoad { kind, values })
    };
    match inner {
        RoadInput::Bumps(seq) if road.cast::<PyDoubleBump>().is_ok() => {
            let b = seq.bumps();
            let values = b[..2].iter().flat_map(|b| [b.height, b.start, b.duration]);
            return of(&DOUBLE_BUMP, values.collect());
        }
        RoadInput::Sine(s) if road.cast::<PySine>().is_ok() => {
            return of(&SINE, vec![s.amplitude, s.omega, s.phase]);
        }
        RoadInput::Flat if road.cast::<PyFlat>().is_ok() => return of(&FLAT, Vec::new()),
        _ => {}
    }
    // (A measured road's samples are not among its values: it is not swept.)
    road.borrow()
        .registry_spec()
        .filter(|(kind, _)| !std::ptr::eq(*kind, &qvm_core::road::MEASURED))
        .map(|(kind, values)| SweptRoad { kind, values })
}
