//! The one door for vehicle models: the half car's frequency response and objective grid, run
//! through [`VehicleModel`], are the quarter cars' they decouple into at dynamic index 1, and
//! the door refuses what a model does not have, naming it.

use nalgebra::Complex;
use qvm_core::batch::objective_grid;
use qvm_core::half_car::{AxleSetup, HalfCarConfig};
use qvm_core::model::laws::LawSpec;
use qvm_core::vehicle_model::{positions, VehicleModel};
use qvm_core::{objective, Gains, SimulationConfig, SolverOptions, SystemKind};
use std::f64::consts::PI;

use super::half_car::decoupled;

fn half_car(system: SystemKind, gains: Gains) -> HalfCarConfig {
    let axle = AxleSetup {
        system,
        law: LawSpec::skyhook(gains),
        ..Default::default()
    };
    HalfCarConfig {
        vehicle: decoupled(),
        front: axle.clone(),
        rear: axle,
        solver: SolverOptions::default().rtol(1e-10).atol(1e-12),
        ..Default::default()
    }
}

fn close(a: Complex<f64>, b: Complex<f64>, tol: f64) -> bool {
    (a - b).norm() <= tol * b.norm().max(1e-300)
}

/// Each corner's response of the decoupled half car is its axle's quarter car's: the front's
/// at once, the rear's a wheelbase over the speed later, at every frequency of the band.
#[test]
fn half_car_frequency_response_is_its_quarter_cars_at_dynamic_index_one() {
    let speed = 7.5;
    let f: Vec<f64> = qvm_core::analysis::frequency::log_frequencies(0.2, 40.0, 60);
    for (system, gains) in [
        (SystemKind::PassiveLinear, Gains::paper_best()),
        (SystemKind::Active, Gains::paper_best()),
        (SystemKind::Active, Gains::new(3000.0, 300.0).unwrap()),
    ] {
        let half = half_car(system, gains);
        let model = half.linear_model().unwrap();
        let rows = model.response(Some(speed), &f).unwrap();
        for (k, axle) in qvm_core::half_car::Axle::BOTH.into_iter().enumerate() {
            let quarter = half.axle_config(axle).unwrap();
            let q = quarter.linear_model().unwrap();
            let q_rows = q.response(None, &f).unwrap();
            let delay = k as f64 * half.vehicle.wheelbase() / speed;
            for (out, name) in q.outputs.iter().enumerate() {
                let col = model
                    .outputs
                    .iter()
                    .position(|o| o.name == format!("{}_{}", axle.name(), name.name))
                    .unwrap();
                for (r, qr) in rows.iter().zip(&q_rows) {
                    let shift = Complex::from_polar(1.0, -2.0 * PI * r.f * delay);
                    assert!(
                        close(r.gains[col], qr.gains[out] * shift, 1e-9),
                        "{system} {} at {} Hz: {} against {}",
                        model.outputs[col].name,
                        r.f,
                        r.gains[col],
                        qr.gains[out] * shift
                    );
                }
            }
        }
    }
}

/// The objective grid of a decoupled half car is, cell by cell, the mean of its two quarter
/// cars' objectives, the rear on the road a wheelbase behind; and it is the half car's own
/// objective at each cell.
#[test]
fn half_car_objective_grid_is_the_mean_of_its_quarter_cars() {
    let half = half_car(SystemKind::Active, Gains::paper_best());
    let (bs, bu) = ([400.0, 2500.0], [1000.0, 2800.0]);
    let grid = objective_grid(&half, &bs, &bu, Some(2)).unwrap();
    assert_eq!(grid.failures, 0);
    for (i, b_s) in bs.iter().enumerate() {
        for (j, b_u) in bu.iter().enumerate() {
            let x = [*b_s, *b_u, *b_s, *b_u];
            assert_eq!(grid.at(i, j), half.objective_at(&x).unwrap().0);
            let quarters: Vec<f64> = qvm_core::half_car::Axle::BOTH
                .iter()
                .map(|&axle| {
                    let q = half
                        .axle_config(axle)
                        .unwrap()
                        .with_law_values(&[*b_s, *b_u]);
                    objective(&q).unwrap().objective
                })
                .collect();
            let mean = 0.5 * (quarters[0] + quarters[1]);
            assert!(
                (grid.at(i, j) - mean).abs() < 1e-7 * mean,
                "({b_s}, {b_u}): {} against {mean}",
                grid.at(i, j)
            );
        }
    }
}

