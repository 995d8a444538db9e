//! The semi-active optimum on the double bump at the defaults: each start, the optimum, its
//! replays and the halved interval, with the wall time (`cargo run --release --example
//! semi_active_optimum`).

use qvm_core::analysis::clairvoyant::SemiActiveClairvoyant;
use std::time::Instant;

fn main() {
    let t0 = Instant::now();
    let r = SemiActiveClairvoyant::default()
        .solve()
        .expect("the optimum");
    let wall = t0.elapsed();
    for s in &r.starts {
        println!(
            "{:<20} f_start={:.6} violation_start={:.2e} -> f={:.6} violation={:.2e}",
            s.label, s.f_start, s.violation_start, s.f, s.violation
        );
    }
    println!(
        "optimum f={:.6} from '{}', violation={:.2e}, iterations={}, linear replay f={:.6} (peak travel {:.5} m of {:.5}, min F_z {:.1} N), non-linear replay f={:.6}, at dt/2 f={:?}",
        r.f,
        r.best_start,
        r.violation,
        r.iterations,
        r.linear_replay.f,
        r.linear_replay.peak_travel,
        r.travel_limit.unwrap_or(f64::NAN),
        r.linear_replay.min_contact_force,
        r.nonlinear_replay.f,
        r.halved_f
    );
    println!("wall time {:.2} s", wall.as_secs_f64());
}
