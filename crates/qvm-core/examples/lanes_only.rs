use qvm_core::ode::LaneWidth;
use qvm_core::{objective, objectives, SimulationConfig, SystemKind};
fn main() {
    let mode = std::env::args().nth(1).unwrap();
    let base = SimulationConfig {
        system: SystemKind::Active,
        ..Default::default()
    };
    let cfgs: Vec<_> = (0..2500)
        .map(|k| base.with_law_values(&[100.0 + k as f64, 2512.0]))
        .collect();
    let mut s = 0.0;
    for _ in 0..1 {
        if mode == "alone" {
            for c in &cfgs {
                s += objective(c).unwrap().objective;
            }
        } else {
            let (r, _) = objectives(&cfgs, LaneWidth::Four);
            for x in r {
                s += x.unwrap().objective;
            }
        }
    }
    println!("{s}");
}
