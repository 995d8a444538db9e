//! Side-by-side wall time of a gain grid's objectives alone and in lanes, one thread
//! (benchmarks/lanes.md): `cargo run --release --example lanes_timing -- [points] [rounds]`.

use qvm_core::ode::LaneWidth;
use qvm_core::{objective, objectives, SimulationConfig, SystemKind};
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let points: usize = args.next().map_or(10_000, |a| a.parse().unwrap());
    let rounds: usize = args.next().map_or(3, |a| a.parse().unwrap());
    let side = (points as f64).sqrt().round() as usize;
    println!("| system | points | alone, µs/point | lanes (4), µs/point | lanes (8), µs/point | 4 / alone | 8 / alone | occupancy (4) |");
    println!("|---|---|---|---|---|---|---|---|");
    for system in [
        SystemKind::Active,
        SystemKind::Passive,
        SystemKind::SemiActive,
    ] {
        let base = SimulationConfig {
            system,
            ..Default::default()
        };
        let cfgs: Vec<SimulationConfig> = (0..side * side)
            .map(|k| {
                let (i, j) = (k / side, k % side);
                if system.uses_gains() {
                    base.with_law_values(&[
                        5000.0 * i as f64 / (side - 1) as f64,
                        5000.0 * j as f64 / (side - 1) as f64,
                    ])
                } else {
                    base.clone()
                }
            })
            .collect();
        let n = cfgs.len() as f64;
        let (mut alone, mut four, mut eight, mut occ) = (Vec::new(), Vec::new(), Vec::new(), 0.0);
        for _ in 0..rounds {
            let t = Instant::now();
            let a: Vec<f64> = cfgs
                .iter()
                .map(|c| objective(c).unwrap().objective)
                .collect();
            alone.push(t.elapsed().as_secs_f64() / n);
            let t = Instant::now();
            let (l, used) = objectives(&cfgs, LaneWidth::Four);
            four.push(t.elapsed().as_secs_f64() / n);
            occ = used.share();
            let t = Instant::now();
            let (l8, _) = objectives(&cfgs, LaneWidth::Eight);
            eight.push(t.elapsed().as_secs_f64() / n);
            for ((x, y), z) in a.iter().zip(&l).zip(&l8) {
                assert_eq!(x.to_bits(), y.as_ref().unwrap().objective.to_bits());
                assert_eq!(x.to_bits(), z.as_ref().unwrap().objective.to_bits());
            }
        }
        let med = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let (a, f, e) = (med(&mut alone), med(&mut four), med(&mut eight));
        println!(
            "| {} | {} | {:.2} | {:.2} | {:.2} | {:.3} | {:.3} | {:.3} |",
            system.name(),
            cfgs.len(),
            a * 1e6,
            f * 1e6,
            e * 1e6,
            f / a,
            e / a,
            occ
        );
    }
}
