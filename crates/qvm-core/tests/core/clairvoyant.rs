//! The clairvoyant optimum: converged in its interval, reproduced by the adaptive solver,
//! below every causal law, and an infeasible set of limits named.

use qvm_core::analysis::clairvoyant::{Clairvoyant, TravelLimit};
use qvm_core::model::laws::{choose, LAWS};
use qvm_core::{objective, SimulationConfig, SystemKind, Vehicle};

/// The linear active plant as a vehicle: the non-linear terms at zero.
fn linear_vehicle() -> Vehicle {
    Vehicle {
        ks2: 0.0,
        kt2: 0.0,
        kt3: 0.0,
        ..Vehicle::paper()
    }
}

#[test]
fn the_optimum_converges_in_its_interval_and_the_solver_reproduces_it() {
    // The default interval (1 ms) against half of it.
    let coarse = Clairvoyant::default().solve().unwrap();
    let fine = Clairvoyant {
        dt: 5e-4,
        ..Default::default()
    }
    .solve()
    .unwrap();
    let change = (coarse.f_star - fine.f_star).abs() / fine.f_star;
    assert!(change < 5e-3, "halving dt moved f* by {change}");
    for r in [&coarse, &fine] {
        assert!(r.linear_replay.status.is_success());
        let replay = (r.linear_replay.f - r.f_star).abs() / r.f_star;
        assert!(
            replay < 5e-3,
            "the replay gives {} for f* = {}",
            r.linear_replay.f,
            r.f_star
        );
        // The limits hold on the replayed linear run too (the passive peak, F_z >= 0).
        let limit = r.travel_limit.unwrap();
        assert!(
            r.linear_replay.peak_travel <= limit * 1.01,
            "{} > {limit}",
            r.linear_replay.peak_travel
        );
        assert!(r.linear_replay.min_contact_force >= -1.0);
    }
    assert_eq!(coarse.t.len(), 4001);
    assert_eq!(coarse.force.len(), 4000);
}

#[test]
fn no_causal_law_beats_the_optimum_on_the_linear_plant() {
    let vehicle = linear_vehicle();
    let best = Clairvoyant {
        vehicle,
        travel_limit: TravelLimit::Unlimited,
        contact: false,
        ..Default::default()
    }
    .solve()
    .unwrap();
    for info in LAWS
        .iter()
        .filter(|l| l.systems.contains(&SystemKind::Active))
    {
        let c = choose(SystemKind::Active, Some(info.name), &[], None, None).unwrap();
        let f = objective(&SimulationConfig {
            system: SystemKind::Active,
            vehicle,
            law: c.law,
            ..Default::default()
        })
        .unwrap()
        .objective;
        assert!(
            best.f_star <= f,
            "{}: f = {f} below f* = {}",
            info.name,
            best.f_star
        );
    }
    // And the limits only raise it.
    let limited = Clairvoyant {
        vehicle,
        ..Default::default()
    }
    .solve()
    .unwrap();
    assert!(limited.f_star >= best.f_star * (1.0 - 1e-9));
}

#[test]
fn an_infeasible_set_of_limits_is_named() {
    let err = Clairvoyant {
        t_end: 1.0,
        dt: 2e-3,
        travel_limit: TravelLimit::Given(0.001),
        force_limit: Some(10.0),
        contact: false,
        ..Default::default()
    }
    .solve()
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("travel limit 0.001 m") && err.contains("force limit 10 N"),
        "{err}"
    );
    assert!(!err.contains("Infeasible"), "{err}");
    let zero = Clairvoyant {
        travel_limit: TravelLimit::Given(0.0),
        ..Default::default()
    }
    .solve()
    .unwrap_err()
    .to_string();
    assert!(zero.contains("travel_limit"), "{zero}");
}
