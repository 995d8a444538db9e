//! The paper's gain grid alone and in SIMD lanes, side by side (benchmarks/lanes.md):
//!
//! * `lanes_bench table POINTS ROUNDS`: the markdown table of per-point wall times on one
//!   thread, each round timing alone, 4 lanes and 8 lanes one after the other (the ratios are
//!   the medians of the rounds' ratios), with the lanes' occupancy;
//! * `lanes_bench one WIDTH SYSTEM POINTS`: one pass, for callgrind's instruction counts.

use qvm_core::ode::LaneWidth;
use qvm_core::{objectives, SimulationConfig, SystemKind};
use std::time::Instant;

/// A square gain grid over the paper's box, `points` at most.
fn grid(system: SystemKind, points: usize) -> Vec<SimulationConfig> {
    let side = (points as f64).sqrt().floor().max(2.0) as usize;
    let base = SimulationConfig {
        system,
        ..Default::default()
    };
    let at = |i: usize| 5000.0 * i as f64 / (side - 1) as f64;
    (0..side * side)
        .map(|k| base.with_law_values(&[at(k / side), at(k % side)]))
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: usize| args.get(i).map_or(d, |a| a.parse().expect("a number"));
    match args.first().map(String::as_str) {
        Some("one") => {
            let width: LaneWidth = args[1].parse().expect("a width");
            let system: SystemKind = args[2].parse().expect("a system");
            let cfgs = grid(system, num(3, 2500));
            let (r, _) = objectives(&cfgs, width);
            let f: f64 = r.iter().map(|s| s.as_ref().unwrap().objective).sum();
            println!("{} points, sum of f {f}", cfgs.len());
        }
        _ => {
            let (points, rounds) = (num(1, 10_000), num(2, 5));
            println!("| system | points | alone, µs/point | 4 lanes, µs/point | 8 lanes, µs/point | 4 lanes / alone | 8 lanes / alone | occupancy (4 / 8) |");
            println!("|---|---|---|---|---|---|---|---|");
            for system in [
                SystemKind::Active,
                SystemKind::Passive,
                SystemKind::SemiActive,
            ] {
                let cfgs = grid(system, points);
                let n = cfgs.len() as f64;
                let mut t = [Vec::new(), Vec::new(), Vec::new()];
                let (mut r4, mut r8, mut occ) = (Vec::new(), Vec::new(), [0.0; 2]);
                for _ in 0..rounds {
                    let mut per = [0.0; 3];
                    for (j, width) in [LaneWidth::One, LaneWidth::Four, LaneWidth::Eight]
                        .into_iter()
                        .enumerate()
                    {
                        let start = Instant::now();
                        let (_, used) = objectives(&cfgs, width);
                        per[j] = start.elapsed().as_secs_f64() / n;
                        if j > 0 {
                            occ[j - 1] = used.share();
                        }
                    }
                    for j in 0..3 {
                        t[j].push(per[j]);
                    }
                    r4.push(per[1] / per[0]);
                    r8.push(per[2] / per[0]);
                }
                let [a, b, c] = t.map(median);
                println!(
                    "| {} | {} | {:.1} | {:.1} | {:.1} | {:.2}x | {:.2}x | {:.3} / {:.3} |",
                    system.name(),
                    cfgs.len(),
                    a * 1e6,
                    b * 1e6,
                    c * 1e6,
                    median(r4),
                    median(r8),
                    occ[0],
                    occ[1]
                );
            }
        }
    }
}
