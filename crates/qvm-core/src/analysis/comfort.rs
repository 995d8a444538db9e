//! ISO 2631-1 frequency weightings and ride-comfort metrics.
//!
//! A weighting is the cascade of the standard's analogue filters (Annex A):
//!
//! ```text
//! band limit   H_h = s^2 / (s^2 + ω1 s/Q1 + ω1^2)       H_l = ω2^2 / (s^2 + ω2 s/Q1 + ω2^2)
//! a-v transition  H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s^2/ω4^2)
//! upward step     H_s = (s^2 + ω5 s/Q5 + ω5^2) / (s^2 + ω6 s/Q6 + ω6^2)
//! ```
//!
//! with `Q1 = 1/sqrt(2)` and the parameters of [`Weighting::params`]. It is applied **causally**:
//! each second-order section is discretised by the bilinear transform, pre-warped at its own
//! characteristic frequency, and run forward once (a zero-phase forward-backward pass would
//! square the weighting). The sampling rate must put the band limit `f2` well below Nyquist.

use crate::error::{
    require_each, require_finite, require_non_negative, require_positive, QvmError, Result,
};
use nalgebra::Complex;
use std::f64::consts::PI;

/// The frequency weightings of ISO 2631-1.
///
/// ```
/// use qvm_core::analysis::comfort::Weighting;
/// assert!((Weighting::Wk.gain(6.3) - 1.054).abs() < 0.01);
/// assert_eq!("wd".parse::<Weighting>().unwrap(), Weighting::Wd);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Vertical whole-body vibration (z axis, seated, standing, recumbent).
    Wk,
    /// Horizontal whole-body vibration (x, y axes).
    Wd,
    /// Motion sickness (vertical).
    Wf,
    /// Rotational whole-body vibration (roll, pitch, yaw of a seat), on angular acceleration.
    We,
}

/// Parameters of a weighting (frequencies in Hz; `None` is an infinite frequency, that is the
/// factor is absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParams {
    /// High-pass corner.
    pub f1: f64,
    /// Low-pass corner.
    pub f2: f64,
    /// Transition numerator corner.
    pub f3: Option<f64>,
    /// Transition denominator corner.
    pub f4: f64,
    /// Transition quality.
    pub q4: f64,
    /// Upward step `(f5, Q5, f6, Q6)`.
    pub step: Option<(f64, f64, f64, f64)>,
}

impl Weighting {
    /// The parameters of ISO 2631-1 Table A.2.
    pub fn params(self) -> WeightingParams {
        match self {
            Weighting::Wk => WeightingParams {
                f1: 0.4,
                f2: 100.0,
                f3: Some(12.5),
                f4: 12.5,
                q4: 0.63,
                step: Some((2.37, 0.91, 3.35, 0.91)),
            },
            Weighting::Wd => WeightingParams {
                f1: 0.4,
                f2: 100.0,
                f3: Some(2.0),
                f4: 2.0,
                q4: 0.63,
                step: None,
            },
            Weighting::We => WeightingParams {
                f1: 0.4,
                f2: 100.0,
                f3: Some(1.0),
                f4: 1.0,
                q4: 0.63,
                step: None,
            },
            Weighting::Wf => WeightingParams {
                f1: 0.08,
                f2: 0.63,
                f3: None,
                f4: 0.25,
                q4: 0.86,
                step: Some((0.0625, 0.80, 0.1, 0.80)),
            },
        }
    }

