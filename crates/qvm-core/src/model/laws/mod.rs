//! The control laws engineers compare, each in a module of its own, and the registry that
//! names them for the CLI and Python.
//!
//! Conventions: `D` is the device force on the body, `v = ż_s - ż_u`; a variable damper
//! produces `D = -c v` with `c` in `[c_min, c_max]` ([`super::DamperRange`]). A law runs on the
//! active system (an actuator produces its force) or on the semi-active one: the paper's
//! skyhook on the paper's device (Eq. 19), every other law on a variable damper, which clips a
//! wanted force or switches by an on-off rule. `docs/laws.md` states each law with its source.

mod add;
mod clipped_skyhook;
mod groundhook;
mod groundhook_on_off;
mod hybrid;
mod lqr;
mod on_off;
mod paper_clipped;
mod sh_add;
mod skyhook_on_off;

pub use add::Add;
pub use clipped_skyhook::ClippedSkyhook;
pub use groundhook::Groundhook;
pub use groundhook_on_off::GroundhookOnOff;
pub use hybrid::Hybrid;
pub use lqr::Lqr;
pub use on_off::{OnOff, SwitchingRule};
pub use paper_clipped::PaperClipped;
pub use sh_add::{ShAdd, ALPHA_X_MIN};
pub use skyhook_on_off::SkyhookOnOff;

use super::control::{ControlLaw, LawParameter, LinearFeedback, Measured, SlidingForce};
use super::damper::DamperSetting;
use super::skyhook::{Gains, Skyhook, SKYHOOK_PARAMETERS};
use super::system::SystemKind;
use crate::error::{QvmError, Result};
use crate::vehicle::Vehicle;

/// What a law is built from besides its own parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawContext {
    /// The vehicle (a model-based law designs on it).
    pub vehicle: Vehicle,
    /// The objective's weight `α` on the wheel acceleration.
    pub alpha: f64,
}

/// How a law is made from its parameter values: directly dispatched where the core has a
/// direct form of it, boxed otherwise ([`RunLaw::boxed`]).
pub type BuildLaw = fn(&[f64], &LawContext) -> Result<RunLaw>;

/// One law of the registry.
pub struct LawInfo {
    /// The name in the CLI (`--law`) and Python (`law=`).
    pub name: &'static str,
    /// What it does, in a line, with its source.
    pub summary: &'static str,
    /// The systems it runs on: active, semi-active or both.
    pub systems: &'static [SystemKind],
    /// Its tunable parameters with their bounds and defaults.
    pub parameters: &'static [LawParameter],
    /// On the semi-active system: the paper's device (only the skyhook) or a variable damper.
    pub paper_device: bool,
    /// The law from its parameter values (in the order of `parameters`).
    pub build: BuildLaw,
}

impl std::fmt::Debug for LawInfo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name)
    }
}

impl PartialEq for LawInfo {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

const BOTH: &[SystemKind] = &[SystemKind::Active, SystemKind::SemiActive];
const ACTIVE: &[SystemKind] = &[SystemKind::Active];
const SEMI_ACTIVE: &[SystemKind] = &[SystemKind::SemiActive];

/// The paper's skyhook (Eq. 16): the default law of every run.
pub static SKYHOOK: LawInfo = LawInfo {
    name: "skyhook",
    summary: "the paper's skyhook D = -b_s ż_s + b_u ż_u (Eq. 16); semi-active: the paper's on-off device (Eq. 19)",
    systems: &[SystemKind::Active, SystemKind::SemiActive, SystemKind::ActivePrintedSign],
    parameters: &SKYHOOK_PARAMETERS,
    paper_device: true,
    build: |v, _| Ok(RunLaw::Skyhook(Skyhook::of(v)?)),
};

/// Every law, the paper's first.
pub static LAWS: &[&LawInfo] = &[
    &SKYHOOK,
    &paper_clipped::INFO,
    &groundhook::INFO,
    &hybrid::INFO,
    &lqr::INFO,
    &skyhook_on_off::INFO,
    &clipped_skyhook::INFO,
    &groundhook_on_off::INFO,
    &add::INFO,
    &sh_add::INFO,
];

/// The law called `name` (`_` and `-` alike).
///
/// ```
/// let add = qvm_core::model::laws::law_named("add").unwrap();
/// assert!(add.parameters.is_empty());
/// assert!(qvm_core::model::laws::law_named("karnopp").is_err());
/// ```
pub fn law_named(name: &str) -> Result<&'static LawInfo> {
    let name = name.replace('_', "-");
    LAWS.iter()
        .copied()
        .find(|l| l.name == name)
        .ok_or_else(|| QvmError::Inconsistent {
            field: "law".into(),
            reason: format!(
                "unknown law '{name}': expected one of {}",
                LAWS.iter().map(|l| l.name).collect::<Vec<_>>().join(", ")
            ),
        })
}

