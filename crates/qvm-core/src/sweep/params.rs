//! Swept parameters by the names the CLI and Python give them, applied to a run.

use super::given::{GivenLaw, Reached};
use super::half_car::{axle_parameter, HalfCarFrame};
use super::metrics::{Measured, Metric};
use crate::error::{QvmError, Result};
use crate::full_car::FullCarVehicle;
use crate::half_car::HalfCarVehicle;
use crate::model::laws::parameter_names;
use crate::road::{
    road_parameter_names, Iso8608, RoadClass, RoadData, RoadKind, DOUBLE_BUMP, ISO8608,
};
use crate::run::SimulationConfig;
use crate::vehicle::Vehicle;
use crate::SystemKind;

/// The value of a swept parameter: a number, or a name (a system, a law, a road class).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number.
    Number(f64),
    /// A name.
    Name(String),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(v) => write!(f, "{v}"),
            Value::Name(n) => f.write_str(n),
        }
    }
}

/// The road parameters a sweep varies: every road kind's (the registry's), and ISO 8608's
/// class (which sets `gd_n0`).
pub fn road_parameters() -> Vec<&'static str> {
    let mut names = vec!["class"];
    names.extend(road_parameter_names());
    names
}

/// Every name a sweep takes: the system and law, every law parameter, the damper range, every
/// vehicle parameter, the objective's weight and every road kind's parameters.
pub fn parameter_names_all() -> Vec<&'static str> {
    let mut names = vec!["system", "law"];
    names.extend(parameter_names());
    names.extend(["c_min", "c_max", "alpha"]);
    names.extend(Vehicle::field_names());
    names.extend(HalfCarVehicle::BODY_KEYS);
    names.extend(
        FullCarVehicle::BODY_KEYS
            .into_iter()
            .filter(|k| !HalfCarVehicle::BODY_KEYS.contains(k)),
    );
    names.extend(super::half_car::axle_parameter_names());
    names.extend(road_parameters());
    names
}

/// The road of a sweep's run as its registry kind and values, when its parameters are swept
/// (the road is then built again per point).
#[derive(Debug, Clone, PartialEq)]
pub struct SweptRoad {
    /// The road's kind.
    pub kind: &'static RoadKind,
    /// Its values, in the order of its kind's parameters.
    pub values: Vec<f64>,
}

impl SweptRoad {
    /// The kind and values of the road a run takes when it names none (the paper's double
    /// bump, [`SimulationConfig::default`]'s).
    ///
    /// ```
    /// use qvm_core::sweep::SweptRoad;
    /// let r = SweptRoad::default_road();
    /// let road = r.kind.road(&[], &Default::default()).unwrap();
    /// assert_eq!(road, qvm_core::SimulationConfig::default().road);
    /// ```
    pub fn default_road() -> Self {
        SweptRoad {
            kind: &DOUBLE_BUMP,
            values: DOUBLE_BUMP
                .values(&[], None)
                .expect("the double bump's defaults"),
        }
    }

    /// An ISO 8608 road's kind and values.
    pub fn iso(spec: &Iso8608) -> Self {
        SweptRoad {
            kind: &ISO8608,
            values: spec.values(),
        }
    }

    /// The value of parameter `name`, for the road kinds that have it.
    fn value(&self, name: &str) -> Option<f64> {
        let i = self.kind.parameters.iter().position(|p| p.name == name)?;
        Some(self.values[i])
    }
}

/// The values of a point that a half car takes beyond the quarter car's run: vehicle keys
/// (both axles, or the body) and one axle's law parameters and vehicle keys (`front_bs`).
#[derive(Debug, Default)]
pub(crate) struct PointValues<'p> {
    /// Vehicle keys of both axles or the body.
    pub(crate) vehicle: Vec<(&'p str, f64)>,
    /// One axle's law parameter or vehicle key, by its name without the axle's.
    pub(crate) axles: Vec<(crate::half_car::Axle, &'p str, f64)>,
}

/// What a sweep's points start from: a run, the law settings given for every point, and the
/// ISO 8608 road it drives when the road is swept (its realisation is then made per point).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepBase {
    /// The run every point changes; its law, gains and damper range are not read: each
    /// point's come from `law` and the point.
    pub config: SimulationConfig,
    /// The law settings of every point.
    pub law: GivenLaw,
    /// The road of the run as its kind and values, when its parameters are swept (`None`
    /// for a road without a kind's values, such as a measured profile).
    pub road: Option<SweptRoad>,
    /// The end time given for every point (`None`: each point's road sets it, as a lone run's
    /// does).
    pub t_end: Option<f64>,
    /// The half car the points run on (`None`: the quarter car of `config`, or `model`).
    pub half_car: Option<HalfCarFrame>,
    /// Another model of the registry the points run on, through the one door (`None`: the
    /// quarter car of `config`, or `half_car`).
    pub model: Option<super::model::ModelFrame>,
    /// The SIMD lanes the quarter car's smooth runs take, where every metric comes from the
    /// run's summary (each row the lone run's bit for bit).
    pub lanes: crate::ode::LaneWidth,
}

