//! The discrete part of a run (its modes and an actuator lag's force) and the signals derived
//! from the states with it.

use super::sample::{sample_on_road, Drive, Sample};
use super::spec::SimulationConfig;
use super::summary::{ActuatorReport, EffortMeter};
use crate::error::{QvmError, Result};
use crate::model::{Mode, State};
use crate::road::Road;

/// The discrete part of a run: its initial mode, every mode change, and the device-force state
/// of an actuator with lag at each sample.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeRecord {
    pub(super) start: Mode,
    pub(super) transitions: Vec<(f64, Mode)>,
    pub(super) lagged: Option<Vec<f64>>,
    /// An MR damper's command as its ON weight at each sample.
    pub(super) on_weight: Option<Vec<f64>>,
}

impl ModeRecord {
    /// The signals that follow from the states (all but the time and the four states), as
    /// positions in [`Sample::NAMES`], in the order of [`ModeRecord::derive_rows`].
    pub const DERIVED: [usize; 9] = [1, 4, 7, 8, 9, 10, 11, 12, 13];

    /// Hand the sample at each of `t` (with `states` as in [`StateRun::states`]) to `sink`, as
    /// the run with this record and `config` produced them; returns the device's effort.
    pub fn derive<F: FnMut(&Sample)>(
        &self,
        config: &SimulationConfig,
        t: &[f64],
        states: &[f64],
        mut sink: F,
    ) -> Result<ActuatorReport> {
        self.each_sample(config, t, states, |_, s| sink(s))
    }

    /// The signals of [`ModeRecord::DERIVED`] at each of `t` (with `states` as in
    /// [`StateRun::states`]) as rows of one block (`DERIVED.len()` rows of `t.len()`), and the
    /// device's effort: the values [`ModeRecord::derive`] gives, a signal to a row.
    pub fn derive_rows(
        &self,
        config: &SimulationConfig,
        t: &[f64],
        states: &[f64],
    ) -> Result<(Vec<f64>, ActuatorReport)> {
        let n = t.len();
        let mut block = vec![0.0; Self::DERIVED.len() * n];
        let effort = {
            // Row i of the block holds the signal at position DERIVED[i] of a sample's values.
            let mut rows = block.chunks_exact_mut(n.max(1));
            let mut rows: [&mut [f64]; ModeRecord::DERIVED.len()] =
                std::array::from_fn(|_| &mut rows.next().unwrap_or_default()[..n]);
            self.each_sample(config, t, states, |k, s| {
                let v = s.values();
                for (row, &i) in rows.iter_mut().zip(&Self::DERIVED) {
                    row[k] = v[i];
                }
            })?
        };
        Ok((block, effort))
    }

    /// The sample at each of `t`, with its index, to `f`; the road's heights are taken by
    /// [`Road::heights`] for pieces of times, so that a piece of road is found once for many.
    #[inline(always)]
    pub(super) fn each_sample(
        &self,
        config: &SimulationConfig,
        t: &[f64],
        states: &[f64],
        mut f: impl FnMut(usize, &Sample),
    ) -> Result<ActuatorReport> {
        const PIECE: usize = 64;
        self.check(t, states)?;
        let n = t.len();
        let config = config.clone().validated()?;
        let car = config.model()?;
        let mut effort = EffortMeter::default();
        let mut modes = self.modes();
        let (z_s, rest) = states.split_at(n);
        let (z_u, rest) = rest.split_at(n);
        let (v_s, v_u) = rest.split_at(n);
        let (t, v_u) = (&t[..n], &v_u[..n]);
        let mut heights = [0.0; PIECE];
        for (first, ts) in (0..n).step_by(PIECE).zip(t.chunks(PIECE)) {
            let heights = &mut heights[..ts.len()];
            car.road.heights(ts, heights);
            let last = first + ts.len();
            let (z_s, z_u, v_s, v_u) = (
                &z_s[first..last],
                &z_u[first..last],
                &v_s[first..last],
                &v_u[first..last],
            );
            for (i, (&tk, &road)) in ts.iter().zip(heights.iter()).enumerate() {
                let k = first + i;
                let x = State::new(z_s[i], z_u[i], v_s[i], v_u[i]);
                let drive = self.lagged.as_ref().map(|l| Drive {
                    force: l[k],
                    on: self.on_weight.as_ref().map(|w| w[k]),
                });
                let s = sample_on_road(&car, tk, road, &x, modes.at(tk), drive);
                effort.add(&s);
                f(k, &s);
            }
        }
        Ok(effort.finish())
    }

    /// `states` must hold the four rows of the times `t`, and a lag record their length.
    pub(super) fn check(&self, t: &[f64], states: &[f64]) -> Result<()> {
        let n = t.len();
        if states.len() != 4 * n {
            return Err(QvmError::Inconsistent {
                field: "states".into(),
                reason: format!(
                    "{} values for {n} times; give the four state rows of the run",
                    states.len()
                ),
            });
        }
        let other_length = |c: &Option<Vec<f64>>| c.as_ref().is_some_and(|l| l.len() != n);
        if other_length(&self.lagged) || other_length(&self.on_weight) {
            return Err(QvmError::Inconsistent {
                field: "t".into(),
                reason: format!("{n} times for a run of another length; give the run's own"),
            });
        }
        Ok(())
    }

    /// The mode at increasing times.
    pub(super) fn modes(&self) -> Modes<'_> {
        Modes {
            mode: self.start,
            next: 0,
            transitions: &self.transitions,
        }
    }
}

/// The mode of a run at increasing times: a sample at a mode change belongs to the mode that
/// begins there (the solver emits it after it switches).
pub(super) struct Modes<'r> {
    pub(super) mode: Mode,
    pub(super) next: usize,
    pub(super) transitions: &'r [(f64, Mode)],
}

impl Modes<'_> {
    #[inline(always)]
    pub(super) fn at(&mut self, t: f64) -> Mode {
        while let Some(&(tc, to)) = self.transitions.get(self.next) {
            if tc > t {
                break;
            }
            self.mode = to;
            self.next += 1;
        }
        self.mode
    }
}
