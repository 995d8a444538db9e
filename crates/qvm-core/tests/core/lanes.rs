//! Runs in SIMD lanes against the same runs alone: identical bits for every summary, whatever
//! the mix of a batch: runs that switch, slide, lose contact or fly, sampled controllers,
//! failures, roads and tolerances (issue: sweeps in SIMD lanes).

use proptest::prelude::*;
use qvm_core::model::Actuator;
use qvm_core::ode::LaneWidth;
use qvm_core::road::{BumpSequence, CosineBump, Iso8608, RoadClass, Sine};
use qvm_core::{
    objective, objectives, run::runs_in_lanes, RoadInput, SimulationConfig, SolverOptions,
    StepController, SystemKind, TireContact, Vehicle,
};
use std::sync::Arc;

/// One random run: a system (some switch, and run alone), gains, a vehicle scaled from the
/// paper's, a road, a tolerance and a controller.
fn run() -> impl Strategy<Value = SimulationConfig> {
    let systems = prop_oneof![
        Just(SystemKind::Active),
        Just(SystemKind::Active),
        Just(SystemKind::Passive),
        Just(SystemKind::PassiveLinear),
        Just(SystemKind::SemiActive),
        Just(SystemKind::SemiActive),
    ];
    let roads = prop_oneof![Just(0usize), Just(1usize), Just(2usize), Just(3usize),];
    (
        systems,
        (0.0..5000.0f64, 0.0..5000.0f64),
        prop::array::uniform6(0.6..1.6f64),
        (roads, 0.01..0.25f64, 0.05..0.6f64, 0u64..1000),
        (
            prop_oneof![Just(1e-3), Just(1e-6), Just(1e-9)],
            any::<bool>(),
            prop_oneof![4 => Just(None), 1 => Just(Some(40usize)), 1 => Just(Some(300usize))],
        ),
        (
            prop_oneof![Just(None), Just(Some(800.0f64))],
            any::<bool>(),
            prop_oneof![3 => Just(None), 1 => Just(Some(200.0f64))],
            prop_oneof![3 => Just(None), 1 => Just(Some((300.0f64, 100.0f64)))],
        ),
        prop_oneof![
            3 => Just("skyhook"),
            1 => Just("groundhook"),
            1 => Just("hybrid"),
            1 => Just("lqr")
        ],
    )
        .prop_map(
            |(
                system,
                (bs, bu),
                scale,
                (road, height, duration, seed),
                solver,
                (limit, lift, sample_rate, low_damping),
                law,
            )| {
                let p = Vehicle::paper();
                let vehicle = Vehicle {
                    ms: p.ms * scale[0],
                    mu: p.mu * scale[1],
                    ks1: p.ks1 * scale[2],
                    ks2: p.ks2 * scale[3],
                    csh1: p.csh1 * scale[4],
                    csh2: p.csh2 * scale[5],
                    ks: p.ks * scale[2],
                    csh: p.csh * scale[4],
                    ..p
                };
                let road = match road {
                    0 => RoadInput::Bumps(BumpSequence::paper()),
                    1 => RoadInput::Bumps(
                        BumpSequence::new(vec![
                            CosineBump::new(height, 0.2, duration).unwrap(),
                            CosineBump::new(-0.5 * height, 0.3 + duration, duration).unwrap(),
                        ])
                        .unwrap(),
                    ),
                    2 => RoadInput::Sine(
                        Sine::new(height * 0.2, 10.0 + 40.0 * duration, 0.3).unwrap(),
                    ),
                    _ => RoadInput::Profile(Arc::new(
                        Iso8608::class(RoadClass::C, 15.0, 30.0, seed)
                            .realise()
                            .unwrap(),
                    )),
                };
                let (rtol, pi, max_steps) = solver;
                let defaults = SolverOptions::default();
                SimulationConfig {
                    system,
                    vehicle,
                    t_end: SimulationConfig::end_time(&road, Some(1.0 + duration)),
                    road,
                    solver: SolverOptions {
                        rtol,
                        atol: rtol * 1e-3,
                        controller: if pi {
                            StepController::ProportionalIntegral { beta: 0.04 }
                        } else {
                            StepController::Integral
                        },
                        max_steps: max_steps.unwrap_or(defaults.max_steps),
                        ..defaults
                    },
                    actuator: Actuator {
                        force_limit: limit
                            .filter(|_| system.uses_gains())
                            .unwrap_or(f64::INFINITY),
                        sample_rate: sample_rate.filter(|_| system.uses_gains()),
                        low_damping: low_damping.filter(|_| system == SystemKind::SemiActive),
                        ..Actuator::default()
                    },
                    tire_contact: if lift && height > 0.1 {
                        TireContact::Unilateral
                    } else {
                        TireContact::Bilateral
                    },
                    ..Default::default()
                }
                .with_law(law, bs, bu)
            },
        )
}

