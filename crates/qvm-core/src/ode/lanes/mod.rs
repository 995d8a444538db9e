//! Many runs of one system in SIMD lanes, each with its own step control.
//!
//! A batch advances up to `L` independent runs (lanes) of systems of one kind. Each lane keeps
//! its own step size, error norm, acceptance, counters, output grid and monitor: everything but
//! a trial's stages is the lone driver's own code, run per lane. The stages of every lane's
//! trial are computed together in structure-of-arrays form ([`LaneSystem::derivative`] on
//! [`Lane`]s), with the lone trial's operations in the same order, so each lane's result is the
//! lone run's bit for bit. A lane whose run ends takes the next run at once (refill), so lanes
//! do not idle behind the slowest.
//!
//! Events (guard crossings, restarts, mode changes) are the lone driver's too, per lane, after
//! the lane's accepted trial; the lane's next trial is in its new mode.

mod real;
mod stages;

pub use real::{Lane, Real};

use super::driver::{mean_square, passes, Begun, Run, Trial};
use super::output::Output;
use super::{OdeSystem, Problem, SolverOptions, SolverReport, SolverStatus};
use crate::error::{QvmError, Result};
use nalgebra::SVector;
use stages::{stages_on, LaneStages, LaneStart};

/// A system's right-hand side in `L` lanes, each lane holding one system's parameters.
///
/// Contract: lane `i`'s derivative and monitor after [`LaneSystem::set`]`(i, sys)` and
/// [`LaneSystem::mode`]`(i, mode)` are `sys.derivative(t, y, mode, input)`'s bit for bit, at
/// any `t` (the property tests check it).
pub trait LaneSystem<S: OdeSystem<N>, const N: usize, const L: usize> {
    /// Lane `i` takes `sys`'s parameters.
    fn set(&mut self, i: usize, sys: &S);
    /// Lane `i` holds no run any more.
    fn clear(&mut self, i: usize);
    /// Lane `i`'s run is in `mode` (told before every trial).
    fn mode(&mut self, i: usize, mode: S::Mode);
    /// The system's inputs at the lanes' stage times `times[s][lane]`, into `out` (each lane
    /// the lone system's [`OdeSystem::inputs`] bit for bit; an empty lane's are any).
    fn inputs(&self, times: &[Lane<L>; 6], out: &mut [Lane<L>; 6]);
    /// The derivative and the monitor's value in every lane at the states `y` (component by
    /// component) with the inputs `input`.
    fn derivative(&self, y: &[Lane<L>; N], input: Lane<L>) -> ([Lane<L>; N], Lane<L>);
}

/// How many runs a batch advances together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LaneWidth {
    /// The widest the CPU has: 8 with AVX-512, 4 with AVX2, else each run alone.
    #[default]
    Widest,
    /// Each run alone, on the lone driver.
    One,
    /// 4 lanes.
    Four,
    /// 8 lanes.
    Eight,
}

impl LaneWidth {
    /// The widths by name, as the CLI and Python take them.
    pub const NAMES: [(&'static str, LaneWidth); 4] = [
        ("auto", LaneWidth::Widest),
        ("1", LaneWidth::One),
        ("4", LaneWidth::Four),
        ("8", LaneWidth::Eight),
    ];

    /// The number of lanes on this CPU.
    ///
    /// ```
    /// use qvm_core::ode::LaneWidth;
    /// assert_eq!(LaneWidth::One.lanes(), 1);
    /// assert!([1, 4, 8].contains(&LaneWidth::Widest.lanes()));
    /// ```
    pub fn lanes(self) -> usize {
        match self {
            LaneWidth::One => 1,
            LaneWidth::Four => 4,
            LaneWidth::Eight => 8,
            LaneWidth::Widest => widest(),
        }
    }
}

impl std::str::FromStr for LaneWidth {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        LaneWidth::NAMES
            .iter()
            .find(|(n, _)| *n == s)
            .map(|(_, w)| *w)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "lanes".into(),
                name: s.into(),
                expected: "auto, 1, 4, 8".into(),
            })
    }
}

