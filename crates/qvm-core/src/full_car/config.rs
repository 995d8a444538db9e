//! One full-car run's specification: the vehicle, each corner's system and law, the road and
//! the tracks it lies on, the seat, and the run's settings.

use super::model::FullCar;
use super::vehicle::{Corner, FullCarVehicle};
use crate::error::{QvmError, Result};
use crate::half_car::{AxleSetup, HalfCarConfig};
use crate::model::TireContact;
use crate::ode::SolverOptions;
use crate::optimize::Bounds;
use crate::paper::law_box;
use crate::road::{Coherence, RoadInput};
use crate::run::SimulationConfig;
use crate::SystemKind;

/// The tracks a road lies on; the other track is flat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Track {
    /// Both tracks: the car heaves and pitches and does not roll.
    #[default]
    Both,
    /// The left track alone (the twist test: the wheels on one side).
    Left,
    /// The right track alone.
    Right,
}

impl Track {
    /// Every track choice.
    pub const ALL: [Track; 3] = [Track::Both, Track::Left, Track::Right];

    /// The name in the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            Track::Both => "both",
            Track::Left => "left",
            Track::Right => "right",
        }
    }

    /// Whether the road lies under `corner`.
    pub fn covers(self, corner: Corner) -> bool {
        match self {
            Track::Both => true,
            Track::Left => corner.is_left(),
            Track::Right => !corner.is_left(),
        }
    }
}

impl std::str::FromStr for Track {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        Track::ALL
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "track".into(),
                name: s.into(),
                expected: "both, left, right".into(),
            })
    }
}

/// One full-car run.
#[derive(Debug, Clone)]
pub struct FullCarConfig {
    /// The vehicle.
    pub vehicle: FullCarVehicle,
    /// Each corner's system and law, in [`Corner::ALL`]'s order.
    pub corners: [AxleSetup; 4],
    /// The road under the front wheels of the tracks it lies on.
    pub road: RoadInput,
    /// The tracks the road lies on.
    pub track: Track,
    /// How far behind the left track's the right track's road lies, m: the right wheels meet
    /// each bump this much later (0: side by side).
    pub track_offset: f64,
    /// The right track's own road (a measured profile's right track), when it is not the
    /// left's; `road` is then the left track's.
    pub road_right: Option<RoadInput>,
    /// How a random road's right track relates to its left one, when the road lies under both
    /// tracks and the right has no road of its own: the right track is drawn at the front track
    /// width's separation ([`crate::road::Coherence`]).
    pub coherence: Coherence,
    /// The vehicle's speed for a road given in time, m/s; `None`: each bump's own speed.
    pub speed: Option<f64>,
    /// End time, s; `None`: from the road, as the half car's ([`HalfCarConfig::end_time`]).
    pub t_end: Option<f64>,
    /// Output interval, s.
    pub dt_out: f64,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Weight `α` of the wheel accelerations in the objective.
    pub alpha: f64,
    /// Bilateral or unilateral tires (every wheel).
    pub tire_contact: TireContact,
    /// Measured elements at every corner in place of the paper's laws.
    pub hardware: crate::model::Hardware,
    /// The seat's position `(x ahead, y left)` of the centre of mass, m.
    pub seat: [f64; 2],
}

impl Default for FullCarConfig {
    fn default() -> Self {
        let half = HalfCarConfig::default();
        FullCarConfig {
            vehicle: FullCarVehicle::default(),
            corners: std::array::from_fn(|_| AxleSetup::default()),
            road: half.road,
            track: Track::default(),
            track_offset: 0.0,
            road_right: None,
            coherence: Coherence::default(),
            speed: half.speed,
            t_end: None,
            dt_out: half.dt_out,
            solver: half.solver,
            alpha: half.alpha,
            tire_contact: half.tire_contact,
            hardware: half.hardware,
            seat: FullCarConfig::DEFAULT_SEAT,
        }
    }
}

impl FullCarConfig {
    /// The default seat: above the centre of mass, m.
    pub const DEFAULT_SEAT: [f64; 2] = [0.0, 0.0];

