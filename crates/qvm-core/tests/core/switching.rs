//! Every switching device at the default tolerance, densely sampled and at tuned parameters:
//! no switch is missed (the counts at rtol 1e-6 are those at 1e-12), no energy is injected;
//! SH-ADD as its rule defines it (Filippov's sliding on `ż_s + α_x z̈_s = 0`), its limits and
//! its cost.

use qvm_core::model::laws::choose;
use qvm_core::{objective, simulate, Simulation, SimulationConfig, SolverOptions, SystemKind};

/// The semi-active run of `law` (the paper's device without one) with `given` parameters.
fn config(law: Option<&str>, given: &[(&str, f64)], rtol: f64, dt_out: f64) -> SimulationConfig {
    let choice = choose(SystemKind::SemiActive, law, given, None, None).unwrap();
    SimulationConfig {
        system: SystemKind::SemiActive,
        law: choice.law,
        damper: choice.damper,
        dt_out,
        solver: SolverOptions::default().rtol(rtol),
        ..Default::default()
    }
}

fn run(law: Option<&str>, given: &[(&str, f64)], rtol: f64, dt_out: f64) -> Simulation {
    let r = simulate(&config(law, given, rtol, dt_out)).unwrap();
    assert!(r.summary.status.is_success(), "{law:?} {given:?}");
    r
}

