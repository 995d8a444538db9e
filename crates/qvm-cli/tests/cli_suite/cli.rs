//! The command line as a user runs it: headers, row counts, values, exit codes and messages.

use assert_cmd::Command;
use predicates::prelude::*;
use std::io::Read;
use std::process::Stdio;

fn qvm() -> Command {
    Command::cargo_bin("qvm-cli").unwrap()
}

/// Each command line exits with code 2 and a message that names its flag.
fn assert_usage_errors(cases: &[(&[&str], &str)]) {
    for (args, flag) in cases {
        qvm()
            .args(*args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(*flag));
    }
}

fn stdout_of(args: &[&str]) -> String {
    let out = qvm()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    String::from_utf8(out).unwrap()
}

fn rows(csv: &str) -> Vec<Vec<String>> {
    csv.lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

const SIM_HEADER: &str = "t_s,road_m,body_displacement_m,body_velocity_m_s,body_acceleration_m_s2,wheel_displacement_m,wheel_velocity_m_s,wheel_acceleration_m_s2,suspension_travel_m,tire_deflection_m,device_force_N,device_on,tire_force_N,contact_force_N";

#[test]
fn simulate_header_rows_and_values() {
    let out = stdout_of(&["simulate", "--dt-out", "0.01", "--system", "passive-linear"]);
    let r = rows(&out);
    assert_eq!(out.lines().next().unwrap(), SIM_HEADER);
    assert_eq!(r.len(), 1 + 401);
    assert_eq!(r[1][0], "0.0");
    assert_eq!(r.last().unwrap()[0], "4.0");
    // Output times are the grid's decimals, without float noise (0.07, not 0.07000000000000001).
    for (k, row) in r[1..].iter().enumerate() {
        let exact = format!("{}.{:02}", k / 100, k % 100);
        assert_eq!(
            row[0].parse::<f64>().unwrap(),
            exact.parse::<f64>().unwrap()
        );
        assert!(row[0].len() <= 4, "{}", row[0]);
    }
    let peak = r[1..]
        .iter()
        .map(|row| row[2].parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    assert!((peak - 0.1306).abs() < 1e-3, "{peak}");
    // Every value parses and is finite.
    assert!(r[1..]
        .iter()
        .all(|row| row.len() == 14 && row.iter().all(|v| v.parse::<f64>().unwrap().is_finite())));
}

#[test]
fn simulate_semi_active_reports_stats_and_sliding_weights() {
    let assert = qvm()
        .args(["simulate", "--system", "semi-active", "--stats"])
        .assert()
        .success()
        .stderr(predicate::str::is_match(
            r"nfev=\d+ accepted=\d+ rejected=\d+ switches=\d+ slides=3 sliding_s=0\.0\d+ contact_loss_s=0\.0",
        )
        .unwrap());
    let out = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    let on: Vec<f64> = rows(&out)[1..]
        .iter()
        .map(|row| row[11].parse().unwrap())
        .collect();
    assert!(on.contains(&0.0) && on.contains(&1.0));
    assert!(on.iter().any(|w| *w > 0.0 && *w < 1.0));
}

#[test]
fn optimize_table2_rows_within_bounds() {
    let out = stdout_of(&["optimize", "--alpha", "5"]);
    let r = rows(&out);
    assert_eq!(
        out.lines().next().unwrap(),
        "start_bs,start_bu,bs,bu,f,iterations,evaluations,stop_reason"
    );
    assert_eq!(r.len(), 4);
    let starts: Vec<(f64, f64)> = r[1..]
        .iter()
        .map(|x| (x[0].parse().unwrap(), x[1].parse().unwrap()))
        .collect();
    assert_eq!(starts, vec![(0.0, 0.0), (2500.0, 1400.0), (5000.0, 2800.0)]);
    for row in &r[1..] {
        let bs: f64 = row[2].parse().unwrap();
        let bu: f64 = row[3].parse().unwrap();
        let f: f64 = row[4].parse().unwrap();
        assert!((0.0..=5000.0).contains(&bs) && (0.0..=2800.0).contains(&bu));
        assert!(f > 0.3 && f < 0.6, "{f}");
        assert!(row[5].parse::<usize>().unwrap() > 0);
        assert!(row[6].parse::<usize>().unwrap() > row[5].parse::<usize>().unwrap());
        assert!(["f_tol", "step_tol"].contains(&row[7].as_str()));
        // The reported f is what `objective` computes at the reported point.
        let obj = stdout_of(&[
            "objective",
            "--system",
            "active",
            "--bs",
            &row[2],
            "--bu",
            &row[3],
        ]);
        let again: f64 = rows(&obj)[1][4].parse().unwrap();
        assert!((again - f).abs() <= 1e-12 * f);
    }
}

#[test]
fn optimize_history_and_custom_start_and_bounds() {
    let out = stdout_of(&[
        "optimize",
        "--history",
        "--start",
        "100,100",
        "--bs-max",
        "2000",
        "--bu-max",
        "2000",
    ]);
    let r = rows(&out);
    assert_eq!(r[0], ["start", "iteration", "bs", "bu", "f"]);
    assert_eq!(r[1][..4], ["1", "0", "100.0", "100.0"]);
    let f: Vec<f64> = r[1..].iter().map(|x| x[4].parse().unwrap()).collect();
    assert!(f.windows(2).all(|w| w[1] <= w[0]));
    for x in &r[1..] {
        assert!(x[2].parse::<f64>().unwrap() <= 2000.0 && x[3].parse::<f64>().unwrap() <= 2000.0);
    }
}

#[test]
fn objective_and_verify() {
    // A passive system has no gains or law to print.
    let out = stdout_of(&["objective", "--system", "passive"]);
    let r = rows(&out);
    assert_eq!(r[0], ["system", "alpha", "f"]);
    assert_eq!(r[1][0], "passive");
    let f: f64 = r[1][2].parse().unwrap();
    assert!(f > 0.4 && f < 0.7);
    // On the linear plant: another number, Eq. 12-14's tangent.
    let lin = rows(&stdout_of(&[
        "objective",
        "--system",
        "passive",
        "--plant",
        "linear",
    ]));
    let f_lin: f64 = lin[1][2].parse().unwrap();
    assert!(f_lin != f && (0.4..0.7).contains(&f_lin));
    let out = stdout_of(&["verify", "--rtol", "1e-5,1e-8"]);
    let r = rows(&out);
    assert_eq!(
        r[0],
        [
            "rtol",
            "max_abs_error_body_m",
            "max_abs_error_wheel_m",
            "nfev"
        ]
    );
    let e1: f64 = r[1][1].parse().unwrap();
    let e2: f64 = r[2][1].parse().unwrap();
    assert!(e2 < e1 / 10.0 && e2 < 1e-7);
}

#[test]
fn compare_rows() {
    let out = stdout_of(&["compare"]);
    let r = rows(&out);
    assert_eq!(
        r[0],
        [
            "signal",
            "bump",
            "passive_peak",
            "active_peak",
            "semi_active_peak",
            "active_reduction_pct",
            "semi_active_reduction_pct"
        ]
    );
    // 4 signals x (peak, rms) x 2 bumps + comfort and safety per bump.
    assert_eq!(r.len(), 1 + 16 + 4);
    for row in &r[1..17] {
        let p: f64 = row[2].parse().unwrap();
        let a: f64 = row[3].parse().unwrap();
        let red: f64 = row[5].parse().unwrap();
        assert!((red - 100.0 * (1.0 - a / p)).abs() < 1e-9);
    }
    assert!(r.iter().any(|x| x[0] == "comfort_ok" && x[1] == "2"));
}

#[test]
fn usage_errors_exit_2_naming_the_flag() {
    let cases: &[(&[&str], &str)] = &[
        (&["simulate", "--bogus"], "--bogus"),
        (&["simulate", "--rtol", "abc"], "--rtol"),
        (&["simulate", "--rtol", "0"], "--rtol"),
        (&["simulate", "--bs", "-5"], "--bs"),
        (&["simulate", "--ms", "-1"], "--ms"),
        (&["simulate", "--t-end", "0"], "--t-end"),
        (&["simulate", "--dt-out", "-1"], "--dt-out"),
        (&["simulate", "--system", "hydro"], "--system"),
        (&["optimize", "--start", "9000,1"], "--start"),
        (&["optimize", "--start", "1"], "--start"),
        (&["optimize", "--alpha", "-1"], "--alpha"),
        (&["objective", "--system", "hydro"], "--system"),
        (
            &["simulate", "--vehicle", "/nonexistent/car.toml"],
            "--vehicle",
        ),
    ];
    assert_usage_errors(cases);
}

#[test]
fn vehicle_file_round_trip_and_precedence() {
    let dir = tempfile::tempdir().unwrap();
    // The shipped Table 1 file gives the defaults exactly.
    let shipped = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/terrain-vehicle.toml"
    );
    let base = stdout_of(&["simulate", "--dt-out", "0.1"]);
    let from_file = stdout_of(&["simulate", "--dt-out", "0.1", "--vehicle", shipped]);
    assert_eq!(base, from_file);
    // A file that changes one key; a flag overrides the file.
    let path = dir.path().join("heavy.toml");
    std::fs::write(&path, "ms = 400.0\n").unwrap();
    let p = path.to_str().unwrap();
    let heavy = stdout_of(&["simulate", "--dt-out", "0.1", "--vehicle", p]);
    assert_ne!(heavy, base);
    let flag = stdout_of(&["simulate", "--dt-out", "0.1", "--ms", "400"]);
    assert_eq!(heavy, flag);
    let back = stdout_of(&["simulate", "--dt-out", "0.1", "--vehicle", p, "--ms", "295"]);
    assert_eq!(back, base);
    // Unknown keys and bad values are usage errors naming the key.
    std::fs::write(&path, "mass = 1.0\n").unwrap();
    qvm()
        .args(["simulate", "--vehicle", p])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("mass"));
    std::fs::write(&path, "kt = -3.0\n").unwrap();
    qvm()
        .args(["simulate", "--vehicle", p])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("kt"));
}

