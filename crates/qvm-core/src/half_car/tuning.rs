//! The half car's objective and its tunable parameters: both axles' law parameters at once
//! (the skyhook's four gains by default), tuned through [`crate::vehicle_model::tune`].

use super::config::{AxleSetup, HalfCarConfig};
use super::run::solve_half_car;
use super::vehicle::Axle;
use crate::error::{QvmError, Result};
use crate::ode::SolverStatus;
use crate::optimize::Bounds;
use crate::paper::law_box;

/// The objective (the mean of the axles' Eq. 24) over the run, and how the run ended; no
/// samples are kept.
///
/// ```
/// use qvm_core::half_car::{half_car_objective, simulate_half_car, HalfCarConfig};
/// let cfg = HalfCarConfig::default();
/// let (f, status) = half_car_objective(&cfg).unwrap();
/// assert!(status.is_success());
/// assert!((f - simulate_half_car(&cfg).unwrap().summary.objective).abs() < 1e-12 * f);
/// ```
pub fn half_car_objective(config: &HalfCarConfig) -> Result<(f64, SolverStatus)> {
    let config = config.clone().validated()?;
    let report = solve_half_car(&config, config.end()?, |_, _, _, _| true)?.0;
    let f = if report.t > 0.0 {
        report.quadrature / report.t
    } else {
        0.0
    };
    Ok((f, report.status))
}

impl AxleSetup {
    /// The names of the axle's tunable parameters (none for a passive axle).
    pub fn parameter_names(&self) -> Vec<&'static str> {
        if self.system.uses_gains() {
            self.law.info.parameters.iter().map(|p| p.name).collect()
        } else {
            Vec::new()
        }
    }

    /// The axle with its tunable parameters set to `x` (a passive axle has none).
    pub fn with_values(&self, x: &[f64]) -> AxleSetup {
        let mut out = self.clone();
        if self.system.uses_gains() {
            out.law.values = x.to_vec();
        }
        out
    }

    /// The axle's tunable parameter values.
    pub fn values(&self) -> Vec<f64> {
        if !self.system.uses_gains() {
            Vec::new()
        } else {
            self.law.values.clone()
        }
    }
}

impl HalfCarConfig {
    /// Both axles' tunable parameters, front first, each named after its axle (`front_bs`).
    pub fn parameter_names(&self) -> Vec<String> {
        Axle::BOTH
            .iter()
            .flat_map(|&a| {
                self.setup(a)
                    .parameter_names()
                    .into_iter()
                    .map(move |n| format!("{}_{n}", a.name()))
            })
            .collect()
    }

    /// Both axles' tunable parameter values, front first.
    pub fn values(&self) -> Vec<f64> {
        [&self.front, &self.rear]
            .iter()
            .flat_map(|s| s.values())
            .collect()
    }

    /// This run with both axles' tunable parameters set to `x`, front first.
    pub fn with_values(&self, x: &[f64]) -> HalfCarConfig {
        let n = self.front.values().len();
        HalfCarConfig {
            front: self.front.with_values(&x[..n]),
            rear: self.rear.with_values(&x[n..]),
            ..self.clone()
        }
    }

    /// The search box of both axles' parameters: each axle's law box, front first.
    pub fn tuning_box(&self) -> Result<Bounds> {
        let (mut lo, mut hi) = (Vec::new(), Vec::new());
        for axle in Axle::BOTH {
            let s = self.setup(axle);
            if s.system.uses_gains() {
                let b =
                    law_box(s.law.info).map_err(|e| e.in_field(&format!("{}.", axle.name())))?;
                lo.extend_from_slice(b.lower());
                hi.extend_from_slice(b.upper());
            }
        }
        if lo.is_empty() {
            return Err(QvmError::Inconsistent {
                field: "system".into(),
                reason: "neither axle has a controller to tune; use active or semi-active".into(),
            });
        }
        Bounds::new(lo, hi)
    }
}