/// The paper's device at its defaults, at the gains where a step of rtol 1e-6 used to step over
/// short OFF stays (Table 2's semi-active optimum before they were found) and at Table 2's
/// semi-active optimum, and every on-off and clipped law, at defaults and at tuned values of
/// their parameters.
type Case = (Option<&'static str>, &'static [(&'static str, f64)]);

const CASES: &[Case] = &[
    (None, &[]),
    (None, &[("bs", 2392.4560546875), ("bu", 2616.796875)]),
    (None, &[("bs", 2406.73828125), ("bu", 2632.51953125)]),
    (None, &[("bs", 500.0), ("bu", 3000.0)]),
    (Some("skyhook-on-off"), &[]),
    (Some("groundhook-on-off"), &[]),
    (Some("add"), &[]),
    (Some("sh-add"), &[]),
    (Some("sh-add"), &[("alpha_x", 0.2378)]),
    (Some("sh-add"), &[("alpha_x", 0.02)]),
    (Some("skyhook-clipped"), &[("bs", 2000.0)]),
    (Some("hybrid"), &[]),
    (Some("lqr"), &[]),
];

#[test]
fn no_switch_is_missed_at_the_default_tolerance() {
    for &(law, given) in CASES {
        let loose = run(law, given, 1e-6, 0.01).summary;
        let tight = run(law, given, 1e-12, 0.01).summary;
        assert_eq!(
            (loose.switches, loose.slides),
            (tight.switches, tight.slides),
            "{law:?} {given:?}: switches and slides at rtol 1e-6 against 1e-12"
        );
        let rel = (loose.objective - tight.objective).abs() / tight.objective;
        assert!(rel < 1e-4, "{law:?} {given:?}: f moves by {rel:e}");
    }
}

#[test]
fn no_energy_is_injected_densely_sampled_at_any_tolerance() {
    for &(law, given) in CASES {
        for rtol in [1e-3, 1e-6, 1e-9] {
            let r = run(law, given, rtol, 1e-5);
            for s in &r.samples {
                let v = s.body_velocity - s.wheel_velocity;
                assert!(
                    s.device_force * v <= 0.0,
                    "{law:?} {given:?} rtol {rtol}: D v = {:e} at t = {}",
                    s.device_force * v,
                    s.t
                );
            }
            let a = r.summary.actuator.unwrap();
            assert_eq!(a.injected, 0.0, "{law:?} {given:?} rtol {rtol}");
        }
    }
}

fn f(law: &str, given: &[(&str, f64)], rtol: f64) -> f64 {
    objective(&config(Some(law), given, rtol, 0.001))
        .unwrap()
        .objective
}

#[test]
fn sh_add_is_the_on_off_skyhook_at_zero_and_tends_to_add() {
    let skyhook = run(Some("skyhook-on-off"), &[], 1e-9, 0.001).summary;
    let zero = run(Some("sh-add"), &[("alpha_x", 0.0)], 1e-9, 0.001).summary;
    assert_eq!(zero.objective, skyhook.objective);
    assert_eq!(
        (zero.switches, zero.slides),
        (skyhook.switches, skyhook.slides)
    );
    // The least α_x accepted differs from the skyhook by O(α_x); below it α_x is refused.
    let least = qvm_core::model::laws::ALPHA_X_MIN;
    let d = |a: f64| (f("sh-add", &[("alpha_x", a)], 1e-9) - skyhook.objective).abs();
    let (d1, d10) = (d(least), d(10.0 * least));
    assert!(d1 < 2e-3 * skyhook.objective, "{d1}");
    assert!((5.0..20.0).contains(&(d10 / d1)), "{d10} / {d1}");
    let refused = objective(&config(Some("sh-add"), &[("alpha_x", 1e-7)], 1e-9, 0.001));
    assert!(refused.unwrap_err().to_string().contains("alpha_x"));
    // The distance to ADD falls as 1/α_x.
    let add = f("add", &[], 1e-9);
    let gaps: Vec<f64> = [10.0, 100.0, 1000.0, 1e4]
        .iter()
        .map(|&a| (f("sh-add", &[("alpha_x", a)], 1e-9) - add).abs() / add)
        .collect();
    for w in gaps.windows(2) {
        assert!(w[1] < 0.2 * w[0], "{gaps:?}");
    }
    assert!(gaps[3] < 1e-5, "{gaps:?}");
}

#[test]
fn sh_add_slides_with_its_surface_held_at_zero() {
    let alpha_x = 0.2378;
    let r = run(Some("sh-add"), &[("alpha_x", alpha_x)], 1e-9, 1e-4);
    assert!(r.summary.slides > 5);
    let mut sliding = 0;
    for s in &r.samples {
        if s.device_on > 0.0 && s.device_on < 1.0 {
            sliding += 1;
            let surface = s.body_velocity + alpha_x * s.body_acceleration;
            assert!(
                surface.abs() < 1e-9,
                "s = {surface:e} at t = {} while sliding",
                s.t
            );
        }
    }
    assert!(sliding > 1000, "{sliding} sliding samples");
}

#[test]
fn sh_add_converges_as_the_tolerance_tightens() {
    for alpha_x in [0.1, 0.2378, 1.0] {
        let given = [("alpha_x", alpha_x)];
        let counts: Vec<(usize, usize)> = [1e-6, 1e-8, 1e-10, 1e-12]
            .iter()
            .map(|&rtol| {
                let s = run(Some("sh-add"), &given, rtol, 0.01).summary;
                (s.switches, s.slides)
            })
            .collect();
        assert!(counts.windows(2).all(|w| w[0] == w[1]), "{counts:?}");
        let fs: Vec<f64> = [1e-6, 1e-8, 1e-10, 1e-12]
            .iter()
            .map(|&rtol| f("sh-add", &given, rtol))
            .collect();
        let d: Vec<f64> = fs.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
        // Each hundredfold tightening shrinks the change at least tenfold.
        assert!(d[1] < 0.1 * d[0] && d[2] < 0.1 * d[1], "{fs:?}");
        assert!(d[2] < 1e-8 * fs[3] && d[0] < 1e-4 * fs[3], "{fs:?}");
    }
}

#[test]
fn sh_add_costs_at_most_twice_the_passive_runs_evaluations() {
    let passive = simulate(&SimulationConfig::default())
        .unwrap()
        .summary
        .stats
        .nfev;
    for alpha_x in [0.02, 0.1, 0.2378, 1.0] {
        let nfev = run(Some("sh-add"), &[("alpha_x", alpha_x)], 1e-6, 0.001)
            .summary
            .stats
            .nfev;
        assert!(
            nfev <= 2 * passive,
            "alpha_x = {alpha_x}: {nfev} against passive's {passive}"
        );
    }
}
