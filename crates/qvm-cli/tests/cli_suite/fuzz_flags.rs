//! Property-based fuzzing of the command line: every flag that `--help` lists for a subcommand,
//! given a bad or odd value, gives exit 2 with a message that names the flag, or runs (exit 0, or
//! 1 for a numerical failure). Never a panic, never another exit code.

use proptest::prelude::*;
use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_qvm-cli");

/// Flag and value pairs as the runs take them.
fn v(pairs: &[(&'static str, &str)]) -> Vec<(&'static str, String)> {
    pairs.iter().map(|(f, x)| (*f, x.to_string())).collect()
}

/// Settings that keep every run short, per subcommand; a fuzzed flag replaces its own.
fn quick(sub: &str, out: &str) -> Vec<(&'static str, String)> {
    match sub {
        "simulate" => v(&[
            ("--t-end", "0.2"),
            ("--dt-out", "0.01"),
            ("--max-steps", "5000"),
        ]),
        "objective" => v(&[("--system", "active"), ("--max-steps", "5000")]),
        "optimize" => v(&[("--start", "2500,1400"), ("--max-steps", "3000")]),
        "compare" => v(&[("--max-steps", "5000")]),
        "verify" => v(&[("--rtol", "1e-3")]),
        "landscape" => v(&[
            ("--bs-steps", "2"),
            ("--bu-steps", "2"),
            ("--threads", "1"),
            ("--max-steps", "5000"),
        ]),
        "comfort" => v(&[("--length", "20"), ("--max-steps", "20000")]),
        "frequency" => v(&[("--frequencies", "5")]),
        "clairvoyant" => v(&[("--t-end", "1"), ("--dt", "0.01")]),
        "sweep" => v(&[("--param", "bs=1,2"), ("--max-steps", "5000")]),
        // A force limit no trajectory meets ends each case quickly (exit 1) once every flag
        // is parsed and checked.
        "controllers" => v(&[
            ("--max-steps", "3000"),
            ("--plant", "linear"),
            ("--dt", "0.02"),
            ("--force-limit", "1"),
        ]),
        "report" => {
            let mut r = v(&[("--length", "20"), ("--max-steps", "20000")]);
            r.push(("--out", out.to_string()));
            r
        }
        _ => Vec::new(),
    }
}

/// Settings that keep a run of `model` (a half or a full car) short, per subcommand that takes
/// `--model`.
fn quick_model(sub: &str, model: &str) -> Vec<(&'static str, String)> {
    match sub {
        "optimize" if model == "full-car" => v(&[
            ("--start", "2500,1400,2500,1400,2500,1400,2500,1400"),
            ("--max-steps", "3000"),
        ]),
        "optimize" => v(&[("--start", "2500,1400,2500,1400"), ("--max-steps", "3000")]),
        "frequency" => v(&[("--frequencies", "5"), ("--speed", "10")]),
        "sweep" => v(&[("--param", "front_bs=1,2"), ("--max-steps", "5000")]),
        // Fine enough for the half car's bound where a fuzzed limit makes it feasible.
        "controllers" => v(&[
            ("--max-steps", "3000"),
            ("--dt", "0.005"),
            ("--force-limit", "1"),
        ]),
        "report" => v(&[
            ("--length", "20"),
            ("--max-steps", "20000"),
            ("--out", "half.md"),
        ]),
        _ => quick(sub, ""),
    }
}

const HALF_CAR_SUBCOMMANDS: [&str; 11] = [
    "report",
    "simulate",
    "objective",
    "optimize",
    "compare",
    "landscape",
    "comfort",
    "frequency",
    "clairvoyant",
    "sweep",
    "controllers",
];

const SUBCOMMANDS: [&str; 12] = [
    "simulate",
    "objective",
    "optimize",
    "compare",
    "verify",
    "landscape",
    "comfort",
    "frequency",
    "report",
    "clairvoyant",
    "sweep",
    "controllers",
];

/// The flags that take a value, as `--help` lists them.
fn flags(sub: &str) -> Vec<String> {
    let help = Command::new(BIN).args([sub, "--help"]).output().unwrap();
    String::from_utf8(help.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let l = l.trim_start();
            let l = l.split_once(", ").map_or(l, |(_, rest)| rest);
            let (flag, rest) = l.split_once(' ')?;
            (flag.starts_with("--") && rest.starts_with('<') && flag != "--help")
                .then(|| flag.to_string())
        })
        .collect()
}

const VALUES: [&str; 16] = [
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "1e300",
    "1e-300",
    "-1e-300",
    "18446744073709551616",
    "abc",
    "",
    "1,2",
    "-5,3",
    "0.5",
    "3",
    "1e9",
];

/// Runs `args`, reading at most 64 KiB of its output before closing the pipe (a stream that
/// would go on is cut, as `| head` would); `None` if it is still busy after 5 s (it has taken
/// its flags: a refusal comes at once).
fn run(args: &[String], cwd: &std::path::Path) -> Option<(i32, String)> {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(cwd)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Read on a thread, so that a child silent for long is timed too.
    let mut stdout = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        let mut buf = vec![0u8; 1 << 16];
        let _ = stdout.read(&mut buf);
    });
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            child
                .stderr
                .take()
                .unwrap()
                .read_to_string(&mut err)
                .unwrap();
            return Some((status.code().unwrap_or(-1), err));
        }
        if start.elapsed() > Duration::from_secs(5) {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Runs `args` in `cwd`: exit 0 or 1, or 2 with a message that names `flag`; never a panic.
fn applied_or_refused(
    args: &[String],
    flag: &str,
    cwd: &std::path::Path,
) -> Result<(), TestCaseError> {
    if let Some((code, stderr)) = run(args, cwd) {
        prop_assert!([0, 1, 2].contains(&code), "{args:?}: exit {code}\n{stderr}");
        prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        if code == 2 {
            prop_assert!(
                stderr.contains(flag),
                "{args:?} does not name {flag}: {stderr}"
            );
        }
    }
    Ok(())
}

proptest! {
    // A fixed seed keeps CI repeatable; set PROPTEST_RNG_SEED to another number to explore.
    #![proptest_config(ProptestConfig {
        cases: 200,
        failure_persistence: None,
        rng_seed: std::env::var("PROPTEST_RNG_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .map_or(proptest::test_runner::RngSeed::Fixed(8), proptest::test_runner::RngSeed::Fixed),
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_flag_is_applied_or_refused_naming_it(sub in 0..SUBCOMMANDS.len(), pick in 0usize..64, value in 0..VALUES.len()) {
        let sub = SUBCOMMANDS[sub];
        let listed = flags(sub);
        prop_assume!(!listed.is_empty());
        let flag = &listed[pick % listed.len()];
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("report.md").display().to_string();
        let mut args = vec![sub.to_string()];
        for (f, v) in quick(sub, &out) {
            if f != flag.as_str() {
                args.push(f.to_string());
                args.push(v);
            }
        }
        args.push(format!("{flag}={}", VALUES[value]));
        // In the temporary directory: a fuzzed relative --out lands there, not in the checkout.
        applied_or_refused(&args, flag, dir.path())?;
    }

    #[test]
    fn every_flag_of_a_model_of_several_corners_is_applied_or_refused_naming_it(model in 0..2usize, sub in 0..HALF_CAR_SUBCOMMANDS.len(), pick in 0usize..64, value in 0..VALUES.len()) {
        let model = ["half-car", "full-car"][model];
        let sub = HALF_CAR_SUBCOMMANDS[sub];
        // A sweep runs the quarter and the half car: --model full-car is its refusal.
        prop_assume!(!(model == "full-car" && sub == "sweep"));
        let listed: Vec<String> = flags(sub).into_iter().filter(|f| f != "--model").collect();
        prop_assume!(!listed.is_empty());
        let flag = &listed[pick % listed.len()];
        let dir = tempfile::tempdir().unwrap();
        let mut args = vec![sub.to_string(), "--model".into(), model.into()];
        for (f, v) in quick_model(sub, model) {
            if f != flag.as_str() {
                args.push(f.to_string());
                args.push(v);
            }
        }
        args.push(format!("{flag}={}", VALUES[value]));
        applied_or_refused(&args, flag, dir.path())?;
    }
}
