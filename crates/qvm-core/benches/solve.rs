//! Criterion benchmarks: one solve of each system (all samples, and the states only), one
//! objective evaluation, one Hooke-Jeeves run, and the 101 x 57 objective landscape on 1 and 2
//! threads.

use criterion::{criterion_group, criterion_main, Criterion};
use qvm_core::batch::objective_grid;
use qvm_core::optimize::{hooke_jeeves, HookeJeevesOptions};
use qvm_core::paper::gain_objective;
use qvm_core::{objective, simulate, simulate_states, SimulationConfig, SystemKind};
use std::hint::black_box;

fn systems(c: &mut Criterion) {
    let mut g = c.benchmark_group("simulate_4s_1ms");
    for system in [
        SystemKind::PassiveLinear,
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
    ] {
        let cfg = SimulationConfig {
            system,
            ..Default::default()
        };
        g.bench_function(system.name(), |b| {
            b.iter(|| simulate(black_box(&cfg)).unwrap())
        });
        // The states only (what qvm_rs.simulate hands over).
        g.bench_function(format!("{}_states", system.name()), |b| {
            b.iter(|| simulate_states(black_box(&cfg)).unwrap())
        });
    }
    g.finish();
}

fn optimisation(c: &mut Criterion) {
    let cfg = SimulationConfig {
        system: SystemKind::Active,
        ..Default::default()
    };
    c.bench_function("objective_active", |b| {
        b.iter(|| objective(black_box(&cfg)).unwrap().objective)
    });
    c.bench_function("hooke_jeeves_active_from_2500_1400", |b| {
        b.iter(|| {
            let f = gain_objective(&cfg);
            let mut obj = |x: &[f64]| f(x);
            hooke_jeeves(
                &mut obj,
                &[2500.0, 1400.0],
                &qvm_core::paper::gain_box(),
                &HookeJeevesOptions::default(),
                None,
            )
            .unwrap()
        })
    });
    let bs: Vec<f64> = (0..101).map(|i| 50.0 * i as f64).collect();
    let bu: Vec<f64> = (0..57).map(|j| 50.0 * j as f64).collect();
    let mut g = c.benchmark_group("landscape_101x57");
    g.sample_size(10);
    for threads in [1, 2] {
        g.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| objective_grid(&cfg, &bs, &bu, Some(threads)).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, systems, optimisation);
criterion_main!(benches);