/// The quarter car's grid through the door is the objective at each cell, bit for bit.
#[test]
fn quarter_car_grid_through_the_door_is_its_objective() {
    let cfg = SimulationConfig {
        system: SystemKind::SemiActive,
        ..Default::default()
    };
    let grid = objective_grid(&cfg, &[0.0, 3000.0], &[500.0], Some(1)).unwrap();
    for (i, b_s) in [0.0, 3000.0].iter().enumerate() {
        let f = objective(&cfg.with_law_values(&[*b_s, 500.0]))
            .unwrap()
            .objective;
        assert_eq!(grid.at(i, 0), f);
    }
}

/// What a model does not have is refused, named: a passive half car's gains, a speed for a
/// lone wheel, no speed for a half car, a switching system's linearisation.
#[test]
fn the_door_refuses_what_a_model_lacks() {
    let passive = HalfCarConfig::default();
    let e = objective_grid(&passive, &[1.0], &[1.0], Some(1)).unwrap_err();
    assert!(e.to_string().contains("bs"), "{e}");
    assert!(positions(&passive, "bs").is_err());
    let f = [1.0];
    let quarter = SimulationConfig {
        system: SystemKind::PassiveLinear,
        ..Default::default()
    };
    let e = quarter
        .linear_model()
        .unwrap()
        .response(Some(10.0), &f)
        .unwrap_err();
    assert_eq!(e.field(), "speed");
    let half = half_car(SystemKind::PassiveLinear, Gains::paper_best());
    let e = half.linear_model().unwrap().response(None, &f).unwrap_err();
    assert_eq!(e.field(), "speed");
    let semi = SimulationConfig {
        system: SystemKind::SemiActive,
        ..Default::default()
    };
    let e = semi.linear_model().unwrap_err();
    assert!(e.to_string().contains("semi-active"), "{e}");
    let e = HalfCarConfig {
        rear: AxleSetup {
            system: SystemKind::SemiActive,
            ..Default::default()
        },
        ..Default::default()
    }
    .linear_model()
    .unwrap_err();
    assert!(e.to_string().contains("rear.system"), "{e}");
}

/// The decoupled half car's modes are its two quarter cars' modes, the body's and the wheels',
/// also where both wheels' hops (passive) or the bodies too (b_s = 5000) are overdamped, so
/// that their real roots must be paired by the degree of freedom they move.
#[test]
fn half_car_modes_are_its_quarter_cars_at_dynamic_index_one() {
    for (system, gains) in [
        (SystemKind::PassiveLinear, Gains::paper_best()),
        (SystemKind::Active, Gains::paper_best()),
        (SystemKind::Active, Gains::new(5000.0, 2512.0).unwrap()),
        (SystemKind::Active, Gains::new(8000.0, 0.0).unwrap()),
    ] {
        let half = half_car(system, gains);
        let mut want: Vec<(f64, f64)> = qvm_core::half_car::Axle::BOTH
            .iter()
            .flat_map(|&a| half.axle_config(a).unwrap().linear_model().unwrap().modes())
            .map(|m| (m.natural_frequency, m.damping_ratio))
            .collect();
        want.sort_by(|p, q| p.0.total_cmp(&q.0));
        let got = half.linear_model().unwrap().modes();
        assert_eq!(got.len(), 4);
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g.natural_frequency - w.0).abs() < 1e-9 * w.0
                    && (g.damping_ratio - w.1).abs() < 1e-9,
                "{system} {}: ({}, {}) against {w:?}",
                g.name,
                g.natural_frequency,
                g.damping_ratio
            );
        }
    }
}

