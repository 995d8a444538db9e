//! The half car: decoupling into two quarter cars, wheelbase filtering, energy, dissipativity
//! and sliding on either axle, the linearisation.

use qvm_core::half_car::{
    half_car_linearisation, simulate_half_car, AxleSetup, HalfCarConfig, HalfCarRun, HalfCarVehicle,
};
use qvm_core::model::laws::{law_named, LawSpec};
use qvm_core::road::{RoadInput, Sine};
use qvm_core::{simulate, DeviceState, SimulationConfig, SolverOptions, SystemKind, Vehicle};

fn tight() -> SolverOptions {
    SolverOptions::default().rtol(1e-10).atol(1e-12)
}

fn axle(system: SystemKind, law: Option<&str>) -> AxleSetup {
    AxleSetup {
        system,
        law: law.map_or_else(LawSpec::default, |n| {
            LawSpec::with_defaults(law_named(n).unwrap())
        }),
        ..Default::default()
    }
}

/// A vehicle of dynamic index 1 with the centre of mass off the middle and identical axles.
pub(crate) fn decoupled() -> HalfCarVehicle {
    let (m, a, b) = (600.0, 1.0, 1.5);
    HalfCarVehicle {
        mass: m,
        pitch_inertia: m * a * b,
        a,
        b,
        front: Vehicle::paper(),
        rear: Vehicle::paper(),
    }
}

fn sine_road() -> RoadInput {
    RoadInput::Sine(Sine::new(0.03, 2.0 * std::f64::consts::PI * 1.7, 0.0).unwrap())
}

/// With `I_y = m a b` each axle is a quarter car with body mass `m b / L` (front) or
/// `m a / L` (rear) on its own road: the half car's corners equal two quarter-car runs.
#[test]
fn dynamic_index_one_splits_into_two_quarter_cars() {
    let cases = [
        (RoadInput::double_bump(), None, SystemKind::Passive, None),
        (RoadInput::double_bump(), None, SystemKind::SemiActive, None),
        (
            RoadInput::double_bump(),
            None,
            SystemKind::SemiActive,
            Some("add"),
        ),
        (sine_road(), Some(8.0), SystemKind::Passive, None),
        (sine_road(), Some(8.0), SystemKind::SemiActive, None),
    ];
    for (road, speed, system, law) in cases {
        let cfg = HalfCarConfig {
            vehicle: decoupled(),
            front: axle(system, law),
            rear: axle(system, law),
            road: road.clone(),
            speed,
            t_end: Some(3.0),
            solver: tight(),
            ..Default::default()
        };
        let run = simulate_half_car(&cfg).unwrap();
        assert!(run.summary.status.is_success());
        let v = cfg.vehicle;
        let rear_road = road.behind(v.wheelbase(), speed).unwrap();
        for (i, (ms, road)) in [
            (v.mass * v.b / v.wheelbase(), road.clone()),
            (v.mass * v.a / v.wheelbase(), rear_road),
        ]
        .into_iter()
        .enumerate()
        {
            let q = SimulationConfig {
                system,
                vehicle: Vehicle {
                    ms,
                    ..Vehicle::paper()
                },
                road,
                t_end: 3.0,
                solver: tight(),
                law: cfg.front.law.clone(),
                ..Default::default()
            };
            let quarter = simulate(&q).unwrap();
            assert_eq!(quarter.samples.len(), run.samples.len());
            let scale = quarter
                .samples
                .iter()
                .map(|s| s.body_displacement.abs())
                .fold(0.0, f64::max);
            let mut worst = 0.0f64;
            for (h, s) in run.samples.iter().zip(&quarter.samples) {
                worst = worst
                    .max((h.axles[i].body_displacement - s.body_displacement).abs())
                    .max((h.axles[i].wheel_displacement - s.wheel_displacement).abs());
            }
            assert!(
                worst < 1e-6 * scale,
                "{system:?} {law:?} axle {i} on {road:?}: worst {worst:e} of {scale:e}",
                road = speed
            );
            assert_eq!(
                run.summary.axles[i].slides, quarter.summary.slides,
                "{system:?} {law:?} axle {i}"
            );
        }
    }
}

fn symmetric(system: SystemKind, wavelength: f64) -> HalfCarRun {
    let v = HalfCarVehicle::default();
    let speed = 10.0;
    let omega = 2.0 * std::f64::consts::PI * speed / wavelength;
    simulate_half_car(&HalfCarConfig {
        front: axle(system, None),
        rear: axle(system, None),
        road: RoadInput::Sine(Sine::new(0.02, omega, 0.0).unwrap()),
        speed: Some(speed),
        t_end: Some(2.0),
        vehicle: v,
        ..Default::default()
    })
    .unwrap()
}

