//! Where the samples go: the output grid and the sinks that take its samples.

use super::dense::Interpolant;
use nalgebra::SVector;

/// The output callback of [`solve`]: `(t, y, mode) -> keep going`.
pub type Sink<'a, const N: usize, M> = dyn FnMut(f64, &SVector<f64, N>, M) -> bool + 'a;

/// Where [`solve_to`] puts its output samples. A sink that stores whole runs overrides
/// [`Output::step_samples`] to take the samples of a step in one tight loop.
pub trait Output<const N: usize, M: Copy> {
    /// One sample; `false` stops the run.
    fn sample(&mut self, t: f64, y: &SVector<f64, N>, mode: M) -> bool;

    /// The grid samples `times` that fall inside one step, in order, from the step's
    /// interpolant; returns the time of the sample at which the run is to stop, if any.
    fn step_samples(
        &mut self,
        times: &mut GridTimes<'_>,
        dense: &Interpolant<'_, N>,
        mode: M,
    ) -> Option<f64> {
        times.find(|&t| !self.sample(t, &dense.at(t), mode))
    }
}

/// A [`Sink`] callback as an [`Output`].
pub(super) struct Callback<'a, 'b, const N: usize, M>(pub(super) &'a mut Sink<'b, N, M>);

impl<const N: usize, M: Copy> Output<N, M> for Callback<'_, '_, N, M> {
    #[inline]
    fn sample(&mut self, t: f64, y: &SVector<f64, N>, mode: M) -> bool {
        (self.0)(t, y, mode)
    }
}

/// The output times of one step: the grid points not after the step's end, taken in order.
pub struct GridTimes<'g> {
    pub(super) grid: &'g mut OutputGrid,
    pub(super) until: f64,
}

impl Iterator for GridTimes<'_> {
    type Item = f64;
    #[inline]
    fn next(&mut self) -> Option<f64> {
        self.grid.take_until(self.until)
    }
}

impl GridTimes<'_> {
    /// Whether no time remains.
    #[inline]
    pub fn is_empty(&self) -> bool {
        let g = &self.grid;
        !(g.next < g.count && g.time(g.next) <= self.until)
    }

    /// Sets the samples of the remaining times, at most `limit` of them, through `f(j, t, y)`
    /// (`j` counts them from 0) from the step's interpolant, exact at the step's end; returns
    /// how many it set, and the first time the limit left out (taken, like the others), if
    /// any.
    /// Before the end time grid times are monotone and unclamped, so the loop tests only
    /// `t <= until` (docs/performance.md says why the loop is shaped so).
    #[inline(always)]
    pub fn fill<const N: usize>(
        &mut self,
        dense: &Interpolant<'_, N>,
        limit: usize,
        mut f: impl FnMut(usize, f64, &SVector<f64, N>),
    ) -> (usize, Option<f64>) {
        let grid = *self.grid;
        let until = self.until;
        let dense = dense.evaluator();
        let room = grid.count - grid.next;
        let most = room.min(limit);
        let mut j = 0;
        // Before the end time no time is clamped, and no index beyond the grid passes.
        if most == room && until < grid.t_end && until < grid.unclamped(grid.count) {
            loop {
                let t = grid.unclamped(grid.next + j);
                if t > until {
                    break;
                }
                f(j, t, &dense.at(t));
                j += 1;
            }
        } else {
            while j < most {
                let t = grid.time(grid.next + j);
                if t > until {
                    break;
                }
                f(j, t, &dense.at(t));
                j += 1;
            }
        }
        self.grid.next += j;
        (j, self.grid.take_until(until))
    }
}

/// The output grid `t0, t0 + dt, ...` up to and including `t_end`.
///
/// A `dt` written as a short decimal `m / 10^e` gives the times `t0 + (k m) / 10^e`: the
/// double nearest the exact grid point, so that 9 steps of 0.001 print as `0.009`.
#[derive(Debug, Clone, Copy)]
pub(super) struct OutputGrid {
    t0: f64,
    /// `dt = units / scale`, with `scale` a power of ten (or 1 when `dt` has no short form).
    units: f64,
    scale: f64,
    pub(super) t_end: f64,
    pub(super) next: usize,
    pub(super) count: usize,
}

impl OutputGrid {
    pub(super) fn new(t0: f64, t_end: f64, dt: f64) -> Self {
        let span = (t_end - t0) / dt;
        let mut count = (span + 1e-9).floor() as usize + 1;
        if t0 + (count - 1) as f64 * dt < t_end - 1e-9 * dt {
            count += 1;
        }
        let (units, scale) = decimal_step(dt);
        OutputGrid {
            t0,
            units,
            scale,
            t_end,
            next: 0,
            count,
        }
    }
    /// `t0 + k dt`, not clamped at the end time (monotone in `k`).
    #[inline]
    fn unclamped(&self, k: usize) -> f64 {
        // (k <= count fits an i64, whose conversion is one instruction.)
        self.t0 + k as i64 as f64 * self.units / self.scale
    }
    #[inline]
    fn time(&self, k: usize) -> f64 {
        let tk = self.unclamped(k);
        if tk > self.t_end {
            self.t_end
        } else {
            tk
        }
    }
    /// The next sample time not after `t`, if any remains.
    pub(super) fn take_until(&mut self, t: f64) -> Option<f64> {
        if self.next < self.count {
            let tk = self.time(self.next);
            if tk <= t {
                self.next += 1;
                return Some(tk);
            }
        }
        None
    }
}

