//! Road inputs `z_r(t)`.
//!
//! Every road gives its height and the instants where its formula changes (breakpoints). The
//! solver lands a step exactly on each breakpoint: an adaptive solver that is not told about a
//! 0.25 s bump that starts after a flat stretch steps straight over it.

use crate::error::{require_finite, require_non_negative, require_positive, QvmError, Result};
use crate::trig::cos_turns;

/// A vertical road input as a function of time.
///
/// ```
/// use qvm_core::road::{Road, Sine};
/// let r = Sine::paper();
/// assert!((r.height(0.25 * std::f64::consts::PI) - 0.1).abs() < 1e-15);
/// assert!(r.breakpoints(0.0, 10.0).is_empty());
/// ```
pub trait Road: Send + Sync {
    /// Road height `z_r(t)`, m.
    fn height(&self, t: f64) -> f64;
    /// Instants in the open interval `(t0, t1)` where the road's formula changes, sorted.
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64>;
}

/// A flat road, `z_r = 0`.
///
/// ```
/// use qvm_core::road::{Flat, Road};
/// assert_eq!(Flat.height(1.0), 0.0);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Flat;

impl Road for Flat {
    fn height(&self, _t: f64) -> f64 {
        0.0
    }
    fn breakpoints(&self, _t0: f64, _t1: f64) -> Vec<f64> {
        Vec::new()
    }
}

/// A sine road `z_r = A sin(omega t + phase)`.
///
/// ```
/// use qvm_core::road::{Road, Sine};
/// let r = Sine::new(0.1, 2.0, 0.0).unwrap();
/// assert_eq!(r, Sine::paper());
/// assert!(Sine::new(0.1, -1.0, 0.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sine {
    /// Amplitude, m.
    pub amplitude: f64,
    /// Angular frequency, rad/s.
    pub omega: f64,
    /// Phase, rad.
    pub phase: f64,
}

impl Sine {
    /// A validated sine road: finite amplitude, angular frequency > 0, finite phase.
    pub fn new(amplitude: f64, omega: f64, phase: f64) -> Result<Self> {
        Ok(Sine {
            amplitude: require_finite("amplitude", amplitude)?,
            omega: require_positive("omega", omega)?,
            phase: require_finite("phase", phase)?,
        })
    }

    /// The verification input of the paper's section 3, `z_r = 0.1 sin(2 t)`.
    pub fn paper() -> Self {
        Sine {
            amplitude: 0.1,
            omega: 2.0,
            phase: 0.0,
        }
    }
}

impl Road for Sine {
    fn height(&self, t: f64) -> f64 {
        self.amplitude * (self.omega * t + self.phase).sin()
    }
    fn breakpoints(&self, _t0: f64, _t1: f64) -> Vec<f64> {
        Vec::new()
    }
}

/// One cosine bump: `z_r = H/2 (1 - cos(2 pi (t - t_start)/duration))` on
/// `[t_start, t_start + duration]`, zero elsewhere (Eq. 23 in general form).
///
/// ```
/// use qvm_core::road::{CosineBump, Road};
/// // 1.39 m long at 20 km/h lasts 0.25 s.
/// let b = CosineBump::from_length(0.05, 0.5, 1.39, 20.0 / 3.6).unwrap();
/// assert!((b.duration - 0.2502).abs() < 1e-3);
/// let b = CosineBump::new(0.05, 0.5, 0.25).unwrap();
/// assert!((b.height(0.625) - 0.05).abs() < 1e-15);
/// assert_eq!(b.breakpoints(0.0, 4.0), vec![0.5, 0.75]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CosineBump {
    /// Bump height `H`, m (negative for a pothole).
    pub height: f64,
    /// Start time, s.
    pub start: f64,
    /// Duration, s.
    pub duration: f64,
}

impl CosineBump {
    /// A bump of `height` starting at `start` and lasting `duration` seconds.
    pub fn new(height: f64, start: f64, duration: f64) -> Result<Self> {
        Ok(CosineBump {
            height: require_finite("height", height)?,
            start: require_non_negative("start", start)?,
            duration: require_positive("duration", duration)?,
        })
    }

    /// A bump of `length` metres crossed at `speed` m/s, starting at `start` seconds.
    pub fn from_length(height: f64, start: f64, length: f64, speed: f64) -> Result<Self> {
        let length = require_positive("length", length)?;
        let speed = require_positive("speed", speed)?;
        Self::new(height, start, length / speed)
    }

    /// End time `start + duration`, s.
    pub fn end(&self) -> f64 {
        self.start + self.duration
    }

    /// The bump's formula, for `t` inside it.
    #[inline]
    fn inside(&self, t: f64) -> f64 {
        0.5 * self.height * (1.0 - cos_turns((t - self.start) / self.duration))
    }
}

impl Road for CosineBump {
    fn height(&self, t: f64) -> f64 {
        if t >= self.start && t <= self.end() {
            self.inside(t)
        } else {
            0.0
        }
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        [self.start, self.end()]
            .into_iter()
            .filter(|&b| b > t0 && b < t1)
            .collect()
    }
}

