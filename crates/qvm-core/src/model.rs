//! The quarter-vehicle model in the paper's four forms.
//!
//! State `x = [z_s, z_u, ż_s, ż_u]` measured from static equilibrium (Eq. 20). Every element
//! force is a *dynamic* force that acts with a minus sign on the body and a plus sign on the
//! wheel, like `F_s` in Eq. (10):
//!
//! ```text
//! m_s z̈_s = -F_s + D            m_u z̈_u = F_s - D - F_t
//! ```
//!
//! where `D` is the force of the damper or actuator **on the body** (the wheel receives `-D`):
//!
//! | system | spring `F_s`, tire `F_t` | device force on the body `D` |
//! |---|---|---|
//! | passive linear (Eq. 10/21) | `k_s d`, `k_t δ` | `-c_sh v` |
//! | passive non-linear (Eq. 15) | Eq. 13, Eq. 12 | `-F_sh = -(c_sh1 v + c_sh2 v^2 sign v)` |
//! | active (Eq. 16-18) | Eq. 13, Eq. 12 | `F_a = -b_s ż_s + b_u ż_u` |
//! | semi-active on-off skyhook (Eq. 19/22) | Eq. 13, Eq. 12 | `F_a` if `F_a F_sh <= 0` (ON), else `-F_sh` (OFF) |
//!
//! with `d = z_s - z_u`, `v = ż_s - ż_u`, `δ = z_u - z_r`.
//!
//! **The sign of `F_a`.** The paper prints `m_s z̈_s = -F_s - F_a` (Eq. 18 and 22). Taken
//! literally that feeds `+b_s ż_s` back to the body, which is negative damping: at the paper's
//! own optimum (`b_s = 841`, `b_u = 2512`) the linearised system has an eigenvalue with real part
//! about +33 1/s and blows up. Here `F_a` acts `+F_a` on the body, so the body receives the
//! skyhook force `-b_s ż_s` of Fig. 3, the system is stable, and the paper's switching rule
//! `F_a F_sh <= 0` becomes exactly "a damper can produce this force" (`D v <= 0`). The printed
//! sign stays available as [`SystemKind::ActivePrintedSign`] to show the instability.
//!
//! **Sliding.** The semi-active right-hand side jumps on the surface `F_a v = 0`. Crossings are
//! located and restarted (see [`crate::ode`]). On `v = 0` both vector fields can push the state
//! onto the surface; the device then locks the suspension and the force is Filippov's equivalent
//! control `D_eq = F_s - F_t m_s / (m_s + m_u)` (both masses share one acceleration), which lies
//! between the OFF force (0 at `v = 0`) and the ON force `F_a` for as long as sliding lasts. The
//! ON weight `λ = (D_eq - D_off)/(D_on - D_off)` is reported as `device_on`.

use crate::error::{require_non_negative, QvmError, Result};
use crate::ode::OdeSystem;
use crate::road::Road;
use crate::vehicle::{Vehicle, G};
use nalgebra::{Matrix4, SVector};

/// The state `[z_s, z_u, ż_s, ż_u]`.
pub type State = SVector<f64, 4>;

/// Which suspension system.
///
/// ```
/// use qvm_core::SystemKind;
/// let s: SystemKind = "semi-active".parse().unwrap();
/// assert_eq!(s, SystemKind::SemiActive);
/// assert_eq!(s.name(), "semi-active");
/// assert!("hydro".parse::<SystemKind>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SystemKind {
    /// Passive, linear spring, damper and tire (Eq. 10).
    PassiveLinear,
    /// Passive, non-linear spring, damper and tire (Eq. 15).
    Passive,
    /// Active skyhook actuator `F_a` (Eq. 16), `+F_a` on the body.
    Active,
    /// Semi-active on-off skyhook (Eq. 19).
    SemiActive,
    /// The active law with the sign printed in Eq. (18), `-F_a` on the body: unstable, kept to
    /// document the sign correction.
    ActivePrintedSign,
}

impl SystemKind {
    /// All systems with their names.
    pub const ALL: [SystemKind; 5] = [
        SystemKind::PassiveLinear,
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
        SystemKind::ActivePrintedSign,
    ];

