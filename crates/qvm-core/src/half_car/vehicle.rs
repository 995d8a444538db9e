//! The half car's parameters: a body with mass, pitch inertia and two axle positions, and per
//! axle the quarter car's wheel, spring, damper and tire.

use crate::error::{require_physical, QvmError, Result};
use crate::vehicle::Vehicle;

/// Front or rear.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axle {
    /// The front axle, `a` ahead of the centre of mass; it meets the road first.
    Front,
    /// The rear axle, `b` behind the centre of mass.
    Rear,
}

impl Axle {
    /// Both, front first.
    pub const BOTH: [Axle; 2] = [Axle::Front, Axle::Rear];

    /// `"front"` or `"rear"`, the prefix of the axle's output columns.
    pub fn name(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }

    /// 0 for the front, 1 for the rear.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A half car: the body (mass `m`, pitch inertia `I_y`, the centre of mass `a` behind the
/// front axle and `b` ahead of the rear one) and each axle's wheel, spring, damper and tire
/// (the quarter car's [`Vehicle`] without its body mass: the body's share at an axle is its
/// static load, `m b / L` at the front and `m a / L` at the rear).
///
/// ```
/// use qvm_core::half_car::{Axle, HalfCarVehicle};
/// let v = HalfCarVehicle::default();
/// // Each axle carries Table 1's quarter car.
/// assert_eq!(v.axle(Axle::Front), qvm_core::Vehicle::paper());
/// assert!((v.dynamic_index() - 0.8).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarVehicle {
    /// Body mass `m`, kg.
    pub mass: f64,
    /// Pitch inertia about the centre of mass `I_y`, kg m^2.
    pub pitch_inertia: f64,
    /// Distance from the centre of mass to the front axle `a`, m.
    pub a: f64,
    /// Distance from the centre of mass to the rear axle `b`, m.
    pub b: f64,
    /// The front axle (its `ms` is not used: the body's share follows from `m`, `a`, `b`).
    pub front: Vehicle,
    /// The rear axle (its `ms` is not used).
    pub rear: Vehicle,
}

impl Default for HalfCarVehicle {
    fn default() -> Self {
        Self::terrain()
    }
}

impl HalfCarVehicle {
    /// The default wheelbase `L = a + b`, m (docs/half-car.md).
    pub const DEFAULT_WHEELBASE: f64 = 2.4;
    /// The default dynamic index `I_y / (m a b)`.
    pub const DEFAULT_DYNAMIC_INDEX: f64 = 0.8;
    /// The plausible wheelbases, m: from a small cart to a long truck.
    pub const WHEELBASE_RANGE: (f64, f64) = (0.5, 20.0);
    /// The plausible dynamic indices: road vehicles lie near 0.8-1.2, and a factor of four
    /// beyond either end is still a body; outside, the pitch mode is far stiffer or softer
    /// than the axles and a run stalls on it.
    pub const DYNAMIC_INDEX_RANGE: (f64, f64) = (0.2, 5.0);

    /// The default terrain half car (docs/half-car.md): both axles are Table 1's quarter car,
    /// so the body is `2 m_s = 590 kg` with its centre of mass midway on a 2.4 m wheelbase,
    /// and the pitch radius of gyration is `sqrt(0.8 a b) = 1.07 m` (dynamic index 0.8).
    pub fn terrain() -> Self {
        let quarter = Vehicle::paper();
        let half = 0.5 * Self::DEFAULT_WHEELBASE;
        let mass = 2.0 * quarter.ms;
        HalfCarVehicle {
            mass,
            pitch_inertia: Self::DEFAULT_DYNAMIC_INDEX * mass * half * half,
            a: half,
            b: half,
            front: quarter,
            rear: quarter,
        }
    }

    /// The body keys of a vehicle file (the axles' keys are the quarter car's, less `ms`).
    pub const BODY_KEYS: [&'static str; 4] = ["mass", "pitch_inertia", "a", "b"];

    /// The wheelbase `L = a + b`, m.
    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }

    /// The dynamic index `I_y / (m a b)`: 1 decouples the axles.
    pub fn dynamic_index(&self) -> f64 {
        self.pitch_inertia / (self.mass * self.a * self.b)
    }

    /// The pitch radius of gyration `sqrt(I_y / m)`, m.
    pub fn pitch_radius(&self) -> f64 {
        (self.pitch_inertia / self.mass).sqrt()
    }

