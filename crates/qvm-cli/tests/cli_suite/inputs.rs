//! Every input is applied or refused, class by class: sizes that would not fit in memory,
//! flags that do not apply to the run, and numerical failures reported as such.

use assert_cmd::Command;
use predicates::prelude::*;

fn qvm() -> Command {
    Command::cargo_bin("qvm-cli").unwrap()
}

fn refused(args: &[&str], flag: &str) {
    qvm()
        .args(args)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(flag));
}

fn stdout(args: &[&str]) -> String {
    String::from_utf8(
        qvm()
            .args(args)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone(),
    )
    .unwrap()
}

/// Class 1: a grid that would not fit in memory is refused before anything is allocated.
#[test]
fn sizes_that_would_not_fit_are_refused_naming_the_flags() {
    let max = usize::MAX.to_string();
    for (bs, bu) in [
        ("1000000", "1000000"),
        (max.as_str(), "2"),
        ("2", max.as_str()),
        ("70000", "1000"),
    ] {
        refused(
            &["landscape", "--bs-steps", bs, "--bu-steps", bu],
            "--bs-steps/--bu-steps",
        );
    }
    refused(
        &["frequency", "--frequencies", "100000000000"],
        "--frequencies",
    );
    refused(
        &[
            "landscape",
            "--bs-steps",
            "2",
            "--bu-steps",
            "2",
            "--threads",
            "100000",
        ],
        "--threads",
    );
}

/// Class 2: a flag that does not apply to the run is refused, and says what it applies to.
#[test]
fn flags_that_do_not_apply_are_refused_naming_the_flag() {
    let profile = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(profile.path(), "distance_m,height_m\n0,0\n10,0.01\n20,0\n").unwrap();
    let p = profile.path().to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        // Road flags without their road.
        (
            &["simulate", "--class", "Z"],
            "--class applies to --road iso8608",
        ),
        (
            &["simulate", "--length", "100"],
            "--length applies to --road iso8608",
        ),
        (&["simulate", "--seed", "3"], "--seed"),
        (&["simulate", "--gd-n0", "1e-4"], "--gd-n0"),
        (&["simulate", "--waviness", "2"], "--waviness"),
        (&["simulate", "--n-min", "0.1"], "--n-min"),
        (&["simulate", "--n-max", "1"], "--n-max"),
        (&["simulate", "--speed", "10"], "--speed"),
        (&["simulate", "--speed-end", "10"], "--speed-end"),
        (&["simulate", "--road", "sine", "--speed", "10"], "--speed"),
        (
            &["simulate", "--profile", p],
            "--profile applies to --road measured",
        ),
        (
            &[
                "simulate",
                "--road",
                "measured",
                "--profile",
                p,
                "--seed",
                "2",
            ],
            "--seed",
        ),
        (
            &["simulate", "--road", "iso8608", "--profile", p],
            "--profile",
        ),
        (
            &["comfort", "--road", "double-bump", "--class", "D"],
            "--class",
        ),
        (&["optimize", "--seed", "3"], "--seed"),
        (
            &[
                "optimize",
                "--objective",
                "weighted",
                "--road",
                "flat",
                "--length",
                "9",
            ],
            "--length",
        ),
        // Actuator flags on a system without an actuator.
        (
            &["simulate", "--system", "passive", "--lag", "0.01"],
            "--lag",
        ),
        (
            &[
                "simulate",
                "--system",
                "passive-linear",
                "--force-limit",
                "100",
            ],
            "--force-limit",
        ),
        (
            &["simulate", "--system", "passive", "--sample-rate", "100"],
            "--sample-rate",
        ),
        (
            &["simulate", "--system", "active", "--low-damping", "1,1"],
            "--low-damping",
        ),
        (
            &["simulate", "--system", "passive", "--low-damping", "1,1"],
            "--low-damping",
        ),
        // Gains on a system without a controller.
        (
            &["simulate", "--system", "passive", "--bs", "100"],
            "--bs: applies to the active",
        ),
        (
            &["simulate", "--system", "passive-linear", "--bu", "100"],
            "--bu",
        ),
        (&["objective", "--system", "passive", "--bs", "5"], "--bs"),
        (&["frequency", "--bu", "100"], "--bu"),
        // The report uses both of its roads: it has no --road.
        (&["report", "--road", "flat"], "--road"),
        (&["report", "--profile", p], "--profile"),
    ];
    for (args, message) in cases {
        refused(args, message);
    }
}