    /// The name used by the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            SystemKind::PassiveLinear => "passive-linear",
            SystemKind::Passive => "passive",
            SystemKind::Active => "active",
            SystemKind::SemiActive => "semi-active",
            SystemKind::ActivePrintedSign => "active-printed-sign",
        }
    }

    /// Whether the controller gains `b_s`, `b_u` matter.
    pub fn uses_gains(self) -> bool {
        matches!(
            self,
            SystemKind::Active | SystemKind::SemiActive | SystemKind::ActivePrintedSign
        )
    }
}

impl std::str::FromStr for SystemKind {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        let s = s.replace('_', "-");
        SystemKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "system".into(),
                name: s.clone(),
                expected: SystemKind::ALL.map(|k| k.name()).join(", "),
            })
    }
}

impl std::fmt::Display for SystemKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Skyhook gains `b_s`, `b_u` of Eq. (16), N s/m.
///
/// ```
/// let g = qvm_core::Gains::new(841.0, 2512.0).unwrap();
/// assert_eq!(g, qvm_core::Gains::paper_best());
/// assert!(qvm_core::Gains::new(-5.0, 0.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Body skyhook gain `b_s`.
    pub bs: f64,
    /// Wheel skyhook gain `b_u`.
    pub bu: f64,
}

impl Gains {
    /// Validated gains: finite and `>= 0`.
    pub fn new(bs: f64, bu: f64) -> Result<Self> {
        Ok(Gains {
            bs: require_non_negative("bs", bs)?,
            bu: require_non_negative("bu", bu)?,
        })
    }

    /// The paper's best optimum (Table 2, 2nd option): `b_s = 841`, `b_u = 2512`.
    pub fn paper_best() -> Self {
        Gains {
            bs: 841.0,
            bu: 2512.0,
        }
    }
}

/// The state of the device (damper or actuator).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Device {
    /// A device without switching (passive damper, active actuator).
    Smooth,
    /// Semi-active high state: the device produces `F_a`.
    On,
    /// Semi-active low state: the passive non-linear damper.
    Off,
    /// Semi-active sliding on `ż_s = ż_u` with the equivalent force.
    Sliding,
}

/// The discrete mode of the model: the device state, whether the wheel is in the air
/// (unilateral tire), and a sampled controller's held command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// The device state.
    pub device: Device,
    /// The wheel has left the road (unilateral tire only).
    pub airborne: bool,
    /// The skyhook command `F_a` held since the last controller sample (sampled control only).
    pub held: f64,
    /// Index of the last controller sample.
    pub sample: u64,
}

/// What the paper's ideal actuator leaves out.
///
/// ```
/// let a = qvm_core::model::Actuator::default();
/// assert!(a.force_limit.is_infinite() && a.sample_rate.is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    /// Largest force magnitude the actuator (active) or the controllable damper (semi-active,
    /// ON) produces, N; the command saturates there.
    pub force_limit: f64,
    /// The controller samples the state at this rate (Hz) and holds its command between
    /// samples (zero-order hold); each sample instant is located as an event. `None`: continuous.
    pub sample_rate: Option<f64>,
    /// Semi-active low (OFF) state `(c1, c2)` of `c1 v + c2 v |v|`, when it differs from the
    /// passive damper `(c_sh1, c_sh2)`.
    pub low_damping: Option<(f64, f64)>,
    /// Time constant `τ` of a first-order lag between the command and the device force
    /// (`τ dF/dt = F_cmd - F`, a fifth state), s; 0 for none.
    pub lag: f64,
}

impl Default for Actuator {
    fn default() -> Self {
        Actuator {
            force_limit: f64::INFINITY,
            sample_rate: None,
            low_damping: None,
            lag: 0.0,
        }
    }
}

impl Actuator {
    /// Check the settings; the error names the field.
    pub fn validated(self) -> Result<Self> {
        if self.force_limit.is_nan() || self.force_limit <= 0.0 {
            return Err(QvmError::invalid(
                "force_limit",
                self.force_limit,
                "must be greater than 0 (infinite for no limit)",
            ));
        }
        if let Some(fs) = self.sample_rate {
            crate::error::require_positive("sample_rate", fs)?;
        }
        require_non_negative("lag", self.lag)?;
        if let Some((c1, c2)) = self.low_damping {
            require_non_negative("low_damping", c1)?;
            require_non_negative("low_damping", c2)?;
        }
        Ok(self)
    }
}

