//! `simulate --model half-car` as a user runs it: columns, rows, the rear wheel's delay, the
//! vehicle file, and the flags refused on the wrong model.

use assert_cmd::Command;
use predicates::prelude::*;

fn qvm() -> Command {
    Command::cargo_bin("qvm-cli").unwrap()
}

fn csv(args: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let (header, rows) = csv_text(args);
    let rows = rows
        .iter()
        .map(|r| r.iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn half_car_columns_rows_and_the_rear_wheels_delay() {
    let (header, rows) = csv(&["simulate", "--model", "half-car"]);
    assert_eq!(header.len(), 34);
    assert_eq!(header[0], "t_s");
    for c in [
        "pitch_rad",
        "seat_acceleration_m_s2",
        "front_tire_force_N",
        "rear_contact_force_N",
    ] {
        assert!(header.iter().any(|h| h == c), "{c}");
    }
    // The window holds the rear wheel's bump 2 (2 + 0.864 to 3.364 s) and 1.5 s of settling.
    assert_eq!(rows.len(), 4865);
    assert!((rows[4864][0] - 4.864).abs() < 1e-12);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (front, rear) = (col("front_road_m"), col("rear_road_m"));
    // Bump 1 peaks under the front wheel at 0.625 s, under the rear 2.4 m / (20 km/h) later.
    let at = |t: f64| &rows[(t * 1000.0).round() as usize];
    assert!((at(0.625)[front] - 0.05).abs() < 1e-12);
    assert!((at(0.625 + 0.432)[rear] - 0.05).abs() < 1e-6);
    assert_eq!(at(0.9)[rear], 0.0);
    // The body pitches nose up as the front climbs the bump.
    assert!(at(0.7)[col("pitch_rad")] > 1e-3);
    assert!(rows.iter().all(|r| r.iter().all(|v| v.is_finite())));
}

#[test]
fn half_car_vehicle_file_sets_body_and_axles() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hc.toml");
    std::fs::write(&path, "mass = 700\na = 1.0\nb = 1.6\n[rear]\nks1 = 30000\n").unwrap();
    let p = path.to_str().unwrap();
    let (header, rows) = csv(&[
        "simulate",
        "--model",
        "half-car",
        "--vehicle",
        p,
        "--t-end",
        "0.1",
    ]);
    let contact = header
        .iter()
        .position(|h| h == "front_contact_force_N")
        .unwrap();
    // The front's static load: g (m b / L + m_u) with the new mass split.
    let expected = 9.81 * (700.0 * 1.6 / 2.6 + 39.0);
    assert!((rows[0][contact] - expected).abs() < 1e-9);
    std::fs::write(&path, "[front]\nms = 300\n").unwrap();
    qvm()
        .args(["simulate", "--model", "half-car", "--vehicle", p])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("front.ms"));
    std::fs::write(&path, "mass = 700\n").unwrap();
    qvm()
        .args(["simulate", "--vehicle", p])
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("key mass").and(predicate::str::contains("--model half-car")),
        );
}

/// A vehicle flag applies to both axles of a half car, as the file's key without a table does,
/// and the same key in both tables gives the same run.
#[test]
fn a_vehicle_flag_sets_both_axles_of_a_half_car() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hc.toml");
    let p = path.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["objective", "--model", "half-car", "--system", "active"];
        args.extend_from_slice(extra);
        csv_text(&args).1[0].last().unwrap().clone()
    };
    std::fs::write(&path, "[front]\nks1 = 30000\n[rear]\nks1 = 30000\n").unwrap();
    let tables = run(&["--vehicle", p]);
    assert_eq!(run(&["--ks1", "30000"]), tables);
    std::fs::write(&path, "ks1 = 30000\n").unwrap();
    assert_eq!(run(&["--vehicle", p]), tables);
    assert_ne!(run(&[]), tables);
    // A key that no run of the command reads is refused on either model, and an unknown model
    // is refused with the registry's names.
    for model in ["quarter-car", "half-car"] {
        qvm()
            .args(["compare", "--model", model, "--csh", "1"])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(
                "invalid --csh: no run of this command reads it",
            ));
    }
    qvm()
        .args(["simulate", "--model", "truck"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("quarter-car").and(predicate::str::contains("half-car")));
    std::fs::write(&path, "[front]\nks1 = \"soft\"\n").unwrap();
    qvm()
        .args(["simulate", "--model", "half-car", "--vehicle", p])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("key front.ks1: expected a number"));
}

