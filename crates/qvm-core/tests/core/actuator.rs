//! Real actuators: saturation, sampled control, the semi-active low state, energy bookkeeping.

use approx::assert_relative_eq;
use qvm_core::model::Actuator;
use qvm_core::{
    simulate, Gains, RoadInput, Sample, SimulationConfig, SolverOptions, SystemKind, Vehicle,
};

fn run(system: SystemKind, actuator: Actuator) -> qvm_core::Simulation {
    simulate(&SimulationConfig {
        system,
        actuator,
        solver: SolverOptions::default().rtol(1e-9).atol(1e-12),
        ..Default::default()
    })
    .unwrap()
}

fn max_diff(a: &qvm_core::Simulation, b: &qvm_core::Simulation) -> f64 {
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(x, y)| (x.body_displacement - y.body_displacement).abs())
        .fold(0.0, f64::max)
}

/// Runs with `actuators`, each closer to the ideal device, all succeed; their largest body
/// displacement deviation from `ideal` falls by more than 4x from one to the next and ends below
/// `tol` of the peak body displacement.
fn assert_converges(
    system: SystemKind,
    ideal: &qvm_core::Simulation,
    actuators: &[Actuator],
    tol: f64,
) {
    let errors: Vec<f64> = actuators
        .iter()
        .map(|&a| {
            let r = run(system, a);
            assert!(
                r.summary.status.is_success(),
                "{system} {a:?}: {:?}",
                r.summary.status
            );
            max_diff(&r, ideal)
        })
        .collect();
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0] / 4.0, "{system}: {errors:?}");
    }
    let last = errors[errors.len() - 1];
    assert!(
        last < tol * ideal.summary.peak_body_displacement,
        "{system}: {errors:?}"
    );
}

#[test]
fn sampled_control_converges_to_the_ideal_law() {
    for system in [SystemKind::Active, SystemKind::SemiActive] {
        let ideal = run(system, Actuator::default());
        let huge = run(
            system,
            Actuator {
                force_limit: 1e12,
                ..Default::default()
            },
        );
        assert_eq!(ideal.samples, huge.samples);
        let rates = [100.0, 1000.0, 10000.0].map(|fs| Actuator {
            sample_rate: Some(fs),
            ..Default::default()
        });
        assert_converges(system, &ideal, &rates, 1e-3);
    }
}

#[test]
fn the_force_saturates_at_the_limit() {
    for system in [SystemKind::Active, SystemKind::SemiActive] {
        let r = run(
            system,
            Actuator {
                force_limit: 400.0,
                ..Default::default()
            },
        );
        assert!(r
            .samples
            .iter()
            .all(|s| s.device_force.abs() <= 400.0 + 1e-9 || s.device_on < 1.0));
        if system == SystemKind::Active {
            assert_relative_eq!(
                r.summary.actuator.unwrap().peak_force,
                400.0,
                max_relative = 1e-12
            );
        }
        let ideal = run(system, Actuator::default());
        assert!(ideal.summary.actuator.unwrap().peak_force > 400.0);
    }
}

fn energy(v: &Vehicle, s: &Sample) -> f64 {
    let (d, delta) = (s.suspension_travel, s.tire_deflection);
    0.5 * v.ms * s.body_velocity.powi(2)
        + 0.5 * v.mu * s.wheel_velocity.powi(2)
        + 0.5 * v.ks1 * d * d
        + 0.25 * v.ks2 * d.powi(4)
        + 0.5 * v.kt1 * delta * delta
        + v.kt2 * delta.powi(3) / 3.0
        - 0.25 * v.kt3 * delta.powi(4)
}

