//! The full car's parameters: a body with mass, pitch and roll inertia, two axle positions and
//! two track widths, and at each corner the quarter car's wheel, spring, damper and tire.

use crate::error::{require_physical, QvmError, Result};
use crate::half_car::{Axle, HalfCarVehicle};
use crate::vehicle::Vehicle;

/// A corner of the full car.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    /// Front left.
    FrontLeft,
    /// Front right.
    FrontRight,
    /// Rear left.
    RearLeft,
    /// Rear right.
    RearRight,
}

impl Corner {
    /// Every corner, in the order of the state and the outputs.
    pub const ALL: [Corner; 4] = [
        Corner::FrontLeft,
        Corner::FrontRight,
        Corner::RearLeft,
        Corner::RearRight,
    ];

    /// The name, as outputs and keys spell it (`front_left`).
    pub fn name(self) -> &'static str {
        match self {
            Corner::FrontLeft => "front_left",
            Corner::FrontRight => "front_right",
            Corner::RearLeft => "rear_left",
            Corner::RearRight => "rear_right",
        }
    }

    /// Its index in [`Corner::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Its axle.
    pub fn axle(self) -> Axle {
        match self {
            Corner::FrontLeft | Corner::FrontRight => Axle::Front,
            Corner::RearLeft | Corner::RearRight => Axle::Rear,
        }
    }

    /// Whether it is on the left.
    pub fn is_left(self) -> bool {
        matches!(self, Corner::FrontLeft | Corner::RearLeft)
    }
}

/// A full car: a rigid body in heave, pitch and roll on four corners. The centre of mass lies
/// on the centreline, `a` behind the front axle and `b` ahead of the rear; each axle's track
/// is centred on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarVehicle {
    /// Body mass `m`, kg.
    pub mass: f64,
    /// Pitch inertia `I_y` about the centre of mass, kg m^2.
    pub pitch_inertia: f64,
    /// Roll inertia `I_x` about the centre of mass, kg m^2.
    pub roll_inertia: f64,
    /// Distance of the front axle ahead of the centre of mass, m.
    pub a: f64,
    /// Distance of the rear axle behind the centre of mass, m.
    pub b: f64,
    /// Front track width, m.
    pub track_front: f64,
    /// Rear track width, m.
    pub track_rear: f64,
    /// Each corner's wheel, elements and (unused: the body's share) `ms`, in [`Corner::ALL`]'s
    /// order.
    pub corners: [Vehicle; 4],
    /// The front anti-roll bar's roll stiffness at the wheels, N m per radian of body roll with
    /// the wheels held (0: none).
    pub arb_front: f64,
    /// The rear anti-roll bar's roll stiffness at the wheels, N m/rad (0: none).
    pub arb_rear: f64,
    /// The front bar's drop-link free play: the bar carries nothing while its corners' travels
    /// differ by less than this either way, m (0: none).
    pub arb_front_play: f64,
    /// The rear bar's drop-link free play, m (0: none).
    pub arb_rear_play: f64,
}

impl Default for FullCarVehicle {
    fn default() -> Self {
        Self::terrain()
    }
}

impl FullCarVehicle {
    /// The default track width, m: a stated assumption for a terrain vehicle of the paper's
    /// size (docs/full-car.md).
    pub const DEFAULT_TRACK: f64 = 1.5;
    /// The default roll radius of gyration as a share of the track (docs/full-car.md).
    pub const DEFAULT_ROLL_GYRATION: f64 = 0.4;
    /// The body's keys.
    pub const BODY_KEYS: [&'static str; 11] = [
        "mass",
        "pitch_inertia",
        "roll_inertia",
        "a",
        "b",
        "track_front",
        "track_rear",
        "arb_front",
        "arb_rear",
        "arb_front_play",
        "arb_rear_play",
    ];