#[test]
fn flags_of_the_other_model_are_refused() {
    for (args, says) in [
        (&["simulate", "--seat", "0.3"][..], "--seat"),
        (
            &["simulate", "--rear-system", "active"][..],
            "--rear-system",
        ),
        (
            &["simulate", "--model", "half-car", "--ms", "300"][..],
            "--ms",
        ),
        (
            &["simulate", "--model", "half-car", "--seat", "2"][..],
            "--seat",
        ),
        (
            &["simulate", "--model", "half-car", "--road", "sine"][..],
            "--speed",
        ),
        (
            &["simulate", "--model", "half-car", "--speed", "8"][..],
            "--speed: bump 1 is crossed at its own speed",
        ),
        (
            &[
                "simulate", "--model", "half-car", "--system", "active", "--lag", "0.01",
            ][..],
            "--lag (the front axle)",
        ),
        (
            &[
                "simulate",
                "--model",
                "half-car",
                "--road",
                "iso8608",
                "--speed",
                "5",
                "--speed-end",
                "0.001",
            ][..],
            "--speed-end",
        ),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says));
    }
}

#[test]
fn half_car_axles_take_their_own_laws() {
    let (header, rows) = csv(&[
        "simulate",
        "--model",
        "half-car",
        "--system",
        "active",
        "--rear-system",
        "passive",
        "--force-limit",
        "300",
        "--t-end",
        "1.5",
    ]);
    let force = |axle: &str| {
        header
            .iter()
            .position(|h| *h == format!("{axle}_device_force_N"))
            .unwrap()
    };
    let peak = |c: usize| rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
    // The force limit reaches the active front; the rear's passive damper has none.
    assert!((peak(force("front")) - 300.0).abs() < 1e-9);
    assert!(peak(force("rear")) > 300.0);
}

#[test]
fn half_car_axles_take_their_own_systems() {
    let (header, rows) = csv(&[
        "simulate",
        "--model",
        "half-car",
        "--system",
        "semi-active",
        "--law",
        "add",
        "--rear-system",
        "passive",
        "--t-end",
        "1.5",
    ]);
    let on = |axle: &str| {
        header
            .iter()
            .position(|h| *h == format!("{axle}_device_on"))
            .unwrap()
    };
    // ADD switches the front between its ends; the rear's passive damper has no state.
    assert!(
        rows.iter().any(|r| r[on("front")] == 1.0) && rows.iter().any(|r| r[on("front")] == 0.0)
    );
    assert!(rows.iter().all(|r| r[on("rear")] == 0.0));
}

#[test]
fn objective_optimize_compare_and_comfort_take_the_half_car() {
    let (header, rows) = csv_text(&["objective", "--model", "half-car", "--system", "active"]);
    assert_eq!(
        header,
        ["model", "system", "law", "front_bs", "front_bu", "rear_bs", "rear_bu", "alpha", "f"]
    );
    let f_default: f64 = rows[0][8].parse().unwrap();
    assert!(f_default > 0.0 && f_default < 1.0);
    let (header, rows) = csv_text(&[
        "optimize",
        "--model",
        "half-car",
        "--start",
        "2500,1400,2500,1400",
    ]);
    assert_eq!(
        &header[..4],
        [
            "start_front_bs",
            "start_front_bu",
            "start_rear_bs",
            "start_rear_bu"
        ]
    );
    assert_eq!(rows.len(), 1);
    let f: f64 = rows[0][8].parse().unwrap();
    assert!(
        f < f_default,
        "tuned {f} against the paper's gains' {f_default}"
    );
    let (header, rows) = csv_text(&["compare", "--model", "half-car", "--dt-out", "0.001"]);
    assert_eq!(header[0], "signal");
    assert_eq!(rows.len(), 2 * 6 * 2 + 2 * 3);
    assert!(rows.iter().any(|r| r[0] == "rear_tire_force_rms"));
    assert!(rows.iter().any(|r| r[0] == "front_safety_ok"));
    let (header, rows) = csv_text(&["comfort", "--model", "half-car", "--length", "30"]);
    assert_eq!(
        &header[..5],
        [
            "system",
            "law",
            "a_w_vertical_m_s2",
            "a_w_pitch_rad_s2",
            "a_v_m_s2"
        ]
    );
    assert_eq!(rows.len(), 4);
    for (args, says) in [
        (
            &["optimize", "--model", "half-car", "--start", "1,2"][..],
            "--start",
        ),
        (
            &["optimize", "--model", "half-car", "--objective", "weighted"][..],
            "--objective",
        ),
        (&["comfort", "--seat", "0.2"][..], "--seat"),
        (&["compare", "--seat", "0.2"][..], "--seat"),
        (
            &[
                "sweep", "--model", "half-car", "--seat", "0.2", "--param", "bs=1",
            ][..],
            "invalid --seat: places the seat of the comfort metrics",
        ),
        (
            &["comfort", "--model", "half-car", "--weighting", "wd"][..],
            "--weighting",
        ),
        (
            &[
                "objective",
                "--model",
                "half-car",
                "--system",
                "active",
                "--ms",
                "3",
            ][..],
            "--ms",
        ),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says));
    }
}

