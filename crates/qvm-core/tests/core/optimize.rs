//! Hooke-Jeeves on functions with known minima, caps, NaN handling, and the Table 2 protocol.

use approx::assert_relative_eq;
use qvm_core::optimize::{hooke_jeeves, Bounds, HookeJeevesOptions, StopReason};
use qvm_core::paper::{gain_objective, table2, TABLE2_STARTS};
use qvm_core::{SimulationConfig, SystemKind};

fn tight() -> HookeJeevesOptions {
    HookeJeevesOptions {
        f_tol: 1e-15,
        step_tol: 1e-10,
        ..Default::default()
    }
}

#[test]
fn rosenbrock() {
    let b = Bounds::new(vec![-2.0, -1.0], vec![2.0, 3.0]).unwrap();
    let mut f = |x: &[f64]| 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2);
    let r = hooke_jeeves(&mut f, &[-1.2, 1.0], &b, &tight(), None).unwrap();
    assert!(r.stop.converged(), "{:?}", r.stop);
    assert!(
        (r.x[0] - 1.0).abs() < 1e-3 && (r.x[1] - 1.0).abs() < 2e-3,
        "{:?}",
        r.x
    );
    assert!(r.f < 1e-6);
}

#[test]
fn shifted_sphere_is_found_from_every_corner() {
    let b = Bounds::new(vec![-10.0; 3], vec![10.0; 3]).unwrap();
    let target = [3.3, -7.1, 0.45];
    for start in [[-10.0, -10.0, -10.0], [10.0, 10.0, 10.0], [0.0, 0.0, 0.0]] {
        let mut f = |x: &[f64]| {
            x.iter()
                .zip(&target)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
        };
        let r = hooke_jeeves(&mut f, &start, &b, &tight(), None).unwrap();
        for (x, t) in r.x.iter().zip(&target) {
            assert_relative_eq!(*x, *t, epsilon = 1e-6);
        }
    }
}

#[test]
fn himmelblau_reaches_one_of_its_four_minima() {
    let minima = [
        (3.0, 2.0),
        (-2.805118, 3.131312),
        (-3.779310, -3.283186),
        (3.584428, -1.848126),
    ];
    let b = Bounds::new(vec![-5.0, -5.0], vec![5.0, 5.0]).unwrap();
    for start in [[0.0, 0.0], [-4.0, 4.0], [-4.0, -4.0], [4.5, -4.5]] {
        let mut f =
            |x: &[f64]| (x[0] * x[0] + x[1] - 11.0).powi(2) + (x[0] + x[1] * x[1] - 7.0).powi(2);
        let r = hooke_jeeves(&mut f, &start, &b, &tight(), None).unwrap();
        assert!(r.f < 1e-8, "f = {} at {:?}", r.f, r.x);
        assert!(minima
            .iter()
            .any(|m| (r.x[0] - m.0).abs() < 1e-4 && (r.x[1] - m.1).abs() < 1e-4));
    }
}

#[test]
fn minimum_on_a_bound() {
    // Unconstrained minimum at (-3, 0.5); the box stops x at -1.
    let b = Bounds::new(vec![-1.0, -1.0], vec![1.0, 1.0]).unwrap();
    let mut f = |x: &[f64]| (x[0] + 3.0).powi(2) + (x[1] - 0.5).powi(2);
    let r = hooke_jeeves(&mut f, &[0.7, -0.7], &b, &tight(), None).unwrap();
    assert_eq!(r.x[0], -1.0);
    assert_relative_eq!(r.x[1], 0.5, epsilon = 1e-7);
    assert!(b.contains(&r.x));
}

#[test]
fn caps_are_honoured() {
    let b = Bounds::new(vec![-2.0, -1.0], vec![2.0, 3.0]).unwrap();
    let mut f = |x: &[f64]| 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2);
    let capped = HookeJeevesOptions {
        max_evaluations: 37,
        ..tight()
    };
    let r = hooke_jeeves(&mut f, &[-1.2, 1.0], &b, &capped, None).unwrap();
    assert_eq!(r.stop, StopReason::MaxEvaluations);
    assert!(r.evaluations <= 37);
    let capped = HookeJeevesOptions {
        max_iterations: 5,
        record_history: true,
        ..tight()
    };
    let r = hooke_jeeves(&mut f, &[-1.2, 1.0], &b, &capped, None).unwrap();
    assert_eq!(r.stop, StopReason::MaxIterations);
    assert_eq!(r.iterations, 5);
    assert_eq!(r.history.len(), 6);
    assert_eq!(r.history[0].x, vec![-1.2, 1.0]);
    // Base values never increase.
    assert!(r.history.windows(2).all(|w| w[1].f <= w[0].f));
}

