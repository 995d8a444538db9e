//! Physics checks of the four systems.

use approx::assert_relative_eq;
use qvm_core::model::QuarterCar;
use qvm_core::road::{Flat, Road, RoadInput};
use qvm_core::{
    simulate, Gains, QvmError, Sample, SimulationConfig, SolverOptions, SolverStatus, SystemKind,
    Vehicle,
};

fn max_real_eigenvalue(kind: SystemKind, gains: Gains) -> f64 {
    let car = QuarterCar::new(kind, Vehicle::paper(), gains, &Flat);
    let (a, _) = car.linearisation().unwrap();
    a.complex_eigenvalues()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn active_sign_of_spec_is_stable_and_printed_sign_is_not() {
    let g = Gains::paper_best();
    let ours = max_real_eigenvalue(SystemKind::Active, g);
    let printed = max_real_eigenvalue(SystemKind::ActivePrintedSign, g);
    assert!(ours < -0.1, "active with +F_a on the body: max Re = {ours}");
    assert!(
        printed > 30.0 && printed < 36.0,
        "printed sign: max Re = {printed}"
    );
    // And the printed-sign run ends with a failure status instead of hanging.
    let run = simulate(&SimulationConfig {
        system: SystemKind::ActivePrintedSign,
        ..Default::default()
    })
    .unwrap();
    assert!(matches!(run.summary.status, SolverStatus::Diverged { .. }));
    assert!(run.summary.t_final < 4.0);
    assert!(run
        .samples
        .iter()
        .all(|s| s.values().iter().all(|v| v.is_finite())));
}

/// Fixed-step RK4 of the semi-active system that evaluates the switching rule at every stage
/// (it chatters across the surface). Returns (t, ż_s) samples every `every` steps.
fn rk4_semi_active(gains: Gains, h: f64, t_end: f64, every: usize) -> Vec<(f64, f64)> {
    let v = Vehicle::paper();
    let road = RoadInput::double_bump();
    let f = |t: f64, x: [f64; 4]| -> [f64; 4] {
        let d = x[0] - x[1];
        let rel = x[2] - x[3];
        let delta = x[1] - road.height(t);
        let fs = v.ks1 * d + v.ks2 * d * d * d;
        let ft = v.kt1 * delta + v.kt2 * delta * delta - v.kt3 * delta * delta * delta;
        let fsh = v.csh1 * rel + v.csh2 * rel * rel.abs();
        let fa = -gains.bs * x[2] + gains.bu * x[3];
        let body = if fa * fsh <= 0.0 { fa } else { -fsh };
        [x[2], x[3], (-fs + body) / v.ms, (fs - body - ft) / v.mu]
    };
    let n = (t_end / h).round() as usize;
    let mut x = [0.0; 4];
    let mut out = Vec::with_capacity(n / every + 1);
    for i in 0..n {
        let t = i as f64 * h;
        if i % every == 0 {
            out.push((t, x[2]));
        }
        let k1 = f(t, x);
        let y2: [f64; 4] = std::array::from_fn(|j| x[j] + 0.5 * h * k1[j]);
        let k2 = f(t + 0.5 * h, y2);
        let y3: [f64; 4] = std::array::from_fn(|j| x[j] + 0.5 * h * k2[j]);
        let k3 = f(t + 0.5 * h, y3);
        let y4: [f64; 4] = std::array::from_fn(|j| x[j] + h * k3[j]);
        let k4 = f(t + h, y4);
        x = std::array::from_fn(|j| x[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
    }
    out
}

fn peak(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> f64 {
    samples.iter().map(|s| f(s).abs()).fold(0.0, f64::max)
}

fn run(kind: SystemKind, gains: Gains, rtol: f64) -> qvm_core::Simulation {
    simulate(&SimulationConfig {
        system: kind,
        law: qvm_core::model::laws::LawSpec::skyhook(gains),
        solver: SolverOptions::default().rtol(rtol).atol(rtol * 1e-3),
        ..Default::default()
    })
    .unwrap()
}

#[test]
fn semi_active_slides_soundly_at_two_gain_sets() {
    for gains in [Gains::paper_best(), Gains::new(2500.0, 1400.0).unwrap()] {
        let mut peaks = Vec::new();
        for rtol in [1e-6, 1e-9] {
            let semi = run(SystemKind::SemiActive, gains, rtol);
            let passive = run(SystemKind::Passive, gains, rtol);
            let s = &semi.summary;
            assert!(s.status.is_success(), "{:?}", s.status);
            assert!(
                s.stats.nfev <= 3 * passive.summary.stats.nfev,
                "semi-active {} vs passive {} evaluations",
                s.stats.nfev,
                passive.summary.stats.nfev
            );
            // Never injects power: D (ż_s - ż_u) <= 0 in ON, OFF and sliding.
            for smp in &semi.samples {
                let power = smp.device_force * (smp.body_velocity - smp.wheel_velocity);
                assert!(
                    power <= 1e-9,
                    "power {power} at t = {} (on = {})",
                    smp.t,
                    smp.device_on
                );
            }
            // Sliding samples are locked and carry a weight strictly inside (0, 1).
            let sliding: Vec<_> = semi
                .samples
                .iter()
                .filter(|s| s.device_on > 0.0 && s.device_on < 1.0)
                .collect();
            assert!(!sliding.is_empty());
            for smp in sliding {
                assert_eq!(smp.body_velocity, smp.wheel_velocity);
                assert_relative_eq!(
                    smp.body_acceleration,
                    smp.wheel_acceleration,
                    epsilon = 1e-9
                );
            }
            peaks.push(peak(&semi.samples, |s| s.body_acceleration));
        }
        assert_relative_eq!(peaks[0], peaks[1], max_relative = 0.005);

        // Chattering fixed-step RK4 reference. Both sides are compared on one 50 µs grid, with
        // the acceleration as the central difference of the body velocity (which averages the
        // reference's chatter and treats the jumps at ON/OFF switches alike on both sides).
        let h = 2e-6;
        let every = 25;
        let dt = h * every as f64;
        let reference = rk4_semi_active(gains, h, 4.0, every);
        let fine = simulate(&SimulationConfig {
            system: SystemKind::SemiActive,
            law: qvm_core::model::laws::LawSpec::skyhook(gains),
            dt_out: dt,
            solver: SolverOptions::default().rtol(1e-9).atol(1e-12),
            ..Default::default()
        })
        .unwrap();
        let ours: Vec<(f64, f64)> = fine
            .samples
            .iter()
            .map(|s| (s.t, s.body_velocity))
            .collect();
        let averaged_peak = |v: &[(f64, f64)]| {
            v.windows(3)
                .map(|w| ((w[2].1 - w[0].1) / (2.0 * dt)).abs())
                .fold(0.0, f64::max)
        };
        let n = reference.len().min(ours.len());
        let worst = (0..n)
            .map(|i| {
                assert!((reference[i].0 - ours[i].0).abs() < 1e-9);
                (reference[i].1 - ours[i].1).abs()
            })
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-4,
            "body velocity differs from the RK4 reference by {worst} m/s"
        );
        assert_relative_eq!(
            averaged_peak(&ours[..n]),
            averaged_peak(&reference[..n]),
            max_relative = 0.005
        );
    }
}

#[test]
fn semi_active_slides_three_times_at_the_paper_optimum() {
    let semi = run(SystemKind::SemiActive, Gains::paper_best(), 1e-8);
    assert_eq!(semi.summary.slides, 3);
    assert!(semi.summary.sliding_time > 0.01 && semi.summary.sliding_time < 0.2);
}

fn energy(v: &Vehicle, kind: SystemKind, s: &Sample) -> f64 {
    let (d, delta) = (s.suspension_travel, s.tire_deflection);
    let kinetic = 0.5 * v.ms * s.body_velocity.powi(2) + 0.5 * v.mu * s.wheel_velocity.powi(2);
    let potential = match kind {
        SystemKind::PassiveLinear => 0.5 * v.ks * d * d + 0.5 * v.kt * delta * delta,
        _ => {
            0.5 * v.ks1 * d * d
                + 0.25 * v.ks2 * d.powi(4)
                + 0.5 * v.kt1 * delta * delta
                + v.kt2 * delta.powi(3) / 3.0
                - 0.25 * v.kt3 * delta.powi(4)
        }
    };
    kinetic + potential
}

#[test]
fn passive_systems_never_gain_energy_on_a_flat_road() {
    let v = Vehicle::paper();
    for kind in [SystemKind::PassiveLinear, SystemKind::Passive] {
        let r = simulate(&SimulationConfig {
            system: kind,
            road: RoadInput::Flat,
            y0: [0.05, -0.01, 0.3, -0.5],
            t_end: 3.0,
            solver: SolverOptions::default().rtol(1e-9).atol(1e-12),
            ..Default::default()
        })
        .unwrap();
        let e: Vec<f64> = r.samples.iter().map(|s| energy(&v, kind, s)).collect();
        assert!(e[0] > 1.0);
        for w in e.windows(2) {
            assert!(
                w[1] <= w[0] + 1e-9 * e[0],
                "energy rose from {} to {}",
                w[0],
                w[1]
            );
        }
        assert!(e.last().unwrap() < &(0.01 * e[0]), "the damper dissipates");
    }
}

#[test]
fn contact_force_and_outputs_follow_the_spec() {
    let r = run(SystemKind::Passive, Gains::paper_best(), 1e-6);
    let v = Vehicle::paper();
    let road = RoadInput::double_bump();
    for s in r.samples.iter().step_by(97) {
        assert_relative_eq!(s.contact_force, 9.81 * 334.0 - s.tire_force, epsilon = 1e-9);
        assert_relative_eq!(s.road, road.height(s.t), epsilon = 1e-15);
        let d = s.suspension_travel;
        let fs = v.ks1 * d + v.ks2 * d.powi(3);
        let a_s = (-fs + s.device_force) / v.ms;
        assert_relative_eq!(s.body_acceleration, a_s, epsilon = 1e-9);
    }
    // The linear passive tire pulls on the road on the paper's second bump; report it.
    let lin = run(SystemKind::PassiveLinear, Gains::paper_best(), 1e-6);
    let loss = lin.summary.contact_loss;
    assert!(loss.episodes >= 1 && loss.total_time > 0.0);
    let first = loss.first_time.unwrap();
    let before = lin
        .samples
        .iter()
        .filter(|s| s.t < first - 2e-3)
        .all(|s| s.contact_force >= 0.0);
    assert!(before);
    let just_after = lin.samples.iter().find(|s| s.t > first + 1e-3).unwrap();
    assert!(just_after.contact_force < 0.0);
}

/// Episodes of `F_z < 0` and their total time from a sampled contact force.
fn sampled_contact_loss(samples: &[Sample]) -> (usize, f64) {
    let mut episodes = 0;
    let mut time = 0.0;
    for w in samples.windows(2) {
        if w[1].contact_force < 0.0 {
            time += w[1].t - w[0].t;
            if w[0].contact_force >= 0.0 {
                episodes += 1;
            }
        }
    }
    (episodes, time)
}

#[test]
fn contact_loss_report_agrees_with_a_finely_sampled_contact_force() {
    // The solver probes the contact force at the interior stages of each step and locates the
    // sign changes on the dense output; a 10 us sampling of the trajectory is the reference.
    let mut checked = 0;
    for (kind, gains) in [
        (SystemKind::PassiveLinear, Gains::paper_best()),
        (SystemKind::Passive, Gains::paper_best()),
        (SystemKind::Active, Gains::new(0.0, 2800.0).unwrap()),
        (SystemKind::SemiActive, Gains::new(2500.0, 1400.0).unwrap()),
    ] {
        let cfg = SimulationConfig {
            system: kind,
            law: qvm_core::model::laws::LawSpec::skyhook(gains),
            dt_out: 1e-5,
            ..Default::default()
        };
        let r = qvm_core::simulate(&cfg).unwrap();
        let (episodes, time) = sampled_contact_loss(&r.samples);
        let loss = r.summary.contact_loss;
        assert_eq!(loss.episodes, episodes, "{kind:?}");
        assert!(
            (loss.total_time - time).abs() <= 2e-5 * episodes.max(1) as f64,
            "{kind:?}: {} vs {time}",
            loss.total_time
        );
        checked += episodes;
    }
    assert!(checked > 0, "no system lost contact: the check is empty");
}

#[test]
fn bad_input_names_the_field() {
    let base = SimulationConfig::default();
    let cases: Vec<(SimulationConfig, &str)> = vec![
        (
            SimulationConfig {
                t_end: 0.0,
                ..base.clone()
            },
            "t_end",
        ),
        (
            SimulationConfig {
                t_end: -1.0,
                ..base.clone()
            },
            "t_end",
        ),
        (
            SimulationConfig {
                t_end: f64::NAN,
                ..base.clone()
            },
            "t_end",
        ),
        (
            SimulationConfig {
                dt_out: 0.0,
                ..base.clone()
            },
            "dt_out",
        ),
        (
            SimulationConfig {
                y0: [0.0, f64::INFINITY, 0.0, 0.0],
                ..base.clone()
            },
            "y0[1]",
        ),
        (
            SimulationConfig {
                solver: base.solver.rtol(0.0),
                ..base.clone()
            },
            "rtol",
        ),
        (
            SimulationConfig {
                solver: base.solver.rtol(-1e-6),
                ..base.clone()
            },
            "rtol",
        ),
        (
            SimulationConfig {
                solver: base.solver.atol(f64::NAN),
                ..base.clone()
            },
            "atol",
        ),
        (
            SimulationConfig {
                solver: base.solver.max_step(0.0),
                ..base.clone()
            },
            "max_step",
        ),
        (
            SimulationConfig {
                solver: base.solver.first_step(-1.0),
                ..base.clone()
            },
            "first_step",
        ),
        (
            SimulationConfig {
                law: qvm_core::model::laws::LawSpec::skyhook(Gains { bs: -5.0, bu: 0.0 }),
                ..base.clone()
            },
            "bs",
        ),
        (
            SimulationConfig {
                law: qvm_core::model::laws::LawSpec::skyhook(Gains {
                    bs: 1.0,
                    bu: f64::NAN,
                }),
                ..base.clone()
            },
            "bu",
        ),
        (
            SimulationConfig {
                alpha: -1.0,
                ..base.clone()
            },
            "alpha",
        ),
    ];
    for (cfg, field) in cases {
        let err = simulate(&cfg).unwrap_err();
        assert_eq!(err.field(), field, "{err}");
        assert!(err.to_string().contains(field));
    }
    for name in Vehicle::field_names() {
        let mut v = Vehicle::paper();
        v.set(name, 1.0).unwrap();
        let bad = if matches!(name, "ms" | "mu" | "ks" | "ks1" | "kt" | "kt1") {
            0.0
        } else {
            -1.0
        };
        assert!(v.set(name, bad).is_err());
        let err = SimulationConfig {
            vehicle: {
                let mut w = Vehicle::paper();
                // Bypass `set` to check validation inside the run.
                match name {
                    "ms" => w.ms = bad,
                    "mu" => w.mu = bad,
                    "csh" => w.csh = bad,
                    "csh1" => w.csh1 = bad,
                    "csh2" => w.csh2 = bad,
                    "ks" => w.ks = bad,
                    "ks1" => w.ks1 = bad,
                    "ks2" => w.ks2 = bad,
                    "kt" => w.kt = bad,
                    "kt1" => w.kt1 = bad,
                    "kt2" => w.kt2 = bad,
                    _ => w.kt3 = bad,
                }
                w
            },
            ..base.clone()
        }
        .validated()
        .unwrap_err();
        assert!(matches!(err, QvmError::InvalidParameter { ref field, .. } if field == name));
    }
    assert!("semi".parse::<SystemKind>().is_err());
    assert!(Vehicle::paper().set("mass", 1.0).is_err());
}