#[test]
fn runtime_failure_exits_1_after_writing() {
    // A step cap the run cannot meet: the rows computed so far, then exit 1 with the reason.
    let assert = qvm()
        .args(["simulate", "--max-steps", "50", "--dt-out", "0.01"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("error: too many steps"));
    let out = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    let r = rows(&out);
    assert_eq!(out.lines().next().unwrap(), SIM_HEADER);
    assert!(r.len() > 2 && r.len() < 402, "{} rows", r.len());
    assert!(r[1..].iter().all(|row| row.len() == 14));
}

#[test]
fn broken_pipe_exits_0_quietly() {
    let bin = assert_cmd::cargo::cargo_bin("qvm-cli");
    let mut child = std::process::Command::new(bin)
        .args(["simulate", "--t-end", "100"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    {
        let mut stdout = child.stdout.take().unwrap();
        let mut buf = [0u8; 512];
        let n = stdout.read(&mut buf).unwrap();
        assert!(n > 0);
        drop(stdout);
    }
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn landscape_header_rows_and_thread_independence() {
    let args = ["landscape", "--bs-steps", "4", "--bu-steps", "3"];
    let one = stdout_of(&[&args[..], &["--threads", "1"]].concat());
    let two = stdout_of(&[&args[..], &["--threads", "2"]].concat());
    assert_eq!(one, two);
    let r = rows(&one);
    assert_eq!(r[0], ["bs", "bu", "f"]);
    assert_eq!(r.len(), 1 + 12);
    assert_eq!(r[1][..2], ["0.0", "0.0"]);
    assert_eq!(r[12][..2], ["5000.0", "2800.0"]);
    // Each cell is the objective at that point.
    let obj = stdout_of(&[
        "objective",
        "--system",
        "active",
        "--bs",
        &r[5][0],
        "--bu",
        &r[5][1],
    ]);
    assert_eq!(rows(&obj)[1][4], r[5][2]);
    qvm()
        .args(["landscape", "--bs-steps", "1"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--bs-steps"));
}

#[test]
fn iso_road_simulate_and_comfort() {
    let out = stdout_of(&[
        "simulate", "--road", "iso8608", "--class", "C", "--speed", "15", "--length", "60",
        "--seed", "1", "--dt-out", "0.01",
    ]);
    let r = rows(&out);
    assert_eq!(out.lines().next().unwrap(), SIM_HEADER);
    // 60 m at 15 m/s: 4 s, so 401 samples.
    assert_eq!(r.len(), 1 + 401);
    let road: Vec<f64> = r[1..].iter().map(|x| x[1].parse().unwrap()).collect();
    assert!(road.iter().any(|z| z.abs() > 1e-3));
    let out = stdout_of(&["comfort", "--length", "100", "--seed", "3"]);
    let r = rows(&out);
    assert_eq!(
        r[0],
        [
            "system",
            "law",
            "a_w_m_s2",
            "vdv_m_s1_75",
            "mtvv_m_s2",
            "crest_factor",
            "comfort_band",
            "rms_dynamic_tire_load_N",
            "dynamic_load_ratio",
            "max_suspension_travel_m",
            "status"
        ]
    );
    assert!(r[1..].iter().all(|x| x[10] == "success"));
    let systems: Vec<&str> = r[1..].iter().map(|x| x[0].as_str()).collect();
    assert_eq!(
        systems,
        ["passive-linear", "passive", "active", "semi-active"]
    );
    let laws: Vec<&str> = r[1..].iter().map(|x| x[1].as_str()).collect();
    assert_eq!(laws, ["", "", "skyhook", "skyhook"]);
    for x in &r[1..] {
        let a_w: f64 = x[2].parse().unwrap();
        let mtvv: f64 = x[4].parse().unwrap();
        assert!(a_w > 0.0 && mtvv >= a_w);
        assert!(x[6].contains("uncomfortable"));
    }
}

#[test]
fn measured_profile_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("road.csv");
    let mut text = String::from("distance_m,height_m\n");
    for i in 0..=100 {
        let x = i as f64 * 0.5;
        text.push_str(&format!("{x},{}\n", 0.02 * (x * 0.7).sin()));
    }
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let out = stdout_of(&[
        "simulate",
        "--road",
        "measured",
        "--profile",
        p,
        "--speed",
        "10",
        "--dt-out",
        "0.05",
    ]);
    let r = rows(&out);
    // 50 m at 10 m/s: 5 s.
    assert_eq!(r.len(), 1 + 101);
    let z: f64 = r[21][1].parse().unwrap(); // t = 1 s, x = 10 m
    assert!((z - 0.02 * (7.0f64).sin()).abs() < 1e-12);
    std::fs::write(&path, "distance_m,height_m\n0,0\n1,abc\n").unwrap();
    qvm()
        .args(["simulate", "--road", "measured", "--profile", p])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("line 3"));
}

#[test]
fn iso_usage_errors() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["simulate", "--road", "iso8608", "--class", "Z"],
            "--class",
        ),
        (
            &["simulate", "--road", "iso8608", "--speed", "-3"],
            "--speed",
        ),
        (
            &["simulate", "--road", "iso8608", "--n-min", "3"],
            "--n-min",
        ),
        (&["simulate", "--road", "measured"], "--profile"),
        (&["comfort", "--dt-out", "0.01"], "--dt-out"),
        (&["comfort", "--weighting", "wx"], "--weighting"),
    ];
    assert_usage_errors(cases);
}

#[test]
fn optimize_weighted_objective() {
    let out = stdout_of(&[
        "optimize",
        "--objective",
        "weighted",
        "--start",
        "2500,1400",
        "--length",
        "80",
    ]);
    let r = rows(&out);
    assert_eq!(r.len(), 2);
    let (bs, bu, f): (f64, f64, f64) = (
        r[1][2].parse().unwrap(),
        r[1][3].parse().unwrap(),
        r[1][4].parse().unwrap(),
    );
    assert!((0.0..=5000.0).contains(&bs) && (0.0..=2800.0).contains(&bu));
    assert!(f > 0.0 && f < 2.0, "{f}");
}

#[test]
fn frequency_response_rows_and_modes() {
    let assert = qvm()
        .args([
            "frequency",
            "--frequencies",
            "5",
            "--f-min",
            "0.01",
            "--f-max",
            "100",
        ])
        .assert()
        .success()
        .stderr(predicate::str::contains("body bounce: natural frequency"))
        .stderr(predicate::str::contains("wheel hop"));
    let out = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    let r = rows(&out);
    assert_eq!(r[0].len(), 9);
    assert_eq!(r[0][0], "f_Hz");
    assert_eq!(r.len(), 6);
    // At 0.01 Hz the body follows the road: gain 1, phase 0.
    let g: f64 = r[1][1].parse().unwrap();
    assert!((g - 1.0).abs() < 1e-3);
    qvm()
        .args(["frequency", "--f-min", "10", "--f-max", "1"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--f-min"));
}

#[test]
fn unilateral_tire_flag() {
    qvm()
        .args([
            "simulate",
            "--system",
            "passive-linear",
            "--tire-contact",
            "unilateral",
            "--stats",
        ])
        .assert()
        .success()
        .stderr(
            predicate::str::is_match(
                r"airborne=[1-9]\d* airborne_s=0\.\d+ longest_flight_s=0\.\d+",
            )
            .unwrap(),
        )
        .stderr(predicate::str::contains("contact_loss_s=0.0"));
}

#[test]
fn actuator_flags() {
    let out = stdout_of(&[
        "simulate",
        "--system",
        "active",
        "--force-limit",
        "300",
        "--sample-rate",
        "500",
        "--dt-out",
        "0.01",
    ]);
    let r = rows(&out);
    assert!(r[1..]
        .iter()
        .all(|x| x[10].parse::<f64>().unwrap().abs() <= 300.0));
    qvm()
        .args([
            "simulate",
            "--system",
            "semi-active",
            "--low-damping",
            "1000,0",
            "--stats",
        ])
        .assert()
        .success()
        .stderr(predicate::str::contains("injected_J=0.0"));
    for (args, flag) in [
        (&["simulate", "--force-limit", "0"][..], "--force-limit"),
        (&["simulate", "--sample-rate", "-5"][..], "--sample-rate"),
        (&["simulate", "--low-damping", "-1,0"][..], "--low-damping"),
        (&["simulate", "--lag", "-0.1"][..], "--lag"),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(flag));
    }
}

#[test]
fn report_writes_markdown_with_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sub").join("cmp.md");
    qvm()
        .args(["report", "--out", out.to_str().unwrap(), "--length", "60"])
        .assert()
        .success();
    let md = std::fs::read_to_string(&out).unwrap();
    for needle in [
        "## Settings",
        "## The paper's double bump",
        "## ISO 8608 road",
        "| semi-active |",
        "cmp_bumps_acceleration.svg",
        "qvm-cli report",
    ] {
        assert!(md.contains(needle), "{needle}");
    }
    for fig in [
        "cmp_bumps_acceleration.svg",
        "cmp_bumps_tire_force.svg",
        "cmp_iso_acceleration.svg",
    ] {
        let svg = std::fs::read_to_string(dir.path().join("sub").join(fig)).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("polyline"));
        // Tick labels are round numbers (at most two decimals here) and the axes name their
        // quantity and unit.
        for label in svg.split("text-anchor=\"end\">").skip(1) {
            let value = &label[..label.find('<').unwrap()];
            let decimals = value.split_once('.').map_or(0, |(_, d)| d.len());
            assert!(
                value.parse::<f64>().is_ok() && decimals <= 2,
                "{fig}: tick {value}"
            );
        }
        assert!(svg.contains(">time [s]<") && svg.contains(" [m/s²]<") || svg.contains(" [N]<"));
    }
    // The settings give a unit or words for every value: no None, inf or long float noise.
    let settings = &md[md.find("| setting |").unwrap()..md.find("## The paper's").unwrap()];
    for bad in ["None", "inf", "NaN"] {
        assert!(!settings.contains(bad), "{bad} in {settings}");
    }
    for row in settings.lines().skip(2).filter(|l| l.starts_with('|')) {
        let cells: Vec<&str> = row.split('|').collect();
        let value = cells[2].trim();
        assert!(value.chars().any(|c| c.is_alphabetic()), "no unit: {row}");
        for number in value.split(|c: char| !(c.is_ascii_digit() || c == '.')) {
            assert!(number.len() <= 8, "long number {number} in {row}");
        }
    }
}

