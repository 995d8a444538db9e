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
    /// The heights at the times `ts`, into `out` (as long as `ts`). The solver asks for all the
    /// stage times of a step at once; a road made of pieces then finds the piece once.
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        for (o, &t) in out.iter_mut().zip(ts) {
            *o = self.height(t);
        }
    }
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

    /// Which piece of the road holds `t`: `2 i + 1` inside bump `i`, `2 i` on the flat before
    /// it, `2 n` after the last. The pieces are intervals in this order (sorted and apart, the
    /// first bump that has not ended is the only candidate).
    #[inline]
    fn piece(&self, t: f64) -> usize {
        for (i, b) in self.bumps.iter().enumerate() {
            if t <= b.end() {
                return if t >= b.start { 2 * i + 1 } else { 2 * i };
            }
        }
        2 * self.bumps.len()
    }

    /// The height at `t` on `piece`.
    #[inline(always)]
    fn height_on(&self, piece: usize, t: f64) -> f64 {
        if piece % 2 == 1 {
            self.bumps[piece / 2].inside(t)
        } else {
            0.0
        }
    }
}

impl Road for BumpSequence {
    #[inline(always)]
    fn height(&self, t: f64) -> f64 {
        self.height_on(self.piece(t), t)
    }
    #[inline]
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        let (lo, hi) = ts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &t| {
                (lo.min(t), hi.max(t))
            });
        let piece = self.piece(lo);
        if ts.iter().any(|t| t.is_nan()) || piece != self.piece(hi) {
            for (o, &t) in out.iter_mut().zip(ts) {
                *o = self.height(t);
            }
        } else {
            // Every time lies in [lo, hi], on one piece.
            for (o, &t) in out.iter_mut().zip(ts) {
                *o = self.height_on(piece, t);
            }
        }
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
    #[inline]
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        match self {
            RoadProfile::Flat => out.fill(0.0),
            RoadProfile::Sine(s) => s.heights(ts, out),
            RoadProfile::Bumps(b) => b.heights(ts, out),
            RoadProfile::Profile(p) => p.heights(ts, out),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// `heights` must give exactly what `height` gives at each time.
    fn check_heights(road: &dyn Road, ts: &[f64]) {
        let mut out = vec![f64::NAN; ts.len()];
        road.heights(ts, &mut out);
        for (&t, &h) in ts.iter().zip(&out) {
            assert_eq!(h.to_bits(), road.height(t).to_bits(), "t = {t}");
        }
    }

    #[test]
    fn heights_at_once_equal_heights_one_by_one() {
        let paper = BumpSequence::paper();
        let three = BumpSequence::new(vec![
            // Two bumps that touch, then one after a flat.
            CosineBump::new(0.02, 0.125, 0.25).unwrap(),
            CosineBump::new(-0.03, 0.375, 0.125).unwrap(),
            CosineBump::new(0.05, 0.75, 0.25).unwrap(),
        ])
        .unwrap();
        let stages = |t: f64, h: f64| [0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0].map(|c| t + c * h);
        let mut cases: Vec<Vec<f64>> = vec![
            // Inside one bump, on the flat, straddling a start, an end, and several pieces.
            stages(0.55, 0.01).to_vec(),
            stages(1.0, 0.2).to_vec(),
            stages(0.45, 0.1).to_vec(),
            stages(0.7, 0.1).to_vec(),
            stages(0.0, 4.0).to_vec(),
            // Steps that end exactly on a breakpoint or start from one.
            stages(0.49, 0.01).to_vec(),
            stages(0.5, 0.25).to_vec(),
            stages(2.0, 0.5).to_vec(),
            // Unsorted, after the last bump, a single time, none, and a NaN.
            vec![2.4, 0.6, 2.1, 0.7],
            vec![3.0, 3.5],
            vec![0.625],
            vec![],
            vec![0.6, f64::NAN, 0.65],
        ];
        // A sweep of short windows over the whole road.
        for i in 0..400 {
            cases.push(stages(i as f64 * 0.01, 0.013).to_vec());
        }
        for ts in &cases {
            check_heights(&paper, ts);
            check_heights(&three, ts);
            check_heights(&BumpSequence::new(vec![]).unwrap(), ts);
            check_heights(&RoadProfile::double_bump(), ts);
            check_heights(&RoadProfile::Sine(Sine::paper()), ts);
            check_heights(&RoadProfile::Flat, ts);
        }
    }
}
