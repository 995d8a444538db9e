//! The full car: on one road under both tracks it is two half cars side by side (no roll); a
//! bump under one track rolls it, and its mirror rolls it back; its linearisation is the one
//! assembled independently from the masses, springs, dampers and tires.

use nalgebra::DMatrix;
use qvm_core::full_car::{
    full_car_linear_model, full_car_objective, simulate_full_car, Corner, FullCarConfig,
    FullCarVehicle, Track,
};
use qvm_core::half_car::{simulate_half_car, AxleSetup, HalfCarConfig, HalfCarVehicle};
use qvm_core::vehicle_model::{model_named, ModelSpec};
use qvm_core::{SolverOptions, SystemKind};

fn tight() -> SolverOptions {
    SolverOptions::default().rtol(1e-10).atol(1e-12)
}

fn on(system: SystemKind) -> [AxleSetup; 4] {
    std::array::from_fn(|_| AxleSetup::default().for_system(system))
}

#[test]
fn on_one_road_under_both_tracks_the_full_car_is_two_half_cars() {
    let full = FullCarVehicle::terrain();
    let half = HalfCarVehicle {
        mass: 0.5 * full.mass,
        pitch_inertia: 0.5 * full.pitch_inertia,
        a: full.a,
        b: full.b,
        front: full.corners[0],
        rear: full.corners[2],
    };
    for system in [
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
    ] {
        let f = simulate_full_car(&FullCarConfig {
            corners: on(system),
            solver: tight(),
            ..Default::default()
        })
        .unwrap();
        let h = simulate_half_car(&HalfCarConfig {
            vehicle: half,
            front: AxleSetup::default().for_system(system),
            rear: AxleSetup::default().for_system(system),
            solver: tight(),
            ..Default::default()
        })
        .unwrap();
        assert!(f.summary.status.is_success() && h.summary.status.is_success());
        assert_eq!(f.samples.len(), h.samples.len());
        let mut worst = 0.0f64;
        for (a, b) in f.samples.iter().zip(&h.samples) {
            // Both sides are the same numbers: the body does not roll at all.
            assert_eq!(a.roll, [0.0; 3], "{system} t = {}", a.t);
            assert_eq!(a.corners[0].values(), a.corners[1].values());
            for (fc, hc) in [(0, 0), (2, 1)] {
                let (x, y) = (a.corners[fc], b.axles[hc]);
                worst = worst
                    .max((x.body_displacement - y.body_displacement).abs())
                    .max((x.wheel_displacement - y.wheel_displacement).abs())
                    .max((x.tire_force - y.tire_force).abs() * 1e-5);
            }
            worst = worst.max((a.pitch[0] - b.pitch[0]).abs());
        }
        assert!(worst < 1e-8, "{system}: {worst:e}");
        assert!((f.summary.objective - h.summary.objective).abs() < 1e-7 * h.summary.objective);
    }
}

#[test]
fn variable_damper_laws_run_symmetric_and_every_sliding_corner_holds_its_body() {
    // On a variable damper the sliding laws hold their corner's body acceleration; with all
    // four corners sliding that is four conditions on three degrees of freedom, met by the
    // least forces. The runs succeed and stay exactly symmetric.
    for law in ["skyhook-on-off", "add", "sh-add"] {
        let setup = qvm_core::vehicle_model::ModelSpec {
            system: SystemKind::SemiActive,
            law: Some(law),
            ..Default::default()
        };
        let cfg = qvm_core::vehicle_model::full_car_config(&setup).unwrap();
        let run = simulate_full_car(&cfg).unwrap();
        assert!(run.summary.status.is_success(), "{law}");
        assert!(run.samples.iter().all(|s| s.roll == [0.0; 3]), "{law}");
        let c = &run.summary.corners;
        assert_eq!(c[0], c[1], "{law}");
        assert_eq!(c[2], c[3], "{law}");
        assert!(c.iter().all(|c| c.switches > 0), "{law}");
    }
}

