//! The shell completions and man pages: generated from the flags, so every subcommand and
//! flag appears, and the scripts load in their shells.

use assert_cmd::Command;

fn qvm() -> Command {
    Command::cargo_bin("qvm-cli").unwrap()
}

fn stdout(args: &[&str]) -> String {
    let out = qvm()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    String::from_utf8(out).unwrap()
}

const SUBCOMMANDS: [&str; 14] = [
    "simulate",
    "optimize",
    "objective",
    "compare",
    "verify",
    "landscape",
    "comfort",
    "frequency",
    "controllers",
    "clairvoyant",
    "sweep",
    "report",
    "completions",
    "man",
];

#[test]
fn completions_name_every_subcommand_and_load_in_bash() {
    let bash = stdout(&["completions", "bash"]);
    for sub in SUBCOMMANDS {
        assert!(bash.contains(sub), "{sub}");
    }
    assert!(bash.contains("--model") && bash.contains("--rear-law"));
    // Bash loads it and registers the completion of qvm-cli.
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("qvm-cli.bash");
    std::fs::write(&script, &bash).unwrap();
    let check = std::process::Command::new("bash")
        .arg("-c")
        .arg(format!(
            "source {} && complete -p qvm-cli",
            script.display()
        ))
        .output()
        .unwrap();
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    assert!(String::from_utf8_lossy(&check.stdout).contains("qvm-cli"));
    assert!(stdout(&["completions", "zsh"]).starts_with("#compdef qvm-cli"));
    let fish = stdout(&["completions", "fish"]);
    assert!(fish.contains("complete -c qvm-cli") && fish.contains("simulate"));
    qvm().args(["completions", "tcsh"]).assert().code(2);
}

#[test]
fn man_pages_list_the_subcommands_and_each_ones_flags() {
    let main = stdout(&["man"]);
    assert!(main.contains(".TH qvm-cli 1"));
    for sub in SUBCOMMANDS {
        assert!(main.contains(&format!("qvm\\-cli\\-{sub}(1)")), "{sub}");
    }
    let simulate = stdout(&["man", "simulate"]);
    assert!(simulate.contains(".TH qvm-cli-simulate 1"));
    for flag in ["model", "rear\\-system", "seat", "tire\\-contact", "road"] {
        assert!(simulate.contains(&format!("\\-\\-{flag}")), "{flag}");
    }
    qvm()
        .args(["man", "simulat"])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("expected one of simulate"));
    // Where groff is installed, the pages render without a warning (-k: the UTF-8 of the
    // formulas through preconv).
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [("qvm-cli.1", &main), ("qvm-cli-simulate.1", &simulate)] {
        let page = dir.path().join(name);
        std::fs::write(&page, text).unwrap();
        if let Ok(out) = std::process::Command::new("groff")
            .args(["-k", "-man", "-Tutf8", "-ww", "-z"])
            .arg(&page)
            .output()
        {
            let warnings = String::from_utf8_lossy(&out.stderr);
            assert!(
                out.status.success() && warnings.is_empty(),
                "{name}: {warnings}"
            );
        }
    }
}
