//! The half car's linearisation `ẏ = A y + B [z_rf, z_rr]` about equilibrium and its frequency
//! response, with the rear road the front's delayed by `L / V`.

use super::config::HalfCarConfig;
use super::vehicle::Axle;
use crate::analysis::frequency::corner_outputs;
use crate::analysis::linear_model::{LinearModel, LinearOutput};
use crate::error::{QvmError, Result};
use nalgebra::{Complex, DMatrix, SMatrix};

/// `A` (8 x 8) and `B` (8 x 2, the front road's column first).
pub type HalfCarMatrices = (SMatrix<f64, 8, 8>, SMatrix<f64, 8, 2>);

/// The linearisation of `config`'s half car about equilibrium, in the states
/// `[z, θ, z_uf, z_ur, ż, θ̇, ż_uf, ż_ur]`: each axle's (a passive system with its elements'
/// linear rates, or an actuator with a linear law); an error naming the axle otherwise.
///
/// ```
/// use qvm_core::half_car::{half_car_linearisation, AxleSetup, HalfCarConfig};
/// use qvm_core::SystemKind;
/// let linear = AxleSetup { system: SystemKind::PassiveLinear, ..Default::default() };
/// let cfg = HalfCarConfig { front: linear.clone(), rear: linear, ..Default::default() };
/// let (a, b) = half_car_linearisation(&cfg).unwrap();
/// assert_eq!(a[(0, 4)], 1.0);
/// assert!((b[(6, 0)] - 201441.0 / 39.0).abs() < 1e-9);
/// let semi = AxleSetup { system: SystemKind::SemiActive, ..Default::default() };
/// let err = half_car_linearisation(&HalfCarConfig { rear: semi, ..Default::default() });
/// assert!(err.unwrap_err().to_string().contains("rear.system"));
/// ```
pub fn half_car_linearisation(config: &HalfCarConfig) -> Result<HalfCarMatrices> {
    let config = config.clone().validated()?;
    config.hardware.refuse_in_linearisation()?;
    let v = config.vehicle;
    let positions = [v.a, -v.b];
    let mut a = SMatrix::<f64, 8, 8>::zeros();
    let mut b = SMatrix::<f64, 8, 2>::zeros();
    for k in 0..4 {
        a[(k, k + 4)] = 1.0;
    }
    for axle in Axle::BOTH {
        let i = axle.index();
        let cfg = config.axle_config(axle)?;
        let (aq, bq) = cfg.linearisation()?.ok_or_else(|| QvmError::Inconsistent {
            field: format!("{}.system", axle.name()),
            reason: format!(
                "the linearisation needs passive axles (their elements' tangent) or actuators with a linear law; the {} axle is {} with the {} law",
                axle.name(),
                cfg.system,
                cfg.law.info.name
            ),
        })?;
        // The axle's corner state [z + x θ, z_u, ż + x θ̇, ż_u] from y.
        let x = positions[i];
        let mut t = SMatrix::<f64, 4, 8>::zeros();
        t[(0, 0)] = 1.0;
        t[(0, 1)] = x;
        t[(1, 2 + i)] = 1.0;
        t[(2, 4)] = 1.0;
        t[(2, 5)] = x;
        t[(3, 6 + i)] = 1.0;
        // The axle's force on the body is m_s,i times its quarter car's body acceleration.
        let ms = cfg.vehicle.ms;
        let force = aq.row(2) * t * ms;
        let force_road = bq[2] * ms;
        for c in 0..8 {
            a[(4, c)] += force[c] / v.mass;
            a[(5, c)] += x * force[c] / v.pitch_inertia;
            a[(6 + i, c)] = (aq.row(3) * t)[c];
        }
        b[(4, i)] = force_road / v.mass;
        b[(5, i)] = x * force_road / v.pitch_inertia;
        b[(6 + i, i)] = bq[3];
    }
    Ok((a, b))
}

