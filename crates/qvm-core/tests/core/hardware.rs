//! Measured elements: a table of a straight line is that line's law, in every form a run
//! takes it (the quarter car's run, the semi-active OFF state, the half car through the door,
//! the LQR's design and the linearisation); a table is refused where it does not apply or is
//! not a damper's or spring's; and any monotone table through the origin is dissipative
//! everywhere, its extrapolation included.

use proptest::prelude::*;
use qvm_core::half_car::{AxleSetup, HalfCarConfig};
use qvm_core::model::laws::choose;
use qvm_core::model::{ElementTable, Hardware};
use qvm_core::vehicle_model::VehicleModel;
use qvm_core::{objective, Actuator, SimulationConfig, SystemKind, Vehicle};
use std::sync::Arc;

/// A table of the line `slope x` on uneven rows, beyond which the run goes.
fn line(slope: f64, span: f64) -> Vec<[f64; 2]> {
    [-1.0, -0.37, -0.05, 0.0, 0.02, 0.3, 0.55, 1.0]
        .iter()
        .map(|u| [u * span, slope * u * span])
        .collect()
}

fn damper(rows: &[[f64; 2]]) -> Arc<ElementTable> {
    let (x, f): (Vec<f64>, Vec<f64>) = rows.iter().map(|r| (r[0], r[1])).unzip();
    Arc::new(ElementTable::damper(&x, &f).unwrap())
}

fn spring(rows: &[[f64; 2]]) -> Arc<ElementTable> {
    let (x, f): (Vec<f64>, Vec<f64>) = rows.iter().map(|r| (r[0], r[1])).unzip();
    Arc::new(ElementTable::spring(&x, &f).unwrap())
}

/// The tables of passive-linear's own laws, on rows that the double bump's run leaves.
fn linear_tables(v: &Vehicle) -> Hardware {
    Hardware {
        damper: Some(damper(&line(v.csh, 0.2))),
        spring: Some(spring(&line(v.ks, 0.02))),
        stops: Default::default(),
        mr_damper: None,
        damper_band: None,
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs())
}

#[test]
fn tables_of_the_linear_laws_are_the_linear_laws() {
    for system in [SystemKind::PassiveLinear, SystemKind::SemiActive] {
        let base = SimulationConfig {
            system,
            vehicle: Vehicle {
                csh2: 0.0,
                ks2: 0.0,
                ..Vehicle::paper()
            },
            ..Default::default()
        };
        let v = base.vehicle;
        // The semi-active system reads the non-linear form's csh1, ks1.
        let (c, k) = if system == SystemKind::PassiveLinear {
            (v.csh, v.ks)
        } else {
            (v.csh1, v.ks1)
        };
        let tables = SimulationConfig {
            hardware: Hardware {
                damper: Some(damper(&line(c, 0.2))),
                spring: Some(spring(&line(k, 0.02))),
                stops: Default::default(),
                mr_damper: None,
                damper_band: None,
            },
            ..base.clone()
        };
        let (a, b) = (objective(&base).unwrap(), objective(&tables).unwrap());
        assert!(a.status.is_success() && b.status.is_success());
        assert!(
            close(a.objective, b.objective, 1e-9),
            "{system}: {a:?} {b:?}"
        );
        assert_eq!(a.switches, b.switches, "{system}");
        // The tables are read: half the damper's slope is another car.
        let soft = SimulationConfig {
            hardware: Hardware {
                damper: Some(damper(&line(0.5 * c, 0.2))),
                ..tables.hardware.clone()
            },
            ..tables.clone()
        };
        assert!(
            !close(objective(&soft).unwrap().objective, a.objective, 1e-3),
            "{system}"
        );
    }
}