/// Class 2, the other side: the flags that apply change the run.
#[test]
fn flags_that_apply_change_the_run() {
    let base = ["simulate", "--dt-out", "0.01", "--t-end", "2"];
    let with = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        stdout(&args)
    };
    let pairs: &[(&[&str], &[&str])] = &[
        (
            &["--system", "active"],
            &["--system", "active", "--lag", "0.01"],
        ),
        (
            &["--system", "active"],
            &["--system", "active", "--force-limit", "300"],
        ),
        (
            &["--system", "semi-active"],
            &["--system", "semi-active", "--low-damping", "500,100"],
        ),
        (
            &["--system", "active"],
            &["--system", "active", "--bs", "100"],
        ),
        (
            &["--road", "iso8608"],
            &["--road", "iso8608", "--class", "D"],
        ),
        (
            &["--road", "iso8608"],
            &["--road", "iso8608", "--seed", "2"],
        ),
        (
            &["--road", "iso8608"],
            &["--road", "iso8608", "--speed", "10"],
        ),
    ];
    for (a, b) in pairs {
        assert_ne!(with(a), with(b), "{b:?} changed nothing");
    }
}

/// Class 4: a numerical failure is a run-time failure (exit 1) after the rows computed, not a
/// usage error.
#[test]
fn a_numerical_failure_exits_1_after_the_rows_computed() {
    let out = qvm()
        .args(["verify", "--rtol", "1e-4,1e-20"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("the run at rtol 1e-20 failed"))
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).unwrap();
    assert_eq!(
        text.lines().count(),
        2,
        "the header and the 1e-4 row: {text}"
    );
}

/// Class 3: a profile file's header is required and names its columns; errors name the file's
/// line; non-finite numbers and an output interval too coarse for the peaks are refused.
#[test]
fn silently_wrong_inputs_are_refused() {
    let file = |text: &str| {
        let f = tempfile::NamedTempFile::new().unwrap();
        std::fs::write(f.path(), text).unwrap();
        f
    };
    let cases = [
        (
            "0,0\n10,0.01\n20,0\n",
            "line 1: the header must name the columns",
        ),
        (
            "x,z\n0,0\n10,0.01\n",
            "line 1: the header must name the columns",
        ),
        (
            "distance_m,height_m\n0,0\n10,0.01\n5,0\n",
            "line 4: distance",
        ),
        (
            "distance_m,height_m\n0,0\n10,nan\n20,0\n",
            "line 3: 'nan' is not a finite number",
        ),
        ("distance_m,height_m\n0,0\n10\n", "line 3"),
    ];
    for (text, message) in cases {
        let f = file(text);
        refused(
            &[
                "simulate",
                "--road",
                "measured",
                "--profile",
                f.path().to_str().unwrap(),
            ],
            message,
        );
    }
    // Columns are found by name, in any order.
    let swapped = file("height_m,distance_m\n0,0\n0.01,10\n0,20\n");
    let straight = file("distance_m,height_m\n0,0\n10,0.01\n20,0\n");
    let run = |f: &tempfile::NamedTempFile| {
        stdout(&[
            "simulate",
            "--road",
            "measured",
            "--profile",
            f.path().to_str().unwrap(),
        ])
    };
    assert_eq!(run(&swapped), run(&straight));
    refused(&["compare", "--dt-out", "0.01"], "--dt-out");
}

