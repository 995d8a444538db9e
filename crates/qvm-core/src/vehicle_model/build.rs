//! Building a model: the registry of vehicle models and the settings every front end gives
//! them. Each model applies each setting to every corner it fits, or refuses it naming why, so
//! that the CLI's `--model` and Python's `model=` build any model through one call.

use super::VehicleModel;
use crate::error::{QvmError, Result};
use crate::half_car::{AxleSettings, AxleSetup};
use crate::model::{Actuator, Plant, TireContact};
use crate::ode::SolverOptions;
use crate::registry::{Named, Registry};
use crate::road::RoadInput;
use crate::run::SimulationConfig;
use crate::SystemKind;

/// A vehicle parameter given by key: a corner's (`ks1` sets every corner, `front.ks1` one) or
/// the body's (`mass`), and where it was given, for its error (a file; `None` for a flag).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleKey {
    /// The key, a corner's after the corner's name and a dot.
    pub key: String,
    /// Its value, in the key's SI unit.
    pub value: f64,
    /// Where it was given (`car.toml`), or `None`.
    pub source: Option<String>,
}

impl VehicleKey {
    /// A key given as a flag or keyword.
    pub fn given(key: &str, value: f64) -> Self {
        VehicleKey {
            key: key.into(),
            value,
            source: None,
        }
    }

    /// Sets the key with `set`; an error names the key and where it was given.
    pub fn apply(&self, set: impl FnOnce(&str, f64) -> Result<()>) -> Result<()> {
        set(&self.key, self.value).map_err(|e| match &self.source {
            Some(src) => QvmError::Inconsistent {
                field: "vehicle".into(),
                reason: format!(
                    "{src}: key {}: {}",
                    self.key,
                    match &e {
                        QvmError::Inconsistent { reason, .. } => reason.clone(),
                        e => e.to_string(),
                    }
                ),
            },
            None => e,
        })
    }
}

/// A corner's own system or law, where it differs from the model's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerLaw<'a> {
    /// The corner's name (`rear`).
    pub corner: &'a str,
    /// Its system, where it differs.
    pub system: Option<SystemKind>,
    /// Its law, where it differs (else the model's where that runs on the corner's system).
    pub law: Option<&'a str>,
}

/// A run's settings as every front end gives them, each applied to every corner it fits.
#[derive(Debug, Clone)]
pub struct ModelSpec<'a> {
    /// Every corner's system.
    pub system: SystemKind,
    /// Every corner's law by its registry name (the skyhook without one).
    pub law: Option<&'a str>,
    /// The law parameters given, by name (the skyhook's `bs`, `bu` among them).
    pub params: &'a [(&'a str, f64)],
    /// The variable damper's least damping, where given, N s/m.
    pub c_min: Option<f64>,
    /// The variable damper's most damping, where given, N s/m.
    pub c_max: Option<f64>,
    /// The actuator settings (the ideal actuator's values count as not given).
    pub actuator: Actuator,
    /// Corners whose system or law differ from the model's.
    pub corner_laws: &'a [CornerLaw<'a>],
    /// The vehicle's parameters that differ from the model's defaults, later keys winning.
    pub vehicle: &'a [VehicleKey],
    /// The road under the first wheel.
    pub road: RoadInput,
    /// The vehicle's speed on a road given in time, for a model whose wheels follow one
    /// another (m/s); `None`: the road's own.
    pub speed: Option<f64>,
    /// End time, s; `None`: from the road.
    pub t_end: Option<f64>,
    /// Output interval, s.
    pub dt_out: f64,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Weight `α` of the wheels' acceleration in the objective.
    pub alpha: f64,
    /// Bilateral or unilateral tires.
    pub tire_contact: TireContact,
    /// Measured elements at every corner in place of the paper's spring and damper laws.
    pub hardware: crate::model::Hardware,
    /// The plant's elements.
    pub plant: Plant,
    /// The seat's position ahead of the centre of mass (m), for a model with a body.
    pub seat: Option<f64>,
    /// The seat's position left of the centreline (m), for a model with two tracks.
    pub seat_y: Option<f64>,
    /// The tracks the road lies on, for a model with two tracks (the other is flat).
    pub track: Option<crate::full_car::Track>,
    /// How far behind the left track's the right track's road lies (m), for a model with two
    /// tracks.
    pub track_offset: Option<f64>,
    /// The right track's own road (a measured profile's), for a model with two tracks; `road`
    /// is then the left track's.
    pub road_right: Option<RoadInput>,
    /// How a random road's right track relates to its left one, for a model with two tracks.
    pub coherence: Option<crate::road::Coherence>,
}

