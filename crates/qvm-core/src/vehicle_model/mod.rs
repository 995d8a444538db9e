//! The one door for vehicle models: what every model-generic entry point asks of a model
//! (its corners, its tunable parameters and objective, its linearisation), so that the quarter
//! car, the half car and a model from outside the core run through the same code.

pub mod build;
pub mod clairvoyant;
pub mod compared;
pub mod comparison;
mod corners;
mod full;
mod half;
pub mod laws;
mod quarter;
mod report;
pub mod ride;
mod table;

pub use build::{
    model_named, models, register, CornerLaw, ModelInfo, ModelSpec, VehicleKey, DEFAULT_MODEL,
    MODELS,
};
pub use full::full_car_config;
pub use half::{half_car_config, half_car_vehicle};
pub use quarter::quarter_vehicle;
pub use report::{ReportLine, RunReport, Stat};
pub use ride::ComfortAxis;
pub use table::Table;

use crate::analysis::comfort::Weighting;
use crate::analysis::linear_model::LinearModel;
use crate::error::{QvmError, Result};
use crate::model::laws::LawSpec;
use crate::model::DamperSetting;
use crate::ode::SolverStatus;
use crate::optimize::{Bounds, HookeJeevesOptions};
use crate::paper::tuning::{check_starts, search_from_starts};
use crate::paper::{Measure, SearchMap, StartObserver, TuneRow};
use crate::road::RoadInput;
use crate::SystemKind;

/// A vehicle model with its run settings: the quarter car ([`crate::SimulationConfig`]), the
/// half car ([`crate::half_car::HalfCarConfig`]), or one from outside the core.
pub trait VehicleModel: Send + Sync {
    /// The model's name, as `--model` and `model=` spell it.
    fn name(&self) -> &'static str;

    /// The corners' names, front first: the prefixes of their outputs and parameters (none
    /// for a model of one corner).
    fn corners(&self) -> Vec<&'static str>;

    /// An error naming the first setting that is out of range or inconsistent.
    fn check(&self) -> Result<()>;

    /// The tunable parameters, each after its corner's name where the model has several
    /// (`front_bs`).
    fn parameter_names(&self) -> Vec<String>;

    /// The tunable parameters' values, in [`VehicleModel::parameter_names`]' order.
    fn values(&self) -> Vec<f64>;

    /// The box the parameters are tuned in.
    fn tuning_box(&self) -> Result<Bounds>;

    /// The objective with the tunable parameters at `x`, and how its run ended.
    fn objective_at(&self, x: &[f64]) -> Result<(f64, SolverStatus)>;

    /// [`VehicleModel::objective_at`] at each of `xs`, bit for bit, with the runs a model can
    /// batch in SIMD lanes of `lanes` (the quarter car's smooth runs); one by one by default.
    fn objectives_at(
        &self,
        xs: &[Vec<f64>],
        lanes: crate::ode::LaneWidth,
    ) -> Vec<Result<(f64, SolverStatus)>> {
        let _ = lanes;
        xs.iter().map(|x| self.objective_at(x)).collect()
    }

    /// Whether [`VehicleModel::objectives_at`] batches this model's runs in lanes.
    fn runs_in_lanes(&self) -> bool {
        false
    }

    /// The linearisation about equilibrium with its named outputs, or an error naming what
    /// is not linear.
    fn linear_model(&self) -> Result<LinearModel>;

    /// The linear active plant: this vehicle with an ideal actuator at every corner and no
    /// law (the springs' and tires' linear rates, no damper), whose forces are
    /// [`LinearModel::force`]'s columns.
    fn actuated(&self) -> Result<LinearModel>;

    /// The road under each wheel, front first, and the run's end time, s.
    fn wheel_roads(&self) -> Result<(Vec<RoadInput>, f64)>;

    /// The weight `α` of the wheels' acceleration in the objective.
    fn alpha(&self) -> f64;

    /// The largest suspension travel of any corner when every corner is passive (the paper's
    /// non-linear passive system) on this run's road, sampled every `dt_out`, m.
    fn passive_travel(&self, dt_out: f64) -> Result<f64>;

    /// The names of the run's signals with their units, in the order of its rows (`t_s`
    /// first; a corner's after its name, `front_tire_force_N`).
    fn columns(&self) -> Vec<String>;

    /// Run the model, handing each output row to `row` (which returns `false` to stop), and
    /// what the run reports; its counters and summaries only with `stats` (some cost work:
    /// the half car's seat comfort).
    fn stream(&self, row: &mut dyn FnMut(&[f64]) -> bool, stats: bool) -> Result<RunReport>;

    /// This model with every corner on `system`: with its law where the law runs on that
    /// system, the paper's skyhook elsewhere (as [`crate::SimulationConfig::for_system`]).
    fn on_system(&self, system: SystemKind) -> Box<dyn VehicleModel>;

    /// The measured hardware its corners take (`None`: a model that takes none).
    fn hardware(&self) -> Option<&crate::model::Hardware> {
        None
    }

    /// This model with `hardware` in place of its own, unchecked (`None`: a model that takes
    /// none).
    fn with_hardware(&self, _hardware: &crate::model::Hardware) -> Option<Box<dyn VehicleModel>> {
        None
    }

    /// The law each corner runs, by its registry name (`None` where its system runs none).
    fn laws(&self) -> Vec<Option<&'static str>>;

    /// The interval of the run's rows, s.
    fn dt_out(&self) -> f64;

    /// Each corner's static tire load `g (m_s + m_u)`, N, front first.
    fn static_loads(&self) -> Vec<f64>;