#[test]
fn a_bump_under_one_track_rolls_the_car_and_its_mirror_rolls_it_back() {
    let run = |track| {
        simulate_full_car(&FullCarConfig {
            corners: on(SystemKind::SemiActive),
            track,
            ..Default::default()
        })
        .unwrap()
    };
    let (left, right) = (run(Track::Left), run(Track::Right));
    assert!(left.summary.status.is_success() && right.summary.status.is_success());
    // The left wheels meet the bumps, the right ones a flat road; the body rolls left up.
    let peak_roll = left
        .samples
        .iter()
        .map(|s| s.roll[0])
        .fold(f64::MIN, f64::max);
    assert!(peak_roll > 1e-3, "{peak_roll}");
    assert!(left.samples.iter().all(|s| s.corners[1].road == 0.0));
    // Mirrored: the same run with left and right exchanged and the roll negated.
    assert_eq!(left.samples.len(), right.samples.len());
    for (l, r) in left.samples.iter().zip(&right.samples) {
        let scale = 1e-9 * (1.0 + peak_roll);
        assert!((l.roll[0] + r.roll[0]).abs() < scale, "t = {}", l.t);
        assert!((l.heave[0] - r.heave[0]).abs() < 1e-9);
        assert!((l.corners[0].tire_force - r.corners[1].tire_force).abs() < 1e-4);
        assert!((l.corners[2].suspension_travel - r.corners[3].suspension_travel).abs() < 1e-9);
    }
    // The semi-active corners switch on the bumped side and on the other, through the body.
    let s = &left.summary;
    assert!(s.corners[0].switches > 0 && s.corners[1].switches > 0);
}

#[test]
fn mirror_wheels_that_pull_on_the_road_together_report_their_contact_loss() {
    // A stiff, light car on a tall double bump at both tracks: the paper's bilateral tires pull
    // (F_z < 0) at both wheels of an axle at once.
    let mut vehicle = FullCarVehicle::terrain();
    vehicle.mass = 400.0;
    vehicle.pitch_inertia = 0.8 * 400.0 * 1.2 * 1.2;
    let bumps =
        qvm_core::road::BumpSequence::new(vec![
            qvm_core::road::CosineBump::new(0.12, 0.5, 0.25).unwrap()
        ])
        .unwrap();
    let run = simulate_full_car(&FullCarConfig {
        vehicle,
        corners: on(SystemKind::Passive),
        road: qvm_core::RoadInput::Bumps(bumps),
        speed: Some(10.0),
        ..Default::default()
    })
    .unwrap();
    let sampled = |i: usize| {
        let dt = run.samples[1].t - run.samples[0].t;
        run.samples
            .iter()
            .filter(|s| s.corners[i].contact_force < 0.0)
            .count() as f64
            * dt
    };
    for i in 0..4 {
        let loss = run.summary.corners[i].contact_loss;
        assert!(
            loss.episodes > 0 && loss.total_time > 0.0,
            "corner {i}: {loss:?}"
        );
        // The interpolated time is the samples' count to within a sample interval per episode.
        let dt = run.samples[1].t - run.samples[0].t;
        assert!(
            (loss.total_time - sampled(i)).abs() <= 2.0 * dt * loss.episodes as f64,
            "{i}"
        );
    }
    assert_eq!(
        run.summary.corners[0].contact_loss,
        run.summary.corners[1].contact_loss
    );
}

#[test]
fn the_right_tracks_road_lies_the_track_offset_behind_the_lefts() {
    let run = |offset: f64| {
        simulate_full_car(&FullCarConfig {
            corners: on(SystemKind::Passive),
            track_offset: offset,
            speed: Some(5.0),
            road: qvm_core::RoadInput::Sine(
                qvm_core::road::Sine::new(0.02, 2.0 * std::f64::consts::PI, 0.0).unwrap(),
            ),
            t_end: Some(2.0),
            ..Default::default()
        })
        .unwrap()
    };
    // Side by side, the run on one road under both tracks; 1.5 m behind at 5 m/s, 0.3 s later.
    let (side, offset) = (run(0.0), run(1.5));
    assert!(side.samples.iter().all(|s| s.roll == [0.0; 3]));
    // A sine read behind is the same sine a phase later.
    let road = |t: f64| 0.02 * (2.0 * std::f64::consts::PI * t).sin();
    for s in &offset.samples {
        assert!((s.corners[0].road - road(s.t)).abs() < 1e-12, "t = {}", s.t);
        assert!(
            (s.corners[1].road - road(s.t - 0.3)).abs() < 1e-12,
            "t = {}",
            s.t
        );
        assert!(
            (s.corners[3].road - road(s.t - 0.3 - 2.4 / 5.0)).abs() < 1e-12,
            "t = {}",
            s.t
        );
    }
    assert!(offset.samples.iter().any(|s| s.roll[0].abs() > 1e-3));
    // An offset with the road under one track alone has nothing to offset.
    let e = FullCarConfig {
        track: Track::Left,
        track_offset: 1.0,
        ..Default::default()
    }
    .validated()
    .unwrap_err();
    assert!(e.to_string().contains("track_offset"), "{e}");
}

