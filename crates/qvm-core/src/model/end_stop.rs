//! End stops: a bump (compression) and a rebound stop that engage after a free gap of travel
//! and push back progressively (a polynomial, or a measured table), with optional damping;
//! engagement and release are guards.

use super::pchip::{Pchip, PchipError};
use crate::error::{readable, require_non_negative, QvmError, Result};
use std::sync::Arc;

/// One stop: free for `gap` of travel, then the push `k1 e + k3 e³ + c ė` on the penetration
/// `e`, or its measured table's force at `e` plus `c ė` (never a pull: where the damping would
/// pull on release, the push is 0).
///
/// ```
/// use qvm_core::model::EndStop;
/// let s = EndStop { gap: 0.05, k1: 1e5, k3: 0.0, damping: 500.0, table: None };
/// assert_eq!(s.push(0.01, 0.0), 1000.0);
/// assert_eq!(s.push(0.01, -10.0), 0.0); // damping never pulls
/// let t = EndStop::named("bump_stop", &[("gap", 0.05)]).unwrap()
///     .with_table("bump_stop", &[0.0, 0.01, 0.02], &[0.0, 500.0, 2000.0]).unwrap();
/// assert_eq!(t.push(0.01, 0.0), 500.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct EndStop {
    /// The free travel before the stop engages, m.
    pub gap: f64,
    /// The push's linear rate, N/m.
    pub k1: f64,
    /// The push's cubic rate, N/m³.
    pub k3: f64,
    /// The damping while engaged, N s/m.
    pub damping: f64,
    /// The elastic push measured against the penetration, in place of `k1` and `k3`: a
    /// monotone cubic through its rows from `(0, 0)` ([`Pchip`]), linear beyond them.
    pub table: Option<Arc<Pchip>>,
}

