//! The half car through the door: two corners (`front_`, `rear_`), both axles' parameters,
//! the mean of the axles' Eq. (24) and the linearisation with the rear a wheelbase behind.

use super::VehicleModel;
use crate::analysis::linear_model::LinearModel;
use crate::error::Result;
use crate::half_car::{half_car_linear_model, half_car_objective, Axle, HalfCarConfig};
use crate::ode::SolverStatus;
use crate::optimize::Bounds;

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
}