#[test]
fn the_right_track_may_have_a_road_of_its_own() {
    // Densely sampled: a bump of 0.02 m from 5 to 10 m, a dip of 0.03 m from 20 to 25 m.
    let profile = |z: f64, from: f64| {
        let x: Vec<f64> = (0..=160).map(|k| 0.25 * k as f64).collect();
        let h = x
            .iter()
            .map(|&d| {
                if (from..from + 5.0).contains(&d) {
                    0.5 * z * (1.0 - (2.0 * std::f64::consts::PI * (d - from) / 5.0).cos())
                } else {
                    0.0
                }
            })
            .collect();
        qvm_core::RoadInput::from(
            qvm_core::road::DistanceProfile::from_samples(x, h, 10.0, None).unwrap(),
        )
    };
    let cfg = FullCarConfig {
        corners: on(SystemKind::Passive),
        road: profile(0.02, 5.0),
        road_right: Some(profile(-0.03, 20.0)),
        ..Default::default()
    };
    let run = simulate_full_car(&cfg).unwrap();
    let peak = |i: usize, sign: f64| {
        run.samples
            .iter()
            .map(|s| sign * s.corners[i].road)
            .fold(f64::MIN, f64::max)
    };
    assert!((peak(0, 1.0) - 0.02).abs() < 1e-4 && (peak(1, -1.0) - 0.03).abs() < 1e-4);
    // The rear right wheel meets the right track's dip, not the left's bump.
    assert!((peak(3, -1.0) - 0.03).abs() < 1e-4 && peak(3, 1.0) < 1e-4);
    assert!(run.samples.iter().any(|s| s.roll[0].abs() > 1e-3));
    for bad in [
        FullCarConfig {
            track: Track::Left,
            ..cfg.clone()
        },
        FullCarConfig {
            track_offset: 1.0,
            ..cfg.clone()
        },
    ] {
        let e = bad.validated().unwrap_err().to_string();
        assert!(e.contains("a road of its own"), "{e}");
    }
}

#[test]
fn the_linearisation_is_the_one_assembled_from_masses_springs_dampers_and_tires() {
    let linear = AxleSetup {
        system: SystemKind::PassiveLinear,
        ..Default::default()
    };
    let mut v = FullCarVehicle::terrain();
    v.track_rear = 1.4;
    v.b = 1.3;
    v.corners[3].ks = 25000.0;
    v.arb_front = 20000.0;
    v.arb_rear = 8000.0;
    let cfg = FullCarConfig {
        vehicle: v,
        corners: std::array::from_fn(|_| linear.clone()),
        ..Default::default()
    };
    let model = full_car_linear_model(&cfg).unwrap();
    // M q'' + C q' + K q = road terms, q = [z, θ, φ, z_u1..4].
    let n = 7;
    let mut m = DMatrix::<f64>::zeros(n, n);
    let (mut c, mut k) = (DMatrix::<f64>::zeros(n, n), DMatrix::<f64>::zeros(n, n));
    m[(0, 0)] = v.mass;
    m[(1, 1)] = v.pitch_inertia;
    m[(2, 2)] = v.roll_inertia;
    let mut b = DMatrix::<f64>::zeros(n, 4);
    for corner in Corner::ALL {
        let i = corner.index();
        let q = v.corners[i];
        let (x, y) = v.position(corner);
        m[(3 + i, 3 + i)] = q.mu;
        // The suspension acts on (body at the corner) - (wheel).
        let mut d = DMatrix::<f64>::zeros(n, 1);
        d[(0, 0)] = 1.0;
        d[(1, 0)] = x;
        d[(2, 0)] = y;
        d[(3 + i, 0)] = -1.0;
        k += &d * d.transpose() * q.ks;
        c += &d * d.transpose() * q.csh;
        k[(3 + i, 3 + i)] += q.kt;
        b[(3 + i, i)] = q.kt;
    }
    // An anti-roll bar of torsional stiffness K is a spring K / t² on the difference of its
    // corners' travels.
    for (left, right, bar, t) in [
        (
            Corner::FrontLeft,
            Corner::FrontRight,
            v.arb_front,
            v.track_front,
        ),
        (
            Corner::RearLeft,
            Corner::RearRight,
            v.arb_rear,
            v.track_rear,
        ),
    ] {
        let mut d = DMatrix::<f64>::zeros(n, 1);
        for (c, sign) in [(left, 1.0), (right, -1.0)] {
            let (x, y) = v.position(c);
            d[(0, 0)] += sign;
            d[(1, 0)] += sign * x;
            d[(2, 0)] += sign * y;
            d[(3 + c.index(), 0)] -= sign;
        }
        k += &d * d.transpose() * (bar / (t * t));
    }
    let minv = m.clone().try_inverse().unwrap();
    let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for r in 0..n {
        a[(r, n + r)] = 1.0;
    }
    a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &c));
    let road = {
        let mut out = DMatrix::<f64>::zeros(2 * n, 4);
        out.view_mut((n, 0), (n, 4)).copy_from(&(&minv * &b));
        out
    };
    let scale = a.abs().max();
    assert!(
        (&model.a - &a).abs().max() < 1e-12 * scale,
        "{}",
        &model.a - &a
    );
    assert!((&model.road - &road).abs().max() < 1e-12 * road.abs().max());
    // Seven modes: heave, pitch, roll and four wheel hops.
    assert_eq!(model.modes().len(), 7);
    // The right wheels meet the road the track offset later; a road on one track alone is a
    // run's setting, not the response's.
    let offset = full_car_linear_model(&FullCarConfig {
        track_offset: 0.7,
        ..cfg.clone()
    })
    .unwrap();
    assert_eq!(
        offset.behind,
        vec![0.0, 0.7, v.wheelbase(), v.wheelbase() + 0.7]
    );
    let e = full_car_linear_model(&FullCarConfig {
        track: Track::Left,
        ..cfg
    })
    .unwrap_err();
    assert!(e.to_string().contains("invalid track"), "{e}");
}

