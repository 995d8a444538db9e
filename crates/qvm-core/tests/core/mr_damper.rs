//! The MR damper: its dyno loops dissipate, its runs keep their energy account and converge,
//! the states of a run give its samples, and it is refused where it does not fit.

use qvm_core::analysis::dyno::{dyno, DynoElement, Stroke};
use qvm_core::model::{Hardware, MrDamper};
use qvm_core::{objective, simulate, simulate_states, SimulationConfig, SystemKind};

fn on_mr(system: SystemKind, model: &str, voltage: f64) -> SimulationConfig {
    SimulationConfig {
        system,
        hardware: Hardware {
            mr_damper: Some(MrDamper {
                voltage: (voltage != 0.0).then_some(voltage),
                ..MrDamper::named(model).unwrap()
            }),
            ..Hardware::default()
        },
        ..Default::default()
    }
}

fn with_law(cfg: SimulationConfig, law: &str) -> SimulationConfig {
    let law = qvm_core::model::laws::choose(SystemKind::SemiActive, Some(law), &[], None, None)
        .unwrap()
        .law;
    SimulationConfig { law, ..cfg }
}

/// Net work of the force over the last cycle of a dyno test, `∮ F dx` (trapezoids), J.
fn loop_work(rows: &[qvm_core::analysis::dyno::DynoRow], points: usize) -> f64 {
    let last = &rows[rows.len() - points - 1..];
    last.windows(2)
        .map(|w| 0.5 * (w[0].force + w[1].force) * (w[1].displacement - w[0].displacement))
        .sum()
}

#[test]
fn every_dyno_loop_dissipates_and_more_voltage_dissipates_more() {
    let stroke = Stroke {
        cycles: 3.0,
        points: 2000,
        ..Stroke::default()
    };
    for model in ["bouc-wen", "tanh"] {
        let cfg = on_mr(SystemKind::Passive, model, 0.0);
        let mut last = 0.0;
        for u in [0.0, 0.5, 1.0, 2.25] {
            let rows = dyno(&cfg, DynoElement::MrDamper, stroke, &[u]).unwrap();
            assert_eq!(rows.len(), 6001);
            let w = loop_work(&rows, 2000);
            assert!(w > last, "{model} at {u} V: {w} J after {last} J");
            last = w;
        }
        // At the top voltage the loop holds the yield force over the stroke: more than
        // 2 α z_max 2 A, nearly.
        let bw = qvm_core::model::BoucWen::SPENCER_1997;
        let yield_force = (bw.alpha[0] + bw.alpha[1] * 2.25) * bw.z_max();
        assert!(last > 0.8 * yield_force * 4.0 * 0.05, "{model}: {last} J");
    }
}

#[test]
fn a_run_on_the_mr_damper_keeps_its_energy_account_and_weight() {
    for (system, model, u) in [
        (SystemKind::Passive, "bouc-wen", 1.0),
        (SystemKind::Passive, "tanh", 2.25),
        (SystemKind::SemiActive, "bouc-wen", 0.0),
        (SystemKind::SemiActive, "tanh", 0.0),
    ] {
        let cfg = on_mr(system, model, u);
        let run = simulate(&cfg).unwrap();
        assert!(run.summary.status.is_success(), "{system:?} {model}");
        let e = run.summary.actuator.unwrap();
        assert!((e.energy - (e.injected - e.dissipated)).abs() < 1e-9 * e.dissipated);
        // Hysteresis and the accumulator return a little energy; the damper dissipates.
        assert!(
            e.injected < 0.01 * e.dissipated,
            "{system:?} {model}: {e:?}"
        );
        let w = u / MrDamper::MAX_VOLTAGE;
        for s in &run.samples {
            assert!((0.0..=1.0).contains(&s.device_on), "{s:?}");
            if system == SystemKind::Passive {
                assert!((s.device_on - w).abs() < 1e-12, "the fixed voltage: {s:?}");
            }
        }
        // The kept states give the same samples.
        let states = simulate_states(&cfg).unwrap();
        assert_eq!(states.derive(&cfg).unwrap().0, run.samples);
    }
}