impl Default for ModelSpec<'_> {
    /// The default run's settings: nothing given.
    fn default() -> Self {
        let d = SimulationConfig::default();
        ModelSpec {
            system: d.system,
            law: None,
            params: &[],
            c_min: None,
            c_max: None,
            actuator: d.actuator,
            corner_laws: &[],
            vehicle: &[],
            road: d.road,
            speed: None,
            t_end: None,
            dt_out: d.dt_out,
            solver: d.solver,
            alpha: d.alpha,
            tire_contact: d.tire_contact,
            hardware: d.hardware,
            plant: d.plant,
            seat: None,
            seat_y: None,
            track: None,
            track_offset: None,
            road_right: None,
            coherence: None,
        }
    }
}

impl ModelSpec<'_> {
    /// The linear plant, which only the quarter car has, refused on `model`.
    fn refuse_linear_plant(&self, model: &str) -> Result<()> {
        refuse(
            "plant",
            self.plant == Plant::Linear,
            &format!(
                "linear applies to the quarter car; the {model} runs on its non-linear elements"
            ),
        )
    }

    /// The front and rear axles' setups of a model with two axles (`model`, for messages):
    /// every axle on the spec's system and law, the rear on its own where given; a model
    /// without a linear plant refuses it.
    pub(super) fn axle_setups(&self, model: &str) -> Result<[AxleSetup; 2]> {
        self.refuse_linear_plant(model)?;
        let (mut rear_system, mut rear_law) = (None, None);
        for c in self.corner_laws {
            match c.corner {
                "rear" => (rear_system, rear_law) = (c.system, c.law),
                "front" => refuse(
                    "front.system",
                    true,
                    "the front axle runs the model's system and law; give the rear's own",
                )?,
                other => {
                    return Err(QvmError::UnknownName {
                        kind: format!("{model} axle with its own law"),
                        name: other.into(),
                        expected: "rear".into(),
                    })
                }
            }
        }
        AxleSettings {
            system: self.system,
            law: self.law,
            rear_system,
            rear_law,
            params: self.params,
            c_min: self.c_min,
            c_max: self.c_max,
            actuator: self.actuator,
        }
        .setups()
    }
}

