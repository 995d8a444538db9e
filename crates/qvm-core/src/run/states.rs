//! A run kept as its times and states with its mode record, and the signals derived from them.

use super::execute::solve_run;
use super::modes::ModeRecord;
use super::range::RangeWatch;
use super::sample::Sample;
use super::spec::SimulationConfig;
use super::state_rows::{RowSlices, Rows};
use super::summary::{ActuatorReport, RunSummary};
use crate::error::{QvmError, Result};
use crate::ode::{self};

/// The largest `|v|`, 0 for none (four running maxima, so that the fold does not wait on each
/// comparison). A NaN is passed over, as `f64::max` would; the comparison form lets each
/// maximum be one instruction.
pub(super) fn peak_abs(v: &[f64]) -> f64 {
    #[inline(always)]
    fn keep_larger(m: f64, x: f64) -> f64 {
        let x = x.abs();
        if x > m {
            x
        } else {
            m
        }
    }
    let mut acc = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for (a, x) in acc.iter_mut().zip(c) {
            *a = keep_larger(*a, *x);
        }
    }
    let m = acc[0].max(acc[1]).max(acc[2].max(acc[3]));
    rest.iter().fold(m, |m, x| keep_larger(m, *x))
}

/// A run kept as its output times and states, with the record of its modes: everything the
/// other signals of [`Sample`] follow from. It is the cheapest complete result (the front ends
/// hand the states over at once and derive the rest when asked); [`StateRun::derive`] gives
/// exactly the samples [`simulate`] would.
#[derive(Debug, Clone, PartialEq)]
pub struct StateRun {
    /// Output times, s.
    pub t: Vec<f64>,
    /// `z_s, z_u, ż_s, ż_u` as four rows of `t.len()` values (row-major `(4, n)`).
    pub states: Vec<f64>,
    /// Statistics and status (`actuator` is `None` until derived).
    pub summary: RunSummary,
    /// What the states do not tell: the modes and an actuator lag's force state.
    pub record: ModeRecord,
}

/// Largest output grid [`simulate_states`] allocates at once (2^24 samples: 0.7 GB of times and
/// states, 1.9 GB with the derived signals).
pub(super) const MAX_STATE_SAMPLES: usize = 1 << 24;

/// The number of samples a run of `config` keeps, refused beyond [`MAX_STATE_SAMPLES`] before
/// anything is allocated.
pub(super) fn kept_samples(config: &SimulationConfig) -> Result<usize> {
    let n = ode::output_len(0.0, config.t_end, config.dt_out);
    if n > MAX_STATE_SAMPLES {
        return Err(QvmError::invalid(
            "dt_out",
            config.dt_out,
            &format!(
                "gives {n} output samples, more than the {MAX_STATE_SAMPLES} a run keeps in \
                 memory; use a larger dt_out or a shorter t_end (or stream the run)"
            ),
        ));
    }
    Ok(n)
}

/// Run `config` and keep the states on the output grid (see [`StateRun`]).
///
/// ```
/// use qvm_core::{simulate, simulate_states, SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::SemiActive, ..Default::default() };
/// let run = simulate_states(&cfg).unwrap();
/// assert_eq!(run.states.len(), 4 * run.t.len());
/// let (samples, effort) = run.derive(&cfg).unwrap();
/// assert_eq!(samples, simulate(&cfg).unwrap().samples);
/// assert!(effort.dissipated > 0.0);
/// ```
pub fn simulate_states(config: &SimulationConfig) -> Result<StateRun> {
    let config = config.clone().validated()?;
    let n = kept_samples(&config)?;
    let car = config.model()?;
    let mut t = vec![0.0; n];
    let mut states = vec![0.0; 4 * n];
    let mr = config.hardware.mr_damper.is_some();
    let lag = config.actuator.lag > 0.0 && config.system.uses_gains() || mr;
    let mut lagged = lag.then(|| vec![0.0; n]);
    let mut on_weight = mr.then(|| vec![0.0; n]);
    let (summary, record, len) = {
        let (z_s, rest) = states.split_at_mut(n);
        let (z_u, rest) = rest.split_at_mut(n);
        let (v_s, v_u) = rest.split_at_mut(n);
        let mut rows = Rows {
            all: RowSlices {
                t: &mut t,
                z_s,
                z_u,
                v_s,
                v_u,
                lagged: lagged.as_deref_mut(),
                on_weight: on_weight.as_deref_mut(),
            },
            len: 0,
        };
        let (summary, record) = solve_run(&config, &car, &mut rows)?;
        (summary, record, rows.len)
    };
    t.truncate(len);
    for col in [lagged.as_mut(), on_weight.as_mut()].into_iter().flatten() {
        col.truncate(len);
    }
    if len < n {
        // A failed run: close the rows up.
        for i in 1..4 {
            states.copy_within(i * n..i * n + len, i * len);
        }
        states.truncate(4 * len);
    }
    let peak = peak_abs(&states[..len]);
    let stops = &config.hardware.stops;
    let mut stop_meter = super::summary::StopMeter::new(stops);
    for (k, &tk) in t.iter().enumerate().filter(|_| stops.any()) {
        let (z_s, z_u) = (states[k], states[len + k]);
        let (v_s, v_u) = (states[2 * len + k], states[3 * len + k]);
        stop_meter.add(tk, z_s - z_u, v_s - v_u);
    }
    let mut watch = RangeWatch::new(&config);
    if watch.is_active() {
        let z_u = &states[len..2 * len];
        for (&t, &z) in t.iter().zip(z_u) {
            watch.check(t, z - crate::road::Road::height(&config.road, t));
            if !watch.is_active() {
                break;
            }
        }
    }
    Ok(StateRun {
        t,
        states,
        summary: RunSummary {
            peak_body_displacement: peak,
            range_exit: watch.exit,
            stops: summary.stops.with_samples(&stop_meter),
            ..summary
        },
        record: ModeRecord {
            lagged,
            on_weight,
            ..record
        },
    })
}

impl StateRun {
    /// Every sample and the device's effort, derived from the states for `config` (the
    /// configuration of the run).
    pub fn derive(&self, config: &SimulationConfig) -> Result<(Vec<Sample>, ActuatorReport)> {
        let mut samples = Vec::with_capacity(self.t.len());
        let effort = self
            .record
            .derive(config, &self.t, &self.states, |s| samples.push(*s))?;
        Ok((samples, effort))
    }
}

#[cfg(test)]
mod tests {
    use super::peak_abs;

    #[test]
    fn peak_abs_is_the_largest_magnitude_and_passes_over_nan() {
        assert_eq!(peak_abs(&[]), 0.0);
        // Every length up to three chunks and a remainder, with the peak at every position.
        for len in 1..=13 {
            for at in 0..len {
                let mut v: Vec<f64> = (0..len)
                    .map(|i| 0.25 * (i as f64 + 1.0) * (-1f64).powi(i as i32))
                    .collect();
                v[at] = -7.5;
                let expected = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert_eq!(expected, 7.5);
                assert_eq!(peak_abs(&v), expected, "len {len}, peak at {at}");
                v[(at + 1) % len] = f64::NAN;
                let expected = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert_eq!(
                    peak_abs(&v),
                    expected,
                    "len {len}, peak at {at}, with a NaN"
                );
            }
        }
    }
}
