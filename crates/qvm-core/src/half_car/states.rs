//! A half-car run kept as its output times and states with the record of its modes: what all
//! its samples follow from, as a quarter car's [`crate::StateRun`] is. The front ends take the
//! states at once and derive the samples when they are asked for.

use super::config::HalfCarConfig;
use super::model::{HalfCar, HalfMode, HalfState};
use super::run::{summarise, with_model, HalfCarRun, HalfCarSummary, MAX_HALF_CAR_SAMPLES};
use super::sample::sample_of;
use super::vehicle::Axle;
use crate::error::{QvmError, Result};
use crate::ode::{self, SolverReport};
use crate::run::RangeExit;

/// What a half-car run's states do not tell: its modes (the start and every change), its
/// solver report and the wheels' static loads.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarRecord {
    report: SolverReport<8, HalfMode>,
    start: HalfMode,
    loads: [f64; 2],
    range_exit: Option<RangeExit>,
}

/// A half-car run as its times, its states (one row of 8 per time:
/// `[z_bf, z_br, z_uf, z_ur, ż_bf, ż_br, ż_uf, ż_ur]`, the body at each axle) and its record.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarStates {
    /// Output times, s.
    pub t: Vec<f64>,
    /// The states, row-major `(n, 8)`.
    pub states: Vec<f64>,
    /// The modes and what the solver reports.
    pub record: HalfCarRecord,
}

/// Run `config` and keep its states on the output grid (at most [`MAX_HALF_CAR_SAMPLES`],
/// refused before anything is allocated).
///
/// ```
/// use qvm_core::half_car::{simulate_half_car, simulate_half_car_states, HalfCarConfig};
/// let cfg = HalfCarConfig::default();
/// let run = simulate_half_car_states(&cfg).unwrap();
/// assert_eq!(run.states.len(), 8 * run.t.len());
/// let derived = run.record.derive(&cfg, &run.t, &run.states).unwrap();
/// assert_eq!(derived, simulate_half_car(&cfg).unwrap());
/// ```
pub fn simulate_half_car_states(config: &HalfCarConfig) -> Result<HalfCarStates> {
    let config = config.clone().validated()?;
    let n = ode::output_len(0.0, config.end()?, config.dt_out);
    if n > MAX_HALF_CAR_SAMPLES {
        return Err(QvmError::invalid(
            "dt_out",
            config.dt_out,
            &format!(
                "gives {n} output samples, more than the {MAX_HALF_CAR_SAMPLES} a half-car run keeps in memory; use a larger dt_out or a shorter t_end"
            ),
        ));
    }
    // The range each tire's law stiffens on (docs/model.md), where its law has one.
    let ranges = Axle::BOTH.map(|axle| {
        let cfg = config.axle_config(axle).ok()?;
        let form = cfg.plant.elements(cfg.system).ok()?;
        crate::model::Elements::new(form, cfg.vehicle).tire_range()
    });
    let mut rows = StateRows {
        t: Vec::with_capacity(n),
        states: Vec::with_capacity(8 * n),
    };
    let (report, loads, range_exit) = with_model(&config, |car, problem| {
        let report = ode::solve_to(
            car,
            &problem.with_dt_out(config.dt_out),
            &config.solver,
            &mut rows,
        )?;
        let exit = range_exit(car, &ranges, &rows.t, &rows.states);
        Ok((report, car.static_loads(), exit))
    })?;
    let start = report.transitions.first().map_or(report.mode, |tr| tr.from);
    Ok(HalfCarStates {
        t: rows.t,
        states: rows.states,
        record: HalfCarRecord {
            report,
            start,
            loads,
            range_exit,
        },
    })
}

/// The times and states of the output grid, taken a step's samples at a time.
struct StateRows {
    t: Vec<f64>,
    states: Vec<f64>,
}

impl ode::Output<8, HalfMode> for StateRows {
    fn sample(&mut self, t: f64, y: &HalfState, _mode: HalfMode) -> bool {
        self.t.push(t);
        self.states.extend_from_slice(y.as_slice());
        true
    }

    #[inline(always)]
    fn step_samples(
        &mut self,
        times: &mut ode::GridTimes<'_>,
        dense: &ode::Interpolant<'_, 8>,
        _mode: HalfMode,
    ) -> Option<f64> {
        if times.is_empty() {
            return None;
        }
        let (t, states) = (&mut self.t, &mut self.states);
        times.fill(dense, usize::MAX, |_, ts, y| {
            t.push(ts);
            states.extend_from_slice(y.as_slice());
        });
        None
    }
}

/// The first sample at which a tire left the range of its law, the front's first at one time.
fn range_exit(
    car: &HalfCar<'_>,
    ranges: &[Option<(f64, f64)>; 2],
    t: &[f64],
    states: &[f64],
) -> Option<RangeExit> {
    if ranges.iter().all(Option::is_none) {
        return None;
    }
    t.iter().zip(states.chunks_exact(8)).find_map(|(&ts, y)| {
        let y = HalfState::from_column_slice(y);
        let heights = car.road_heights(ts);
        (0..2).find_map(|i| {
            let (lo, hi) = ranges[i]?;
            let deflection = car.corner(&y, i)[1] - heights[i];
            (!(lo..=hi).contains(&deflection)).then_some(RangeExit {
                element: if i == 0 { "front tire" } else { "rear tire" },
                t: ts,
                value: deflection,
                range: (lo, hi),
            })
        })
    })
}

