//! The full car's linearisation `ẏ = A y + B z_r` about equilibrium (one road input per
//! wheel) and its linear model for the frequency response, the rear wheels a wheelbase behind.

use super::config::FullCarConfig;
use super::vehicle::Corner;
use crate::analysis::frequency::corner_outputs;
use crate::analysis::linear_model::{LinearModel, LinearOutput};
use crate::error::{QvmError, Result};
use nalgebra::{DMatrix, SMatrix};

/// The linear model of `config`'s full car in the states `[z, θ, φ, z_u,1..4, ż, θ̇, φ̇,
/// ż_u,1..4]`: each corner's linearisation (a passive system with its elements' linear rates,
/// or an actuator with a linear law) on the body; an error naming the corner otherwise. Its
/// outputs are heave, pitch, roll and the seat's acceleration, then each corner's.
///
/// ```
/// use qvm_core::full_car::{full_car_linear_model, FullCarConfig};
/// use qvm_core::half_car::AxleSetup;
/// use qvm_core::SystemKind;
/// let linear = AxleSetup { system: SystemKind::PassiveLinear, ..Default::default() };
/// let cfg = FullCarConfig { corners: std::array::from_fn(|_| linear.clone()), ..Default::default() };
/// let m = full_car_linear_model(&cfg).unwrap();
/// assert_eq!(m.behind, vec![0.0, 0.0, 2.4, 2.4]);
/// assert_eq!(m.outputs[4].name, "front_left_body_displacement");
/// ```
pub fn full_car_linear_model(config: &FullCarConfig) -> Result<LinearModel> {
    let config = config.clone().validated()?;
    config.hardware.refuse_in_linearisation()?;
    if config.track != super::config::Track::Both {
        return Err(QvmError::Inconsistent {
            field: "track".into(),
            reason: format!(
                "the linear model's response is to one road under every wheel; the road on the {} track alone is a run's setting",
                config.track.name()
            ),
        });
    }
    let v = config.vehicle;
    for (key, play) in [
        ("arb_front_play", v.arb_front_play),
        ("arb_rear_play", v.arb_rear_play),
    ] {
        if play > 0.0 {
            return Err(QvmError::Inconsistent {
                field: key.into(),
                reason: "a bar's free play is a kink the linear model has no tangent through (at rest, within the play, the bar carries nothing): set it to 0".into(),
            });
        }
    }
    let (n, roads) = (14, 4);
    let mut a = DMatrix::<f64>::zeros(n, n);
    let mut b = DMatrix::<f64>::zeros(n, roads);
    let mut force = DMatrix::<f64>::zeros(n, roads);
    for k in 0..7 {
        a[(k, k + 7)] = 1.0;
    }
    let [xs, ys] = config.seat;
    let mut outputs = vec![
        LinearOutput::of_states("heave", "", n, roads, &[(0, 1.0)], 0),
        LinearOutput::of_states("pitch", "_rad_m", n, roads, &[(1, 1.0)], 0),
        LinearOutput::of_states("roll", "_rad_m", n, roads, &[(2, 1.0)], 0),
        LinearOutput::of_states(
            "seat_acceleration",
            "_1_s2",
            n,
            roads,
            &[(7, 1.0), (8, xs), (9, ys)],
            1,
        ),
    ];
    let mut parameters = Vec::new();
    let mut static_loads = Vec::new();
    let inertia = [v.mass, v.pitch_inertia, v.roll_inertia];
    for c in Corner::ALL {
        let i = c.index();
        let cfg = config.corner_config(c)?;
        let (aq, bq) = cfg.linearisation()?.ok_or_else(|| QvmError::Inconsistent {
            field: format!("{}.system", c.name()),
            reason: format!(
                "the linearisation needs passive corners (their elements' tangent) or actuators with a linear law; the {} corner is {} with the {} law",
                c.name(),
                cfg.system,
                cfg.law.info.name
            ),
        })?;
        // The corner's state [z + x θ + y φ, z_u, ż + x θ̇ + y φ̇, ż_u] from the full state.
        let (x, y) = v.position(c);
        let lever = [1.0, x, y];
        let mut t = SMatrix::<f64, 4, 14>::zeros();
        for k in 0..3 {
            t[(0, k)] = lever[k];
            t[(2, 7 + k)] = lever[k];
        }
        t[(1, 3 + i)] = 1.0;
        t[(3, 10 + i)] = 1.0;
        // The corner's force on the body is m_s,i times its quarter car's body acceleration.
        let ms = cfg.vehicle.ms;
        let on_body = aq.row(2) * t * ms;
        let wheel = aq.row(3) * t;
        for col in 0..n {
            for k in 0..3 {
                a[(7 + k, col)] += lever[k] * on_body[col] / inertia[k];
            }
            a[(10 + i, col)] = wheel[col];
        }
        for k in 0..3 {
            b[(7 + k, i)] = lever[k] * bq[2] * ms / inertia[k];
            force[(7 + k, i)] = lever[k] / inertia[k];
        }
        b[(10 + i, i)] = bq[3];
        force[(10 + i, i)] = -1.0 / cfg.vehicle.mu;
        static_loads.push(cfg.vehicle.static_tire_load());
        let kt = cfg.model()?.elements().linear_rates().1;
        outputs.extend(corner_outputs(
            &format!("{}_", c.name()),
            n,
            roads,
            &[(0, 1.0), (1, x), (2, y)],
            3 + i,
            i,
            kt,
        ));
        let setup = &config.corners[i];
        parameters.extend(
            setup
                .parameter_names()
                .into_iter()
                .map(|p| format!("{}_{p}", c.name()))
                .zip(setup.values()),
        );
    }
    // Each anti-roll bar: a force κ (d_l - d_r) in parallel with the left spring and its
    // negation with the right one, the travels d = (body at the corner) - (wheel).
    for (axle, (left, right)) in [
        (
            crate::half_car::Axle::Front,
            (Corner::FrontLeft, Corner::FrontRight),
        ),
        (
            crate::half_car::Axle::Rear,
            (Corner::RearLeft, Corner::RearRight),
        ),
    ] {
        let rate = v.bar_rate(axle);
        if rate == 0.0 {
            continue;
        }
        let travel = |c: Corner| {
            let (x, y) = v.position(c);
            let mut row = [0.0; 14];
            row[0] = 1.0;
            row[1] = x;
            row[2] = y;
            row[3 + c.index()] = -1.0;
            row
        };
        let (tl, tr) = (travel(left), travel(right));
        for (c, sign) in [(left, 1.0), (right, -1.0)] {
            let (x, y) = v.position(c);
            let lever = [1.0, x, y];
            let mu = config.vehicle.corners[c.index()].mu;
            for col in 0..n {
                let g = sign * rate * (tl[col] - tr[col]);
                for k in 0..3 {
                    a[(7 + k, col)] -= lever[k] * g / inertia[k];
                }
                a[(10 + c.index(), col)] += g / mu;
            }
        }
    }
    // Each wheel meets the road a wheelbase (the rears) and the track offset (the rights) later.
    let (l, o) = (v.wheelbase(), config.track_offset);
    Ok(LinearModel {
        a,
        road: b,
        behind: vec![0.0, o, l, l + o],
        force,
        static_loads,
        outputs,
        mode_names: Vec::new(),
        parameters,
        corners: Corner::ALL.iter().map(|c| c.name()).collect(),
    })
}