#[test]
fn the_half_car_takes_the_tables_at_both_axles() {
    let mut vehicle = qvm_core::half_car::HalfCarVehicle::default();
    for axle in [&mut vehicle.front, &mut vehicle.rear] {
        axle.csh2 = 0.0;
    }
    let base = HalfCarConfig {
        vehicle,
        front: AxleSetup::default(),
        rear: AxleSetup::default(),
        ..Default::default()
    };
    assert_eq!(vehicle.front.csh1, vehicle.rear.csh1);
    let tables = HalfCarConfig {
        hardware: Hardware {
            damper: Some(damper(&line(vehicle.front.csh1, 0.3))),
            spring: None,
            stops: Default::default(),
            mr_damper: None,
            damper_band: None,
        },
        ..base.clone()
    };
    let (a, b) = (
        base.objective_at(&[]).unwrap(),
        tables.objective_at(&[]).unwrap(),
    );
    assert!(close(a.0, b.0, 1e-9), "{a:?} {b:?}");
    // A softer table is a different car.
    let soft = HalfCarConfig {
        hardware: Hardware {
            damper: Some(damper(&line(0.5 * vehicle.front.csh1, 0.3))),
            spring: None,
            stops: Default::default(),
            mr_damper: None,
            damper_band: None,
        },
        ..base
    };
    assert!(!close(a.0, soft.objective_at(&[]).unwrap().0, 1e-3));
}

#[test]
fn a_model_based_law_is_designed_on_the_tables_tangent() {
    let choice = choose(SystemKind::Active, Some("lqr"), &[], None, None).unwrap();
    let base = SimulationConfig {
        system: SystemKind::Active,
        law: choice.law,
        vehicle: Vehicle {
            ks2: 0.0,
            ..Vehicle::paper()
        },
        ..Default::default()
    };
    let v = base.vehicle;
    let tables = SimulationConfig {
        hardware: Hardware {
            damper: None,
            spring: Some(spring(&line(v.ks1, 0.02))),
            stops: Default::default(),
            mr_damper: None,
            damper_band: None,
        },
        ..base.clone()
    };
    let (a, b) = (objective(&base).unwrap(), objective(&tables).unwrap());
    assert!(close(a.objective, b.objective, 1e-9), "{a:?} {b:?}");
    // The design reads the table: one twice as stiff designs the law of a vehicle with twice
    // the k_s1 (the LQR's closed loop here does not depend on k_s1, its gains do).
    let stiff_lqr = SimulationConfig {
        hardware: Hardware {
            damper: None,
            spring: Some(spring(&line(2.0 * v.ks1, 0.02))),
            stops: Default::default(),
            mr_damper: None,
            damper_band: None,
        },
        ..base.clone()
    };
    let stiff_vehicle = SimulationConfig {
        vehicle: Vehicle {
            ks1: 2.0 * v.ks1,
            ..v
        },
        ..base.clone()
    };
    let law = |c: &SimulationConfig| {
        use qvm_core::model::ControlLaw;
        c.control_law().unwrap().linear_feedback().unwrap().state
    };
    let (k, k2, k0) = (law(&stiff_lqr), law(&stiff_vehicle), law(&base));
    assert!((0..4).all(|i| close(k[i], k2[i], 1e-9)), "{k:?} {k2:?}");
    assert!(!close(k[0], k0[0], 1e-3), "{k:?} {k0:?}");
    // The linearisation reads the tangent: a table twice as stiff doubles k_s in A.
    let stiff = SimulationConfig {
        system: SystemKind::Passive,
        law: Default::default(),
        hardware: Hardware {
            damper: Some(damper(&line(v.csh1, 0.2))),
            spring: Some(spring(&line(2.0 * v.ks1, 0.02))),
            stops: Default::default(),
            mr_damper: None,
            damper_band: None,
        },
        ..base
    };
    let (a_mat, _) = stiff.linearisation().unwrap().unwrap();
    assert!(close(a_mat[(2, 0)], -2.0 * v.ks1 / v.ms, 1e-12));
    assert!(close(a_mat[(2, 2)], -v.csh1 / v.ms, 1e-12));
}