impl Mode {
    /// A smooth device with the wheel on the road.
    pub const SMOOTH: Mode = Mode {
        device: Device::Smooth,
        airborne: false,
        held: 0.0,
        sample: 0,
    };

    fn with(self, device: Device) -> Mode {
        Mode { device, ..self }
    }
}

/// How the tire meets the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireContact {
    /// The paper's tire: it can pull on the road (`F_z < 0` is reported as contact loss).
    #[default]
    Bilateral,
    /// The tire cannot pull: when `F_z` would drop below zero the wheel leaves the road and
    /// flies (no tire force) until the tire touches down again at its free length.
    Unilateral,
}

impl std::str::FromStr for TireContact {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "bilateral" => Ok(TireContact::Bilateral),
            "unilateral" => Ok(TireContact::Unilateral),
            _ => Err(QvmError::UnknownName {
                kind: "tire contact".into(),
                name: s.into(),
                expected: "bilateral, unilateral".into(),
            }),
        }
    }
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

/// A quarter vehicle on a road: the right-hand side and its derived outputs.
///
/// ```
/// use qvm_core::{model::QuarterCar, road::Flat, Gains, SystemKind, Vehicle};
/// let car = QuarterCar::new(SystemKind::Passive, Vehicle::paper(), Gains::paper_best(), &Flat);
/// let f = car.forces(0.0, &[0.01, 0.0, 0.0, 0.0].into(), qvm_core::Mode::SMOOTH);
/// assert!((f.spring - (15302.0 * 0.01 + 2728.0 * 1e-6)).abs() < 1e-12);
/// ```
#[derive(Clone, Copy)]
pub struct QuarterCar<'r, R: Road + ?Sized> {
    /// The system form.
    kind: SystemKind,
    /// The vehicle.
    vehicle: Vehicle,
    /// `1/m_s`, `1/m_u`, `1/(m_s + m_u)` (the right-hand side multiplies).
    inv_mass: [f64; 3],
    /// The controller gains.
    pub gains: Gains,
    /// The road.
    pub road: &'r R,
    /// The weight `α` of the wheel acceleration in the objective (Eq. 24).
    pub alpha: f64,
    /// Bilateral (the paper's) or unilateral tire.
    pub tire_contact: TireContact,
    /// Tire deflection `δ0` at which the dynamic tire force equals the static load (the
    /// tire's free length), m.
    liftoff_deflection: f64,
    /// Actuator limits, sampling and the semi-active low state.
    pub actuator: Actuator,
}

impl<'r, R: Road + ?Sized> QuarterCar<'r, R> {
    /// A model with the objective weight `α = 5`.
    pub fn new(kind: SystemKind, vehicle: Vehicle, gains: Gains, road: &'r R) -> Self {
        let mut car = QuarterCar {
            kind,
            vehicle,
            inv_mass: [
                1.0 / vehicle.ms,
                1.0 / vehicle.mu,
                1.0 / vehicle.total_mass(),
            ],
            gains,
            road,
            alpha: 5.0,
            tire_contact: TireContact::Bilateral,
            liftoff_deflection: 0.0,
            actuator: Actuator::default(),
        };
        car.liftoff_deflection = car.free_length_deflection();
        car
    }