    /// The analogue sections as `(b, a, ω_warp)`: `b2 s^2 + b1 s + b0` over `a2 s^2 + a1 s + a0`.
    fn sections(self) -> Vec<([f64; 3], [f64; 3], f64)> {
        let p = self.params();
        let q1 = std::f64::consts::FRAC_1_SQRT_2;
        let w = |f: f64| 2.0 * PI * f;
        let (w1, w2, w4) = (w(p.f1), w(p.f2), w(p.f4));
        let mut out = vec![
            ([0.0, 0.0, 1.0], [w1 * w1, w1 / q1, 1.0], w1),
            ([w2 * w2, 0.0, 0.0], [w2 * w2, w2 / q1, 1.0], w2),
        ];
        let b1 = p.f3.map_or(0.0, |f3| 1.0 / w(f3));
        out.push((
            [1.0, b1, 0.0],
            [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)],
            w4,
        ));
        if let Some((f5, q5, f6, q6)) = p.step {
            let (w5, w6) = (w(f5), w(f6));
            out.push(([w5 * w5, w5 / q5, 1.0], [w6 * w6, w6 / q6, 1.0], w6));
        }
        out
    }

    /// `|W(j 2 pi f)|` of the analogue weighting.
    pub fn gain(self, f: f64) -> f64 {
        self.response(f).norm()
    }

    /// [`Weighting::gain`] at each of `f` (Hz, finite and `>= 0`).
    ///
    /// ```
    /// use qvm_core::analysis::comfort::Weighting;
    /// assert_eq!(Weighting::Wk.gains(&[6.3]).unwrap()[0], Weighting::Wk.gain(6.3));
    /// assert!(Weighting::Wk.gains(&[f64::NAN]).unwrap_err().to_string().contains("f[0]"));
    /// ```
    pub fn gains(self, f: &[f64]) -> Result<Vec<f64>> {
        require_each("f", f, require_non_negative)?;
        Ok(f.iter().map(|&x| self.gain(x)).collect())
    }

    /// `W(j 2 pi f)` of the analogue weighting.
    pub fn response(self, f: f64) -> Complex<f64> {
        let s = Complex::new(0.0, 2.0 * PI * f);
        self.sections()
            .iter()
            .map(|(b, a, _)| (s * s * b[2] + s * b[1] + b[0]) / (s * s * a[2] + s * a[1] + a[0]))
            .product()
    }

    /// Check that `fs` (Hz) keeps the band limit `f2` below 0.4 fs, where the bilinear
    /// sections are valid; the error names `fs` and the largest usable `dt_out`.
    ///
    /// ```
    /// use qvm_core::analysis::comfort::Weighting;
    /// assert!(Weighting::Wk.check_rate(1000.0).is_ok());
    /// assert!(Weighting::Wk.check_rate(100.0).is_err());
    /// ```
    pub fn check_rate(self, fs: f64) -> Result<()> {
        require_positive("fs", fs)?;
        if fs > 1e9 {
            return Err(QvmError::invalid(
                "fs",
                fs,
                "must be at most 1e9 Hz (the bilinear transform's coefficients overflow beyond)",
            ));
        }
        let f2 = self.params().f2;
        if f2 > 0.4 * fs {
            return Err(QvmError::invalid(
                "fs",
                fs,
                &format!(
                    "the {self:?} band limit of {f2} Hz must stay below 0.4 fs: sample at \
                     {} Hz or more (dt_out <= {})",
                    2.5 * f2,
                    1.0 / (2.5 * f2)
                ),
            ));
        }
        Ok(())
    }

    /// The weighting applied causally to `signal` sampled at `fs` Hz.
    ///
    /// ```
    /// use qvm_core::analysis::comfort::Weighting;
    /// let fs = 1000.0;
    /// let x: Vec<f64> = (0..20000).map(|i| (2.0 * std::f64::consts::PI * 6.3 * i as f64 / fs).sin()).collect();
    /// let y = Weighting::Wk.filter(&x, fs).unwrap();
    /// let tail = &y[10000..];
    /// let rms = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
    /// assert!((rms - Weighting::Wk.gain(6.3) / 2f64.sqrt()).abs() < 0.005);
    /// assert!(Weighting::Wk.filter(&x, 100.0).is_err());
    /// ```
    pub fn filter(self, signal: &[f64], fs: f64) -> Result<Vec<f64>> {
        self.check_rate(fs)?;
        require_each("signal", signal, require_finite)?;
        let mut y = signal.to_vec();
        for (b, a, w0) in self.sections() {
            let k = w0 / (w0 / (2.0 * fs)).tan();
            let k2 = k * k;
            let bz = [
                b[2] * k2 + b[1] * k + b[0],
                2.0 * (b[0] - b[2] * k2),
                b[2] * k2 - b[1] * k + b[0],
            ];
            let az = [
                a[2] * k2 + a[1] * k + a[0],
                2.0 * (a[0] - a[2] * k2),
                a[2] * k2 - a[1] * k + a[0],
            ];
            let (b0, b1, b2) = (bz[0] / az[0], bz[1] / az[0], bz[2] / az[0]);
            let (a1, a2) = (az[1] / az[0], az[2] / az[0]);
            // Direct form II transposed.
            let (mut s1, mut s2) = (0.0, 0.0);
            for v in y.iter_mut() {
                let x = *v;
                let out = b0 * x + s1;
                s1 = b1 * x - a1 * out + s2;
                s2 = b2 * x - a2 * out;
                *v = out;
            }
        }
        Ok(y)
    }
}

impl Default for Weighting {
    /// Wk, the vertical weighting of a seated driver.
    fn default() -> Self {
        Weighting::Wk
    }
}

impl std::fmt::Display for Weighting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wf => "Wf",
            Weighting::We => "We",
        })
    }
}

impl std::str::FromStr for Weighting {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "wk" => Ok(Weighting::Wk),
            "wd" => Ok(Weighting::Wd),
            "wf" => Ok(Weighting::Wf),
            "we" => Ok(Weighting::We),
            _ => Err(QvmError::UnknownName {
                kind: "weighting".into(),
                name: s.into(),
                expected: "Wk, Wd, Wf, We".into(),
            }),
        }
    }
}