/// Whether the law reads the vehicle's passive damping `c_sh1` on an actuator (the LQR starts
/// its Riccati iteration from the passive damper's gain).
pub fn reads_passive_damping(info: &LawInfo) -> bool {
    std::ptr::eq(info, &lqr::INFO)
}

/// What a run's law settings come to: the law with its values and the variable damper's
/// range.
#[derive(Debug, Clone, PartialEq)]
pub struct LawChoice {
    /// The law with its parameter values.
    pub law: LawSpec,
    /// The variable damper's range (the vehicle's default where not given).
    pub damper: DamperSetting,
}

/// The law named `law` (the skyhook without a name) of `system`, with the parameters `given`
/// by name and the damper range `c_min`, `c_max` where given; each setting that does not apply
/// to the run is refused, naming why (as the CLI and Python both take them).
///
/// ```
/// use qvm_core::model::laws::choose;
/// use qvm_core::SystemKind;
/// let c = choose(SystemKind::SemiActive, Some("add"), &[], None, Some(5000.0)).unwrap();
/// assert_eq!((c.law.info.name, c.damper.c_max), ("add", Some(5000.0)));
/// assert!(choose(SystemKind::Passive, Some("add"), &[], None, None).is_err());
/// assert!(choose(SystemKind::Active, None, &[], Some(100.0), None).is_err());
/// ```
pub fn choose(
    system: SystemKind,
    law: Option<&str>,
    given: &[(&str, f64)],
    c_min: Option<f64>,
    c_max: Option<f64>,
) -> Result<LawChoice> {
    let info = match law {
        Some(name) => {
            let info = law_named(name)?;
            if !system.uses_gains() {
                return Err(QvmError::Inconsistent {
                    field: "law".into(),
                    reason: format!(
                        "applies to the active and semi-active systems; {system} has no controller"
                    ),
                });
            }
            info
        }
        None => &SKYHOOK,
    };
    let law = LawSpec::given(info, system, given)?;
    let damper = damper_range(info, system, c_min, c_max)?;
    Ok(LawChoice { law, damper })
}

/// The variable damper's range for `info` on `system`, from `c_min` and `c_max` where given;
/// a range given to a run without a variable damper is refused.
pub fn damper_range(
    info: &LawInfo,
    system: SystemKind,
    c_min: Option<f64>,
    c_max: Option<f64>,
) -> Result<DamperSetting> {
    let variable = system == SystemKind::SemiActive && !info.paper_device;
    for (field, v) in [("c_min", c_min), ("c_max", c_max)] {
        if v.is_some() && !variable {
            return Err(QvmError::Inconsistent {
                field: field.into(),
                reason: format!(
                    "applies to the semi-active laws that run on a variable damper (every law but skyhook); this run has {} on {system}",
                    info.name
                ),
            });
        }
    }
    DamperSetting::given(c_min, c_max)
}

/// A law with its parameter values, as a run specifies it.
#[derive(Debug, Clone, PartialEq)]
pub struct LawSpec {
    /// The law.
    pub info: &'static LawInfo,
    /// Its parameter values, in the order of its parameters.
    pub values: Vec<f64>,
}

