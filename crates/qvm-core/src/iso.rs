//! ISO 8608 random road profiles and measured profiles, as roads in time.
//!
//! A profile is a height `z(x)` over distance, interpolated by a natural cubic spline and driven
//! over at a speed that may change linearly along the road (`x(t) = v0 t + a t^2 / 2`). The
//! spline is C2, so its knots are **not** breakpoints: the road enters the wheel's acceleration,
//! so a knot only makes the fourth time derivative of the state jump, which the solver's error
//! estimate sees and adapts to; landing on every knot would instead force one step per knot
//! (tens of thousands on a 500 m road). Only the end of the profile (after which the road stays
//! at its last height) is a breakpoint. The tests check that the results converge with the
//! tolerance.
//!
//! ISO 8608 roads are built by harmonic superposition: the band `[n_min, n_max]` (cycles/m) is
//! cut into `harmonics` equal bins; each bin's power `∫ Gd(n) dn` of the displacement PSD
//! `Gd(n) = Gd(n0) (n/n0)^-w` (`n0 = 0.1` cycles/m) gives the amplitude `sqrt(2 P_k)` of one
//! cosine at the bin's centre, with a phase drawn from a SplitMix64 generator seeded by `seed`.
//! The same seed gives the same phases on every platform (integer arithmetic); heights agree to
//! rounding (they go through the platform's `sin`/`cos`). The realisation's mean square over
//! the band is `∫ Gd dn`, for `w = 2` exactly `Gd(n0) n0^2 (1/n_min - 1/n_max)`.

use crate::error::{require_each, require_finite, require_positive, QvmError, Result};
use crate::road::Road;
use std::f64::consts::PI;

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const N0: f64 = 0.1;

/// ISO 8608 road classes A (very good) to H (very poor).
///
/// ```
/// use qvm_core::iso::RoadClass;
/// let c: RoadClass = "C".parse().unwrap();
/// assert_eq!(c.gd_n0(), 256e-6);
/// assert_eq!(c.limits(), (128e-6, 512e-6));
/// assert!("Z".parse::<RoadClass>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadClass {
    /// Gd(n0) = 16e-6 m^3.
    A,
    /// 64e-6.
    B,
    /// 256e-6.
    C,
    /// 1024e-6.
    D,
    /// 4096e-6.
    E,
    /// 16384e-6.
    F,
    /// 65536e-6.
    G,
    /// 262144e-6.
    H,
}

impl RoadClass {
    const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// The class's geometric-mean `Gd(n0)`, m^3.
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }

    /// The class limits of `Gd(n0)` (the factor-2 points around the mean), m^3.
    pub fn limits(self) -> (f64, f64) {
        let g = self.gd_n0();
        (if self == RoadClass::A { 0.0 } else { g / 2.0 }, 2.0 * g)
    }
}

impl std::str::FromStr for RoadClass {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        let names = "ABCDEFGH";
        match (s.len(), names.find(&s.to_ascii_uppercase())) {
            (1, Some(i)) => Ok(Self::ALL[i]),
            _ => Err(QvmError::UnknownName {
                kind: "road class".into(),
                name: s.into(),
                expected: "A, B, C, D, E, F, G, H".into(),
            }),
        }
    }
}

/// SplitMix64: a small, fast, portable generator (same sequence everywhere).
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A uniform number in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// How the vehicle moves along a profile: from `speed` at the start, with constant
/// acceleration, to `speed_end` at the end of the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Travel {
    /// Speed at the start, m/s.
    pub speed: f64,
    /// Acceleration along the road, m/s^2.
    pub accel: f64,
}

impl Travel {
    /// Constant speed or a linear ramp to `speed_end` over `length` metres.
    pub fn new(speed: f64, speed_end: Option<f64>, length: f64) -> Result<Self> {
        require_positive("speed", speed)?;
        let accel = match speed_end {
            None => 0.0,
            Some(v1) => {
                require_positive("speed_end", v1)?;
                (v1 * v1 - speed * speed) / (2.0 * length)
            }
        };
        Ok(Travel { speed, accel })
    }