    /// The system form.
    pub fn kind(&self) -> SystemKind {
        self.kind
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// Tire deflection `δ0` at which the dynamic tire force equals the static load (the
    /// tire's free length), m: where a unilateral tire leaves and meets the road.
    pub fn liftoff_deflection(&self) -> f64 {
        self.liftoff_deflection
    }

    /// With the objective weight `α`.
    pub fn with_alpha(mut self, alpha: f64) -> Self {
        self.alpha = alpha;
        self
    }

    /// With actuator limits, sampling or a semi-active low state.
    pub fn with_actuator(mut self, actuator: Actuator) -> Self {
        self.actuator = actuator;
        self
    }

    /// The force the controller commands: `F_a` (held between samples under sampled control),
    /// saturated at the force limit.
    #[inline]
    pub fn commanded_force(&self, x: &State, mode: Mode) -> f64 {
        let f = if self.actuator.sample_rate.is_some() {
            mode.held
        } else {
            self.skyhook_force(x[2], x[3])
        };
        f.clamp(-self.actuator.force_limit, self.actuator.force_limit)
    }

    /// The force the device produces when it follows its command: the lag state if any.
    #[inline]
    fn device_command(&self, x: &State, mode: Mode, lagged: Option<f64>) -> f64 {
        lagged.unwrap_or_else(|| self.commanded_force(x, mode))
    }

    /// The semi-active OFF force on the body at relative velocity `rel`.
    #[inline]
    fn off_force(&self, rel: f64) -> f64 {
        match self.actuator.low_damping {
            Some((c1, c2)) => -(c1 * rel + c2 * rel * rel.abs()),
            None => -self.damper_force(rel),
        }
    }

    /// With a unilateral or bilateral tire.
    pub fn with_tire_contact(mut self, contact: TireContact) -> Self {
        self.tire_contact = contact;
        self
    }

    /// Solve `F_t(δ0) = g (m_s + m_u)` by Newton's method from the linear estimate.
    fn free_length_deflection(&self) -> f64 {
        let load = self.vehicle.static_tire_load();
        let v = &self.vehicle;
        let k = if self.kind == SystemKind::PassiveLinear {
            v.kt
        } else {
            v.kt1
        };
        let mut d = load / k;
        for _ in 0..50 {
            let slope = match self.kind {
                SystemKind::PassiveLinear => v.kt,
                _ => v.kt1 + 2.0 * v.kt2 * d - 3.0 * v.kt3 * d * d,
            };
            let step = (self.tire_force(d) - load) / slope;
            d -= step;
            if step.abs() <= 1e-15 * d.abs() {
                break;
            }
        }
        d
    }

    /// Spring force `F_s(d)` (Eq. 8 or 13).
    #[inline]
    pub fn spring_force(&self, d: f64) -> f64 {
        let v = &self.vehicle;
        match self.kind {
            SystemKind::PassiveLinear => v.ks * d,
            _ => v.ks1 * d + v.ks2 * d * d * d,
        }
    }

    /// Dynamic tire force `F_t(δ)` (Eq. 7 or 12).
    #[inline]
    pub fn tire_force(&self, delta: f64) -> f64 {
        let v = &self.vehicle;
        match self.kind {
            SystemKind::PassiveLinear => v.kt * delta,
            _ => delta * (v.kt1 + delta * (v.kt2 - v.kt3 * delta)),
        }
    }

    /// Vertical contact force on the road `F_z = g (m_s + m_u) - F_t` for the dynamic tire force
    /// `tire_force` (negative: the tire would pull).
    #[inline(always)]
    pub fn contact_force(&self, tire_force: f64) -> f64 {
        self.vehicle.static_tire_load() - tire_force
    }

    /// Damper force `F_sh(v)` (Eq. 9 or 14).
    #[inline]
    pub fn damper_force(&self, rel: f64) -> f64 {
        let v = &self.vehicle;
        match self.kind {
            SystemKind::PassiveLinear => v.csh * rel,
            _ => v.csh1 * rel + v.csh2 * rel * rel.abs(),
        }
    }

    /// Skyhook force `F_a = -b_s ż_s + b_u ż_u` (Eq. 16).
    #[inline]
    pub fn skyhook_force(&self, vs: f64, vu: f64) -> f64 {
        -self.gains.bs * vs + self.gains.bu * vu
    }

    /// Filippov's equivalent device force that keeps `ż_s = ż_u`.
    #[inline]
    fn equivalent_force(&self, spring: f64, tire: f64) -> f64 {
        spring - tire * self.vehicle.ms / self.vehicle.total_mass()
    }

    /// All forces at `(t, x)` in `mode`.
    pub fn forces(&self, t: f64, x: &State, mode: Mode) -> Forces {
        self.forces_on_road(x, mode, self.road.height(t))
    }

    /// All forces at state `x` in `mode` with the road at height `zr`.
    #[inline]
    pub fn forces_on_road(&self, x: &State, mode: Mode, zr: f64) -> Forces {
        self.forces_lagged(x, mode, zr, None)
    }

    /// As [`QuarterCar::forces_on_road`], with the device's force given by an actuator-lag
    /// state instead of the command, when `lagged` is set.
    #[inline(always)]
    pub fn forces_lagged(&self, x: &State, mode: Mode, zr: f64, lagged: Option<f64>) -> Forces {
        let spring = self.spring_force(x[0] - x[1]);
        let tire = if mode.airborne {
            self.vehicle.static_tire_load()
        } else {
            self.tire_force(x[1] - zr)
        };
        let rel = x[2] - x[3];
        let (device, device_on) = match (self.kind, mode.device) {
            (SystemKind::PassiveLinear | SystemKind::Passive, _) => (-self.damper_force(rel), 0.0),
            (SystemKind::Active, _) => (self.device_command(x, mode, lagged), 1.0),
            (SystemKind::ActivePrintedSign, _) => (-self.skyhook_force(x[2], x[3]), 1.0),
            (SystemKind::SemiActive, Device::Off) => (self.off_force(rel), 0.0),
            (SystemKind::SemiActive, Device::Sliding) => {
                let eq = self.equivalent_force(spring, tire);
                let on = self.device_command(x, mode, lagged);
                let off = self.off_force(rel);
                let lambda = if on != off {
                    ((eq - off) / (on - off)).clamp(0.0, 1.0)
                } else {
                    1.0
                };
                (eq, lambda)
            }
            (SystemKind::SemiActive, _) => (self.device_command(x, mode, lagged), 1.0),
        };
        Forces {
            spring,
            tire,
            device,
            device_on,
        }
    }

    /// The linearisation `ẋ = A x + b z_r` about equilibrium (Eq. 21 for the passive linear
    /// system; the active laws are linear in the velocities). `None` for the semi-active system.
    ///
    /// ```
    /// use qvm_core::{model::QuarterCar, road::Flat, Gains, SystemKind, Vehicle};
    /// let car = QuarterCar::new(SystemKind::PassiveLinear, Vehicle::paper(), Gains::paper_best(), &Flat);
    /// let (a, b) = car.linearisation().unwrap();
    /// assert_eq!(a[(2, 0)], -55227.0 / 295.0);
    /// assert_eq!(b[3], 201441.0 / 39.0);
    /// ```
    pub fn linearisation(&self) -> Option<(Matrix4<f64>, SVector<f64, 4>)> {
        let v = &self.vehicle;
        let (ks, kt) = match self.kind {
            SystemKind::PassiveLinear => (v.ks, v.kt),
            _ => (v.ks1, v.kt1),
        };
        // Device force on the body as D = ds * ż_s + du * ż_u.
        let (ds, du) = match self.kind {
            SystemKind::PassiveLinear => (-v.csh, v.csh),
            SystemKind::Passive => (-v.csh1, v.csh1),
            SystemKind::Active => (-self.gains.bs, self.gains.bu),
            SystemKind::ActivePrintedSign => (self.gains.bs, -self.gains.bu),
            SystemKind::SemiActive => return None,
        };
        let (ms, mu) = (v.ms, v.mu);
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            -ks / ms, ks / ms, ds / ms, du / ms,
            ks / mu, -(ks + kt) / mu, -ds / mu, -du / mu,
        );
        Some((a, SVector::from([0.0, 0.0, 0.0, kt / mu])))
    }

