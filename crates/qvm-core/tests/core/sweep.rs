//! Sweeps: the same numbers as single runs, in input order whatever the threads, failures as
//! NaN rows with their status, and bad points refused before anything runs.

use qvm_core::batch::objective_grid;
use qvm_core::road::Iso8608;
use qvm_core::sweep::{grid, sweep, Metric, SweepBase, SweepRow, SweptRoad, Value};
use qvm_core::{SimulationConfig, SolverOptions, SystemKind};

fn numbers(name: &str, v: &[f64]) -> (String, Vec<Value>) {
    (name.into(), v.iter().map(|x| Value::Number(*x)).collect())
}

fn run(
    base: &SweepBase,
    points: &[qvm_core::sweep::Point],
    metrics: &[Metric],
    threads: Option<usize>,
) -> Vec<SweepRow> {
    let mut rows = Vec::new();
    sweep(base, points, metrics, threads, &mut |b| {
        rows.extend_from_slice(b);
        Ok(())
    })
    .unwrap();
    rows
}

#[test]
fn a_gain_sweep_is_the_objective_grid_in_any_thread_count() {
    let base = SweepBase {
        config: SimulationConfig {
            system: SystemKind::Active,
            ..Default::default()
        },
        law: Default::default(),
        road: None,
        t_end: None,
        half_car: None,
        model: None,
        lanes: Default::default(),
    };
    let (bs, bu) = ([0.0, 1000.0, 2500.0], [500.0, 2800.0]);
    let points = grid(&[numbers("bs", &bs), numbers("bu", &bu)]).unwrap();
    let one = run(&base, &points, &[Metric::F, Metric::Nfev], Some(1));
    let two = run(&base, &points, &[Metric::F, Metric::Nfev], Some(2));
    assert_eq!(one, two);
    let g = objective_grid(&base.config, &bs, &bu, Some(1)).unwrap();
    for (k, row) in one.iter().enumerate() {
        assert_eq!(row.values[0], g.f[k], "point {k}");
        assert!(row.failure.is_none());
    }
}

#[test]
fn road_vehicle_and_law_parameters_apply() {
    let base = SweepBase {
        config: SimulationConfig {
            system: SystemKind::SemiActive,
            dt_out: 2e-3,
            ..Default::default()
        },
        law: Default::default(),
        road: Some(SweptRoad::iso(&Iso8608 {
            length: 100.0,
            ..Iso8608::default_road()
        })),
        t_end: None,
        half_car: None,
        model: None,
        lanes: Default::default(),
    };
    let classes = (
        "class".to_string(),
        ["A", "C", "E"].map(|c| Value::Name(c.into())).to_vec(),
    );
    let rows = run(&base, &grid(&[classes]).unwrap(), &[Metric::AW], None);
    assert!(
        rows[0].values[0] < rows[1].values[0] && rows[1].values[0] < rows[2].values[0],
        "{rows:?}"
    );
    // A law and its parameter, and a vehicle parameter, each change the run.
    let point = |pairs: &[(&str, Value)]| {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.clone()))
            .collect::<Vec<_>>()
    };
    let points = [
        point(&[]),
        point(&[("law", Value::Name("hybrid".into()))]),
        point(&[
            ("law", Value::Name("hybrid".into())),
            ("blend", Value::Number(0.9)),
        ]),
        point(&[("ms", Value::Number(350.0))]),
    ];
    let rows = run(
        &SweepBase {
            road: None,
            t_end: None,
            ..base.clone()
        },
        &points,
        &[Metric::F],
        None,
    );
    for i in 1..4 {
        assert_ne!(rows[0].values[0], rows[i].values[0], "point {i}");
    }
    assert_ne!(rows[1].values[0], rows[2].values[0]);
}

