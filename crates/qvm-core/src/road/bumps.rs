//! Cosine bumps and sequences of them: the paper's double bump (Eq. 23, Table 3).

use super::cosine::cos_turns;
use super::Road;
use crate::error::{require_finite, require_non_negative, require_positive, QvmError, Result};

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
    /// The speed it is crossed at, m/s, when known (a bump given by its length and speed, the
    /// paper's): a half car's rear wheel meets it a wheelbase over this speed later.
    pub speed: Option<f64>,
}

impl CosineBump {
    /// The latest a bump may end, s (a run lasts at most 1e9 s, and its window runs on after
    /// the last bump).
    pub const LATEST_END: f64 = 1e8;

    /// A bump of `height` starting at `start` and lasting `duration` seconds, ending by
    /// [`CosineBump::LATEST_END`].
    pub fn new(height: f64, start: f64, duration: f64) -> Result<Self> {
        let bump = CosineBump {
            height: require_finite("height", height)?,
            start: require_non_negative("start", start)?,
            duration: require_positive("duration", duration)?,
            speed: None,
        };
        if bump.end() > Self::LATEST_END {
            let (field, value) = if start > duration {
                ("start", start)
            } else {
                ("duration", duration)
            };
            return Err(QvmError::invalid(
                field,
                value,
                &format!(
                    "puts the bump's end at {} s, after the latest, {} s",
                    crate::error::readable(bump.end()),
                    crate::error::readable(Self::LATEST_END)
                ),
            ));
        }
        Ok(bump)
    }

    /// A bump of `length` metres crossed at `speed` m/s, starting at `start` seconds.
    pub fn from_length(height: f64, start: f64, length: f64, speed: f64) -> Result<Self> {
        let length = require_positive("length", length)?;
        let speed = require_positive("speed", speed)?;
        Ok(CosineBump {
            speed: Some(speed),
            ..Self::new(height, start, length / speed)?
        })
    }

    /// A bump of `duration` seconds crossed at `speed` m/s (its length is their product).
    pub fn crossed_at(height: f64, start: f64, duration: f64, speed: f64) -> Result<Self> {
        Ok(CosineBump {
            speed: Some(require_positive("speed", speed)?),
            ..Self::new(height, start, duration)?
        })
    }

    /// End time `start + duration`, s.
    pub fn end(&self) -> f64 {
        self.start + self.duration
    }

    /// The bump's formula, for `t` inside it.
    #[inline]
    fn inside(&self, t: f64) -> f64 {
        let u = bump_phase(self.start, self.duration, t);
        bump_height(self.height, cos_turns(u))
    }
}

/// A bump's phase `(t - start) / duration` at `t`, in one lane or several.
#[inline(always)]
pub(crate) fn bump_phase<T: crate::ode::Real>(start: T, duration: T, t: T) -> T {
    (t - start) / duration
}

