//! What the gain optimisation minimises: the paper's objective (Eq. 24) on the double bump, or
//! ISO 2631-1 weighted comfort with a road-holding penalty on a random road.

use crate::analysis::comfort::{ride_metrics, RideMetrics, Weighting};
use crate::error::{QvmError, Result};
use crate::road::{Iso8608, RoadInput};
use crate::run::{objective, simulate, SimulationConfig};

/// What the gain optimisation minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectiveKind {
    /// The paper's objective (Eq. 24 made precise): mean of `(z̈_s/g)^2 + α (z̈_u/g)^2`.
    Bump,
    /// ISO 2631-1 comfort: the Wk-weighted RMS body acceleration `a_w` (m/s^2), plus the
    /// penalty `100 max(0, r - 1/3)^2` on the RMS dynamic tire load over the static load `r`
    /// (road holding: keeping `r <= 1/3` makes lift-off a three-sigma event). Needs an output
    /// interval of at most 4 ms (the Wk band limit of 100 Hz).
    Weighted,
}

impl ObjectiveKind {
    /// The ISO 8608 road the objective is defined on when no road is given, if it is one: for
    /// the weighted objective 200 m of class C at 15 m/s (seed 1). The bump objective's road is
    /// the paper's double bump.
    pub fn default_iso_road(self) -> Option<Iso8608> {
        match self {
            ObjectiveKind::Bump => None,
            ObjectiveKind::Weighted => Some(Iso8608 {
                length: 200.0,
                ..Iso8608::default_road()
            }),
        }
    }

    /// The road the objective is defined on when no road is given.
    pub fn default_road(self) -> Result<RoadInput> {
        Ok(match self.default_iso_road() {
            Some(iso) => RoadInput::from(iso.realise()?),
            None => RoadInput::double_bump(),
        })
    }
}

impl std::str::FromStr for ObjectiveKind {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "bump" => Ok(ObjectiveKind::Bump),
            "weighted" => Ok(ObjectiveKind::Weighted),
            _ => Err(QvmError::UnknownName {
                kind: "objective".into(),
                name: s.into(),
                expected: "bump, weighted".into(),
            }),
        }
    }
}

/// The weighted objective of [`ObjectiveKind::Weighted`] for one configuration.
pub fn weighted_objective(config: &SimulationConfig) -> Result<(f64, RideMetrics)> {
    let run = simulate(config)?;
    let m = ride_metrics(
        &run.samples,
        config.vehicle.static_tire_load(),
        Weighting::Wk,
    )?;
    if !run.summary.status.is_success() {
        return Ok((f64::NAN, m));
    }
    let excess = (m.dynamic_load_ratio - 1.0 / 3.0).max(0.0);
    Ok((m.comfort.a_w + 100.0 * excess * excess, m))
}

/// The objective of `kind` as a function of `(b_s, b_u)`; a failed run is non-finite.
pub fn gain_objective_kind(
    config: &SimulationConfig,
    kind: ObjectiveKind,
) -> impl Fn(&[f64]) -> f64 + '_ {
    let bump = gain_objective(config);
    move |x: &[f64]| match kind {
        ObjectiveKind::Bump => bump(x),
        ObjectiveKind::Weighted => {
            weighted_objective(&config.with_law_values(x)).map_or(f64::NAN, |(f, _)| f)
        }
    }
}

/// The objective `f(x)` of the law's parameters `x` (the skyhook's `(b_s, b_u)` by default)
/// of `config` (its system, road, vehicle, `α`): a run
/// that fails counts as non-finite, so the search never accepts it.
///
/// ```
/// use qvm_core::{paper::gain_objective, SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// let f = gain_objective(&cfg);
/// assert!(f(&[841.0, 2512.0]) < f(&[0.0, 0.0]));
/// ```
pub fn gain_objective(config: &SimulationConfig) -> impl Fn(&[f64]) -> f64 + '_ {
    move |x: &[f64]| match objective(&config.with_law_values(x)) {
        Ok(s) if s.status.is_success() => s.objective,
        _ => f64::NAN,
    }
}
