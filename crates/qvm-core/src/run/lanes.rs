//! Many runs' objectives at once: the quarter car's runs with the passive damper or a law with a
//! lane form go through SIMD lanes ([`crate::ode::solve_lanes`]), the others alone; each summary
//! is [`objective`]'s bit for bit.

use super::execute::start_of;
use super::simulate::{objective, objective_config, objective_summary, Peak};
use super::spec::SimulationConfig;
use super::summary::{summarise, RunSummary};
use crate::error::Result;
use crate::model::{QuarterCar, QuarterCarLanes, State};
use crate::ode::{self, LaneWidth, Occupancy, OdeSystem};

/// [`objective`] of every configuration, with the runs of the passive damper, of the actuator
/// with a law that has a lane form (the skyhook, groundhook, hybrid, LQR) and of the paper's
/// on-off damper with the skyhook (either tire, a continuous or sampled controller, no lag) in
/// `width`'s lanes, and how busy the lanes were.
///
/// ```
/// use qvm_core::{objective, objectives, ode::LaneWidth, SimulationConfig, SystemKind};
/// let base = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// let cfgs: Vec<_> = [100.0, 900.0, 2500.0].map(|bs| base.with_law_values(&[bs, 2512.0])).to_vec();
/// let (lanes, _) = objectives(&cfgs, LaneWidth::Four);
/// for (l, c) in lanes.iter().zip(&cfgs) {
///     assert_eq!(l.as_ref().unwrap(), &objective(c).unwrap());
/// }
/// ```
pub fn objectives(
    configs: &[SimulationConfig],
    width: LaneWidth,
) -> (Vec<Result<RunSummary>>, Occupancy) {
    objectives_on(configs, width, pulp::Arch::new())
}

/// [`objectives`] with the lanes' stages compiled for `arch`.
fn objectives_on(
    configs: &[SimulationConfig],
    width: LaneWidth,
    arch: pulp::Arch,
) -> (Vec<Result<RunSummary>>, Occupancy) {
    match width.lanes() {
        4 => in_lanes::<4>(configs, arch),
        8 => in_lanes::<8>(configs, arch),
        _ => (
            configs.iter().map(objective).collect(),
            Occupancy::default(),
        ),
    }
}

/// Whether `config`'s objective runs in lanes: the passive damper, the actuator with a law
/// that has a lane form, or the paper's on-off damper with the skyhook, with no actuator lag.
pub fn runs_in_lanes(config: &SimulationConfig) -> bool {
    lane_run(config).is_some_and(|r| r.model().is_ok_and(|car| car.lane_kind().is_some()))
}

/// The objective's run of `config` when it has no actuator lag (a lag is a fifth state).
fn lane_run(config: &SimulationConfig) -> Option<SimulationConfig> {
    objective_config(config)
        .ok()
        .filter(|r| r.actuator.lag == 0.0 || !r.system.uses_gains())
        .filter(|r| r.hardware.mr_damper.is_none())
        .filter(|r| r.solver.method == crate::ode::Method::DormandPrince)
}

/// The lanes of a batch from those `given` (the core's default when none): a width given
/// where no run can take lanes (`applies()` false, asked only then) is refused, naming the
/// field.
pub fn lane_width(given: Option<LaneWidth>, applies: impl FnOnce() -> bool) -> Result<LaneWidth> {
    match given {
        Some(w) if w != LaneWidth::Widest && w != LaneWidth::One && !applies() => {
            Err(crate::error::QvmError::Inconsistent {
                field: "lanes".into(),
                reason: "batches only the quarter car's runs of the passive damper, of the actuator with the skyhook, groundhook, hybrid or LQR law, or of the paper's on-off damper with the skyhook (with no actuator lag, dyno table or end stop), measured by their objective's summary alone (the metrics f and nfev, and the times of lost contact and of flight); these runs all run alone, so leave it out".into(),
            })
        }
        Some(w) => Ok(w),
        None => Ok(LaneWidth::default()),
    }
}