#[test]
fn nan_is_never_accepted_and_is_counted() {
    // NaN on the half-plane x > 0.5, where the true minimum (1, 1) lies.
    let b = Bounds::new(vec![-2.0, -2.0], vec![2.0, 2.0]).unwrap();
    let mut f = |x: &[f64]| {
        if x[0] > 0.5 {
            f64::NAN
        } else {
            (x[0] - 1.0).powi(2) + (x[1] - 1.0).powi(2)
        }
    };
    let r = hooke_jeeves(&mut f, &[-1.0, -1.0], &b, &tight(), None).unwrap();
    assert!(r.f.is_finite());
    assert!(r.x[0] <= 0.5);
    assert_relative_eq!(r.x[0], 0.5, epsilon = 1e-6);
    assert!(r.non_finite_evaluations > 0);
}

#[test]
fn deterministic_and_observed() {
    let b = Bounds::new(vec![-5.0, -5.0], vec![5.0, 5.0]).unwrap();
    let mut seen = Vec::new();
    let mut f =
        |x: &[f64]| (x[0] * x[0] + x[1] - 11.0).powi(2) + (x[0] + x[1] * x[1] - 7.0).powi(2);
    let mut obs = |it: &qvm_core::optimize::Iteration| seen.push(it.f);
    let a = hooke_jeeves(&mut f, &[0.1, 0.2], &b, &tight(), Some(&mut obs)).unwrap();
    let b2 = hooke_jeeves(&mut f, &[0.1, 0.2], &b, &tight(), None).unwrap();
    assert_eq!(a, b2);
    assert_eq!(seen.len(), a.iterations + 1);
    assert_eq!(*seen.last().unwrap(), a.f);
}

#[test]
fn bad_input() {
    let b = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
    let mut f = |x: &[f64]| x[0];
    let o = HookeJeevesOptions::default();
    let err = hooke_jeeves(&mut f, &[2.0, 0.0], &b, &o, None).unwrap_err();
    assert!(err.to_string().contains("start[0]"));
    assert!(hooke_jeeves(&mut f, &[0.5], &b, &o, None).is_err());
    let o = HookeJeevesOptions {
        shrink: 1.0,
        ..Default::default()
    };
    assert!(hooke_jeeves(&mut f, &[0.5, 0.5], &b, &o, None).is_err());
}

#[test]
fn table2_protocol_on_the_active_system() {
    let cfg = SimulationConfig {
        system: SystemKind::Active,
        ..Default::default()
    };
    let rows = table2(
        &cfg,
        &TABLE2_STARTS,
        &qvm_core::paper::gain_box(),
        &HookeJeevesOptions::default(),
        None,
    )
    .unwrap();
    assert_eq!(rows.len(), 3);
    let f = gain_objective(&cfg);
    for row in &rows {
        let r = &row.result;
        assert!(qvm_core::paper::gain_box().contains(&r.x));
        assert!(r.f <= f(&row.start));
        // The reported value is the objective at the reported point.
        assert_relative_eq!(r.f, f(&r.x), max_relative = 1e-12);
        // A local optimum: no better point one small step away inside the box.
        for (dx, dy) in [(5.0, 0.0), (-5.0, 0.0), (0.0, 5.0), (0.0, -5.0)] {
            let p = qvm_core::paper::gain_box().project(&[r.x[0] + dx, r.x[1] + dy]);
            assert!(f(&p) >= r.f - 1e-6, "better point {p:?}");
        }
    }
    // Only the controlled systems have gains to optimise.
    let passive = SimulationConfig::default();
    assert!(table2(
        &passive,
        &TABLE2_STARTS,
        &qvm_core::paper::gain_box(),
        &HookeJeevesOptions::default(),
        None
    )
    .is_err());
}