#[test]
fn anti_roll_bars_stiffen_the_roll_and_leave_a_car_that_does_not_roll_alone() {
    let run = |arb: f64, track: Track| {
        let mut vehicle = FullCarVehicle::terrain();
        vehicle.arb_front = arb;
        vehicle.arb_rear = arb;
        simulate_full_car(&FullCarConfig {
            vehicle,
            corners: on(SystemKind::SemiActive),
            track,
            ..Default::default()
        })
        .unwrap()
    };
    // On one road under both tracks the bars never twist: the run is the same numbers.
    let (free, barred) = (run(0.0, Track::Both), run(30000.0, Track::Both));
    assert_eq!(free.samples, barred.samples);
    // Under one track they resist the difference of the sides' travels, and carry more of the
    // bumped side's load across to the flat side's wheel.
    let twist = |r: &qvm_core::full_car::FullCarRun| {
        r.samples
            .iter()
            .map(|s| (s.corners[0].suspension_travel - s.corners[1].suspension_travel).abs())
            .fold(0.0, f64::max)
    };
    let (free, barred) = (run(0.0, Track::Left), run(30000.0, Track::Left));
    assert!(barred.summary.status.is_success());
    assert!(
        twist(&barred) < 0.8 * twist(&free),
        "{} {}",
        twist(&barred),
        twist(&free)
    );
    let flat_side = |r: &qvm_core::full_car::FullCarRun| r.summary.corners[1].peak_tire_force;
    assert!(flat_side(&barred) > flat_side(&free));
}

