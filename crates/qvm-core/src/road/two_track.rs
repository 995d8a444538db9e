//! A random road's second track: the right wheels' ISO 8608 road, coherent with the left's.
//!
//! Two parallel tracks of an isotropic road surface (Robson 1979, docs/full-car.md) share
//! their spectrum, and their coherence at
//! wavenumber `n` and separation `B` follows from the surface's two-dimensional spectrum. For
//! the track spectrum `Gd(n) ∝ n^-w`, with `ν = w/2` and `x = 2π n B`,
//! `γ(n) = 2^(1-ν) x^ν K_ν(x) / Γ(ν)` (the cross-spectrum over the spectrum; real, from 1 at
//! `x = 0` to 0; `x K_1(x)` for ISO 8608's `w = 2`). The right track's harmonic `k` is the
//! left's, of the same amplitude, with its phase turned by `±acos γ_k`, the sign drawn from the
//! seed after the left's phases: each track has the spectrum exactly, and each harmonic's
//! cross-spectrum is `e^{±i acos γ_k}` times it, whose mean over the signs is `γ_k`. Over the
//! many harmonics in an estimator's frequency bin (or many seeds), the pair's
//! magnitude-squared coherence is `γ²`, which is what `scipy.signal.coherence` estimates; one
//! harmonic alone is fully coherent.

use super::{DistanceProfile, Iso8608};
use crate::error::{QvmError, Result};
use std::sync::{Arc, Mutex};

/// How a random road's right track relates to its left one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Coherence {
    /// An isotropic surface (Robson): the coherence falls with wavenumber and track width.
    #[default]
    Isotropic,
    /// The right track is the left's (coherence 1 at every wavenumber).
    Identical,
}

impl Coherence {
    /// Every coherence model.
    pub const ALL: [Coherence; 2] = [Coherence::Isotropic, Coherence::Identical];

    /// The name in the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            Coherence::Isotropic => "isotropic",
            Coherence::Identical => "identical",
        }
    }

    /// The coherence `γ` (the cross-spectrum over the spectrum) at wavenumber `n` (cycles/m)
    /// between tracks `separation` metres apart, for the spectrum's waviness.
    ///
    /// ```
    /// use qvm_core::road::Coherence;
    /// assert_eq!(Coherence::Isotropic.at(2.0, 0.5, 0.0), 1.0);
    /// // x K_1(x) at x = 2π 0.1 1.5 (scipy: 0.6264186016060478)
    /// assert!((Coherence::Isotropic.at(2.0, 0.1, 1.5) - 0.626_418_601_606_047_8).abs() < 1e-15);
    /// assert_eq!(Coherence::Identical.at(2.0, 0.5, 1.5), 1.0);
    /// ```
    pub fn at(self, waviness: f64, n: f64, separation: f64) -> f64 {
        debug_assert!(separation >= 0.0 && n >= 0.0);
        match self {
            Coherence::Identical => 1.0,
            Coherence::Isotropic => isotropic(waviness, n, separation),
        }
    }
}

impl Coherence {
    /// [`Coherence::at`] of inputs checked: a wavenumber and a separation must be finite and
    /// not negative (the error names them).
    pub fn checked_at(self, waviness: f64, n: f64, separation: f64) -> Result<f64> {
        for (field, x) in [("n", n), ("separation", separation)] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(QvmError::invalid(field, x, "must be finite and at least 0"));
            }
        }
        Ok(self.at(waviness, n, separation))
    }
}

impl std::str::FromStr for Coherence {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        Coherence::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "coherence".into(),
                name: s.into(),
                expected: "isotropic, identical".into(),
            })
    }
}

/// The isotropic surface's coherence `2^(1-ν) x^ν K_ν(x) / Γ(ν)`, `ν = w/2`, `x = 2π n B`.
fn isotropic(waviness: f64, n: f64, separation: f64) -> f64 {
    let x = 2.0 * std::f64::consts::PI * n * separation;
    if x <= 0.0 {
        return 1.0;
    }
    // Beyond, γ < 1e-290 (and I_ν, which the routine computes with K_ν, overflows).
    if x > 680.0 {
        return 0.0;
    }
    let nu = 0.5 * waviness;
    let (_, k) = puruspe::Inu_Knu(nu, x);
    let ln = (1.0 - nu) * std::f64::consts::LN_2 + nu * x.ln() + k.ln() - puruspe::gamma(nu).ln();
    // (At x → 0, x^ν K_ν(x) → 2^(ν-1) Γ(ν): 1 up to rounding.)
    ln.exp().clamp(0.0, 1.0)
}