#[test]
fn a_failed_point_is_a_nan_row_and_a_bad_point_is_refused() {
    let base = SweepBase {
        config: SimulationConfig {
            system: SystemKind::Active,
            solver: SolverOptions::default().max_steps(20),
            ..Default::default()
        },
        law: Default::default(),
        road: None,
        t_end: None,
        half_car: None,
        model: None,
        lanes: Default::default(),
    };
    let rows = run(
        &base,
        &grid(&[numbers("bs", &[100.0])]).unwrap(),
        &[Metric::F, Metric::AW],
        None,
    );
    assert!(rows[0].values.iter().all(|v| v.is_nan()));
    assert!(
        rows[0].failure.as_deref().unwrap().contains("steps"),
        "{:?}",
        rows[0].failure
    );
    for (axis, needle) in [
        (numbers("mass", &[1.0]), "mass"),
        (numbers("blend", &[0.5]), "blend"),
        (numbers("ms", &[-1.0]), "ms"),
        (numbers("class", &[3.0]), "class"),
    ] {
        let err = sweep(
            &base,
            &grid(&[axis]).unwrap(),
            &[Metric::F],
            None,
            &mut |_| Ok(()),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains(needle), "{err}");
    }
}

#[test]
fn a_csh1_axis_moves_the_default_damper_range_with_it() {
    let choice =
        qvm_core::model::laws::choose(SystemKind::SemiActive, Some("add"), &[], None, None)
            .unwrap();
    let config = SimulationConfig {
        system: SystemKind::SemiActive,
        law: choice.law,
        damper: choice.damper,
        ..Default::default()
    };
    let base = SweepBase {
        config: config.clone(),
        law: qvm_core::sweep::GivenLaw {
            law: Some("add".into()),
            ..Default::default()
        },
        road: None,
        t_end: None,
        half_car: None,
        model: None,
        lanes: Default::default(),
    };
    let points = grid(&[numbers("csh1", &[1000.0])]).unwrap();
    let f = run(&base, &points, &[Metric::F], Some(1))[0].values[0];
    // The variable damper replaces the passive one, so csh1 acts through the range alone:
    // the point is the run with 500-2000 given, not with Table 1's 1741-6964.
    let with = |c_min: f64, c_max: f64| {
        qvm_core::objective(&SimulationConfig {
            damper: qvm_core::model::DamperSetting::given(Some(c_min), Some(c_max)).unwrap(),
            ..config.clone()
        })
        .unwrap()
        .objective
    };
    assert_eq!(f, with(500.0, 2000.0));
    assert!((f - with(1741.0, 6964.0)).abs() > 0.1);
}

#[test]
fn any_road_kinds_parameters_sweep_and_each_point_is_the_lone_run() {
    use qvm_core::road::{DOUBLE_BUMP, RAMP_KIND};
    let system = SystemKind::Active;
    let on = |kind: &'static qvm_core::road::RoadKind| SweepBase {
        config: SimulationConfig {
            system,
            road: kind.road(&[], &Default::default()).unwrap(),
            ..Default::default()
        },
        law: Default::default(),
        road: Some(SweptRoad {
            kind,
            values: kind.values(&[], None).unwrap(),
        }),
        t_end: None,
        half_car: None,
        model: None,
        lanes: Default::default(),
    };
    let alone = |kind: &'static qvm_core::road::RoadKind, given: &[(&str, f64)]| {
        let road = kind.road(given, &Default::default()).unwrap();
        let cfg = SimulationConfig {
            system,
            t_end: SimulationConfig::end_time(&road, None),
            road,
            ..Default::default()
        };
        qvm_core::objective(&cfg).unwrap().objective
    };
    let heights = [0.05, 0.1, 0.15];
    let rows = run(
        &on(&DOUBLE_BUMP),
        &grid(&[numbers("height2", &heights)]).unwrap(),
        &[Metric::F],
        Some(1),
    );
    for (row, h) in rows.iter().zip(heights) {
        assert_eq!(
            row.values[0],
            alone(&DOUBLE_BUMP, &[("height2", h)]),
            "height2 {h}"
        );
    }
    let rows = run(
        &on(&RAMP_KIND),
        &grid(&[numbers("ramp_height", &[0.02, 0.08])]).unwrap(),
        &[Metric::F],
        Some(1),
    );
    assert_eq!(
        rows[1].values[0],
        alone(&RAMP_KIND, &[("ramp_height", 0.08)])
    );
    assert!(rows[0].values[0] < rows[1].values[0]);
    // A parameter the run's road does not have is refused, naming it.
    let e = qvm_core::sweep::check(
        &on(&DOUBLE_BUMP),
        &grid(&[numbers("speed", &[10.0])]).unwrap(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("speed") && e.contains("not to double-bump"),
        "{e}"
    );
}

