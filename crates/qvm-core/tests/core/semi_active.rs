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
    assert_eq!(r.range(), Some(range));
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
    let mid = 0.5 * (semi.range().unwrap().c_min + semi.range().unwrap().c_max);
    for c in [
        semi.range().unwrap().c_min,
        mid,
        semi.range().unwrap().c_max,
    ] {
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

/// A band whose curves are the range's lines `c_min v` and `c_max v`, soft to hard.
fn band_of_lines(c_min: f64, c_max: f64) -> qvm_core::model::DamperBand {
    let v = [-1.0, 0.0, 1.0];
    let line = |c: f64| qvm_core::model::ElementTable::damper(&v, &[-c, 0.0, c]).unwrap();
    qvm_core::model::DamperBand::new(vec![line(c_min), line(c_max)], None).unwrap()
}

#[test]
fn a_band_of_the_ranges_lines_gives_the_ranges_optimum() {
    // Its share s is the range's (c - c_min) / (c_max - c_min), and the same constants start;
    // the searches part only by rounding (the force's `c_min v + s span v` against `c v`).
    let range = DamperSetting::default().range(&Vehicle::paper()).unwrap();
    let on = |band: Option<qvm_core::model::DamperBand>| {
        SemiActiveClairvoyant {
            problem: problem(1.5),
            band: band.map(std::sync::Arc::new),
            library_starts: false,
            halve: false,
            ..Default::default()
        }
        .solve()
        .unwrap()
    };
    let (lines, band) = (on(None), on(Some(band_of_lines(range.c_min, range.c_max))));
    assert_eq!(band.range(), None);
    assert!(
        (band.f / lines.f - 1.0).abs() < 1e-7,
        "{} vs {}",
        band.f,
        lines.f
    );
    // The forces agree (the shares may differ where the velocity, and with it their effect,
    // vanishes).
    let peak = (0..lines.states.len())
        .map(|k| lines.force(k).abs())
        .fold(0.0, f64::max);
    let apart = (0..lines.states.len())
        .map(|k| (band.force(k) - lines.force(k)).abs())
        .fold(0.0, f64::max);
    assert!(apart < 1e-3 * peak, "{apart} of {peak}");
}

#[test]
fn a_digressive_band_bounds_its_own_constants_and_replays_its_optimum() {
    // Soft and hard curves that bend over at 0.2 m/s, unequal in bump and rebound.
    let v = [-1.0, -0.2, 0.0, 0.1, 0.3, 1.0];
    let curve = |k: f64| {
        let f: Vec<f64> = [-900.0, -420.0, 0.0, 150.0, 330.0, 600.0]
            .iter()
            .map(|f| k * f)
            .collect();
        qvm_core::model::ElementTable::damper(&v, &f).unwrap()
    };
    let band =
        qvm_core::model::DamperBand::new(vec![curve(1.0), curve(2.0), curve(4.0)], None).unwrap();
    let p = SemiActiveClairvoyant {
        problem: problem(1.5),
        band: Some(std::sync::Arc::new(band.clone())),
        ..Default::default()
    };
    let r = p.solve().unwrap();
    assert!(r.violation <= 1e-6, "{}", r.violation);
    assert!(r.damping.iter().all(|s| (0.0..=1.0).contains(s)));
    assert!(
        (r.linear_replay.f / r.f - 1.0).abs() < 1e-3,
        "{}",
        r.linear_replay.f
    );
    // No worse than any feasible start: the constants on the band and the laws run on it.
    assert!(r.starts.iter().any(|s| s.label == "constant hard"));
    assert!(r.starts.iter().any(|s| s.label == "skyhook-clipped"));
    for s in r.starts.iter().filter(|s| s.violation_start <= 1e-6) {
        assert!(r.f <= s.f_start, "{}: {} > {}", s.label, r.f, s.f_start);
    }
    // A range beside a band is refused, naming it.
    let both = SemiActiveClairvoyant {
        damper: DamperSetting {
            c_min: Some(1000.0),
            c_max: None,
        },
        ..p
    };
    assert_eq!(both.solve().unwrap_err().field(), "c_min");
}
