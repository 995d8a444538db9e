//! Parallel evaluation gives the one-at-a-time results, whatever the thread count.

use qvm_core::batch::{objective_grid, simulate_many};
use qvm_core::paper::gain_objective;
use qvm_core::{simulate, Gains, SimulationConfig, SystemKind};

#[test]
fn grid_equals_one_at_a_time_for_any_thread_count() {
    for system in [SystemKind::Active, SystemKind::SemiActive] {
        let cfg = SimulationConfig {
            system,
            ..Default::default()
        };
        let bs = [0.0, 700.0, 2100.0, 5000.0];
        let bu = [0.0, 1400.0, 2800.0];
        let one = objective_grid(&cfg, &bs, &bu, Some(1)).unwrap();
        let two = objective_grid(&cfg, &bs, &bu, Some(2)).unwrap();
        let three = objective_grid(&cfg, &bs, &bu, Some(3)).unwrap();
        assert_eq!(one, two);
        assert_eq!(one, three);
        assert_eq!(one.failures, 0);
        let f = gain_objective(&cfg);
        for (i, b_s) in bs.iter().enumerate() {
            for (j, b_u) in bu.iter().enumerate() {
                assert_eq!(one.at(i, j).to_bits(), f(&[*b_s, *b_u]).to_bits());
            }
        }
        let (i, j, fmin) = one.argmin().unwrap();
        assert!(one.f.iter().all(|v| *v >= fmin));
        assert_eq!(one.at(i, j), fmin);
    }
    let cfg = SimulationConfig::default();
    assert!(objective_grid(&cfg, &[], &[1.0], None).is_err());
    assert!(objective_grid(&cfg, &[-1.0], &[1.0], None).is_err());
    assert!(objective_grid(&cfg, &[1.0], &[1.0], Some(0)).is_err());
}

#[test]
fn simulate_many_keeps_order_and_values() {
    let configs: Vec<SimulationConfig> = [(100.0, 200.0), (841.0, 2512.0), (3000.0, 10.0)]
        .iter()
        .map(|&(bs, bu)| SimulationConfig {
            system: SystemKind::SemiActive,
            law: qvm_core::model::laws::LawSpec::skyhook(Gains { bs, bu }),
            ..Default::default()
        })
        .collect();
    let many = simulate_many(&configs, Some(2)).unwrap();
    for (cfg, run) in configs.iter().zip(many) {
        assert_eq!(run.unwrap(), simulate(cfg).unwrap());
    }
    let bad = vec![SimulationConfig {
        t_end: -1.0,
        ..Default::default()
    }];
    assert!(simulate_many(&bad, None).unwrap()[0].is_err());
}
