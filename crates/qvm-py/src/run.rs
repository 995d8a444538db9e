//! Runs: one, many, the objective and the gain grid, and the record that derives a run's
//! signals from its states.

use crate::analysis::weighting_of;
use crate::config::PyConfig;
use crate::errors::value_error;
use crate::model::{vehicle_model, ModelKeywords};
use crate::reports;
use numpy::{IntoPyArray, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use qvm_core::batch::objective_grid_observed;
use qvm_core::{objective, simulate_states, ModeRecord, Sample, SimulationConfig, StateRun};

/// What a run's states do not tell (its modes, an actuator lag's force) and its configuration:
/// derives every other signal from the states.
#[pyclass(name = "ModeRecord", module = "qvm_rs", frozen)]
pub struct PyModeRecord {
    config: SimulationConfig,
    record: ModeRecord,
}

#[pymethods]
impl PyModeRecord {
    /// The signals of `SIGNALS` that are not states (a dict of arrays) and the device's effort
    /// (`"actuator"`, a dict), from the run's times `t` and states `y` (shape (4, n)).
    fn derive<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (t, y) = (t.as_slice()?, y.as_slice()?);
        // The GIL stays held: the arrays are Python's and are read in place.
        let (block, effort) = self
            .record
            .derive_rows(&self.config, t, y)
            .map_err(value_error)?;
        // Each signal is a row of one read-only block.
        let rows = ModeRecord::DERIVED.len();
        let block = read_only(block.into_pyarray(py).reshape([rows, t.len()])?)?;
        let d = PyDict::new(py);
        for (i, &k) in ModeRecord::DERIVED.iter().enumerate() {
            d.set_item(Sample::NAMES[k], block.get_item(i)?)?;
        }
        d.set_item("actuator", reports::actuator(py, &effort)?)?;
        Ok(d)
    }

    /// ISO 2631-1 ride comfort and road holding of the run from its times `t` and states `y`
    /// (the same numbers as `qvm-cli comfort` from the same run).
    fn ride_metrics<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
        weighting: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let w = weighting_of(weighting)?;
        let m = qvm_core::analysis::comfort::ride_metrics_of_states(
            &self.config,
            &self.record,
            t.as_slice()?,
            y.as_slice()?,
            w,
        )
        .map_err(value_error)?;
        let d = PyDict::new(py);
        d.set_item("a_w", m.comfort.a_w)?;
        d.set_item("vdv", m.comfort.vdv)?;
        d.set_item("mtvv", m.comfort.mtvv)?;
        d.set_item("crest_factor", m.comfort.crest_factor)?;
        d.set_item("comfort_band", m.comfort.band)?;
        d.set_item("rms_dynamic_tire_load", m.rms_dynamic_tire_load)?;
        d.set_item("dynamic_load_ratio", m.dynamic_load_ratio)?;
        d.set_item("max_suspension_travel", m.max_suspension_travel)?;
        Ok(d)
    }
}

/// `a`, made read-only: a run's signals all follow from one another, so none may be edited.
pub fn read_only<'py, T>(a: Bound<'py, T>) -> PyResult<Bound<'py, T>> {
    a.as_any()
        .call_method1(intern!(a.py(), "setflags"), (false,))?;
    Ok(a)
}