fn number(name: &str, v: &Value) -> Result<f64> {
    match v {
        Value::Number(x) => Ok(*x),
        Value::Name(n) => Err(QvmError::Inconsistent {
            field: name.into(),
            reason: format!("takes numbers, got '{n}'"),
        }),
    }
}

fn name<'v>(field: &str, v: &'v Value) -> Result<&'v str> {
    match v {
        Value::Name(n) => Ok(n),
        Value::Number(x) => Err(QvmError::Inconsistent {
            field: field.into(),
            reason: format!("takes names, got {x}"),
        }),
    }
}

impl SweepBase {
    /// The run of one point: the base with each named value applied; a name the sweep does not
    /// know, a value of the wrong kind or range, or a law parameter the point's law lacks is
    /// an error naming it.
    pub fn apply(&self, point: &[(String, Value)]) -> Result<SimulationConfig> {
        self.apply_with(point, true)
    }

    /// [`SweepBase::apply`] that only checks a swept road's parameters when `realise` is
    /// false (the point's run then keeps the base's road): the cheap check of every point
    /// before a sweep starts.
    pub fn apply_with(&self, point: &[(String, Value)], realise: bool) -> Result<SimulationConfig> {
        self.apply_reached(point, realise).map(|(cfg, _, _)| cfg)
    }

    /// The run of one point as the sweep measures it: the quarter car's [`SweepBase::apply`],
    /// or the half car built from it; with the quarter car's run and which of the given law
    /// settings the point took.
    pub(crate) fn run_of(
        &self,
        point: &[(String, Value)],
        realise: bool,
    ) -> Result<(Box<dyn Measured>, SimulationConfig, Reached)> {
        let (cfg, values, reached) = self.apply_reached(point, realise)?;
        let run: Box<dyn Measured> =
            match (&self.half_car, &self.model) {
                (Some(_), Some(_)) => return Err(QvmError::Inconsistent {
                    field: "model".into(),
                    reason:
                        "a sweep runs one model: a half car's frame or another model's, not both"
                            .into(),
                }),
                (Some(frame), None) => Box::new(frame.config(&cfg, &values, self.t_end)?),
                (None, Some(frame)) => Box::new(frame.model_of(&cfg, &values, self.t_end)?),
                (None, None) => Box::new(cfg.clone()),
            };
        Ok((run, cfg, reached))
    }

    /// The columns of `metrics` on this sweep's model: one per metric, a corner's metric once
    /// per corner of a half car (`front_max_travel`, `rear_max_travel`).
    pub fn columns(&self, metrics: &[Metric]) -> Vec<String> {
        match (&self.half_car, &self.model) {
            (Some(_), _) => super::half_car::columns(metrics),
            (None, Some(frame)) => frame.columns(metrics),
            (None, None) => metrics.iter().map(|m| m.name().to_string()).collect(),
        }
    }

