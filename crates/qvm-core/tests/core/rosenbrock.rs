//! RODAS4 against exact solutions: its order on a smooth problem, its L-stability on a stiff
//! one at steps far beyond the explicit method's stability, and the MR damper's run against
//! Dormand–Prince at a tight tolerance.

use nalgebra::SVector;
use qvm_core::model::{Hardware, MrDamper};
use qvm_core::ode::{self, Method, NoGuard, OdeSystem, Problem, SolverOptions};
use qvm_core::{objective, SimulationConfig, SystemKind};

/// Prothero–Robinson: `y' = λ (y - sin t) + cos t`, exact `y = sin t` from `y(0) = 0`.
struct ProtheroRobinson(f64);

impl OdeSystem<1> for ProtheroRobinson {
    type Mode = ();
    type Guard = NoGuard;
    const GUARDS: &'static [NoGuard] = &[];
    fn initial_mode(&self, _t: f64, _y: &SVector<f64, 1>) {}
    fn derivative(&self, t: f64, y: &SVector<f64, 1>, _m: (), _i: f64) -> (SVector<f64, 1>, f64) {
        (SVector::from([self.0 * (y[0] - t.sin()) + t.cos()]), 0.0)
    }
}

/// The error at t = 1 with fixed steps `h` (a tolerance every step passes).
fn fixed_step_error(lambda: f64, h: f64, method: Method) -> f64 {
    let opts = SolverOptions::default()
        .method(method)
        .rtol(0.99)
        .atol(1e6)
        .first_step(h)
        .max_step(h);
    let mut last = f64::NAN;
    let p = Problem::new(0.0, 1.0, SVector::from([0.0]), 1.0);
    let rep = ode::solve(&ProtheroRobinson(lambda), &p, &opts, &mut |_, y, _| {
        last = y[0];
        true
    })
    .unwrap();
    if !rep.status.is_success() {
        return f64::INFINITY;
    }
    (last - 1f64.sin()).abs()
}

#[test]
fn rodas4_has_order_four_on_a_smooth_problem() {
    let (e1, e2) = (
        fixed_step_error(-1.0, 0.1, Method::Rodas4),
        fixed_step_error(-1.0, 0.05, Method::Rodas4),
    );
    let order = (e1 / e2).log2();
    assert!((3.6..4.6).contains(&order), "{e1} {e2}: order {order}");
    assert!(e1 < 1e-5);
}

#[test]
fn rodas4_is_l_stable_on_a_stiff_problem() {
    // h λ = -1e5: the stiff part decays in one step, and the solution is the smooth one.
    for lambda in [-1e4, -1e6, -1e9] {
        let e = fixed_step_error(lambda, 0.1, Method::Rodas4);
        assert!(e < 1e-6, "λ = {lambda}: {e}");
    }
    // Adaptive, at a tolerance: the exact solution at the end, in few steps. (Between step
    // ends the cubic Hermite output takes f's sensitivity, λ times the state's error.)
    let opts = SolverOptions::default()
        .method(Method::Rodas4)
        .rtol(1e-8)
        .atol(1e-10);
    let p = Problem::new(0.0, 2.0, SVector::from([0.0]), 2.0);
    let mut worst = 0.0f64;
    let rep = ode::solve(&ProtheroRobinson(-1e6), &p, &opts, &mut |t, y, _| {
        worst = worst.max((y[0] - t.sin()).abs());
        true
    })
    .unwrap();
    assert!(worst < 1e-7, "{worst}");
    assert!(rep.stats.naccept < 500, "{:?}", rep.stats);
}

#[test]
fn the_mr_dampers_run_on_rodas4_is_dormand_princes() {
    for system in [SystemKind::Passive, SystemKind::SemiActive] {
        let mut cfg = SimulationConfig {
            system,
            hardware: Hardware {
                mr_damper: Some(MrDamper::named("bouc-wen").unwrap()),
                ..Hardware::default()
            },
            ..Default::default()
        };
        cfg.solver = cfg.solver.rtol(1e-10).atol(1e-13);
        let explicit = objective(&cfg).unwrap().objective;
        cfg.solver = cfg.solver.method(Method::Rodas4);
        let stiff = objective(&cfg).unwrap();
        assert!(stiff.status.is_success());
        assert!(
            (stiff.objective - explicit).abs() < 1e-8 * explicit,
            "{system:?}: {} against {explicit}",
            stiff.objective
        );
    }
}

#[test]
fn rodas4_refuses_a_run_with_events() {
    let mut cfg = SimulationConfig {
        system: SystemKind::SemiActive,
        ..Default::default()
    };
    cfg.solver = cfg.solver.method(Method::Rodas4);
    let e = objective(&cfg).unwrap_err();
    assert_eq!(e.field(), "method", "{e}");
}

#[test]
fn rodas4_finds_the_contact_losses_dormand_prince_finds() {
    // A heavy wheel on the stiff damper leaves the road's contact (bilateral tire: F_z < 0).
    let mut cfg = SimulationConfig {
        system: SystemKind::Passive,
        vehicle: qvm_core::Vehicle {
            mu: 80.0,
            ..qvm_core::Vehicle::paper()
        },
        hardware: Hardware {
            mr_damper: Some(MrDamper {
                voltage: Some(2.25),
                ..MrDamper::named("bouc-wen").unwrap()
            }),
            ..Hardware::default()
        },
        ..Default::default()
    };
    let explicit = objective(&cfg).unwrap().contact_loss;
    cfg.solver = cfg.solver.method(Method::Rodas4);
    let stiff = objective(&cfg).unwrap().contact_loss;
    assert!(explicit.episodes > 0);
    assert_eq!(stiff.episodes, explicit.episodes);
    assert!((stiff.total_time - explicit.total_time).abs() < 1e-6);
    // Its own step control: the PI controller is dopri5's.
    cfg.solver = cfg
        .solver
        .controller(qvm_core::ode::StepController::ProportionalIntegral { beta: 0.04 });
    assert_eq!(objective(&cfg).unwrap_err().field(), "controller");
}