    /// Body and wheel accelerations `(z̈_s, z̈_u)` from the forces (equal while sliding).
    #[inline]
    pub fn accelerations(&self, forces: &Forces, mode: Mode) -> (f64, f64) {
        let [inv_ms, inv_mu, inv_total] = self.inv_mass;
        if mode.device == Device::Sliding {
            let a = -forces.tire * inv_total;
            (a, a)
        } else {
            (
                (-forces.spring + forces.device) * inv_ms,
                (forces.spring - forces.device - forces.tire) * inv_mu,
            )
        }
    }
}

impl<R: Road + ?Sized> QuarterCar<'_, R> {
    /// The device's guard: positive while `device` is valid.
    #[inline(always)]
    fn device_guard(&self, t: f64, x: &State, mode: Mode, lagged: Option<f64>) -> Option<f64> {
        if mode.device == Device::Smooth {
            None
        } else {
            self.switching_guard(t, x, mode, lagged)
        }
    }

    /// The semi-active device's guard (ON, OFF or sliding).
    fn switching_guard(&self, t: f64, x: &State, mode: Mode, lagged: Option<f64>) -> Option<f64> {
        let rel = x[2] - x[3];
        let fa = self.device_command(x, mode, lagged);
        match mode.device {
            Device::Smooth => None,
            Device::On => Some(-fa * rel),
            Device::Off => Some(fa * rel),
            Device::Sliding => {
                let f = self.forces_lagged(x, mode, self.road.height(t), lagged);
                let off = self.off_force(rel);
                Some(-(f.device - off) * (f.device - fa))
            }
        }
    }

    /// The tire's guard: the contact force on the road, or the lift above the free length.
    #[inline]
    fn contact_guard(&self, t: f64, x: &State, mode: Mode) -> Option<f64> {
        if self.tire_contact == TireContact::Bilateral {
            return None;
        }
        let delta = x[1] - self.road.height(t);
        Some(if mode.airborne {
            delta - self.liftoff_deflection
        } else {
            self.contact_force(self.tire_force(delta))
        })
    }

    /// The controller's next sample instant, when it samples.
    #[inline]
    fn sample_guard(&self, t: f64, mode: Mode) -> Option<f64> {
        self.actuator
            .sample_rate
            .map(|fs| (mode.sample + 1) as f64 / fs - t)
    }

    fn device_transition(&self, t: f64, x: &State, mode: Mode, lagged: Option<f64>) -> Device {
        let rel = x[2] - x[3];
        let fa = self.device_command(x, mode, lagged);
        let off = self.off_force(rel);
        let eq = self
            .forces_lagged(x, mode.with(Device::Sliding), self.road.height(t), lagged)
            .device;
        match mode.device {
            Device::Sliding => {
                if (eq - fa).abs() <= (eq - off).abs() {
                    Device::On
                } else {
                    Device::Off
                }
            }
            Device::On | Device::Off => {
                // Which factor of F_a * v changed sign? Compare each to its own scale.
                let v_scale = x[2].abs() + x[3].abs();
                let f_scale = self.gains.bs * x[2].abs() + self.gains.bu * x[3].abs();
                let rel_small = rel.abs() * f_scale <= fa.abs() * v_scale;
                if rel_small && (eq - off) * (eq - fa) < 0.0 {
                    return Device::Sliding;
                }
                let product = fa * rel;
                // On the surface itself (product exactly 0) the crossing flips the mode.
                let flipped = if mode.device == Device::On {
                    Device::Off
                } else {
                    Device::On
                };
                if product < 0.0 {
                    Device::On
                } else if product > 0.0 {
                    Device::Off
                } else {
                    flipped
                }
            }
            Device::Smooth => Device::Smooth,
        }
    }
}