/// The linear model of `config`'s half car: its linearisation, the rear wheel a wheelbase
/// behind the front, with the bounce, the pitch and the seat's acceleration, then each axle's
/// corner outputs (`front_body_displacement`, ..., `rear_tire_force`).
///
/// ```
/// use qvm_core::half_car::{half_car_linear_model, AxleSetup, HalfCarConfig};
/// use qvm_core::SystemKind;
/// let linear = AxleSetup { system: SystemKind::PassiveLinear, ..Default::default() };
/// let cfg = HalfCarConfig { front: linear.clone(), rear: linear, ..Default::default() };
/// let m = half_car_linear_model(&cfg).unwrap();
/// assert_eq!(m.behind, vec![0.0, 2.4]);
/// assert_eq!(m.outputs[3].name, "front_body_displacement");
/// ```
pub fn half_car_linear_model(config: &HalfCarConfig) -> Result<LinearModel> {
    let config = config.clone().validated()?;
    let (a, b) = half_car_linearisation(&config)?;
    let v = config.vehicle;
    let mut outputs = vec![
        LinearOutput::of_states("bounce", "", 8, 2, &[(0, 1.0)], 0),
        LinearOutput::of_states("pitch", "_rad_m", 8, 2, &[(1, 1.0)], 0),
        LinearOutput::of_states(
            "seat_acceleration",
            "_1_s2",
            8,
            2,
            &[(4, 1.0), (5, config.seat)],
            1,
        ),
    ];
    let mut parameters = Vec::new();
    let mut force = DMatrix::zeros(8, 2);
    let mut static_loads = Vec::new();
    for (axle, x) in Axle::BOTH.into_iter().zip([v.a, -v.b]) {
        let i = axle.index();
        let cfg = config.axle_config(axle)?;
        // A force pair at the axle: up on the body at x, down on the wheel.
        force[(4, i)] = 1.0 / v.mass;
        force[(5, i)] = x / v.pitch_inertia;
        force[(6 + i, i)] = -1.0 / cfg.vehicle.mu;
        static_loads.push(cfg.vehicle.static_tire_load());
        let kt = cfg.model()?.elements().linear_rates().1;
        outputs.extend(corner_outputs(
            &format!("{}_", axle.name()),
            8,
            2,
            &[(0, 1.0), (1, x)],
            2 + i,
            i,
            kt,
        ));
        let setup = config.setup(axle);
        parameters.extend(
            setup
                .parameter_names()
                .into_iter()
                .map(|n| format!("{}_{n}", axle.name()))
                .zip(setup.values()),
        );
    }
    Ok(LinearModel {
        a: DMatrix::from_iterator(8, 8, a.iter().copied()),
        road: DMatrix::from_iterator(8, 2, b.iter().copied()),
        behind: vec![0.0, v.wheelbase()],
        force,
        static_loads,
        outputs,
        // Named by rank ("mode 1" lowest): a strong law moves a wheel's mode below the body's.
        mode_names: Vec::new(),
        parameters,
        corners: Axle::BOTH.iter().map(|a| a.name()).collect(),
    })
}

/// The complex gains from the front road's height at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarResponse {
    /// Frequency, Hz.
    pub f: f64,
    /// Bounce `z`, m/m.
    pub bounce: Complex<f64>,
    /// Pitch `θ`, rad/m.
    pub pitch: Complex<f64>,
    /// Seat acceleration, (m/s^2)/m.
    pub seat_acceleration: Complex<f64>,
}

/// The response at each frequency (Hz) to the front road, the rear road being the front's
/// `L / V` later, `e^{-jωL/V}` at the vehicle's speed `V` (m/s; the run's own road and speed
/// are not read: the response is to a road of every frequency).
pub fn half_car_frequency_response(
    config: &HalfCarConfig,
    speed: Option<f64>,
    frequencies: &[f64],
) -> Result<Vec<HalfCarResponse>> {
    crate::analysis::frequency::check_frequency_count(frequencies.len())?;
    if speed.is_none() {
        return Err(QvmError::Inconsistent {
            field: "speed".into(),
            reason: "the frequency response needs the vehicle's speed (m/s): the rear road is the front's a wheelbase over it later".into(),
        });
    }
    let rows = half_car_linear_model(config)?.response(speed, frequencies)?;
    Ok(rows
        .into_iter()
        .map(|r| HalfCarResponse {
            f: r.f,
            bounce: r.gains[0],
            pitch: r.gains[1],
            seat_acceleration: r.gains[2],
        })
        .collect())
}
