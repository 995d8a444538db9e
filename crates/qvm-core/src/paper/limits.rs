//! The limits every law of the comparison is tuned under, the bound's own: peak travel at most
//! a rattle space, the contact force `F_z >= 0`, and optionally a force limit. A tuning search
//! ranks points by Deb's rule (any feasible point beats any infeasible one, and among
//! infeasible points the smaller violation wins), encoded in one number for Hooke-Jeeves.

use crate::error::Result;
use crate::run::{simulate, Simulation, SimulationConfig};

/// The limits of one comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunLimits {
    /// Largest `|z_s - z_u|`, m.
    pub travel: Option<f64>,
    /// `F_z >= 0` throughout.
    pub contact: bool,
    /// Largest `|D|`, N.
    pub force: Option<f64>,
}

/// What a run gives against the limits, from its output samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measure {
    /// The paper's objective.
    pub f: f64,
    /// Largest suspension travel, m.
    pub peak_travel: f64,
    /// Smallest contact force `F_z`, N.
    pub min_contact_force: f64,
    /// Largest device force `|D|`, N.
    pub peak_force: f64,
    /// The static tire load, N (the scale of the contact violation).
    pub static_load: f64,
    /// Engagements of the end stops, summed over both and every corner (0 without stops).
    pub stop_contacts: usize,
}

impl Measure {
    /// The measure of a run that failed: every value NaN.
    pub fn failed() -> Measure {
        Measure {
            f: f64::NAN,
            peak_travel: f64::NAN,
            min_contact_force: f64::NAN,
            peak_force: f64::NAN,
            static_load: f64::NAN,
            stop_contacts: 0,
        }
    }

    /// The measure of a finished run.
    pub fn of(run: &Simulation, static_load: f64) -> Measure {
        let s = &run.samples;
        let peak = |f: fn(&crate::Sample) -> f64| s.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
        Measure {
            f: run.summary.objective,
            peak_travel: peak(|x| x.suspension_travel),
            min_contact_force: s
                .iter()
                .map(|x| x.contact_force)
                .fold(f64::INFINITY, f64::min),
            peak_force: peak(|x| x.device_force),
            static_load,
            stop_contacts: run.summary.stops.contacts(),
        }
    }
}

/// The share of a limit within which it counts as active at an optimum.
pub const ACTIVE_SHARE: f64 = 0.01;

/// What an infeasible point scores before its violation is added: above any objective a law
/// reaches (the paper's objective is of order 1), so that Hooke-Jeeves ranks by Deb's rule.
pub const INFEASIBLE: f64 = 1e6;

impl RunLimits {
    /// The summed relative violations, zero where every limit holds.
    pub fn violation(&self, m: &Measure) -> f64 {
        let over = |x: f64, limit: f64| ((x - limit) / limit).max(0.0);
        self.travel.map_or(0.0, |l| over(m.peak_travel, l))
            + if self.contact {
                (-m.min_contact_force / m.static_load).max(0.0)
            } else {
                0.0
            }
            + self.force.map_or(0.0, |l| over(m.peak_force, l))
    }

    /// The limits that are active at `m`: within [`ACTIVE_SHARE`] of binding (or violated).
    pub fn active(&self, m: &Measure) -> Vec<&'static str> {
        let near = |x: f64, limit: f64| x >= (1.0 - ACTIVE_SHARE) * limit;
        let mut out = Vec::new();
        if self.travel.is_some_and(|l| near(m.peak_travel, l)) {
            out.push("travel");
        }
        if self.contact && m.min_contact_force <= ACTIVE_SHARE * m.static_load {
            out.push("contact");
        }
        if self.force.is_some_and(|l| near(m.peak_force, l)) {
            out.push("force");
        }
        out
    }

    /// The search score of a configuration: its objective where it is feasible, `INFEASIBLE`
    /// plus the violation where not, NaN where the run failed.
    pub fn score(&self, cfg: &SimulationConfig) -> f64 {
        match run_measure(cfg) {
            Ok((m, _)) if m.f.is_finite() => {
                let v = self.violation(&m);
                if v > 0.0 {
                    INFEASIBLE + v
                } else {
                    m.f
                }
            }
            _ => f64::NAN,
        }
    }
}

/// A run and its measure; a run that did not finish is an error naming why.
pub fn run_measure(cfg: &SimulationConfig) -> Result<(Measure, Simulation)> {
    let run = simulate(cfg)?;
    if !run.summary.status.is_success() {
        return Err(crate::QvmError::Numerical {
            reason: format!(
                "the {} run on {} failed: {}",
                cfg.law.info.name,
                cfg.system,
                run.summary.explain(&cfg.solver)
            ),
        });
    }
    Ok((Measure::of(&run, cfg.vehicle.static_tire_load()), run))
}