#[test]
fn the_objective_on_the_mr_damper_converges_with_the_tolerance() {
    for (system, model) in [
        (SystemKind::Passive, "bouc-wen"),
        (SystemKind::SemiActive, "tanh"),
    ] {
        let cfg = on_mr(system, model, 0.0);
        let f = objective(&cfg).unwrap().objective;
        let mut fine = cfg.clone();
        fine.solver = fine.solver.rtol(1e-10).atol(1e-13);
        let f_fine = objective(&fine).unwrap().objective;
        assert!(
            (f - f_fine).abs() < 1e-5 * f_fine,
            "{system:?} {model}: {f} against {f_fine}"
        );
    }
}

#[test]
fn the_voltage_changes_the_passive_run_and_the_command_the_semi_active() {
    let soft = objective(&on_mr(SystemKind::Passive, "bouc-wen", 0.0)).unwrap();
    let hard = objective(&on_mr(SystemKind::Passive, "bouc-wen", 2.25)).unwrap();
    assert!(hard.objective > 1.5 * soft.objective, "{soft:?} {hard:?}");
    let semi = simulate(&on_mr(SystemKind::SemiActive, "bouc-wen", 0.0)).unwrap();
    let weights: Vec<f64> = semi.samples.iter().map(|s| s.device_on).collect();
    assert!(weights.iter().any(|&w| w > 0.99) && weights.iter().any(|&w| w < 0.01));
}

#[test]
fn the_mr_damper_is_refused_where_it_does_not_fit() {
    let refused = |cfg: SimulationConfig, field: &str| {
        let e = cfg.validated().unwrap_err();
        assert_eq!(e.field(), field, "{e}");
    };
    refused(on_mr(SystemKind::Active, "tanh", 0.0), "mr_damper");
    refused(on_mr(SystemKind::SemiActive, "tanh", 1.0), "mr_voltage");
    // An on-off law that switches on the body's acceleration would slide through the filter.
    for law in ["add", "sh-add"] {
        refused(
            with_law(on_mr(SystemKind::SemiActive, "tanh", 0.0), law),
            "mr_damper",
        );
    }
    let mut limited = with_law(on_mr(SystemKind::SemiActive, "tanh", 0.0), "skyhook-on-off");
    limited.actuator.force_limit = 100.0;
    refused(limited, "force_limit");
    let mut lag = on_mr(SystemKind::SemiActive, "tanh", 0.0);
    lag.actuator.lag = 0.01;
    refused(lag, "lag");
    let mut range = on_mr(SystemKind::SemiActive, "tanh", 0.0);
    range.damper.c_max = Some(5000.0);
    refused(range, "c_max");
    let cfg = on_mr(SystemKind::Passive, "tanh", 0.0);
    assert_eq!(
        cfg.linearisation().unwrap_err().field(),
        "mr_damper",
        "no linear model holds it"
    );
}

#[test]
fn the_mr_damper_reads_no_passive_damping_and_the_dyno_no_fixed_voltage() {
    let cfg = on_mr(SystemKind::Passive, "bouc-wen", 0.0);
    assert!(cfg.vehicle_fields().iter().all(|k| !k.starts_with("csh")));
    let fixed = on_mr(SystemKind::Passive, "bouc-wen", 1.0);
    let e = dyno(&fixed, DynoElement::MrDamper, Stroke::default(), &[]).unwrap_err();
    assert_eq!(e.field(), "mr_voltage", "{e}");
}

#[test]
fn the_dyno_refuses_a_stroke_it_cannot_drive() {
    let cfg = on_mr(SystemKind::Passive, "bouc-wen", 0.0);
    let long = Stroke {
        cycles: 101.0,
        ..Stroke::default()
    };
    let e = dyno(&cfg, DynoElement::MrDamper, long, &[]).unwrap_err();
    assert_eq!(e.field(), "cycles", "{e}");
    // Every element: a stroke beyond a suspension's, or too fast for a dyno.
    for stroke in [
        Stroke {
            amplitude: 11.0,
            ..Stroke::default()
        },
        Stroke {
            frequency: 400.0,
            ..Stroke::default()
        },
    ] {
        let e = dyno(
            &SimulationConfig::default(),
            DynoElement::Damper,
            stroke,
            &[],
        )
        .unwrap_err();
        assert!(["amplitude", "frequency"].contains(&e.field()), "{e}");
    }
}