/// A half car of dynamic index 1 with its seat over the front axle: its sweep's rows are its
/// two quarter cars' (the front's comfort at the seat, each corner's metrics its axle's, the
/// objective their mean), point by point, for gains and a vehicle key of both axles.
#[test]
fn a_half_car_sweep_is_its_quarter_cars_at_dynamic_index_one() {
    use qvm_core::half_car::Axle;
    let (half, frame) = decoupled_half_sweep(SystemKind::SemiActive, Some(1.0));
    let points = grid(&[
        numbers("bs", &[300.0, 2500.0]),
        numbers("ks1", &[15302.0, 20000.0]),
    ])
    .unwrap();
    let metrics = [
        Metric::F,
        Metric::AW,
        Metric::MaxTravel,
        Metric::TireLoadRatio,
        Metric::PeakBodyAcceleration,
        Metric::DeviceEnergy,
    ];
    assert_eq!(
        half.columns(&metrics),
        [
            "f",
            "a_w",
            "front_max_travel",
            "rear_max_travel",
            "front_tire_load_ratio",
            "rear_tire_load_ratio",
            "front_peak_body_acceleration",
            "rear_peak_body_acceleration",
            "front_device_energy",
            "rear_device_energy"
        ]
    );
    let rows = run(&half, &points, &metrics, Some(2));
    let per_axle: Vec<Vec<SweepRow>> = Axle::BOTH
        .iter()
        .map(|&axle| {
            let quarter = axle_sweep(&frame, axle, SystemKind::SemiActive);
            run(&quarter, &points, &metrics, Some(2))
        })
        .collect();
    let close = |x: f64, y: f64, what: &str| {
        assert!(
            (x - y).abs() <= 1e-6 * y.abs().max(1e-9),
            "{what}: {x} against {y}"
        );
    };
    for (k, row) in rows.iter().enumerate() {
        assert!(row.failure.is_none());
        let (front, rear) = (&per_axle[0][k].values, &per_axle[1][k].values);
        close(row.values[0], 0.5 * (front[0] + rear[0]), "f");
        close(
            row.values[1],
            front[1],
            "a_w at the seat over the front axle",
        );
        for (i, name) in [
            "max_travel",
            "tire_load_ratio",
            "peak_body_acceleration",
            "device_energy",
        ]
        .iter()
        .enumerate()
        {
            close(
                row.values[2 + 2 * i],
                front[2 + i],
                &format!("front_{name}, point {k}"),
            );
            close(
                row.values[3 + 2 * i],
                rear[2 + i],
                &format!("rear_{name}, point {k}"),
            );
        }
    }
    // The half car's body keys are refused on a quarter car, and ms on a half car.
    let quarter = SweepBase {
        half_car: None,
        model: None,
        lanes: Default::default(),
        ..half.clone()
    };
    let mut none = |_: &[SweepRow]| Ok(());
    let e = sweep(
        &quarter,
        &grid(&[numbers("mass", &[500.0])]).unwrap(),
        &[Metric::F],
        Some(1),
        &mut none,
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("sweep it on a model with a body"),
        "{e}"
    );
    let e = sweep(
        &half,
        &grid(&[numbers("ms", &[300.0])]).unwrap(),
        &[Metric::AW],
        Some(1),
        &mut none,
    )
    .unwrap_err();
    assert!(e.to_string().contains("ms"), "{e}");
    // A seat is refused where no comfort metric reads it.
    let e = sweep(
        &half,
        &grid(&[numbers("bs", &[300.0])]).unwrap(),
        &[Metric::F, Metric::MaxTravel],
        Some(1),
        &mut none,
    )
    .unwrap_err();
    assert_eq!(e.field(), "seat", "{e}");
}