    /// This run with every corner on `system` ([`AxleSetup::for_system`]).
    pub fn for_system(&self, system: SystemKind) -> FullCarConfig {
        let mut cfg = FullCarConfig {
            corners: self.corners.clone().map(|c| c.for_system(system)),
            ..self.clone()
        };
        // A comparison's system without a passive damper at any corner runs without the table,
        // and one without a variable damper without the band.
        if !cfg.corners.iter().any(|c| c.has_passive_damper()) {
            cfg.hardware.damper = None;
        }
        if !cfg.corners.iter().any(|c| c.has_variable_damper()) {
            cfg.hardware.damper_band = None;
        }
        cfg
    }

    /// The road under `corner`'s wheel: the run's road (a wheelbase later at the rear) on the
    /// tracks it lies on, flat on the other.
    pub fn road_of(&self, corner: Corner) -> Result<RoadInput> {
        if !self.track.covers(corner) {
            return Ok(RoadInput::Flat);
        }
        let axle = match corner.axle() {
            crate::half_car::Axle::Front => 0.0,
            crate::half_car::Axle::Rear => self.vehicle.wheelbase(),
        };
        let right = self.right_road()?;
        let (road, side) = match (&right, corner.is_left()) {
            (_, true) => (&self.road, 0.0),
            (Some(right), false) => (right, 0.0),
            (None, false) => (&self.road, self.track_offset),
        };
        if axle + side == 0.0 {
            return Ok(road.clone());
        }
        road.behind(axle + side, self.speed)
    }

    /// Whether the road is a random road's realisation under both tracks with no road of its
    /// own on the right: its right track then follows [`FullCarConfig::coherence`].
    pub fn coherence_applies(&self) -> bool {
        self.track == Track::Both
            && self.road_right.is_none()
            && random_origin(&self.road).is_some()
    }

    /// The right track's own road: `road_right`, or the random road's right track drawn with the
    /// isotropic coherence.
    pub fn right_road(&self) -> Result<Option<RoadInput>> {
        if self.road_right.is_some() {
            return Ok(self.road_right.clone());
        }
        match random_origin(&self.road) {
            Some(o) if self.track == Track::Both && self.coherence == Coherence::Isotropic => Ok(
                Some(RoadInput::Profile(o.right_track(self.vehicle.track_front)?)),
            ),
            _ => Ok(None),
        }
    }

    /// The run's end time, s: `t_end`, or the half car's on this road with the last wheel to
    /// meet it (the rear right, a wheelbase and the track offset behind).
    pub fn end(&self) -> Result<f64> {
        let last = self.vehicle.wheelbase() + self.track_offset;
        let left = HalfCarConfig::end_time_behind(last, &self.road, self.speed, self.t_end)?;
        match &self.right_road()? {
            None => Ok(left),
            Some(right) => Ok(left.max(HalfCarConfig::end_time_behind(
                last, right, self.speed, self.t_end,
            )?)),
        }
    }

    /// The quarter-car run of `corner`: its wheel and elements with the body's static share
    /// as `ms`, its system and law, its road. Its errors name the corner (`front_left.` +
    /// field).
    pub fn corner_config(&self, corner: Corner) -> Result<SimulationConfig> {
        let base = SimulationConfig {
            vehicle: self.vehicle.corner(corner),
            road: self.road_of(corner)?,
            t_end: self.end()?,
            dt_out: self.dt_out,
            solver: self.solver,
            alpha: self.alpha,
            tire_contact: self.tire_contact,
            hardware: self.hardware.clone(),
            ..Default::default()
        };
        self.corners[corner.index()].corner_run(base, corner.name(), "full car")
    }

