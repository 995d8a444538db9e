//! A height profile over distance, interpolated by a natural cubic spline and driven over in
//! time.
//!
//! A profile is a height `z(x)` over distance, interpolated by a natural cubic spline and driven
//! over at a speed that may change linearly along the road (`x(t) = v0 t + a t^2 / 2`). The
//! spline is C2, so its knots are **not** breakpoints: the road enters the wheel's acceleration,
//! so a knot only makes the fourth time derivative of the state jump, which the solver's error
//! estimate sees and adapts to; landing on every knot would instead force one step per knot
//! (tens of thousands on a 500 m road). Only the end of the profile (after which the road stays
//! at its last height) is a breakpoint. The tests check that the results converge with the
//! tolerance.

use super::{Road, Travel};
use crate::error::{require_each, require_finite, QvmError, Result};

/// A road height profile over distance (natural cubic spline), driven over in time.
///
/// ```
/// use qvm_core::road::DistanceProfile;
/// use qvm_core::road::Road;
/// let p = DistanceProfile::from_samples(vec![0.0, 1.0, 2.0, 3.0], vec![0.0, 0.1, 0.0, -0.1], 2.0, None).unwrap();
/// assert!((p.height(0.5) - 0.1).abs() < 1e-15); // x = 1 m at 2 m/s
/// assert_eq!(p.breakpoints(0.0, 10.0), vec![1.5]); // the end of the road
/// assert_eq!(p.height(5.0), -0.1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DistanceProfile {
    xs: Vec<f64>,
    zs: Vec<f64>,
    m: Vec<f64>,
    uniform_dx: Option<f64>,
    travel: Travel,
    /// How far behind the front of the vehicle the wheel that reads it runs, m (0 but for a
    /// half car's rear wheel).
    behind: f64,
    /// The spectrum of a random road's realisation, from which its right track is drawn.
    origin: Option<std::sync::Arc<super::two_track::RandomOrigin>>,
}

impl DistanceProfile {
    /// A measured profile: distances strictly increasing (m), heights (m), at least 2 points.
    pub fn from_samples(
        xs: Vec<f64>,
        zs: Vec<f64>,
        speed: f64,
        speed_end: Option<f64>,
    ) -> Result<Self> {
        if xs.len() != zs.len() || xs.len() < 2 {
            return Err(QvmError::Inconsistent {
                field: "profile".into(),
                reason: format!(
                    "needs at least 2 (distance, height) pairs of equal length, got {} distances and {} heights",
                    xs.len(),
                    zs.len()
                ),
            });
        }
        require_each("distance", &xs, require_finite)?;
        require_each("height", &zs, require_finite)?;
        for (i, x) in xs.iter().enumerate() {
            if i > 0 && *x <= xs[i - 1] {
                return Err(QvmError::invalid(
                    &format!("distance[{i}]"),
                    *x,
                    "distances must increase strictly",
                ));
            }
        }
        let length = xs[xs.len() - 1] - xs[0];
        let travel = Travel::new(speed, speed_end, length.max(f64::MIN_POSITIVE))?;
        let dx = (xs[xs.len() - 1] - xs[0]) / (xs.len() - 1) as f64;
        let uniform = xs
            .iter()
            .enumerate()
            .all(|(i, x)| (x - (xs[0] + i as f64 * dx)).abs() <= 1e-9 * dx);
        let m = natural_spline(&xs, &zs);
        Ok(DistanceProfile {
            xs,
            zs,
            m,
            uniform_dx: uniform.then_some(dx),
            travel,
            behind: 0.0,
            origin: None,
        })
    }

    /// This profile as the realisation of a random road's spectrum.
    pub(super) fn with_origin(
        self,
        origin: std::sync::Arc<super::two_track::RandomOrigin>,
    ) -> Self {
        DistanceProfile {
            origin: Some(origin),
            ..self
        }
    }

    /// The spectrum this profile realises, for a random road (its right track draws on it).
    pub fn origin(&self) -> Option<&super::two_track::RandomOrigin> {
        self.origin.as_deref()
    }

    /// The knots `(distance, height)`.
    pub fn samples(&self) -> (&[f64], &[f64]) {
        (&self.xs, &self.zs)
    }

    /// How the profile is driven over.
    pub fn travel(&self) -> Travel {
        self.travel
    }

    /// Length of the profile, m.
    pub fn length(&self) -> f64 {
        self.xs[self.xs.len() - 1] - self.xs[0]
    }

    /// Time at which the end of the profile is reached (by a wheel behind: when it gets
    /// there), s.
    pub fn duration(&self) -> f64 {
        self.travel.time_at(self.length() + self.behind)
    }

    /// The same profile read by a wheel `distance` metres behind (`distance >= 0`): it meets
    /// each point when the vehicle has driven `distance` further, and the profile's start
    /// height until it reaches it.
    pub fn behind(&self, distance: f64) -> DistanceProfile {
        DistanceProfile {
            behind: self.behind + distance,
            ..self.clone()
        }
    }

    /// Height at distance `x` (the end values beyond the ends).
    pub fn height_at(&self, x: f64) -> f64 {
        let n = self.xs.len();
        if x <= self.xs[0] {
            return self.zs[0];
        }
        if x >= self.xs[n - 1] {
            return self.zs[n - 1];
        }
        let i = match self.uniform_dx {
            Some(dx) => (((x - self.xs[0]) / dx) as usize).min(n - 2),
            None => self
                .xs
                .partition_point(|v| *v <= x)
                .saturating_sub(1)
                .min(n - 2),
        };
        let (x0, x1) = (self.xs[i], self.xs[i + 1]);
        let h = x1 - x0;
        let (a, b) = (x1 - x, x - x0);
        (self.m[i] * a * a * a + self.m[i + 1] * b * b * b) / (6.0 * h)
            + (self.zs[i] / h - self.m[i] * h / 6.0) * a
            + (self.zs[i + 1] / h - self.m[i + 1] * h / 6.0) * b
    }
}

impl Road for DistanceProfile {
    fn height(&self, t: f64) -> f64 {
        self.height_at(self.xs[0] + self.travel.distance(t.max(0.0)) - self.behind)
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        // The end of the road, and for a wheel behind the start also the instant it gets there.
        let start = (self.behind > 0.0).then(|| self.travel.time_at(self.behind));
        let end = self.duration();
        start
            .into_iter()
            .chain([end])
            .filter(|b| *b > t0 && *b < t1)
            .collect()
    }
}

/// Second derivatives of the natural cubic spline through `(xs, zs)` (Thomas algorithm).
fn natural_spline(xs: &[f64], zs: &[f64]) -> Vec<f64> {
    let n = xs.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        let h0 = xs[i] - xs[i - 1];
        let h1 = xs[i + 1] - xs[i];
        let rhs = 6.0 * ((zs[i + 1] - zs[i]) / h1 - (zs[i] - zs[i - 1]) / h0);
        let diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        d[i] = (rhs - h0 * d[i - 1]) / diag;
    }
    for i in (1..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}