/// What a realised ISO 8608 road keeps to draw its right track: its spectrum, and the right
/// tracks drawn so far by separation (a run asks for its right track at every corner and its
/// end; each separation's is drawn once).
#[derive(Debug)]
pub struct RandomOrigin {
    spec: Iso8608,
    right: Mutex<Vec<(u64, Arc<DistanceProfile>)>>,
}

impl PartialEq for RandomOrigin {
    fn eq(&self, other: &Self) -> bool {
        self.spec == other.spec
    }
}

impl RandomOrigin {
    /// The origin of a realisation of `spec`.
    pub(super) fn new(spec: Iso8608) -> Arc<Self> {
        Arc::new(RandomOrigin {
            spec,
            right: Mutex::new(Vec::new()),
        })
    }

    /// The spectrum this road realises.
    pub fn spec(&self) -> &Iso8608 {
        &self.spec
    }

    /// The right track `separation` metres from this left one, with the isotropic coherence.
    pub fn right_track(&self, separation: f64) -> Result<Arc<DistanceProfile>> {
        let key = separation.to_bits();
        let drawn = |cache: &Vec<(u64, Arc<DistanceProfile>)>| {
            cache
                .iter()
                .find(|(k, _)| *k == key)
                .map(|(_, p)| p.clone())
        };
        if let Some(p) = drawn(&self.right.lock().expect("not poisoned")) {
            return Ok(p);
        }
        let right = Arc::new(self.spec.right_track(separation)?);
        let mut cache = self.right.lock().expect("not poisoned");
        if let Some(p) = drawn(&cache) {
            return Ok(p);
        }
        cache.push((key, right.clone()));
        Ok(right)
    }
}

impl Iso8608 {
    /// The left and right tracks of this road, `separation` metres apart, with `coherence`:
    /// the left is [`Iso8608::realise`]'s; the right draws its phases' turns after the left's
    /// phases, from the same seed.
    ///
    /// ```
    /// use qvm_core::road::{Coherence, Iso8608, RoadClass};
    /// let spec = Iso8608::class(RoadClass::C, 15.0, 100.0, 3);
    /// let [l, r] = spec.realise_tracks(1.5, Coherence::Isotropic).unwrap();
    /// assert_eq!(l, spec.realise().unwrap());
    /// assert_ne!(l.samples().1, r.samples().1);
    /// let [l, r] = spec.realise_tracks(0.0, Coherence::Isotropic).unwrap();
    /// assert_eq!(l.samples(), r.samples());
    /// ```
    pub fn realise_tracks(
        &self,
        separation: f64,
        coherence: Coherence,
    ) -> Result<[DistanceProfile; 2]> {
        crate::error::require_finite("separation", separation)?;
        if separation < 0.0 {
            return Err(QvmError::invalid(
                "separation",
                separation,
                "must be at least 0 m: the distance between the tracks",
            ));
        }
        let left = self.realise()?;
        match coherence {
            Coherence::Identical => Ok([left.clone(), left]),
            Coherence::Isotropic => Ok([left, self.right_track(separation)?]),
        }
    }

    /// The right track `separation` metres from [`Iso8608::realise`]'s left one, with the
    /// isotropic coherence.
    fn right_track(&self, separation: f64) -> Result<DistanceProfile> {
        let (grid, harmonics, mut rng) = self.harmonics()?;
        let mut z = vec![0.0; grid.intervals + 1];
        for h in &harmonics {
            // The left's harmonic turned by ±acos γ (the sign drawn): the amplitude, so the
            // spectrum, is the left's, and the cross-spectrum's mean over the signs is γ times it.
            let delta = Coherence::Isotropic
                .at(self.waviness, h.n, separation)
                .acos();
            let turn = if rng.next_u64() >> 63 == 0 {
                delta
            } else {
                -delta
            };
            super::iso8608::add_harmonic(&mut z, h.amp, h.n, h.phase + turn, grid.dx);
        }
        grid.profile(self, z)
    }
}