/// Class 2 in a sweep: a law flag applies to every point it fits (a law axis keeps it), and
/// one that fits no point is refused naming it.
#[test]
fn sweep_flags_reach_the_points_they_fit_or_are_refused() {
    let f_of = |args: &[&str]| -> Vec<String> {
        stdout(args)
            .lines()
            .skip(1)
            .map(|l| l.split(',').rev().nth(1).unwrap().to_string())
            .collect()
    };
    // Kept on a law axis: the hybrid at blend 0.9 is the hybrid point of a blend axis.
    let kept = f_of(&[
        "sweep",
        "--system",
        "semi-active",
        "--blend",
        "0.9",
        "--param",
        "law=hybrid,add",
    ]);
    let swept = f_of(&[
        "sweep",
        "--system",
        "semi-active",
        "--param",
        "law=hybrid",
        "--param",
        "blend=0.9",
    ]);
    assert_eq!(kept[0], swept[0]);
    // The skyhook's gain on a law axis, and the range on the laws that have a variable damper.
    let bs = f_of(&["sweep", "--bs", "100", "--param", "law=skyhook,lqr"]);
    assert_eq!(bs[0], f_of(&["sweep", "--param", "bs=100"])[0]);
    let c = f_of(&[
        "sweep",
        "--system",
        "semi-active",
        "--c-max",
        "5000",
        "--param",
        "law=skyhook,add",
    ]);
    let add = f_of(&[
        "sweep",
        "--system",
        "semi-active",
        "--law",
        "add",
        "--param",
        "c_max=5000",
    ]);
    assert_eq!(c[1], add[0]);
    for (args, flag) in [
        (
            &["sweep", "--param", "system=passive", "--bs", "100"][..],
            "--bs",
        ),
        (
            &[
                "sweep",
                "--system",
                "semi-active",
                "--law",
                "add",
                "--param",
                "law=skyhook,add",
            ],
            "--law",
        ),
        (
            &[
                "sweep",
                "--system",
                "semi-active",
                "--c-max",
                "5000",
                "--param",
                "law=skyhook",
            ],
            "--c-max",
        ),
        (&["sweep", "--bs", "100", "--param", "bs=1,2"], "--bs"),
        (
            &["sweep", "--blend", "0.5", "--param", "ms=250,300"],
            "--blend",
        ),
        (
            &[
                "sweep",
                "--system",
                "semi-active",
                "--blend",
                "0.5",
                "--param",
                "law=add,skyhook",
            ],
            "--blend",
        ),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(format!(
                "invalid {flag}: reaches no point"
            )));
    }
}

/// Class 1 on a rough road: a run that drives the tire past its law's range fails naming the
/// tire and the range, in every command that runs it.
#[test]
fn a_tire_past_its_laws_range_is_named() {
    for args in [
        &[
            "simulate", "--system", "passive", "--road", "iso8608", "--class", "H",
        ][..],
        &["comfort", "--class", "H"],
    ] {
        qvm()
            .args(args)
            .assert()
            .code(1)
            .stderr(predicate::str::contains(
                "the tire deflection reached -0.5096 m at t = 2.5880 s (the first output sample past it), outside the -0.5026 to 1.7415 m",
            ));
    }
}

/// Class 3: a travel limit held only at the optimum's nodes, by forces that chatter between
/// them, is refused naming it; one the road allows is kept.
#[test]
fn a_travel_limit_too_tight_for_the_road_is_refused() {
    for limit in ["1e-7", "0.001"] {
        qvm()
            .args(["clairvoyant", "--travel-limit", limit])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(format!(
                "invalid --travel-limit = {limit}"
            )))
            .stderr(predicate::str::contains("loosen --travel-limit"));
    }
    let out = stdout(&["clairvoyant", "--travel-limit", "0.01"]);
    assert!(out.lines().count() > 4000, "the optimum's rows");
}

