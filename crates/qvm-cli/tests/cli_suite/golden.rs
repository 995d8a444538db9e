//! Golden outputs: every run of `tests/golden/cases.txt` prints what it printed when the outputs
//! were recorded (same header, same rows, every number within 1e-12 relative), so that a change
//! of structure cannot change a result unnoticed. `scripts/record-golden.sh` records them.

use std::path::{Path, PathBuf};
use std::process::Command;

const REL_TOL: f64 = 1e-12;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// `(name, arguments)` of every case.
fn cases() -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(golden_dir().join("cases.txt")).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (name, args) = l.split_once(':').expect("a case is `name: arguments`");
            let args = args.split_whitespace().map(str::to_string).collect();
            (name.trim().to_string(), args)
        })
        .collect()
}

/// Two numbers agree when they differ by at most `REL_TOL` of the larger, or of `scale` (the
/// largest magnitude in their column, so that values at rounding level near zero pass).
fn close(a: f64, b: f64, scale: f64) -> bool {
    if a.is_nan() || b.is_nan() {
        return a.is_nan() && b.is_nan();
    }
    a == b || (a - b).abs() <= REL_TOL * a.abs().max(b.abs()).max(scale)
}

/// Compares two texts token by token: numbers to tolerance, the rest exactly.
fn compare_tokens(what: &str, got: &str, want: &str) {
    let split = |s: &str| -> Vec<String> {
        s.split(|c: char| c.is_whitespace() || "=,|".contains(c))
            .filter(|t| !t.is_empty())
            .map(str::to_string)
            .collect()
    };
    let (g, w) = (split(got), split(want));
    assert_eq!(
        g.len(),
        w.len(),
        "{what}: token count\n got: {got}\nwant: {want}"
    );
    for (a, b) in g.iter().zip(&w) {
        match (a.parse::<f64>(), b.parse::<f64>()) {
            (Ok(x), Ok(y)) => assert!(close(x, y, 0.0), "{what}: {a} != {b}"),
            _ => assert_eq!(a, b, "{what}"),
        }
    }
}

/// Compares two CSV documents: same header, same row count, every cell.
fn compare_csv(what: &str, got: &str, want: &str) {
    let table = |s: &str| -> Vec<Vec<String>> {
        s.lines()
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect()
    };
    let (g, w) = (table(got), table(want));
    assert!(!w.is_empty(), "{what}: empty golden file");
    assert_eq!(g.first(), w.first(), "{what}: header");
    assert_eq!(g.len(), w.len(), "{what}: row count");
    let columns = w[0].len();
    let mut scale = vec![0.0f64; columns];
    for row in &w[1..] {
        for (s, cell) in scale.iter_mut().zip(row) {
            if let Ok(v) = cell.parse::<f64>() {
                if v.is_finite() {
                    *s = s.max(v.abs());
                }
            }
        }
    }
    for (i, (gr, wr)) in g.iter().zip(&w).enumerate().skip(1) {
        assert_eq!(gr.len(), wr.len(), "{what}: row {i} width");
        for (j, (a, b)) in gr.iter().zip(wr).enumerate() {
            match (a.parse::<f64>(), b.parse::<f64>()) {
                (Ok(x), Ok(y)) => assert!(
                    close(x, y, scale[j]),
                    "{what}: row {i}, column {}: {a} != {b}",
                    w[0][j]
                ),
                _ => assert_eq!(a, b, "{what}: row {i}, column {}", w[0][j]),
            }
        }
    }
}

fn run(args: &[String], dir: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_qvm-cli"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

#[test]
fn every_golden_case_reproduces_its_recorded_output() {
    let dir = golden_dir();
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cases = cases();
    assert!(cases.len() >= 30, "the golden set lost cases");
    for (name, args) in cases {
        if args.first().map(String::as_str) == Some("report") {
            let tmp = tempfile::tempdir().unwrap();
            let mut with_out = args.clone();
            with_out.push("--out".into());
            with_out.push(tmp.path().join("report.md").display().to_string());
            let out = run(&with_out, crate_dir);
            assert!(out.status.success(), "{name}: exit {:?}", out.status);
            let got = std::fs::read_to_string(tmp.path().join("report.md")).unwrap();
            let got: String = got
                .lines()
                .filter(|l| !l.contains("qvm-cli report"))
                .map(|l| format!("{l}\n"))
                .collect();
            let want = std::fs::read_to_string(dir.join(format!("{name}.md"))).unwrap();
            compare_tokens(&name, &got, &want);
            continue;
        }
        let out = run(&args, crate_dir);
        assert!(out.status.success(), "{name}: exit {:?}", out.status);
        let want = std::fs::read_to_string(dir.join(format!("{name}.csv"))).unwrap();
        compare_csv(&name, &String::from_utf8(out.stdout).unwrap(), &want);
        let stderr_file = dir.join(format!("{name}.stderr"));
        if stderr_file.exists() {
            let want = std::fs::read_to_string(stderr_file).unwrap();
            compare_tokens(
                &format!("{name} (stderr)"),
                &String::from_utf8(out.stderr).unwrap(),
                &want,
            );
        }
    }
}

#[test]
fn the_comparison_fails_on_a_changed_cell() {
    let want = "t_s,x_m\n0.0,1.0\n0.5,2.0\n";
    compare_csv("same", want, want);
    let changed = "t_s,x_m\n0.0,1.0\n0.5,2.000000001\n";
    assert!(std::panic::catch_unwind(|| compare_csv("changed", changed, want)).is_err());
    let shorter = "t_s,x_m\n0.0,1.0\n";
    assert!(std::panic::catch_unwind(|| compare_csv("shorter", shorter, want)).is_err());
    assert!(std::panic::catch_unwind(|| compare_tokens("stats", "nfev=10", "nfev=11")).is_err());
}