impl std::fmt::Display for LaneWidth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let name = LaneWidth::NAMES.iter().find(|(_, w)| w == self).unwrap().0;
        f.write_str(name)
    }
}

/// The lanes of the widest vector unit pulp finds: 8 with AVX-512, 4 with AVX2, else 1.
fn widest() -> usize {
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    match pulp::Arch::new() {
        pulp::Arch::V4(_) => return 8,
        pulp::Arch::V3(_) => return 4,
        _ => {}
    }
    1
}

/// How busy a batch's lanes were: lane-trials that advanced a run, of all lane-trials.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Occupancy {
    /// Lane-trials that belonged to a run.
    pub busy: u64,
    /// All lane-trials (rounds times lanes).
    pub total: u64,
}

impl Occupancy {
    /// The share of lane-trials doing useful work.
    pub fn share(&self) -> f64 {
        self.busy as f64 / self.total.max(1) as f64
    }

    /// Both counts added.
    pub fn add(&mut self, o: Occupancy) {
        self.busy += o.busy;
        self.total += o.total;
    }
}

/// A lane's run under way: its job, its state and its step.
struct Slot<const N: usize, M> {
    job: usize,
    run: Run<N, M>,
    begun: Option<Begun>,
    trial: (f64, f64),
}

/// Solve every job `(system, problem)` in `L` lanes, job `j`'s samples going to `outputs[j]`:
/// each report is [`super::solve_to`]'s for that job alone, bit for bit.
pub fn solve_lanes<P, S, O, const N: usize, const L: usize>(
    pack: &mut P,
    jobs: &[(&S, Problem<'_, N>)],
    opts: &SolverOptions,
    outputs: &mut [O],
) -> Result<LaneReports<N, S::Mode>>
where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
    O: Output<N, S::Mode>,
{
    solve_lanes_on(pulp::Arch::new(), pack, jobs, opts, outputs)
}

/// Each job's report (or why its problem was refused) and the lanes' occupancy.
pub type LaneReports<const N: usize, M> = (Vec<Result<SolverReport<N, M>>>, Occupancy);

/// [`solve_lanes`] with the stages compiled for `arch` (the tests compare the baseline's bits
/// with the widest unit's).
pub(crate) fn solve_lanes_on<P, S, O, const N: usize, const L: usize>(
    arch: pulp::Arch,
    pack: &mut P,
    jobs: &[(&S, Problem<'_, N>)],
    opts: &SolverOptions,
    outputs: &mut [O],
) -> Result<LaneReports<N, S::Mode>>
where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
    O: Output<N, S::Mode>,
{
    assert_eq!(jobs.len(), outputs.len(), "one output per job");
    let opts = opts.validated()?;
    let mut reports: Vec<Option<Result<SolverReport<N, S::Mode>>>> =
        (0..jobs.len()).map(|_| None).collect();
    let mut slots: [Option<Slot<N, S::Mode>>; L] = std::array::from_fn(|_| None);
    let mut next = 0;
    let mut occupancy = Occupancy::default();
    let mut st = LaneStages::<N, L>::new();
    loop {
        // Every lane gets a trial to make: its run's next, or the next job's first.
        for (lane, slot) in slots.iter_mut().enumerate() {
            loop {
                if slot.is_none() {
                    *slot = refill(pack, lane, jobs, &opts, outputs, &mut next, &mut reports);
                }
                let Some(s) = slot.as_mut() else { break };
                if s.begun.is_none() {
                    s.begun = s.run.begin_step(&opts);
                }
                if let Some(trial) = s.begun.as_ref().and_then(|b| s.run.attempt(b)) {
                    s.trial = trial;
                    break;
                }
                // The step budget is spent, or the step size underflowed.
                let s = slot.take().expect("the lane has a run");
                pack.clear(lane);
                let mut run = s.run;
                if s.begun.is_some() {
                    run.status = SolverStatus::StepSizeUnderflow { t: run.t };
                }
                reports[s.job] = Some(Ok(run.end(&mut outputs[s.job])));
            }
        }
        if slots.iter().all(Option::is_none) {
            break;
        }
        // The lanes' starts, structure of arrays; an empty lane computes on zeros.
        let mut start = LaneStart {
            t: Lane::splat(0.0),
            t_new: Lane::splat(0.0),
            y: [Lane::splat(0.0); N],
            f: [Lane::splat(0.0); N],
            h: Lane::splat(0.0),
        };
        for (lane, slot) in slots.iter().enumerate() {
            let Some(s) = slot else { continue };
            let (t_new, h) = s.trial;
            for c in 0..N {
                start.y[c].0[lane] = s.run.y[c];
                start.f[c].0[lane] = s.run.f[c];
            }
            start.h.0[lane] = h;
            start.t.0[lane] = s.run.t;
            pack.mode(lane, s.run.mode);
            start.t_new.0[lane] = t_new;
            occupancy.busy += 1;
        }
        occupancy.total += L as u64;
        stages_on(arch, pack, &start, &opts, &mut st);
        for (lane, slot) in slots.iter_mut().enumerate() {
            let Some(s) = slot.as_mut() else { continue };
            s.run.stats.nfev += 6;
            let err_squared = mean_square(&SVector::<f64, N>::from_fn(|c, _| {
                st.weighted_error[c].at(lane)
            }));
            let begun = s.begun.as_mut().expect("a trial is under way");
            if !passes(err_squared) {
                s.run.reject(begun, err_squared);
                continue;
            }
            let pick = |v: &[Lane<L>; N]| SVector::<f64, N>::from_fn(|c, _| v[c].at(lane));
            let k: [SVector<f64, N>; 7] = std::array::from_fn(|j| pick(&st.k[j]));
            let stage_y: [SVector<f64, N>; 6] = std::array::from_fn(|j| pick(&st.y[j]));
            let monitor = s.run.monitor.active();
            let stage_g: [f64; 6] = std::array::from_fn(|j| {
                if monitor && j > 0 {
                    st.g[j].at(lane)
                } else {
                    0.0
                }
            });
            let (t_new, h) = s.trial;
            let trial = Trial {
                t_new,
                h,
                y_new: pick(&st.y_new),
                f_new: k[6],
                monitor_end: if monitor { st.g_end.at(lane) } else { 0.0 },
                err_squared,
                rejected: begun.rejected(),
            };
            let stop = begun.stop;
            let (sys, job) = (jobs[s.job].0, s.job);
            s.run.finish_step(
                sys,
                &opts,
                &mut outputs[job],
                trial,
                (&k, &stage_y, &stage_g),
                stop,
            );
            s.begun = None;
            if !s.run.running() {
                let s = slot.take().expect("the lane has a run");
                pack.clear(lane);
                reports[s.job] = Some(Ok(s.run.end(&mut outputs[s.job])));
            }
        }
    }
    let reports = reports
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect();
    Ok((reports, occupancy))
}

/// Lane `lane`'s next job, started (and put in the pack): `None` when none is left. Jobs that
/// end at their start, or are refused, are reported on the way.
fn refill<P, S, O, const N: usize, const L: usize>(
    pack: &mut P,
    lane: usize,
    jobs: &[(&S, Problem<'_, N>)],
    opts: &SolverOptions,
    outputs: &mut [O],
    next: &mut usize,
    reports: &mut [Option<Result<SolverReport<N, S::Mode>>>],
) -> Option<Slot<N, S::Mode>>
where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
    O: Output<N, S::Mode>,
{
    while *next < jobs.len() {
        let j = *next;
        *next += 1;
        let (sys, problem) = &jobs[j];
        if let Err(e) = problem.check(opts) {
            reports[j] = Some(Err(e));
            continue;
        }
        let run = Run::begin(*sys, problem, opts, &mut outputs[j]);
        if !run.running() {
            reports[j] = Some(Ok(run.end(&mut outputs[j])));
            continue;
        }
        pack.set(lane, sys);
        return Some(Slot {
            job: j,
            run,
            begun: None,
            trial: (0.0, 0.0),
        });
    }
    None
}
