//! A model's run kept whole: its rows under their column names and its report, for the
//! commands that read a run's signals by name (the comparison, the ride).

use super::{RunReport, VehicleModel};
use crate::error::{QvmError, Result};

/// A run's rows, flat, under [`VehicleModel::columns`], with what it reported.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The column names, `t_s` first.
    pub columns: Vec<String>,
    /// The rows one after another, `columns.len()` values each.
    pub rows: Vec<f64>,
    /// What the run reported (its failure, contact loss and range exit).
    pub report: RunReport,
}

impl Table {
    /// Run `model`, calling `at(t)` at each row for a progress display.
    pub fn of(model: &dyn VehicleModel, at: &mut dyn FnMut(f64)) -> Result<Table> {
        Self::with_stats(model, false, at)
    }

    /// [`Table::of`], its report holding the run's counters and summaries where `stats`.
    pub fn with_stats(
        model: &dyn VehicleModel,
        stats: bool,
        at: &mut dyn FnMut(f64),
    ) -> Result<Table> {
        let columns = model.columns();
        let mut rows = Vec::new();
        let report = model.stream(
            &mut |r| {
                at(r[0]);
                rows.extend_from_slice(r);
                true
            },
            stats,
        )?;
        Ok(Table {
            columns,
            rows,
            report,
        })
    }

    /// The position of the column `name`, or an error naming it.
    pub fn index(&self, name: &str) -> Result<usize> {
        self.columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| QvmError::Inconsistent {
                field: name.into(),
                reason: format!(
                    "is not a signal of the run (its signals: {})",
                    self.columns.join(", ")
                ),
            })
    }

    /// The values of column `k`, row after row.
    pub fn column_at(&self, k: usize) -> Vec<f64> {
        self.rows
            .chunks_exact(self.columns.len())
            .map(|r| r[k])
            .collect()
    }

    /// The values of the column `name`, row after row.
    pub fn column(&self, name: &str) -> Result<Vec<f64>> {
        Ok(self.column_at(self.index(name)?))
    }

    /// This table, or an error naming `what` and why its run failed.
    pub fn succeeded(self, what: &str) -> Result<Table> {
        match &self.report.failure {
            Some(why) => Err(QvmError::Numerical {
                reason: format!("the {what} run failed: {why}"),
            }),
            None => Ok(self),
        }
    }
}