/// Comfort metrics of a weighted acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComfortMetrics {
    /// Weighted RMS acceleration `a_w`, m/s^2.
    pub a_w: f64,
    /// Peak of `|a_w(t)|` over `a_w`.
    pub crest_factor: f64,
    /// Maximum transient vibration value: the largest 1 s running RMS, m/s^2.
    pub mtvv: f64,
    /// Vibration dose value `(∫ a_w^4 dt)^(1/4)`, m/s^1.75.
    pub vdv: f64,
    /// The ISO 2631-1 (Annex C) comfort band `a_w` falls in.
    pub band: &'static str,
}

/// The comfort band of ISO 2631-1 Annex C for `a_w` (m/s^2); the standard's bands overlap, and
/// an `a_w` in an overlap gets both names.
///
/// ```
/// assert_eq!(qvm_core::analysis::comfort::comfort_band(0.2), "not uncomfortable");
/// assert_eq!(qvm_core::analysis::comfort::comfort_band(0.9), "fairly uncomfortable / uncomfortable");
/// ```
pub fn comfort_band(a_w: f64) -> &'static str {
    match a_w {
        x if x < 0.315 => "not uncomfortable",
        x if x < 0.5 => "a little uncomfortable",
        x if x < 0.63 => "a little uncomfortable / fairly uncomfortable",
        x if x < 0.8 => "fairly uncomfortable",
        x if x < 1.0 => "fairly uncomfortable / uncomfortable",
        x if x < 1.25 => "uncomfortable",
        x if x < 1.6 => "uncomfortable / very uncomfortable",
        x if x < 2.0 => "very uncomfortable",
        x if x < 2.5 => "very uncomfortable / extremely uncomfortable",
        _ => "extremely uncomfortable",
    }
}

/// Vibration dose value `(Σ x^4 / fs)^(1/4)` of a signal sampled at `fs`.
///
/// ```
/// // A sine of amplitude 2 over 10 s: VDV = 2 (3 * 10 / 8)^(1/4).
/// let fs = 1000.0;
/// let x: Vec<f64> = (0..10_000).map(|i| 2.0 * (2.0 * std::f64::consts::PI * i as f64 / fs).sin()).collect();
/// assert!((qvm_core::analysis::comfort::vdv(&x, fs) - 2.0 * (30.0f64 / 8.0).powf(0.25)).abs() < 1e-9);
/// ```
pub fn vdv(x: &[f64], fs: f64) -> f64 {
    (x.iter().map(|v| v.powi(4)).sum::<f64>() / fs).powf(0.25)
}

/// The metrics of an already weighted signal sampled at `fs` Hz.
pub fn metrics(weighted: &[f64], fs: f64) -> Result<ComfortMetrics> {
    require_positive("fs", fs)?;
    if weighted.is_empty() {
        return Err(QvmError::Inconsistent {
            field: "signal".into(),
            reason: "is empty".into(),
        });
    }
    let n = weighted.len();
    let sq: Vec<f64> = weighted.iter().map(|v| v * v).collect();
    let a_w = (sq.iter().sum::<f64>() / n as f64).sqrt();
    let peak = weighted.iter().map(|v| v.abs()).fold(0.0, f64::max);
    // 1 s running RMS (the whole signal if it is shorter).
    let win = ((fs.round() as usize).max(1)).min(n);
    let mut acc: f64 = sq[..win].iter().sum();
    let mut best = acc;
    for i in win..n {
        acc += sq[i] - sq[i - win];
        best = best.max(acc);
    }
    let mtvv = (best.max(0.0) / win as f64).sqrt();
    Ok(ComfortMetrics {
        a_w,
        crest_factor: if a_w > 0.0 { peak / a_w } else { 0.0 },
        mtvv,
        vdv: vdv(weighted, fs),
        band: comfort_band(a_w),
    })
}

/// Weight `signal` (sampled at `fs`) with `weighting` and compute its metrics.
pub fn assess(signal: &[f64], fs: f64, weighting: Weighting) -> Result<ComfortMetrics> {
    metrics(&weighting.filter(signal, fs)?, fs)
}

/// Comfort and road holding of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideMetrics {
    /// Comfort metrics of the weighted body acceleration.
    pub comfort: ComfortMetrics,
    /// RMS of the dynamic tire force `F_t`, N.
    pub rms_dynamic_tire_load: f64,
    /// That RMS over the static load `g (m_s + m_u)`.
    pub dynamic_load_ratio: f64,
    /// Largest `|z_s - z_u|`, m.
    pub max_suspension_travel: f64,
}

