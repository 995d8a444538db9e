//! The half car through the door: two corners (`front_`, `rear_`), both axles' parameters,
//! the mean of the axles' Eq. (24) and the linearisation with the rear a wheelbase behind.

use super::VehicleModel;
use crate::analysis::linear_model::LinearModel;
use crate::error::{QvmError, Result};
use crate::half_car::{
    half_car_linear_model, half_car_objective, simulate_half_car, Axle, AxleSetup, HalfCarConfig,
};
use crate::model::laws::LawSpec;
use crate::ode::SolverStatus;
use crate::optimize::Bounds;
use crate::road::RoadInput;
use crate::{Gains, SystemKind};

impl VehicleModel for HalfCarConfig {
    fn name(&self) -> &'static str {
        "half-car"
    }

    fn corners(&self) -> Vec<&'static str> {
        Axle::BOTH.iter().map(|a| a.name()).collect()
    }

    fn check(&self) -> Result<()> {
        self.clone().validated().map(|_| ())
    }

    fn parameter_names(&self) -> Vec<String> {
        HalfCarConfig::parameter_names(self)
    }

    fn values(&self) -> Vec<f64> {
        HalfCarConfig::values(self)
    }

    fn tuning_box(&self) -> Result<Bounds> {
        HalfCarConfig::tuning_box(self)
    }

    fn objective_at(&self, x: &[f64]) -> Result<(f64, SolverStatus)> {
        half_car_objective(&self.with_values(x))
    }

    fn linear_model(&self) -> Result<LinearModel> {
        half_car_linear_model(self)
    }

    fn actuated(&self) -> Result<LinearModel> {
        let axle = AxleSetup {
            system: SystemKind::Active,
            law: LawSpec::skyhook(Gains::new(0.0, 0.0)?),
            ..Default::default()
        };
        half_car_linear_model(&HalfCarConfig {
            front: axle.clone(),
            rear: axle,
            ..self.clone()
        })
    }

    fn wheel_roads(&self) -> Result<(Vec<RoadInput>, f64)> {
        Ok((
            Axle::BOTH
                .iter()
                .map(|&a| self.road_of(a))
                .collect::<Result<_>>()?,
            self.end()?,
        ))
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn passive_travel(&self, dt_out: f64) -> Result<f64> {
        let passive = HalfCarConfig {
            front: AxleSetup::default(),
            rear: AxleSetup::default(),
            dt_out,
            ..self.clone()
        };
        let run = simulate_half_car(&passive)?;
        if !run.summary.status.is_success() {
            return Err(QvmError::Numerical {
                reason: format!(
                    "the passive run that sets the default travel limit failed: {}",
                    run.summary.explain(&passive.solver)
                ),
            });
        }
        Ok(run
            .summary
            .axles
            .iter()
            .map(|a| a.peak_travel)
            .fold(0.0, f64::max))
    }
}