/// A bump's height `H/2 (1 - c)` where its phase's cosine is `c = cos(2π u)`, in one lane or
/// several.
#[inline(always)]
pub(crate) fn bump_height<T: crate::ode::Real>(height: T, c: T) -> T {
    T::splat(0.5) * height * (T::splat(1.0) - c)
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

/// Two bumps that overlap, by their places in the order given (from 1), and where.
pub(crate) struct Overlap {
    first: usize,
    second: usize,
    start: f64,
    end: f64,
}

impl Overlap {
    /// The first pair of `bumps` that overlaps in time, if any.
    pub(crate) fn of(bumps: &[CosineBump]) -> Option<Overlap> {
        let mut order: Vec<usize> = (0..bumps.len()).collect();
        order.sort_by(|&i, &j| bumps[i].start.total_cmp(&bumps[j].start));
        order.windows(2).find_map(|w| {
            let (a, b) = (&bumps[w[0]], &bumps[w[1]]);
            (b.start < a.end()).then(|| Overlap {
                first: w[0].min(w[1]) + 1,
                second: w[0].max(w[1]) + 1,
                start: b.start,
                end: a.end(),
            })
        })
    }

    /// The field to name: the later-given bump's start.
    pub(crate) fn field(&self) -> String {
        format!("start{}", self.second)
    }

    /// The overlap in words.
    pub(crate) fn describe(&self) -> String {
        format!(
            "bumps {} and {} overlap: the bump starting at {} s overlaps the one ending at {} s",
            self.first,
            self.second,
            crate::error::readable(self.start),
            crate::error::readable(self.end)
        )
    }
}

impl BumpSequence {
    /// Bumps sorted by start time; overlapping bumps are rejected.
    /// An overlap names the start of the later-given bump of the pair (`start2`).
    pub fn new(mut bumps: Vec<CosineBump>) -> Result<Self> {
        if let Some(o) = Overlap::of(&bumps) {
            return Err(QvmError::Inconsistent {
                field: o.field(),
                reason: format!("{}; give bumps that follow each other", o.describe()),
            });
        }
        bumps.sort_by(|a, b| a.start.total_cmp(&b.start));
        Ok(BumpSequence { bumps })
    }

    /// The paper's road (Eq. 23, Table 3): 0.05 m from 0.5 to 0.75 s (20 km/h) and 0.1 m from
    /// 2.0 to 2.5 s (10 km/h), flat elsewhere.
    pub fn paper() -> Self {
        let bump = |i: usize| CosineBump {
            height: Self::PAPER_HEIGHTS[i],
            start: Self::PAPER_STARTS[i],
            duration: Self::PAPER_DURATIONS[i],
            speed: Some(Self::PAPER_SPEEDS[i]),
        };
        BumpSequence {
            bumps: vec![bump(0), bump(1)],
        }
    }

    /// The paper's bumps' heights (m), starts (s), durations (s) and speeds (m/s, 20 and
    /// 10 km/h): the double bump's defaults (the road registry's too).
    pub const PAPER_HEIGHTS: [f64; 2] = [0.05, 0.1];
    /// See [`BumpSequence::PAPER_HEIGHTS`].
    pub const PAPER_STARTS: [f64; 2] = [0.5, 2.0];
    /// See [`BumpSequence::PAPER_HEIGHTS`].
    pub const PAPER_DURATIONS: [f64; 2] = [0.25, 0.5];
    /// See [`BumpSequence::PAPER_HEIGHTS`].
    pub const PAPER_SPEEDS: [f64; 2] = [20.0 / 3.6, 10.0 / 3.6];

    /// The lengths of the paper's bumps, m: 0.25 s at 20 km/h and 0.5 s at 10 km/h (1.39 m).
    pub const PAPER_LENGTHS: [f64; 2] = [
        Self::PAPER_SPEEDS[0] * Self::PAPER_DURATIONS[0],
        Self::PAPER_SPEEDS[1] * Self::PAPER_DURATIONS[1],
    ];

    /// The paper's double bump with other heights, starts or durations. Each bump keeps the
    /// paper's length, so its duration sets the speed it is crossed at (a half car's rear wheel
    /// meets it a wheelbase over that speed later).
    ///
    /// ```
    /// use qvm_core::road::BumpSequence;
    /// let p = BumpSequence::paper_shaped([0.05, 0.1], [0.5, 2.0], [0.25, 0.5]).unwrap();
    /// assert_eq!(p, BumpSequence::paper());
    /// let slow = BumpSequence::paper_shaped([0.05, 0.1], [0.5, 2.0], [0.5, 0.5]).unwrap();
    /// assert!((slow.bumps()[0].speed.unwrap() - 10.0 / 3.6).abs() < 1e-12);
    /// let e = BumpSequence::paper_shaped([0.05, 0.1], [0.5, f64::NAN], [0.25, 0.5]).unwrap_err();
    /// assert_eq!(e.field(), "start2");
    /// ```
    pub fn paper_shaped(heights: [f64; 2], starts: [f64; 2], durations: [f64; 2]) -> Result<Self> {
        // An invalid value is named with its bump's number (`start1`).
        let bump = |i: usize| {
            let d = require_positive("duration", durations[i])
                .map_err(|e| e.renamed(|f| format!("{f}{}", i + 1)))?;
            CosineBump::crossed_at(heights[i], starts[i], d, Self::PAPER_LENGTHS[i] / d)
                .map_err(|e| e.renamed(|f| format!("{f}{}", i + 1)))
        };
        Self::new(vec![bump(0)?, bump(1)?])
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

    /// The one piece that holds all of `ts`, as [`Road::heights`] finds it (`None` when they
    /// straddle pieces or one is NaN).
    #[inline(always)]
    fn one_piece(&self, ts: &[f64]) -> Option<usize> {
        let (lo, hi) = ts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &t| {
                (lo.min(t), hi.max(t))
            });
        let piece = self.piece(lo);
        (!ts.iter().any(|t| t.is_nan()) && piece == self.piece(hi)).then_some(piece)
    }

    /// The bump under all of `ts`: `Some(None)` on a flat piece, `None` when they straddle
    /// pieces.
    #[inline(always)]
    pub(crate) fn bump_under(&self, ts: &[f64]) -> Option<Option<&CosineBump>> {
        let piece = self.one_piece(ts)?;
        Some((piece % 2 == 1).then(|| &self.bumps[piece / 2]))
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
    #[inline(always)]
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        match self.one_piece(ts) {
            None => {
                for (o, &t) in out.iter_mut().zip(ts) {
                    *o = self.height(t);
                }
            }
            // Every time lies in [lo, hi], on one piece.
            Some(piece) => {
                for (o, &t) in out.iter_mut().zip(ts) {
                    *o = self.height_on(piece, t);
                }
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
