//! A run that drives the non-linear tire past the fold of its polynomial says so, on every
//! road, naming the element and the range its law holds on.

use qvm_core::model::{ElementForm, Elements};
use qvm_core::road::{BumpSequence, CosineBump, DistanceProfile, Iso8608, RoadClass, Sine};
use qvm_core::{
    objective, simulate, simulate_states, RoadInput, SimulationConfig, SystemKind, Vehicle,
};

#[test]
fn the_tire_range_is_where_its_law_stiffens() {
    for v in [
        Vehicle::paper(),
        Vehicle {
            kt3: 3e7,
            ..Vehicle::paper()
        },
    ] {
        let e = Elements::new(ElementForm::NonLinear, v);
        let (lo, hi) = e.tire_range().unwrap();
        // dF_t/dδ vanishes at both ends and is positive between them.
        let slope = |d: f64| (e.tire(d + 1e-7) - e.tire(d - 1e-7)) / 2e-7;
        for d in [lo, hi] {
            assert!(slope(d).abs() < 1e-4 * v.kt1, "{d}: {}", slope(d));
        }
        assert!(slope(0.5 * (lo + hi)) > 0.0 && slope(lo - 0.01) < 0.0 && slope(hi + 0.01) < 0.0);
    }
    assert_eq!(
        Elements::new(ElementForm::Linear, Vehicle::paper()).tire_range(),
        None
    );
    assert_eq!(
        Elements::new(ElementForm::Tangent, Vehicle::paper()).tire_range(),
        None
    );
}

#[test]
fn leaving_the_tire_range_is_named_on_every_road() {
    // A stiff cubic term folds the tire's law at about 2.5 cm, which every road here reaches.
    let soft = Vehicle {
        kt3: 3e7,
        ..Vehicle::paper()
    };
    let profile = DistanceProfile::from_samples(
        vec![0.0, 5.0, 5.5, 6.0, 30.0],
        vec![0.0, 0.0, 0.12, 0.0, 0.0],
        10.0,
        None,
    )
    .unwrap();
    let roads: Vec<(&str, Vehicle, RoadInput)> = vec![
        ("double bump", soft, RoadInput::double_bump()),
        (
            "bumps",
            soft,
            RoadInput::Bumps(
                BumpSequence::new(vec![CosineBump::new(0.15, 0.5, 0.2).unwrap()]).unwrap(),
            ),
        ),
        (
            "sine",
            soft,
            RoadInput::Sine(Sine::new(0.1, 60.0, 0.0).unwrap()),
        ),
        ("profile", soft, RoadInput::from(profile)),
        (
            "ISO 8608 class H, Table 1",
            Vehicle::paper(),
            RoadInput::from(
                Iso8608 {
                    gd_n0: RoadClass::H.gd_n0(),
                    ..Iso8608::default_road()
                }
                .realise()
                .unwrap(),
            ),
        ),
    ];
    for (name, vehicle, road) in roads {
        let (lo, hi) = Elements::new(ElementForm::NonLinear, vehicle)
            .tire_range()
            .unwrap();
        let cfg = SimulationConfig {
            system: SystemKind::Passive,
            vehicle,
            t_end: SimulationConfig::end_time(&road, None),
            road,
            ..Default::default()
        };
        let run = simulate(&cfg).unwrap();
        let exit = run
            .summary
            .range_exit
            .unwrap_or_else(|| panic!("{name}: no exit"));
        assert!(!(lo..=hi).contains(&exit.value), "{name}: {exit}");
        // The exit is the first sample past the range.
        let first = run
            .samples
            .iter()
            .find(|s| !(lo..=hi).contains(&s.tire_deflection))
            .unwrap();
        assert_eq!(
            (exit.t, exit.value),
            (first.t, first.tire_deflection),
            "{name}"
        );
        let range = format!("{lo:.4} to {hi:.4} m");
        for message in [
            run.summary.message(),
            simulate_states(&cfg).unwrap().summary.message(),
            objective(&cfg).unwrap().message(),
        ] {
            assert!(
                message.contains("tire deflection") && message.contains(&range),
                "{name}: {message}"
            );
        }
    }
    // A run within the range has none.
    let cfg = SimulationConfig::default();
    assert!(simulate(&cfg).unwrap().summary.range_exit.is_none());
}
