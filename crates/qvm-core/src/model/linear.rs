//! The linearisation `ẋ = A x + b z_r` of a quarter car about equilibrium.

use super::control::ControlLaw;
use super::device::Device;
use super::quarter_car::QuarterCar;
use crate::road::Road;
use nalgebra::{Matrix4, SVector};

impl<R: Road + ?Sized, L: ControlLaw> QuarterCar<'_, R, L> {
    /// The linearisation `ẋ = A x + b z_r` about equilibrium (Eq. 21 for the passive linear
    /// system; an actuator with a linear law is linear state feedback). `None` for a
    /// semi-active device or a non-linear law.
    ///
    /// ```
    /// use qvm_core::{model::QuarterCar, road::Flat, Gains, SystemKind, Vehicle};
    /// let car = QuarterCar::new(SystemKind::PassiveLinear, Vehicle::paper(), Gains::paper_best(), &Flat);
    /// let (a, b) = car.linearisation().unwrap();
    /// assert_eq!(a[(2, 0)], -55227.0 / 295.0);
    /// assert_eq!(b[3], 201441.0 / 39.0);
    /// ```
    pub fn linearisation(&self) -> Option<(Matrix4<f64>, SVector<f64, 4>)> {
        let (ks, kt) = self.elements().linear_rates();
        // The device force on the body as D = k · x + k_r z_r.
        let (k, kr) = match self.device() {
            Device::PassiveDamper => {
                let c = self.elements().linear_damping();
                ([0.0, 0.0, -c, c], 0.0)
            }
            Device::Actuator => {
                let l = self.law.linear_feedback()?;
                (l.state, l.road)
            }
            Device::PrintedSignActuator => {
                let l = self.law.linear_feedback()?;
                (l.state.map(|ki| -ki), -l.road)
            }
            Device::Dissipative | Device::VariableDamper(_) => return None,
        };
        let v = self.vehicle();
        let (ms, mu) = (v.ms, v.mu);
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            (-ks + k[0]) / ms, (ks + k[1]) / ms, k[2] / ms, k[3] / ms,
            (ks - k[0]) / mu, (-(ks + kt) - k[1]) / mu, -k[2] / mu, -k[3] / mu,
        );
        Some((a, SVector::from([0.0, 0.0, kr / ms, (kt - kr) / mu])))
    }
}
