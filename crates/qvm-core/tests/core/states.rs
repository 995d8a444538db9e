//! A run kept as its states derives exactly the samples of the streaming run.

use qvm_core::road::{Iso8608, RoadClass};
use qvm_core::{
    simulate, simulate_states, Actuator, Gains, ModeRecord, RoadInput, RunSummary, Sample,
    SimulationConfig, SolverOptions, SolverStatus, SystemKind, TireContact,
};

fn configs() -> Vec<(&'static str, SimulationConfig)> {
    let base = SimulationConfig::default();
    let iso = Iso8608::class(RoadClass::C, 15.0, 60.0, 3)
        .realise()
        .unwrap();
    vec![
        (
            "passive-linear",
            SimulationConfig {
                system: SystemKind::PassiveLinear,
                ..base.clone()
            },
        ),
        ("passive", base.clone()),
        (
            "active",
            SimulationConfig {
                system: SystemKind::Active,
                ..base.clone()
            },
        ),
        (
            "semi-active sliding",
            SimulationConfig {
                system: SystemKind::SemiActive,
                ..base.clone()
            },
        ),
        (
            "semi-active switching, unilateral tire",
            SimulationConfig {
                system: SystemKind::SemiActive,
                law: qvm_core::model::laws::LawSpec::skyhook(Gains::new(2500.0, 1400.0).unwrap()),
                tire_contact: TireContact::Unilateral,
                ..base.clone()
            },
        ),
        (
            "active, sampled and limited",
            SimulationConfig {
                system: SystemKind::Active,
                actuator: Actuator {
                    force_limit: 400.0,
                    sample_rate: Some(200.0),
                    ..Actuator::default()
                },
                ..base.clone()
            },
        ),
        (
            "semi-active with lag",
            SimulationConfig {
                system: SystemKind::SemiActive,
                actuator: Actuator {
                    lag: 0.01,
                    ..Actuator::default()
                },
                ..base.clone()
            },
        ),
        (
            "active on an ISO road",
            SimulationConfig {
                system: SystemKind::Active,
                road: RoadInput::from(iso.clone()),
                t_end: iso.duration(),
                dt_out: 0.003,
                ..base.clone()
            },
        ),
    ]
}

#[test]
fn derived_samples_equal_the_streamed_ones() {
    for (name, cfg) in configs() {
        let eager = simulate(&cfg).unwrap();
        let run = simulate_states(&cfg).unwrap();
        assert_eq!(run.t.len(), eager.samples.len(), "{name}");
        let (samples, effort) = run.derive(&cfg).unwrap();
        // Bit for bit: the same solve and the same output function.
        assert_eq!(samples, eager.samples, "{name}");
        assert_eq!(Some(effort), eager.summary.actuator, "{name}");
        assert_eq!(run.summary.actuator, None, "{name}");
        assert_eq!(
            RunSummary {
                actuator: None,
                ..eager.summary.clone()
            },
            run.summary,
            "{name}"
        );
        let n = run.t.len();
        for (k, s) in eager.samples.iter().enumerate().step_by(37) {
            assert_eq!(run.t[k], s.t);
            assert_eq!(run.states[k], s.body_displacement);
            assert_eq!(run.states[n + k], s.wheel_displacement);
            assert_eq!(run.states[2 * n + k], s.body_velocity);
            assert_eq!(run.states[3 * n + k], s.wheel_velocity);
        }
    }
}

#[test]
fn derived_rows_equal_the_streamed_samples() {
    for (name, cfg) in configs() {
        let eager = simulate(&cfg).unwrap();
        let run = simulate_states(&cfg).unwrap();
        let (block, effort) = run.record.derive_rows(&cfg, &run.t, &run.states).unwrap();
        let n = run.t.len();
        assert_eq!(block.len(), ModeRecord::DERIVED.len() * n, "{name}");
        assert_eq!(Some(effort), eager.summary.actuator, "{name}");
        // Each row is the column of the same name, bit for bit.
        for (row, k) in block.chunks_exact(n).zip(ModeRecord::DERIVED) {
            for (j, s) in eager.samples.iter().enumerate() {
                assert_eq!(
                    row[j].to_bits(),
                    s.values()[k].to_bits(),
                    "{name}: {} at t = {}",
                    Sample::NAMES[k],
                    s.t
                );
            }
        }
    }
}

#[test]
fn a_failed_run_keeps_the_states_up_to_the_failure() {
    let cfg = SimulationConfig {
        system: SystemKind::Active,
        solver: SolverOptions::default().max_steps(40),
        ..Default::default()
    };
    let eager = simulate(&cfg).unwrap();
    let run = simulate_states(&cfg).unwrap();
    assert!(matches!(
        run.summary.status,
        SolverStatus::TooManySteps { .. }
    ));
    let n = run.t.len();
    assert!(n > 1 && n < 4001, "{n}");
    assert_eq!(run.states.len(), 4 * n);
    let (samples, _) = run.derive(&cfg).unwrap();
    assert_eq!(samples, eager.samples);
    assert!(run.t[n - 1] <= run.summary.t_final);
}

#[test]
fn derive_rejects_states_of_another_shape() {
    let cfg = SimulationConfig::default();
    let run = simulate_states(&cfg).unwrap();
    let err = run
        .record
        .derive(&cfg, &run.t, &run.states[1..], |_| {})
        .unwrap_err();
    assert_eq!(err.field(), "states");
    let err = run
        .record
        .derive_rows(&cfg, &run.t, &run.states[1..])
        .unwrap_err();
    assert_eq!(err.field(), "states");
}

#[test]
fn an_output_grid_too_large_to_keep_is_refused_naming_dt_out() {
    let cfg = SimulationConfig {
        t_end: 3600.0,
        dt_out: 1e-6,
        ..Default::default()
    };
    let err = simulate_states(&cfg).unwrap_err();
    assert_eq!(err.field(), "dt_out");
}

#[test]
fn signal_names_follow_the_columns_and_derived_is_all_but_the_states() {
    for (name, column) in Sample::NAMES.iter().zip(Sample::COLUMNS) {
        assert!(
            column == *name || column.starts_with(&format!("{name}_")),
            "{name} vs {column}"
        );
    }
    // The time and the four states are handed over as they are; every other signal is derived.
    let given = [
        "t",
        "body_displacement",
        "wheel_displacement",
        "body_velocity",
        "wheel_velocity",
    ];
    let others: Vec<usize> = (0..Sample::NAMES.len())
        .filter(|&k| !given.contains(&Sample::NAMES[k]))
        .collect();
    assert_eq!(ModeRecord::DERIVED.to_vec(), others);
}
