//! A law's tunable vector for the comparison: its parameters, then the damper range where the
//! range is tuned within the hardware box, searched from the box's corners, centre and the
//! law's defaults under the comparison's limits.

use super::limits::RunLimits;
use super::tuning::{law_box, law_starts, search_from_starts, SearchMap};
use crate::error::{QvmError, Result};
use crate::model::{DamperRange, DamperSetting};
use crate::optimize::{Bounds, HookeJeevesOptions};
use crate::run::SimulationConfig;

/// The share of a parameter's box, in the search's coordinates, within which a tuned value
/// counts as on its edge (the pattern search stops a little short of an edge it presses on).
pub const EDGE_SHARE: f64 = 1e-4;

/// A law's tunable vector: its parameters, then the damper range where it is tuned.
pub(super) struct Tunable {
    pub(super) cfg: SimulationConfig,
    pub(super) names: Vec<&'static str>,
    pub(super) lower: Vec<f64>,
    pub(super) upper: Vec<f64>,
    pub(super) starts: Vec<Vec<f64>>,
    pub(super) n_law: usize,
    pub(super) range_tuned: bool,
}

impl Tunable {
    pub(super) fn new(cfg: SimulationConfig, hardware: Option<(f64, f64)>) -> Tunable {
        let info = cfg.law.info;
        let variable = matches!(cfg.device(), crate::model::Device::VariableDamper(_));
        let law = law_box(info).ok();
        let mut names: Vec<&'static str> = info.parameters.iter().map(|p| p.name).collect();
        let (mut lower, mut upper) = law.as_ref().map_or((Vec::new(), Vec::new()), |b| {
            (b.lower().to_vec(), b.upper().to_vec())
        });
        let n_law = names.len();
        let mut default = cfg.law_values();
        let range_tuned = variable && hardware.is_some();
        if let (true, Some((lo, hi))) = (range_tuned, hardware) {
            names.extend(["c_min", "c_max"]);
            lower.extend([lo, lo]);
            upper.extend([hi, hi]);
            let d = DamperRange::of_vehicle(&cfg.vehicle);
            default.extend([d.c_min.clamp(lo, hi), d.c_max.clamp(lo, hi)]);
        }
        let mut starts = match Bounds::new(lower.clone(), upper.clone()) {
            Ok(b) if !lower.is_empty() => law_starts(&b),
            _ => Vec::new(),
        };
        // The law's defaults on the vehicle's default range: the untuned setup is a start too.
        if !lower.is_empty() && !starts.contains(&default) {
            starts.push(default);
        }
        Tunable {
            cfg,
            names,
            lower,
            upper,
            starts,
            n_law,
            range_tuned,
        }
    }

    pub(super) fn config(&self, x: &[f64]) -> SimulationConfig {
        let mut cfg = if self.n_law > 0 {
            self.cfg.with_law_values(&x[..self.n_law])
        } else {
            self.cfg.clone()
        };
        if self.range_tuned {
            cfg.damper = DamperSetting {
                c_min: Some(x[self.n_law]),
                c_max: Some(x[self.n_law + 1]),
            };
        }
        cfg
    }

    /// Deb's rule for the range too: `c_min > c_max` is a violation, not a failure.
    fn score(&self, limits: &RunLimits, x: &[f64]) -> f64 {
        if self.range_tuned && x[self.n_law] > x[self.n_law + 1] {
            return super::limits::INFEASIBLE
                + (x[self.n_law] - x[self.n_law + 1]) / x[self.n_law + 1];
        }
        limits.score(&self.config(x))
    }

    /// The best point of the searches from every start (the configuration as it is where
    /// there is nothing to tune).
    pub(super) fn tune(&self, limits: &RunLimits, opts: &HookeJeevesOptions) -> Result<Vec<f64>> {
        if self.starts.is_empty() {
            return Ok(Vec::new());
        }
        let bounds = Bounds::new(self.lower.clone(), self.upper.clone())?;
        let f = |x: &[f64]| self.score(limits, x);
        let rows = search_from_starts(&f, &self.starts, &bounds, opts, None, &self.map())?;
        rows.into_iter()
            .filter(|r| r.result.f.is_finite())
            .min_by(|a, b| a.result.f.total_cmp(&b.result.f))
            .map(|r| r.result.x)
            .ok_or_else(|| QvmError::Numerical {
                reason: format!(
                    "every run of the {} search on {} failed",
                    self.cfg.law.info.name, self.cfg.system
                ),
            })
    }

    /// The coordinates the search moves in: the law's, and the range as it is.
    fn map(&self) -> SearchMap {
        let mut map = SearchMap::of(self.cfg.law.info);
        map.references.resize(self.lower.len(), None);
        map
    }

    /// The parameters of `x` at an edge of their box, judged in the search's coordinates.
    pub(super) fn edges(&self, x: &[f64]) -> Vec<(&'static str, &'static str)> {
        at_edges(&self.map(), &self.lower, &self.upper, x)
            .into_iter()
            .map(|(i, side)| (self.names[i], side))
            .collect()
    }
}

/// The coordinates of `x` at an edge of the box `lower..upper`, and which edge, judged in
/// `map`'s coordinates (within [`EDGE_SHARE`] of the box).
pub(crate) fn at_edges(
    map: &SearchMap,
    lower: &[f64],
    upper: &[f64],
    x: &[f64],
) -> Vec<(usize, &'static str)> {
    let (u, lo, hi) = (map.to_search(x), map.to_search(lower), map.to_search(upper));
    let mut out = Vec::new();
    for i in 0..u.len() {
        let tol = EDGE_SHARE * (hi[i] - lo[i]);
        if u[i] <= lo[i] + tol {
            out.push((i, "lower"));
        } else if u[i] >= hi[i] - tol {
            out.push((i, "upper"));
        }
    }
    out
}
