//! Events: guard crossings (mode changes), monitor sign changes, locating them on the dense
//! output, and the Zeno guard.

use super::dense::Interpolant;
use super::tableau::C;
use super::{Crossing, OdeSystem};

/// Consecutive zero-length restarts after which a run is declared Zeno.
const MAX_ZERO_LENGTH_EVENTS: usize = 64;

/// Zero-length restarts at one instant after which the mode is decided at the end of the trial
/// step instead of just after the instant ([`ZenoGuard::unresolved`]).
const UNRESOLVED_RESTARTS: usize = 4;
/// Consecutive steps that each end at one guard before it is said to chatter: a slide the
/// system's modes do not describe (10 000: far beyond any run's switching).
pub(super) const MAX_CHATTER_STEPS: usize = 10_000;

/// Locate where `g` turns negative in `(a, b]`, given `g(a) >= 0 > g(b)`; returns the right end
/// of the final bracket, where `g < 0` strictly (a point just past the crossing, so that the
/// transition sees the guard failed even where it rounds to zero at the root).
fn locate(mut a: f64, mut ga: f64, mut b: f64, mut gb: f64, g: &mut dyn FnMut(f64) -> f64) -> f64 {
    // Illinois variant of regula falsi, with bisection when it stalls.
    let mut side = 0i8;
    for _ in 0..200 {
        if b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300) {
            break;
        }
        let mut m = (a * gb - b * ga) / (gb - ga);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let gm = g(m);
        if gm >= 0.0 {
            a = m;
            ga = gm;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        } else {
            b = m;
            gb = gm;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// Find sign changes of the monitor after `start`, probing it at `probes` `(time, value,
/// exact)` in increasing time. An inexact probe (a stage value) whose sign differs from the
/// current one is confirmed on the dense output first; each confirmed change is bracketed by
/// the last point of the current sign and located.
fn locate_monitor<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    step: &Interpolant<'_, N>,
    mode: S::Mode,
    start: (f64, f64),
    probes: &[(f64, f64, bool)],
    negative: &mut bool,
    out: &mut Vec<Crossing>,
) {
    let mut g = |tau: f64| sys.monitor(tau, &step.dense(tau), mode).unwrap_or(0.0);
    let mut left = start;
    for &(tau, value, exact) in probes {
        if (value < 0.0) == *negative {
            continue;
        }
        let g_tau = if exact { value } else { g(tau) };
        if (g_tau < 0.0) == *negative {
            continue;
        }
        let tc = if *negative {
            let mut flipped = |s: f64| -g(s);
            locate(
                left.0,
                (-left.1).max(f64::MIN_POSITIVE),
                tau,
                -g_tau,
                &mut flipped,
            )
        } else {
            locate(left.0, left.1.max(f64::MIN_POSITIVE), tau, g_tau, &mut g)
        };
        *negative = g_tau < 0.0;
        out.push(Crossing {
            t: tc,
            downward: *negative,
        });
        left = (tau, g_tau);
    }
}

/// Points at which each guard is sampled inside every step.
const COARSE_PROBES: usize = 4;

/// Points at which a guard is sampled on the coarse intervals where it may dip to zero (as
/// DifferentialEquations.jl's `interp_points`); a multiple of [`COARSE_PROBES`], so that the
/// coarse samples are among them. A dip between two of them is caught by [`dip_below_zero`].
/// (Measured against sampling every step finely: `benchmarks/guards.md`.)
const FINE_PROBES: usize = 8;

/// Golden-section iterations at most in the search of a dip's minimum.
const DIP_ITERATIONS: usize = 24;

/// A point where `g` is negative in `(a, b)`, given samples `a < m < b` in time of which `m`
/// is the least and all are positive: a pair of crossings between samples. The search runs
/// only where the parabola through the samples dips below half of `g(m)`, and stops at the
/// first negative value.
fn dip_below_zero(
    a: (f64, f64),
    m: (f64, f64),
    b: (f64, f64),
    g: &mut dyn FnMut(f64) -> f64,
) -> Option<(f64, f64)> {
    // The parabola c (t - t_m)² + s (t - t_m) + g(m) through the three samples.
    let (da, db) = (a.0 - m.0, b.0 - m.0);
    let (sa, sb) = ((a.1 - m.1) / da, (b.1 - m.1) / db);
    let c = (sa - sb) / (da - db);
    let slope = sa - c * da;
    if c <= 0.0 || m.1 - slope * slope / (4.0 * c) >= 0.5 * m.1 {
        return None;
    }
    // Golden section on [a, b] about the least value.
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut lo, mut hi) = (a.0, b.0);
    let mut x1 = hi - r * (hi - lo);
    let mut x2 = lo + r * (hi - lo);
    let (mut g1, mut g2) = (g(x1), g(x2));
    for _ in 0..DIP_ITERATIONS {
        if g1 < 0.0 {
            return Some((x1, g1));
        }
        if g2 < 0.0 {
            return Some((x2, g2));
        }
        if g1 < g2 {
            (hi, x2, g2) = (x2, x1, g1);
            x1 = hi - r * (hi - lo);
            g1 = g(x1);
        } else {
            (lo, x1, g1) = (x1, x2, g2);
            x2 = lo + r * (hi - lo);
            g2 = g(x2);
        }
    }
    None
}

