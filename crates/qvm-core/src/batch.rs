//! Many runs at once, in parallel (rayon). Each run is independent and deterministic, so the
//! results do not depend on the number of threads.

use crate::error::{QvmError, Result};
use crate::ode::LaneWidth;
use crate::run::{simulate, Simulation, SimulationConfig};
use crate::vehicle_model::{objective_value, positions, VehicleModel};
use rayon::prelude::*;

/// The most worker threads a batch starts.
pub const MAX_THREADS: usize = 1024;

pub(crate) fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if n == 0 {
            return Err(QvmError::invalid("threads", 0.0, "must be at least 1"));
        }
        // More threads than cores only adds threads; a thousand is far past any machine.
        if n > MAX_THREADS {
            return Err(QvmError::invalid(
                "threads",
                n as f64,
                &format!("must be at most {MAX_THREADS}"),
            ));
        }
        b = b.num_threads(n);
    }
    b.build().map_err(|e| QvmError::Inconsistent {
        field: "threads".into(),
        reason: e.to_string(),
    })
}

/// The objective over a grid of skyhook gains.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectiveGrid {
    /// The `b_s` values (rows).
    pub bs: Vec<f64>,
    /// The `b_u` values (columns).
    pub bu: Vec<f64>,
    /// `f[i * bu.len() + j]` at `(bs[i], bu[j])`; NaN where the run failed.
    pub f: Vec<f64>,
    /// Number of failed runs (NaN cells).
    pub failures: usize,
}

impl ObjectiveGrid {
    /// `f` at `(bs[i], bu[j])`.
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.f[i * self.bu.len() + j]
    }

    /// The smallest finite value and its indices.
    pub fn argmin(&self) -> Option<(usize, usize, f64)> {
        self.f
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, v)| (k / self.bu.len(), k % self.bu.len(), *v))
    }
}

/// The largest grid [`objective_grid`] evaluates: 2^26 points (a 512 MiB result).
pub const MAX_GRID_POINTS: usize = 1 << 26;

/// Refuses a grid of `n_bs` x `n_bu` points larger than [`MAX_GRID_POINTS`] (before anything
/// is allocated).
///
/// ```
/// use qvm_core::batch::check_grid_size;
/// assert!(check_grid_size(101, 57).is_ok());
/// assert!(check_grid_size(1_000_000, 1_000_000).is_err());
/// assert!(check_grid_size(usize::MAX, 2).is_err());
/// ```
pub fn check_grid_size(n_bs: usize, n_bu: usize) -> Result<()> {
    match n_bs.checked_mul(n_bu) {
        Some(n) if n <= MAX_GRID_POINTS => Ok(()),
        _ => Err(QvmError::Inconsistent {
            field: "grid".into(),
            reason: format!(
                "{n_bs} x {n_bu} points are more than the {MAX_GRID_POINTS} a grid holds \
                 ({} MiB of results); use fewer points",
                (MAX_GRID_POINTS * 8) >> 20
            ),
        }),
    }
}

/// Evaluate the objective of `model` at every `(b_s, b_u)` of the grid (on every corner
/// that has them), on `threads` threads (all cores when `None`).
///
/// ```
/// use qvm_core::{batch::objective_grid, SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// let g = objective_grid(&cfg, &[500.0, 1000.0], &[2000.0, 2800.0], Some(2)).unwrap();
/// assert_eq!(g.f.len(), 4);
/// assert_eq!(g.failures, 0);
/// ```
pub fn objective_grid(
    model: &dyn VehicleModel,
    bs: &[f64],
    bu: &[f64],
    threads: Option<usize>,
) -> Result<ObjectiveGrid> {
    objective_grid_observed(model, bs, bu, threads, LaneWidth::default(), &|| ())
}