    /// [`SweepBase::apply_with`], with the vehicle values the point gave and which of the
    /// given law settings the point took.
    #[allow(clippy::type_complexity)]
    pub(crate) fn apply_reached<'p>(
        &self,
        point: &'p [(String, Value)],
        realise: bool,
    ) -> Result<(SimulationConfig, PointValues<'p>, Reached)> {
        let known = parameter_names_all();
        let mut cfg = self.config.clone();
        let mut law = None;
        let mut given: Vec<(&str, f64)> = Vec::new();
        let (mut c_min, mut c_max) = (None, None);
        let mut road_given: Vec<(&str, f64)> = Vec::new();
        let mut values = PointValues::default();
        let roads = road_parameters();
        for (key, value) in point {
            let key = key.as_str();
            if !known.contains(&key) {
                return Err(QvmError::UnknownName {
                    kind: "sweep parameter".into(),
                    name: key.into(),
                    expected: known.join(", "),
                });
            }
            match key {
                "system" => cfg.system = name(key, value)?.parse()?,
                "law" => law = Some(name(key, value)?.to_string()),
                "c_min" => c_min = Some(number(key, value)?),
                "c_max" => c_max = Some(number(key, value)?),
                "alpha" => cfg.alpha = number(key, value)?,
                "class" => {
                    let class: RoadClass = match value {
                        Value::Name(n) => n.parse()?,
                        Value::Number(x) => x.to_string().parse()?,
                    };
                    road_given.push(("gd_n0", class.gd_n0()));
                }
                k if roads.contains(&k) => road_given.push((k, number(k, value)?)),
                k if Vehicle::field_names().contains(&k) => {
                    let x = number(k, value)?;
                    cfg.vehicle.set(k, x)?;
                    values.vehicle.push((k, x));
                }
                k if HalfCarVehicle::BODY_KEYS.contains(&k)
                    || FullCarVehicle::BODY_KEYS.contains(&k) =>
                {
                    if self.half_car.is_none() && self.model.is_none() {
                        return Err(QvmError::Inconsistent {
                            field: k.into(),
                            reason: "is a vehicle body's: sweep it on a model with a body (--model half-car or full-car, or vehicle=qvm_rs.HalfCar(), model='full-car')".into(),
                        });
                    }
                    values.vehicle.push((k, number(k, value)?));
                }
                k if axle_parameter(k).is_some() => {
                    let Some((axle, name)) = axle_parameter(k) else {
                        unreachable!()
                    };
                    if self.half_car.is_none() && self.model.is_none() {
                        return Err(QvmError::Inconsistent {
                            field: k.into(),
                            reason: format!("is the {} axle's {name}: sweep it on a half car (--model half-car, or vehicle=qvm_rs.HalfCar()), or sweep {name}", axle.name()),
                        });
                    }
                    values.axles.push((axle, name, number(k, value)?));
                }
                k => given.push((k, number(k, value)?)),
            }
        }
        // A law parameter that both axles' own values override would change no number.
        if let Some((k, _)) = given.iter().find(|(k, _)| {
            crate::half_car::Axle::BOTH
                .iter()
                .all(|a| values.axles.iter().any(|(b, n, _)| b == a && n == k))
        }) {
            return Err(QvmError::Inconsistent {
                field: (*k).into(),
                reason: format!(
                    "both axles' own values (front_{k}, rear_{k}) override it at this point: sweep {k} or theirs"
                ),
            });
        }
        // The law: the point's or the given one, with the given settings that fit it.
        let (choice, reached) =
            self.law
                .resolve(cfg.system, law.as_deref(), &given, c_min, c_max)?;
        cfg.law = choice.law;
        cfg.damper = choice.damper;
        if !road_given.is_empty() {
            let field = point
                .iter()
                .map(|(k, _)| k.as_str())
                .find(|k| roads.contains(k))
                .unwrap_or("road");
            let base = self.road.as_ref().ok_or_else(|| QvmError::Inconsistent {
                field: field.into(),
                reason: "sweeps a road parameter: run on a road of a registered kind that has it (--road KIND, or road=qvm_rs.road(kind, ...) or an Iso8608Road)".into(),
            })?;
            let swept = SweptRoad {
                kind: base.kind,
                // (A class sets gd_n0: an error about it names the axis the point gave.)
                values: base
                    .kind
                    .values(&road_given, Some(&base.values))
                    .map_err(|e| {
                        let by_class = point.iter().any(|(k, _)| k == "class")
                            && !point.iter().any(|(k, _)| k == "gd_n0");
                        e.renamed(|f| {
                            if by_class && f == "gd_n0" {
                                "class".into()
                            } else {
                                f.into()
                            }
                        })
                    })?,
            };
            // A road driven faster than one output interval is the road's fault, not dt_out's.
            let (length, speed) = (swept.value("length"), swept.value("speed"));
            let drive = length.unwrap_or(f64::NAN) / speed.unwrap_or(f64::NAN);
            if drive.is_finite() && drive < cfg.dt_out {
                let field = if point.iter().any(|(k, _)| k == "length") {
                    "length"
                } else {
                    "speed"
                };
                return Err(QvmError::Inconsistent {
                    field: field.into(),
                    reason: format!(
                        "{} m at {} m/s is driven in {} s, less than one output interval dt_out = {} s: a longer road or a lower speed",
                        crate::error::readable(length.unwrap_or(f64::NAN)),
                        crate::error::readable(speed.unwrap_or(f64::NAN)),
                        crate::error::readable(drive),
                        crate::error::readable(cfg.dt_out)
                    ),
                });
            }
            if realise || !std::ptr::eq(swept.kind, &ISO8608) {
                let road = (swept.kind.build)(&swept.values, &RoadData::default())?;
                cfg.t_end = SimulationConfig::end_time(&road, self.t_end);
                cfg.road = road;
            } else {
                // The cheap check: an ISO road's values without its realisation.
                Iso8608::of_values(&swept.values)?;
            }
        }
        if !matches!(cfg.system, SystemKind::Active | SystemKind::SemiActive) && law.is_some() {
            return Err(QvmError::Inconsistent {
                field: "law".into(),
                reason: format!(
                    "applies to the active and semi-active systems; {} has no controller",
                    cfg.system
                ),
            });
        }
        Ok((cfg.validated()?, values, reached))
    }
}