/// The law of a run that names none: the paper's skyhook at its best gains (Table 2). A
/// passive run carries it unused.
pub static DEFAULT_LAW: &LawInfo = &SKYHOOK;

impl Default for LawSpec {
    fn default() -> Self {
        LawSpec::with_defaults(DEFAULT_LAW)
    }
}

impl LawSpec {
    /// The law `info` with its default parameters.
    pub fn with_defaults(info: &'static LawInfo) -> Self {
        let values = info.parameters.iter().map(|p| p.default).collect();
        LawSpec { info, values }
    }

    /// The paper's skyhook with the gains `g`.
    pub fn skyhook(g: Gains) -> Self {
        LawSpec {
            info: &SKYHOOK,
            values: vec![g.bs, g.bu],
        }
    }

    /// Whether the law's parameters are the skyhook gains `b_s`, `b_u` (the parameters of the
    /// gain grid and of Table 2).
    pub fn has_gains(&self) -> bool {
        self.info.parameters.iter().map(|p| p.name).eq(["bs", "bu"])
    }

    /// Whether this is the law a run carries when it names none (which a passive run ignores).
    pub fn is_default_law(&self) -> bool {
        std::ptr::eq(self.info, DEFAULT_LAW)
    }

    /// The law `info` on `system` with the parameters `given` by name (the others at their
    /// defaults). A parameter the law does not have is refused, naming the laws that have it,
    /// and so is any parameter given to a system without a controller.
    ///
    /// ```
    /// use qvm_core::model::laws::{law_named, LawSpec};
    /// use qvm_core::SystemKind;
    /// let hybrid = law_named("hybrid").unwrap();
    /// let spec = LawSpec::given(hybrid, SystemKind::Active, &[("blend", 0.5)]).unwrap();
    /// assert_eq!(spec.values, [3353.0, 0.5]);
    /// let err = LawSpec::given(hybrid, SystemKind::Active, &[("bg", 1.0)]).unwrap_err();
    /// assert!(err.to_string().contains("bg applies to the groundhook law"));
    /// ```
    pub fn given(
        info: &'static LawInfo,
        system: SystemKind,
        given: &[(&str, f64)],
    ) -> Result<LawSpec> {
        let spec = LawSpec::with_defaults(info);
        if system.uses_gains() || !spec.is_default_law() {
            spec.check_system(system)?;
        } else if let Some((name, _)) = given.first() {
            return Err(QvmError::Inconsistent {
                field: (*name).into(),
                reason: format!(
                    "applies to the active and semi-active systems; {system} has no controller"
                ),
            });
        }
        for (name, _) in given {
            if !info.parameters.iter().any(|p| p.name == *name) {
                let owners: Vec<&str> = LAWS
                    .iter()
                    .filter(|l| l.parameters.iter().any(|p| p.name == *name))
                    .map(|l| l.name)
                    .collect();
                return Err(QvmError::Inconsistent {
                    field: (*name).into(),
                    reason: format!(
                        "{name} applies to the {} law{}; {} has {}",
                        owners.join(" and "),
                        if owners.len() > 1 { "s" } else { "" },
                        info.name,
                        if info.parameters.is_empty() {
                            "no parameters".to_string()
                        } else {
                            format!(
                                "the parameters {}",
                                info.parameters
                                    .iter()
                                    .map(|p| p.name)
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        }
                    ),
                });
            }
        }
        let value = |p: &LawParameter| {
            given
                .iter()
                .rev()
                .find(|(n, _)| *n == p.name)
                .map_or(p.default, |(_, v)| *v)
        };
        let spec = LawSpec {
            info,
            values: info.parameters.iter().map(value).collect(),
        };
        spec.validated()?;
        Ok(spec)
    }

    /// Checks the values against the law's parameters (count, finiteness, bounds' lower end).
    pub fn validated(&self) -> Result<&Self> {
        let expected = self.info.parameters.len();
        if self.values.len() != expected {
            return Err(QvmError::Inconsistent {
                field: "law".into(),
                reason: format!(
                    "{} takes {expected} parameter values, got {}",
                    self.info.name,
                    self.values.len()
                ),
            });
        }
        for (p, &v) in self.info.parameters.iter().zip(&self.values) {
            if !(v.is_finite() && v >= p.lower) {
                return Err(QvmError::invalid(
                    p.name,
                    v,
                    &format!(
                        "must be finite and at least {}{}",
                        crate::error::readable(p.lower),
                        // A dimensionless parameter's unit is "-", which is not printed.
                        if p.unit == "-" {
                            String::new()
                        } else {
                            format!(" {}", p.unit)
                        }
                    ),
                ));
            }
        }
        Ok(self)
    }

    /// Refuses a law that does not run on `system`, naming the systems it runs on.
    pub fn check_system(&self, system: SystemKind) -> Result<()> {
        if self.info.systems.contains(&system) {
            return Ok(());
        }
        Err(QvmError::Inconsistent {
            field: "law".into(),
            reason: format!(
                "{} runs on the {} system{}; {system} {}",
                self.info.name,
                self.info
                    .systems
                    .iter()
                    .map(|s| s.name())
                    .collect::<Vec<_>>()
                    .join(" and "),
                if self.info.systems.len() > 1 { "s" } else { "" },
                if system.uses_gains() {
                    "is not one of them"
                } else {
                    "has no controller"
                }
            ),
        })
    }

    /// The law itself.
    pub fn build(&self, ctx: &LawContext) -> Result<RunLaw> {
        self.validated()?;
        (self.info.build)(&self.values, ctx)
    }
}

/// Every parameter name of every law, once each, in registry order.
pub fn parameter_names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for p in LAWS.iter().flat_map(|l| l.parameters.iter()) {
        if !names.contains(&p.name) {
            names.push(p.name);
        }
    }
    names
}