/// A road whose wavelength is the wheelbase lifts both axles together: no pitch. One of twice
/// the wheelbase lifts one as it lowers the other: on the linear car, no bounce.
#[test]
fn wheelbase_filtering() {
    let l = HalfCarVehicle::default().wheelbase();
    let peak = |run: &HalfCarRun, f: fn(&qvm_core::half_car::HalfCarSample) -> f64| {
        run.samples.iter().map(|s| f(s).abs()).fold(0.0, f64::max)
    };
    for system in [SystemKind::Passive, SystemKind::PassiveLinear] {
        let in_phase = symmetric(system, l);
        assert!(peak(&in_phase, |s| s.bounce[0]) > 1e-3);
        assert!(peak(&in_phase, |s| s.pitch[0]) < 1e-12, "{system:?}");
    }
    let anti = symmetric(SystemKind::PassiveLinear, 2.0 * l);
    assert!(peak(&anti, |s| s.pitch[0]) > 1e-3);
    assert!(peak(&anti, |s| s.bounce[0]) < 1e-9 * peak(&anti, |s| s.pitch[0]));
}

/// The passive linear half car on a flat road after the bumps only loses energy.
#[test]
fn passive_energy_never_grows_on_a_flat_road() {
    let cfg = HalfCarConfig {
        front: axle(SystemKind::PassiveLinear, None),
        rear: axle(SystemKind::PassiveLinear, None),
        t_end: Some(4.0),
        solver: tight(),
        ..Default::default()
    };
    let run = simulate_half_car(&cfg).unwrap();
    let v = cfg.vehicle;
    let energy = |s: &qvm_core::half_car::HalfCarSample| {
        let mut e = 0.5 * v.mass * s.bounce[1].powi(2) + 0.5 * v.pitch_inertia * s.pitch[1].powi(2);
        for (a, q) in s.axles.iter().zip([v.front, v.rear]) {
            e += 0.5 * q.mu * a.wheel_velocity.powi(2)
                + 0.5 * q.ks * a.suspension_travel.powi(2)
                + 0.5 * q.kt * a.tire_deflection.powi(2);
        }
        e
    };
    // The rear wheel leaves bump 2 at 2.5 + 2.4 / (10 / 3.6) = 3.364 s.
    let after: Vec<f64> = run
        .samples
        .iter()
        .filter(|s| s.t > 3.37)
        .map(energy)
        .collect();
    assert!(after[0] > 1.0);
    for w in after.windows(2) {
        assert!(w[1] <= w[0] * (1.0 + 1e-9), "{} then {}", w[0], w[1]);
    }
    assert!(after[after.len() - 1] < 0.5 * after[0]);
}

/// Semi-active on both axles: each device only dissipates; the paper's device and ADD slide on
/// both axles, and ADD's axles switch while the other slides.
#[test]
fn semi_active_axles_dissipate_and_slide_while_the_other_switches() {
    for law in [None, Some("add"), Some("skyhook-on-off"), Some("sh-add")] {
        let cfg = HalfCarConfig {
            front: axle(SystemKind::SemiActive, law),
            rear: axle(SystemKind::SemiActive, law),
            ..Default::default()
        };
        let run = simulate_half_car(&cfg).unwrap();
        assert!(run.summary.status.is_success(), "{law:?}");
        for s in &run.samples {
            for (i, a) in s.axles.iter().enumerate() {
                let v = a.body_velocity - a.wheel_velocity;
                assert!(
                    a.device_force * v <= 1e-9,
                    "{law:?} axle {i} at {}: D v = {}",
                    s.t,
                    a.device_force * v
                );
            }
        }
        for i in 0..2 {
            let slides = law.is_none() || law == Some("add");
            assert!(
                !slides || run.summary.axles[i].slides >= 1,
                "{law:?} axle {i}"
            );
            assert!(run.summary.axles[i].switches >= 4, "{law:?} axle {i}");
            assert!(run.summary.axles[i].device.injected < 1e-9);
        }
        // A switch of one axle while the other slides.
        let mut modes = run.start;
        let mut found = false;
        for (_, next) in &run.transitions {
            for i in 0..2 {
                let j = 1 - i;
                if modes[i].device == DeviceState::Sliding
                    && next[i].device == DeviceState::Sliding
                    && modes[j].device != next[j].device
                {
                    found = true;
                }
            }
            modes = *next;
        }
        assert!(
            found || law != Some("add"),
            "{law:?}: no switch on one axle during the other's slide"
        );
    }
}

