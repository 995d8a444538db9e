//! A variable damper from its dyno tables: a band of two lines is the range they draw, on the
//! quarter car and on the half car through the door; the command read off the curves inverts
//! the force at a level; and the band is refused where it does not apply.

use proptest::prelude::*;
use qvm_core::half_car::{AxleSetup, HalfCarConfig};
use qvm_core::model::laws::{law_named, LawSpec};
use qvm_core::model::{DamperBand, DamperSetting, ElementTable, Hardware};
use qvm_core::vehicle_model::VehicleModel;
use qvm_core::{SimulationConfig, SystemKind};
use std::sync::Arc;

/// The line `c v` as a damper's table.
fn line(c: f64) -> ElementTable {
    ElementTable::damper(
        &[-1.0, -0.2, 0.0, 0.3, 1.0],
        &[-c, -0.2 * c, 0.0, 0.3 * c, c],
    )
    .unwrap()
}

fn band(c: &[f64], levels: Option<Vec<f64>>) -> Hardware {
    Hardware {
        damper_band: Some(Arc::new(
            DamperBand::new(c.iter().map(|&c| line(c)).collect(), levels).unwrap(),
        )),
        ..Hardware::default()
    }
}

fn semi(law: &str) -> AxleSetup {
    AxleSetup {
        system: SystemKind::SemiActive,
        law: LawSpec::with_defaults(law_named(law).unwrap()),
        ..Default::default()
    }
}

#[test]
fn on_the_half_car_a_band_of_two_lines_is_the_range_they_draw() {
    let (lo, hi) = (1500.0, 6000.0);
    for law in ["skyhook-on-off", "groundhook-on-off"] {
        let range = AxleSetup {
            damper: DamperSetting {
                c_min: Some(lo),
                c_max: Some(hi),
            },
            ..semi(law)
        };
        let given = HalfCarConfig {
            front: range.clone(),
            rear: range,
            ..Default::default()
        };
        let tables = HalfCarConfig {
            front: semi(law),
            rear: semi(law),
            hardware: band(&[lo, hi], None),
            ..Default::default()
        };
        let (a, b) = (
            given.objective_at(&[]).unwrap().0,
            tables.objective_at(&[]).unwrap().0,
        );
        assert!((a - b).abs() <= 1e-9 * a, "{law}: {a} {b}");
    }
}

#[test]
fn a_band_where_no_corner_has_a_variable_damper_is_refused() {
    let cfg = HalfCarConfig {
        hardware: band(&[1500.0, 6000.0], None),
        ..Default::default()
    };
    let e = cfg.check().unwrap_err();
    assert_eq!(e.field(), "damper_tables");
    // One corner with a variable damper keeps it; the other runs its own device.
    let mixed = HalfCarConfig {
        front: semi("skyhook-on-off"),
        ..cfg
    };
    assert!(mixed.check().is_ok());
}

#[test]
fn the_law_comparison_on_a_band_refuses_a_range_beside_it() {
    let base = SimulationConfig {
        hardware: band(&[1500.0, 6000.0], None),
        ..Default::default()
    };
    for (damper, field) in [
        (
            qvm_core::paper::RangeChoice::Fixed(qvm_core::model::DamperSetting {
                c_min: Some(1000.0),
                c_max: None,
            }),
            "c_min",
        ),
        (
            qvm_core::paper::RangeChoice::Tuned(qvm_core::paper::HardwareBox {
                lower: None,
                upper: Some(9000.0),
            }),
            "c_box_max",
        ),
    ] {
        let setup = qvm_core::paper::ComparisonSetup {
            damper,
            ..Default::default()
        };
        let e =
            qvm_core::paper::compare_laws(&base, &setup, &Default::default(), None).unwrap_err();
        assert_eq!(e.field(), field, "{e}");
    }
}

#[test]
fn levels_and_order_are_checked_naming_the_field() {
    let e = DamperBand::new(vec![line(1000.0), line(2000.0)], Some(vec![0.0])).unwrap_err();
    assert_eq!(e.field(), "damper_levels");
    let e = DamperBand::new(vec![line(1000.0), line(2000.0)], Some(vec![1.0, 0.5])).unwrap_err();
    assert_eq!(e.field(), "damper_levels[1]");
    let e = DamperBand::new(vec![line(1000.0), line(3000.0), line(2000.0)], None).unwrap_err();
    assert_eq!(e.field(), "damper_tables[2]");
    let e = DamperBand::new(vec![line(1000.0)], None).unwrap_err();
    assert_eq!(e.field(), "damper_tables");
    let spring = ElementTable::spring(&[-1.0, 0.0, 1.0], &[-1.0, 0.0, 1.0]).unwrap();
    let e = DamperBand::new(vec![line(1000.0), spring], None).unwrap_err();
    assert_eq!(e.field(), "damper_tables[1]");
}

proptest! {
    /// The command read off the curves inverts the force the curves give at a level, at any
    /// velocity off 0, inside the rows and beyond them.
    #[test]
    fn the_command_inverts_the_force_at_a_level(
        c0 in 100.0..3000.0f64,
        steps in proptest::collection::vec(10.0..3000.0f64, 2..5),
        gaps in proptest::collection::vec(0.1..3.0f64, 4),
        share in 0.0..=1.0f64,
        v in prop_oneof![-3.0..-1e-3f64, 1e-3..3.0f64],
    ) {
        let mut c = vec![c0];
        for s in &steps {
            c.push(c[c.len() - 1] + s);
        }
        let mut levels = vec![-0.5];
        for g in gaps.iter().take(c.len() - 1) {
            levels.push(levels[levels.len() - 1] + g);
        }
        let band = DamperBand::new(c.iter().map(|&c| line(c)).collect(), Some(levels.clone())).unwrap();
        let (first, last) = (levels[0], levels[levels.len() - 1]);
        let level = first + share * (last - first);
        let f = band.force_at(level, v).unwrap();
        let [high, low] = band.ends(v);
        prop_assert!((-f - high) * (-f - low) <= 1e-9 * high * high);
        prop_assert!((band.command(-f, v) - share).abs() <= 1e-9, "{} {share}", band.command(-f, v));
        prop_assert!(band.force_at(last + 1e-9 * (1.0 + last.abs()), v).is_none());
    }
}

#[test]
fn a_comparison_fits_each_device_hardware_to_the_runs_with_the_device() {
    use qvm_core::vehicle_model::comparison::compare;
    let table = Arc::new(line(2500.0));
    // The LQR runs on the active system here, whose actuator has no damper: the passive run
    // keeps the table, and the passive column is the table's.
    let lqr = |hardware: Hardware| SimulationConfig {
        system: SystemKind::Active,
        law: LawSpec::with_defaults(law_named("lqr").unwrap()),
        hardware,
        ..Default::default()
    };
    let with = Hardware {
        damper: Some(table.clone()),
        ..Hardware::default()
    };
    let passive = SimulationConfig {
        hardware: with.clone(),
        ..Default::default()
    };
    let a = compare(&lqr(with)).unwrap();
    let b = compare(&passive).unwrap();
    let plain = compare(&lqr(Hardware::default())).unwrap();
    assert_eq!(a.rows[0].passive, b.rows[0].passive);
    assert_ne!(a.rows[0].passive, plain.rows[0].passive);
    assert_eq!(a.rows[0].active, plain.rows[0].active);
    // A band no compared run has a variable damper for is refused, with the semi-active run's
    // reason.
    let e = compare(&SimulationConfig {
        hardware: band(&[1500.0, 6000.0], None),
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(e.field(), "damper_tables");
    assert!(e.to_string().contains("paper's own device"), "{e}");
}
