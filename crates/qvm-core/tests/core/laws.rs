//! The control laws of the registry: each runs on its systems, a semi-active one never injects
//! power and stays in its damper's range, on-off laws switch and slide as their rule says.

use qvm_core::model::laws::{law_named, LawSpec, LAWS};
use qvm_core::model::{ControlLaw, DamperRange, Measured};
use qvm_core::{simulate, Simulation, SimulationConfig, SystemKind};

fn run(name: &str, system: SystemKind) -> Simulation {
    let info = law_named(name).unwrap();
    let law = LawSpec::given(info, system, &[]).unwrap();
    let cfg = SimulationConfig {
        system,
        law,
        ..Default::default()
    }
    .validated()
    .unwrap();
    simulate(&cfg).unwrap()
}

#[test]
fn every_law_runs_on_each_of_its_systems() {
    for info in LAWS {
        // (The printed-sign system is the documented unstable one.)
        for &system in info
            .systems
            .iter()
            .filter(|s| **s != SystemKind::ActivePrintedSign)
        {
            let r = run(info.name, system);
            assert!(
                r.summary.status.is_success(),
                "{} on {system}: {:?}",
                info.name,
                r.summary.status
            );
            assert!(r
                .samples
                .iter()
                .all(|s| s.body_acceleration.is_finite() && s.device_force.is_finite()));
            assert!(
                r.summary.peak_body_displacement > 0.01,
                "{}: nothing moved",
                info.name
            );
        }
    }
}

#[test]
fn semi_active_laws_dissipate_within_the_damper_range() {
    let range = DamperRange::of_vehicle(&qvm_core::Vehicle::paper());
    for info in LAWS
        .iter()
        .filter(|l| l.systems.contains(&SystemKind::SemiActive))
    {
        let r = run(info.name, SystemKind::SemiActive);
        let mut dissipated = 0.0;
        for s in &r.samples {
            let v = s.body_velocity - s.wheel_velocity;
            let d = s.device_force;
            // D v <= 0 (to rounding), and for the variable damper |D| within [c_min, c_max] |v|.
            assert!(
                d * v <= 1e-9 * (1.0 + d.abs()),
                "{}: D v = {} at t = {}",
                info.name,
                d * v,
                s.t
            );
            if !info.paper_device {
                assert!(
                    d.abs() <= range.c_max * v.abs() * (1.0 + 1e-9) + 1e-9
                        && d.abs() >= range.c_min * v.abs() * (1.0 - 1e-9) - 1e-9,
                    "{}: |D| = {} outside [c_min, c_max] |v| = {} at t = {}",
                    info.name,
                    d.abs(),
                    v.abs(),
                    s.t
                );
            }
            dissipated -= d * v;
        }
        assert!(dissipated > 0.0, "{}", info.name);
        let a = r.summary.actuator.unwrap();
        assert!(
            a.injected <= 1e-9 * a.dissipated,
            "{}: injected {} J",
            info.name,
            a.injected
        );
    }
}

#[test]
fn only_the_laws_that_say_so_read_the_road() {
    let ctx = qvm_core::model::laws::LawContext {
        vehicle: qvm_core::Vehicle::paper(),
        alpha: 5.0,
    };
    for info in LAWS {
        let law = LawSpec::with_defaults(info).build(&ctx).unwrap();
        let m = Measured {
            body_displacement: 0.02,
            wheel_displacement: 0.05,
            body_velocity: 0.3,
            wheel_velocity: -0.4,
            road_height: 0.0,
        };
        let moved = Measured {
            road_height: 0.07,
            ..m
        };
        let same = law.desired_force(&m) == law.desired_force(&moved)
            && law.switching_factor(&m, 1.5) == law.switching_factor(&moved, 1.5);
        assert_eq!(!same, law.uses_road_height(), "{}", info.name);
    }
}

/// The least and most `c = -D / v` over the samples where the damper moves.
fn damping_span(r: &Simulation) -> (f64, f64) {
    r.samples
        .iter()
        .filter(|s| (s.body_velocity - s.wheel_velocity).abs() > 1e-6)
        .map(|s| -s.device_force / (s.body_velocity - s.wheel_velocity))
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), c| {
            (lo.min(c), hi.max(c))
        })
}

#[test]
fn the_damper_range_follows_the_vehicle() {
    let soft = qvm_core::Vehicle {
        csh1: 1000.0,
        ..qvm_core::Vehicle::paper()
    };
    for (given, expected) in [
        ((None, None), (500.0, 2000.0)),
        ((Some(300.0), None), (300.0, 2000.0)),
        ((None, Some(4000.0)), (500.0, 4000.0)),
    ] {
        let choice = qvm_core::model::laws::choose(
            SystemKind::SemiActive,
            Some("skyhook-on-off"),
            &[],
            given.0,
            given.1,
        )
        .unwrap();
        let cfg = SimulationConfig {
            system: SystemKind::SemiActive,
            vehicle: soft,
            law: choice.law,
            damper: choice.damper,
            dt_out: 1e-4,
            ..Default::default()
        };
        let (lo, hi) = damping_span(&simulate(&cfg).unwrap());
        // An on-off law sits at the ends off its sliding arcs: both are reached, none passed.
        assert!(
            (lo - expected.0).abs() < 1e-9 * expected.0
                && (hi - expected.1).abs() < 1e-9 * expected.1,
            "{given:?}: c in [{lo}, {hi}], expected {expected:?}"
        );
    }
    // A given end on the wrong side of the vehicle's other end is refused, naming both.
    let choice =
        qvm_core::model::laws::choose(SystemKind::SemiActive, Some("add"), &[], Some(2500.0), None)
            .unwrap();
    let err = SimulationConfig {
        system: SystemKind::SemiActive,
        vehicle: soft,
        law: choice.law,
        damper: choice.damper,
        ..Default::default()
    }
    .validated()
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("c_min") && err.contains("c_max = 2000"),
        "{err}"
    );
}