/// While the paper's device slides on an axle, that axle's relative velocity stays zero, with
/// the axles coupled (dynamic index 0.8).
#[test]
fn a_sliding_axle_stays_locked_on_a_coupled_body() {
    let cfg = HalfCarConfig {
        front: axle(SystemKind::SemiActive, None),
        rear: axle(SystemKind::SemiActive, None),
        ..Default::default()
    };
    let run = simulate_half_car(&cfg).unwrap();
    let mut modes = run.start;
    let mut next = run.transitions.iter().peekable();
    let mut checked = 0;
    for s in &run.samples {
        while next.peek().is_some_and(|(t, _)| *t <= s.t) {
            modes = next.next().unwrap().1;
        }
        for (i, (mode, a)) in modes.iter().zip(&s.axles).enumerate() {
            if mode.device == DeviceState::Sliding {
                let v = a.body_velocity - a.wheel_velocity;
                assert!(v.abs() < 1e-6, "axle {i} at {}: v = {v}", s.t);
                checked += 1;
            }
        }
    }
    assert!(checked > 10);
}

#[test]
fn linearisation_of_the_decoupled_car_is_two_quarter_cars() {
    let linear = axle(SystemKind::PassiveLinear, None);
    let cfg = HalfCarConfig {
        vehicle: decoupled(),
        front: linear.clone(),
        rear: linear,
        ..Default::default()
    };
    let (a, b) = half_car_linearisation(&cfg).unwrap();
    let v = cfg.vehicle;
    let ms_f = v.mass * v.b / v.wheelbase();
    // The front corner's body acceleration row: a row 4 + a row 5.
    let body_f = a.row(4) + a.row(5) * v.a;
    let q = Vehicle {
        ms: ms_f,
        ..Vehicle::paper()
    };
    assert!((body_f[0] - (-q.ks / ms_f)).abs() < 1e-9);
    assert!((body_f[1] - (-q.ks * v.a / ms_f)).abs() < 1e-9);
    assert!((body_f[2] - q.ks / ms_f).abs() < 1e-9);
    assert!(
        body_f[3].abs() < 1e-9,
        "the rear wheel does not move the front corner"
    );
    assert_eq!(b[(6, 1)], 0.0);
}

#[test]
fn bad_inputs_are_named() {
    let err = |cfg: HalfCarConfig| simulate_half_car(&cfg).unwrap_err().to_string();
    // An output grid too large to keep is refused before anything is allocated.
    assert!(err(HalfCarConfig {
        t_end: Some(0.05),
        dt_out: 1e-12,
        ..Default::default()
    })
    .contains("dt_out"));
    assert!(err(HalfCarConfig {
        seat: -1.5,
        ..Default::default()
    })
    .contains("seat"));
    let mut v = HalfCarVehicle::default();
    v.front.ks1 = -1.0;
    assert!(err(HalfCarConfig {
        vehicle: v,
        ..Default::default()
    })
    .contains("front.ks1"));
    assert!(err(HalfCarConfig {
        road: sine_road(),
        ..Default::default()
    })
    .contains("speed"));
    let mut lagged = axle(SystemKind::Active, None);
    lagged.actuator.lag = 0.01;
    assert!(err(HalfCarConfig {
        rear: lagged,
        ..Default::default()
    })
    .contains("rear.lag"));
    let mut v = HalfCarVehicle::default();
    assert!(v
        .set_axle(qvm_core::half_car::Axle::Front, "ms", 100.0)
        .unwrap_err()
        .to_string()
        .contains("front.ms"));
}