    /// The keys that may be zero: the anti-roll bars and their free play.
    const MAY_BE_ZERO: [&'static str; 4] =
        ["arb_front", "arb_rear", "arb_front_play", "arb_rear_play"];

    /// The terrain full car: Table 1 at every corner, the half car's wheelbase and dynamic
    /// index, a body mass that gives every corner the quarter car's static load, a 1.5 m
    /// track and a roll radius of gyration of 0.4 of it (docs/full-car.md).
    pub fn terrain() -> Self {
        let half = HalfCarVehicle::terrain();
        let quarter = Vehicle::paper();
        let mass = 4.0 * quarter.ms;
        let t = Self::DEFAULT_TRACK;
        let k = Self::DEFAULT_ROLL_GYRATION * t;
        FullCarVehicle {
            mass,
            pitch_inertia: half.dynamic_index() * mass * half.a * half.b,
            roll_inertia: mass * k * k,
            a: half.a,
            b: half.b,
            track_front: t,
            track_rear: t,
            corners: [quarter; 4],
            arb_front: 0.0,
            arb_rear: 0.0,
            arb_front_play: 0.0,
            arb_rear_play: 0.0,
        }
    }

    /// The wheelbase `a + b`, m.
    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }

    /// The corner's position `(x, y)` from the centre of mass: `x` ahead, `y` to the left, m.
    pub fn position(&self, c: Corner) -> (f64, f64) {
        let (x, track) = match c.axle() {
            Axle::Front => (self.a, self.track_front),
            Axle::Rear => (-self.b, self.track_rear),
        };
        (
            x,
            if c.is_left() {
                0.5 * track
            } else {
                -0.5 * track
            },
        )
    }

    /// The anti-roll bar of `axle` as the rate of the force it puts on its corners per metre of
    /// the difference of their travels: `K / t²`, N/m.
    pub fn bar_rate(&self, axle: Axle) -> f64 {
        match axle {
            Axle::Front => self.arb_front / (self.track_front * self.track_front),
            Axle::Rear => self.arb_rear / (self.track_rear * self.track_rear),
        }
    }

    /// A body key's value (`mass`, `arb_front`), if `key` is one of [`FullCarVehicle::BODY_KEYS`].
    pub fn body_value(&self, key: &str) -> Option<f64> {
        let mut copy = *self;
        copy.body_slot(key).map(|v| *v)
    }

    /// The drop-link free play of `axle`'s anti-roll bar, m.
    pub fn bar_play(&self, axle: Axle) -> f64 {
        match axle {
            Axle::Front => self.arb_front_play,
            Axle::Rear => self.arb_rear_play,
        }
    }

    /// The corner as a quarter car: its wheel and elements with the body's static share at it
    /// as `ms` (the axle's share `m b / L` or `m a / L`, halved between the sides).
    pub fn corner(&self, c: Corner) -> Vehicle {
        let share = match c.axle() {
            Axle::Front => self.b,
            Axle::Rear => self.a,
        };
        Vehicle {
            ms: 0.5 * self.mass * share / self.wheelbase(),
            ..self.corners[c.index()]
        }
    }