impl<R: Road + ?Sized> QuarterCar<'_, R> {
    /// Whether any of the guards of [`QuarterCar::guard_lagged`] exists in `mode`: the
    /// semi-active device's, the unilateral tire's, the sampling controller's.
    #[inline(always)]
    fn any_guard(&self, mode: Mode) -> bool {
        mode.device != Device::Smooth
            || self.tire_contact == TireContact::Unilateral
            || self.actuator.sample_rate.is_some()
    }

    /// Guard `which` (device, tire contact, controller sample).
    #[inline(always)]
    pub(crate) fn guard_lagged(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        which: usize,
        lagged: Option<f64>,
    ) -> Option<f64> {
        match which {
            0 => self.device_guard(t, x, mode, lagged),
            1 => self.contact_guard(t, x, mode),
            2 => self.sample_guard(t, mode),
            _ => None,
        }
    }

    /// The mode after guard `which` crossed.
    pub(crate) fn transition_lagged(
        &self,
        t: f64,
        x: &State,
        mode: Mode,
        which: usize,
        lagged: Option<f64>,
    ) -> Mode {
        let mut next = mode;
        match which {
            0 => next.device = self.device_transition(t, x, mode, lagged),
            1 => next.airborne = !mode.airborne,
            _ => {
                // A controller sample: hold the new command and re-decide the device state.
                next.sample += 1;
                next.held = self.skyhook_force(x[2], x[3]);
                if self.kind == SystemKind::SemiActive
                    && self
                        .device_guard(t, x, next, lagged)
                        .is_some_and(|g| g < 0.0)
                {
                    next.device = self.device_transition(t, x, next, lagged);
                }
            }
        }
        next
    }
}