impl EndStop {
    /// The stop's values by name, in the order a list gives them: `gap` and `k1` required,
    /// `k3` and `damping` 0 where not given.
    pub const NAMES: [&'static str; 4] = ["gap", "k1", "k3", "damping"];

    /// The columns of a stop's table: the penetration beyond the gap, m, and the push, N.
    pub const TABLE_COLUMNS: [&'static str; 2] = ["penetration_m", "force_N"];

    /// The stop `field` (`bump_stop`) from its values by name ([`EndStop::NAMES`]), unchecked:
    /// [`EndStop::validated`] checks it, or [`EndStop::with_table`] with its push's table.
    ///
    /// ```
    /// use qvm_core::model::EndStop;
    /// let s = EndStop::named("bump_stop", &[("gap", 0.06), ("k1", 2e5)]).unwrap();
    /// assert_eq!((s.k3, s.damping), (0.0, 0.0));
    /// let bare = EndStop::named("bump_stop", &[("gap", 0.06)]).unwrap();
    /// assert!(bare.validated("bump_stop").unwrap_err().to_string().contains("k1"));
    /// ```
    pub fn named(field: &str, values: &[(&str, f64)]) -> Result<Self> {
        let mut v = [None; 4];
        for &(name, x) in values {
            let i = Self::NAMES.iter().position(|n| *n == name).ok_or_else(|| {
                QvmError::UnknownName {
                    kind: format!("{field} value"),
                    name: name.into(),
                    expected: Self::NAMES.join(", "),
                }
            })?;
            if v[i].replace(x).is_some() {
                return Err(QvmError::Inconsistent {
                    field: format!("{field}.{name}"),
                    reason: "is given twice".into(),
                });
            }
        }
        let required = |i: usize| {
            v[i].ok_or_else(|| QvmError::Inconsistent {
                field: format!("{field}.{}", Self::NAMES[i]),
                reason: format!(
                    "is required: a stop is GAP[,K1[,K3[,DAMPING]]] ({})",
                    Self::NAMES.join(", ")
                ),
            })
        };
        Ok(EndStop {
            gap: required(0)?,
            k1: v[1].unwrap_or(0.0),
            k3: v[2].unwrap_or(0.0),
            damping: v[3].unwrap_or(0.0),
            table: None,
        })
    }

    /// This stop with its elastic push from the table `penetration` (m, from 0) against `force`
    /// (N, from 0, never falling, still rising at its end), in place of `k1` and `k3`; an error
    /// names the row as `field.force_N[k]`.
    pub fn with_table(self, field: &str, penetration: &[f64], force: &[f64]) -> Result<Self> {
        let curve = Pchip::new(penetration, force).map_err(|e| match e {
            PchipError::Shape(reason) => QvmError::Inconsistent {
                field: format!("{field}.table"),
                reason,
            },
            PchipError::Abscissa(k, reason) => QvmError::invalid(
                &format!("{field}.{}[{k}]", Self::TABLE_COLUMNS[0]),
                penetration[k],
                reason,
            ),
            PchipError::Ordinate(k) => QvmError::invalid(
                &format!("{field}.{}[{k}]", Self::TABLE_COLUMNS[1]),
                force[k],
                "must be finite",
            ),
        })?;
        if penetration[0] != 0.0 || force[0] != 0.0 {
            return Err(QvmError::Inconsistent {
                field: format!("{field}.table"),
                reason: format!(
                    "starts at penetration {} m, force {} N; a stop's push starts at engagement: make the first row 0, 0",
                    readable(penetration[0]),
                    readable(force[0])
                ),
            });
        }
        if let Some(k) = (1..force.len()).find(|&k| force[k] < force[k - 1]) {
            return Err(QvmError::invalid(
                &format!("{field}.{}[{k}]", Self::TABLE_COLUMNS[1]),
                force[k],
                &format!(
                    "is less than the previous row's {} N: a stop's push must not fall as it is compressed",
                    readable(force[k - 1])
                ),
            ));
        }
        let last = penetration[penetration.len() - 1];
        if curve.slope(last) <= 0.0 {
            return Err(QvmError::Inconsistent {
                field: format!("{field}.table"),
                reason: format!(
                    "continues beyond its last row ({} m) with the slope 0 (the monotone cubic's end slope), so the stop would not stop the travel there: add a row further in, or let the last rows rise as steeply as those before",
                    readable(last)
                ),
            });
        }
        EndStop {
            table: Some(Arc::new(curve)),
            ..self
        }
        .validated(field)
    }

    /// The stop `field` from its values in the order of [`EndStop::NAMES`] (one to four: the
    /// gap alone where a table gives the push).
    pub fn listed(field: &str, values: &[f64]) -> Result<Self> {
        if !(1..=4).contains(&values.len()) {
            return Err(QvmError::Inconsistent {
                field: field.into(),
                reason: format!(
                    "takes 1 to 4 values GAP[,K1[,K3[,DAMPING]]], got {}",
                    values.len()
                ),
            });
        }
        let named: Vec<(&str, f64)> = Self::NAMES
            .iter()
            .copied()
            .zip(values.iter().copied())
            .collect();
        Self::named(field, &named)
    }

    /// The push at penetration `e >= 0` closing at the rate `rate`, N.
    #[inline]
    pub fn push(&self, e: f64, rate: f64) -> f64 {
        let elastic = match &self.table {
            None => self.k1 * e + self.k3 * e * e * e,
            Some(t) => t.value(e),
        };
        (elastic + self.damping * rate).max(0.0)
    }

    /// The elastic energy stored at penetration `e`, J.
    pub fn energy(&self, e: f64) -> f64 {
        match &self.table {
            None => 0.5 * self.k1 * e * e + 0.25 * self.k3 * e.powi(4),
            Some(t) => t.integral(e),
        }
    }

    /// Check every field, named `field.gap`, ...
    pub fn validated(self, field: &str) -> Result<Self> {
        require_non_negative(&format!("{field}.gap"), self.gap)?;
        require_non_negative(&format!("{field}.k1"), self.k1)?;
        require_non_negative(&format!("{field}.k3"), self.k3)?;
        require_non_negative(&format!("{field}.damping"), self.damping)?;
        if self.table.is_some() {
            if let Some((name, v)) = [("k1", self.k1), ("k3", self.k3)]
                .into_iter()
                .find(|p| p.1 != 0.0)
            {
                return Err(QvmError::invalid(
                    &format!("{field}.{name}"),
                    v,
                    "is a polynomial push's rate, and the stop's table gives its push: leave k1 and k3 out",
                ));
            }
            return Ok(self);
        }
        if self.k1 == 0.0 && self.k3 == 0.0 {
            return Err(QvmError::Inconsistent {
                field: format!("{field}.k1"),
                reason: "and k3 are both 0 or not given: a stop needs a rate that stops the travel (k1, k3), or a table of its push (penetration_m, force_N)".into(),
            });
        }
        Ok(self)
    }
}

/// Which stop is engaged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StopContact {
    /// Neither: the travel lies between the gaps.
    #[default]
    Free,
    /// The bump stop (compression, travel below `-gap`).
    Bump,
    /// The rebound stop (extension, travel above `gap`).
    Rebound,
}

/// The stops fitted (none by default).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EndStops {
    /// The bump (compression) stop.
    pub bump: Option<EndStop>,
    /// The rebound stop.
    pub rebound: Option<EndStop>,
}

