//! What a model's run reports beside its rows: its counters and summaries by name, line by
//! line (a line per corner where the model has several), its wheels' contact loss and where a
//! tire left the range of its law. The front ends print it; the model decides what it holds.

use crate::run::{ContactLoss, RangeExit};

/// A value a run reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stat {
    /// A count (evaluations, steps, switches).
    Count(usize),
    /// A quantity in the unit its name ends with.
    Value(f64),
}

/// One line of a run's report: named values, after a label (a corner's name) where it has
/// one, or a note in words.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportLine {
    /// The line's label, such as `front`.
    pub label: Option<String>,
    /// The values by name, with their unit in the name (`sliding_s`).
    pub values: Vec<(String, Stat)>,
    /// A note in words (why a value is missing).
    pub note: Option<String>,
}

impl ReportLine {
    /// A line of `values` without a label.
    pub fn of(values: Vec<(&str, Stat)>) -> ReportLine {
        ReportLine {
            label: None,
            values: values
                .into_iter()
                .map(|(n, v)| (n.to_string(), v))
                .collect(),
            note: None,
        }
    }

    /// This line after `label`.
    pub fn labelled(mut self, label: &str) -> ReportLine {
        self.label = Some(label.to_string());
        self
    }
}

/// What a run reports beside its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// Why the run failed, in words, if it did (its rows stop there).
    pub failure: Option<String>,
    /// Its counters and summaries.
    pub stats: Vec<ReportLine>,
    /// Each wheel's loss of contact (a bilateral tire's `F_z < 0`), after the corner's name
    /// where the model has several.
    pub contact_loss: Vec<(Option<&'static str>, ContactLoss)>,
    /// The first output sample at which a tire left the range its law holds on.
    pub range_exit: Option<RangeExit>,
}
