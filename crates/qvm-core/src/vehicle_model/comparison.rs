//! The paper's section 6 comparison for any model: its passive, active and semi-active runs
//! bump by bump on the signals the model names, with the comfort limit on its vertical
//! comfort signal and the safety limit at each wheel.

use super::{corner_column, corner_prefixes, Table, VehicleModel};
use crate::analysis::comfort::Weighting;
use crate::error::Result;
use crate::paper::comparison::{
    bump_windows, check_peak_resolution, window_value, ComparisonRow, LimitRow, Statistic,
    COMFORT_LIMIT, SAFETY_LIMIT_G,
};
use crate::SystemKind;

/// The systems compared, in the comparison's column order.
pub const COMPARED_SYSTEMS: [SystemKind; 3] = [
    SystemKind::Passive,
    SystemKind::Active,
    SystemKind::SemiActive,
];

/// The comparison and the three runs it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Peak and RMS rows per signal and bump.
    pub rows: Vec<ComparisonRow>,
    /// The comfort and each wheel's safety rows per bump.
    pub limits: Vec<LimitRow>,
    /// The time window of each bump `[start, end)`, s.
    pub windows: Vec<(f64, f64)>,
    /// The runs: passive, active, semi-active.
    pub runs: [Table; 3],
}

/// Run `model` on passive (non-linear), active and semi-active (every corner on each, with
/// its law where the law runs there) and compare them bump by bump. Each bump's window runs
/// from the first wheel's arrival to the next bump's. A run that fails is an error naming
/// the system and the solver's reason.
///
/// ```
/// use qvm_core::{vehicle_model::comparison::compare, SimulationConfig};
/// let c = compare(&SimulationConfig::default()).unwrap();
/// assert_eq!(c.windows.len(), 2);
/// assert_eq!(c.rows.len(), 2 * 4 * 2);
/// ```
pub fn compare(model: &dyn VehicleModel) -> Result<Comparison> {
    super::compared::check_compared(model, &COMPARED_SYSTEMS)?;
    let (roads, t_end) = model.wheel_roads()?;
    check_peak_resolution(&roads[0], model.dt_out())?;
    let comfort = model.comfort_axes(Weighting::default())?.remove(0).column;
    let mut runs = Vec::with_capacity(3);
    for system in COMPARED_SYSTEMS {
        runs.push(Table::of(&*model.on_system(system), &mut |_| ())?.succeeded(system.name())?);
    }
    let runs: [Table; 3] = runs.try_into().expect("three runs");
    let signals = model
        .compared()
        .into_iter()
        .map(|(name, column)| Ok((name, runs[0].index(&column)?)))
        .collect::<Result<Vec<_>>>()?;
    // The comfort limit, then each wheel's safety limit on its dynamic tire force.
    let mut checks = vec![(
        "comfort".to_string(),
        runs[0].index(&comfort)?,
        COMFORT_LIMIT,
    )];
    for (corner, load) in corner_prefixes(model).into_iter().zip(model.static_loads()) {
        checks.push((
            corner_column(corner, "safety"),
            runs[0].index(&corner_column(corner, "tire_force_N"))?,
            SAFETY_LIMIT_G * load,
        ));
    }
    let width = runs[0].columns.len();
    let tables: Vec<Vec<&[f64]>> = runs
        .iter()
        .map(|r| r.rows.chunks_exact(width).collect())
        .collect();
    let windows = bump_windows(&roads[0], t_end);
    let (mut rows, mut limits) = (Vec::new(), Vec::new());
    for (i, w) in windows.iter().enumerate() {
        let last = i + 1 == windows.len();
        let stat = |k: usize, column: usize, st| {
            window_value(&tables[k], *w, last, |r| r[0], |r| r[column], st)
        };
        for st in [Statistic::Peak, Statistic::Rms] {
            for &(signal, column) in &signals {
                let [passive, active, semi_active] = [0, 1, 2].map(|k| stat(k, column, st));
                rows.push(ComparisonRow {
                    signal,
                    statistic: st,
                    bump: i + 1,
                    passive,
                    active,
                    semi_active,
                });
            }
        }
        for (limit, column, value) in &checks {
            let [passive, active, semi_active] =
                [0, 1, 2].map(|k| stat(k, *column, Statistic::Peak) < *value);
            limits.push(LimitRow {
                limit: limit.clone(),
                bump: i + 1,
                passive,
                active,
                semi_active,
            });
        }
    }
    drop(tables);
    Ok(Comparison {
        rows,
        limits,
        windows,
        runs,
    })
}
