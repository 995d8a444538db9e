//! The paper's protocols: the objective (Eq. 24), Table 2, the section 6 comparison and the
//! section 3 verification.

pub mod comparison;
mod comparison_setup;
mod law_comparison;
mod law_row;
mod limits;
mod objective;
mod table2;
pub(crate) mod tunable;
pub(crate) mod tuning;
pub mod verification;

pub use comparison_setup::{ComparisonSetup, HardwareBox, RangeChoice};
pub use law_comparison::{
    compare_laws, inside_the_stops, law_pairs, law_pairs_of, LawComparison, LawObserver,
};
pub use law_row::{join_note, LawRow, LAW_COMPARISON_COLUMNS};
pub use limits::{run_measure, Measure, RunLimits, ACTIVE_SHARE, INFEASIBLE};
pub use objective::{gain_objective, gain_objective_kind, weighted_objective, ObjectiveKind};
pub use table2::{
    gain_box, optimize_gains, table2, table2_starts_in, StartObserver, Table2Row, LANDSCAPE_GRID,
    TABLE2_STARTS,
};
pub use tunable::EDGE_SHARE;
pub use tuning::{law_box, law_starts, tune_law, SearchMap, TuneRow};
