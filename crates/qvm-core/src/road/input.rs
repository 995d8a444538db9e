//! The roads the front ends can name, as one value.

use super::{BumpSequence, DistanceProfile, Road, Sine};
use crate::error::{QvmError, Result};

/// The roads the front ends can name, as one value that can be passed around and shared.
///
/// ```
/// use qvm_core::road::{Road, RoadInput};
/// let r: RoadInput = "double-bump".parse().unwrap();
/// assert_eq!(r.breakpoints(0.0, 4.0).len(), 4);
/// assert!("cobbles".parse::<RoadInput>().is_err());
/// ```
#[derive(Debug, Clone)]
pub enum RoadInput {
    /// `z_r = 0`.
    Flat,
    /// A sine road.
    Sine(Sine),
    /// One or more cosine bumps.
    Bumps(BumpSequence),
    /// A height profile over distance (ISO 8608 random road or measured), shared cheaply.
    Profile(std::sync::Arc<DistanceProfile>),
    /// A road of any other registered kind ([`super::OpenRoad`]).
    Open(std::sync::Arc<dyn super::OpenRoad>),
}

impl PartialEq for RoadInput {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (RoadInput::Flat, RoadInput::Flat) => true,
            (RoadInput::Sine(a), RoadInput::Sine(b)) => a == b,
            (RoadInput::Bumps(a), RoadInput::Bumps(b)) => a == b,
            (RoadInput::Profile(a), RoadInput::Profile(b)) => a == b,
            // (A value left out is NaN: the values compare by their bits.)
            (RoadInput::Open(a), RoadInput::Open(b)) => {
                let bits = |v: Vec<f64>| v.into_iter().map(f64::to_bits).collect::<Vec<_>>();
                std::ptr::eq(a.kind(), b.kind()) && bits(a.values()) == bits(b.values())
            }
            _ => false,
        }
    }
}

impl RoadInput {
    /// The paper's double cosine bump.
    pub fn double_bump() -> Self {
        RoadInput::Bumps(BumpSequence::paper())
    }

    /// The heights at the times `t`; a time that is not finite is refused, naming its index.
    ///
    /// ```
    /// let r = qvm_core::RoadInput::double_bump();
    /// assert_eq!(r.heights_checked(&[0.0, 0.625]).unwrap(), vec![0.0, 0.05]);
    /// assert!(r.heights_checked(&[0.5, f64::NAN]).unwrap_err().to_string().contains("t[1]"));
    /// ```
    pub fn heights_checked(&self, t: &[f64]) -> crate::error::Result<Vec<f64>> {
        t.iter()
            .enumerate()
            .map(|(i, &x)| {
                if x.is_finite() {
                    Ok(self.height(x))
                } else {
                    Err(crate::error::QvmError::invalid(
                        &format!("t[{i}]"),
                        x,
                        "a time must be finite",
                    ))
                }
            })
            .collect()
    }

    /// When the last bump of a bump road ends, s.
    pub fn last_bump_end(&self) -> Option<f64> {
        match self {
            RoadInput::Bumps(b) => b.bumps().iter().map(|b| b.end()).reduce(f64::max),
            RoadInput::Open(r) => r.last_bump_end(),
            _ => None,
        }
    }

    /// The time the road takes to drive, when it has an end (profiles), s.
    pub fn duration(&self) -> Option<f64> {
        match self {
            RoadInput::Profile(p) => Some(p.duration()),
            RoadInput::Open(r) => r.duration(),
            _ => None,
        }
    }
}

impl From<DistanceProfile> for RoadInput {
    fn from(p: DistanceProfile) -> Self {
        RoadInput::Profile(std::sync::Arc::new(p))
    }
}

impl std::str::FromStr for RoadInput {
    type Err = QvmError;
    /// The road kind `s` at its defaults.
    fn from_str(s: &str) -> Result<Self> {
        super::road_named(s)?.road(&[], &Default::default())
    }
}

impl Road for RoadInput {
    #[inline(always)]
    fn height(&self, t: f64) -> f64 {
        match self {
            RoadInput::Flat => 0.0,
            RoadInput::Sine(s) => s.height(t),
            RoadInput::Bumps(b) => b.height(t),
            RoadInput::Profile(p) => p.height(t),
            RoadInput::Open(r) => r.height(t),
        }
    }
    #[inline(always)]
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        match self {
            RoadInput::Flat => out.fill(0.0),
            RoadInput::Sine(s) => s.heights(ts, out),
            RoadInput::Bumps(b) => b.heights(ts, out),
            RoadInput::Profile(p) => p.heights(ts, out),
            RoadInput::Open(r) => r.heights(ts, out),
        }
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        match self {
            RoadInput::Flat => Vec::new(),
            RoadInput::Sine(s) => s.breakpoints(t0, t1),
            RoadInput::Bumps(b) => b.breakpoints(t0, t1),
            RoadInput::Profile(p) => p.breakpoints(t0, t1),
            RoadInput::Open(r) => r.breakpoints(t0, t1),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::CosineBump;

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
            check_heights(&RoadInput::double_bump(), ts);
            check_heights(&RoadInput::Sine(Sine::paper()), ts);
            check_heights(&RoadInput::Flat, ts);
        }
    }
}