/// The clairvoyant optimum through the door, on the quarter car, is the quarter car's own QP
/// (in other coordinates): the same `f*` and the same forces, with each limit.
#[test]
fn the_doors_optimum_of_the_quarter_car_is_its_own_qp() {
    use qvm_core::analysis::clairvoyant::{Clairvoyant, TravelBounds, TravelLimit};
    use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
    // A limit held only at the nodes, by chattering forces, is refused as the quarter car's.
    let tight = OptimumLimits {
        dt: 0.01,
        travel: TravelLimit::Given(0.005),
        ..Default::default()
    };
    let e = optimum(&SimulationConfig::default(), &tight).unwrap_err();
    assert!(
        e.field() == "travel_limit" && e.to_string().contains("chatter"),
        "{e}"
    );
    for (travel, force_limit) in [
        (TravelLimit::PassivePeak, None),
        (TravelLimit::Given(0.05), Some(1500.0)),
        (TravelLimit::Unlimited, None),
        (
            TravelLimit::Sides(TravelBounds {
                compression: Some(0.045),
                extension: Some(0.03),
            }),
            None,
        ),
    ] {
        let dt = 0.01;
        let own = Clairvoyant {
            dt,
            travel_limit: travel,
            force_limit,
            ..Default::default()
        }
        .solve()
        .unwrap();
        let door = optimum(
            &SimulationConfig::default(),
            &OptimumLimits {
                dt,
                travel,
                force_limit,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(door.travel_limit, own.travel_limit);
        assert!(
            (door.f_star - own.f_star).abs() < 1e-7 * own.f_star,
            "{travel:?}: {} against {}",
            door.f_star,
            own.f_star
        );
        let peak = own.force.iter().map(|f| f.abs()).fold(0.0, f64::max);
        for (a, b) in door.forces[0].iter().zip(&own.force) {
            assert!((a - b).abs() < 1e-4 * peak, "{travel:?}: {a} against {b}");
        }
        // The finer replay is the quarter car's adaptive one on the linear plant, to 0.5 %.
        assert!(
            (door.replay_f - own.linear_replay.f).abs() < 5e-3 * own.linear_replay.f,
            "{travel:?}: {} against {}",
            door.replay_f,
            own.linear_replay.f
        );
        if let Some(f) = force_limit {
            assert!(door.forces[0].iter().all(|u| u.abs() <= f * (1.0 + 1e-6)));
        }
        // Each side of the travel keeps its own limit at the nodes.
        assert!(door.travel[0]
            .iter()
            .all(|&x| door.travel_limit.keeps(x / (1.0 + 1e-6))));
    }
}

/// At dynamic index 1 the half car's optimum is its two quarter cars' optima, each corner's
/// forces its axle's, the rear on the road a wheelbase behind, `f*` their mean.
#[test]
fn the_half_cars_optimum_is_its_quarter_cars_at_dynamic_index_one() {
    use qvm_core::analysis::clairvoyant::{Clairvoyant, TravelLimit};
    use qvm_core::half_car::Axle;
    use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
    let half = half_car(SystemKind::Active, Gains::paper_best());
    let limits = OptimumLimits {
        dt: 0.005,
        travel: TravelLimit::Given(0.06),
        ..Default::default()
    };
    let door = optimum(&half, &limits).unwrap();
    assert_eq!(door.forces.len(), 2);
    let mut mean = 0.0;
    for axle in Axle::BOTH {
        let q = half.axle_config(axle).unwrap();
        let own = Clairvoyant {
            vehicle: q.vehicle,
            road: q.road.clone(),
            t_end: q.t_end,
            dt: limits.dt,
            travel_limit: limits.travel,
            ..Default::default()
        }
        .solve()
        .unwrap();
        mean += 0.5 * own.f_star;
        let peak = own.force.iter().map(|f| f.abs()).fold(0.0, f64::max);
        for (a, b) in door.forces[axle.index()].iter().zip(&own.force) {
            assert!(
                (a - b).abs() < 1e-4 * peak,
                "{}: {a} against {b}",
                axle.name()
            );
        }
    }
    assert!(
        (door.f_star - mean).abs() < 1e-7 * mean,
        "{} against {mean}",
        door.f_star
    );
}

/// The law comparison through the door: at dynamic index 1 the half car's passive row, its
/// bound and a tuned law are its two quarter cars' (the objective is their mean, and the
/// travel limit holds on both axles at once).
#[test]
fn the_half_cars_law_comparison_is_its_quarter_cars_at_dynamic_index_one() {
    use qvm_core::analysis::clairvoyant::{Clairvoyant, TravelLimit};
    use qvm_core::half_car::Axle;
    use qvm_core::model::laws::LawSpec;
    use qvm_core::optimize::HookeJeevesOptions;
    use qvm_core::paper::RunLimits;
    use qvm_core::vehicle_model::laws::{law_row, Reference};
    let half = half_car(SystemKind::Passive, Gains::paper_best());
    let quarters: Vec<SimulationConfig> = Axle::BOTH
        .iter()
        .map(|&a| half.axle_config(a).unwrap())
        .collect();
    let mean = |f: &dyn Fn(&SimulationConfig) -> f64| 0.5 * (f(&quarters[0]) + f(&quarters[1]));
    // Passive: the mean of the axles' objectives, the larger of their travels.
    let passive = half.measure_at(&[]).unwrap();
    let f_passive = mean(&|q| objective(q).unwrap().objective);
    assert!(
        (passive.f - f_passive).abs() < 1e-6 * f_passive,
        "{} {f_passive}",
        passive.f
    );
    let travel = quarters
        .iter()
        .map(|q| qvm_core::paper::run_measure(q).unwrap().0.peak_travel)
        .fold(0.0, f64::max);
    assert!((passive.peak_travel - travel).abs() < 1e-6 * travel);
    // The bound under that rattle space: the mean of the axles' own optima.
    let limit = 0.95 * travel;
    let f_star = mean(&|q| {
        Clairvoyant {
            vehicle: q.vehicle,
            road: q.road.clone(),
            t_end: q.t_end,
            dt: 0.005,
            travel_limit: TravelLimit::Given(limit),
            contact: true,
            ..Default::default()
        }
        .solve()
        .unwrap()
        .f_star
    });
    let door = qvm_core::vehicle_model::clairvoyant::optimum(
        &half,
        &qvm_core::vehicle_model::clairvoyant::OptimumLimits {
            dt: 0.005,
            travel: TravelLimit::Given(limit),
            contact: true,
            force_limit: None,
        },
    )
    .unwrap();
    assert!(
        (door.f_star - f_star).abs() < 1e-6 * f_star,
        "{} {f_star}",
        door.f_star
    );
    // The skyhook tuned on both axles at once does as well as each axle tuned alone, within
    // the search's resolution, and keeps the rattle space on both.
    let reference = |f_passive| Reference {
        limits: RunLimits {
            travel: Some(limit),
            contact: true,
            force: None,
        },
        f_passive,
        f_star,
        inside_stops: false,
    };
    let skyhook = LawSpec::default().info;
    let opts = HookeJeevesOptions::default();
    let both = law_row(
        &half,
        skyhook,
        SystemKind::Active,
        Default::default(),
        &reference(passive.f),
        &opts,
    );
    assert!(both.feasible, "{both:?}");
    assert!(both.measure.peak_travel <= limit);
    let alone = mean(&|q| {
        law_row(
            q,
            skyhook,
            SystemKind::Active,
            Default::default(),
            &reference(f_passive),
            &opts,
        )
        .measure
        .f
    });
    assert!(
        (both.measure.f - alone).abs() < 5e-3 * alone,
        "both axles {} against each alone {alone}",
        both.measure.f
    );
    // Its tuned parameters, run on the axles' quarter cars, give its objective.
    let x: Vec<f64> = both.parameters.iter().map(|p| p.1).collect();
    let at = 0.5
        * Axle::BOTH
            .iter()
            .map(|&a| {
                let q = quarters[a.index()].clone();
                let q = SimulationConfig {
                    system: SystemKind::Active,
                    ..q
                };
                objective(&q.with_law_values(&x[2 * a.index()..2 * a.index() + 2]))
                    .unwrap()
                    .objective
            })
            .sum::<f64>();
    assert!(
        (both.measure.f - at).abs() < 1e-6 * at,
        "{} {at}",
        both.measure.f
    );
}

/// A travel limit too loose to bind is no limit: both optima equal the unlimited one (the
/// quarter car's QP stops unsolved at 1e9 m and falls back to the free optimum).
#[test]
fn a_travel_limit_that_cannot_bind_leaves_the_optimum_unlimited() {
    use qvm_core::analysis::clairvoyant::{Clairvoyant, TravelLimit};
    use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
    let quarter = SimulationConfig {
        t_end: 1.0,
        ..Default::default()
    };
    let at = |travel| {
        let door = optimum(
            &quarter,
            &OptimumLimits {
                dt: 0.01,
                travel,
                contact: false,
                force_limit: None,
            },
        )
        .unwrap()
        .f_star;
        let own = Clairvoyant {
            t_end: 1.0,
            dt: 0.01,
            travel_limit: travel,
            contact: false,
            ..Default::default()
        }
        .solve()
        .unwrap()
        .f_star;
        (door, own)
    };
    let (door, own) = at(TravelLimit::Unlimited);
    let (door_loose, own_loose) = at(TravelLimit::Given(1e9));
    assert!(
        (door_loose - door).abs() < 1e-6 * door,
        "{door_loose} {door}"
    );
    assert!((own_loose - own).abs() < 1e-6 * own, "{own_loose} {own}");
}