impl<R: Road + ?Sized> OdeSystem<4> for QuarterCar<'_, R> {
    type Mode = Mode;

    fn initial_mode(&self, t: f64, x: &State) -> Mode {
        let device = match self.kind {
            SystemKind::SemiActive => {
                let fa = self.skyhook_force(x[2], x[3]);
                if fa * (x[2] - x[3]) <= 0.0 {
                    Device::On
                } else {
                    Device::Off
                }
            }
            _ => Device::Smooth,
        };
        let airborne = self.tire_contact == TireContact::Unilateral
            && x[1] - self.road.height(t) > self.liftoff_deflection;
        Mode {
            device,
            airborne,
            held: self.skyhook_force(x[2], x[3]),
            sample: 0,
        }
    }

    #[inline]
    fn rhs(&self, t: f64, x: &State, mode: Mode) -> State {
        self.rhs_monitor(t, x, mode).0
    }

    #[inline]
    fn integrand(&self, _t: f64, _x: &State, dx: &State, _mode: Mode) -> f64 {
        // ((z̈_s/g)^2 + α (z̈_u/g)^2), with one multiplication by 1/g^2.
        (dx[2] * dx[2] + self.alpha * dx[3] * dx[3]) * (1.0 / (G * G))
    }

    #[inline(always)]
    fn has_guards(&self, mode: Mode) -> bool {
        self.any_guard(mode)
    }

    #[inline(always)]
    fn guard(&self, t: f64, x: &State, mode: Mode, which: usize) -> Option<f64> {
        self.guard_lagged(t, x, mode, which, None)
    }

    fn transition(&self, t: f64, x: &State, mode: Mode, which: usize) -> Mode {
        self.transition_lagged(t, x, mode, which, None)
    }

    fn project(&self, _t: f64, x: &State, mode: Mode) -> State {
        if mode.device == Device::Sliding {
            // Lock the suspension, conserving momentum.
            let v = &self.vehicle;
            let w = (v.ms * x[2] + v.mu * x[3]) / v.total_mass();
            State::new(x[0], x[1], w, w)
        } else {
            *x
        }
    }

    fn monitor(&self, t: f64, x: &State, _mode: Mode) -> Option<f64> {
        // Vertical contact force F_z = g (m_s + m_u) - F_t of the bilateral tire; a unilateral
        // tire never pulls, its flights are the mode changes instead.
        (self.tire_contact == TireContact::Bilateral)
            .then(|| self.contact_force(self.tire_force(x[1] - self.road.height(t))))
    }

    #[inline(always)]
    fn rhs_monitor(&self, t: f64, x: &State, mode: Mode) -> (State, f64) {
        self.rhs_monitor_input(t, x, mode, self.road.height(t))
    }

    #[inline(always)]
    fn inputs(&self, ts: &[f64], out: &mut [f64]) {
        self.road.heights(ts, out);
    }

    #[inline(always)]
    fn rhs_input(&self, t: f64, x: &State, mode: Mode, zr: f64) -> State {
        self.rhs_monitor_input(t, x, mode, zr).0
    }

    #[inline(always)]
    fn rhs_monitor_input(&self, _t: f64, x: &State, mode: Mode, zr: f64) -> (State, f64) {
        let forces = self.forces_on_road(x, mode, zr);
        let (a_s, a_u) = self.accelerations(&forces, mode);
        // The contact force, the monitor of the bilateral tire (a unilateral tire has none, and
        // the value goes unused).
        let contact = self.contact_force(forces.tire);
        (State::new(x[2], x[3], a_s, a_u), contact)
    }
}

/// The state with an actuator lag: `[z_s, z_u, ż_s, ż_u, F]`.
pub type LagState = SVector<f64, 5>;

/// A controlled quarter car whose device force `F` follows the command through a first-order
/// lag, `τ dF/dt = F_cmd - F` (the command saturated and, under sampled control, held). The
/// semi-active device produces `F` when ON and switches on the sign of `F v`.
pub struct LaggedQuarterCar<'c, 'r, R: Road + ?Sized> {
    /// The underlying model.
    pub car: &'c QuarterCar<'r, R>,
    /// The time constant `τ`, s (> 0).
    pub tau: f64,
}

