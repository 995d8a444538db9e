//! Wall time of one objective evaluation of each switching run on the paper's double bump, for
//! `benchmarks/guards.md`: `cargo run --release -p qvm-core --example guard_cost`.
//! Prints `run,median_us,nfev` per run; the median is over 41 batches of 200 evaluations.

use qvm_core::model::laws::choose;
use qvm_core::{objective, SimulationConfig, SystemKind};
use std::time::Instant;

/// A run's name, system, law and law parameters.
type Case = (
    &'static str,
    SystemKind,
    Option<&'static str>,
    &'static [(&'static str, f64)],
);

fn main() {
    let cases: &[Case] = &[
        ("passive", SystemKind::Passive, None, &[]),
        (
            "semi-active skyhook (paper)",
            SystemKind::SemiActive,
            None,
            &[],
        ),
        (
            "semi-active skyhook (Table 2 tuned)",
            SystemKind::SemiActive,
            None,
            &[("bs", 2392.4560546875), ("bu", 2616.796875)],
        ),
        (
            "skyhook-on-off",
            SystemKind::SemiActive,
            Some("skyhook-on-off"),
            &[],
        ),
        (
            "groundhook-on-off",
            SystemKind::SemiActive,
            Some("groundhook-on-off"),
            &[],
        ),
        ("add", SystemKind::SemiActive, Some("add"), &[]),
        (
            "sh-add (alpha_x 0.1)",
            SystemKind::SemiActive,
            Some("sh-add"),
            &[],
        ),
        (
            "sh-add (alpha_x 0.2378)",
            SystemKind::SemiActive,
            Some("sh-add"),
            &[("alpha_x", 0.2378)],
        ),
    ];
    println!("run,median_us,nfev");
    for &(name, system, law, given) in cases {
        let choice = choose(system, law, given, None, None).unwrap();
        let cfg = SimulationConfig {
            system,
            law: choice.law,
            damper: choice.damper,
            ..Default::default()
        };
        let nfev = objective(&cfg).unwrap().stats.nfev;
        let mut batches: Vec<f64> = (0..41)
            .map(|_| {
                let start = Instant::now();
                for _ in 0..200 {
                    std::hint::black_box(objective(std::hint::black_box(&cfg)).unwrap());
                }
                start.elapsed().as_secs_f64() / 200.0 * 1e6
            })
            .collect();
        batches.sort_by(f64::total_cmp);
        println!("{name},{:.2},{nfev}", batches[20]);
    }
}
