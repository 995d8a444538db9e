//! The law settings given to every point of a sweep (the CLI's flags, Python's keywords):
//! applied to each point they fit, and refused when they fit none.

use crate::error::{QvmError, Result};
use crate::model::laws::{choose, law_named, LawChoice, LawInfo, SKYHOOK};
use crate::SystemKind;

/// A sweep's law, its parameters and the variable damper's range, as given for every point.
/// A point's own `law`, parameter or range replaces the given one; a given parameter applies
/// to the points whose law has it, and the range to those on a variable damper.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct GivenLaw {
    /// The law of the controlled points that name none (the skyhook when `None`).
    pub law: Option<String>,
    /// Law parameters by name.
    pub params: Vec<(String, f64)>,
    /// The variable damper's least damping, N s/m.
    pub c_min: Option<f64>,
    /// The variable damper's most damping, N s/m.
    pub c_max: Option<f64>,
}

/// Which of the given settings a point took, in the order of [`GivenLaw::names`].
pub type Reached = Vec<bool>;

impl GivenLaw {
    /// The names of the settings given: `law`, each parameter, `c_min`, `c_max`.
    pub fn names(&self) -> Vec<String> {
        let mut names: Vec<String> = self.law.iter().map(|_| "law".to_string()).collect();
        names.extend(self.params.iter().map(|(n, _)| n.clone()));
        names.extend(self.c_min.map(|_| "c_min".to_string()));
        names.extend(self.c_max.map(|_| "c_max".to_string()));
        names
    }

    /// The law of a point on `system` that names `law` (or none), the parameters `swept` and
    /// the range `c_min`, `c_max`, with the given settings it fits; and which of them it took.
    pub(crate) fn resolve(
        &self,
        system: SystemKind,
        law: Option<&str>,
        swept: &[(&str, f64)],
        c_min: Option<f64>,
        c_max: Option<f64>,
    ) -> Result<(LawChoice, Reached)> {
        let mut reached = Vec::with_capacity(self.names().len());
        let controlled = system.uses_gains();
        let given_law = self.law.as_deref().filter(|_| controlled && law.is_none());
        if self.law.is_some() {
            reached.push(given_law.is_some());
        }
        let law = law.or(given_law);
        let info: &LawInfo = match law {
            Some(name) => law_named(name)?,
            None => &SKYHOOK,
        };
        let mut all: Vec<(&str, f64)> = Vec::new();
        for (name, value) in &self.params {
            let fits = controlled
                && info.parameters.iter().any(|p| p.name == name)
                && !swept.iter().any(|(s, _)| s == name);
            if fits {
                all.push((name, *value));
            }
            reached.push(fits);
        }
        all.extend_from_slice(swept);
        let variable = system == SystemKind::SemiActive && !info.paper_device;
        let mut range = |given: Option<f64>, point: Option<f64>| {
            let fits = variable && point.is_none();
            if given.is_some() {
                reached.push(fits);
            }
            point.or(given.filter(|_| fits))
        };
        let (c_min, c_max) = (range(self.c_min, c_min), range(self.c_max, c_max));
        Ok((choose(system, law, &all, c_min, c_max)?, reached))
    }

    /// Refuses a given setting that no point took (`reached` is the points' union), naming
    /// why: what it applies to, and what the points run (`laws`, one entry per distinct law).
    pub(crate) fn check_reached(&self, reached: &[bool], laws: &[String]) -> Result<()> {
        let Some(name) = self
            .names()
            .into_iter()
            .zip(reached)
            .find_map(|(n, r)| (!r).then_some(n))
        else {
            return Ok(());
        };
        let runs = if laws.is_empty() {
            "no point has a controller".to_string()
        } else {
            format!("the points run {}", laws.join(", "))
        };
        let applies = match name.as_str() {
            "law" => "the controlled points that do not sweep their own law".to_string(),
            "c_min" | "c_max" => {
                "the semi-active laws on a variable damper, at the points that do not sweep it"
                    .to_string()
            }
            p => {
                let owners: Vec<&str> = crate::model::laws::LAWS
                    .iter()
                    .filter(|l| l.parameters.iter().any(|q| q.name == p))
                    .map(|l| l.name)
                    .collect();
                let (last, rest) = owners.split_last().expect("a law has the parameter");
                let list = if rest.is_empty() {
                    format!("the {last} law")
                } else {
                    format!("the {} and {last} laws", rest.join(", "))
                };
                format!("{list} on the controlled points that do not sweep it")
            }
        };
        Err(QvmError::Inconsistent {
            field: name,
            reason: format!(
                "reaches no point of the sweep: it applies to {applies}, and {runs}; leave it out, or sweep what it applies to"
            ),
        })
    }
}