    /// Check every field; the error names it.
    pub fn validated(self) -> Result<Self> {
        let v = self.vehicle.validated()?;
        if !(self.track_offset.is_finite() && (0.0..=1e3).contains(&self.track_offset)) {
            return Err(QvmError::invalid(
                "track_offset",
                self.track_offset,
                "must be from 0 to 1000 m: how far behind the left track the right track's road lies",
            ));
        }
        if self.road_right.is_some() && (self.track != Track::Both || self.track_offset != 0.0) {
            return Err(QvmError::Inconsistent {
                field: if self.track != Track::Both {
                    "track"
                } else {
                    "track_offset"
                }
                .into(),
                reason: "the right track has a road of its own (a profile of two tracks): give the track's roads in it".into(),
            });
        }
        if self.track_offset != 0.0
            && self.coherence_applies()
            && self.coherence == Coherence::Isotropic
        {
            return Err(QvmError::Inconsistent {
                field: "track_offset".into(),
                reason: "lays the left track's road behind on the right; a random road's right track is its own, drawn with the isotropic coherence: give coherence identical to offset the left's road".into(),
            });
        }
        if self.track_offset != 0.0 && self.track != Track::Both {
            return Err(QvmError::Inconsistent {
                field: "track_offset".into(),
                reason: format!(
                    "offsets the right track's road from the left's; with the road on the {} track alone there is no other to offset",
                    self.track.name()
                ),
            });
        }
        let [x, y] = self.seat;
        if !(x.is_finite() && (-v.b..=v.a).contains(&x)) {
            return Err(QvmError::invalid(
                "seat",
                x,
                &format!("must lie within the wheelbase, from -b = {} to a = {} m ahead of the centre of mass", -v.b, v.a),
            ));
        }
        let half = 0.5 * v.track_front.min(v.track_rear);
        if !(y.is_finite() && y.abs() <= half) {
            return Err(QvmError::invalid(
                "seat_y",
                y,
                &format!(
                    "must lie within the narrower track, at most {half} m from the centreline"
                ),
            ));
        }
        self.hardware.refuse_mr_damper_on("full car")?;
        let runs = Corner::ALL
            .iter()
            .map(|&c| self.corner_config(c))
            .collect::<Result<Vec<_>>>()?;
        SimulationConfig::refuse_unfitted_hardware(&self.hardware, &runs, "full car")?;
        Ok(self)
    }

    /// The corners' runs and, from them, the model (each law built once).
    pub(super) fn model<'c>(&self, corners: &'c [SimulationConfig; 4]) -> Result<FullCar<'c>> {
        let cars = [
            corners[0].model()?,
            corners[1].model()?,
            corners[2].model()?,
            corners[3].model()?,
        ];
        // Mirror corners alike in all but their roads may cross their guards together.
        let alike = |l: &SimulationConfig, r: &SimulationConfig| {
            l.vehicle == r.vehicle
                && l.system == r.system
                && l.law == r.law
                && l.damper == r.damper
                && l.actuator == r.actuator
        };
        let pairs = [
            alike(&corners[0], &corners[1]),
            alike(&corners[2], &corners[3]),
        ];
        Ok(FullCar::new(self.vehicle, cars, self.alpha, pairs))
    }

    /// The tunable parameters: each corner's law parameters after the corner's name.
    pub fn parameter_names(&self) -> Vec<String> {
        Corner::ALL
            .iter()
            .flat_map(|&c| {
                self.corners[c.index()]
                    .parameter_names()
                    .into_iter()
                    .map(move |n| format!("{}_{n}", c.name()))
            })
            .collect()
    }

    /// The tunable parameters' values, in [`FullCarConfig::parameter_names`]' order.
    pub fn values(&self) -> Vec<f64> {
        self.corners.iter().flat_map(|s| s.values()).collect()
    }

    /// This run with the tunable parameters at `x`.
    pub fn with_values(&self, x: &[f64]) -> FullCarConfig {
        let mut at = 0;
        let corners = self.corners.clone().map(|s| {
            let n = s.values().len();
            let out = s.with_values(&x[at..at + n]);
            at += n;
            out
        });
        FullCarConfig {
            corners,
            ..self.clone()
        }
    }

    /// The box of the tunable parameters: each corner's law box.
    pub fn tuning_box(&self) -> Result<Bounds> {
        let (mut lo, mut hi) = (Vec::new(), Vec::new());
        for c in Corner::ALL {
            let s = &self.corners[c.index()];
            if s.system.uses_gains() {
                let b = law_box(s.law.info).map_err(|e| e.in_field(&format!("{}.", c.name())))?;
                lo.extend_from_slice(b.lower());
                hi.extend_from_slice(b.upper());
            }
        }
        if lo.is_empty() {
            return Err(QvmError::Inconsistent {
                field: "system".into(),
                reason: "no corner has a controller to tune; use active or semi-active".into(),
            });
        }
        Bounds::new(lo, hi)
    }
}

/// The spectrum of a random road's realisation.
fn random_origin(road: &RoadInput) -> Option<&crate::road::RandomOrigin> {
    match road {
        RoadInput::Profile(p) => p.origin(),
        _ => None,
    }
}
