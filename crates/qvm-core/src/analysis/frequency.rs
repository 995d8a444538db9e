//! Frequency response and modes of the linear models.
//!
//! For `ẋ = A x + b z_r` (the passive linear model of Eq. 21, or the linearisation of the active
//! law about equilibrium) and an output `y = c x + d z_r`, the transfer function from the road is
//! `H(jω) = c (jω I - A)^-1 b + d`. The outputs are body displacement, body acceleration,
//! suspension travel and dynamic tire force.

pub use super::linear_model::ModeShape;
use super::linear_model::{LinearModel, LinearOutput};
use crate::error::{QvmError, Result};
use crate::model::laws::LawSpec;
use crate::{Gains, SimulationConfig, SystemKind, Vehicle};
use nalgebra::{Complex, DMatrix};

/// The complex type of the responses.
pub type Complex64 = Complex<f64>;

/// One frequency of the response: complex gains from `z_r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyPoint {
    /// Frequency, Hz.
    pub f: f64,
    /// `z_s / z_r`.
    pub body_displacement: Complex<f64>,
    /// `z̈_s / z_r`, 1/s^2.
    pub body_acceleration: Complex<f64>,
    /// `(z_s - z_u) / z_r`.
    pub suspension_travel: Complex<f64>,
    /// `F_t / z_r`, N/m.
    pub tire_force: Complex<f64>,
}

/// The default band of a frequency response: 200 frequencies from 0.1 to 50 Hz.
pub const DEFAULT_BAND: (f64, f64, usize) = (0.1, 50.0, 200);

