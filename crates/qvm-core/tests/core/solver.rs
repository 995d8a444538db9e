//! Solver checks against exact solutions and scipy's step counts.

use approx::assert_relative_eq;
use nalgebra::SVector;
use qvm_core::ode::{solve, NoGuard, OdeSystem, Problem, SolverOptions, StepController};
use qvm_core::paper::verification::{sine_verification, SineResponse};
use qvm_core::road::Sine;
use qvm_core::{simulate, SimulationConfig, SolverStatus, SystemKind, Vehicle};

#[test]
fn sine_verification_converges_to_the_exact_solution() {
    let rows = sine_verification(&Vehicle::paper(), &[1e-4, 1e-6, 1e-8]).unwrap();
    let err: Vec<f64> = rows
        .iter()
        .map(|r| r.max_abs_error_body.max(r.max_abs_error_wheel))
        .collect();
    assert!(err[1] < err[0] / 5.0, "{err:?}");
    assert!(err[2] < err[1] / 5.0, "{err:?}");
    assert!(err[2] < 1e-7, "error at rtol 1e-8: {}", err[2]);
    assert!(rows[0].nfev < rows[1].nfev && rows[1].nfev < rows[2].nfev);
    // The response is not trivially small: the body moves by about the road amplitude.
    let exact = SineResponse::new(
        SystemKind::PassiveLinear,
        &Vehicle::paper(),
        Sine::paper(),
        [0.0; 4],
    )
    .unwrap();
    let amplitude = (0..1000)
        .map(|i| exact.state(i as f64 * 0.01)[0].abs())
        .fold(0.0, f64::max);
    assert!(amplitude > 0.05, "{amplitude}");
}

#[test]
fn closed_form_satisfies_the_ode() {
    // Independent of the solver: the closed form's derivative (central difference) matches
    // the right-hand side of Eq. (21).
    let v = Vehicle::paper();
    let exact = SineResponse::new(
        SystemKind::PassiveLinear,
        &v,
        Sine::paper(),
        [0.01, 0.0, 0.0, 0.2],
    )
    .unwrap();
    let x0 = exact.state(0.0);
    assert_relative_eq!(x0[0], 0.01, epsilon = 1e-12);
    assert_relative_eq!(x0[3], 0.2, epsilon = 1e-12);
    for &t in &[0.3, 1.7, 4.2] {
        let h = 1e-5;
        let d = (exact.state(t + h) - exact.state(t - h)) / (2.0 * h);
        let x = exact.state(t);
        let zr = 0.1 * (2.0 * t).sin();
        let a_s = (-v.ks * (x[0] - x[1]) - v.csh * (x[2] - x[3])) / v.ms;
        let a_u = (v.ks * (x[0] - x[1]) + v.csh * (x[2] - x[3]) - v.kt * (x[1] - zr)) / v.mu;
        assert_relative_eq!(d[2], a_s, epsilon = 1e-5 * (1.0 + a_s.abs()));
        assert_relative_eq!(d[3], a_u, epsilon = 1e-4 * (1.0 + a_u.abs()));
        assert_relative_eq!(d[0], x[2], epsilon = 1e-7);
    }
}

#[test]
fn step_counts_equal_scipy_rk45() {
    // scipy 1.17 solve_ivp(method="RK45", rtol=1e-6, atol=1e-9, max_step=0.01) on the passive
    // linear model over the double bump, 0-4 s, without restarts at the bump edges:
    // nfev 3434, 548 accepted steps, 24 rejected.
    let cfg = SimulationConfig {
        system: SystemKind::PassiveLinear,
        solver: SolverOptions::default()
            .rtol(1e-6)
            .atol(1e-9)
            .max_step(0.01)
            .use_breakpoints(false),
        ..Default::default()
    };
    let run = simulate(&cfg).unwrap();
    let s = run.summary.stats;
    assert_eq!((s.nfev, s.naccept, s.nreject), (3434, 548, 24));
}

#[test]
fn breakpoints_keep_the_bumps() {
    let with = simulate(&SimulationConfig {
        system: SystemKind::PassiveLinear,
        ..Default::default()
    })
    .unwrap();
    assert_relative_eq!(with.summary.peak_body_displacement, 0.1306, epsilon = 5e-4);
    // Every breakpoint is a step end: the road starts exactly at 0.5 s.
    let without = simulate(&SimulationConfig {
        system: SystemKind::PassiveLinear,
        solver: SolverOptions::default().use_breakpoints(false),
        ..Default::default()
    })
    .unwrap();
    assert!(
        without.summary.peak_body_displacement < 1e-6,
        "a solver blind to breakpoints steps over the bumps (peak {})",
        without.summary.peak_body_displacement
    );
}