/// Class 2 for the vehicle: a Table 1 flag that no element law of the command's runs reads is
/// refused naming it; one that is read changes the run.
#[test]
fn vehicle_flags_no_run_reads_are_refused() {
    for (args, flag) in [
        (
            &["objective", "--system", "passive", "--ks", "30000"][..],
            "--ks",
        ),
        (&["simulate", "--system", "active", "--kt", "1e5"], "--kt"),
        (
            &["objective", "--system", "passive-linear", "--ks1", "30000"],
            "--ks1",
        ),
        (
            &[
                "objective",
                "--system",
                "passive",
                "--plant",
                "linear",
                "--kt3",
                "5",
            ],
            "--kt3",
        ),
        (&["optimize", "--csh", "4000"], "--csh"),
        (&["compare", "--kt", "2e5"], "--kt"),
        (&["frequency", "--ks2", "10"], "--ks2"),
        (&["clairvoyant", "--ks", "5e4"], "--ks"),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(format!(
                "invalid {flag}: no run of this command reads it"
            )));
    }
    let f = |args: &[&str]| stdout(args).lines().nth(1).unwrap().to_string();
    let base = f(&["objective", "--system", "passive"]);
    assert_ne!(
        base,
        f(&["objective", "--system", "passive", "--ks1", "20000"])
    );
    assert_ne!(
        f(&["objective", "--system", "passive-linear"]),
        f(&["objective", "--system", "passive-linear", "--ks", "30000"])
    );
}

/// The review's cases: a flag its runs do not read, a flag an axis replaces, a law's own check
/// in a sweep, an unstable frequency response, and the old flag names, each refused naming it.
#[test]
fn flags_the_runs_do_not_read_or_that_an_axis_replaces_are_refused() {
    for (args, says) in [
        (
            &["objective", "--csh1", "1000"][..],
            "invalid --csh1: no run of this command reads it",
        ),
        (
            &[
                "objective",
                "--system",
                "semi-active",
                "--law",
                "skyhook-on-off",
                "--csh2",
                "1",
            ],
            "invalid --csh2: no run",
        ),
        (
            &["frequency", "--system", "active", "--csh1", "1"],
            "invalid --csh1: no run",
        ),
        (
            &["sweep", "--param", "bs=841", "--csh", "1"],
            "invalid --csh: no run",
        ),
        (
            &["sweep", "--param", "ks=1000,50000"],
            "invalid --param ks: no point's run reads it",
        ),
        (
            &["sweep", "--param", "bs=1,2", "--law", "groundhook"],
            "invalid --param bs: point 1",
        ),
        (
            &[
                "sweep", "--law", "hybrid", "--blend", "1.5", "--param", "gain=1,2",
            ],
            "invalid --blend: point 1: invalid blend = 1.5",
        ),
        (
            &[
                "sweep",
                "--road",
                "iso8608",
                "--gd-n0",
                "1e-4",
                "--param",
                "class=A,B",
            ],
            "invalid --gd-n0: the sweep varies class",
        ),
        (
            &[
                "sweep", "--road", "iso8608", "--seed", "3", "--param", "seed=1,2",
            ],
            "invalid --seed",
        ),
        (
            &["sweep", "--metric", "f,f", "--param", "bs=1"],
            "invalid --metric: f is named twice",
        ),
        (&["sweep", "--param", "bs=1:2:1"], "N = 1 takes one value"),
        (
            &[
                "frequency",
                "--system",
                "active",
                "--bs",
                "0",
                "--bu",
                "5000",
            ],
            "invalid --bs: the closed loop with --bs = 0 and --bu = 5000 is unstable",
        ),
        (&["frequency", "--points", "3"], "--frequencies N"),
        (&["verify", "--csh1", "1"], "invalid --csh1: no run"),
        (
            &["report", "--out", "unused.md", "--csh", "1"],
            "invalid --csh: no run",
        ),
        (
            &[
                "clairvoyant",
                "--no-travel-limit",
                "--csh1",
                "1",
                "--t-end",
                "1",
            ],
            "invalid --csh1: no run",
        ),
        (
            &[
                "controllers",
                "--plant",
                "linear",
                "--no-travel-limit",
                "--csh2",
                "1",
            ],
            "invalid --csh2: no run",
        ),
        (
            &["optimize", "--objective", "weighted", "--alpha", "50"],
            "invalid --alpha: it weighs the wheel acceleration in the paper's objective",
        ),
    ] {
        qvm()
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says));
    }
    // What the runs do read still applies: a variable damper's c_sh1 sets its default range,
    // and passive-linear's k_s is swept.
    let f = |args: &[&str]| stdout(args).lines().nth(1).unwrap().to_string();
    let on_off = [
        "objective",
        "--system",
        "semi-active",
        "--law",
        "skyhook-on-off",
    ];
    assert_ne!(f(&on_off), f(&[&on_off[..], &["--csh1", "2000"]].concat()));
    let ks = stdout(&[
        "sweep",
        "--system",
        "passive-linear",
        "--param",
        "ks=30000,60000",
    ]);
    let rows: Vec<&str> = ks.lines().skip(1).collect();
    assert_ne!(rows[0].split(',').nth(1), rows[1].split(',').nth(1));
}