/// The samples of an output grid `t` that lie on its uniform spacing, and that spacing: all of
/// them, or all but a last sample that a run's end time put off the grid (a filter that assumes
/// one sampling rate must not take it).
///
/// ```
/// use qvm_core::analysis::comfort::uniform_samples;
/// assert_eq!(uniform_samples(&[0.0, 0.5, 1.0, 1.25]).unwrap(), (3, 0.5));
/// assert_eq!(uniform_samples(&[0.0, 0.5, 1.0, 1.5]).unwrap(), (4, 0.5));
/// assert!(uniform_samples(&[0.0, 0.5, 0.7, 1.2]).is_err());
/// ```
pub fn uniform_samples(t: &[f64]) -> Result<(usize, f64)> {
    if t.len() < 3 {
        return Err(QvmError::Inconsistent {
            field: "t".into(),
            reason: format!(
                "{} samples are too few for comfort metrics (need 3)",
                t.len()
            ),
        });
    }
    let dt = t[1] - t[0];
    let close = |d: f64| (d - dt).abs() <= 1e-6 * dt.abs();
    let mut n = t.len();
    if !close(t[n - 1] - t[n - 2]) {
        n -= 1;
    }
    if !(dt > 0.0 && t[..n].windows(2).all(|w| close(w[1] - w[0]))) {
        return Err(QvmError::Inconsistent {
            field: "t".into(),
            reason: "the samples must lie on a uniform grid".into(),
        });
    }
    Ok((n, dt))
}

/// Ride metrics of a run's samples on its output grid, the body acceleration weighted by
/// `weighting`.
pub fn ride_metrics(
    samples: &[crate::Sample],
    static_load: f64,
    weighting: Weighting,
) -> Result<RideMetrics> {
    let column = |f: fn(&crate::Sample) -> f64| samples.iter().map(f).collect::<Vec<f64>>();
    ride_metrics_of(
        &column(|s| s.t),
        &column(|s| s.body_acceleration),
        &column(|s| s.tire_force),
        &column(|s| s.suspension_travel),
        static_load,
        weighting,
    )
}

/// [`ride_metrics`] of a run kept as its times and states with its mode record (see
/// [`crate::StateRun`]): the same numbers, from the same samples.
pub fn ride_metrics_of_states(
    config: &crate::SimulationConfig,
    record: &crate::ModeRecord,
    t: &[f64],
    states: &[f64],
    weighting: Weighting,
) -> Result<RideMetrics> {
    let mut samples = Vec::with_capacity(t.len());
    record.derive(config, t, states, |s| samples.push(*s))?;
    ride_metrics(&samples, config.vehicle.static_tire_load(), weighting)
}

/// [`ride_metrics`] from the signals themselves, sampled at the times `t` (equal lengths; see
/// [`uniform_samples`] for which samples count).
pub fn ride_metrics_of(
    t: &[f64],
    body_acceleration: &[f64],
    tire_force: &[f64],
    suspension_travel: &[f64],
    static_load: f64,
    weighting: Weighting,
) -> Result<RideMetrics> {
    require_positive("static_load", static_load)?;
    if tire_force.len() != body_acceleration.len()
        || suspension_travel.len() != body_acceleration.len()
        || t.len() != body_acceleration.len()
    {
        return Err(QvmError::Inconsistent {
            field: "signals".into(),
            reason: "times, body acceleration, tire force and suspension travel need equal lengths"
                .into(),
        });
    }
    let (n, dt_out) = uniform_samples(t)?;
    let (body_acceleration, tire_force, suspension_travel) = (
        &body_acceleration[..n],
        &tire_force[..n],
        &suspension_travel[..n],
    );
    let comfort = assess(body_acceleration, 1.0 / dt_out, weighting)?;
    let (rms_ft, ratio, travel) = road_holding(tire_force, suspension_travel, static_load)?;
    Ok(RideMetrics {
        comfort,
        rms_dynamic_tire_load: rms_ft,
        dynamic_load_ratio: ratio,
        max_suspension_travel: travel,
    })
}

/// Road holding and travel of one wheel: the RMS of its dynamic tire force `F_t`, that over
/// its static load, and the largest `|z_s - z_u|`.
pub fn road_holding(
    tire_force: &[f64],
    suspension_travel: &[f64],
    static_load: f64,
) -> Result<(f64, f64, f64)> {
    require_positive("static_load", static_load)?;
    let n = tire_force.len().max(1) as f64;
    let rms_ft = (tire_force.iter().map(|f| f * f).sum::<f64>() / n).sqrt();
    let travel = suspension_travel
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max);
    Ok((rms_ft, rms_ft / static_load, travel))
}

/// The systems [`crate::vehicle_model::ride::ride_comparison`] runs, in order.
pub const RIDE_SYSTEMS: [crate::SystemKind; 4] = [
    crate::SystemKind::PassiveLinear,
    crate::SystemKind::Passive,
    crate::SystemKind::Active,
    crate::SystemKind::SemiActive,
];