impl HalfCarRecord {
    /// The summary's parts that need no sample: status, counters, objective and where a tire
    /// left its range (each axle's summary is its default until derived).
    pub fn brief(&self) -> HalfCarSummary {
        let mut s = summarise(self.loads, &self.report, &[], &Default::default());
        s.range_exit = self.range_exit;
        s
    }

    /// The run with every sample, from its times `t` and states `states` (row-major `(n, 8)`)
    /// for `config`, the configuration of the run: exactly what [`super::simulate_half_car`]
    /// gives.
    pub fn derive(&self, config: &HalfCarConfig, t: &[f64], states: &[f64]) -> Result<HalfCarRun> {
        if states.len() != 8 * t.len() {
            return Err(QvmError::Inconsistent {
                field: "states".into(),
                reason: format!(
                    "holds {} values; a half car's {} times need 8 each",
                    states.len(),
                    t.len()
                ),
            });
        }
        let config = config.clone().validated()?;
        let axles = [
            config.axle_config(Axle::Front)?,
            config.axle_config(Axle::Rear)?,
        ];
        let car = config.model(&axles)?;
        let transitions: Vec<(f64, HalfMode)> = self
            .report
            .transitions
            .iter()
            .map(|tr| (tr.t, tr.to))
            .collect();
        // A sample at a mode change belongs to the mode that begins there (the solver emits
        // it after it switches).
        let (mut mode, mut next) = (self.start, 0);
        let samples = t
            .iter()
            .zip(states.chunks_exact(8))
            .map(|(&ts, y)| {
                while let Some(&(tc, to)) = transitions.get(next) {
                    if tc > ts {
                        break;
                    }
                    mode = to;
                    next += 1;
                }
                sample_of(
                    &car,
                    config.seat,
                    ts,
                    &HalfState::from_column_slice(y),
                    mode,
                )
            })
            .collect::<Vec<_>>();
        let mut summary = summarise(self.loads, &self.report, &samples, &config.hardware.stops);
        summary.range_exit = self.range_exit;
        Ok(HalfCarRun {
            samples,
            summary,
            start: self.start,
            transitions,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::sample::sample_of;
    use super::super::{AxleSettings, HalfCarConfig};
    use crate::model::Actuator;
    use crate::road::{BumpSequence, CosineBump, RoadInput};
    use crate::{SystemKind, TireContact};

    /// The samples as the solver hands them over, each in the mode it is in then.
    fn sampled_by_the_solver(cfg: &HalfCarConfig) -> Vec<super::super::HalfCarSample> {
        let cfg = cfg.clone().validated().unwrap();
        let mut out = Vec::new();
        super::super::run::solve_half_car(&cfg, cfg.dt_out, |car, t, y, modes| {
            out.push(sample_of(car, cfg.seat, t, y, modes));
            true
        })
        .unwrap();
        out
    }

    #[test]
    fn samples_derived_from_the_states_are_the_solvers_own() {
        let axles = |system, law, actuator| {
            AxleSettings {
                system,
                law,
                actuator,
                ..Default::default()
            }
            .setups()
            .unwrap()
        };
        let sampled = Actuator {
            sample_rate: Some(200.0),
            ..Actuator::default()
        };
        let high = RoadInput::Bumps(
            BumpSequence::new(vec![CosineBump::crossed_at(0.15, 0.5, 0.25, 5.0).unwrap()]).unwrap(),
        );
        let mut cases = Vec::new();
        // Switching, sliding, a sampled controller, and flights of a unilateral tire.
        for (system, law, actuator) in [
            (SystemKind::SemiActive, None, Actuator::default()),
            (SystemKind::SemiActive, Some("add"), Actuator::default()),
            (SystemKind::SemiActive, Some("sh-add"), Actuator::default()),
            (SystemKind::Active, None, sampled),
        ] {
            let [front, rear] = axles(system, law, actuator);
            cases.push(HalfCarConfig {
                front,
                rear,
                ..Default::default()
            });
        }
        cases.push(HalfCarConfig {
            road: high,
            tire_contact: TireContact::Unilateral,
            ..Default::default()
        });
        for cfg in &cases {
            let run = super::super::simulate_half_car(cfg).unwrap();
            let direct = sampled_by_the_solver(cfg);
            assert_eq!(run.samples.len(), direct.len());
            for (a, b) in run.samples.iter().zip(&direct) {
                assert_eq!(
                    a.values().map(f64::to_bits),
                    b.values().map(f64::to_bits),
                    "t = {}",
                    a.t
                );
                assert_eq!(a.axles.map(|x| x.device_on), b.axles.map(|x| x.device_on));
            }
        }
        // The unilateral run flies, so its modes change.
        let flights = super::super::simulate_half_car(&cases[4]).unwrap();
        assert!(flights.summary.axles[0].airborne.episodes > 0);
    }
}