impl EndStops {
    /// The field of each stop in every front end.
    pub const FIELDS: [&'static str; 2] = ["bump_stop", "rebound_stop"];

    /// Whether any stop is fitted.
    #[inline(always)]
    pub fn any(&self) -> bool {
        self.bump.is_some() || self.rebound.is_some()
    }

    /// Refuses stops in a linearisation: they act beyond their gaps, where the linear model
    /// about equilibrium does not hold.
    pub fn refuse_in_linearisation(&self) -> Result<()> {
        match (&self.bump, &self.rebound) {
            (None, None) => Ok(()),
            (b, _) => Err(QvmError::Inconsistent {
                field: if b.is_some() { "bump_stop" } else { "rebound_stop" }.into(),
                reason: "acts beyond its gap, where the linearisation about equilibrium does not hold; leave the stops out (the linear model is the one inside the gaps)".into(),
            }),
        }
    }

    /// Check each stop.
    pub fn validated(self) -> Result<Self> {
        if let Some(s) = &self.bump {
            s.clone().validated("bump_stop")?;
        }
        if let Some(s) = &self.rebound {
            s.clone().validated("rebound_stop")?;
        }
        Ok(self)
    }

    /// The force of the stop engaged in `contact`, positive as the spring's `F_s`, at travel
    /// `d = z_s - z_u` and its rate `v` (out of line, as the path of a run without stops).
    #[inline(never)]
    pub fn force(&self, contact: StopContact, d: f64, v: f64) -> f64 {
        match (contact, &self.bump, &self.rebound) {
            (StopContact::Bump, Some(s), _) => -s.push(-d - s.gap, -v),
            (StopContact::Rebound, _, Some(s)) => s.push(d - s.gap, v),
            _ => 0.0,
        }
    }

    /// The guard of `contact` at travel `d`, positive while it holds: free, the distance to the
    /// nearer stop; engaged, the penetration. `None` without stops.
    #[inline]
    pub fn guard(&self, contact: StopContact, d: f64) -> Option<f64> {
        match contact {
            StopContact::Free => {
                let bump = self.bump.as_ref().map(|s| s.gap + d);
                let rebound = self.rebound.as_ref().map(|s| s.gap - d);
                match (bump, rebound) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                }
            }
            StopContact::Bump => self.bump.as_ref().map(|s| -d - s.gap),
            StopContact::Rebound => self.rebound.as_ref().map(|s| d - s.gap),
        }
    }

    /// The contact after the guard of `contact` crossed at travel `d`.
    pub fn after_crossing(&self, contact: StopContact, d: f64) -> StopContact {
        match contact {
            StopContact::Free if d < 0.0 => StopContact::Bump,
            StopContact::Free => StopContact::Rebound,
            StopContact::Bump | StopContact::Rebound => StopContact::Free,
        }
    }

    /// The penetrations `[bump, rebound]` at travel `d` (0 where a stop is free or absent).
    pub fn penetrations(&self, d: f64) -> [f64; 2] {
        [
            self.bump.as_ref().map_or(0.0, |s| (-d - s.gap).max(0.0)),
            self.rebound.as_ref().map_or(0.0, |s| (d - s.gap).max(0.0)),
        ]
    }

    /// The power `[bump, rebound]` the suspension delivers into each stop at travel `d` and
    /// rate `v`, W: the push times the penetration's rate, where the stop is engaged.
    pub fn powers(&self, d: f64, v: f64) -> [f64; 2] {
        let [b, r] = self.penetrations(d);
        [
            self.bump
                .as_ref()
                .filter(|_| b > 0.0)
                .map_or(0.0, |s| s.push(b, -v) * -v),
            self.rebound
                .as_ref()
                .filter(|_| r > 0.0)
                .map_or(0.0, |s| s.push(r, v) * v),
        ]
    }

    /// The contact at travel `d`.
    pub fn initial(&self, d: f64) -> StopContact {
        match (&self.bump, &self.rebound) {
            (Some(s), _) if -d > s.gap => StopContact::Bump,
            (_, Some(s)) if d > s.gap => StopContact::Rebound,
            _ => StopContact::Free,
        }
    }
}