/// The earliest guard of `mode` to turn negative during `step`, as `(time just past the
/// crossing, guard)`. Each guard is sampled at [`COARSE_PROBES`] points of the step, and
/// finely on a coarse interval whose ends sum to less than the largest change between coarse
/// samples (at that rate the guard could fall to zero and rise again inside it); a sampled
/// local minimum is searched for a dip below zero. So a brief excursion (a pair of crossings
/// inside one step) is not missed, and a guard far from zero costs the coarse samples alone.
#[inline(always)]
pub(super) fn earliest_guard_crossing<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    step: &Interpolant<'_, N>,
    mode: S::Mode,
    grace: bool,
) -> Option<(f64, S::Guard)> {
    let (t, y, h, t_new) = (step.t_old, &step.y_old, step.h, step.t_new);
    let mut event: Option<(f64, S::Guard)> = None;
    let guards: &[S::Guard] = if sys.has_guards(mode) { S::GUARDS } else { &[] };
    let time = |j: usize| {
        if j == FINE_PROBES {
            t_new
        } else {
            t + h * j as f64 / FINE_PROBES as f64
        }
    };
    for &which in guards {
        if let Some(ti) = sys.guard_instant(mode, which) {
            if ti > t && ti <= t_new && event.is_none_or(|(best, _)| ti < best) {
                event = Some((ti, which));
            }
            continue;
        }
        let Some(g_start) = sys.guard(t, y, mode, which) else {
            continue;
        };
        let mut g = |tau: f64| {
            let yt = step.at(tau);
            sys.guard(tau, &yt, mode, which).unwrap_or(1.0)
        };
        // Samples on the fine grid's indices: the coarse ones first, the rest near zero.
        let mut samples = [0.0f64; FINE_PROBES + 1];
        samples[0] = g_start;
        let every = FINE_PROBES / COARSE_PROBES;
        let mut spread = 0.0f64;
        for j in (every..=FINE_PROBES).step_by(every) {
            samples[j] = g(time(j));
            spread = spread.max((samples[j] - samples[j - every]).abs());
        }
        // Refine each coarse interval where a dip to zero fits that rate.
        let mut fine = [false; FINE_PROBES + 1];
        for j in (every..=FINE_PROBES).step_by(every) {
            if samples[j - every] + samples[j] < spread {
                for i in j - every + 1..j {
                    samples[i] = g(time(i));
                    fine[i] = true;
                }
            }
        }
        let mut before: Option<(f64, f64)> = None;
        let mut prev = (t, g_start);
        for j in (1..=FINE_PROBES).filter(|&j| j % every == 0 || fine[j]) {
            if event.is_some_and(|(te, _)| prev.0 >= te) {
                break;
            }
            let (tau, g_tau) = (time(j), samples[j]);
            let dip = match before {
                Some(b) if g_tau >= 0.0 && prev.1 > 0.0 && prev.1 < b.1 && prev.1 <= g_tau => {
                    dip_below_zero(b, prev, (tau, g_tau), &mut g).map(|d| (b, d))
                }
                _ => None,
            };
            if let Some((left, (tm, gm))) = dip {
                let te = locate(left.0, left.1, tm, gm, &mut g);
                if event.is_none_or(|(best, _)| te < best) {
                    event = Some((te, which));
                }
                break;
            }
            if g_tau < 0.0 {
                let left = if prev.1 > 0.0 {
                    Some(prev)
                } else {
                    // Right after a restart the guard starts at (rounding) zero.
                    (1..16)
                        .map(|i| prev.0 + (tau - prev.0) * i as f64 / 16.0)
                        .map(|s| (s, g(s)))
                        .find(|(_, v)| *v > 0.0)
                };
                let te = match left {
                    Some((a, ga)) => locate(a, ga, tau, g_tau, &mut g),
                    // At rounding level from the step's start, after restarts that could not
                    // tell the modes apart: not a crossing (the mode was chosen at the step's end).
                    None if grace => {
                        before = Some(prev);
                        prev = (tau, g_tau);
                        continue;
                    }
                    None => prev.0,
                };
                if event.is_none_or(|(best, _)| te < best) {
                    event = Some((te, which));
                }
                break;
            }
            before = Some(prev);
            prev = (tau, g_tau);
        }
    }
    event
}

/// The monitor's state during a run: whether the system has one, its last value and sign, and
/// the crossings found so far.
pub(super) struct MonitorTracker {
    active: bool,
    prev: f64,
    negative: bool,
    /// Whether the monitor was negative at the start.
    pub(super) negative_at_start: bool,
    /// Every sign change found.
    pub(super) crossings: Vec<Crossing>,
}

