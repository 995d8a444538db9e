//! Swept parameters by the names the CLI and Python give them, applied to a run.

use super::given::{GivenLaw, Reached};
use crate::error::{QvmError, Result};
use crate::model::laws::parameter_names;
use crate::road::{Iso8608, RoadClass, RoadInput};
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

/// The road parameters a sweep varies on an ISO 8608 road.
pub const ROAD_PARAMETERS: [&str; 5] = ["class", "seed", "speed", "length", "gd_n0"];

/// Every name a sweep takes: the system and law, every law parameter, the damper range, every
/// vehicle parameter, the objective's weight and the ISO 8608 road's.
pub fn parameter_names_all() -> Vec<&'static str> {
    let mut names = vec!["system", "law"];
    names.extend(parameter_names());
    names.extend(["c_min", "c_max", "alpha"]);
    names.extend(Vehicle::field_names());
    names.extend(ROAD_PARAMETERS);
    names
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
    /// The ISO 8608 road of the run, when its parameters are swept.
    pub iso: Option<Iso8608>,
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
        self.apply_reached(point, realise).map(|(cfg, _)| cfg)
    }

    /// [`SweepBase::apply_with`], with which of the given law settings the point took.
    pub(crate) fn apply_reached(
        &self,
        point: &[(String, Value)],
        realise: bool,
    ) -> Result<(SimulationConfig, Reached)> {
        let known = parameter_names_all();
        let mut cfg = self.config.clone();
        let mut law = None;
        let mut given: Vec<(&str, f64)> = Vec::new();
        let (mut c_min, mut c_max) = (None, None);
        let mut iso = self.iso.clone();
        for (key, value) in point {
            let key = key.as_str();
            if !known.contains(&key) {
                return Err(QvmError::UnknownName {
                    kind: "sweep parameter".into(),
                    name: key.into(),
                    expected: known.join(", "),
                });
            }
            fn road<'i>(iso: &'i mut Option<Iso8608>, key: &str) -> Result<&'i mut Iso8608> {
                iso.as_mut().ok_or_else(|| QvmError::Inconsistent {
                    field: key.into(),
                    reason:
                        "sweeps the ISO 8608 road: run on --road iso8608 (road=Iso8608Road(...))"
                            .into(),
                })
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
                    road(&mut iso, key)?.gd_n0 = class.gd_n0();
                }
                "seed" => {
                    let s = number(key, value)?;
                    if !(s >= 0.0 && s.fract() == 0.0 && s < 2f64.powi(64)) {
                        return Err(QvmError::invalid(key, s, "must be a whole number >= 0"));
                    }
                    road(&mut iso, key)?.seed = s as u64;
                }
                "speed" => road(&mut iso, key)?.speed = number(key, value)?,
                "length" => road(&mut iso, key)?.length = number(key, value)?,
                "gd_n0" => road(&mut iso, key)?.gd_n0 = number(key, value)?,
                k if Vehicle::field_names().contains(&k) => {
                    cfg.vehicle.set(k, number(k, value)?)?
                }
                k => given.push((k, number(k, value)?)),
            }
        }
        // The law: the point's or the given one, with the given settings that fit it.
        let (choice, reached) =
            self.law
                .resolve(cfg.system, law.as_deref(), &given, c_min, c_max)?;
        cfg.law = choice.law;
        cfg.damper = choice.damper;
        if let Some(iso) = iso.filter(|_| {
            point
                .iter()
                .any(|(k, _)| ROAD_PARAMETERS.contains(&k.as_str()))
        }) {
            // A road driven faster than one output interval is the road's fault, not dt_out's.
            let drive = iso.length / iso.speed;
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
                        crate::error::readable(iso.length),
                        crate::error::readable(iso.speed),
                        crate::error::readable(drive),
                        crate::error::readable(cfg.dt_out)
                    ),
                });
            }
            if realise {
                let road = RoadInput::from(iso.realise()?);
                cfg.t_end = SimulationConfig::end_time(&road, None);
                cfg.road = road;
            } else {
                iso.validated()?;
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
        Ok((cfg.validated()?, reached))
    }
}
