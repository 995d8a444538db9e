//! ISO 8608 random roads by harmonic superposition.
//!
//! ISO 8608 roads are built by harmonic superposition: the band `[n_min, n_max]` (cycles/m) is
//! cut into `harmonics` equal bins; each bin's power `∫ Gd(n) dn` of the displacement PSD
//! `Gd(n) = Gd(n0) (n/n0)^-w` (`n0 = 0.1` cycles/m) gives the amplitude `sqrt(2 P_k)` of one
//! cosine at the bin's centre, with a phase drawn from a SplitMix64 generator seeded by `seed`.
//! The same seed gives the same phases on every platform (integer arithmetic); heights agree to
//! rounding (they go through the platform's `sin`/`cos`). The realisation's mean square over
//! the band is `∫ Gd dn`, for `w = 2` exactly `Gd(n0) n0^2 (1/n_min - 1/n_max)`.

use super::travel::require_speed;
use super::DistanceProfile;
use crate::error::{require_positive, QvmError, Result};
use std::f64::consts::PI;

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const N0: f64 = 0.1;

/// ISO 8608 road classes A (very good) to H (very poor).
///
/// ```
/// use qvm_core::road::RoadClass;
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
    /// The class whose `Gd(n0)` is exactly `gd_n0`, if any.
    ///
    /// ```
    /// use qvm_core::road::RoadClass;
    /// assert_eq!(RoadClass::of_gd_n0(256e-6), Some(RoadClass::C));
    /// assert_eq!(RoadClass::of_gd_n0(3e-5), None);
    /// ```
    pub fn of_gd_n0(gd_n0: f64) -> Option<RoadClass> {
        Self::ALL.into_iter().find(|c| c.gd_n0() == gd_n0)
    }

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

    /// The class's geometric-mean `Gd(n0)`, m^3: `16e-6 4^k` for class `k` (A = 0).
    pub const fn gd_n0(self) -> f64 {
        let mut g = 16e-6;
        let mut k = self as i32;
        while k > 0 {
            g *= 4.0;
            k -= 1;
        }
        g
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

/// An ISO 8608 random road.
///
/// ```
/// use qvm_core::road::{Iso8608, RoadClass};
/// let spec = Iso8608::class(RoadClass::C, 15.0, 200.0, 1);
/// let road = spec.realise().unwrap();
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
            waviness: Self::DEFAULT_WAVINESS,
            n_min: Self::DEFAULT_BAND.0,
            n_max: Self::DEFAULT_BAND.1,
            length,
            speed,
            speed_end: None,
            seed,
            harmonics: None,
        }
    }

    /// The largest seed, 2^53 - 1: every seed is then exact as a parameter value (an f64).
    pub const MAX_SEED: u64 = (1 << 53) - 1;

    /// The class of [`Iso8608::default_road`].
    pub const DEFAULT_CLASS: RoadClass = RoadClass::C;

    /// ISO 8608's waviness of its classes.
    pub const DEFAULT_WAVINESS: f64 = 2.0;
    /// The default band `(n_min, n_max)`, cycles/m.
    pub const DEFAULT_BAND: (f64, f64) = (0.011, 2.83);
    /// The default road's speed (m/s), length (m) and seed.
    pub const DEFAULT_SPEED: f64 = 15.0;
    /// See [`Iso8608::DEFAULT_SPEED`].
    pub const DEFAULT_LENGTH: f64 = 500.0;
    /// See [`Iso8608::DEFAULT_SPEED`].
    pub const DEFAULT_SEED: u64 = 1;

    /// The default road of the front ends: 500 m of class C at 15 m/s, seed 1 (the road
    /// registry's defaults too).
    pub fn default_road() -> Self {
        Iso8608::class(
            Iso8608::DEFAULT_CLASS,
            Self::DEFAULT_SPEED,
            Self::DEFAULT_LENGTH,
            Self::DEFAULT_SEED,
        )
    }

    /// The road of the registry's values (`gd_n0, waviness, n_min, n_max, length, speed,
    /// speed_end, seed, harmonics`; `speed_end` and `harmonics` `NaN` when left out),
    /// validated.
    ///
    /// ```
    /// use qvm_core::road::Iso8608;
    /// let r = Iso8608::default_road();
    /// assert_eq!(Iso8608::of_values(&r.values()).unwrap(), r);
    /// let nan = f64::NAN;
    /// assert!(Iso8608::of_values(&[256e-6, 2.0, 0.011, 2.83, 500.0, 15.0, nan, 1.5, nan]).is_err());
    /// ```
    pub fn of_values(v: &[f64]) -> Result<Self> {
        if v.len() != 9 {
            return Err(QvmError::Inconsistent {
                field: "road".into(),
                reason: format!("an ISO 8608 road takes 9 values, got {}", v.len()),
            });
        }
        let seed = v[7];
        if !(seed.fract() == 0.0 && seed >= 0.0 && seed <= Self::MAX_SEED as f64) {
            return Err(QvmError::invalid(
                "seed",
                seed,
                &format!("must be an integer from 0 to {}", Self::MAX_SEED),
            ));
        }
        let harmonics = match v[8] {
            h if h.is_nan() => None,
            // (The range is validated's.)
            h if h.fract() == 0.0 && (0.0..=9e15).contains(&h) => Some(h as usize),
            h => {
                return Err(QvmError::invalid(
                    "harmonics",
                    h,
                    "must be a whole number between 1 and 1048576",
                ))
            }
        };
        let spec = Iso8608 {
            gd_n0: v[0],
            waviness: v[1],
            n_min: v[2],
            n_max: v[3],
            length: v[4],
            speed: v[5],
            speed_end: super::kinds::optional(v[6]),
            seed: seed as u64,
            harmonics,
        };
        spec.validated()?;
        Ok(spec)
    }

    /// The values of the registry's parameters ([`Iso8608::of_values`]).
    pub fn values(&self) -> Vec<f64> {
        vec![
            self.gd_n0,
            self.waviness,
            self.n_min,
            self.n_max,
            self.length,
            self.speed,
            self.speed_end.unwrap_or(f64::NAN),
            self.seed as f64,
            self.harmonics.map_or(f64::NAN, |h| h as f64),
        ]
    }

    /// Check every field; the error names it.
    pub fn validated(&self) -> Result<&Self> {
        if self.seed > Self::MAX_SEED {
            return Err(QvmError::invalid(
                "seed",
                self.seed as f64,
                &format!("must be an integer from 0 to {}", Self::MAX_SEED),
            ));
        }
        require_positive("gd_n0", self.gd_n0)?;
        if self.gd_n0 > 1.0 {
            return Err(QvmError::invalid(
                "gd_n0",
                self.gd_n0,
                "must be at most 1 m^3 (class H is 0.016 m^3)",
            ));
        }
        require_positive("waviness", self.waviness)?;
        if self.waviness > 10.0 {
            return Err(QvmError::invalid(
                "waviness",
                self.waviness,
                "must be at most 10 (ISO 8608's classes use 2; measured roads lie within 1.5-3.5)",
            ));
        }
        require_positive("n_min", self.n_min)?;
        require_positive("n_max", self.n_max)?;
        if self.n_max > 100.0 {
            return Err(QvmError::invalid(
                "n_max",
                self.n_max,
                "must be at most 100 cycles/m (ISO 8608's band ends at 2.83; shorter waves are \
                 within the tire's contact patch)",
            ));
        }
        if self.n_min >= self.n_max {
            return Err(QvmError::Inconsistent {
                field: "n_min/n_max".into(),
                reason: format!(
                    "the band needs n_min < n_max, got {} >= {}",
                    crate::error::readable(self.n_min),
                    crate::error::readable(self.n_max)
                ),
            });
        }
        require_positive("length", self.length)?;
        require_speed("speed", self.speed)?;
        if let Some(v) = self.speed_end {
            require_speed("speed_end", v)?;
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
    pub fn realise(&self) -> Result<DistanceProfile> {
        let (grid, harmonics, _) = self.harmonics()?;
        let mut z = vec![0.0; grid.intervals + 1];
        for h in &harmonics {
            add_harmonic(&mut z, h.amp, h.n, h.phase, grid.dx);
        }
        grid.profile(self, z)
    }

    /// The grid, the harmonics with their phases, and the generator after drawing them.
    pub(super) fn harmonics(&self) -> Result<(Grid, Vec<Harmonic>, SplitMix64)> {
        self.validated()?;
        let intervals = ((self.length * 16.0 * self.n_max).ceil() as usize).max(1000);
        if intervals > 50_000_000 {
            return Err(QvmError::Inconsistent {
                field: "length".into(),
                reason: format!(
                    "{} m at n_max {} needs {intervals} profile points; shorten the road or lower n_max",
                    crate::error::readable(self.length),
                    crate::error::readable(self.n_max)
                ),
            });
        }
        let (count, dn) = self.harmonic_spacing();
        // Each harmonic visits every point: refuse a road that would take minutes to build.
        if intervals as f64 * count as f64 > 4e9 {
            return Err(QvmError::Inconsistent {
                field: "length".into(),
                reason: format!(
                    "{} m at n_max {} with {count} harmonics is {} point updates, more than 4e9; \
                     shorten the road or lower n_max or harmonics",
                    self.length,
                    self.n_max,
                    crate::error::readable(intervals as f64 * count as f64)
                ),
            });
        }
        let dx = self.length / intervals as f64;
        let mut rng = SplitMix64::new(self.seed);
        let mut harmonics = Vec::with_capacity(count);
        for k in 0..count {
            let a = self.n_min + k as f64 * dn;
            let amp = (2.0 * self.band_power(a, a + dn)).sqrt();
            if !amp.is_finite() {
                return Err(QvmError::Inconsistent {
                    field: "waviness".into(),
                    reason: format!(
                        "the spectrum Gd(n0) (n/n0)^-w is not finite at n = {a} cycles/m; check \
                         gd_n0, waviness and n_min"
                    ),
                });
            }
            let phase = 2.0 * PI * rng.next_f64();
            harmonics.push(Harmonic {
                amp,
                n: a + 0.5 * dn,
                phase,
            });
        }
        Ok((Grid { intervals, dx }, harmonics, rng))
    }
}

/// The grid a realisation is computed on.
pub(super) struct Grid {
    pub(super) intervals: usize,
    pub(super) dx: f64,
}

impl Grid {
    /// The profile of the heights `z` on this grid, remembering `spec` as its origin.
    pub(super) fn profile(&self, spec: &Iso8608, z: Vec<f64>) -> Result<DistanceProfile> {
        let xs: Vec<f64> = (0..=self.intervals).map(|j| j as f64 * self.dx).collect();
        Ok(
            DistanceProfile::from_samples(xs, z, spec.speed, spec.speed_end)?
                .with_origin(super::two_track::RandomOrigin::new(spec.clone())),
        )
    }
}

/// One cosine of a realisation: amplitude (m), wavenumber (cycles/m), phase.
pub(super) struct Harmonic {
    pub(super) amp: f64,
    pub(super) n: f64,
    pub(super) phase: f64,
}

/// Add `amp cos(2π n x + phase)` at the grid's points `x = j dx`.
pub(super) fn add_harmonic(z: &mut [f64], amp: f64, n: f64, phase: f64, dx: f64) {
    // Rotate the phasor by 2 pi n dx per point (re-anchored every 1024 points).
    let (sd, cd) = (2.0 * PI * n * dx).sin_cos();
    let mut j = 0;
    while j < z.len() {
        let (mut s, mut c) = (2.0 * PI * n * (j as f64 * dx) + phase).sin_cos();
        let end = (j + 1024).min(z.len());
        for zj in &mut z[j..end] {
            *zj += amp * c;
            let c_next = c * cd - s * sd;
            s = s * cd + c * sd;
            c = c_next;
        }
        j = end;
    }
}