fn csv_text(args: &[&str]) -> (Vec<String>, Vec<Vec<String>>) {
    let out = qvm()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    (
        header,
        lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect(),
    )
}

/// `frequency --model half-car` on a half car of dynamic index 1 (Table 1 on each axle): each
/// corner's columns are the quarter car's `frequency`, the rear's gains at once and its phase
/// a wheelbase over the speed later.
#[test]
fn half_car_frequency_decouples_into_the_quarter_cars() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hc.toml");
    // I_y = m a b with the default m = 590 kg, a = b = 1.2 m.
    std::fs::write(&path, "pitch_inertia = 849.6\n").unwrap();
    let band = ["--frequencies", "12", "--f-min", "0.5", "--f-max", "30"];
    let mut args = vec!["frequency", "--model", "half-car", "--speed", "8"];
    args.extend(["--vehicle", path.to_str().unwrap()]);
    args.extend(band);
    let (half_header, half) = csv(&args);
    let mut args = vec!["frequency"];
    args.extend(band);
    let (quarter_header, quarter) = csv(&args);
    assert_eq!(half_header.len(), 1 + 2 * (3 + 2 * 4));
    for (q, name) in quarter_header.iter().enumerate().skip(1) {
        for (corner, delay) in [("front", 0.0), ("rear", 2.4 / 8.0)] {
            let c = half_header
                .iter()
                .position(|h| *h == format!("{corner}_{name}"))
                .unwrap_or_else(|| panic!("{corner}_{name}"));
            for (h, r) in half.iter().zip(&quarter) {
                let want = if name.ends_with("phase_deg") {
                    let p = r[q] - 360.0 * h[0] * delay;
                    // The same angle, wrapped to (-180, 180].
                    p - 360.0 * ((p - h[c]) / 360.0).round()
                } else {
                    r[q]
                };
                assert!(
                    (h[c] - want).abs() <= 1e-8 * want.abs().max(1.0),
                    "{corner}_{name} at {} Hz: {} against {want}",
                    h[0],
                    h[c]
                );
            }
        }
    }
}

/// `landscape --model half-car` gives at each cell the half car's `objective` at those gains.
#[test]
fn half_car_landscape_is_its_objective_at_each_cell() {
    let (header, rows) = csv(&[
        "landscape",
        "--model",
        "half-car",
        "--system",
        "semi-active",
        "--bs-steps",
        "2",
        "--bu-steps",
        "2",
        "--threads",
        "2",
    ]);
    assert_eq!(header, ["bs", "bu", "f"]);
    assert_eq!(rows.len(), 4);
    for r in &rows {
        let (bs, bu) = (r[0].to_string(), r[1].to_string());
        let (h, one) = csv_text(&[
            "objective",
            "--model",
            "half-car",
            "--system",
            "semi-active",
            "--bs",
            &bs,
            "--bu",
            &bu,
        ]);
        assert_eq!(h.last().unwrap(), "f");
        let f: f64 = one[0].last().unwrap().parse().unwrap();
        assert_eq!(f, r[2], "({bs}, {bu})");
    }
}

/// The door's refusals on the CLI: a speed for the quarter car's lone wheel, no speed for the
/// half car's response, a passive half car's gain grid, and the seat on a quarter car.
#[test]
fn model_flags_that_do_not_apply_are_refused() {
    for (args, said) in [
        (
            &["frequency", "--speed", "10"][..],
            "invalid --speed: applies to a model whose wheels follow",
        ),
        (
            &["frequency", "--model", "half-car"][..],
            "invalid --speed: the frequency response needs the vehicle's speed",
        ),
        (
            &["frequency", "--seat", "0.2"][..],
            "invalid --seat: applies to a model with a body (--model half-car)",
        ),
        (
            &["landscape", "--model", "half-car", "--ms", "300"][..],
            "invalid --ms: a half car's body mass is the body's `mass`",
        ),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(said));
    }
}