/// A sequence of non-overlapping cosine bumps on a flat road; the paper's double bump
/// (Eq. 23, Table 3) is [`BumpSequence::paper`].
///
/// ```
/// use qvm_core::road::{BumpSequence, Road};
/// let r = BumpSequence::paper();
/// assert!((r.height(0.625) - 0.05).abs() < 1e-15);
/// assert!((r.height(2.25) - 0.1).abs() < 1e-15);
/// assert_eq!(r.height(1.0), 0.0);
/// assert_eq!(r.breakpoints(0.0, 4.0), vec![0.5, 0.75, 2.0, 2.5]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BumpSequence {
    bumps: Vec<CosineBump>,
}

impl BumpSequence {
    /// Bumps sorted by start time; overlapping bumps are rejected.
    pub fn new(mut bumps: Vec<CosineBump>) -> Result<Self> {
        bumps.sort_by(|a, b| a.start.total_cmp(&b.start));
        for pair in bumps.windows(2) {
            if pair[1].start < pair[0].end() {
                return Err(QvmError::Inconsistent {
                    field: "bumps".into(),
                    reason: format!(
                        "the bump starting at {} s overlaps the one ending at {} s; \
                         give bumps that follow each other",
                        pair[1].start,
                        pair[0].end()
                    ),
                });
            }
        }
        Ok(BumpSequence { bumps })
    }

    /// The paper's road (Eq. 23, Table 3): 0.05 m from 0.5 to 0.75 s (20 km/h) and 0.1 m from
    /// 2.0 to 2.5 s (10 km/h), flat elsewhere.
    pub fn paper() -> Self {
        BumpSequence {
            bumps: vec![
                CosineBump {
                    height: 0.05,
                    start: 0.5,
                    duration: 0.25,
                },
                CosineBump {
                    height: 0.1,
                    start: 2.0,
                    duration: 0.5,
                },
            ],
        }
    }

    /// The bumps, sorted by start time.
    pub fn bumps(&self) -> &[CosineBump] {
        &self.bumps
    }
}

impl Road for BumpSequence {
    #[inline(always)]
    fn height(&self, t: f64) -> f64 {
        // Sorted and apart: the first bump that has not ended is the only candidate.
        for b in &self.bumps {
            if t <= b.end() {
                return if t >= b.start { b.inside(t) } else { 0.0 };
            }
        }
        0.0
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut out: Vec<f64> = self
            .bumps
            .iter()
            .flat_map(|b| b.breakpoints(t0, t1))
            .collect();
        out.dedup();
        out
    }
}

/// The roads the front ends can name, as one value that can be passed around and shared.
///
/// ```
/// use qvm_core::road::{Road, RoadProfile};
/// let r: RoadProfile = "double-bump".parse().unwrap();
/// assert_eq!(r.breakpoints(0.0, 4.0).len(), 4);
/// assert!("cobbles".parse::<RoadProfile>().is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum RoadProfile {
    /// `z_r = 0`.
    Flat,
    /// A sine road.
    Sine(Sine),
    /// One or more cosine bumps.
    Bumps(BumpSequence),
    /// A height profile over distance (ISO 8608 random road or measured), shared cheaply.
    Profile(std::sync::Arc<crate::iso::ProfileRoad>),
}

impl RoadProfile {
    /// The paper's double cosine bump.
    pub fn double_bump() -> Self {
        RoadProfile::Bumps(BumpSequence::paper())
    }

    /// A profile road.
    pub fn profile(p: crate::iso::ProfileRoad) -> Self {
        RoadProfile::Profile(std::sync::Arc::new(p))
    }

    /// The time the road takes to drive, when it has an end (profiles), s.
    pub fn duration(&self) -> Option<f64> {
        match self {
            RoadProfile::Profile(p) => Some(p.duration()),
            _ => None,
        }
    }
}

impl std::str::FromStr for RoadProfile {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "double-bump" => Ok(Self::double_bump()),
            "sine" => Ok(RoadProfile::Sine(Sine::paper())),
            "flat" => Ok(RoadProfile::Flat),
            _ => Err(QvmError::UnknownName {
                kind: "road".into(),
                name: s.into(),
                expected: "double-bump, sine, flat".into(),
            }),
        }
    }
}

impl Road for RoadProfile {
    #[inline(always)]
    fn height(&self, t: f64) -> f64 {
        match self {
            RoadProfile::Flat => 0.0,
            RoadProfile::Sine(s) => s.height(t),
            RoadProfile::Bumps(b) => b.height(t),
            RoadProfile::Profile(p) => p.height(t),
        }
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        match self {
            RoadProfile::Flat => Vec::new(),
            RoadProfile::Sine(s) => s.breakpoints(t0, t1),
            RoadProfile::Bumps(b) => b.breakpoints(t0, t1),
            RoadProfile::Profile(p) => p.breakpoints(t0, t1),
        }
    }
}