/// An explicit flag is applied even when it equals the general default: `--length 500` on the
/// weighted objective (whose own road is 200 m long) drives 500 m.
#[test]
fn explicit_iso_length_applies_to_the_weighted_objective() {
    let f = |extra: &[&str]| {
        let mut args = vec![
            "optimize",
            "--objective",
            "weighted",
            "--start",
            "2500,1400",
        ];
        args.extend_from_slice(extra);
        rows(&stdout_of(&args))[1][4].clone()
    };
    let default = f(&[]);
    assert_eq!(default, f(&["--length", "200"]));
    assert_ne!(default, f(&["--length", "500"]));
}

#[test]
fn laws_apply_where_they_run_and_are_refused_elsewhere() {
    let out = stdout_of(&["objective", "--system", "semi-active", "--law", "add"]);
    let r = rows(&out);
    // A law on the variable damper says its range: Table 1's c_sh1 / 2 to 2 c_sh1.
    assert_eq!(r[0], ["system", "law", "c_min", "c_max", "alpha", "f"]);
    assert_eq!(r[1][1..4], ["add", "1741.0", "6964.0"]);
    // A law's parameter changes the run; the damper range does too.
    let f = |extra: &[&str]| {
        let mut args = vec!["objective", "--system", "semi-active", "--law", "hybrid"];
        args.extend_from_slice(extra);
        rows(&stdout_of(&args))[1].last().unwrap().clone()
    };
    assert_ne!(f(&[]), f(&["--blend", "0.9"]));
    assert_ne!(f(&[]), f(&["--c-max", "4000"]));
    assert_usage_errors(&[
        (&["simulate", "--law", "add"], "--law"),
        (&["simulate", "--system", "active", "--law", "add"], "--law"),
        (
            &[
                "simulate",
                "--system",
                "semi-active",
                "--law",
                "add",
                "--blend",
                "0.5",
            ],
            "--blend",
        ),
        (
            &["simulate", "--system", "active", "--c-min", "100"],
            "--c-min",
        ),
        (
            &[
                "simulate",
                "--system",
                "semi-active",
                "--law",
                "add",
                "--c-min",
                "9000",
            ],
            "--c-min",
        ),
        (
            &[
                "simulate",
                "--system",
                "semi-active",
                "--law",
                "add",
                "--lag",
                "0.01",
            ],
            "--lag",
        ),
        (
            &["optimize", "--law", "add", "--system", "semi-active"],
            "--law",
        ),
        (
            &["optimize", "--law", "hybrid", "--start", "1,2,3"],
            "--start",
        ),
        (
            &["optimize", "--law", "hybrid", "--bs-max", "100"],
            "--bs-max",
        ),
        (&["clairvoyant", "--travel-limit", "0"], "--travel-limit"),
        (&["clairvoyant", "--dt", "1e-7"], "--dt"),
        (&["clairvoyant", "--c-max", "5000"], "--c-min and --c-max"),
        (&["clairvoyant", "--dt", "0.5"], "too coarse"),
        (
            &["clairvoyant", "--device", "semi-active", "--dt", "0.1"],
            "too coarse",
        ),
        (
            &["clairvoyant", "--device", "semi-active", "--c-min", "-1"],
            "--c-min",
        ),
        (
            &["controllers", "--c-max", "3000", "--c-box-min", "500"],
            "--c-box-min",
        ),
        (&["controllers", "--c-box-min", "2e4"], "--c-box-min"),
        (&["controllers", "--plant", "rigid"], "--plant"),
        (
            &["controllers", "--plant", "linear", "--plant", "linear"],
            "twice",
        ),
        (&["controllers", "--c-box-max", "1e300"], "--c-box-max"),
        (
            &[
                "simulate",
                "--system",
                "semi-active",
                "--law",
                "add",
                "--c-max",
                "1e300",
            ],
            "--c-max",
        ),
        (
            &["controllers", "--plant", "linear", "--dt", "0.07"],
            "--dt = 0.07",
        ),
        (
            &["sweep", "--param", "bs=1,2", "--param", "bs=3,4"],
            "named twice",
        ),
        (
            &[
                "sweep", "--param", "bs=1", "--metric", "a_w", "--dt-out", "0.01",
            ],
            "--dt-out",
        ),
        (&["controllers", "--dt", "1"], "--dt"),
        (
            &[
                "simulate",
                "--system",
                "passive-linear",
                "--plant",
                "linear",
            ],
            "--plant",
        ),
        (
            &["simulate", "--model", "half-car", "--plant", "linear"],
            "--plant",
        ),
    ]);
}

