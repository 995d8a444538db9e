//! The paper's Table 2 protocol: Hooke-Jeeves on the skyhook gains from three starts, in the box
//! of Eq. (25).

use super::objective::ObjectiveKind;
use crate::error::{QvmError, Result};
use crate::model::SKYHOOK_PARAMETERS;
use crate::optimize::{Bounds, HookeJeevesOptions, Iteration, OptimResult};
use crate::run::SimulationConfig;

/// The box of Eq. (25), from the skyhook's parameter bounds: `0 <= b_s <= 5000`,
/// `0 <= b_u <= 2800` N s/m.
///
/// ```
/// let b = qvm_core::paper::gain_box();
/// assert_eq!((b.lower(), b.upper()), (&[0.0, 0.0][..], &[5000.0, 2800.0][..]));
/// ```
pub fn gain_box() -> Bounds {
    Bounds::new(
        SKYHOOK_PARAMETERS.iter().map(|p| p.lower).collect(),
        SKYHOOK_PARAMETERS.iter().map(|p| p.upper).collect(),
    )
    .expect("the skyhook's bounds are a valid box")
}

/// The default grid of the objective landscape over the gain box: 101 x 57 points (steps of
/// 50 N s/m).
pub const LANDSCAPE_GRID: [usize; 2] = [101, 57];

/// The three starts of Table 2: (0, 0), (2500, 1400), (5000, 2800).
pub const TABLE2_STARTS: [[f64; 2]; 3] = [[0.0, 0.0], [2500.0, 1400.0], [5000.0, 2800.0]];

/// Progress callback of [`table2`]: `(start index, base point)`.
pub type StartObserver<'a> = dyn FnMut(usize, &Iteration) + 'a;

/// Table 2's starts moved into `bounds` (the same starts in the paper's box).
///
/// ```
/// use qvm_core::optimize::Bounds;
/// let b = Bounds::new(vec![0.0, 0.0], vec![3000.0, 2800.0]).unwrap();
/// assert_eq!(qvm_core::paper::table2_starts_in(&b)[2], [3000.0, 2800.0]);
/// ```
pub fn table2_starts_in(bounds: &Bounds) -> Vec<[f64; 2]> {
    TABLE2_STARTS
        .iter()
        .map(|s| {
            let p = bounds.project(s);
            [p[0], p[1]]
        })
        .collect()
}

/// One row of the Table 2 protocol.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2Row {
    /// The start `(b_s*, b_u*)`.
    pub start: [f64; 2],
    /// The search outcome.
    pub result: OptimResult,
}

/// Optimise `(b_s, b_u)` of `config.system` (active or semi-active) from each start over
/// `bounds`. `observer(start_index, iteration)` sees the progress.
///
/// ```no_run
/// use qvm_core::optimize::HookeJeevesOptions;
/// use qvm_core::paper::{gain_box, table2, TABLE2_STARTS};
/// use qvm_core::{SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// let rows = table2(&cfg, &TABLE2_STARTS, &gain_box(), &HookeJeevesOptions::default(), None).unwrap();
/// assert_eq!(rows.len(), 3);
/// ```
pub fn table2(
    config: &SimulationConfig,
    starts: &[[f64; 2]],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    observer: Option<&mut StartObserver<'_>>,
) -> Result<Vec<Table2Row>> {
    optimize_gains(config, ObjectiveKind::Bump, starts, bounds, opts, observer)
}

/// [`table2`] for any [`ObjectiveKind`].
pub fn optimize_gains(
    config: &SimulationConfig,
    kind: ObjectiveKind,
    starts: &[[f64; 2]],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    observer: Option<&mut StartObserver<'_>>,
) -> Result<Vec<Table2Row>> {
    if !config.law.has_gains() {
        return Err(QvmError::Inconsistent {
            field: "law".into(),
            reason: format!(
                "Table 2 tunes the paper's skyhook gains; tune the {} law with tune_law",
                config.law.info.name
            ),
        });
    }
    let starts: Vec<Vec<f64>> = starts.iter().map(|s| s.to_vec()).collect();
    let rows = super::tuning::tune_law(config, kind, &starts, bounds, opts, observer)?;
    Ok(rows
        .into_iter()
        .map(|r| Table2Row {
            start: [r.start[0], r.start[1]],
            result: r.result,
        })
        .collect())
}