/// One axle's parameters sweep on their own: on a half car of dynamic index 1, sweeping the
/// front's `b_s` and `k_s1` moves the front corner as its quarter car and leaves the rear's
/// metrics where they were; a quarter car refuses them.
#[test]
fn a_half_car_sweeps_one_axle_at_a_time() {
    use qvm_core::half_car::Axle;
    let (half, frame) = decoupled_half_sweep(SystemKind::Active, None);
    let points = grid(&[
        numbers("front_bs", &[300.0, 3000.0]),
        numbers("front_ks1", &[15302.0, 25000.0]),
    ])
    .unwrap();
    let metrics = [Metric::MaxTravel, Metric::DeviceEnergy];
    let rows = run(&half, &points, &metrics, Some(2));
    let rear_quarter = axle_sweep(&frame, Axle::Rear, SystemKind::Active);
    let rear_alone = &run(
        &rear_quarter,
        &grid(&[numbers("bs", &[841.0])]).unwrap(),
        &metrics,
        Some(1),
    )[0];
    let front_quarter = axle_sweep(&frame, Axle::Front, SystemKind::Active);
    let front_points = grid(&[
        numbers("bs", &[300.0, 3000.0]),
        numbers("ks1", &[15302.0, 25000.0]),
    ])
    .unwrap();
    let front_alone = run(&front_quarter, &front_points, &metrics, Some(2));
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-6 * y.abs();
    for (k, row) in rows.iter().enumerate() {
        // Columns: front_max_travel, rear_max_travel, front_device_energy, rear_device_energy.
        assert!(
            close(row.values[0], front_alone[k].values[0]),
            "point {k}: {row:?}"
        );
        assert!(
            close(row.values[2], front_alone[k].values[1]),
            "point {k}: {row:?}"
        );
        assert!(
            close(row.values[1], rear_alone.values[0]),
            "point {k}: {row:?}"
        );
        assert!(
            close(row.values[3], rear_alone.values[1]),
            "point {k}: {row:?}"
        );
    }
    let mut none = |_: &[SweepRow]| Ok(());
    let quarter = SweepBase {
        half_car: None,
        model: None,
        lanes: Default::default(),
        ..half.clone()
    };
    let e = sweep(
        &quarter,
        &grid(&[numbers("rear_bs", &[1.0])]).unwrap(),
        &[Metric::F],
        Some(1),
        &mut none,
    )
    .unwrap_err();
    assert!(e.to_string().contains("rear axle's bs"), "{e}");
    let e = sweep(
        &half,
        &grid(&[numbers("front_blend", &[0.5])]).unwrap(),
        &[Metric::F],
        Some(1),
        &mut none,
    )
    .unwrap_err();
    assert!(e.to_string().contains("has no blend"), "{e}");
}

/// A sweep on a half car of dynamic index 1 (its centre of mass off the middle, Table 1's
/// axles) at tight tolerances, on `system`, with the seat at `seat`; and that half car's run.
fn decoupled_half_sweep(
    system: SystemKind,
    seat: Option<f64>,
) -> (SweepBase, qvm_core::half_car::HalfCarConfig) {
    use qvm_core::half_car::{HalfCarConfig, HalfCarVehicle};
    use qvm_core::sweep::HalfCarFrame;
    let (m, a, b) = (600.0, 1.0, 1.5);
    let vehicle = HalfCarVehicle {
        mass: m,
        pitch_inertia: m * a * b,
        a,
        b,
        ..Default::default()
    };
    let solver = SolverOptions::default().rtol(1e-10).atol(1e-12);
    let config = SimulationConfig {
        system,
        dt_out: 2e-3,
        solver,
        ..Default::default()
    };
    let frame = HalfCarConfig {
        vehicle,
        solver,
        dt_out: config.dt_out,
        ..Default::default()
    };
    let base = SweepBase {
        config,
        law: Default::default(),
        road: None,
        t_end: None,
        half_car: Some(HalfCarFrame {
            vehicle,
            speed: None,
            seat,
        }),
        model: None,
        lanes: Default::default(),
    };
    (base, frame)
}

/// The quarter-car sweep of `axle` of `frame` on `system`, over the half car's horizon.
fn axle_sweep(
    frame: &qvm_core::half_car::HalfCarConfig,
    axle: qvm_core::half_car::Axle,
    system: SystemKind,
) -> SweepBase {
    SweepBase {
        config: SimulationConfig {
            system,
            ..frame.axle_config(axle).unwrap()
        },
        law: Default::default(),
        road: None,
        t_end: Some(frame.end().unwrap()),
        half_car: None,
        model: None,
        lanes: Default::default(),
    }
}

/// The full car's frame: its points go through the registry's builder.
fn full_car_base(system: SystemKind, track: qvm_core::full_car::Track) -> SweepBase {
    SweepBase {
        config: SimulationConfig {
            system,
            ..Default::default()
        },
        law: Default::default(),
        road: None,
        t_end: None,
        half_car: None,
        model: Some(qvm_core::sweep::ModelFrame {
            track: Some(track),
            seat_y: Some(0.3),
            ..qvm_core::sweep::ModelFrame::of(
                qvm_core::vehicle_model::model_named("full-car").unwrap(),
            )
        }),
        lanes: Default::default(),
    }
}