/// `dt` as `(m, 10^e)` with `m / 10^e == dt` for the smallest `e <= 15`, or `(dt, 1)`.
fn decimal_step(dt: f64) -> (f64, f64) {
    let mut scale = 1.0;
    for _ in 0..=15 {
        let units = (dt * scale).round();
        if units > 0.0 && units < 2f64.powi(53) && units / scale == dt {
            return (units, scale);
        }
        scale *= 10.0;
    }
    (dt, 1.0)
}

/// Number of samples on the grid `t0, t0 + dt, ..., t_end` that [`solve`] emits.
///
/// ```
/// assert_eq!(qvm_core::ode::output_len(0.0, 4.0, 0.001), 4001);
/// assert_eq!(qvm_core::ode::output_len(0.0, 1.0, 0.3), 5);
/// ```
pub fn output_len(t0: f64, t_end: f64, dt: f64) -> usize {
    OutputGrid::new(t0, t_end, dt).count
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::dense::Interpolant;
    use nalgebra::SVector;

    #[test]
    fn decimal_grids_give_the_double_nearest_each_exact_time() {
        // The exact time k m 10^-e, parsed from its decimal text, is the correctly rounded one.
        for (dt, m, e) in [
            (0.001, 1u64, 3),
            (0.002, 2, 3),
            (0.05, 5, 2),
            (0.0125, 125, 4),
        ] {
            let grid = OutputGrid::new(0.0, 20.0, dt);
            for k in 0..grid.count {
                let exact: f64 = format!("{}e-{e}", k as u64 * m).parse().unwrap();
                assert_eq!(grid.time(k), exact, "dt {dt}, k {k}");
            }
        }
        assert_eq!(
            OutputGrid::new(0.0, 4.0, 0.001).time(9).to_string(),
            "0.009"
        );
        // A step with no short decimal form keeps t0 + k dt.
        let third = OutputGrid::new(0.5, 2.0, 1.0 / 3.0);
        assert_eq!(third.time(4), 0.5 + 4.0 * (1.0 / 3.0));
        assert_eq!((third.count, third.time(5)), (6, 2.0));
    }

    #[test]
    fn fill_sets_the_samples_the_iterator_gives() {
        // Steps of uneven length across grids whose last point is on the grid or clamped at
        // the end time (0.95 on a 0.1 grid), landing on grid points and on the end time, with
        // and without enough room for the step's samples.
        let k: [SVector<f64, 2>; 7] =
            std::array::from_fn(|j| SVector::from([0.3 * j as f64 - 1.0, 0.5 - 0.2 * j as f64]));
        for (t_end, dt) in [(1.0, 0.1), (0.95, 0.1), (0.3, 0.001)] {
            for limit in [usize::MAX, 3, 1, 0] {
                let mut ours = OutputGrid::new(0.0, t_end, dt);
                let mut reference = ours;
                let (mut t, mut y) = (0.0, SVector::from([0.25, -1.5]));
                let mut i = 0;
                while t < t_end {
                    let h = [0.07, 0.13, 0.3 - t, 0.021][i % 4].max(1e-3);
                    i += 1;
                    let t_new = (t + h).min(t_end);
                    let y_new = y + k[0] * (t_new - t);
                    let step = Interpolant {
                        t_old: t,
                        h: t_new - t,
                        t_new,
                        y_old: y,
                        y_new,
                        k: &k,
                        dense: std::cell::OnceCell::new(),
                    };
                    let mut got = Vec::new();
                    let (set, left_out) = GridTimes {
                        grid: &mut ours,
                        until: t_new,
                    }
                    .fill(&step, limit, |j, t, y| got.push((j, t, *y)));
                    let mut times = GridTimes {
                        grid: &mut reference,
                        until: t_new,
                    };
                    let want: Vec<_> = times
                        .by_ref()
                        .take(limit)
                        .enumerate()
                        .map(|(j, t)| (j, t, step.at(t)))
                        .collect();
                    let want_left_out = times.next();
                    assert_eq!(
                        got, want,
                        "t_end {t_end}, dt {dt}, limit {limit}, step to {t_new}"
                    );
                    assert_eq!((set, left_out), (want.len(), want_left_out));
                    assert_eq!(ours.next, reference.next);
                    (t, y) = (t_new, y_new);
                }
                if limit == usize::MAX {
                    assert_eq!(ours.next, ours.count, "every point was set");
                }
            }
        }
    }
}