/// A run's law, as its registry entry built it: the paper's skyhook called directly (the path
/// of every paper run), any other law through a box.
pub enum RunLaw {
    /// The paper's skyhook.
    Skyhook(Skyhook),
    /// Any other law.
    Registered(Box<dyn ControlLaw>),
}

impl RunLaw {
    /// `law`, called through a box.
    pub fn boxed(law: impl ControlLaw + 'static) -> Self {
        RunLaw::Registered(Box::new(law))
    }

    #[inline(always)]
    fn law(&self) -> &dyn ControlLaw {
        match self {
            RunLaw::Skyhook(l) => l,
            RunLaw::Registered(l) => l.as_ref(),
        }
    }
}

impl ControlLaw for RunLaw {
    fn name(&self) -> &'static str {
        self.law().name()
    }
    #[inline(always)]
    fn desired_force(&self, m: &Measured) -> f64 {
        match self {
            RunLaw::Skyhook(l) => l.desired_force(m),
            RunLaw::Registered(l) => l.desired_force(m),
        }
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        self.law().force_scale(m)
    }
    fn linear_feedback(&self) -> Option<LinearFeedback> {
        self.law().linear_feedback()
    }
    fn lane_force(&self) -> Option<crate::model::LaneForce> {
        self.law().lane_force()
    }
    #[inline(always)]
    fn uses_road_height(&self) -> bool {
        match self {
            RunLaw::Skyhook(_) => false,
            RunLaw::Registered(l) => l.uses_road_height(),
        }
    }
    #[inline(always)]
    fn on_off(&self) -> Option<SlidingForce> {
        match self {
            RunLaw::Skyhook(_) => None,
            RunLaw::Registered(l) => l.on_off(),
        }
    }
    #[inline(always)]
    fn switching_factor(&self, m: &Measured, body_acceleration: f64) -> f64 {
        self.law().switching_factor(m, body_acceleration)
    }
    fn switches_on_acceleration(&self) -> bool {
        self.law().switches_on_acceleration()
    }
    fn parameters(&self) -> &'static [LawParameter] {
        self.law().parameters()
    }
    fn values(&self) -> Vec<f64> {
        self.law().values()
    }
}