/// [`objectives`] in batches of `L` lanes, one per kind of car and solver settings, and the
/// rest alone.
fn in_lanes<const L: usize>(
    configs: &[SimulationConfig],
    arch: pulp::Arch,
) -> (Vec<Result<RunSummary>>, Occupancy)
where
    crate::ode::Lane<L>: crate::model::lane_law::LaneWidthOf,
{
    let runs: Vec<Option<SimulationConfig>> = configs.iter().map(lane_run).collect();
    let cars: Vec<Option<QuarterCar<'_, _, _>>> = runs
        .iter()
        .map(|r| {
            r.as_ref()
                .and_then(|r| r.model().ok())
                .filter(|car| car.lane_kind().is_some())
        })
        .collect();
    let starts: Vec<Option<(State, Vec<f64>)>> = runs
        .iter()
        .zip(&cars)
        .map(|(r, car)| {
            car.as_ref()?;
            let (x0, _, bps) = start_of(r.as_ref()?);
            Some((x0, bps))
        })
        .collect();
    // Batches of one kind and one solver's settings.
    let mut batches: Vec<(usize, Vec<usize>)> = Vec::new();
    for (i, car) in cars.iter().enumerate() {
        let Some(car) = car else { continue };
        let same = |&(j, _): &(usize, Vec<usize>)| {
            cars[j].as_ref().unwrap().lane_kind() == car.lane_kind()
                && runs[j].as_ref().unwrap().solver == runs[i].as_ref().unwrap().solver
        };
        match batches.iter_mut().find(|b| same(b)) {
            Some(b) => b.1.push(i),
            None => batches.push((i, vec![i])),
        }
    }
    let mut out: Vec<Option<Result<RunSummary>>> = (0..configs.len()).map(|_| None).collect();
    let mut occupancy = Occupancy::default();
    for (first, members) in &batches {
        let kind = cars[*first].as_ref().unwrap().lane_kind().unwrap();
        let jobs: Vec<_> = members
            .iter()
            .map(|&i| {
                let (run, (x0, bps)) = (runs[i].as_ref().unwrap(), starts[i].as_ref().unwrap());
                let problem = ode::Problem::new(0.0, run.t_end, *x0, run.dt_out).breakpoints(bps);
                (cars[i].as_ref().unwrap(), problem)
            })
            .collect();
        let mut peaks = vec![Peak::default(); jobs.len()];
        let mut pack = QuarterCarLanes::<L>::new(kind);
        let solver = &runs[*first].as_ref().unwrap().solver;
        let Ok((reports, used)) = ode::solve_lanes_on(arch, &mut pack, &jobs, solver, &mut peaks)
        else {
            continue;
        };
        occupancy.add(used);
        for ((&i, report), peak) in members.iter().zip(reports).zip(&peaks) {
            let Ok(report) = report else { continue };
            let car = cars[i].as_ref().unwrap();
            let x0 = starts[i].as_ref().unwrap().0;
            let summary = summarise(&report, 0.0, car.initial_mode(0.0, &x0));
            out[i] = Some(Ok(objective_summary(&configs[i], summary, peak.0)));
        }
    }
    // Everything else (and anything the lanes refused) alone.
    let results = out
        .into_iter()
        .zip(configs)
        .map(|(r, c)| r.unwrap_or_else(|| objective(c)))
        .collect();
    (results, occupancy)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::RoadInput;
    use crate::SystemKind;

    fn grid(system: SystemKind) -> Vec<SimulationConfig> {
        let base = SimulationConfig {
            system,
            ..Default::default()
        };
        let mut out = Vec::new();
        for bs in [0.0, 300.0, 841.0, 2000.0, 5000.0] {
            for bu in [0.0, 1000.0, 2512.0] {
                out.push(if system.uses_gains() {
                    base.with_law_values(&[bs, bu])
                } else {
                    base.clone()
                });
            }
        }
        out
    }

    /// Every sample a run takes, as bits, with its mode.
    #[derive(Default)]
    struct Record(Vec<([u64; 5], crate::model::Mode)>);

    impl ode::Output<4, crate::model::Mode> for Record {
        fn sample(&mut self, t: f64, x: &State, mode: crate::model::Mode) -> bool {
            let y = x.as_slice();
            self.0
                .push(([t, y[0], y[1], y[2], y[3]].map(f64::to_bits), mode));
            true
        }
    }

    /// The solver itself in lanes against `solve_to`: the whole report (final state, counters,
    /// transitions, monitor crossings, quadrature) and every sample of a fine output grid, on
    /// runs that switch, slide, lose contact and fly.
    #[test]
    fn the_lanes_solver_is_the_lone_solver_sample_for_sample() {
        use crate::road::{BumpSequence, CosineBump};
        let high = RoadInput::Bumps(
            BumpSequence::new(vec![CosineBump::new(0.2, 0.3, 0.15).unwrap()]).unwrap(),
        );
        let mut cfgs = Vec::new();
        for (system, contact) in [
            (SystemKind::Active, crate::TireContact::Bilateral),
            (SystemKind::SemiActive, crate::TireContact::Bilateral),
            (SystemKind::SemiActive, crate::TireContact::Unilateral),
            (SystemKind::Active, crate::TireContact::Unilateral),
            (SystemKind::Passive, crate::TireContact::Bilateral),
        ] {
            for bs in [300.0, 2500.0] {
                let base = SimulationConfig {
                    system,
                    tire_contact: contact,
                    road: if contact == crate::TireContact::Unilateral {
                        high.clone()
                    } else {
                        SimulationConfig::default().road
                    },
                    dt_out: 0.004,
                    ..Default::default()
                };
                cfgs.push(if system.uses_gains() {
                    base.with_law_values(&[bs, 1800.0])
                } else {
                    base
                });
            }
        }
        let cfgs: Vec<SimulationConfig> =
            cfgs.into_iter().map(|c| c.validated().unwrap()).collect();
        let cars: Vec<_> = cfgs.iter().map(|c| c.model().unwrap()).collect();
        let starts: Vec<_> = cfgs.iter().map(start_of).collect();
        let problems: Vec<_> = cfgs
            .iter()
            .zip(&starts)
            .map(|(c, (x0, _, bps))| {
                ode::Problem::new(0.0, c.t_end, *x0, c.dt_out).breakpoints(bps)
            })
            .collect();
        let solver = cfgs[0].solver;
        let mut flew = false;
        for kind in [
            cars[0].lane_kind(),
            cars[2].lane_kind(),
            cars[8].lane_kind(),
        ] {
            let members: Vec<usize> = (0..cars.len())
                .filter(|&i| cars[i].lane_kind() == kind)
                .collect();
            let jobs: Vec<_> = members.iter().map(|&i| (&cars[i], problems[i])).collect();
            let mut records: Vec<Record> = members.iter().map(|_| Record::default()).collect();
            let mut pack = QuarterCarLanes::<4>::new(kind.unwrap());
            let (reports, _) = ode::solve_lanes(&mut pack, &jobs, &solver, &mut records).unwrap();
            for ((&i, report), record) in members.iter().zip(reports).zip(&records) {
                let mut alone = Record::default();
                let want = ode::solve_to(&cars[i], &problems[i], &solver, &mut alone).unwrap();
                assert_eq!(report.unwrap(), want, "run {i}");
                assert_eq!(record.0, alone.0, "run {i}'s samples");
                flew |= want.transitions.iter().any(|tr| tr.to.airborne);
            }
        }
        assert!(flew, "a run flew");
    }

    /// The baseline build of the stages (SSE2) and the widest this CPU has give the same bits.
    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let cfgs = grid(SystemKind::Active);
        let (widest, _) = objectives_on(&cfgs, LaneWidth::Four, pulp::Arch::new());
        let (baseline, used) = objectives_on(&cfgs, LaneWidth::Four, pulp::Arch::Scalar);
        assert!(used.busy > 0);
        for (a, b) in widest.iter().zip(&baseline) {
            assert_eq!(a.as_ref().unwrap(), b.as_ref().unwrap());
        }
    }

    #[test]
    fn lanes_give_the_lone_summaries_bit_for_bit() {
        for system in [
            SystemKind::Active,
            SystemKind::Passive,
            SystemKind::PassiveLinear,
        ] {
            let cfgs = grid(system);
            for width in [LaneWidth::Four, LaneWidth::Eight] {
                let (got, used) = objectives(&cfgs, width);
                assert!(used.busy > 0, "{system:?} ran in lanes");
                for (g, c) in got.iter().zip(&cfgs) {
                    let want = objective(c).unwrap();
                    let g = g.as_ref().unwrap();
                    assert_eq!(g.objective.to_bits(), want.objective.to_bits());
                    assert_eq!(g, &want, "{system:?} {width}");
                }
            }
        }
    }
}