    /// Distance travelled at time `t`.
    pub fn distance(&self, t: f64) -> f64 {
        self.speed * t + 0.5 * self.accel * t * t
    }

    /// Time at which the distance `x` is reached.
    pub fn time_at(&self, x: f64) -> f64 {
        if self.accel == 0.0 {
            x / self.speed
        } else {
            (-self.speed + (self.speed * self.speed + 2.0 * self.accel * x).sqrt()) / self.accel
        }
    }
}

/// A road height profile over distance (natural cubic spline), driven over in time.
///
/// ```
/// use qvm_core::iso::ProfileRoad;
/// use qvm_core::road::Road;
/// let p = ProfileRoad::from_samples(vec![0.0, 1.0, 2.0, 3.0], vec![0.0, 0.1, 0.0, -0.1], 2.0, None).unwrap();
/// assert!((p.height(0.5) - 0.1).abs() < 1e-15); // x = 1 m at 2 m/s
/// assert_eq!(p.breakpoints(0.0, 10.0), vec![1.5]); // the end of the road
/// assert_eq!(p.height(5.0), -0.1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileRoad {
    xs: Vec<f64>,
    zs: Vec<f64>,
    m: Vec<f64>,
    uniform_dx: Option<f64>,
    travel: Travel,
}

impl ProfileRoad {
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
        Ok(ProfileRoad {
            xs,
            zs,
            m,
            uniform_dx: uniform.then_some(dx),
            travel,
        })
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

