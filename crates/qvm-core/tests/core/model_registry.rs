//! The registry of vehicle models: each builds from the settings every front end gives, applies
//! each setting to every corner it fits, and refuses the rest naming the field.

use qvm_core::half_car::{Axle, HalfCarVehicle};
use qvm_core::model::laws::choose;
use qvm_core::model::Plant;
use qvm_core::vehicle_model::{model_named, CornerLaw, ModelSpec, VehicleKey, MODELS};
use qvm_core::{objective, SimulationConfig, SystemKind, Vehicle};

fn build(
    name: &str,
    spec: &ModelSpec,
) -> qvm_core::Result<Box<dyn qvm_core::vehicle_model::VehicleModel>> {
    (model_named(name).unwrap().build)(spec)
}

#[test]
fn every_model_builds_from_the_default_settings_under_its_name() {
    for info in MODELS {
        let model = (info.build)(&ModelSpec::default()).unwrap();
        assert_eq!(model.name(), info.name);
        assert_eq!(model.corners(), info.corners);
        assert_eq!(info.follows, info.corners.len() > 1, "{}", info.name);
    }
}

#[test]
fn every_model_has_its_objective_at_its_own_values_on_every_system() {
    // A passive model has no parameters; its objective at none is its own run's.
    for info in MODELS {
        for system in [
            SystemKind::Passive,
            SystemKind::Active,
            SystemKind::SemiActive,
        ] {
            let spec = ModelSpec {
                system,
                ..Default::default()
            };
            let model = (info.build)(&spec).unwrap();
            let (f, status) = model.objective_at(&model.values()).unwrap();
            assert!(status.is_success() && f > 0.0, "{} {system}", info.name);
            assert_eq!(model.values().is_empty(), system == SystemKind::Passive);
        }
    }
}

#[test]
fn the_quarter_car_of_the_settings_is_the_config_they_describe() {
    // A law by name with a parameter and a damper range, and a vehicle key.
    let params = [("blend", 0.3)];
    let keys = [VehicleKey::given("csh1", 1800.0)];
    let spec = ModelSpec {
        system: SystemKind::SemiActive,
        law: Some("hybrid"),
        params: &params,
        c_max: Some(5000.0),
        vehicle: &keys,
        alpha: 2.0,
        ..Default::default()
    };
    let model = build("quarter-car", &spec).unwrap();
    let choice = choose(
        SystemKind::SemiActive,
        Some("hybrid"),
        &params,
        None,
        Some(5000.0),
    )
    .unwrap();
    let direct = SimulationConfig {
        system: SystemKind::SemiActive,
        vehicle: Vehicle {
            csh1: 1800.0,
            ..Vehicle::paper()
        },
        law: choice.law,
        damper: choice.damper,
        alpha: 2.0,
        ..Default::default()
    };
    let (f, _) = model.objective_at(&model.values()).unwrap();
    assert_eq!(f.to_bits(), objective(&direct).unwrap().objective.to_bits());
    assert_eq!(model.values(), direct.law.values);
}

#[test]
fn a_half_car_key_without_an_axle_sets_both_axles() {
    let both = [VehicleKey::given("ks1", 30000.0)];
    let each = [
        VehicleKey::given("front.ks1", 30000.0),
        VehicleKey::given("rear.ks1", 30000.0),
    ];
    let mut v = HalfCarVehicle::default();
    v.set("ks1", 30000.0).unwrap();
    assert_eq!((v.front.ks1, v.rear.ks1), (30000.0, 30000.0));
    let f = |keys: &[VehicleKey]| {
        let spec = ModelSpec {
            system: SystemKind::Active,
            vehicle: keys,
            ..Default::default()
        };
        let m = build("half-car", &spec).unwrap();
        m.objective_at(&m.values()).unwrap().0
    };
    assert_eq!(f(&both).to_bits(), f(&each).to_bits());
    assert_ne!(f(&both), f(&[]));
    // The body's keys, an axle's key, and the body mass that the axles share.
    let mut v = HalfCarVehicle::default();
    v.set("mass", 800.0).unwrap();
    v.set("rear.csh1", 2000.0).unwrap();
    assert_eq!(
        (v.mass, v.rear.csh1, v.front.csh1),
        (800.0, 2000.0, Vehicle::paper().csh1)
    );
    assert_eq!(v.axle(Axle::Front).ms, 400.0);
    assert!(v
        .set("ms", 300.0)
        .unwrap_err()
        .to_string()
        .contains("set mass, a and b"));
    assert!(v
        .set("middle.ks1", 1.0)
        .unwrap_err()
        .to_string()
        .contains("front, rear"));
}

#[test]
fn each_model_refuses_the_settings_it_does_not_have_naming_them() {
    let rear = [CornerLaw {
        corner: "rear",
        system: Some(SystemKind::Passive),
        law: None,
    }];
    let body = [VehicleKey::given("mass", 700.0)];
    let axle = [VehicleKey {
        key: "front.ks1".into(),
        value: 1e4,
        source: Some("car.toml".into()),
    }];
    let cases: [(&str, ModelSpec, &str); 6] = [
        (
            "quarter-car",
            ModelSpec {
                seat: Some(0.2),
                ..Default::default()
            },
            "invalid seat: applies to a model with a body",
        ),
        (
            "quarter-car",
            ModelSpec {
                corner_laws: &rear,
                ..Default::default()
            },
            "invalid rear.system: applies to a model of several corners",
        ),
        (
            "quarter-car",
            ModelSpec {
                speed: Some(10.0),
                ..Default::default()
            },
            "invalid speed: applies to a model whose wheels follow",
        ),
        (
            "quarter-car",
            ModelSpec {
                vehicle: &body,
                ..Default::default()
            },
            "invalid mass: is a half car's key",
        ),
        (
            "quarter-car",
            ModelSpec {
                vehicle: &axle,
                ..Default::default()
            },
            "invalid vehicle: car.toml: key front.ks1: is a half car's key",
        ),
        (
            "half-car",
            ModelSpec {
                plant: Plant::Linear,
                ..Default::default()
            },
            "invalid plant: linear applies to the quarter car",
        ),
    ];
    for (name, spec, says) in cases {
        let e = build(name, &spec).err().expect("refused").to_string();
        assert!(e.starts_with(says), "{name}: {e}");
    }
    // A law parameter that fits neither axle's law, and one that fits the rear's only.
    let params = [("blend", 0.5)];
    let spec = ModelSpec {
        system: SystemKind::Active,
        params: &params,
        ..Default::default()
    };
    assert!(build("half-car", &spec)
        .err()
        .unwrap()
        .to_string()
        .contains("applies to neither axle"));
    let hybrid = [CornerLaw {
        corner: "rear",
        system: Some(SystemKind::SemiActive),
        law: Some("hybrid"),
    }];
    let spec = ModelSpec {
        corner_laws: &hybrid,
        ..spec
    };
    let m = build("half-car", &spec).unwrap();
    assert_eq!(m.laws(), [Some("skyhook"), Some("hybrid")]);
}
