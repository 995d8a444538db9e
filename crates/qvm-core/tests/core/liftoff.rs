//! Unilateral tire: lift-off and touch-down located as events.

use approx::assert_relative_eq;
use qvm_core::model::QuarterCar;
use qvm_core::road::Flat;
use qvm_core::{
    simulate, Gains, RoadInput, SimulationConfig, SolverOptions, SystemKind, TireContact, Vehicle,
};

const G: f64 = 9.81;

#[test]
fn a_dropped_vehicle_falls_on_the_parabola_until_the_tire_touches() {
    let v = Vehicle::paper();
    let h = 0.2;
    for system in [
        SystemKind::PassiveLinear,
        SystemKind::Passive,
        SystemKind::SemiActive,
    ] {
        let cfg = SimulationConfig {
            system,
            road: RoadInput::Flat,
            tire_contact: TireContact::Unilateral,
            y0: [h, h, 0.0, 0.0],
            t_end: 1.0,
            dt_out: 1e-3,
            solver: SolverOptions::default().rtol(1e-10).atol(1e-13),
            ..Default::default()
        };
        let run = simulate(&cfg).unwrap();
        let air = run.summary.airborne;
        assert_eq!(air.first_time, Some(0.0));
        assert!(air.episodes >= 1);
        let t_td = air.longest;
        // The tire's free length: F_t(δ0) = g (m_s + m_u).
        let car = QuarterCar::new(system, v, Gains::paper_best(), &Flat);
        let d0 = car.liftoff_deflection();
        assert_relative_eq!(
            car.tire_force(d0),
            v.static_tire_load(),
            max_relative = 1e-12
        );
        let mut last_before = None;
        for s in run.samples.iter().filter(|s| s.t < t_td) {
            let z_cm = (v.ms * s.body_displacement + v.mu * s.wheel_displacement) / v.total_mass();
            assert_relative_eq!(z_cm, h - 0.5 * G * s.t * s.t, epsilon = 1e-9);
            assert_eq!(s.contact_force, 0.0);
            last_before = Some(s);
        }
        // Touch-down is where the tire reaches its free length.
        let s = last_before.unwrap();
        assert!(s.wheel_displacement > d0 && s.wheel_displacement - d0 < 0.01);
        let after = run.samples.iter().find(|s| s.t > t_td + 2e-3).unwrap();
        assert!(after.contact_force > 0.0);
    }
}

#[test]
fn momentum_balance_across_a_flight() {
    let v = Vehicle::paper();
    let run = simulate(&SimulationConfig {
        system: SystemKind::PassiveLinear,
        tire_contact: TireContact::Unilateral,
        dt_out: 1e-4,
        solver: SolverOptions::default().rtol(1e-10).atol(1e-13),
        ..Default::default()
    })
    .unwrap();
    let air = run.summary.airborne;
    assert!(air.episodes >= 1, "{air:?}");
    let start = air.first_time.unwrap();
    let inside: Vec<_> = run
        .samples
        .iter()
        .filter(|s| s.t > start && s.t < start + air.longest.min(0.02) && s.contact_force == 0.0)
        .collect();
    assert!(inside.len() > 10);
    let p = |s: &qvm_core::Sample| v.ms * s.body_velocity + v.mu * s.wheel_velocity;
    let (a, b) = (inside[0], inside[inside.len() - 1]);
    assert_relative_eq!(
        p(b) - p(a),
        -v.static_tire_load() * (b.t - a.t),
        max_relative = 1e-7
    );
}

#[test]
fn linear_tire_lifts_off_the_paper_road_and_the_non_linear_does_not() {
    for (system, lifts) in [
        (SystemKind::PassiveLinear, true),
        (SystemKind::Passive, false),
    ] {
        let base = SimulationConfig {
            system,
            ..Default::default()
        };
        let bilateral = simulate(&base).unwrap().summary;
        let unilateral = simulate(&SimulationConfig {
            tire_contact: TireContact::Unilateral,
            ..base
        })
        .unwrap()
        .summary;
        assert!(unilateral.status.is_success());
        assert_eq!(bilateral.contact_loss.episodes > 0, lifts);
        assert_eq!(unilateral.airborne.episodes > 0, lifts);
        // A unilateral tire never pulls: no contact-loss episodes are left to report.
        assert_eq!(unilateral.contact_loss.episodes, 0);
        if lifts {
            // Identical dynamics up to the first lift-off, which is where F_z first crosses 0.
            let t_lo = unilateral.airborne.first_time.unwrap();
            assert_relative_eq!(
                t_lo,
                bilateral.contact_loss.first_time.unwrap(),
                epsilon = 1e-6
            );
            // Each flight is one lift-off and one touch-down: no chattering.
            assert!(unilateral.airborne.episodes <= 3);
        } else {
            assert_eq!(unilateral.airborne.longest, 0.0);
        }
    }
    assert!("sticky".parse::<TireContact>().is_err());
}
