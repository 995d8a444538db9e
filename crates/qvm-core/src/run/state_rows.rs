//! The output grid's times and state rows, filled in place by the solver.

use crate::model::Mode;
use crate::ode::{self};

/// The output grid's times and state rows, filled in place (see [`simulate_states`]).
pub(super) struct Rows<'a> {
    pub(super) all: RowSlices<'a>,
    /// Rows filled so far.
    pub(super) len: usize,
}

/// Time and state rows of one common length.
pub(super) struct RowSlices<'r> {
    pub(super) t: &'r mut [f64],
    pub(super) z_s: &'r mut [f64],
    pub(super) z_u: &'r mut [f64],
    pub(super) v_s: &'r mut [f64],
    pub(super) v_u: &'r mut [f64],
    /// The lag's force state (five states), or the MR damper's force (six).
    pub(super) lagged: Option<&'r mut [f64]>,
    /// The MR damper's ON weight (six states).
    pub(super) on_weight: Option<&'r mut [f64]>,
}

impl RowSlices<'_> {
    /// Store the point `(t, y)` in row `j`.
    #[inline(always)]
    pub(super) fn put<const N: usize>(&mut self, j: usize, t: f64, y: &nalgebra::SVector<f64, N>) {
        (
            self.t[j],
            self.z_s[j],
            self.z_u[j],
            self.v_s[j],
            self.v_u[j],
        ) = (t, y[0], y[1], y[2], y[3]);
        if N >= 5 {
            if let Some(col) = self.lagged.as_mut() {
                col[j] = y[4];
            }
        }
        if N == 6 {
            if let Some(col) = self.on_weight.as_mut() {
                col[j] = y[5];
            }
        }
    }
}

impl Rows<'_> {
    /// The free part of each row as local slices of one common length: a loop then stores
    /// without reloading the rows or checking their bounds.
    #[inline(always)]
    pub(super) fn free(&mut self) -> RowSlices<'_> {
        let (start, all) = (self.len, &mut self.all);
        let t = &mut all.t[start..];
        let end = start + t.len();
        RowSlices {
            t,
            z_s: &mut all.z_s[start..end],
            z_u: &mut all.z_u[start..end],
            v_s: &mut all.v_s[start..end],
            v_u: &mut all.v_u[start..end],
            lagged: all.lagged.as_deref_mut().map(|l| &mut l[start..end]),
            on_weight: all.on_weight.as_deref_mut().map(|l| &mut l[start..end]),
        }
    }
}

impl<const N: usize> ode::Output<N, Mode> for Rows<'_> {
    fn sample(&mut self, t: f64, y: &nalgebra::SVector<f64, N>, _mode: Mode) -> bool {
        let mut rows = self.free();
        if rows.t.is_empty() {
            return false;
        }
        rows.put(0, t, y);
        self.len += 1;
        true
    }

    #[inline(always)]
    fn step_samples(
        &mut self,
        times: &mut ode::GridTimes<'_>,
        dense: &ode::Interpolant<'_, N>,
        _mode: Mode,
    ) -> Option<f64> {
        if times.is_empty() {
            // (Short steps hold no sample; their coefficients need not be computed.)
            return None;
        }
        let mut rows = self.free();
        let free = rows.t.len();
        let (set, declined) = times.fill(dense, free, |j, t, y| rows.put(j, t, y));
        self.len += set;
        declined
    }
}