#[test]
fn a_full_car_sweep_is_its_models_own_run_at_every_point() {
    use qvm_core::full_car::{simulate_full_car, Corner, FullCarConfig, FullCarVehicle, Track};
    use qvm_core::half_car::AxleSetup;
    let base = full_car_base(SystemKind::Passive, Track::Left);
    let metrics = [
        Metric::F,
        Metric::AW,
        Metric::MaxTravel,
        Metric::ContactLossTime,
    ];
    assert_eq!(
        base.columns(&metrics),
        [
            "f",
            "a_w",
            "front_left_max_travel",
            "front_right_max_travel",
            "rear_left_max_travel",
            "rear_right_max_travel",
            "front_left_contact_loss_time",
            "front_right_contact_loss_time",
            "rear_left_contact_loss_time",
            "rear_right_contact_loss_time",
        ]
    );
    let bars = [0.0, 30000.0];
    let points = grid(&[
        numbers("arb_front", &bars),
        numbers("ks1", &[15302.0, 20000.0]),
    ])
    .unwrap();
    // The model's own run of a point: its bar and every corner's ks1.
    let own_run = |bar: f64, ks1: f64| {
        let mut vehicle = FullCarVehicle::terrain();
        vehicle.arb_front = bar;
        for c in &mut vehicle.corners {
            c.ks1 = ks1;
        }
        simulate_full_car(&FullCarConfig {
            vehicle,
            corners: std::array::from_fn(|_| AxleSetup::default().for_system(SystemKind::Passive)),
            track: Track::Left,
            seat: [0.0, 0.3],
            ..Default::default()
        })
        .unwrap()
    };
    let rows = run(&base, &points, &metrics, Some(2));
    for (k, row) in rows.iter().enumerate() {
        assert!(row.failure.is_none(), "{:?}", row.failure);
        let own = own_run(bars[k / 2], [15302.0, 20000.0][k % 2]);
        let s = &own.summary;
        assert_eq!(row.values[0], s.objective, "point {k}");
        let seat = qvm_core::full_car::full_car_seat_comfort(&own.samples).unwrap();
        assert_eq!(row.values[1], seat.vertical.a_w, "point {k}");
        for c in Corner::ALL {
            assert_eq!(row.values[2 + c.index()], s.corners[c.index()].peak_travel);
            assert_eq!(
                row.values[6 + c.index()],
                s.corners[c.index()].contact_loss.total_time
            );
        }
    }
    // The bar changes the twist test's run.
    assert_ne!(rows[0].values[2..6], rows[2].values[2..6]);
    // The other metrics, at one point: each corner's from its run's samples and summary.
    let more = [
        Metric::Vdv,
        Metric::TireLoadRatio,
        Metric::PeakBodyAcceleration,
        Metric::DeviceEnergy,
        Metric::Nfev,
    ];
    let row = &run(&base, &points[3..], &more, Some(1))[0];
    let own = own_run(bars[1], 20000.0);
    let seat = qvm_core::full_car::full_car_seat_comfort(&own.samples).unwrap();
    assert_eq!(row.values[0], seat.vertical.vdv);
    for c in Corner::ALL {
        let i = c.index();
        let tire: Vec<f64> = own
            .samples
            .iter()
            .map(|s| s.corners[i].tire_force)
            .collect();
        let rms = (tire.iter().map(|f| f * f).sum::<f64>() / tire.len() as f64).sqrt();
        let energy = own.summary.corners[i].device.energy;
        let ratio = row.values[1 + i];
        let static_load = FullCarVehicle::terrain().corner(c).static_tire_load();
        assert!(
            (ratio - rms / static_load).abs() <= 1e-3 * ratio,
            "{c:?}: {ratio}"
        );
        let peak = own
            .samples
            .iter()
            .map(|s| s.corners[i].body_acceleration.abs())
            .fold(0.0, f64::max);
        assert_eq!(row.values[5 + i], peak, "{c:?}");
        // The device's work: what it put in less what it took out, its energy to rounding.
        assert!(
            (row.values[9 + i] - energy).abs() <= 1e-9 * energy.abs(),
            "{c:?}"
        );
    }
    assert_eq!(row.values[13], own.summary.stats.nfev as f64);
    // The objective alone takes the model's own objective (and a seat, which only comfort
    // reads, is refused with it).
    let mut bare = base.clone();
    bare.model.as_mut().unwrap().seat_y = None;
    let f = run(&bare, &points[..1], &[Metric::F], Some(1));
    assert_eq!(f[0].values[0], rows[0].values[0]);
}