/// `n >= 2` frequencies spaced logarithmically from `f_min` to `f_max`, Hz.
///
/// ```
/// let f = qvm_core::analysis::frequency::log_frequencies(0.1, 10.0, 3);
/// assert_eq!(f[0], 0.1);
/// assert!((f[1] - 1.0).abs() < 1e-15 && (f[2] - 10.0).abs() < 1e-14);
/// ```
pub fn log_frequencies(f_min: f64, f_max: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| f_min * (f_max / f_min).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// The most frequencies [`frequency_response`] evaluates at once.
pub const MAX_FREQUENCIES: usize = 1 << 24;

/// Refuses more than [`MAX_FREQUENCIES`] frequencies, before anything is allocated.
///
/// ```
/// assert!(qvm_core::analysis::frequency::check_frequency_count(200).is_ok());
/// assert!(qvm_core::analysis::frequency::check_frequency_count(1 << 30).is_err());
/// ```
pub fn check_frequency_count(n: usize) -> Result<()> {
    if n > MAX_FREQUENCIES {
        return Err(QvmError::invalid(
            "frequencies",
            n as f64,
            &format!("must be at most {MAX_FREQUENCIES}"),
        ));
    }
    Ok(())
}

/// The linear model of `config`'s quarter car about equilibrium: its linearisation (a passive
/// system, its elements' tangent; an actuator with a linear law) with the body's displacement and
/// acceleration, the suspension travel and the dynamic tire force as outputs.
///
/// ```
/// use qvm_core::{analysis::frequency::quarter_linear_model, SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::PassiveLinear, ..Default::default() };
/// let m = quarter_linear_model(&cfg).unwrap();
/// assert_eq!(m.outputs[3].name, "tire_force");
/// let semi = SimulationConfig { system: SystemKind::SemiActive, ..Default::default() };
/// assert!(quarter_linear_model(&semi).is_err()); // a switching device
/// ```
pub fn quarter_linear_model(config: &SimulationConfig) -> Result<LinearModel> {
    let config = config.clone().validated()?;
    config.hardware.refuse_in_linearisation()?;
    let car = config.model()?;
    let (a, b) = car
        .linearisation()
        .ok_or_else(|| not_linear(&config, "system"))?;
    let kt = car.elements().linear_rates().1;
    let parameters = if config.system.uses_gains() {
        config
            .law
            .info
            .parameters
            .iter()
            .map(|p| p.name.to_string())
            .zip(config.law.values.iter().copied())
            .collect()
    } else {
        Vec::new()
    };
    Ok(LinearModel {
        a: DMatrix::from_iterator(4, 4, a.iter().copied()),
        road: DMatrix::from_column_slice(4, 1, b.as_slice()),
        behind: vec![0.0],
        force: DMatrix::from_column_slice(
            4,
            1,
            &[0.0, 0.0, 1.0 / config.vehicle.ms, -1.0 / config.vehicle.mu],
        ),
        static_loads: vec![config.vehicle.static_tire_load()],
        outputs: corner_outputs("", 4, 1, &[(0, 1.0)], 1, 0, kt),
        mode_names: vec!["body bounce".into(), "wheel hop".into()],
        parameters,
        corners: Vec::new(),
    })
}

/// The refusal of a run with no linearisation, naming `field`.
pub(crate) fn not_linear(config: &SimulationConfig, field: &str) -> QvmError {
    QvmError::Inconsistent {
        field: field.into(),
        reason: format!(
            "the linearisation needs a passive system (its elements' tangent) or an actuator with a linear law; this is {} with the {} law",
            config.system, config.law.info.name
        ),
    }
}

/// A corner's outputs, named with `prefix`: its body point (the states and weights `body`),
/// its wheel's state `wheel` (the velocities `n / 2` later) and its road input `road`.
pub(crate) fn corner_outputs(
    prefix: &str,
    n: usize,
    roads: usize,
    body: &[(usize, f64)],
    wheel: usize,
    road: usize,
    kt: f64,
) -> Vec<LinearOutput> {
    let name = |s: &str| format!("{prefix}{s}");
    let travel: Vec<(usize, f64)> = body.iter().copied().chain([(wheel, -1.0)]).collect();
    vec![
        LinearOutput::of_states(name("body_displacement"), "", n, roads, body, 0),
        LinearOutput::of_states(name("body_acceleration"), "_1_s2", n, roads, body, 2),
        LinearOutput::of_states(name("suspension_travel"), "", n, roads, &travel, 0),
        LinearOutput::of_states(name("tire_force"), "_N_m", n, roads, &[(wheel, kt)], 0)
            .with_road(road, -kt),
    ]
}

fn quarter(kind: SystemKind, vehicle: &Vehicle, gains: Gains) -> Result<LinearModel> {
    if !matches!(kind, SystemKind::PassiveLinear | SystemKind::Active) {
        return Err(QvmError::Inconsistent {
            field: "system".into(),
            reason: format!("the frequency response is for passive-linear or active, not {kind}"),
        });
    }
    let gains = Gains::new(gains.bs, gains.bu)?;
    quarter_linear_model(&SimulationConfig {
        system: kind,
        vehicle: *vehicle,
        law: LawSpec::skyhook(gains),
        ..Default::default()
    })
}

/// The response at each frequency (Hz) of `kind` (passive linear, or active with the linear
/// parts `k_s1`, `k_t1` of the spring and tire).
///
/// ```
/// use qvm_core::{analysis::frequency::frequency_response, Gains, SystemKind, Vehicle};
/// let r = frequency_response(SystemKind::PassiveLinear, &Vehicle::paper(), Gains::paper_best(), &[0.01, 1.0]).unwrap();
/// assert!((r[0].body_displacement.norm() - 1.0).abs() < 1e-3); // the body follows a slow road
/// ```
pub fn frequency_response(
    kind: SystemKind,
    vehicle: &Vehicle,
    gains: Gains,
    frequencies: &[f64],
) -> Result<Vec<FrequencyPoint>> {
    check_frequency_count(frequencies.len())?;
    let rows = quarter(kind, vehicle, gains)?.response(None, frequencies)?;
    Ok(rows
        .into_iter()
        .map(|r| FrequencyPoint {
            f: r.f,
            body_displacement: r.gains[0],
            body_acceleration: r.gains[1],
            suspension_travel: r.gains[2],
            tire_force: r.gains[3],
        })
        .collect())
}

/// The two modes (body bounce first, then wheel hop), from the eigenvalues of `A`.
///
/// ```
/// use qvm_core::{analysis::frequency::modes, Gains, SystemKind, Vehicle};
/// let m = modes(SystemKind::PassiveLinear, &Vehicle::paper(), Gains::paper_best()).unwrap();
/// assert!(m[0].natural_frequency < m[1].natural_frequency);
/// ```
pub fn modes(kind: SystemKind, vehicle: &Vehicle, gains: Gains) -> Result<Vec<ModeShape>> {
    Ok(quarter(kind, vehicle, gains)?.modes())
}