impl MonitorTracker {
    pub(super) fn start<S: OdeSystem<N>, const N: usize>(
        sys: &S,
        t: f64,
        y: &nalgebra::SVector<f64, N>,
        mode: S::Mode,
    ) -> Self {
        let start = sys.monitor(t, y, mode);
        let prev = start.unwrap_or(0.0);
        MonitorTracker {
            active: start.is_some(),
            prev,
            negative: prev < 0.0,
            negative_at_start: prev < 0.0,
            crossings: Vec::new(),
        }
    }

    /// Whether the system has a monitor (the solver then evaluates it with every stage).
    pub(super) fn active(&self) -> bool {
        self.active
    }

    /// Finds the sign changes on `(step.t_old, t_reached]`. The probes are the interior
    /// stages' values (approximate, confirmed on the dense output before they count), then the
    /// exact value where the step ends (`monitor_end` when the whole step was taken). Nothing
    /// to look into when every probe keeps the current sign.
    #[inline(always)]
    pub(super) fn after_step<S: OdeSystem<N>, const N: usize>(
        &mut self,
        sys: &S,
        step: &Interpolant<'_, N>,
        mode: S::Mode,
        t_reached: f64,
        stage_g: &[f64; 6],
        monitor_end: f64,
    ) {
        let (t, h) = (step.t_old, step.h);
        if !self.active || t_reached <= t {
            return;
        }
        let g_reached = if t_reached == step.t_new {
            monitor_end
        } else {
            sys.monitor(t_reached, &step.dense(t_reached), mode)
                .unwrap_or(0.0)
        };
        let negative = self.negative;
        let same = |g: f64| (g < 0.0) == negative;
        let quiet = same(g_reached) && stage_g[1..5].iter().all(|&g| same(g));
        if !quiet {
            let mut probes = [(0.0, 0.0, false); 5];
            let mut n_probes = 0;
            for s in 1..5 {
                let tau = t + C[s] * h;
                if tau < t_reached {
                    probes[n_probes] = (tau, stage_g[s], false);
                    n_probes += 1;
                }
            }
            probes[n_probes] = (t_reached, g_reached, true);
            locate_monitor(
                sys,
                step,
                mode,
                (t, self.prev),
                &probes[..=n_probes],
                &mut self.negative,
                &mut self.crossings,
            );
        }
        self.prev = g_reached;
    }

    /// The monitor's value after a restart at `(t, y)` in `mode`.
    pub(super) fn restart<S: OdeSystem<N>, const N: usize>(
        &mut self,
        sys: &S,
        t: f64,
        y: &nalgebra::SVector<f64, N>,
        mode: S::Mode,
    ) {
        if self.active {
            self.prev = sys.monitor(t, y, mode).unwrap_or(0.0);
        }
    }
}

/// Counts consecutive restarts of (nearly) zero length, too many at one instant being Zeno,
/// and consecutive steps ended by one guard, too many being chatter.
#[derive(Default)]
pub(super) struct ZenoGuard {
    zero_length_restarts: usize,
    /// Consecutive steps ended by one guard: their number, the guard's place in the system's
    /// guards, and the first one's start.
    streak: (usize, usize, f64),
    /// The next step ignores a guard that starts at zero and is negative from its start: set
    /// after restarts that pile up where the modes' fields agree to rounding.
    pub(super) grace: bool,
}

impl ZenoGuard {
    /// Records a restart at `te` after a step from `t`; `true` when restarts accumulate.
    /// `guard` is the crossed guard's place in the system's guards, `None` for one given in
    /// time alone (a controller's sample), which neither counts towards chatter nor ends it.
    pub(super) fn restart_is_zeno(&mut self, t: f64, te: f64, guard: Option<usize>) -> bool {
        if let Some(g) = guard {
            if self.streak.0 > 0 && self.streak.1 == g {
                self.streak.0 += 1;
            } else {
                self.streak = (1, g, t);
            }
        }
        if te - t <= 16.0 * f64::EPSILON * t.abs().max(1.0) {
            self.zero_length_restarts += 1;
            self.zero_length_restarts > MAX_ZERO_LENGTH_EVENTS
        } else {
            self.zero_length_restarts = 0;
            false
        }
    }

    /// Whether the last [`MAX_CHATTER_STEPS`] steps all ended at one guard: the start of the
    /// first of them.
    pub(super) fn chatter(&self) -> Option<f64> {
        (self.streak.0 >= MAX_CHATTER_STEPS).then_some(self.streak.2)
    }

    /// Whether the zero-length restarts at this instant have gone on long enough to show that
    /// the probe just after it cannot tell the modes apart.
    pub(super) fn unresolved(&self) -> bool {
        self.zero_length_restarts >= UNRESOLVED_RESTARTS
    }

    /// Records a step completed without an event.
    pub(super) fn step_completed(&mut self) {
        self.zero_length_restarts = 0;
        self.streak.0 = 0;
    }
}