#[test]
fn pi_controller_agrees_with_the_integral_controller() {
    let base = SimulationConfig {
        system: SystemKind::Passive,
        solver: SolverOptions::default().rtol(1e-8).atol(1e-11),
        ..Default::default()
    };
    let pi = SimulationConfig {
        solver: base
            .solver
            .controller(StepController::ProportionalIntegral { beta: 0.04 }),
        ..base.clone()
    };
    let a = simulate(&base).unwrap();
    let b = simulate(&pi).unwrap();
    assert!(b.summary.status.is_success());
    assert_ne!(a.summary.stats, b.summary.stats);
    for (x, y) in a.samples.iter().zip(&b.samples) {
        assert!((x.body_displacement - y.body_displacement).abs() < 1e-7);
    }
}

struct Exponential;
impl OdeSystem<2> for Exponential {
    type Mode = ();
    type Guard = NoGuard;
    const GUARDS: &'static [NoGuard] = &[];
    fn initial_mode(&self, _t: f64, _y: &SVector<f64, 2>) {}
    fn derivative(
        &self,
        _t: f64,
        y: &SVector<f64, 2>,
        _m: (),
        _input: f64,
    ) -> (SVector<f64, 2>, f64) {
        (SVector::from([y[1], -y[0]]), 0.0)
    }
    fn integrand(&self, _t: f64, y: &SVector<f64, 2>, _dy: &SVector<f64, 2>, _m: ()) -> f64 {
        y[0] * y[0]
    }
}

#[test]
fn harmonic_oscillator_dense_output_and_quadrature() {
    // y = (sin t, cos t) from (0, 1); ∫_0^T sin^2 = T/2 - sin(2T)/4.
    let opts = SolverOptions::default().rtol(1e-10).atol(1e-12);
    let mut worst = 0.0f64;
    let mut count = 0;
    let rep = solve(
        &Exponential,
        &Problem::new(0.0, 7.0, SVector::from([0.0, 1.0]), 0.013),
        &opts,
        &mut |t, y, _| {
            worst = worst
                .max((y[0] - t.sin()).abs())
                .max((y[1] - t.cos()).abs());
            count += 1;
            true
        },
    )
    .unwrap();
    assert!(rep.status.is_success());
    assert_eq!(count, qvm_core::ode::output_len(0.0, 7.0, 0.013));
    assert!(worst < 1e-8, "dense output error {worst}");
    assert_relative_eq!(rep.quadrature, 3.5 - (14.0f64).sin() / 4.0, epsilon = 1e-9);
}

#[test]
fn failures_are_statuses_with_the_partial_trajectory() {
    let cfg = SimulationConfig {
        system: SystemKind::Passive,
        solver: SolverOptions::default().max_steps(50),
        ..Default::default()
    };
    let run = simulate(&cfg).unwrap();
    assert!(matches!(
        run.summary.status,
        SolverStatus::TooManySteps { max_steps: 50, .. }
    ));
    assert!(!run.samples.is_empty());
    let last = run.samples.last().unwrap().t;
    assert!(last <= run.summary.t_final && last < 4.0);
    assert!(run
        .samples
        .iter()
        .all(|s| s.values().iter().all(|v| v.is_finite())));
    assert!(run.summary.status.message().contains("max_steps"));
}

/// `y' = 1` from 0 (one exact step to the end), with a guard `(y - c)² - w²` in mode 0 that is
/// negative only on `(c - w, c + w)`: a pair of crossings between two of the guard's samples.
struct Dip {
    c: f64,
    w: f64,
}

impl OdeSystem<1> for Dip {
    type Mode = u8;
    type Guard = u8;
    const GUARDS: &'static [u8] = &[0];
    fn initial_mode(&self, _t: f64, _y: &SVector<f64, 1>) -> u8 {
        0
    }
    fn derivative(&self, _t: f64, _y: &SVector<f64, 1>, _m: u8, _i: f64) -> (SVector<f64, 1>, f64) {
        (SVector::from([1.0]), 0.0)
    }
    fn guard(&self, _t: f64, y: &SVector<f64, 1>, mode: u8, _w: u8) -> Option<f64> {
        (mode == 0).then(|| (y[0] - self.c).powi(2) - self.w * self.w)
    }
    fn transition(&self, _t: f64, _y: &SVector<f64, 1>, _m: u8, _w: u8) -> u8 {
        1
    }
}

#[test]
fn a_brief_excursion_of_a_guard_inside_one_step_is_found() {
    // The step is [0, 1]; the guard is sampled at the quarters, and at the eighths where it
    // nears zero; its excursion below zero (0.02 wide at 0.53, say) lies between samples.
    for (c, w) in [(0.53, 0.01), (0.56, 1e-3), (0.07, 0.02), (0.93, 0.01)] {
        let opts = SolverOptions::default().first_step(1.0);
        let rep = solve(
            &Dip { c, w },
            &Problem::new(0.0, 1.0, SVector::from([0.0]), 1.0),
            &opts,
            &mut |_, _, _| true,
        )
        .unwrap();
        assert_eq!(rep.transitions.len(), 1, "c = {c}, w = {w}");
        let tc = rep.transitions[0].t;
        assert!((tc - (c - w)).abs() < 1e-12, "c = {c}, w = {w}: at {tc}");
        assert_eq!(rep.mode, 1);
    }
}