    /// The signals the paper's section 6 comparison tabulates: each one's name and its
    /// column in [`VehicleModel::columns`].
    fn compared(&self) -> Vec<(&'static str, String)>;

    /// The ISO 2631-1 axes its comfort is assessed on, the vertical first (the comfort limit's
    /// signal), with `weighting` where the model lets it be chosen, or an error saying why
    /// it does not apply.
    fn comfort_axes(&self, weighting: Weighting) -> Result<Vec<ComfortAxis>>;

    /// The vehicle's parameters with their units, as a report lists them (a corner's after its
    /// name).
    fn vehicle_parameters(&self) -> Vec<(String, f64, &'static str)>;

    /// The vehicle keys its runs read, a corner's without its corner's name (`ks1`): the front
    /// ends refuse a key that no run of a command reads.
    fn vehicle_reads(&self) -> Vec<&'static str>;

    /// This model with `law` on `system` and the variable damper's range `damper` at every
    /// corner (each corner keeps its actuator's settings).
    fn with_law(
        &self,
        law: LawSpec,
        system: SystemKind,
        damper: DamperSetting,
    ) -> Box<dyn VehicleModel>;

    /// What a run with the tunable parameters at `x` gives against the law comparison's
    /// limits: its objective, and the largest travel, the smallest contact force and the
    /// largest device force over every corner; a run that fails is an error saying why.
    fn measure_at(&self, x: &[f64]) -> Result<Measure>;
}

/// The first of `keys` (as a vehicle file names them, a corner's after its name and a dot) that
/// names a Table 1 parameter not among `reads`: a key that no run reads. A key given with its
/// value is passed over where that value is Table 1's, which the runs would not read either.
///
/// ```
/// use qvm_core::vehicle_model::unread_key;
/// let reads = ["ms", "mu", "ks1"];
/// let keys = [("mass", None), ("front.ks1", None), ("rear_left.csh1", Some(1500.0))];
/// assert_eq!(unread_key(keys, &reads), Some("rear_left.csh1"));
/// assert_eq!(unread_key([("rear_left.csh1", Some(3482.0))], &reads), None);
/// ```
pub fn unread_key<'a>(
    keys: impl IntoIterator<Item = (&'a str, Option<f64>)>,
    reads: &[&str],
) -> Option<&'a str> {
    let table1 = crate::vehicle::Vehicle::field_names();
    let paper = crate::vehicle::Vehicle::paper();
    keys.into_iter()
        .find(|(key, value)| {
            let name = key.rsplit('.').next().unwrap_or(key);
            table1.contains(&name)
                && !reads.contains(&name)
                && value.is_none_or(|v| paper.get(name) != Some(v))
        })
        .map(|(key, _)| key)
}

/// The column of `signal` (a column name after its unit, `tire_force_N`) at `corner`: the
/// name itself for a model of one corner.
pub fn corner_column(corner: Option<&str>, signal: &str) -> String {
    corner.map_or_else(|| signal.to_string(), |c| format!("{c}_{signal}"))
}

/// The corners as [`corner_column`] takes them: one unnamed corner where the model names none.
pub fn corner_prefixes(model: &dyn VehicleModel) -> Vec<Option<&'static str>> {
    let corners = model.corners();
    if corners.is_empty() {
        vec![None]
    } else {
        corners.into_iter().map(Some).collect()
    }
}

/// The positions of the parameter `name` in `model`'s parameters: the parameter itself, or
/// the same parameter of every corner that has it (`bs` is `front_bs` and `rear_bs`).
///
/// ```
/// use qvm_core::half_car::HalfCarConfig;
/// use qvm_core::vehicle_model::positions;
/// let half = HalfCarConfig { front: Default::default(), ..Default::default() };
/// let active = qvm_core::half_car::AxleSetup { system: qvm_core::SystemKind::Active, ..Default::default() };
/// let half = HalfCarConfig { front: active.clone(), rear: active, ..half };
/// assert_eq!(positions(&half, "bu").unwrap(), [1, 3]);
/// assert!(positions(&half, "c_max").is_err());
/// ```
pub fn positions(model: &dyn VehicleModel, name: &str) -> Result<Vec<usize>> {
    let names = model.parameter_names();
    let corners = model.corners();
    let at: Vec<usize> = names
        .iter()
        .enumerate()
        .filter(|(_, n)| n.as_str() == name || corners.iter().any(|c| **n == format!("{c}_{name}")))
        .map(|(i, _)| i)
        .collect();
    if at.is_empty() {
        return Err(QvmError::Inconsistent {
            field: name.into(),
            reason: format!(
                "is not a tunable parameter of this {} (its parameters: {})",
                model.name(),
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            ),
        });
    }
    Ok(at)
}

/// The objective as a function of the parameters: a run that fails counts as non-finite, so
/// that a search never accepts it.
pub fn objective_fn(model: &dyn VehicleModel) -> impl Fn(&[f64]) -> f64 + '_ {
    move |x: &[f64]| objective_value(model.objective_at(x))
}

/// An objective's value for an optimiser or a grid: NaN for a run that failed or was refused.
pub fn objective_value(run: Result<(f64, SolverStatus)>) -> f64 {
    match run {
        Ok((f, status)) if status.is_success() => f,
        _ => f64::NAN,
    }
}

/// Hooke-Jeeves on `model`'s parameters from each start over `bounds`.
pub fn tune(
    model: &dyn VehicleModel,
    starts: &[Vec<f64>],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    observer: Option<&mut StartObserver<'_>>,
) -> Result<Vec<TuneRow>> {
    check_starts(starts, bounds, &model.parameter_names())?;
    let f = objective_fn(model);
    search_from_starts(&f, starts, bounds, opts, observer, &SearchMap::default())
}
