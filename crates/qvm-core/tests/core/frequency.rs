//! Frequency response against the closed-form transmissibility, simulation and undamped modes.

use approx::assert_relative_eq;
use nalgebra::Complex;
use qvm_core::analysis::frequency::{frequency_response, modes};
use qvm_core::road::Sine;
use qvm_core::{simulate, Gains, RoadInput, SimulationConfig, SolverOptions, SystemKind, Vehicle};
use std::f64::consts::PI;

#[test]
fn passive_linear_gains_match_the_closed_form_transmissibility() {
    let v = Vehicle::paper();
    let f: Vec<f64> = (1..=60).map(|i| 0.05 * 1.12f64.powi(i)).collect();
    let r = frequency_response(SystemKind::PassiveLinear, &v, Gains::paper_best(), &f).unwrap();
    for p in &r {
        let w = 2.0 * PI * p.f;
        let k = Complex::new(v.ks, w * v.csh);
        let d = (k + v.kt - v.mu * w * w) * (k - v.ms * w * w) - k * k;
        let zs = k * v.kt / d;
        let zu = (k - v.ms * w * w) * v.kt / d;
        assert_relative_eq!(
            p.body_displacement.re,
            zs.re,
            epsilon = 1e-9 * zs.norm().max(1e-12)
        );
        assert_relative_eq!(
            p.body_displacement.im,
            zs.im,
            epsilon = 1e-9 * zs.norm().max(1e-12)
        );
        assert_relative_eq!(
            (p.suspension_travel - (zs - zu)).norm(),
            0.0,
            epsilon = 1e-9 * (zs - zu).norm()
        );
        assert_relative_eq!(
            (p.tire_force - (zu - 1.0) * v.kt).norm(),
            0.0,
            epsilon = 1e-9 * v.kt
        );
        assert_relative_eq!(
            p.body_acceleration.norm(),
            w * w * zs.norm(),
            max_relative = 1e-12
        );
    }
}

#[test]
fn gains_match_the_steady_state_of_a_simulated_sine() {
    let v = Vehicle::paper();
    for kind in [SystemKind::PassiveLinear, SystemKind::Active] {
        for f in [0.8, 2.5, 9.0] {
            let amp = 1e-3;
            let w = 2.0 * PI * f;
            let cfg = SimulationConfig {
                system: kind,
                road: RoadInput::Sine(Sine::new(amp, w, 0.0).unwrap()),
                t_end: 40.0,
                dt_out: 1.0 / (f * 64.0),
                solver: SolverOptions::default().rtol(1e-9).atol(1e-13),
                ..Default::default()
            };
            let run = simulate(&cfg).unwrap();
            let tail: Vec<_> = run
                .samples
                .iter()
                .filter(|s| s.t > 40.0 - 4.0 / f)
                .collect();
            // Half the peak-to-peak swing: the active model's quadratic tire term adds a small
            // mean offset that the linear response does not have.
            let peak = |g: fn(&qvm_core::Sample) -> f64| {
                let hi = tail.iter().map(|s| g(s)).fold(f64::NEG_INFINITY, f64::max);
                let lo = tail.iter().map(|s| g(s)).fold(f64::INFINITY, f64::min);
                0.5 * (hi - lo)
            };
            let h = &frequency_response(kind, &v, Gains::paper_best(), &[f]).unwrap()[0];
            assert_relative_eq!(
                peak(|s| s.body_displacement),
                h.body_displacement.norm() * amp,
                max_relative = 0.005
            );
            assert_relative_eq!(
                peak(|s| s.suspension_travel),
                h.suspension_travel.norm() * amp,
                max_relative = 0.005
            );
            assert_relative_eq!(
                peak(|s| s.tire_force),
                h.tire_force.norm() * amp,
                max_relative = 0.005
            );
        }
    }
}

#[test]
fn natural_frequencies_tend_to_the_undamped_formula() {
    let mut v = Vehicle::paper();
    v.csh = 1e-6;
    let m = modes(SystemKind::PassiveLinear, &v, Gains::paper_best()).unwrap();
    let a = v.ks / v.ms + (v.ks + v.kt) / v.mu;
    let disc = (a * a - 4.0 * v.ks * v.kt / (v.ms * v.mu)).sqrt();
    let w1 = ((a - disc) / 2.0).sqrt() / (2.0 * PI);
    let w2 = ((a + disc) / 2.0).sqrt() / (2.0 * PI);
    assert_relative_eq!(m[0].natural_frequency, w1, max_relative = 1e-9);
    assert_relative_eq!(m[1].natural_frequency, w2, max_relative = 1e-9);
    assert!(m[0].damping_ratio.abs() < 1e-8 && m[1].damping_ratio.abs() < 1e-8);
    // With the paper's damper both modes are damped; body bounce near 1-2 Hz, wheel hop higher.
    let d = modes(
        SystemKind::PassiveLinear,
        &Vehicle::paper(),
        Gains::paper_best(),
    )
    .unwrap();
    assert!(d[0].damping_ratio > 0.1 && d[1].damping_ratio > 0.1);
    assert!(d[0].natural_frequency > 0.5 && d[0].natural_frequency < 3.0);
    assert!(d[1].natural_frequency > 8.0);
    assert!(modes(SystemKind::SemiActive, &v, Gains::paper_best()).is_err());
    assert!(frequency_response(SystemKind::Active, &v, Gains::paper_best(), &[-1.0]).is_err());
}
