//! Ctrl-C: SIGINT during planning stops the run after the current solver
//! call, writes the best plan so far marked `"complete": false` (whole, as
//! plan.json is written atomically) and exits with code 5.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::{assert_no_temp_files, temp_dir};

#[test]
fn sigint_writes_the_best_plan_so_far_and_exits_5() {
    let dir = temp_dir("sigint");
    let mut child = Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(["plan", "throwing", "--json-log", "--out"])
        .arg(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("limms runs");
    let pid = child.id();
    // Wait for the first ADMM iteration, then interrupt.
    let stdout = child.stdout.take().unwrap();
    let mut lines = BufReader::new(stdout).lines();
    let first = lines
        .by_ref()
        .map_while(Result::ok)
        .find(|l| l.contains("\"iteration\""));
    assert!(first.is_some(), "no iteration was reported");
    let sent = Instant::now();
    let status = Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success());
    // A watchdog ends a hung child so the test fails instead of hanging.
    let watchdog = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_secs(180));
        let _ = Command::new("kill")
            .args(["-KILL", &pid.to_string()])
            .status();
    });
    let rest: Vec<String> = lines.map_while(Result::ok).collect();
    let code = child.wait().unwrap().code();
    let waited = sent.elapsed();
    drop(watchdog);
    assert_eq!(
        code,
        Some(5),
        "exit code after SIGINT (stdout tail: {rest:?})"
    );
    assert!(
        waited < Duration::from_secs(120),
        "stopped after {waited:?}"
    );
    let text = std::fs::read_to_string(dir.join("plan.json")).expect("plan.json written");
    let plan: serde_json::Value = serde_json::from_str(&text).expect("plan.json is whole");
    assert_eq!(plan["complete"], serde_json::Value::Bool(false));
    assert!(plan["steps"].as_array().is_some_and(|s| s.len() == 14));
    // No temporary file is left behind.
    assert_no_temp_files(&dir);
    eprintln!("stopped {waited:?} after SIGINT");
    let _ = std::fs::remove_dir_all(&dir);
}