#[test]
fn a_full_car_sweep_refuses_what_does_not_apply() {
    let base = full_car_base(SystemKind::Active, qvm_core::full_car::Track::Both);
    let bad = |points: Vec<Vec<(String, Value)>>| {
        qvm_core::sweep::check(&base, &points)
            .unwrap_err()
            .to_string()
    };
    // One axle's law parameter applies to a controlled corner only.
    let passive = full_car_base(SystemKind::Passive, qvm_core::full_car::Track::Both);
    let e = qvm_core::sweep::check(&passive, &[vec![("front_bs".into(), Value::Number(900.0))]])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("front_bs") && e.contains("applies to no corner"),
        "{e}"
    );
    let e = bad(vec![vec![("arb_front_play".into(), Value::Number(0.01))]]);
    assert!(
        e.contains("arb_front_play") && e.contains("set arb_front"),
        "{e}"
    );
    // On the quarter car, a body's key is refused naming the models that have one.
    let quarter = SweepBase {
        model: None,
        lanes: Default::default(),
        ..base.clone()
    };
    let e = qvm_core::sweep::check(
        &quarter,
        &[vec![("roll_inertia".into(), Value::Number(400.0))]],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("roll_inertia") && e.contains("full-car"), "{e}");
}

/// One axle's law parameter in a full-car sweep reaches both corners of that axle and no
/// other: equal axles are the run-wide parameter bit for bit, and each corner's actuator force
/// is the skyhook of its own axle's gain at every sample.
#[test]
fn a_full_car_sweep_takes_one_axles_law_parameter() {
    let base = full_car_base(SystemKind::Active, qvm_core::full_car::Track::Both);
    let mut bare = base.clone();
    bare.model.as_mut().unwrap().seat_y = None;
    let axles = grid(&[
        numbers("front_bs", &[300.0, 3000.0]),
        numbers("rear_bs", &[300.0, 3000.0]),
    ])
    .unwrap();
    let rows = run(&bare, &axles, &[Metric::F], Some(1));
    let both = grid(&[numbers("bs", &[300.0, 3000.0])]).unwrap();
    let same = run(&bare, &both, &[Metric::F], Some(1));
    assert_eq!(rows[0].values[0].to_bits(), same[0].values[0].to_bits());
    assert_eq!(rows[3].values[0].to_bits(), same[1].values[0].to_bits());
    assert_ne!(
        rows[1].values[0], rows[2].values[0],
        "the axles' gains are not interchangeable"
    );
    // Each corner's force, through the door with the same settings.
    let info = qvm_core::vehicle_model::model_named("full-car").unwrap();
    for (params, front, rear) in [
        (
            vec![("front.bs", 300.0), ("rear.bs", 3000.0)],
            300.0,
            3000.0,
        ),
        (vec![("bs", 1200.0), ("rear_left.bs", 50.0)], 1200.0, 50.0),
    ] {
        let spec = qvm_core::vehicle_model::ModelSpec {
            system: SystemKind::Active,
            params: &params,
            ..Default::default()
        };
        let model = (info.build)(&spec).unwrap();
        let columns = model.columns();
        let at = |name: &str| columns.iter().position(|c| c == name).unwrap();
        let mut checked = 0;
        model
            .stream(
                &mut |row| {
                    for (corner, bs) in [
                        ("front_left", front),
                        ("front_right", front),
                        ("rear_left", rear),
                        (
                            "rear_right",
                            if params[0].0 == "bs" { 1200.0 } else { rear },
                        ),
                    ] {
                        let v = |s: &str| row[at(&format!("{corner}_{s}"))];
                        let want = -bs * v("body_velocity_m_s") + 2512.0 * v("wheel_velocity_m_s");
                        assert_eq!(v("device_force_N"), want, "{corner} at {}", row[0]);
                    }
                    checked += 1;
                    true
                },
                false,
            )
            .unwrap();
        assert!(checked > 1000);
    }
}