#[test]
fn a_table_is_refused_where_it_does_not_apply() {
    let v = Vehicle::paper();
    let hardware = linear_tables(&v);
    let on = |system, law: Option<&str>, actuator: Actuator| {
        let choice = choose(system, law, &[], None, None).unwrap();
        SimulationConfig {
            system,
            law: choice.law,
            damper: choice.damper,
            actuator,
            hardware: hardware.clone(),
            ..Default::default()
        }
        .validated()
    };
    let e = on(SystemKind::Active, None, Actuator::default()).unwrap_err();
    assert_eq!(e.field(), "damper_table");
    assert!(e.to_string().contains("no passive damper"), "{e}");
    let e = on(
        SystemKind::SemiActive,
        Some("groundhook-on-off"),
        Actuator::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("variable damper"), "{e}");
    let low = Actuator {
        low_damping: Some((500.0, 0.0)),
        ..Default::default()
    };
    let e = on(SystemKind::SemiActive, None, low).unwrap_err();
    assert!(e.to_string().contains("low_damping"), "{e}");
    assert!(on(SystemKind::SemiActive, None, Actuator::default()).is_ok());
    // A spring table fits every system.
    let spring_only = SimulationConfig {
        system: SystemKind::Active,
        hardware: Hardware {
            damper: None,
            ..hardware
        },
        ..Default::default()
    };
    assert!(spring_only.validated().is_ok());
}

#[test]
fn a_table_that_is_not_a_dampers_is_refused_naming_its_row() {
    let e = ElementTable::damper(&[-1.0, 0.0, 0.5, 1.0], &[-900.0, 0.0, 800.0, 700.0]).unwrap_err();
    assert_eq!(e.field(), "damper_table.force[3]");
    assert!(e.to_string().contains("monotone"), "{e}");
    let e =
        ElementTable::damper(&[-1.0, -0.5, 0.0, 1.0], &[-900.0, 10.0, 10.0, 700.0]).unwrap_err();
    assert_eq!(e.field(), "damper_table.force[1]");
    assert!(e.to_string().contains("push"), "{e}");
    // Through the origin only: else it pushes between its rows.
    let e = ElementTable::damper(&[-1.0, 1.0], &[-900.0, 700.0]).unwrap_err();
    assert!(e.to_string().contains("add the row velocity 0"), "{e}");
    let e = ElementTable::spring(&[-0.1, 0.0, 0.0], &[-900.0, 0.0, 1.0]).unwrap_err();
    assert_eq!(e.field(), "spring_table.displacement[2]");
    let e = ElementTable::spring(&[0.0], &[0.0]).unwrap_err();
    assert!(e.to_string().contains("at least two"), "{e}");
    // A spring's table where the damper's belongs.
    let wrong = SimulationConfig {
        hardware: Hardware {
            damper: Some(spring(&line(1000.0, 0.1))),
            spring: None,
            stops: Default::default(),
            mr_damper: None,
            damper_band: None,
        },
        ..Default::default()
    };
    let e = wrong.validated().unwrap_err();
    assert_eq!(e.field(), "damper_table");
}

