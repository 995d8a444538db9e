//! Each axle's setup from one run's settings: a setting applies to every axle it can apply to,
//! and is refused, named, when it applies to neither.

use super::config::AxleSetup;
use super::vehicle::Axle;
use crate::error::{QvmError, Result};
use crate::model::laws::{choose, law_named, LawInfo, SKYHOOK};
use crate::model::{Actuator, SystemKind};

/// What the field of an error about an axle's or corner's own law parameter starts with
/// (`corner_params.front.bs`: the CLI's `--corner-param`, Python's `corner_params`).
pub const OWN_PARAM_FIELD: &str = "corner_params.";

/// The field an error about an axle's or corner's own law parameter `name` (`front.bs`) names.
pub fn own_param_field(name: &str) -> String {
    format!("{OWN_PARAM_FIELD}{name}")
}

/// A unit's name, its axle's, where its system and law were given, and its system and law.
pub type Unit<'u> = (&'u str, &'u str, &'u str, (SystemKind, Option<&'u str>));

/// A half-car run's law and device settings, as the front ends take them.
#[derive(Debug, Clone)]
pub struct AxleSettings<'a> {
    /// Both axles' system.
    pub system: SystemKind,
    /// Both axles' law (the skyhook without one).
    pub law: Option<&'a str>,
    /// The rear axle's system, when it differs.
    pub rear_system: Option<SystemKind>,
    /// The rear axle's law, when it differs (else the front's where it runs on the rear's
    /// system).
    pub rear_law: Option<&'a str>,
    /// The law parameters given, by name (the skyhook's `bs`, `bu` among them): for every
    /// unit, or for one axle's (`rear.bs`) or one corner's (`front_left.bs`), which override
    /// the run's.
    pub params: &'a [(&'a str, f64)],
    /// The variable damper's range, where given.
    pub c_min: Option<f64>,
    /// The variable damper's range, where given.
    pub c_max: Option<f64>,
    /// The actuator settings given (the ideal actuator's values count as not given).
    pub actuator: Actuator,
}

impl Default for AxleSettings<'_> {
    /// The default run's system with the skyhook, nothing else given.
    fn default() -> Self {
        AxleSettings {
            system: crate::run::SimulationConfig::default().system,
            law: None,
            rear_system: None,
            rear_law: None,
            params: &[],
            c_min: None,
            c_max: None,
            actuator: Actuator::default(),
        }
    }
}