/// A failed system keeps its comfort row, NaN with its status, and the others are printed; the
/// exit is 1.
#[test]
fn comfort_keeps_the_rows_of_the_systems_that_ran() {
    let out = qvm()
        .args(["comfort", "--class", "H", "--length", "50"])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("1 of 4 systems failed"))
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    let rows: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(rows.len(), 4);
    let active = rows.iter().find(|r| r.starts_with("active,")).unwrap();
    assert!(
        active.contains(",NaN,") && active.contains("the run failed"),
        "{active}"
    );
    assert!(rows.iter().filter(|r| r.contains(",success")).count() == 3);
}

/// An infeasible semi-active optimum offers to loosen only the limits in force.
#[test]
fn infeasible_limits_name_only_those_in_force() {
    let err = qvm()
        .args([
            "clairvoyant",
            "--device",
            "semi-active",
            "--travel-limit",
            "1e-3",
            "--t-end",
            "1",
            "--dt",
            "0.01",
        ])
        .assert()
        .code(1)
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8(err).unwrap();
    assert!(
        err.contains("loosen --travel-limit or --no-contact, or widen the range"),
        "{err}"
    );
    assert!(!err.contains("--force-limit"), "{err}");
}

/// The half car names the tire that leaves its law's range, and which axle's.
#[test]
fn a_half_cars_tire_past_its_laws_range_is_named() {
    qvm()
        .args([
            "simulate", "--model", "half-car", "--road", "iso8608", "--class", "H", "--length",
            "50",
        ])
        .assert()
        .code(1)
        .stderr(predicate::str::contains(
            "the front tire deflection reached",
        ))
        .stderr(predicate::str::contains("outside the -0.5026 to 1.7415 m"));
}

/// comfort warns, per system, of what its runs warn of: a tire that would pull on the road.
#[test]
fn comfort_warns_of_a_negative_contact_force() {
    qvm()
        .args(["comfort", "--class", "G", "--length", "50"])
        .assert()
        .success()
        .stderr(predicate::str::contains(
            "warning: passive: the contact force F_z is negative",
        ));
}

/// A design's empty cell leaves its parameter out of that point: one design mixes passive and
/// controlled points.
#[test]
fn a_designs_empty_cell_leaves_the_parameter_out() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mix.csv");
    std::fs::write(&path, "system,bs\nactive,100\npassive,\n").unwrap();
    let out = stdout(&["sweep", "--points", path.to_str().unwrap()]);
    let rows: Vec<&str> = out.lines().collect();
    assert_eq!(rows[0], "system,bs,f,status");
    assert!(
        rows[2].starts_with("passive,,") && rows[2].ends_with(",success"),
        "{out}"
    );
    let passive = stdout(&["objective", "--system", "passive"]);
    assert_eq!(
        rows[2].split(',').nth(2),
        passive.lines().nth(1).unwrap().split(',').next_back()
    );
}
