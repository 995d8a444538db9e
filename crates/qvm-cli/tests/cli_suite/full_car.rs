//! `--model full-car` on a random road: its right track is drawn with the isotropic coherence,
//! or is the left's with `--coherence identical`, and `--coherence` is refused where it does not
//! apply.

use assert_cmd::Command;
use predicates::prelude::*;

fn qvm() -> Command {
    Command::cargo_bin("qvm-cli").unwrap()
}

/// The column `name` of `simulate`'s CSV for `args`.
fn column(args: &[&str], name: &str) -> Vec<f64> {
    let out = qvm().arg("simulate").args(args).assert().success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    let mut lines = text.lines();
    let i = lines
        .next()
        .unwrap()
        .split(',')
        .position(|h| h == name)
        .unwrap();
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
        .collect()
}

const ISO: [&str; 7] = [
    "--model", "full-car", "--road", "iso8608", "--length", "60", "--system",
];

#[test]
fn a_random_road_rolls_the_car_unless_its_tracks_are_identical() {
    let iso = [&ISO[..], &["passive"]].concat();
    let roll = column(&iso, "roll_rad");
    assert!(roll.iter().any(|r| r.abs() > 1e-3));
    let same = [&iso[..], &["--coherence", "identical"]].concat();
    assert!(column(&same, "roll_rad").iter().all(|r| *r == 0.0));
    let (left, right) = (
        column(&iso, "front_left_road_m"),
        column(&iso, "front_right_road_m"),
    );
    assert_eq!(left.len(), right.len());
    assert_ne!(left, right);
    // Identical tracks give the left track's road under both wheels.
    assert_eq!(column(&same, "front_right_road_m"), left);
}

#[test]
fn coherence_is_refused_where_it_does_not_apply() {
    for (args, why) in [
        (
            &["--coherence", "isotropic"][..],
            "of a model with two tracks (--model full-car)",
        ),
        (
            &["--model", "full-car", "--coherence", "isotropic"],
            "this road is not one",
        ),
        (
            &[
                "--model",
                "full-car",
                "--road",
                "iso8608",
                "--track",
                "left",
                "--coherence",
                "identical",
            ],
            "with the road on the left track alone",
        ),
        (
            &[
                "--model",
                "full-car",
                "--road",
                "iso8608",
                "--track-offset",
                "0.5",
            ],
            "give coherence identical",
        ),
        (
            &["--model", "half-car", "--coherence", "isotropic"],
            "coherence",
        ),
        (
            &["--model", "full-car", "--coherence", "cobbles"],
            "isotropic, identical",
        ),
    ] {
        qvm()
            .arg("simulate")
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(why));
    }
}

#[test]
fn a_full_car_sweep_gives_each_points_objective() {
    let out = qvm()
        .args([
            "sweep",
            "--model",
            "full-car",
            "--system",
            "active",
            "--param",
            "bs=500,1000",
        ])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    assert_eq!(rows[0], "bs,f,status");
    for (row, bs) in rows[1..].iter().zip(["500", "1000"]) {
        let out = qvm()
            .args([
                "objective",
                "--model",
                "full-car",
                "--system",
                "active",
                "--bs",
                bs,
            ])
            .assert()
            .success();
        let own = String::from_utf8(out.get_output().stdout.clone()).unwrap();
        let f = own.lines().nth(1).unwrap().rsplit(',').next().unwrap();
        assert_eq!(*row, format!("{bs},{f},success"));
    }
    // The tracks' flags apply to the model with two, and are refused elsewhere.
    qvm()
        .args(["sweep", "--param", "bs=500", "--track", "left"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "--track: applies to a model with two tracks",
        ));
}

#[test]
fn a_corner_takes_its_own_system_and_law() {
    let every = [
        "--corner-law",
        "front_left=add",
        "--corner-law",
        "front_right=add",
        "--corner-law",
        "rear_left=add",
        "--corner-law",
        "rear_right=add",
    ];
    let base = ["--model", "full-car", "--system", "semi-active"];
    let own = column(
        &[&base[..], &every[..]].concat(),
        "rear_left_device_force_N",
    );
    let same = column(
        &[&base[..], &["--law", "add"]].concat(),
        "rear_left_device_force_N",
    );
    assert_eq!(own, same);
    // A passive corner has no device to command; the others keep the run's law.
    let one = [&base[..], &["--corner-system", "front_left=passive"]].concat();
    assert!(column(&one, "front_left_device_on")
        .iter()
        .all(|on| *on == 0.0));
    assert!(column(&one, "rear_left_device_on")
        .iter()
        .any(|on| *on > 0.0));
    for (args, why) in [
        (&["--corner-law", "front_left"][..], "expected CORNER=VALUE"),
        (&["--corner-system", "front_left=fast"], "front_left=fast"),
        (&["--corner-law", "middle=add"], "middle"),
    ] {
        qvm()
            .arg("simulate")
            .args(base)
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(why));
    }
}

#[test]
fn an_axle_or_corner_takes_its_own_law_parameter() {
    let args = [
        "--model",
        "full-car",
        "--system",
        "active",
        "--corner-param",
        "front.bs=300",
        "--corner-param",
        "rear_left.bs=3000",
    ];
    // Each corner's actuator force is the skyhook of its own gain (the run's bs elsewhere).
    for (corner, bs) in [
        ("front_left", 300.0),
        ("front_right", 300.0),
        ("rear_left", 3000.0),
        ("rear_right", 841.0),
    ] {
        let force = column(&args, &format!("{corner}_device_force_N"));
        let body = column(&args, &format!("{corner}_body_velocity_m_s"));
        let wheel = column(&args, &format!("{corner}_wheel_velocity_m_s"));
        for ((f, b), w) in force.iter().zip(&body).zip(&wheel) {
            // Printed with all their digits, the CSV's numbers are the run's.
            assert_eq!(*f, -bs * b + 2512.0 * w, "{corner}");
        }
    }
    for (given, says) in [
        ("middle.bs=1", "middle"),
        ("front.bs=x", "not a number"),
        ("bs=1", "names an axle or corner and a parameter"),
        ("front.bs", "UNIT.NAME=VALUE"),
        ("front.blend=0.3", "--corner-param front.blend"),
        ("front.ks1=1", "no law's parameter"),
        ("front_left.bs=-1", "--corner-param front_left.bs = -1"),
    ] {
        qvm()
            .args(["simulate", "--model", "full-car", "--corner-param", given])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says));
    }
}
