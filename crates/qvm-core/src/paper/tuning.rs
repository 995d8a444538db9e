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
    check_starts(starts, bounds, &names)?;
    let config = config.clone().validated()?;
    if kind == ObjectiveKind::Weighted {
        Weighting::Wk.check_rate(1.0 / config.dt_out)?;
    }
    let f = gain_objective_kind(&config, kind);
    let map = SearchMap::of(config.law.info);
    search_from_starts(&f, starts, bounds, opts, observer, &map)
}

/// The coordinates a tuning search moves in: each parameter as it is, or `log10(1 + x / r)`
/// where the parameter names a reference `r` ([`crate::model::LawParameter::log_reference`]).
///
/// ```
/// use qvm_core::paper::SearchMap;
/// let m = SearchMap { references: vec![None, Some(1.0)] };
/// assert_eq!(m.to_search(&[5.0, 99.0]), vec![5.0, 2.0]);
/// assert!((m.from_search(&[5.0, 2.0])[1] - 99.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SearchMap {
    /// Per coordinate: `None` as it is, `Some(r)` on `log10(1 + x / r)`.
    pub references: Vec<Option<f64>>,
}

impl SearchMap {
    /// The map of a law's parameters.
    pub fn of(info: &LawInfo) -> SearchMap {
        SearchMap {
            references: info.parameters.iter().map(|p| p.log_reference).collect(),
        }
    }

    fn each(&self, x: &[f64], f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
        x.iter()
            .enumerate()
            .map(|(i, &v)| match self.references.get(i).copied().flatten() {
                Some(r) => f(v, r),
                None => v,
            })
            .collect()
    }

    /// A point in the search's coordinates.
    pub fn to_search(&self, x: &[f64]) -> Vec<f64> {
        self.each(x, |v, r| (v / r).ln_1p() / std::f64::consts::LN_10)
    }

    /// A point of the search back in the parameters' own units.
    pub fn from_search(&self, u: &[f64]) -> Vec<f64> {
        self.each(u, |v, r| r * (v * std::f64::consts::LN_10).exp_m1())
    }
}

/// An error naming the first start that does not give one value per parameter `names` within
/// `bounds`.
pub(crate) fn check_starts<S: AsRef<str>>(
    starts: &[Vec<f64>],
    bounds: &Bounds,
    names: &[S],
) -> Result<()> {
    let show = |v: &[f64]| {
        v.iter()
            .map(|x| crate::error::readable(*x))
            .collect::<Vec<_>>()
            .join(", ")
    };
    for s in starts {
        if s.len() != names.len() || s.len() != bounds.len() || !bounds.contains(s) {
            return Err(QvmError::Inconsistent {
                field: "start".into(),
                reason: format!(
                    "({}) must lie within the bounds [{}] to [{}] of ({})",
                    show(s),
                    show(bounds.lower()),
                    show(bounds.upper()),
                    names
                        .iter()
                        .map(AsRef::as_ref)
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
    }
    Ok(())
}

/// Hooke-Jeeves on `f` from each start over `bounds`; `observer(start_index, iteration)` sees
/// the progress.
pub(crate) fn search_from_starts(
    f: &dyn Fn(&[f64]) -> f64,
    starts: &[Vec<f64>],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    mut observer: Option<&mut super::StartObserver<'_>>,
    map: &SearchMap,
) -> Result<Vec<TuneRow>> {
    let mut rows = Vec::with_capacity(starts.len());
    let box_u = Bounds::new(map.to_search(bounds.lower()), map.to_search(bounds.upper()))?;
    for (i, start) in starts.iter().enumerate() {
        // The ends map back to the box's own ends exactly, as an edge flag needs.
        let back = |u: &[f64]| bounds.project(&map.from_search(u));
        let mut obj = |u: &[f64]| f(&back(u));
        let mut per_start = |it: &Iteration| {
            if let Some(o) = observer.as_deref_mut() {
                o(
                    i,
                    &Iteration {
                        x: back(&it.x),
                        ..it.clone()
                    },
                );
            }
        };
        let mut result = hooke_jeeves(
            &mut obj,
            &map.to_search(start),
            &box_u,
            opts,
            Some(&mut per_start),
        )?;
        result.x = back(&result.x);
        for it in &mut result.history {
            it.x = back(&it.x);
        }
        rows.push(TuneRow {
            start: start.clone(),
            result,
        });
    }
    Ok(rows)
}