impl<'a> AxleSettings<'a> {
    /// The law of a unit (an axle or a corner) on `system` with its own law `own`: its own, or
    /// the run's where that runs on `system`, or none (the skyhook).
    pub fn law_on(&self, system: SystemKind, own: Option<&'a str>) -> Result<Option<&'a str>> {
        match (own, self.law) {
            (Some(l), _) => Ok(Some(l)),
            (None, Some(l)) if law_named(l)?.systems.contains(&system) => Ok(Some(l)),
            _ => Ok(None),
        }
    }

    /// The system and law of `axle`.
    fn system_and_law(&self, axle: Axle) -> Result<(SystemKind, Option<&str>)> {
        match axle {
            Axle::Front => Ok((self.system, self.law)),
            Axle::Rear => {
                let system = self.rear_system.unwrap_or(self.system);
                Ok((system, self.law_on(system, self.rear_law)?))
            }
        }
    }

    /// Both axles' setups; a setting that applies to neither is an error naming it.
    ///
    /// ```
    /// use qvm_core::half_car::AxleSettings;
    /// use qvm_core::SystemKind;
    /// let s = AxleSettings { system: SystemKind::SemiActive, law: Some("hybrid"),
    ///     rear_law: Some("add"), params: &[("blend", 0.3)], c_max: Some(5000.0), ..Default::default() };
    /// let [front, rear] = s.setups().unwrap();
    /// assert_eq!((front.law.info.name, rear.law.info.name), ("hybrid", "add"));
    /// assert_eq!((front.damper.c_max, rear.damper.c_max), (Some(5000.0), Some(5000.0)));
    /// let bad = AxleSettings { system: SystemKind::Passive, params: &[("blend", 0.3)], ..Default::default() };
    /// assert!(bad.setups().unwrap_err().to_string().contains("blend"));
    /// ```
    pub fn setups(&self) -> Result<[AxleSetup; 2]> {
        let units = [
            ("front", "front", "front", self.system_and_law(Axle::Front)?),
            ("rear", "rear", "rear", self.system_and_law(Axle::Rear)?),
        ];
        let mut out = self.setups_of(&units, "axle")?;
        let rear = out.pop().expect("two axles");
        let front = out.pop().expect("two axles");
        Ok([front, rear])
    }

    /// The setups of units (a model's axles or corners, `kind`), each with its name, where its
    /// system and law were given (the name an error about them starts with: `rear`, a corner's)
    /// and its system and law; a setting that applies to none of them is an error naming it.
    pub fn setups_of(&self, units: &[Unit<'_>], kind: &str) -> Result<Vec<AxleSetup>> {
        let ideal = Actuator::default();
        let a = &self.actuator;
        let actuator_given = [
            ("force_limit", a.force_limit != ideal.force_limit),
            ("sample_rate", a.sample_rate.is_some()),
            ("lag", a.lag != ideal.lag),
            ("low_damping", a.low_damping.is_some()),
        ];
        self.check_own_params(units, kind)?;
        let mut used: Vec<&str> = Vec::new();
        let mut out = Vec::with_capacity(units.len());
        let mut described = Vec::with_capacity(units.len());
        for &(unit, axle, source, (system, law)) in units {
            let prefix = format!("{source}.");
            let info: &LawInfo = match law {
                Some(name) => law_named(name).map_err(|e| e.in_field(&prefix))?,
                None => &SKYHOOK,
            };
            let controlled = system.uses_gains();
            // Each of the law's parameters: the unit's own value, else its axle's, else the run's.
            let mut params: Vec<(&str, f64)> = Vec::new();
            let mut own_names: Vec<(&str, &str)> = Vec::new();
            for p in info.parameters.iter().filter(|_| controlled) {
                let own = [format!("{unit}.{}", p.name), format!("{axle}.{}", p.name)];
                let given = self
                    .params
                    .iter()
                    .find(|(n, _)| *n == own[0])
                    .or_else(|| self.params.iter().find(|(n, _)| *n == own[1]))
                    .or_else(|| self.params.iter().find(|(n, _)| *n == p.name));
                if let Some(&(name, v)) = given {
                    used.push(name);
                    params.push((p.name, v));
                    if name != p.name {
                        own_names.push((p.name, name));
                    }
                }
            }
            let variable = system == SystemKind::SemiActive && !info.paper_device;
            let range = |c: Option<f64>| if variable { c } else { None };
            // An error about an own value names it; about the run's, the unit it reached.
            let choice = choose(system, law, &params, range(self.c_min), range(self.c_max))
                .map_err(|e| match own_names.iter().find(|(p, _)| *p == e.field()) {
                    Some((_, name)) => e.renamed(|_| own_param_field(name)),
                    None => e.in_field(&prefix),
                })?;
            // The actuator's settings where the axle has an actuator or the paper's device.
            let has_actuator = controlled && !variable;
            let dissipative = system == SystemKind::SemiActive && info.paper_device;
            let actuator = Actuator {
                force_limit: if has_actuator {
                    a.force_limit
                } else {
                    ideal.force_limit
                },
                sample_rate: a.sample_rate.filter(|_| has_actuator),
                lag: if has_actuator { a.lag } else { ideal.lag },
                low_damping: a.low_damping.filter(|_| dissipative),
            };
            if variable {
                used.extend(["c_min", "c_max"]);
            }
            if has_actuator {
                used.extend(["force_limit", "sample_rate", "lag"]);
            }
            if dissipative {
                used.push("low_damping");
            }
            described.push(if controlled {
                format!("the {unit} {kind} runs {} on {system}", info.name)
            } else {
                format!("the {unit} {kind} is {system}")
            });
            out.push(AxleSetup {
                system,
                law: choice.law,
                damper: choice.damper,
                actuator,
            });
        }
        let given = self.params.iter().map(|(n, _)| *n).chain(
            [
                ("c_min", self.c_min.is_some()),
                ("c_max", self.c_max.is_some()),
            ]
            .into_iter()
            .chain(actuator_given)
            .filter(|(_, g)| *g)
            .map(|(n, _)| n),
        );
        for name in given {
            if !used.contains(&name) {
                let none = if units.len() == 2 {
                    format!("neither {kind}")
                } else {
                    format!("no {kind}")
                };
                let field = if name.contains('.') {
                    own_param_field(name)
                } else {
                    name.into()
                };
                return Err(QvmError::Inconsistent {
                    field,
                    reason: format!("applies to {none}: {}", described.join(", ")),
                });
            }
        }
        Ok(out)
    }

    /// The axles' and units' own law parameters (`front.bs`): each names an axle or unit of
    /// these `units` and a law's parameter, once.
    fn check_own_params(&self, units: &[Unit<'_>], kind: &str) -> Result<()> {
        let mut names: Vec<&str> = Vec::new();
        for n in units.iter().map(|u| u.1).chain(units.iter().map(|u| u.0)) {
            if !names.contains(&n) {
                names.push(n);
            }
        }
        let laws = crate::model::laws::parameter_names();
        for (i, (name, _)) in self.params.iter().enumerate() {
            let Some((unit, param)) = name.split_once('.') else {
                continue;
            };
            let refuse = |reason: String| {
                Err(QvmError::Inconsistent {
                    field: own_param_field(name),
                    reason,
                })
            };
            if !names.contains(&unit) {
                return refuse(format!(
                    "names no axle or {kind} of this model: it has {}",
                    names.join(", ")
                ));
            }
            if !laws.contains(&param) {
                return refuse(format!(
                    "{param} is no law's parameter: they are {}",
                    laws.join(", ")
                ));
            }
            if self.params[..i].iter().any(|(n, _)| n == name) {
                return refuse("is given twice; give each once".into());
            }
        }
        Ok(())
    }
}