#[test]
fn a_comparison_keeps_the_mr_damper_where_it_fits() {
    let cfg = on_mr(SystemKind::Passive, "tanh", 1.0);
    assert_eq!(
        cfg.for_system(SystemKind::Passive).hardware.mr_damper,
        cfg.hardware.mr_damper
    );
    let semi = cfg.for_system(SystemKind::SemiActive);
    assert_eq!(semi.hardware.mr_damper.unwrap().voltage, None);
    assert!(semi.validated().is_ok());
    let active = cfg.for_system(SystemKind::Active);
    assert!(active.hardware.mr_damper.is_none());
    assert!(active.validated().is_ok());
}

#[test]
fn an_on_off_law_switches_the_voltage_between_its_ends_at_located_crossings() {
    for model in ["tanh", "bouc-wen"] {
        let cfg = with_law(on_mr(SystemKind::SemiActive, model, 0.0), "skyhook-on-off");
        let r = simulate(&cfg).unwrap();
        assert!(
            r.summary.status.is_success(),
            "{model}: {:?}",
            r.summary.status
        );
        assert!(r.summary.switches > 10, "{model}: {}", r.summary.switches);
        // Each switch lands where ż_s (ż_s - ż_u) changes sign: at every output sample the
        // command's filter heads for the end the product there asks for.
        let mut heading = 0;
        for (a, b) in r.samples.iter().zip(&r.samples[1..]) {
            let p = a.body_velocity * (a.body_velocity - a.wheel_velocity);
            let q = b.body_velocity * (b.body_velocity - b.wheel_velocity);
            // (Where the voltage has settled at its end, it moves at the tolerance's level.)
            let moving = (b.device_on - a.device_on).abs() > 1e-6;
            if moving && p.abs() > 1e-4 && q.abs() > 1e-4 && p.signum() == q.signum() {
                let rising = b.device_on > a.device_on;
                assert_eq!(rising, p > 0.0, "{model} at t = {}", a.t);
                heading += 1;
            }
        }
        assert!(heading > r.samples.len() / 4, "{model}: {heading}");
    }
}

#[test]
fn a_sampled_on_off_law_decides_at_its_samples_alone_and_converges_to_the_continuous() {
    let continuous = with_law(on_mr(SystemKind::SemiActive, "tanh", 0.0), "skyhook-on-off");
    let f = objective(&continuous).unwrap().objective;
    let mut last = f64::INFINITY;
    for rate in [250.0, 1000.0, 4000.0] {
        let mut cfg = continuous.clone();
        cfg.actuator.sample_rate = Some(rate);
        cfg.dt_out = 0.25 / rate;
        let r = simulate(&cfg).unwrap();
        assert!(r.summary.status.is_success());
        assert!(r.summary.switches > 10, "{rate}: {}", r.summary.switches);
        // Between two samples the filter heads for one end: its voltage moves one way.
        for held in r.samples.chunks(4) {
            let steps: Vec<f64> = held
                .windows(2)
                .map(|w| w[1].device_on - w[0].device_on)
                .collect();
            let moves = |up: bool| {
                steps
                    .iter()
                    .all(|d| if up { *d > -1e-9 } else { *d < 1e-9 })
            };
            assert!(
                moves(true) || moves(false),
                "{rate} at t = {}: {steps:?}",
                held[0].t
            );
        }
        let gap = (objective(&cfg).unwrap().objective - f).abs();
        assert!(gap < last, "{rate}: {gap} after {last}");
        last = gap;
    }
    assert!(last < 1e-2 * f, "{last}");
}

#[test]
fn a_continuous_groundhook_on_the_mr_damper_chatters_and_says_so() {
    let cfg = with_law(
        on_mr(SystemKind::SemiActive, "tanh", 0.0),
        "groundhook-on-off",
    );
    let r = objective(&cfg).unwrap();
    assert!(
        matches!(r.status, qvm_core::ode::SolverStatus::Chattering { .. }),
        "{:?}",
        r.status
    );
    let mut sampled = cfg;
    sampled.actuator.sample_rate = Some(1000.0);
    assert!(objective(&sampled).unwrap().status.is_success());
}
