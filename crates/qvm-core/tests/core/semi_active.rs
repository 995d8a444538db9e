//! The clairvoyant semi-active optimum: its limits, its replay, the halved interval, its place
//! between the active optimum and passive, and its starts.

use qvm_core::analysis::clairvoyant::{Clairvoyant, SemiActiveClairvoyant, TravelLimit};
use qvm_core::model::{DamperSetting, Plant};
use qvm_core::{RoadInput, SimulationConfig, SystemKind, Vehicle};

fn problem(t_end: f64) -> Clairvoyant {
    Clairvoyant {
        t_end,
        ..Default::default()
    }
}

#[test]
fn the_optimum_replays_halves_and_keeps_its_limits_at_the_default_interval() {
    let p = SemiActiveClairvoyant {
        problem: problem(1.5),
        ..Default::default()
    };
    let r = p.solve().unwrap();
    let range = DamperSetting::default().range(&Vehicle::paper()).unwrap();
    assert_eq!(r.range, range);
    assert!(r.violation <= 1e-6, "{}", r.violation);
    assert!(r
        .damping
        .iter()
        .all(|c| (range.c_min..=range.c_max).contains(c)));
    // The adaptive solver's replay of c(t) on the true road, and the problem at dt/2, agree
    // with the discrete optimum to the interval's O(dt²).
    assert!(r.linear_replay.status.is_success());
    assert!(
        (r.linear_replay.f / r.f - 1.0).abs() < 1e-3,
        "{}",
        r.linear_replay.f
    );
    let halved = r.halved_f.unwrap();
    assert!((halved / r.f - 1.0).abs() < 1e-3, "{halved} vs {}", r.f);
    // The limits hold between the nodes too, to 0.1 %.
    let limit = r.travel_limit.symmetric_limit().unwrap();
    assert!(r.linear_replay.peak_travel <= 1.001 * limit);
    assert!(r.linear_replay.min_contact_force >= 0.0);
    // The damper only dissipates.
    assert!((0..r.states.len()).all(|k| r.force(k) * (r.states[k][1] - r.states[k][3]) <= 0.0));
    // No worse than any feasible start, the library's laws among them.
    assert!(r.starts.iter().any(|s| s.label == "add"));
    for s in r.starts.iter().filter(|s| s.violation_start <= 1e-6) {
        assert!(r.f <= s.f_start, "{}: {} > {}", s.label, r.f, s.f_start);
    }
}

#[test]
fn the_optimum_lies_between_the_active_optimum_and_every_constant_damper() {
    // Without limits, so that every constant damper is a feasible c(t).
    let p = Clairvoyant {
        travel_limit: TravelLimit::Unlimited,
        contact: false,
        ..problem(1.5)
    };
    let active = p.solve().unwrap().f_star;
    let semi = SemiActiveClairvoyant {
        problem: p.clone(),
        halve: false,
        ..Default::default()
    }
    .solve()
    .unwrap();
    assert!(active < semi.f);
    // The linear plant's passive runs (the adaptive solver, not the discretisation) at the
    // range's ends and middle are no better than the optimum.
    let mid = 0.5 * (semi.range.c_min + semi.range.c_max);
    for c in [semi.range.c_min, mid, semi.range.c_max] {
        let vehicle = Vehicle {
            csh1: c,
            ..Vehicle::paper()
        };
        let run = qvm_core::objective(&SimulationConfig {
            system: SystemKind::Passive,
            vehicle,
            plant: Plant::Linear,
            t_end: 1.5,
            ..Default::default()
        })
        .unwrap();
        assert!(
            semi.f < run.objective,
            "c = {c}: {} >= {}",
            semi.f,
            run.objective
        );
    }
}

#[test]
fn a_wider_range_and_looser_limits_do_no_worse() {
    let base = SemiActiveClairvoyant {
        problem: Clairvoyant {
            t_end: 1.2,
            dt: 5e-3,
            ..Default::default()
        },
        halve: false,
        ..Default::default()
    };
    let f = base.solve().unwrap().f;
    let v = Vehicle::paper();
    let wide = SemiActiveClairvoyant {
        damper: DamperSetting {
            c_min: Some(0.1 * v.csh1),
            c_max: Some(5.0 * v.csh1),
        },
        ..base.clone()
    }
    .solve()
    .unwrap();
    assert!(wide.f <= f * (1.0 + 1e-9), "{} > {f}", wide.f);
    let free = SemiActiveClairvoyant {
        problem: Clairvoyant {
            travel_limit: TravelLimit::Unlimited,
            contact: false,
            ..base.problem.clone()
        },
        ..base.clone()
    }
    .solve()
    .unwrap();
    assert!(free.f <= f * (1.0 + 1e-9), "{} > {f}", free.f);
}

#[test]
fn bad_problems_are_refused_naming_the_field() {
    let bad = |p: SemiActiveClairvoyant, field: &str| {
        let e = p.solve().unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    };
    bad(
        SemiActiveClairvoyant {
            damper: DamperSetting {
                c_min: Some(5000.0),
                c_max: Some(3000.0),
            },
            ..Default::default()
        },
        "c_min",
    );
    bad(
        SemiActiveClairvoyant {
            substeps: 0,
            ..Default::default()
        },
        "substeps",
    );
    bad(
        SemiActiveClairvoyant {
            problem: Clairvoyant {
                road: RoadInput::double_bump(),
                dt: -1.0,
                ..Default::default()
            },
            ..Default::default()
        },
        "dt",
    );
}