/// [`objective_grid`] with the smooth runs in SIMD lanes of `lanes` (each point's value is the
/// lone run's bit for bit), calling `done()` after each point (from the worker threads), for a
/// progress display.
pub fn objective_grid_observed(
    model: &dyn VehicleModel,
    bs: &[f64],
    bu: &[f64],
    threads: Option<usize>,
    lanes: LaneWidth,
    done: &(dyn Fn() + Sync),
) -> Result<ObjectiveGrid> {
    check_grid_size(bs.len(), bu.len())?;
    model.check()?;
    let (at_bs, at_bu) = match (positions(model, "bs"), positions(model, "bu")) {
        (Ok(s), Ok(u)) => (s, u),
        (Err(e), _) | (_, Err(e)) => {
            return Err(QvmError::Inconsistent {
                field: "law".into(),
                reason: format!(
                "the grid varies the skyhook gains (bs, bu): {e}; other parameters vary in a sweep"
            ),
            })
        }
    };
    if bs.is_empty() || bu.is_empty() {
        return Err(QvmError::Inconsistent {
            field: if bs.is_empty() {
                "bs_values"
            } else {
                "bu_values"
            }
            .into(),
            reason: "needs at least one value".into(),
        });
    }
    for (name, values) in [("bs_values", bs), ("bu_values", bu)] {
        if let Some(v) = values.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
            return Err(QvmError::invalid(
                name,
                *v,
                "every gain must be finite and >= 0",
            ));
        }
    }
    let base = model.values();
    let n = bu.len();
    let xs: Vec<Vec<f64>> = (0..bs.len() * n)
        .map(|k| {
            let mut x = base.clone();
            at_bs.iter().for_each(|&i| x[i] = bs[k / n]);
            at_bu.iter().for_each(|&i| x[i] = bu[k % n]);
            x
        })
        .collect();
    // Chunks of a few batches each, so that every thread keeps its lanes full.
    let chunk = 8 * lanes.lanes();
    let values: Vec<f64> = pool(threads)?.install(|| {
        xs.par_chunks(chunk)
            .flat_map_iter(|part| {
                let values: Vec<f64> = model
                    .objectives_at(part, lanes)
                    .into_iter()
                    .map(objective_value)
                    .collect();
                part.iter().for_each(|_| done());
                values
            })
            .collect()
    });
    let failures = values.iter().filter(|v| !v.is_finite()).count();
    Ok(ObjectiveGrid {
        bs: bs.to_vec(),
        bu: bu.to_vec(),
        f: values,
        failures,
    })
}

/// Run every configuration, in parallel; the results keep the input order.
///
/// ```
/// use qvm_core::{batch::simulate_many, SimulationConfig, SystemKind};
/// let cfgs: Vec<_> = [SystemKind::Passive, SystemKind::Active]
///     .map(|system| SimulationConfig { system, ..Default::default() })
///     .to_vec();
/// let runs = simulate_many(&cfgs, None).unwrap();
/// assert!(runs.iter().all(|r| r.as_ref().unwrap().summary.status.is_success()));
/// ```
pub fn simulate_many(
    configs: &[SimulationConfig],
    threads: Option<usize>,
) -> Result<Vec<Result<Simulation>>> {
    map_parallel(configs, threads, simulate)
}

/// Apply `run` to every configuration in parallel on `threads` threads, keeping the order.
///
/// ```
/// use qvm_core::{batch::map_parallel, objective, SimulationConfig};
/// let cfgs = vec![SimulationConfig::default(); 3];
/// let f = map_parallel(&cfgs, Some(2), |c| objective(c).map(|s| s.objective)).unwrap();
/// assert_eq!(f.len(), 3);
/// ```
pub fn map_parallel<T: Send>(
    configs: &[SimulationConfig],
    threads: Option<usize>,
    run: impl Fn(&SimulationConfig) -> T + Sync + Send,
) -> Result<Vec<T>> {
    Ok(pool(threads)?.install(|| configs.par_iter().map(&run).collect()))
}