#[test]
fn energy_bookkeeping_closes() {
    let v = Vehicle::paper();
    for (system, actuator) in [
        (SystemKind::Active, Actuator::default()),
        (
            SystemKind::Active,
            Actuator {
                force_limit: 300.0,
                sample_rate: Some(500.0),
                ..Default::default()
            },
        ),
        (SystemKind::Passive, Actuator::default()),
        (SystemKind::SemiActive, Actuator::default()),
        (
            SystemKind::SemiActive,
            Actuator {
                low_damping: Some((800.0, 100.0)),
                ..Default::default()
            },
        ),
    ] {
        let r = simulate(&SimulationConfig {
            system,
            actuator,
            law: qvm_core::model::laws::LawSpec::skyhook(Gains::new(1500.0, 900.0).unwrap()),
            road: RoadInput::Flat,
            y0: [0.05, -0.02, 0.4, -0.6],
            t_end: 3.0,
            dt_out: 2e-5,
            solver: SolverOptions::default().rtol(1e-10).atol(1e-13),
            ..Default::default()
        })
        .unwrap();
        let a = r.summary.actuator.unwrap();
        let de = energy(&v, r.samples.last().unwrap()) - energy(&v, &r.samples[0]);
        // Input work = change in energy (the tire on a flat road does no work; the device's
        // net work is the only exchange).
        assert_relative_eq!(a.energy, de, max_relative = 1e-4);
        assert_relative_eq!(a.energy, a.injected - a.dissipated, max_relative = 1e-9);
        if system != SystemKind::Active {
            assert!(a.injected < 1e-9 * a.dissipated, "{system}: {a:?}");
            assert!(a.mean_power < 0.0);
        }
    }
}

#[test]
fn semi_active_low_state_and_bad_settings() {
    let soft = run(
        SystemKind::SemiActive,
        Actuator {
            low_damping: Some((0.0, 0.0)),
            ..Default::default()
        },
    );
    assert!(soft.summary.status.is_success());
    let off: Vec<_> = soft.samples.iter().filter(|s| s.device_on == 0.0).collect();
    assert!(!off.is_empty() && off.iter().all(|s| s.device_force == 0.0));
    for (a, field) in [
        (
            Actuator {
                force_limit: 0.0,
                ..Default::default()
            },
            "force_limit",
        ),
        (
            Actuator {
                sample_rate: Some(-1.0),
                ..Default::default()
            },
            "sample_rate",
        ),
        (
            Actuator {
                low_damping: Some((-1.0, 0.0)),
                ..Default::default()
            },
            "low_damping",
        ),
    ] {
        let err = simulate(&SimulationConfig {
            actuator: a,
            ..Default::default()
        })
        .unwrap_err();
        assert_eq!(err.field(), field);
    }
}

#[test]
fn an_actuator_lag_converges_to_the_ideal_law_as_it_shrinks() {
    for system in [SystemKind::Active, SystemKind::SemiActive] {
        let ideal = run(system, Actuator::default());
        let lags = [1e-2, 1e-3, 1e-4].map(|lag| Actuator {
            lag,
            ..Default::default()
        });
        assert_converges(system, &ideal, &lags, 2e-3);
    }
    // A slow actuator cannot follow: its force is smaller and later than the command.
    let slow = run(
        SystemKind::Active,
        Actuator {
            lag: 0.05,
            ..Default::default()
        },
    );
    let ideal = run(SystemKind::Active, Actuator::default());
    assert!(
        slow.summary.actuator.unwrap().peak_force
            < 0.9 * ideal.summary.actuator.unwrap().peak_force
    );
    let err = simulate(&SimulationConfig {
        actuator: Actuator {
            lag: -1.0,
            ..Default::default()
        },
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(err.field(), "lag");
}

#[test]
fn a_sample_at_a_controller_instant_shows_the_force_computed_there() {
    // Every output time is a controller instant (k / 500 s): each row's force is the law's
    // force of that row's own state, the value held from that instant on.
    let r = simulate(&SimulationConfig {
        system: SystemKind::Active,
        actuator: Actuator {
            sample_rate: Some(500.0),
            ..Default::default()
        },
        dt_out: 0.002,
        ..Default::default()
    })
    .unwrap();
    let g = Gains::paper_best();
    assert_eq!(r.samples.len(), 2001);
    for s in &r.samples {
        let law = -g.bs * s.body_velocity + g.bu * s.wheel_velocity;
        assert!(
            (s.device_force - law).abs() <= 1e-9 * (1.0 + law.abs()),
            "t {}: {} != {law}",
            s.t,
            s.device_force
        );
    }
}