/// Each wheel's contact loss and flights: over a bump at 8 m/s both wheels leave the road, the
/// rear a wheelbase over the speed after the front.
#[test]
fn each_wheel_reports_its_own_contact_loss_and_flights() {
    use qvm_core::road::{BumpSequence, CosineBump};
    use qvm_core::TireContact;
    let bump = CosineBump::from_length(0.1, 0.3, 1.0, 8.0).unwrap();
    let road = RoadInput::Bumps(BumpSequence::new(vec![bump]).unwrap());
    let delay = HalfCarVehicle::default().wheelbase() / 8.0;
    for contact in [TireContact::Bilateral, TireContact::Unilateral] {
        let cfg = HalfCarConfig {
            road: road.clone(),
            t_end: Some(2.0),
            tire_contact: contact,
            ..Default::default()
        };
        let run = simulate_half_car(&cfg).unwrap();
        assert!(run.summary.status.is_success());
        let [front, rear] = &run.summary.axles;
        let firsts = match contact {
            TireContact::Bilateral => {
                assert_eq!(
                    (front.contact_loss.episodes, rear.contact_loss.episodes),
                    (1, 1)
                );
                assert_eq!((front.airborne.episodes, rear.airborne.episodes), (0, 0));
                // The contact force changes sign across each located instant.
                for (i, loss) in [front, rear].iter().map(|a| a.contact_loss).enumerate() {
                    let t = loss.first_time.unwrap();
                    let k = (t / cfg.dt_out).floor() as usize;
                    let (before, after) = (&run.samples[k].axles[i], &run.samples[k + 1].axles[i]);
                    assert!(
                        before.contact_force > 0.0 && after.contact_force < 0.0,
                        "axle {i}"
                    );
                    assert!(loss.total_time > 0.0 && loss.total_time < 0.5);
                }
                [front.contact_loss.first_time, rear.contact_loss.first_time]
            }
            TireContact::Unilateral => {
                assert_eq!((front.airborne.episodes, rear.airborne.episodes), (1, 1));
                assert_eq!(
                    (front.contact_loss.episodes, rear.contact_loss.episodes),
                    (0, 0)
                );
                [front.airborne.first_time, rear.airborne.first_time]
            }
        };
        let lag = firsts[1].unwrap() - firsts[0].unwrap();
        assert!(
            (lag - delay).abs() < 0.02 * delay,
            "{contact:?}: {lag} against {delay}"
        );
    }
}

/// The half car's objective is the mean of its axles' Eq. 24: on a decoupled car it is the
/// mean of the two quarter cars' objectives over its window.
#[test]
fn objective_of_a_decoupled_car_is_the_mean_of_its_quarter_cars() {
    use qvm_core::half_car::half_car_objective;
    use qvm_core::objective;
    let cfg = HalfCarConfig {
        vehicle: decoupled(),
        front: axle(SystemKind::Active, None),
        rear: axle(SystemKind::Active, None),
        solver: tight(),
        ..Default::default()
    };
    let (f, status) = half_car_objective(&cfg).unwrap();
    assert!(status.is_success());
    let v = cfg.vehicle;
    let quarter = |ms: f64, road: RoadInput| {
        objective(&SimulationConfig {
            system: SystemKind::Active,
            vehicle: Vehicle {
                ms,
                ..Vehicle::paper()
            },
            road,
            t_end: cfg.end().unwrap(),
            solver: tight(),
            ..Default::default()
        })
        .unwrap()
        .objective
    };
    let road = RoadInput::double_bump();
    let f_front = quarter(v.mass * v.b / v.wheelbase(), road.clone());
    let f_rear = quarter(
        v.mass * v.a / v.wheelbase(),
        road.behind(v.wheelbase(), None).unwrap(),
    );
    let mean = 0.5 * (f_front + f_rear);
    assert!((f - mean).abs() < 1e-7 * mean, "{f} against {mean}");
}

/// Tuning both axles' gains from a start improves on it, inside the box, and the tuned values
/// are the run's.
#[test]
fn tuning_both_axles_improves_on_its_start() {
    use qvm_core::half_car::half_car_objective;
    use qvm_core::optimize::HookeJeevesOptions;
    use qvm_core::vehicle_model::tune;
    let cfg = HalfCarConfig {
        front: axle(SystemKind::Active, None),
        rear: axle(SystemKind::Active, None),
        ..Default::default()
    };
    assert_eq!(
        cfg.parameter_names(),
        ["front_bs", "front_bu", "rear_bs", "rear_bu"]
    );
    let bounds = cfg.tuning_box().unwrap();
    assert_eq!(bounds.upper(), &[5000.0, 2800.0, 5000.0, 2800.0][..]);
    let start = vec![2500.0, 1400.0, 2500.0, 1400.0];
    let rows = tune(
        &cfg,
        std::slice::from_ref(&start),
        &bounds,
        &HookeJeevesOptions::default(),
        None,
    )
    .unwrap();
    let r = &rows[0].result;
    let (f_start, _) = half_car_objective(&cfg.with_values(&start)).unwrap();
    assert!(r.f < 0.95 * f_start, "{} from {f_start}", r.f);
    assert!(bounds.contains(&r.x));
    let (f_again, _) = half_car_objective(&cfg.with_values(&r.x)).unwrap();
    assert_eq!(f_again, r.f);
    assert!(tune(
        &cfg,
        &[vec![1.0, 2.0]],
        &bounds,
        &HookeJeevesOptions::default(),
        None
    )
    .unwrap_err()
    .to_string()
    .contains("front_bs, front_bu, rear_bs, rear_bu"));
}