/// `sweep --model half-car`: each row's objective is the half car's `objective` at its
/// point, and a corner's metric comes once per axle.
#[test]
fn half_car_sweep_is_its_objective_point_by_point() {
    let (header, rows) = csv_text(&[
        "sweep",
        "--model",
        "half-car",
        "--system",
        "active",
        "--param",
        "bs=500,2500",
        "--metric",
        "f,max_travel",
        "--threads",
        "2",
    ]);
    assert_eq!(
        header,
        ["bs", "f", "front_max_travel", "rear_max_travel", "status"]
    );
    for r in &rows {
        assert_eq!(r[4], "success");
        let (_, one) = csv_text(&[
            "objective",
            "--model",
            "half-car",
            "--system",
            "active",
            "--bs",
            &r[0],
        ]);
        assert_eq!(one[0].last().unwrap(), &r[1], "bs = {}", r[0]);
    }
    // A half car's vehicle file, and a road given in time at the vehicle's --speed.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hc.toml");
    std::fs::write(&path, "mass = 640\na = 1.1\nb = 1.4\n[rear]\nks1 = 20000\n").unwrap();
    let p = path.to_str().unwrap();
    let (_, swept) = csv_text(&[
        "sweep",
        "--model",
        "half-car",
        "--vehicle",
        p,
        "--param",
        "bs=900",
        "--system",
        "active",
    ]);
    let (_, one) = csv_text(&[
        "objective",
        "--model",
        "half-car",
        "--vehicle",
        p,
        "--bs",
        "900",
        "--system",
        "active",
    ]);
    assert_eq!(swept[0][1], *one[0].last().unwrap());
    let (header, sine) = csv_text(&[
        "sweep",
        "--model",
        "half-car",
        "--road",
        "sine",
        "--speed",
        "10",
        "--t-end",
        "3",
        "--param",
        "amplitude=0.01,0.02",
        "--system",
        "active",
    ]);
    assert_eq!(header, ["amplitude", "f", "status"]);
    // The linear-ish response: twice the amplitude, about four times the objective.
    let f: Vec<f64> = sine.iter().map(|r| r[1].parse().unwrap()).collect();
    assert!((f[1] / f[0] - 4.0).abs() < 0.1, "{f:?}");
    qvm()
        .args(["sweep", "--param", "mass=500,600"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "is a vehicle body's: sweep it on a model with a body",
        ));
}

/// `clairvoyant --model half-car`: a force, a road and a travel per axle at every node, the
/// travel within the limit, and the semi-active optimum refused.
#[test]
fn half_car_clairvoyant_gives_each_axle_its_force() {
    let out = qvm()
        .args([
            "clairvoyant",
            "--model",
            "half-car",
            "--dt",
            "0.01",
            "--travel-limit",
            "0.06",
        ])
        .assert()
        .success();
    let stderr = String::from_utf8(out.get_output().stderr.clone()).unwrap();
    assert!(
        stderr.contains("f_star=") && stderr.contains("travel_limit_m=0.06"),
        "{stderr}"
    );
    let (header, rows) = csv(&[
        "clairvoyant",
        "--model",
        "half-car",
        "--dt",
        "0.01",
        "--travel-limit",
        "0.06",
    ]);
    assert_eq!(
        header,
        [
            "t_s",
            "front_road_m",
            "rear_road_m",
            "front_suspension_travel_m",
            "rear_suspension_travel_m",
            "front_force_N",
            "rear_force_N"
        ]
    );
    assert!(rows
        .iter()
        .all(|r| r[3].abs() <= 0.06 * (1.0 + 1e-6) && r[4].abs() <= 0.06 * (1.0 + 1e-6)));
    // The rear wheel meets the highest bump (bump 2, at 10 km/h) a wheelbase later.
    let peak = |c: usize| {
        rows.iter()
            .max_by(|a, b| a[c].total_cmp(&b[c]))
            .map(|r| r[0])
            .unwrap()
    };
    assert!((peak(1) - 2.25).abs() < 0.006, "{}", peak(1));
    assert!(
        (peak(2) - peak(1) - 2.4 / (10.0 / 3.6)).abs() < 0.011,
        "{}",
        peak(2)
    );
    qvm()
        .args([
            "clairvoyant",
            "--model",
            "half-car",
            "--device",
            "semi-active",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "the semi-active optimum is the quarter car's",
        ));
}

