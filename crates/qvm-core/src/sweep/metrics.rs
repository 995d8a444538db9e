//! The scalar metrics a sweep reports per point.

use crate::analysis::comfort::{ride_metrics, Weighting};
use crate::error::{QvmError, Result};
use crate::run::{objective, simulate, SimulationConfig};

/// A metric of one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// The paper's objective (Eq. 24).
    F,
    /// ISO 2631-1 weighted RMS body acceleration (Wk), m/s².
    AW,
    /// The vibration dose value, m/s^1.75.
    Vdv,
    /// The maximum transient vibration value, m/s².
    Mtvv,
    /// RMS dynamic tire load over the static load.
    TireLoadRatio,
    /// Peak body acceleration, m/s².
    PeakBodyAcceleration,
    /// Largest suspension travel, m.
    MaxTravel,
    /// Time with a negative contact force (bilateral tire), s.
    ContactLossTime,
    /// Time in the air (unilateral tire), s.
    AirborneTime,
    /// Net work of the device on the masses, J (negative: dissipated).
    DeviceEnergy,
    /// Right-hand-side evaluations.
    Nfev,
}

impl Metric {
    /// Every metric, in the order the CLI lists them.
    pub const ALL: [Metric; 11] = [
        Metric::F,
        Metric::AW,
        Metric::Vdv,
        Metric::Mtvv,
        Metric::TireLoadRatio,
        Metric::PeakBodyAcceleration,
        Metric::MaxTravel,
        Metric::ContactLossTime,
        Metric::AirborneTime,
        Metric::DeviceEnergy,
        Metric::Nfev,
    ];

    /// The metric's name in the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            Metric::F => "f",
            Metric::AW => "a_w",
            Metric::Vdv => "vdv",
            Metric::Mtvv => "mtvv",
            Metric::TireLoadRatio => "tire_load_ratio",
            Metric::PeakBodyAcceleration => "peak_body_acceleration",
            Metric::MaxTravel => "max_travel",
            Metric::ContactLossTime => "contact_loss_time",
            Metric::AirborneTime => "airborne_time",
            Metric::DeviceEnergy => "device_energy",
            Metric::Nfev => "nfev",
        }
    }

    /// Whether the metric is a corner's (one column per corner of a model of several) rather
    /// than the whole vehicle's.
    pub fn per_corner(self) -> bool {
        !matches!(
            self,
            Metric::F | Metric::AW | Metric::Vdv | Metric::Mtvv | Metric::Nfev
        )
    }

    /// Whether the metric comes from ISO 2631-1's weighted comfort, which needs an output
    /// rate the weighting can follow.
    pub fn needs_comfort(self) -> bool {
        matches!(
            self,
            Metric::AW | Metric::Vdv | Metric::Mtvv | Metric::TireLoadRatio
        )
    }

    /// Whether the metric needs the run's samples (not only its summary).
    fn needs_samples(self) -> bool {
        !matches!(
            self,
            Metric::F | Metric::ContactLossTime | Metric::AirborneTime | Metric::Nfev
        )
    }
}

impl std::str::FromStr for Metric {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        Metric::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "metric".into(),
                name: s.into(),
                expected: Metric::ALL.map(|m| m.name()).join(", "),
            })
    }
}

/// The columns of `metrics` on a model of the `corners` named: a corner's metric once per
/// corner after its name (`front_max_travel`), the others once.
pub(super) fn corner_columns(metrics: &[Metric], corners: &[&str]) -> Vec<String> {
    metrics
        .iter()
        .flat_map(|&m| {
            if m.per_corner() {
                corners
                    .iter()
                    .map(|c| format!("{c}_{}", m.name()))
                    .collect()
            } else {
                vec![m.name().to_string()]
            }
        })
        .collect()
}

/// A point's run as a sweep measures it: the quarter car's or the half car's.
pub(crate) trait Measured: Send + Sync {
    /// Builds its laws: a law's own refusals are input errors, not numerical failures.
    fn check(&self) -> Result<()>;
    /// The metrics in the columns' order and the run's status (`None`: success).
    fn measure(&self, metrics: &[Metric]) -> (Vec<f64>, Option<String>);
    /// The quarter car's run, whose summary-only metrics may come from SIMD lanes.
    fn quarter_car(&self) -> Option<&SimulationConfig> {
        None
    }
}

