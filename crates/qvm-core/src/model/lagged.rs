//! A controlled quarter car whose device force follows the command through a first-order lag.

use super::control::ControlLaw;
use super::device_states::{car_state, DeviceStates};
use super::quarter_car::{Mode, QuarterCar};
use crate::road::Road;
use nalgebra::SVector;

/// The state with an actuator lag: `[z_s, z_u, ż_s, ż_u, F]`.
pub type LagState = SVector<f64, 5>;

/// A controlled quarter car whose device force `F` follows the command through a first-order
/// lag, `τ dF/dt = F_cmd - F` (the command saturated and, under sampled control, held). The
/// semi-active device produces `F` when ON and switches on the sign of `F v`.
pub struct LaggedQuarterCar<'c, 'r, R: Road + ?Sized, L: ControlLaw = super::Skyhook> {
    /// The underlying model.
    pub car: &'c QuarterCar<'r, R, L>,
    /// The time constant `τ`, s (> 0).
    pub tau: f64,
}

impl<R: Road + ?Sized, L: ControlLaw> DeviceStates<5> for LaggedQuarterCar<'_, '_, R, L> {
    type Road = R;
    type Law = L;

    #[inline(always)]
    fn car(&self) -> &QuarterCar<'_, R, L> {
        self.car
    }

    #[inline(always)]
    fn force(&self, y: &LagState) -> f64 {
        y[4]
    }

    #[inline]
    fn rates(&self, y: &LagState, mode: Mode, zr: f64) -> LagState {
        let target = self.car.commanded_force(&car_state(y), mode, zr);
        LagState::from([0.0, 0.0, 0.0, 0.0, (target - y[4]) / self.tau])
    }
}