impl<'a> ModelSpec<'a> {
    /// Each corner's setup of a model of several corners on two axles (`corners`: each
    /// corner's name and axle, front first; `model`, for messages): every corner on the spec's
    /// system and law, a rear corner on the rear's own where given (`rear`), and a corner on
    /// its own where given (its name). A setting that applies to no corner is refused.
    pub(super) fn corner_setups(
        &self,
        model: &str,
        corners: &[(&'a str, crate::half_car::Axle)],
    ) -> Result<Vec<AxleSetup>> {
        self.refuse_linear_plant(model)?;
        let names: Vec<&str> = corners.iter().map(|c| c.0).collect();
        let mut rear: Option<&CornerLaw> = None;
        for (i, c) in self.corner_laws.iter().enumerate() {
            if self.corner_laws[..i].iter().any(|d| d.corner == c.corner) {
                return Err(QvmError::Inconsistent {
                    field: format!("{}.system", c.corner),
                    reason: "is given twice; give each axle's or corner's own system and law once"
                        .into(),
                });
            }
            match c.corner {
                "rear" => rear = Some(c),
                "front" => refuse(
                    "front.system",
                    true,
                    "the front axle runs the model's system and law; give the rear's own, or a corner's",
                )?,
                name if names.contains(&name) => {}
                other => {
                    return Err(QvmError::UnknownName {
                        kind: format!("{model} axle or corner with its own law"),
                        name: other.into(),
                        expected: format!("rear, {}", names.join(", ")),
                    })
                }
            }
        }
        let settings = AxleSettings {
            system: self.system,
            law: self.law,
            rear_system: None,
            rear_law: None,
            params: self.params,
            c_min: self.c_min,
            c_max: self.c_max,
            actuator: self.actuator,
        };
        // Where each unit's system and law come from: the run, the rear axle's own, its own.
        #[derive(PartialEq)]
        enum From {
            Run,
            Rear,
            Own,
            Nowhere,
        }
        let runs_on = |l: &str, system: SystemKind| {
            crate::model::laws::law_named(l).map(|i| i.systems.contains(&system))
        };
        let mut units = Vec::with_capacity(corners.len());
        let mut origins = Vec::with_capacity(corners.len());
        for &(name, axle) in corners {
            let rear = rear.filter(|_| axle == crate::half_car::Axle::Rear);
            let own = self.corner_laws.iter().find(|c| c.corner == name);
            let (system, system_from) =
                match (own.and_then(|c| c.system), rear.and_then(|r| r.system)) {
                    (Some(s), _) => (s, From::Own),
                    (None, Some(s)) => (s, From::Rear),
                    (None, None) => (self.system, From::Run),
                };
            // The corner's own law, else its axle's where it runs on the corner's system, else
            // the run's where it does, else none (the skyhook).
            let (law, law_from) = match (own.and_then(|c| c.law), rear.and_then(|r| r.law)) {
                (Some(l), _) => (Some(l), From::Own),
                (None, Some(l)) if own.is_none() || runs_on(l, system)? => (Some(l), From::Rear),
                _ => match self.law {
                    Some(l) if runs_on(l, system)? || (own.is_none() && rear.is_none()) => {
                        (Some(l), From::Run)
                    }
                    _ => (None, From::Nowhere),
                },
            };
            let source = match (&system_from, &law_from) {
                (From::Own, _) | (_, From::Own) => name,
                (From::Rear, _) | (_, From::Rear) => "rear",
                _ => axle.name(),
            };
            units.push((name, axle.name(), source, (system, law)));
            origins.push((system_from, law_from));
        }
        // A run's or rear axle's system or law that no corner runs would change nothing.
        let unused = |field: &str, given: bool, used: bool| {
            refuse(
                field,
                given && !used,
                "applies to no corner: every corner it would reach runs its own",
            )
        };
        unused(
            "law",
            self.law.is_some(),
            origins.iter().any(|(_, l)| *l == From::Run),
        )?;
        unused(
            "rear.system",
            rear.is_some_and(|r| r.system.is_some()),
            origins.iter().any(|(s, _)| *s == From::Rear),
        )?;
        unused(
            "rear.law",
            rear.is_some_and(|r| r.law.is_some()),
            origins.iter().any(|(_, l)| *l == From::Rear),
        )?;
        settings.setups_of(&units, "corner")
    }
}

/// A vehicle model of the registry: its name, its corners and its builder.
pub struct ModelInfo {
    /// The name, as `--model` and `model=` spell it.
    pub name: &'static str,
    /// One line on what it models.
    pub summary: &'static str,
    /// Its corners' names, front first (none for a model of one corner).
    pub corners: &'static [&'static str],
    /// Whether its wheels follow one another on the road, so that a road given in time needs
    /// the vehicle's speed.
    pub follows: bool,
    /// The model of these settings, or an error naming the first that does not apply.
    pub build: fn(&ModelSpec) -> Result<Box<dyn VehicleModel>>,
}

impl std::fmt::Debug for ModelInfo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name)
    }
}

impl PartialEq for ModelInfo {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

/// Every vehicle model, the default first.
pub static MODELS: &[&ModelInfo] = &[
    &super::quarter::MODEL,
    &super::half::MODEL,
    &super::full::MODEL,
];

/// The core's models and those registered from outside it.
static REGISTRY: Registry<ModelInfo> = Registry::new("vehicle model", MODELS);

impl Named for ModelInfo {
    fn name(&self) -> &'static str {
        self.name
    }
}

/// Adds a model from outside the core (for a program that embeds the CLI, say), after the
/// core's; a name already taken is refused.
pub fn register(info: &'static ModelInfo) -> Result<()> {
    REGISTRY.add(info)
}

/// Every vehicle model: the core's ([`MODELS`]), then those registered.
pub fn models() -> Vec<&'static ModelInfo> {
    REGISTRY.all()
}

/// The default model: the paper's quarter car.
pub static DEFAULT_MODEL: &ModelInfo = &super::quarter::MODEL;

/// The model named `name`.
///
/// ```
/// use qvm_core::vehicle_model::build::{model_named, ModelSpec};
/// use qvm_core::SystemKind;
/// let half = model_named("half-car").unwrap();
/// assert_eq!(half.corners, ["front", "rear"]);
/// let active = ModelSpec { system: SystemKind::Active, ..Default::default() };
/// let model = (half.build)(&active).unwrap();
/// assert_eq!(model.parameter_names(), ["front_bs", "front_bu", "rear_bs", "rear_bu"]);
/// assert!(model_named("full").unwrap_err().to_string().contains("quarter-car, half-car"));
/// ```
pub fn model_named(name: &str) -> Result<&'static ModelInfo> {
    REGISTRY.named(name)
}

/// An error naming `field` with `why` when it is `given`.
pub(super) fn refuse(field: &str, given: bool, why: &str) -> Result<()> {
    if given {
        return Err(QvmError::Inconsistent {
            field: field.into(),
            reason: why.into(),
        });
    }
    Ok(())
}
