//! ISO 8608 roads and ISO 2631-1 weighting: closed forms, determinism, validation.

use approx::assert_relative_eq;
use qvm_core::analysis::comfort::{assess, comfort_band, metrics, vdv, Weighting};
use qvm_core::road::Road;
use qvm_core::road::{DistanceProfile, Iso8608, RoadClass, Travel, N0};
use qvm_core::{simulate, RoadInput, SimulationConfig, SolverOptions, SystemKind, Vehicle};
use std::f64::consts::PI;

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn rms_height_matches_the_band_integral() {
    for (class, seed) in [(RoadClass::C, 1), (RoadClass::A, 7), (RoadClass::E, 42)] {
        let spec = Iso8608::class(class, 15.0, 500.0, seed);
        let (n1, n2) = (spec.n_min, spec.n_max);
        let sigma2 = class.gd_n0() * N0 * N0 * (1.0 / n1 - 1.0 / n2);
        assert_relative_eq!(spec.rms_height().powi(2), sigma2, max_relative = 1e-12);
        let road = spec.realise().unwrap();
        let (_, z) = road.samples();
        assert!((rms(z) / sigma2.sqrt() - 1.0).abs() < 0.03, "{class:?}");
    }
    // With an explicit number of harmonics the spacing is no longer orthogonal over the road,
    // and the realisation's RMS is still close.
    let spec = Iso8608 {
        harmonics: Some(3000),
        ..Iso8608::class(RoadClass::C, 15.0, 2000.0, 3)
    };
    let road = spec.realise().unwrap();
    assert!((rms(road.samples().1) / spec.rms_height() - 1.0).abs() < 0.05);
}

#[test]
fn same_seed_same_road() {
    let a = Iso8608::class(RoadClass::D, 10.0, 300.0, 11)
        .realise()
        .unwrap();
    let b = Iso8608::class(RoadClass::D, 10.0, 300.0, 11)
        .realise()
        .unwrap();
    let c = Iso8608::class(RoadClass::D, 10.0, 300.0, 12)
        .realise()
        .unwrap();
    assert_eq!(a, b);
    assert_ne!(a.samples().1, c.samples().1);
}

#[test]
fn bad_road_input_names_the_field() {
    assert!("Z"
        .parse::<RoadClass>()
        .unwrap_err()
        .to_string()
        .contains("'Z'"));
    let base = Iso8608::class(RoadClass::C, 15.0, 500.0, 1);
    let cases = [
        (
            Iso8608 {
                speed: -1.0,
                ..base.clone()
            },
            "speed",
        ),
        (
            Iso8608 {
                length: 0.0,
                ..base.clone()
            },
            "length",
        ),
        (
            Iso8608 {
                n_min: 3.0,
                ..base.clone()
            },
            "n_min/n_max",
        ),
        (
            Iso8608 {
                gd_n0: f64::NAN,
                ..base.clone()
            },
            "gd_n0",
        ),
        (
            Iso8608 {
                speed_end: Some(0.0),
                ..base.clone()
            },
            "speed_end",
        ),
        (
            Iso8608 {
                harmonics: Some(0),
                ..base.clone()
            },
            "harmonics",
        ),
    ];
    for (spec, field) in cases {
        assert_eq!(spec.realise().unwrap_err().field(), field);
    }
    assert!(DistanceProfile::from_samples(vec![0.0, 1.0, 1.0], vec![0.0; 3], 1.0, None).is_err());
    assert!(DistanceProfile::from_samples(vec![0.0], vec![0.0], 1.0, None).is_err());
}

#[test]
fn spline_profile_and_travel() {
    // Knots are reproduced; a quadratic profile is reproduced well between them.
    let xs: Vec<f64> = (0..=200).map(|i| i as f64 * 0.05).collect();
    let zs: Vec<f64> = xs.iter().map(|x| 0.01 * (x * 1.3).sin()).collect();
    let p = DistanceProfile::from_samples(xs.clone(), zs.clone(), 5.0, Some(10.0)).unwrap();
    for (x, z) in xs.iter().zip(&zs) {
        assert_relative_eq!(p.height_at(*x), *z, epsilon = 1e-15);
    }
    for x in [0.123, 3.456, 7.891] {
        assert_relative_eq!(p.height_at(x), 0.01 * (x * 1.3).sin(), epsilon = 1e-8);
    }
    // From 5 to 10 m/s over 10 m: a = (100 - 25) / 20, and the road ends at that time.
    let tr: Travel = p.travel();
    assert_relative_eq!(tr.accel, 3.75);
    let t_end = p.duration();
    assert_relative_eq!(tr.distance(t_end), 10.0, epsilon = 1e-12);
    assert_relative_eq!(tr.speed + tr.accel * t_end, 10.0, epsilon = 1e-12);
    assert_eq!(p.breakpoints(0.0, 5.0), vec![t_end]);
    assert_eq!(p.height(t_end + 1.0), *zs.last().unwrap());
}