/// Monotone rows through the origin, bump and rebound sides drawn apart.
fn rows() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    let side = || prop::collection::vec((1e-3..1.0f64, 0.0..5e3f64), 1..6);
    (side(), side()).prop_map(|(bump, rebound)| {
        let (mut x, mut f) = (vec![0.0], vec![0.0]);
        let (mut xb, mut fb, mut xr, mut fr) = (0.0, 0.0, 0.0, 0.0);
        for (dx, df) in bump {
            (xb, fb) = (xb - dx, fb - df);
            x.insert(0, xb);
            f.insert(0, fb);
        }
        for (dx, df) in rebound {
            (xr, fr) = (xr + dx, fr + df);
            x.push(xr);
            f.push(fr);
        }
        (x, f)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The curve is monotone and `F v >= 0` on a dense grid reaching twice past its rows.
    #[test]
    fn every_accepted_table_is_dissipative_everywhere((x, f) in rows()) {
        let t = ElementTable::damper(&x, &f).unwrap();
        let (lo, hi) = (2.0 * x[0] - 0.1, 2.0 * x[x.len() - 1] + 0.1);
        let mut last = f64::NEG_INFINITY;
        for i in 0..=4000 {
            let v = lo + (hi - lo) * i as f64 / 4000.0;
            let force = t.force(v);
            prop_assert!(force * v >= 0.0, "F({v}) = {force}");
            prop_assert!(force >= last - 1e-9 * last.abs(), "falls at {v}");
            last = force;
        }
        // Beside the origin, where rounding could give the force the wrong sign.
        for v in [1e-300, 1e-17, 1e-9] {
            prop_assert!(t.force(v) >= 0.0 && t.force(-v) <= 0.0, "at ±{v}");
        }
        for (xi, fi) in x.iter().zip(&f) {
            prop_assert_eq!(t.force(*xi), *fi);
        }
    }
}

/// A decoupled half car (dynamic index 1) with the same stops and damper table at both axles is
/// the two quarter cars with them: the door hands each corner its hardware.
#[test]
fn a_decoupled_half_car_with_stops_is_two_quarter_cars_with_them() {
    use qvm_core::model::{EndStop, EndStops};
    use qvm_core::{simulate, RoadInput, SolverOptions};
    let hardware = Hardware {
        damper: Some(damper(&[
            [-1.0, -2500.0],
            [-0.1, -400.0],
            [0.0, 0.0],
            [0.1, 600.0],
            [1.0, 3500.0],
        ])),
        spring: None,
        stops: EndStops {
            bump: Some(EndStop {
                gap: 0.02,
                k1: 2e5,
                k3: 4e7,
                damping: 1500.0,
                table: None,
            }),
            rebound: Some(EndStop {
                gap: 0.03,
                k1: 1e5,
                k3: 0.0,
                damping: 0.0,
                table: None,
            }),
        },
        mr_damper: None,
        damper_band: None,
    };
    let tight = SolverOptions::default().rtol(1e-10).atol(1e-12);
    for system in [SystemKind::Passive, SystemKind::SemiActive] {
        let axle = AxleSetup {
            system,
            ..Default::default()
        };
        let cfg = HalfCarConfig {
            vehicle: super::half_car::decoupled(),
            front: axle.clone(),
            rear: axle,
            t_end: Some(3.5),
            solver: tight,
            hardware: hardware.clone(),
            ..Default::default()
        };
        let run = qvm_core::half_car::simulate_half_car(&cfg).unwrap();
        assert!(run.summary.status.is_success());
        let v = cfg.vehicle;
        let road = RoadInput::double_bump();
        for (i, (ms, road)) in [
            (v.mass * v.b / v.wheelbase(), road.clone()),
            (
                v.mass * v.a / v.wheelbase(),
                road.behind(v.wheelbase(), None).unwrap(),
            ),
        ]
        .into_iter()
        .enumerate()
        {
            let quarter = simulate(&SimulationConfig {
                system,
                vehicle: Vehicle {
                    ms,
                    ..Vehicle::paper()
                },
                road,
                t_end: 3.5,
                solver: tight,
                hardware: hardware.clone(),
                ..Default::default()
            })
            .unwrap();
            let s = &quarter.summary.stops;
            assert!(
                s.bump.episodes > 0,
                "{system} axle {i}: the bump stop is reached"
            );
            let scale = quarter
                .samples
                .iter()
                .map(|s| s.suspension_travel.abs())
                .fold(0.0, f64::max);
            let worst = run
                .samples
                .iter()
                .zip(&quarter.samples)
                .map(|(h, q)| (h.axles[i].suspension_travel - q.suspension_travel).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-6 * scale,
                "{system} axle {i}: {worst:e} of {scale:e}"
            );
        }
    }
}
