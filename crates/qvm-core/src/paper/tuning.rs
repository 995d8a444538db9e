//! Tuning any law by the paper's protocol: Hooke-Jeeves on the law's parameters over its box,
//! from the box's lower corner, centre and upper corner (for the skyhook these are Table 2's
//! starts, (0, 0), (2500, 1400) and (5000, 2800)).

use super::objective::{gain_objective_kind, ObjectiveKind};
use crate::analysis::comfort::Weighting;
use crate::error::{QvmError, Result};
use crate::model::laws::LawInfo;
use crate::optimize::{hooke_jeeves, Bounds, HookeJeevesOptions, Iteration, OptimResult};
use crate::run::SimulationConfig;
use crate::SystemKind;

/// The box of a law's parameters.
///
/// ```
/// let b = qvm_core::paper::law_box(qvm_core::model::laws::law_named("hybrid").unwrap()).unwrap();
/// assert_eq!(b.upper(), &[8000.0, 1.0][..]);
/// ```
pub fn law_box(info: &LawInfo) -> Result<Bounds> {
    if info.parameters.is_empty() {
        return Err(QvmError::Inconsistent {
            field: "law".into(),
            reason: format!("{} has no parameters to tune", info.name),
        });
    }
    Bounds::new(
        info.parameters.iter().map(|p| p.lower).collect(),
        info.parameters.iter().map(|p| p.upper).collect(),
    )
}

/// The starts of the paper's protocol in `bounds`: its lower corner, centre and upper corner.
///
/// ```
/// let starts = qvm_core::paper::law_starts(&qvm_core::paper::gain_box());
/// assert_eq!(starts, [vec![0.0, 0.0], vec![2500.0, 1400.0], vec![5000.0, 2800.0]]);
/// ```
pub fn law_starts(bounds: &Bounds) -> Vec<Vec<f64>> {
    let (lo, hi) = (bounds.lower(), bounds.upper());
    let mid = lo.iter().zip(hi).map(|(a, b)| 0.5 * (a + b)).collect();
    vec![lo.to_vec(), mid, hi.to_vec()]
}

/// One tuning search: where it started and what it found.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneRow {
    /// The start.
    pub start: Vec<f64>,
    /// The search outcome.
    pub result: OptimResult,
}

/// Hooke-Jeeves on the tunable parameters of `config`'s law (the skyhook's gains by default)
/// from each start over `bounds`; `observer(start_index, iteration)` sees the progress.
pub fn tune_law(
    config: &SimulationConfig,
    kind: ObjectiveKind,
    starts: &[Vec<f64>],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    observer: Option<&mut super::StartObserver<'_>>,
) -> Result<Vec<TuneRow>> {
    if !matches!(config.system, SystemKind::Active | SystemKind::SemiActive) {
        return Err(QvmError::Inconsistent {
            field: "system".into(),
            reason: format!(
                "the gains of {} are not optimised; use active or semi-active",
                config.system
            ),
        });
    }
    let names: Vec<&str> = config.law.info.parameters.iter().map(|p| p.name).collect();
    if bounds.len() != names.len() {
        return Err(QvmError::Inconsistent {
            field: "bounds".into(),
            reason: format!(
                "need {} variables ({}) for the {} law",
                names.len(),
                names.join(", "),
                config.law.info.name
            ),
        });
    }
    for s in starts {
        if s.len() != bounds.len() || !bounds.contains(s) {
            let show = |v: &[f64]| {
                v.iter()
                    .map(|x| crate::error::readable(*x))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            return Err(QvmError::Inconsistent {
                field: "start".into(),
                reason: format!(
                    "({}) must lie within the bounds [{}] to [{}] of ({})",
                    show(s),
                    show(bounds.lower()),
                    show(bounds.upper()),
                    names.join(", ")
                ),
            });
        }
    }
    let config = config.clone().validated()?;
    if kind == ObjectiveKind::Weighted {
        Weighting::Wk.check_rate(1.0 / config.dt_out)?;
    }
    let f = gain_objective_kind(&config, kind);
    search_from_starts(&f, starts, bounds, opts, observer)
}

/// Hooke-Jeeves on `f` from each start over `bounds`; `observer(start_index, iteration)` sees
/// the progress.
pub(crate) fn search_from_starts(
    f: &dyn Fn(&[f64]) -> f64,
    starts: &[Vec<f64>],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    mut observer: Option<&mut super::StartObserver<'_>>,
) -> Result<Vec<TuneRow>> {
    let mut rows = Vec::with_capacity(starts.len());
    for (i, start) in starts.iter().enumerate() {
        let mut obj = |x: &[f64]| f(x);
        let mut per_start = |it: &Iteration| {
            if let Some(o) = observer.as_deref_mut() {
                o(i, it);
            }
        };
        let result = hooke_jeeves(&mut obj, start, bounds, opts, Some(&mut per_start))?;
        rows.push(TuneRow {
            start: start.clone(),
            result,
        });
    }
    Ok(rows)
}