#[test]
fn the_full_car_enters_through_the_registry_and_tunes_every_corner() {
    let info = model_named("full-car").unwrap();
    let model = (info.build)(&ModelSpec {
        system: SystemKind::Active,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(model.corners(), info.corners);
    let names = model.parameter_names();
    assert_eq!(names.len(), 8);
    assert_eq!(names[0], "front_left_bs");
    let (f, status) = model.objective_at(&model.values()).unwrap();
    assert!(status.is_success() && f > 0.0);
    // Its objective is the mean of the corners': on one road, the half car's.
    let half = (model_named("half-car").unwrap().build)(&ModelSpec {
        system: SystemKind::Active,
        ..Default::default()
    })
    .unwrap();
    let (h, _) = half.objective_at(&half.values()).unwrap();
    assert!((f - h).abs() < 1e-4 * h, "{f} {h}");
    let cfg = FullCarConfig {
        corners: on(SystemKind::Active),
        ..Default::default()
    };
    assert_eq!(full_car_objective(&cfg).unwrap().0, f);
    // What a model of one track does not take is refused on it, and the full car's on others.
    let e = (info.build)(&ModelSpec {
        seat_y: Some(2.0),
        ..Default::default()
    })
    .err()
    .unwrap();
    assert!(e.to_string().contains("seat_y"), "{e}");
    for other in ["quarter-car", "half-car"] {
        let e = (model_named(other).unwrap().build)(&ModelSpec {
            track: Some(Track::Left),
            ..Default::default()
        })
        .err()
        .unwrap();
        assert!(e.to_string().contains("two tracks"), "{other}: {e}");
    }
}

#[test]
fn a_symmetric_semi_active_car_at_the_default_tolerance_switches_alike_on_both_sides() {
    // Mirror corners cross their guards at the same instant and change together; sliding
    // corners' forces are solved in each axle's sum and difference, exactly mirrored.
    let run = simulate_full_car(&FullCarConfig {
        corners: on(SystemKind::SemiActive),
        ..Default::default()
    })
    .unwrap();
    assert!(run.samples.iter().all(|s| s.roll == [0.0; 3]));
    let c = &run.summary.corners;
    assert!(c[0].switches > 0 && c[0].slides > 0);
    assert_eq!((c[0].switches, c[0].slides), (c[1].switches, c[1].slides));
    assert_eq!((c[2].switches, c[2].slides), (c[3].switches, c[3].slides));
}

/// The passive car on the twist test with anti-roll bars of free play `play` (front, rear).
fn with_play(play: [f64; 2], track: Track, dt_out: f64) -> qvm_core::full_car::FullCarRun {
    let mut vehicle = FullCarVehicle::terrain();
    vehicle.arb_front = 30000.0;
    vehicle.arb_rear = 20000.0;
    vehicle.arb_front_play = play[0];
    vehicle.arb_rear_play = play[1];
    simulate_full_car(&FullCarConfig {
        vehicle,
        corners: on(SystemKind::Passive),
        track,
        dt_out,
        ..Default::default()
    })
    .unwrap()
}

#[test]
fn a_bar_engages_beyond_its_free_play_and_the_solver_meets_every_engagement() {
    // A play wider than any twist: the bars never engage, and the car is the one without bars.
    let wide = with_play([0.1, 0.1], Track::Left, 1e-3);
    let mut none = FullCarVehicle::terrain();
    none.arb_front = 0.0;
    let bare = simulate_full_car(&FullCarConfig {
        vehicle: none,
        corners: on(SystemKind::Passive),
        track: Track::Left,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(wide.summary.bar_engagements, [0, 0]);
    assert_eq!(wide.samples, bare.samples);
    // With 5 and 10 mm of play, each engagement the densely sampled travels show is one the
    // solver met, and it met no other.
    let play = [0.005, 0.01];
    let run = with_play(play, Track::Left, 1e-4);
    assert!(run.summary.status.is_success());
    for (k, (l, r)) in [(0, 1), (2, 3)].into_iter().enumerate() {
        let beyond: Vec<bool> = run
            .samples
            .iter()
            .map(|s| {
                let d = s.corners[l].suspension_travel - s.corners[r].suspension_travel;
                d.abs() > play[k]
            })
            .collect();
        let sampled = beyond.windows(2).filter(|w| !w[0] && w[1]).count();
        assert!(sampled >= 3, "axle {k}: {sampled}");
        assert_eq!(run.summary.bar_engagements[k], sampled, "axle {k}");
    }
    // The play changes the run: within it the bar carries nothing.
    let tight = with_play([0.0, 0.0], Track::Left, 1e-4);
    let roll = |r: &qvm_core::full_car::FullCarRun| {
        r.samples.iter().map(|s| s.roll[0]).collect::<Vec<_>>()
    };
    let gap = roll(&run)
        .iter()
        .zip(roll(&tight))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(gap > 1e-3, "{gap}");
    // Mirrored, the bars engage on the other side of their play: the roll is negated.
    let mirror = with_play(play, Track::Right, 1e-4);
    assert_eq!(mirror.summary.bar_engagements, run.summary.bar_engagements);
    let peak = roll(&run).iter().fold(0.0f64, |m, r| m.max(r.abs()));
    for (a, b) in roll(&run).iter().zip(roll(&mirror)) {
        assert!((a + b).abs() <= 1e-9 * peak, "{a} {b}");
    }
}

#[test]
fn a_bars_free_play_is_checked_and_the_linear_model_refuses_it() {
    let mut v = FullCarVehicle::terrain();
    v.arb_front_play = 0.005;
    let e = FullCarConfig {
        vehicle: v,
        ..Default::default()
    }
    .validated()
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("arb_front_play") && e.contains("set arb_front"),
        "{e}"
    );
    v.arb_front = 1e4;
    v.arb_front_play = 0.2;
    let e = v.validated().unwrap_err().to_string();
    assert!(e.contains("at most 0.1 m"), "{e}");
    v.arb_front_play = 0.005;
    let e = full_car_linear_model(&FullCarConfig {
        vehicle: v,
        ..Default::default()
    })
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("arb_front_play") && e.contains("no tangent"),
        "{e}"
    );
}