#[test]
fn simulation_on_a_random_road_converges_with_the_tolerance() {
    let road = RoadInput::from(
        Iso8608::class(RoadClass::C, 15.0, 150.0, 5)
            .realise()
            .unwrap(),
    );
    let run = |rtol: f64| {
        let cfg = SimulationConfig {
            system: SystemKind::SemiActive,
            t_end: road.duration().unwrap(),
            road: road.clone(),
            solver: SolverOptions::default().rtol(rtol).atol(rtol * 1e-3),
            ..Default::default()
        };
        let r = simulate(&cfg).unwrap();
        assert!(r.summary.status.is_success());
        let acc: Vec<f64> = r.samples.iter().map(|s| s.body_acceleration).collect();
        let disp: Vec<f64> = r.samples.iter().map(|s| s.body_displacement).collect();
        (assess(&acc, 1000.0, Weighting::Wk).unwrap().a_w, disp)
    };
    let (a6, d6) = run(1e-6);
    let (a9, d9) = run(1e-9);
    assert_relative_eq!(a6, a9, max_relative = 0.005);
    let worst = d6
        .iter()
        .zip(&d9)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let peak = d9.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(worst < 1e-4 * peak, "{worst} vs peak {peak}");
}

#[test]
fn wk_gains_match_the_standard() {
    for (f, g) in [(1.0, 0.482), (6.3, 1.054), (16.0, 0.769)] {
        assert_relative_eq!(Weighting::Wk.gain(f), g, max_relative = 0.01);
    }
    for (f, g) in [(1.0, 1.011), (2.0, 0.890), (4.0, 0.512), (8.0, 0.253)] {
        assert_relative_eq!(Weighting::Wd.gain(f), g, max_relative = 0.01);
    }
    // Wf peaks near 0.16 Hz with unit gain and is small at 1 Hz.
    assert_relative_eq!(Weighting::Wf.gain(0.16), 1.0, max_relative = 0.02);
    assert!(Weighting::Wf.gain(1.0) < 0.05);
}

#[test]
fn a_sine_after_transients_gives_the_weighted_amplitude() {
    let fs = 2000.0;
    for w in [Weighting::Wk, Weighting::Wd] {
        for f in [0.8, 2.0, 5.0, 12.5, 40.0] {
            let amp = 1.7;
            let n = (60.0 * fs) as usize;
            let x: Vec<f64> = (0..n)
                .map(|i| amp * (2.0 * PI * f * i as f64 / fs).sin())
                .collect();
            let y = w.filter(&x, fs).unwrap();
            let tail = &y[(30.0 * fs) as usize..];
            assert_relative_eq!(
                rms(tail),
                w.gain(f) * amp / 2f64.sqrt(),
                max_relative = 0.01
            );
        }
    }
    // Causal: nothing comes out before the input starts.
    let mut x = vec![0.0; 1000];
    x[500] = 1.0;
    let y = Weighting::Wk.filter(&x, 1000.0).unwrap();
    assert!(y[..500].iter().all(|v| *v == 0.0));
    assert!(y[500..].iter().any(|v| *v != 0.0));
    // The 100 Hz band limit must stay below Nyquist.
    assert_eq!(Weighting::Wk.filter(&x, 200.0).unwrap_err().field(), "fs");
}

#[test]
fn vdv_mtvv_and_crest_factor_closed_forms() {
    let fs = 1000.0;
    // A sine of amplitude A over T seconds (whole periods): VDV = A (3T/8)^(1/4), crest sqrt 2.
    let (a, t) = (0.8, 20.0);
    let x: Vec<f64> = (0..(t * fs) as usize)
        .map(|i| a * (2.0 * PI * 4.0 * i as f64 / fs).sin())
        .collect();
    assert_relative_eq!(
        vdv(&x, fs),
        a * (3.0 * t / 8.0).powf(0.25),
        max_relative = 1e-9
    );
    let m = metrics(&x, fs).unwrap();
    assert_relative_eq!(m.a_w, a / 2f64.sqrt(), max_relative = 1e-9);
    assert_relative_eq!(m.crest_factor, 2f64.sqrt(), max_relative = 1e-4);
    assert_relative_eq!(m.mtvv, m.a_w, max_relative = 1e-6);
    // A 1 s burst of amplitude 3 in 9 s of silence: MTVV = 3/sqrt 2, a_w = that / sqrt 10.
    let y: Vec<f64> = (0..10_000)
        .map(|i| {
            if (4000..5000).contains(&i) {
                3.0 * (2.0 * PI * 10.0 * i as f64 / fs).sin()
            } else {
                0.0
            }
        })
        .collect();
    let m = metrics(&y, fs).unwrap();
    assert_relative_eq!(m.mtvv, 3.0 / 2f64.sqrt(), max_relative = 1e-6);
    assert_relative_eq!(m.a_w, 3.0 / 2f64.sqrt() / 10f64.sqrt(), max_relative = 1e-6);
    assert_eq!(comfort_band(0.4), "a little uncomfortable");
    assert_eq!(comfort_band(3.0), "extremely uncomfortable");
}

#[test]
fn a_profile_road_run_starts_in_equilibrium_on_the_road() {
    let road = RoadInput::from(
        Iso8608::class(RoadClass::E, 15.0, 60.0, 1)
            .realise()
            .unwrap(),
    );
    let h0 = road.height(0.0);
    assert!(
        h0.abs() > 1e-3,
        "the test needs a road that does not start at 0: {h0}"
    );
    let r = simulate(&SimulationConfig {
        system: SystemKind::Passive,
        t_end: 4.0,
        road,
        ..Default::default()
    })
    .unwrap();
    let s0 = &r.samples[0];
    assert_eq!((s0.body_displacement, s0.wheel_displacement), (h0, h0));
    assert_relative_eq!(
        s0.contact_force,
        Vehicle::paper().static_tire_load(),
        max_relative = 1e-12
    );
    assert_eq!(s0.body_acceleration, 0.0);
}
