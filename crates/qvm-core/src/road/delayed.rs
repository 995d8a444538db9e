//! A road read by a wheel that follows another: the same road, a fixed time later.
//!
//! A half car's rear wheel meets what the front wheel met a wheelbase earlier,
//! `z_r,rear(t) = z_r,front(t - L/v)` at constant speed `v`; each wheel then has its own
//! breakpoints.

use super::Road;
use crate::error::{require_non_negative, Result};

/// `road` delayed by `delay` seconds: `z_r(t) = road(t - delay)`.
///
/// ```
/// use qvm_core::road::{BumpSequence, Delayed, Road};
/// let front = BumpSequence::paper();
/// let rear = Delayed::new(&front, 0.3).unwrap();
/// assert_eq!(rear.height(0.925), front.height(0.625));
/// assert_eq!(rear.breakpoints(0.0, 4.0), vec![0.8, 1.05, 2.3, 2.8]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Delayed<R> {
    road: R,
    delay: f64,
}

impl<R: Road> Delayed<R> {
    /// `road` read `delay >= 0` seconds later.
    pub fn new(road: R, delay: f64) -> Result<Self> {
        Ok(Delayed {
            road,
            delay: require_non_negative("delay", delay)?,
        })
    }

    /// The delay, s.
    pub fn delay(&self) -> f64 {
        self.delay
    }
}

impl<R: Road> Road for Delayed<R> {
    #[inline]
    fn height(&self, t: f64) -> f64 {
        self.road.height(t - self.delay)
    }

    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        self.road
            .breakpoints(t0 - self.delay, t1 - self.delay)
            .into_iter()
            .map(|b| b + self.delay)
            .filter(|b| *b > t0 && *b < t1)
            .collect()
    }

    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        for (o, &t) in out.iter_mut().zip(ts) {
            *o = self.road.height(t - self.delay);
        }
    }
}

impl<R: Road + ?Sized> Road for &R {
    #[inline]
    fn height(&self, t: f64) -> f64 {
        (**self).height(t)
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        (**self).breakpoints(t0, t1)
    }
    #[inline]
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        (**self).heights(ts, out)
    }
}