    /// Time at which the end of the profile is reached, s.
    pub fn duration(&self) -> f64 {
        self.travel.time_at(self.length())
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

impl Road for ProfileRoad {
    fn height(&self, t: f64) -> f64 {
        self.height_at(self.xs[0] + self.travel.distance(t.max(0.0)))
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        let end = self.duration();
        if end > t0 && end < t1 {
            vec![end]
        } else {
            Vec::new()
        }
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

/// An ISO 8608 random road.
///
/// ```
/// use qvm_core::iso::{Iso8608, RoadClass};
/// let spec = Iso8608::class(RoadClass::C, 15.0, 200.0, 1);
/// let road = spec.profile().unwrap();
/// let (_, z) = road.samples();
/// let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
/// assert!((rms / spec.rms_height() - 1.0).abs() < 0.1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Iso8608 {
    /// `Gd(n0)`, m^3.
    pub gd_n0: f64,
    /// Waviness `w` (2 in ISO 8608's classes).
    pub waviness: f64,
    /// Lower end of the band, cycles/m.
    pub n_min: f64,
    /// Upper end of the band, cycles/m.
    pub n_max: f64,
    /// Road length, m.
    pub length: f64,
    /// Speed at the start, m/s.
    pub speed: f64,
    /// Speed at the end (constant speed when `None`), m/s.
    pub speed_end: Option<f64>,
    /// Seed of the phases.
    pub seed: u64,
    /// Number of harmonics; by default the spacing is a multiple of `1/length`, which makes
    /// the harmonics orthogonal over the road (its mean square is then exactly `∫ Gd dn`), with
    /// at most 2048 of them.
    pub harmonics: Option<usize>,
}

impl Iso8608 {
    /// A road of `class` at constant `speed` over `length` metres, default band 0.011-2.83.
    pub fn class(class: RoadClass, speed: f64, length: f64, seed: u64) -> Self {
        Iso8608 {
            gd_n0: class.gd_n0(),
            waviness: 2.0,
            n_min: 0.011,
            n_max: 2.83,
            length,
            speed,
            speed_end: None,
            seed,
            harmonics: None,
        }
    }

    /// Check every field; the error names it.
    pub fn validated(&self) -> Result<&Self> {
        require_positive("gd_n0", self.gd_n0)?;
        require_positive("waviness", self.waviness)?;
        require_positive("n_min", self.n_min)?;
        require_positive("n_max", self.n_max)?;
        if self.n_min >= self.n_max {
            return Err(QvmError::Inconsistent {
                field: "n_min".into(),
                reason: format!(
                    "the band needs n_min < n_max, got {} >= {}",
                    self.n_min, self.n_max
                ),
            });
        }
        require_positive("length", self.length)?;
        require_positive("speed", self.speed)?;
        if let Some(v) = self.speed_end {
            require_positive("speed_end", v)?;
        }
        if let Some(h) = self.harmonics {
            if h == 0 || h > 1 << 20 {
                return Err(QvmError::invalid(
                    "harmonics",
                    h as f64,
                    "must be between 1 and 1048576",
                ));
            }
        }
        Ok(self)
    }

    /// The PSD `Gd(n)`, m^3.
    pub fn psd(&self, n: f64) -> f64 {
        self.gd_n0 * (n / N0).powf(-self.waviness)
    }

    /// `∫ Gd dn` over `[a, b]`.
    fn band_power(&self, a: f64, b: f64) -> f64 {
        let w = self.waviness;
        let c = self.gd_n0 * N0.powf(w);
        if (w - 1.0).abs() < 1e-12 {
            c * (b / a).ln()
        } else {
            c * (b.powf(1.0 - w) - a.powf(1.0 - w)) / (1.0 - w)
        }
    }

    /// RMS height over the band, `sqrt(∫ Gd dn)`, m.
    pub fn rms_height(&self) -> f64 {
        self.band_power(self.n_min, self.n_max).sqrt()
    }

    /// Number of harmonics and their spacing, cycles/m.
    pub fn harmonic_spacing(&self) -> (usize, f64) {
        let band = self.n_max - self.n_min;
        match self.harmonics {
            Some(h) => (h, band / h as f64),
            None => {
                let per_length = (band * self.length / 2048.0).ceil().max(1.0);
                let dn = per_length / self.length;
                (((band / dn).round() as usize).max(1), dn)
            }
        }
    }

    /// The realisation on a grid of spacing `1/(16 n_max)` (at least 1000 intervals), as a
    /// drivable profile.
    pub fn profile(&self) -> Result<ProfileRoad> {
        self.validated()?;
        let intervals = ((self.length * 16.0 * self.n_max).ceil() as usize).max(1000);
        if intervals > 50_000_000 {
            return Err(QvmError::Inconsistent {
                field: "length".into(),
                reason: format!(
                    "{} m at n_max {} needs {intervals} profile points; shorten the road or lower n_max",
                    self.length, self.n_max
                ),
            });
        }
        let dx = self.length / intervals as f64;
        let mut z = vec![0.0; intervals + 1];
        let mut rng = SplitMix64::new(self.seed);
        let (count, dn) = self.harmonic_spacing();
        for k in 0..count {
            let a = self.n_min + k as f64 * dn;
            let amp = (2.0 * self.band_power(a, a + dn)).sqrt();
            let n = a + 0.5 * dn;
            let phase = 2.0 * PI * rng.next_f64();
            // Rotate the phasor by 2 pi n dx per point (re-anchored every 1024 points).
            let (sd, cd) = (2.0 * PI * n * dx).sin_cos();
            let mut j = 0;
            while j <= intervals {
                let (mut s, mut c) = (2.0 * PI * n * (j as f64 * dx) + phase).sin_cos();
                let end = (j + 1024).min(intervals + 1);
                for zj in &mut z[j..end] {
                    *zj += amp * c;
                    let c_next = c * cd - s * sd;
                    s = s * cd + c * sd;
                    c = c_next;
                }
                j = end;
            }
        }
        let xs: Vec<f64> = (0..=intervals).map(|j| j as f64 * dx).collect();
        ProfileRoad::from_samples(xs, z, self.speed, self.speed_end)
    }
}
