//! Devices: what turns a control law's wish into a force on the body.
//!
//! A passive damper ignores the law; an actuator produces the (limited, lagged, sampled)
//! command; a dissipative semi-active device produces the command while it can (it can only
//! dissipate) and its low state otherwise, switching by a rule ([`super::switching`]) with
//! Filippov sliding on `ż_s = ż_u`; a variable damper produces `-c v` with `c` in its range,
//! clipping a law's force or switching between its ends by an on-off law.

use super::damper::DamperRange;

/// The kind of device between body and wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Device {
    /// The passive damper `D = -F_sh(v)`.
    PassiveDamper,
    /// An actuator: `D` is the command, `+F_a` on the body.
    Actuator,
    /// An actuator applied with the sign printed in Eq. (18), `-F_a` on the body: unstable,
    /// kept to document the sign correction.
    PrintedSignActuator,
    /// A dissipative semi-active device: the command when `D v <= 0` can be produced, the low
    /// state otherwise, Filippov sliding in between.
    Dissipative,
    /// A variable damper `D = -c v`, `c` in its range: a law's force clipped to what it can
    /// produce, or an on-off law's `c_max` / `c_min` with Filippov sliding on its surface.
    VariableDamper(DamperRange),
}

impl Device {
    /// The device's name in tables.
    pub fn name(&self) -> &'static str {
        match self {
            Device::PassiveDamper => "passive damper",
            Device::Actuator => "actuator",
            Device::PrintedSignActuator => "actuator (printed sign)",
            Device::Dissipative => "the paper's on-off damper",
            Device::VariableDamper(_) => "variable damper",
        }
    }

    /// Whether the device follows a control law.
    pub fn uses_law(self) -> bool {
        self != Device::PassiveDamper
    }
}

/// The state of the device.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeviceState {
    /// A device without switching (passive damper, actuator).
    Smooth,
    /// Semi-active high state: the device produces the command.
    On,
    /// Semi-active low state.
    Off,
    /// Semi-active sliding on `ż_s = ż_u` with the equivalent force.
    Sliding,
}

/// All forces at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces {
    /// Spring force `F_s`, N.
    pub spring: f64,
    /// Dynamic tire force `F_t`, N (`g (m_s + m_u)` while the wheel flies, so that the
    /// contact force `F_z = g (m_s + m_u) - F_t` is zero).
    pub tire: f64,
    /// Device force on the body `D`, N (the wheel gets `-D`).
    pub device: f64,
    /// Device state: 1 active/ON, 0 passive/OFF, the ON weight while sliding.
    pub device_on: f64,
}

/// Filippov's equivalent device force that keeps `ż_s = ż_u` (both masses share one
/// acceleration): `D_eq = F_s - F_t m_s / (m_s + m_u)`.
#[inline]
pub fn equivalent_force(spring: f64, tire: f64, ms: f64, total_mass: f64) -> f64 {
    equivalent_force_of(spring, tire, ms, total_mass)
}

/// [`equivalent_force`] in one lane or several.
#[inline(always)]
pub(crate) fn equivalent_force_of<T: crate::ode::Real>(
    spring: T,
    tire: T,
    ms: T,
    total_mass: T,
) -> T {
    spring - tire * ms / total_mass
}

/// The ON weight `λ = (D_eq - D_off) / (D_on - D_off)` of the Filippov combination, in `[0, 1]`.
#[inline]
pub fn on_weight(eq: f64, on: f64, off: f64) -> f64 {
    if on != off {
        ((eq - off) / (on - off)).clamp(0.0, 1.0)
    } else {
        1.0
    }
}