fn to_dict<'py>(
    py: Python<'py>,
    config: SimulationConfig,
    run: StateRun,
) -> PyResult<Bound<'py, PyDict>> {
    // The keys are interned: the same string objects every run, hashed once.
    let d = PyDict::new(py);
    let n = run.t.len();
    d.set_item(intern!(py, "t"), read_only(run.t.into_pyarray(py))?)?;
    d.set_item(
        intern!(py, "y"),
        read_only(run.states.into_pyarray(py).reshape([4, n])?)?,
    )?;
    let s = &run.summary;
    d.set_item(intern!(py, "status"), s.status.code())?;
    d.set_item(intern!(py, "success"), s.status.is_success())?;
    d.set_item(intern!(py, "message"), s.explain(&config.solver))?;
    d.set_item(intern!(py, "t_final"), s.t_final)?;
    d.set_item(intern!(py, "nfev"), s.stats.nfev)?;
    d.set_item(intern!(py, "naccept"), s.stats.naccept)?;
    d.set_item(intern!(py, "nreject"), s.stats.nreject)?;
    d.set_item(intern!(py, "switches"), s.switches)?;
    d.set_item(intern!(py, "slides"), s.slides)?;
    d.set_item(intern!(py, "sliding_time"), s.sliding_time)?;
    d.set_item(
        intern!(py, "contact_loss"),
        reports::contact_loss(py, &s.contact_loss)?,
    )?;
    d.set_item(intern!(py, "airborne"), reports::airborne(py, &s.airborne)?)?;
    d.set_item(intern!(py, "stops"), reports::stops(py, &s.stops)?)?;
    d.set_item(
        intern!(py, "range_exit"),
        s.range_exit.map(|e| e.to_string()),
    )?;
    d.set_item(intern!(py, "objective"), s.objective)?;
    d.set_item(
        intern!(py, "record"),
        PyModeRecord {
            config,
            record: run.record,
        },
    )?;
    Ok(d)
}

/// Run one configuration; returns a dict with the times, the states (4, n), the statistics
/// and the record that derives the other signals.
#[pyfunction]
pub fn run<'py>(py: Python<'py>, config: PyRef<'_, PyConfig>) -> PyResult<Bound<'py, PyDict>> {
    let cfg = config.inner.clone();
    let run = py.detach(|| simulate_states(&cfg)).map_err(value_error)?;
    to_dict(py, cfg, run)
}

/// Run many configurations in parallel (`threads=None`: all cores).
#[pyfunction]
#[pyo3(signature = (configs, threads=None))]
pub fn run_many<'py>(
    py: Python<'py>,
    configs: Vec<PyRef<'_, PyConfig>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyList>> {
    let cfgs: Vec<SimulationConfig> = configs.iter().map(|c| c.inner.clone()).collect();
    let results = py
        .detach(|| qvm_core::batch::map_parallel(&cfgs, threads, simulate_states))
        .map_err(value_error)?;
    let list = PyList::empty(py);
    for (r, cfg) in results.into_iter().zip(cfgs) {
        list.append(to_dict(py, cfg, r.map_err(value_error)?)?)?;
    }
    Ok(list)
}

/// The objective of one configuration: (f, success, message).
#[pyfunction]
pub fn objective_of(py: Python<'_>, config: PyRef<'_, PyConfig>) -> PyResult<(f64, bool, String)> {
    let cfg = config.inner.clone();
    let s = py.detach(move || objective(&cfg)).map_err(value_error)?;
    Ok((s.objective, s.status.is_success(), s.status.message()))
}

/// The objective over a (bs, bu) grid, on every corner that has them, of the run's model (the
/// quarter car of `config`, or the half car of `vehicle` with its axles' `keywords`): an array
/// of shape (len(bs_values), len(bu_values)).
#[pyfunction]
#[pyo3(signature = (config, bs_values, bu_values, threads=None, *, lanes=None, keywords=None))]
pub fn grid<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    bs_values: Vec<f64>,
    bu_values: Vec<f64>,
    threads: Option<usize>,
    lanes: Option<String>,
    keywords: Option<ModelKeywords>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, usize)> {
    let model = vehicle_model(&config, keywords)?;
    let lanes =
        qvm_core::run::lane_width(crate::convert::parsed("lanes", lanes.as_deref())?, || {
            model.runs_in_lanes()
        })
        .map_err(value_error)?;
    let (nb, nu) = (bs_values.len(), bu_values.len());
    let g = py
        .detach(move || {
            objective_grid_observed(&*model, &bs_values, &bu_values, threads, lanes, &|| ())
        })
        .map_err(value_error)?;
    let arr = g.f.into_pyarray(py).reshape([nb, nu])?;
    Ok((arr, g.failures))
}