    /// The axle's quarter car: its wheel and elements, with the body's static share at the
    /// axle as `ms`.
    pub fn axle(&self, axle: Axle) -> Vehicle {
        let (v, share) = match axle {
            Axle::Front => (self.front, self.b),
            Axle::Rear => (self.rear, self.a),
        };
        Vehicle {
            ms: self.mass * share / self.wheelbase(),
            ..v
        }
    }

    /// Set a body key (`mass`, `pitch_inertia`, `a`, `b`), checking the name and the value.
    pub fn set_body(&mut self, name: &str, value: f64) -> Result<()> {
        let slot = match name {
            "mass" => &mut self.mass,
            "pitch_inertia" => &mut self.pitch_inertia,
            "a" => &mut self.a,
            "b" => &mut self.b,
            _ => {
                return Err(QvmError::UnknownName {
                    kind: "half-car body parameter".into(),
                    name: name.into(),
                    expected: Self::BODY_KEYS.join(", "),
                })
            }
        };
        *slot = require_physical(name, value, true)?;
        Ok(())
    }

    /// Set an axle's parameter (a quarter-car key other than `ms`).
    pub fn set_axle(&mut self, axle: Axle, name: &str, value: f64) -> Result<()> {
        if name == "ms" {
            return Err(QvmError::Inconsistent {
                field: format!("{}.ms", axle.name()),
                reason: "a half car's body mass is the body's `mass`, shared by the axles by a and b; set mass, a and b instead".into(),
            });
        }
        let v = match axle {
            Axle::Front => &mut self.front,
            Axle::Rear => &mut self.rear,
        };
        v.set(name, value)
            .map_err(|e| e.in_field(&format!("{}.", axle.name())))
    }

    /// Sets a key: the body's (`mass`), one axle's (`front.ks1`), or both axles' (`ks1`).
    pub fn set(&mut self, key: &str, x: f64) -> Result<()> {
        if let Some((corner, name)) = key.split_once('.') {
            let axle = match corner {
                "front" => Axle::Front,
                "rear" => Axle::Rear,
                other => {
                    return Err(QvmError::UnknownName {
                        kind: "half-car vehicle table".into(),
                        name: other.into(),
                        expected: "front, rear".into(),
                    })
                }
            };
            return self.set_axle(axle, name, x);
        }
        if Self::BODY_KEYS.contains(&key) {
            return self.set_body(key, x);
        }
        if key == "ms" {
            return Err(QvmError::Inconsistent {
                field: "ms".into(),
                reason: "a half car's body mass is the body's `mass`, shared by the axles by a and b; set mass, a and b instead".into(),
            });
        }
        // Checked once, named as given, then set on both axles.
        let mut probe = self.front;
        probe.set(key, x)?;
        for axle in Axle::BOTH {
            self.set_axle(axle, key, x)?;
        }
        Ok(())
    }

    /// Check every field; the error names it.
    pub fn validated(self) -> Result<Self> {
        for (name, v) in [
            ("mass", self.mass),
            ("pitch_inertia", self.pitch_inertia),
            ("a", self.a),
            ("b", self.b),
        ] {
            require_physical(name, v, true)?;
        }
        let (lo, hi) = Self::WHEELBASE_RANGE;
        let l = self.wheelbase();
        if !(lo..=hi).contains(&l) {
            return Err(QvmError::invalid(
                if self.a >= self.b { "a" } else { "b" },
                if self.a >= self.b { self.a } else { self.b },
                &format!(
                    "gives the wheelbase a + b = {} m, outside the plausible {lo} to {hi} m",
                    crate::error::readable(l)
                ),
            ));
        }
        let (lo, hi) = Self::DYNAMIC_INDEX_RANGE;
        let index = self.dynamic_index();
        if !(lo..=hi).contains(&index) {
            return Err(QvmError::invalid(
                "pitch_inertia",
                self.pitch_inertia,
                &format!(
                    "gives the dynamic index pitch_inertia / (mass a b) = {} with mass = {} kg, a = {} m, b = {} m, outside the plausible {lo} to {hi} (pitch_inertia {} to {} kg m^2 here)",
                    crate::error::readable(index),
                    crate::error::readable(self.mass),
                    crate::error::readable(self.a),
                    crate::error::readable(self.b),
                    crate::error::readable(lo * self.mass * self.a * self.b),
                    crate::error::readable(hi * self.mass * self.a * self.b)
                ),
            ));
        }
        for axle in Axle::BOTH {
            self.axle(axle)
                .validated()
                .map_err(|e| e.in_field(&format!("{}.", axle.name())))?;
        }
        Ok(self)
    }
}
