//! A variable damper measured on its dyno: two or more force–velocity tables, soft to hard (one
//! per command level, a current for example). The damper produces any force in the band between
//! the softest and the hardest curve, as [`super::DamperRange`] does between `c_min v` and
//! `c_max v`, and its command is read off the curves about that force.

use super::hardware::{ElementTable, TableKind};
use crate::error::{readable, QvmError, Result};

/// The band of a measured variable damper: its tables ordered soft to hard, each with its
/// command level.
///
/// Each table is a damper's [`ElementTable`] (monotone, dissipative, through 0). Each must be at
/// least as hard as the one before: checked at every table's rows, at 8 points between each
/// pair of them, and on the slopes of the linear continuations beyond (a sample: two cubics
/// that cross and cross back between the points pass).
///
/// ```
/// use qvm_core::model::{DamperBand, ElementTable};
/// let v = [-1.0, 0.0, 1.0];
/// let soft = ElementTable::damper(&v, &[-1000.0, 0.0, 1000.0]).unwrap();
/// let hard = ElementTable::damper(&v, &[-4000.0, 0.0, 4000.0]).unwrap();
/// let band = DamperBand::new(vec![soft, hard], None).unwrap();
/// // Forces on the body (D = -F): the hard and the soft curve.
/// assert_eq!(band.ends(0.5), [-2000.0, -500.0]);
/// assert_eq!(band.clip(-9000.0, 0.5), -2000.0);
/// assert_eq!(band.command(-1250.0, 0.5), 0.5); // half way between the curves
/// assert_eq!(band.force_at(0.5, 0.5), Some(1250.0));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DamperBand {
    tables: Vec<ElementTable>,
    levels: Vec<f64>,
}

impl DamperBand {
    /// The field that names the band's tables in every front end.
    pub const FIELD: &'static str = "damper_tables";
    /// The field of their command levels.
    pub const LEVELS: &'static str = "damper_levels";
    /// Points checked between consecutive rows for the tables' order.
    const CHECKS_PER_INTERVAL: usize = 8;

    /// The band of `tables`, soft to hard, at the command `levels` (increasing; by default
    /// `0, 1, ..., n-1`); the error names the table or level at fault.
    pub fn new(tables: Vec<ElementTable>, levels: Option<Vec<f64>>) -> Result<Self> {
        let field = Self::FIELD;
        if tables.len() < 2 {
            return Err(QvmError::Inconsistent {
                field: field.into(),
                reason: format!(
                    "holds {} table; a band takes two or more, soft to hard",
                    tables.len()
                ),
            });
        }
        if let Some(k) = tables.iter().position(|t| t.kind() != TableKind::Damper) {
            return Err(QvmError::Inconsistent {
                field: format!("{field}[{k}]"),
                reason: "holds force against displacement; a damper's table holds force against velocity".into(),
            });
        }
        let levels = levels.unwrap_or_else(|| Self::default_levels(tables.len()));
        if levels.len() != tables.len() {
            return Err(QvmError::Inconsistent {
                field: Self::LEVELS.into(),
                reason: format!(
                    "has {} levels for {} tables: give one level per table",
                    levels.len(),
                    tables.len()
                ),
            });
        }
        for (k, &l) in levels.iter().enumerate() {
            if !l.is_finite() || (k > 0 && l <= levels[k - 1]) {
                return Err(QvmError::invalid(
                    &format!("{}[{k}]", Self::LEVELS),
                    l,
                    "must be finite and greater than the level before: one level per table, soft to hard",
                ));
            }
        }
        for k in 1..tables.len() {
            Self::check_harder(&tables[k - 1], &tables[k], k)?;
        }
        Ok(DamperBand { tables, levels })
    }

    /// The band of tables given as rows `(velocity, force)`; an error about a row names it as
    /// `damper_tables[k].force[i]`.
    pub fn of_rows(rows: &[(Vec<f64>, Vec<f64>)], levels: Option<Vec<f64>>) -> Result<Self> {
        let tables = rows
            .iter()
            .enumerate()
            .map(|(k, (v, f))| {
                ElementTable::damper(v, f).map_err(|e| {
                    let table = TableKind::Damper.field();
                    e.renamed(|field| field.replacen(table, &format!("{}[{k}]", Self::FIELD), 1))
                })
            })
            .collect::<Result<Vec<_>>>()?;
        DamperBand::new(tables, levels)
    }