#[test]
fn half_car_controllers_tune_a_law_on_both_axles_against_its_bound() {
    let (header, rows) = csv_text(&["controllers", "--model", "half-car", "--laws", "groundhook"]);
    let laws: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(laws, ["passive", "groundhook", "clairvoyant"]);
    assert_eq!(
        header[..6],
        ["law", "system", "parameters", "at_edge", "f", "gap_closed"]
    );
    assert_eq!(rows.first().unwrap()[0], "passive");
    let last = rows.last().unwrap();
    assert_eq!((last[0].as_str(), last[5].as_str()), ("clairvoyant", "1.0"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let f = |r: &Vec<String>| r[col("f")].parse::<f64>().unwrap();
    let travel = |r: &Vec<String>| r[col("max_suspension_travel_m")].parse::<f64>().unwrap();
    // Passive sets the rattle space; every law is tuned at both axles and the bound is below
    // every row on its plant's limits.
    let limit = travel(&rows[0]);
    for p in ["front_bg=", "rear_bg="] {
        assert!(rows[1][col("parameters")].contains(p), "{:?}", rows[1]);
    }
    for r in &rows[1..rows.len() - 1] {
        let feasible = !r[col("note")].contains("infeasible");
        if feasible {
            assert!(travel(r) <= limit * (1.0 + 1e-9), "{r:?}");
        }
        assert!(f(r) > f(last), "{r:?}");
    }
    // Passive's row is the half car's own objective of its passive system.
    let (h, passive) = csv_text(&["objective", "--model", "half-car", "--system", "passive"]);
    let own: f64 = passive[0][h.iter().position(|c| c == "f").unwrap()]
        .parse()
        .unwrap();
    assert!(
        (f(&rows[0]) - own).abs() < 1e-9 * own,
        "{} {own}",
        f(&rows[0])
    );
}

#[test]
fn half_car_controllers_refuse_what_only_the_quarter_car_has() {
    for (args, why) in [
        (vec!["--plant", "linear"], "non-linear elements"),
        (vec!["--c-box-max", "9000"], "fixed range"),
    ] {
        let mut cmd = qvm();
        cmd.args(["controllers", "--model", "half-car"]).args(&args);
        cmd.assert().code(2).stderr(predicate::str::contains(why));
    }
}

#[test]
fn half_car_report_tabulates_both_axles_and_the_seat() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("half.md");
    qvm()
        .args(["report", "--model", "half-car", "--length", "100", "--out"])
        .arg(&out)
        .assert()
        .success();
    let md = std::fs::read_to_string(&out).unwrap();
    for figure in [
        "bumps_acceleration",
        "bumps_front_tire_force",
        "bumps_rear_tire_force",
        "iso_acceleration",
    ] {
        assert!(
            dir.path().join(format!("half_{figure}.svg")).exists(),
            "{figure}"
        );
    }
    let row = |table: &str, system: &str| -> Vec<String> {
        let at = md.find(table).unwrap();
        md[at..]
            .lines()
            .find(|l| l.starts_with(&format!("| {system} |")))
            .unwrap()
            .split('|')
            .map(|c| c.trim().to_string())
            .collect()
    };
    // The passive half car's front travel on the bumps is its simulation's, to the printed digits.
    let (header, rows) = csv(&["simulate", "--model", "half-car", "--system", "passive"]);
    let col = header
        .iter()
        .position(|h| h == "front_suspension_travel_m")
        .unwrap();
    let travel = rows.iter().map(|r| r[col].abs()).fold(0.0, f64::max);
    let bumps = row("## The paper's double bump", "passive");
    assert!(md.contains("front max suspension travel, m") && md.contains("peak seat acceleration"));
    assert_eq!(bumps[7], format!("{travel:.4}"), "{bumps:?}");
    // The ISO road's seat comfort is the comfort command's.
    let (h, comfort) = csv_text(&["comfort", "--model", "half-car", "--length", "100"]);
    let passive = comfort.iter().find(|r| r[0] == "passive").unwrap();
    let a_v: f64 = passive[h.iter().position(|c| c == "a_v_m_s2").unwrap()]
        .parse()
        .unwrap();
    let iso = row("## ISO 8608 road", "passive");
    assert_eq!(iso[4], format!("{a_v:.3}"), "{iso:?}");
}
