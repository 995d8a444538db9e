//! The clairvoyant optimum: converged in its interval, reproduced by the adaptive solver,
//! below every causal law, and an infeasible set of limits named.

use qvm_core::analysis::clairvoyant::{
    Clairvoyant, SemiActiveClairvoyant, TravelBounds, TravelLimit,
};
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
        let limit = r.travel_limit.symmetric_limit().unwrap();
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

/// The least and greatest travel of an optimum's nodes.
fn travel_range(states: &[[f64; 4]]) -> (f64, f64) {
    states
        .iter()
        .fold((0.0f64, 0.0f64), |(lo, hi), x| (lo.min(x[0]), hi.max(x[0])))
}

#[test]
fn each_side_of_the_travel_keeps_its_own_limit() {
    let solve = |travel_limit| {
        Clairvoyant {
            travel_limit,
            dt: 4e-3,
            ..Default::default()
        }
        .solve()
        .unwrap_or_else(|e| panic!("{travel_limit:?}: {e}"))
    };
    // Sides that the optimum at the symmetric 3 cm meets on both: both bind.
    let sides = TravelBounds {
        compression: Some(0.045),
        extension: Some(0.03),
    };
    let (c, e) = (sides.compression.unwrap(), sides.extension.unwrap());
    assert!(c != e, "the sides must differ: {c} {e}");
    let both = solve(TravelLimit::Sides(sides));
    let (lo_b, hi_b) = travel_range(&both.states);
    assert!(
        lo_b >= -c * (1.0 + 1e-6) && hi_b <= e * (1.0 + 1e-6),
        "{lo_b} {hi_b}"
    );
    assert!(
        lo_b <= -c * (1.0 - 1e-4) && hi_b >= e * (1.0 - 1e-4),
        "a side does not bind: {lo_b} {hi_b}"
    );
    assert_eq!(both.travel_limit, sides);
    // Between the symmetric optimum at the tighter side and at the looser one.
    let tight = solve(TravelLimit::Given(c.min(e)));
    let loose = solve(TravelLimit::Given(c.max(e)));
    assert!(loose.f_star < both.f_star && both.f_star < tight.f_star);
    // Equal sides are the symmetric limit, bit for bit; one side alone leaves the other free.
    let same = solve(TravelLimit::Sides(TravelBounds::symmetric(c.min(e))));
    assert_eq!(same.f_star, tight.f_star);
    let one = solve(TravelLimit::Sides(TravelBounds {
        compression: Some(c),
        extension: None,
    }));
    let (lo_1, hi_1) = travel_range(&one.states);
    assert!(
        lo_1 >= -c * (1.0 + 1e-6) && lo_1 <= -c * (1.0 - 1e-4),
        "{lo_1} {hi_1}"
    );
    assert!(one.f_star < both.f_star);
    // The adaptive replay keeps each side too, and reports them.
    let r = &both.linear_replay;
    assert!(r.lowest_travel >= -c * 1.01 && r.highest_travel <= e * 1.01);
    assert_eq!(r.peak_travel, r.highest_travel.max(-r.lowest_travel));
}

#[test]
fn the_semi_active_optimum_keeps_each_side_of_the_travel() {
    let problem = Clairvoyant {
        t_end: 1.2,
        dt: 1e-2,
        travel_limit: TravelLimit::Unlimited,
        ..Default::default()
    };
    let solve = |travel_limit| {
        SemiActiveClairvoyant {
            problem: Clairvoyant {
                travel_limit,
                ..problem.clone()
            },
            halve: false,
            ..Default::default()
        }
        .solve()
        .unwrap()
    };
    // Passive's own extremes on each side: its constant c_sh1 is in the damper's range, so
    // the sides can be kept, and they differ.
    let passive = qvm_core::simulate(&SimulationConfig {
        system: SystemKind::PassiveLinear,
        t_end: problem.t_end,
        ..Default::default()
    })
    .unwrap();
    let x: Vec<f64> = passive
        .samples
        .iter()
        .map(|s| s.suspension_travel)
        .collect();
    let sides = TravelBounds {
        compression: Some(-x.iter().cloned().fold(0.0, f64::min)),
        extension: Some(x.iter().cloned().fold(0.0, f64::max)),
    };
    assert!(sides.symmetric_limit().is_none());
    let r = solve(TravelLimit::Sides(sides));
    let (lo_r, hi_r) = travel_range(&r.states);
    let tol = 1.0 + 1e-5;
    assert!(lo_r >= -sides.compression.unwrap() * tol && hi_r <= sides.extension.unwrap() * tol);
    assert!(r.violation <= 1e-6 && r.travel_limit == sides);
    // One side alone: it keeps that side, and the free side lets it do at least as well.
    let compression = TravelBounds {
        extension: None,
        ..sides
    };
    let one = solve(TravelLimit::Sides(compression));
    let (lo_1, _) = travel_range(&one.states);
    assert!(lo_1 >= -sides.compression.unwrap() * tol && one.violation <= 1e-6);
    assert!(one.f <= r.f * (1.0 + 1e-6), "{} > {}", one.f, r.f);
}