impl Measured for SimulationConfig {
    fn check(&self) -> Result<()> {
        self.model().map(|_| ())
    }
    fn measure(&self, metrics: &[Metric]) -> (Vec<f64>, Option<String>) {
        measure(self, metrics)
    }
    fn quarter_car(&self) -> Option<&SimulationConfig> {
        Some(self)
    }
}

impl Measured for crate::half_car::HalfCarConfig {
    fn check(&self) -> Result<()> {
        for axle in crate::half_car::Axle::BOTH {
            self.axle_config(axle)?.model()?;
        }
        Ok(())
    }
    fn measure(&self, metrics: &[Metric]) -> (Vec<f64>, Option<String>) {
        super::half_car::measure(self, metrics)
    }
}

/// Whether every metric comes from the objective's summary (no samples).
pub(super) fn summary_only(metrics: &[Metric]) -> bool {
    !metrics.iter().any(|m| m.needs_samples())
}

/// A failed run's metrics: NaN, but the evaluations it took.
fn failed(metrics: &[Metric], s: &crate::run::RunSummary) -> Vec<f64> {
    metrics
        .iter()
        .map(|m| match m {
            Metric::Nfev => s.stats.nfev as f64,
            _ => f64::NAN,
        })
        .collect()
}

/// The [`summary_only`] metrics of an objective's run, and its status (`None`: success).
pub(super) fn summary_values(
    metrics: &[Metric],
    run: Result<crate::run::RunSummary>,
) -> (Vec<f64>, Option<String>) {
    match run {
        Ok(s) if s.status.is_success() => (
            metrics
                .iter()
                .map(|m| match m {
                    Metric::F => s.objective,
                    Metric::ContactLossTime => s.contact_loss.total_time,
                    Metric::AirborneTime => s.airborne.total_time,
                    _ => s.stats.nfev as f64,
                })
                .collect(),
            None,
        ),
        Ok(s) => (failed(metrics, &s), Some(s.message())),
        Err(e) => (vec![f64::NAN; metrics.len()], Some(e.to_string())),
    }
}

/// The metrics of one run and its solver status (`None`: success). A run that fails
/// numerically gives NaN metrics (but the evaluations it took) and its status.
fn measure(cfg: &SimulationConfig, metrics: &[Metric]) -> (Vec<f64>, Option<String>) {
    let nan = || vec![f64::NAN; metrics.len()];
    if summary_only(metrics) {
        return summary_values(metrics, objective(cfg));
    }
    let run = match simulate(cfg) {
        Ok(r) if r.summary.status.is_success() => r,
        Ok(r) => return (failed(metrics, &r.summary), Some(r.summary.message())),
        Err(e) => return (nan(), Some(e.to_string())),
    };
    let ride = metrics
        .iter()
        .any(|m| m.needs_comfort())
        .then(|| ride_metrics(&run.samples, cfg.vehicle.static_tire_load(), Weighting::Wk));
    let ride = match ride.transpose() {
        Ok(r) => r,
        Err(e) => return (nan(), Some(e.to_string())),
    };
    let s = &run.summary;
    let peak =
        |f: fn(&crate::Sample) -> f64| run.samples.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
    let values = metrics
        .iter()
        .map(|m| match m {
            Metric::F => s.objective,
            Metric::AW => ride.as_ref().map_or(f64::NAN, |r| r.comfort.a_w),
            Metric::Vdv => ride.as_ref().map_or(f64::NAN, |r| r.comfort.vdv),
            Metric::Mtvv => ride.as_ref().map_or(f64::NAN, |r| r.comfort.mtvv),
            Metric::TireLoadRatio => ride.as_ref().map_or(f64::NAN, |r| r.dynamic_load_ratio),
            Metric::PeakBodyAcceleration => peak(|x| x.body_acceleration),
            Metric::MaxTravel => peak(|x| x.suspension_travel),
            Metric::ContactLossTime => s.contact_loss.total_time,
            Metric::AirborneTime => s.airborne.total_time,
            Metric::DeviceEnergy => s.actuator.map_or(0.0, |a| a.energy),
            Metric::Nfev => s.stats.nfev as f64,
        })
        .collect();
    (values, None)
}