#[test]
fn clairvoyant_semi_active_prints_c_within_its_range() {
    let out = qvm()
        .args([
            "clairvoyant",
            "--device",
            "semi-active",
            "--t-end",
            "1.2",
            "--dt",
            "0.01",
            "--c-max",
            "5000",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let csv = String::from_utf8(out.stdout).unwrap();
    let r = rows(&csv);
    let col = |name: &str| r[0].iter().position(|c| c == name).unwrap();
    assert_eq!(r.len(), 1 + 121);
    for row in &r[1..] {
        let c: f64 = row[col("damping_N_s_m")].parse().unwrap();
        assert!((1741.0..=5000.0).contains(&c), "{c}");
        // D = -c v: the damper only dissipates.
        let v: f64 = row[col("body_velocity_m_s")].parse::<f64>().unwrap()
            - row[col("wheel_velocity_m_s")].parse::<f64>().unwrap();
        let d: f64 = row[col("force_N")].parse().unwrap();
        assert!(
            (d + c * v).abs() <= 1e-9 * c * v.abs().max(1e-12),
            "{d} {c} {v}"
        );
    }
    let stderr = String::from_utf8(out.stderr).unwrap();
    let get = |key: &str| -> f64 {
        stderr
            .split_whitespace()
            .find_map(|kv| kv.strip_prefix(key))
            .unwrap()
            .parse()
            .unwrap()
    };
    assert_eq!((get("c_min="), get("c_max=")), (1741.0, 5000.0));
    assert!(get("violation=") <= 1e-6, "{stderr}");
    assert!(
        (get("linear_replay_f=") / get("f=") - 1.0).abs() < 2e-2,
        "{stderr}"
    );
    // Limits that no damping meets are a failure (exit 1) naming them, as for the actuator.
    qvm()
        .args([
            "clairvoyant",
            "--device",
            "semi-active",
            "--t-end",
            "1.2",
            "--dt",
            "0.01",
            "--force-limit",
            "1",
        ])
        .assert()
        .code(1)
        .stderr(
            predicate::str::contains("infeasible")
                .and(predicate::str::contains("the force limit 1 N")),
        );
}

#[test]
fn clairvoyant_prints_the_optimum_per_node() {
    let out = qvm()
        .args(["clairvoyant", "--dt", "0.002"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let csv = String::from_utf8(out.stdout).unwrap();
    let r = rows(&csv);
    assert_eq!(r[0][0], "t_s");
    assert_eq!(r.len(), 1 + 2001);
    assert!(r[1..]
        .iter()
        .all(|row| row.iter().all(|v| v.parse::<f64>().unwrap().is_finite())));
    let stderr = String::from_utf8(out.stderr).unwrap();
    let f_star: f64 = stderr
        .split_whitespace()
        .find_map(|kv| kv.strip_prefix("f_star="))
        .unwrap()
        .parse()
        .unwrap();
    assert!((0.05..0.07).contains(&f_star), "{stderr}");
    // An infeasible set of limits is a failure (exit 1) naming them and the flags to loosen.
    qvm()
        .args([
            "clairvoyant",
            "--t-end",
            "1",
            "--dt",
            "0.002",
            "--travel-limit",
            "0.001",
            "--force-limit",
            "10",
            "--no-contact",
        ])
        .assert()
        .code(1)
        .stderr(
            predicate::str::contains("infeasible")
                .and(predicate::str::contains("--travel-limit"))
                .and(predicate::str::contains("force limit 10 N")),
        );
}

/// The least and most `c = -D / v` of a CSV's `device` and `travel-rate` columns where the
/// damper moves.
fn damping_span(csv: &str, force: &str, body: &str, wheel: &str) -> (f64, f64) {
    let r = rows(csv);
    let col = |name: &str| r[0].iter().position(|c| c == name).unwrap();
    let (d, vs, vu) = (col(force), col(body), col(wheel));
    r[1..]
        .iter()
        .map(|row| {
            let f = |i: usize| row[i].parse::<f64>().unwrap();
            (f(d), f(vs) - f(vu))
        })
        .filter(|(_, v)| v.abs() > 1e-6)
        .map(|(d, v)| -d / v)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), c| {
            (lo.min(c), hi.max(c))
        })
}

#[test]
fn the_damper_range_follows_the_vehicles_csh1() {
    // The vehicle's default, and a given end that keeps the other at the vehicle's default.
    for (extra, hi_expected) in [(&[][..], 2000.0), (&["--c-max", "3000"][..], 3000.0)] {
        let mut args = vec![
            "simulate",
            "--system",
            "semi-active",
            "--law",
            "skyhook-on-off",
            "--csh1",
            "1000",
            "--dt-out",
            "0.0005",
        ];
        args.extend_from_slice(extra);
        let csv = stdout_of(&args);
        let (lo, hi) = damping_span(
            &csv,
            "device_force_N",
            "body_velocity_m_s",
            "wheel_velocity_m_s",
        );
        assert!(
            (lo - 500.0).abs() < 1e-6 && (hi - hi_expected).abs() < 1e-5,
            "{extra:?}: [{lo}, {hi}]"
        );
    }
    assert_usage_errors(&[(
        &[
            "simulate",
            "--system",
            "semi-active",
            "--law",
            "add",
            "--csh1",
            "1000",
            "--c-min",
            "2500",
        ],
        "--c-max = 2000",
    )]);
}

#[test]
fn each_half_car_axles_damper_range_follows_its_csh1() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("car.toml");
    std::fs::write(&path, "[front]\ncsh1 = 1000\n[rear]\ncsh1 = 3000\n").unwrap();
    let csv = stdout_of(&[
        "simulate",
        "--model",
        "half-car",
        "--system",
        "semi-active",
        "--law",
        "skyhook-on-off",
        "--vehicle",
        path.to_str().unwrap(),
        "--dt-out",
        "0.0005",
    ]);
    for (axle, expected) in [("front", (500.0, 2000.0)), ("rear", (1500.0, 6000.0))] {
        let (lo, hi) = damping_span(
            &csv,
            &format!("{axle}_device_force_N"),
            &format!("{axle}_body_velocity_m_s"),
            &format!("{axle}_wheel_velocity_m_s"),
        );
        assert!(
            (lo - expected.0).abs() < 1e-6 && (hi - expected.1).abs() < 1e-5,
            "{axle}: [{lo}, {hi}]"
        );
    }
}