    /// Refuses `hard` (table `k`) where it gives less force than `soft` at some velocity.
    fn check_harder(soft: &ElementTable, hard: &ElementTable, k: usize) -> Result<()> {
        let mut knots: Vec<f64> = soft.rows().0.iter().chain(hard.rows().0).copied().collect();
        knots.sort_by(f64::total_cmp);
        knots.dedup();
        let n = Self::CHECKS_PER_INTERVAL;
        let between = knots
            .windows(2)
            .flat_map(|w| (1..=n).map(move |i| w[0] + (w[1] - w[0]) * i as f64 / (n + 1) as f64));
        let softer_at = |v: f64| (hard.force(v) - soft.force(v)) * v.signum() < 0.0;
        let (lo, hi) = (knots[0], knots[knots.len() - 1]);
        let beyond = [
            (hi, hard.slope(hi) < soft.slope(hi)),
            (lo, hard.slope(lo) < soft.slope(lo)),
        ];
        let inside = knots.iter().copied().chain(between).find(|&v| softer_at(v));
        let reason = match (inside, beyond.iter().find(|b| b.1)) {
            (Some(v), _) => format!(
                "gives {} N at velocity {} m/s, softer than the {} N of table {} before it",
                readable(hard.force(v)),
                readable(v),
                readable(soft.force(v)),
                k - 1
            ),
            (None, Some(&(v, _))) => format!(
                "continues beyond velocity {} m/s with the slope {} N s/m, less than the {} N s/m of table {} before it, so the curves cross beyond",
                readable(v),
                readable(hard.slope(v)),
                readable(soft.slope(v)),
                k - 1
            ),
            (None, None) => return Ok(()),
        };
        Err(QvmError::Inconsistent {
            field: format!("{}[{k}]", Self::FIELD),
            reason: format!(
                "{reason}: order the tables soft to hard, each at least as hard at every velocity"
            ),
        })
    }

    /// The tables, soft to hard.
    pub fn tables(&self) -> &[ElementTable] {
        &self.tables
    }

    /// Their command levels.
    pub fn levels(&self) -> &[f64] {
        &self.levels
    }

    /// The levels of `n` tables where none are given: `0, 1, ..., n-1`.
    fn default_levels(n: usize) -> Vec<f64> {
        (0..n).map(|k| k as f64).collect()
    }

    /// Refuses levels other than the default where nothing reads the command (`why`), naming
    /// [`DamperBand::LEVELS`].
    pub fn refuse_levels(&self, why: &str) -> Result<()> {
        if self.levels != Self::default_levels(self.tables.len()) {
            return Err(QvmError::Inconsistent {
                field: Self::LEVELS.into(),
                reason: format!("name the curves' commands; {why}: leave them out"),
            });
        }
        Ok(())
    }

    /// The forces on the body (`D = -F`) of the hardest and the softest curve at `rel`: the
    /// band's ends, as [`super::DamperRange::high`] and [`super::DamperRange::low`].
    #[inline]
    pub fn ends(&self, rel: f64) -> [f64; 2] {
        [self.high(rel), self.low(rel)]
    }

    /// The hardest curve's force on the body at `rel`: the band's high end alone.
    #[inline]
    pub fn high(&self, rel: f64) -> f64 {
        -self.tables[self.tables.len() - 1].force(rel)
    }

    /// The softest curve's force on the body at `rel`: the band's low end alone.
    #[inline]
    pub fn low(&self, rel: f64) -> f64 {
        -self.tables[0].force(rel)
    }

    /// The producible force on the body nearest `desired` at `rel`.
    #[inline]
    pub fn clip(&self, desired: f64, rel: f64) -> f64 {
        super::damper::clip_between(desired, self.ends(rel))
    }

    /// The damper's force (as the tables', `F = -D`) at the command `level` and `rel`: linear
    /// between the curves of the levels about it; `None` outside the levels' span.
    pub fn force_at(&self, level: f64, rel: f64) -> Option<f64> {
        let k = self.levels.windows(2).position(|w| level <= w[1])?;
        let (lo, hi) = (self.levels[k], self.levels[k + 1]);
        if level < lo {
            return None;
        }
        let (a, b) = (self.tables[k].force(rel), self.tables[k + 1].force(rel));
        Some(a + (b - a) * (level - lo) / (hi - lo))
    }

    /// The command producing the force on the body `device` at `rel`, as a fraction of the
    /// levels' span (0 the softest, 1 the hardest): linear between the two curves about the
    /// force, clamped to the band; 1 where the curves meet (at `v = 0`), as
    /// [`super::on_weight`] gives.
    pub fn command(&self, device: f64, rel: f64) -> f64 {
        self.command_within(device, rel, self.ends(rel))
    }

    /// [`DamperBand::command`] with the band's ends at `rel` known ([`DamperBand::ends`]): two
    /// tables need no other curve.
    #[inline]
    pub fn command_within(&self, device: f64, rel: f64, [high, low]: [f64; 2]) -> f64 {
        let n = self.tables.len();
        if n == 2 {
            return super::device::on_weight(device, high, low);
        }
        let f = -device;
        let (first, last) = (self.levels[0], self.levels[n - 1]);
        let s = rel.signum();
        let mut below = -low;
        if (f - below) * s <= 0.0 {
            return if below == -high { 1.0 } else { 0.0 };
        }
        for k in 1..n {
            let above = if k == n - 1 {
                -high
            } else {
                self.tables[k].force(rel)
            };
            if (f - above) * s <= 0.0 && above != below {
                let level = self.levels[k - 1]
                    + (self.levels[k] - self.levels[k - 1]) * (f - below) / (above - below);
                return ((level - first) / (last - first)).clamp(0.0, 1.0);
            }
            below = above;
        }
        1.0
    }
}