fn split(y: &LagState) -> (State, f64) {
    (State::new(y[0], y[1], y[2], y[3]), y[4])
}

impl<R: Road + ?Sized> OdeSystem<5> for LaggedQuarterCar<'_, '_, R> {
    type Mode = Mode;

    fn initial_mode(&self, t: f64, y: &LagState) -> Mode {
        self.car.initial_mode(t, &split(y).0)
    }

    #[inline]
    fn rhs(&self, t: f64, y: &LagState, mode: Mode) -> LagState {
        self.rhs_input(t, y, mode, self.car.road.height(t))
    }

    #[inline]
    fn inputs(&self, ts: &[f64], out: &mut [f64]) {
        self.car.road.heights(ts, out);
    }

    #[inline]
    fn rhs_monitor_input(&self, _t: f64, y: &LagState, mode: Mode, zr: f64) -> (LagState, f64) {
        let (x, f) = split(y);
        let forces = self.car.forces_lagged(&x, mode, zr, Some(f));
        let (a_s, a_u) = self.car.accelerations(&forces, mode);
        let target = self.car.commanded_force(&x, mode);
        // The contact force from the same forces, as the quarter car's own monitor.
        let contact = self.car.contact_force(forces.tire);
        (
            LagState::from([x[2], x[3], a_s, a_u, (target - f) / self.tau]),
            contact,
        )
    }

    #[inline]
    fn rhs_input(&self, t: f64, y: &LagState, mode: Mode, zr: f64) -> LagState {
        self.rhs_monitor_input(t, y, mode, zr).0
    }

    fn integrand(&self, t: f64, y: &LagState, dy: &LagState, mode: Mode) -> f64 {
        let dx = State::new(dy[0], dy[1], dy[2], dy[3]);
        self.car.integrand(t, &split(y).0, &dx, mode)
    }

    fn has_guards(&self, mode: Mode) -> bool {
        self.car.any_guard(mode)
    }

    fn guard(&self, t: f64, y: &LagState, mode: Mode, which: usize) -> Option<f64> {
        let (x, f) = split(y);
        self.car.guard_lagged(t, &x, mode, which, Some(f))
    }

    fn transition(&self, t: f64, y: &LagState, mode: Mode, which: usize) -> Mode {
        let (x, f) = split(y);
        self.car.transition_lagged(t, &x, mode, which, Some(f))
    }

    fn project(&self, t: f64, y: &LagState, mode: Mode) -> LagState {
        let (x, f) = split(y);
        let p = self.car.project(t, &x, mode);
        LagState::from([p[0], p[1], p[2], p[3], f])
    }

    fn monitor(&self, t: f64, y: &LagState, mode: Mode) -> Option<f64> {
        self.car.monitor(t, &split(y).0, mode)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::MAX_GUARDS;
    use crate::road::BumpSequence;

    /// `any_guard` may only say `false` when every guard is absent: the solver then skips them.
    #[test]
    fn any_guard_is_false_only_without_guards() {
        let road = BumpSequence::paper();
        let x = State::new(0.01, 0.005, 0.2, -0.1);
        for kind in SystemKind::ALL {
            for contact in [TireContact::Bilateral, TireContact::Unilateral] {
                for sample_rate in [None, Some(200.0)] {
                    let car = QuarterCar::new(kind, Vehicle::paper(), Gains::paper_best(), &road)
                        .with_tire_contact(contact)
                        .with_actuator(Actuator {
                            sample_rate,
                            ..Actuator::default()
                        });
                    for device in [Device::Smooth, Device::On, Device::Off, Device::Sliding] {
                        for airborne in [false, true] {
                            let mode = Mode {
                                device,
                                airborne,
                                held: 10.0,
                                sample: 3,
                            };
                            let some = (0..MAX_GUARDS)
                                .any(|w| car.guard_lagged(0.6, &x, mode, w, None).is_some());
                            assert_eq!(car.any_guard(mode), some, "{kind:?} {contact:?} {mode:?}");
                        }
                    }
                }
            }
        }
    }
}