    /// Sets a key: the body's (`mass`), one corner's (`front_left.ks1`), one axle's
    /// (`front.ks1`: both its corners) or every corner's (`ks1`).
    pub fn set(&mut self, key: &str, x: f64) -> Result<()> {
        if let Some(slot) = self.body_slot(key) {
            *slot = require_physical(key, x, !Self::MAY_BE_ZERO.contains(&key))?;
            return Ok(());
        }
        let (corners, name): (Vec<Corner>, &str) = match key.split_once('.') {
            Some((table, name)) => {
                let chosen: Vec<Corner> = Corner::ALL
                    .into_iter()
                    .filter(|c| c.name() == table || c.axle().name() == table)
                    .collect();
                if chosen.is_empty() {
                    return Err(QvmError::UnknownName {
                        kind: "full-car vehicle table".into(),
                        name: table.into(),
                        expected: "front, rear, front_left, front_right, rear_left, rear_right"
                            .into(),
                    });
                }
                (chosen, name)
            }
            None => (Corner::ALL.to_vec(), key),
        };
        if !key.contains('.') && !Vehicle::field_names().contains(&name) {
            return Err(QvmError::UnknownName {
                kind: "full-car vehicle key".into(),
                name: key.into(),
                expected: Self::BODY_KEYS
                    .iter()
                    .chain(Vehicle::field_names().iter().filter(|n| **n != "ms"))
                    .copied()
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        if name == "ms" {
            return Err(QvmError::Inconsistent {
                field: key.into(),
                reason: "a full car's body mass is the body's `mass`, shared by the corners by a and b; set mass, a and b instead".into(),
            });
        }
        // Checked once, named as given, then set at each corner.
        let mut probe = self.corners[0];
        probe.set(name, x).map_err(|e| match key.split_once('.') {
            Some((table, _)) => e.in_field(&format!("{table}.")),
            None => e,
        })?;
        for c in corners {
            self.corners[c.index()].set(name, x)?;
        }
        Ok(())
    }

    fn body_slot(&mut self, key: &str) -> Option<&mut f64> {
        Some(match key {
            "mass" => &mut self.mass,
            "pitch_inertia" => &mut self.pitch_inertia,
            "roll_inertia" => &mut self.roll_inertia,
            "a" => &mut self.a,
            "b" => &mut self.b,
            "track_front" => &mut self.track_front,
            "track_rear" => &mut self.track_rear,
            "arb_front" => &mut self.arb_front,
            "arb_rear" => &mut self.arb_rear,
            "arb_front_play" => &mut self.arb_front_play,
            "arb_rear_play" => &mut self.arb_rear_play,
            _ => return None,
        })
    }

    /// Check every field; the error names it. The wheelbase and the pitch's dynamic index
    /// take the half car's plausible ranges, each track 0.5 to 5 m.
    pub fn validated(self) -> Result<Self> {
        let mut copy = self;
        for key in Self::BODY_KEYS {
            let v = *copy.body_slot(key).expect("a body key");
            require_physical(key, v, !Self::MAY_BE_ZERO.contains(&key))?;
        }
        HalfCarVehicle {
            mass: self.mass,
            pitch_inertia: self.pitch_inertia,
            a: self.a,
            b: self.b,
            front: self.corners[0],
            rear: self.corners[2],
        }
        .validated()?;
        for (key, t) in [
            ("track_front", self.track_front),
            ("track_rear", self.track_rear),
        ] {
            if !(0.5..=5.0).contains(&t) {
                return Err(QvmError::invalid(
                    key,
                    t,
                    "must be a plausible track width, 0.5 to 5 m",
                ));
            }
        }
        for (key, play, bar) in [
            ("arb_front_play", self.arb_front_play, self.arb_front),
            ("arb_rear_play", self.arb_rear_play, self.arb_rear),
        ] {
            if play > 0.1 {
                return Err(QvmError::invalid(
                    key,
                    play,
                    "must be at most 0.1 m: a drop link's free play in the difference of the sides' travels",
                ));
            }
            if play > 0.0 && bar == 0.0 {
                return Err(QvmError::Inconsistent {
                    field: key.into(),
                    reason: format!(
                        "is the free play of an anti-roll bar, and the axle has none: set {}",
                        key.trim_end_matches("_play")
                    ),
                });
            }
        }
        for c in Corner::ALL {
            self.corner(c)
                .validated()
                .map_err(|e| e.in_field(&format!("{}.", c.name())))?;
        }
        Ok(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_corner_of_the_terrain_full_car_carries_the_quarter_cars_static_load() {
        let v = FullCarVehicle::terrain().validated().unwrap();
        for c in Corner::ALL {
            assert!(
                (v.corner(c).ms - Vehicle::paper().ms).abs() < 1e-12,
                "{c:?}"
            );
        }
        assert_eq!(v.position(Corner::RearRight), (-1.2, -0.75));
    }

    #[test]
    fn keys_set_the_body_a_corner_an_axle_or_every_corner() {
        let mut v = FullCarVehicle::terrain();
        v.set("rear.ks1", 30000.0).unwrap();
        v.set("front_left.csh1", 1000.0).unwrap();
        v.set("kt1", 2e5).unwrap();
        v.set("roll_inertia", 300.0).unwrap();
        let ks1: Vec<f64> = v.corners.iter().map(|c| c.ks1).collect();
        assert_eq!(ks1[2..], [30000.0, 30000.0]);
        assert_ne!(ks1[0], 30000.0);
        assert_eq!(v.corners[0].csh1, 1000.0);
        assert_ne!(v.corners[1].csh1, 1000.0);
        assert!(v.corners.iter().all(|c| c.kt1 == 2e5));
        assert_eq!(v.roll_inertia, 300.0);
        assert!(v
            .set("ms", 1.0)
            .unwrap_err()
            .to_string()
            .contains("set mass"));
        assert!(v
            .set("middle.ks1", 1.0)
            .unwrap_err()
            .to_string()
            .contains("front_left"));
        let e = v.set("rear_left.ks1", -1.0).unwrap_err().to_string();
        assert!(e.contains("rear_left.ks1"), "{e}");
        v.track_rear = 9.0;
        assert!(v
            .validated()
            .unwrap_err()
            .to_string()
            .contains("track_rear"));
    }
}
