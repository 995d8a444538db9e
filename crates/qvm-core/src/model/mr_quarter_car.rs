//! A quarter car on an MR damper: the damper's voltage and internal states beside the four
//! of the car, the law's force turned into a command by the damper's inverse model, or an
//! on-off law's switch between no voltage and the most.

use super::control::ControlLaw;
use super::device::DeviceState;
use super::device_states::DeviceStates;
use super::mr_damper::{MrDamper, MrState};
use super::quarter_car::{Mode, QuarterCar, State};
use crate::ode::OdeSystem;
use crate::road::Road;
use nalgebra::SVector;

/// The state `[z_s, z_u, ż_s, ż_u, u, z, y]`: the car's, then the damper's ([`MrState`]).
pub type MrCarState = SVector<f64, 7>;

/// A quarter car whose device is an MR damper. The car is assembled with an actuator that
/// produces the damper's force; the damper's command is the law's force through the inverse
/// model, an on-off law's `max_voltage` while ON and 0 while OFF, or a fixed voltage where no
/// law runs (`passive`).
pub struct MrQuarterCar<'c, 'r, R: Road + ?Sized, L: ControlLaw> {
    /// The car, whose actuator produces the damper's force.
    pub car: &'c QuarterCar<'r, R, L>,
    /// The damper.
    pub damper: MrDamper,
    /// The damper runs at its fixed voltage, not at a law's command.
    pub passive: bool,
}

/// The car's state and the damper's.
#[inline(always)]
pub fn split(y: &MrCarState) -> (State, MrState) {
    (State::new(y[0], y[1], y[2], y[3]), [y[4], y[5], y[6]])
}

impl<R: Road + ?Sized, L: ControlLaw> MrQuarterCar<'_, '_, R, L> {
    /// The force of the damper on the body at `y`, N.
    #[inline(always)]
    pub fn device_force(&self, y: &MrCarState) -> f64 {
        let (x, s) = split(y);
        -self.damper.force(x[0] - x[1], x[2] - x[3], &s)
    }

    /// The command, V, at `(x, mode)` on a road at `road_height`.
    #[inline(always)]
    pub fn command(&self, x: &State, mode: Mode, road_height: f64) -> f64 {
        if self.passive {
            return self.damper.fixed_voltage();
        }
        if self.on_off() {
            return match mode.device {
                DeviceState::On => self.damper.max_voltage,
                _ => 0.0,
            };
        }
        // The law's force on the body; the damper resists with its opposite.
        let wanted = -self.car.commanded_force(x, mode, road_height);
        self.damper.command(wanted, x[0] - x[1], x[2] - x[3])
    }

    /// Whether an on-off law switches the command.
    #[inline(always)]
    fn on_off(&self) -> bool {
        !self.passive && self.car.law.on_off().is_some()
    }

    /// The state at rest at `x` (the damper's voltage where it starts).
    pub fn initial_state(&self, x: &State, road_height: f64) -> MrCarState {
        let mut mode = self.car.initial_mode(0.0, x);
        if self.on_off() {
            // The switch at rest: the product with the damper at no voltage.
            let s = self.damper.at_rest(x[0] - x[1], 0.0);
            let y = MrCarState::from([x[0], x[1], x[2], x[3], s[0], s[1], s[2]]);
            mode = self.initial_mode(0.0, &y);
        }
        let s = self
            .damper
            .at_rest(x[0] - x[1], self.command(x, mode, road_height));
        MrCarState::from([x[0], x[1], x[2], x[3], s[0], s[1], s[2]])
    }
}

impl<R: Road + ?Sized, L: ControlLaw> DeviceStates<7> for MrQuarterCar<'_, '_, R, L> {
    type Road = R;
    type Law = L;

    #[inline(always)]
    fn car(&self) -> &QuarterCar<'_, R, L> {
        self.car
    }

    #[inline(always)]
    fn force(&self, y: &MrCarState) -> f64 {
        self.device_force(y)
    }

    #[inline]
    fn rates(&self, y: &MrCarState, mode: Mode, zr: f64) -> MrCarState {
        let (x, s) = split(y);
        let ds = self
            .damper
            .rates(x[0] - x[1], x[2] - x[3], &s, self.command(&x, mode, zr));
        MrCarState::from([0.0, 0.0, 0.0, 0.0, ds[0], ds[1], ds[2]])
    }

    /// An on-off law's product `a v`, judged with the damper's own force (which the switch
    /// moves only through the command's filter).
    #[inline]
    fn switching(&self, t: f64, y: &MrCarState) -> Option<f64> {
        self.on_off().then(|| {
            let (x, _) = split(y);
            self.car
                .switching_product(t, &x, self.device_force(y), Default::default())
        })
    }
}