trait WithLaw {
    fn with_law(self, law: &str, a: f64, b: f64) -> Self;
}

impl WithLaw for SimulationConfig {
    /// The skyhook at the gains `(a, b)`, or on the active system another law of the library
    /// with its parameters from them (groundhook `b_g = a`, hybrid `G = a`, `β = b / 5000`, the
    /// LQR at its defaults).
    fn with_law(self, law: &str, a: f64, b: f64) -> Self {
        if !self.system.uses_gains() {
            return self;
        }
        if law == "skyhook" || self.system != SystemKind::Active {
            return self.with_law_values(&[a, b]);
        }
        let info = qvm_core::model::laws::law_named(law).unwrap();
        let mut spec = qvm_core::model::laws::LawSpec::with_defaults(info);
        match law {
            "groundhook" => spec.values[0] = a,
            "hybrid" => spec.values = vec![a, b / 5000.0],
            _ => {}
        }
        SimulationConfig { law: spec, ..self }
    }
}

/// A batch's summaries against each run's alone: the same, bit for bit (errors alike).
fn same_as_alone(cfgs: &[SimulationConfig], width: LaneWidth) {
    let (lanes, used) = objectives(cfgs, width);
    assert_eq!(lanes.len(), cfgs.len());
    // The runs that lanes take did go through them.
    let smooth = cfgs.iter().filter(|c| runs_in_lanes(c)).count();
    assert_eq!(used.busy > 0, smooth > 0, "{smooth} runs for the lanes");
    if std::env::var_os("QVM_LANES_TALLY").is_some() {
        let failed = lanes
            .iter()
            .filter(|r| r.as_ref().is_ok_and(|s| !s.status.is_success()))
            .count();
        let errors = lanes.iter().filter(|r| r.is_err()).count();
        let ok: Vec<_> = lanes.iter().filter_map(|r| r.as_ref().ok()).collect();
        let slid = ok.iter().filter(|s| s.slides > 0).count();
        let flew = ok.iter().filter(|s| s.airborne.episodes > 0).count();
        let lost = ok.iter().filter(|s| s.contact_loss.episodes > 0).count();
        eprintln!(
            "{} runs: {smooth} in lanes, {failed} failed, {errors} refused, {slid} slid, {flew} flew, {lost} lost contact",
            cfgs.len()
        );
    }
    for (k, (got, cfg)) in lanes.iter().zip(cfgs).enumerate() {
        match (got, objective(cfg)) {
            (Ok(got), Ok(want)) => {
                assert_eq!(got.objective.to_bits(), want.objective.to_bits(), "run {k}");
                assert_eq!(got, &want, "run {k}");
            }
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "run {k}"),
            (a, b) => panic!("run {k}: lanes {a:?}, alone {b:?}"),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Mixed batches: every system, switching and sliding and flying runs beside smooth ones,
    /// failures (a step budget spent) among them, lanes of very different step counts.
    #[test]
    fn a_batch_gives_each_runs_lone_bits(cfgs in prop::collection::vec(run(), 1..14)) {
        same_as_alone(&cfgs, LaneWidth::Four);
        same_as_alone(&cfgs, LaneWidth::Eight);
    }
}

/// Lanes that finish at very different times take the next run at once (refill): each run's
/// summary is still its own, and the lanes stay busy.
#[test]
fn refilled_lanes_keep_each_runs_bits() {
    let base = SimulationConfig {
        system: SystemKind::Active,
        ..Default::default()
    };
    let cfgs: Vec<SimulationConfig> = (0..37)
        .map(|k| SimulationConfig {
            // 0.5 s to 9.5 s of road, so that lanes end far apart.
            t_end: 0.5 + (k % 10) as f64,
            ..base.with_law_values(&[100.0 * k as f64, 2512.0])
        })
        .collect();
    same_as_alone(&cfgs, LaneWidth::Four);
    let (_, used) = objectives(&cfgs, LaneWidth::Four);
    assert!(used.share() > 0.9, "occupancy {} with refill", used.share());
}

/// The forced lone path, 4 lanes and 8 lanes agree bit for bit, and the widest the CPU has is
/// one of them.
#[test]
fn every_width_agrees() {
    let base = SimulationConfig {
        system: SystemKind::Active,
        ..Default::default()
    };
    let cfgs: Vec<SimulationConfig> = (0..20)
        .map(|k| base.with_law_values(&[250.0 * k as f64, 4000.0 - 150.0 * k as f64]))
        .collect();
    let one = objectives(&cfgs, LaneWidth::One).0;
    for width in [LaneWidth::Four, LaneWidth::Eight, LaneWidth::Widest] {
        let other = objectives(&cfgs, width).0;
        for (a, b) in one.iter().zip(&other) {
            assert_eq!(a.as_ref().unwrap(), b.as_ref().unwrap(), "{width}");
        }
    }
}
