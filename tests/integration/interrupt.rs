//! Ctrl-C: SIGINT during planning stops the run after the current solver
//! call, writes the best plan so far marked `"complete": false` (whole, as
//! plan.json is written atomically) and exits with code 5.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::{assert_no_temp_files, temp_dir};

/// The scenario these tests stop: throwing with joints that turn at most
/// 0.01 rad/s, planned with `--joint-speed enforce`, so polish can pass no
/// iterate (the arm must turn to reach the box) and a stop during or after
/// iteration 0 finds no complete plan yet, whatever the iterate. Written to
/// `dir`; returns its path and the flags to plan it with.
fn unfinished_after_iteration_0(dir: &std::path::Path) -> (std::path::PathBuf, [&'static str; 2]) {
    let text = include_str!("../../scenarios/throwing.toml").to_string() + SLOW_JOINTS;
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("slow-throwing.toml");
    std::fs::write(&path, text).unwrap();
    (path, ["--joint-speed", "enforce"])
}

/// A robot whose joints turn at most 0.01 rad/s: with `--joint-speed
/// enforce`, polish passes no iterate of a scene whose units must move.
const SLOW_JOINTS: &str = "\n[robot]\njoint_speed = 0.01\n";

/// Knots of [`unfinished_after_iteration_0`]'s scenario.
const ITS_KNOTS: usize = 14;

/// tests/fixtures/scenario-logic.toml with its goal required and raised
/// (box centre z in [0.75, 1.05]: the box must be lifted), one knot more
/// (T = 4: a plan ends at rest, so a box still at rest at knot 1 cannot
/// rise in a last step that ends with v = 0), connections kept for one
/// knot and [`SLOW_JOINTS`], written to `dir`.
fn slow_lift_variant(dir: &std::path::Path) -> std::path::PathBuf {
    let text = include_str!("../fixtures/scenario-logic.toml")
        .replace("horizon = 3", "horizon = 4")
        .replace("continuity = 2", "continuity = 1")
        .replace("required = false", "required = true")
        .replace("min = [0.4, -0.3, 0.0]", "min = [0.4, -0.3, 0.6]")
        .replace("max = [1.0, 0.3, 0.6]", "max = [1.0, 0.3, 1.2]")
        + SLOW_JOINTS;
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("lift.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn sigint_writes_the_best_plan_so_far_and_exits_5() {
    let dir = temp_dir("sigint");
    let (scenario, flags) = unfinished_after_iteration_0(&dir.join("scenario"));
    let out = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_limms"))
        .arg("plan")
        .arg(&scenario)
        .args(flags)
        .args(["--json-log", "--out"])
        .arg(&out)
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
    let text = std::fs::read_to_string(out.join("plan.json")).expect("plan.json written");
    let plan: serde_json::Value = serde_json::from_str(&text).expect("plan.json is whole");
    assert_eq!(plan["complete"], serde_json::Value::Bool(false));
    assert!(plan["steps"]
        .as_array()
        .is_some_and(|s| s.len() == ITS_KNOTS));
    // No temporary file is left behind.
    assert_no_temp_files(&out);
    eprintln!("stopped {waited:?} after SIGINT");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--max-time`: once the budget is spent the run ends after its ADMM
/// iteration in progress, like Ctrl-C — the best plan so far, whole, marked
/// `"complete": false` with `"stopped_early": "time_budget"`, exit 5. With
/// 0.1 s, the budget is gone before iteration 0 ends (whose iterate does
/// not plan), so exactly one iteration runs.
#[test]
fn max_time_ends_the_run_with_the_best_plan_so_far_and_exits_5() {
    let dir = temp_dir("max-time");
    let out = dir.join("out");
    let (scenario, [flag, value]) = unfinished_after_iteration_0(&dir.join("scenario"));
    let (code, stdout, stderr) = crate::common::limms(&[
        "plan",
        scenario.to_str().unwrap(),
        flag,
        value,
        "--max-time",
        "0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 5, "{stdout}\n{stderr}");
    assert!(
        stderr.contains("time budget (--max-time) spent"),
        "{stderr}"
    );
    assert!(stdout.contains("(stopped: time budget spent)"), "{stdout}");
    let text = std::fs::read_to_string(out.join("plan.json")).expect("plan.json written");
    let plan: serde_json::Value = serde_json::from_str(&text).expect("plan.json is whole");
    assert_eq!(plan["complete"], serde_json::Value::Bool(false));
    assert_eq!(plan["stopped_early"], "time_budget");
    assert_eq!(plan["admm"]["iterations"].as_array().map(Vec::len), Some(1));
    assert!(plan["steps"]
        .as_array()
        .is_some_and(|s| s.len() == ITS_KNOTS));
    assert_no_temp_files(&out);
    let _ = std::fs::remove_dir_all(&dir);

    // A budget that is not a positive number of seconds is refused.
    for bad in ["0", "inf", "nan"] {
        let (code, _, stderr) = crate::common::limms(&["plan", "hardware-lift", "--max-time", bad]);
        assert_eq!(code, 2, "--max-time {bad}: {stderr}");
        assert!(
            stderr.contains("--max-time") && stderr.contains("a number of seconds > 0"),
            "{stderr}"
        );
    }
}

/// `bench --compare paper --max-time`: runs cut by the budget are labelled
/// `time budget` in the table and the JSON, and a ratio of runs that made no
/// plan says so. (0.1 s cuts both runs of the slow lift variant of the
/// tiny logic-seed scenario, planned with `--joint-speed enforce` so that
/// no iterate polishes: after their first iteration, or before their first
/// MIP solution.)
#[test]
fn bench_reports_runs_cut_by_their_time_budget() {
    let dir = temp_dir("bench-max-time");
    let json = dir.join("bench.json");
    let scenario = slow_lift_variant(&dir);
    let (code, stdout, stderr) = crate::common::limms(&[
        "bench",
        scenario.to_str().unwrap(),
        "--joint-speed",
        "enforce",
        "--compare",
        "paper",
        "--max-time",
        "0.1",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout}\n{stderr}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let runs = report["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for r in runs {
        assert_eq!(r["status"], "time_budget", "{r}");
        // Cut after its first iteration, or before its first MIP solution.
        let why = r["reason"].as_str().unwrap_or_default();
        match r["iterations"].as_u64() {
            Some(1) => assert!(why.starts_with("stopped after 1 ADMM iteration(s)"), "{r}"),
            Some(0) => assert!(
                why.starts_with("time budget spent before there was any plan"),
                "{r}"
            ),
            _ => panic!("more than one iteration in 0.1 s: {r}"),
        }
    }
    let ratio = &report["ratios"][0];
    assert_eq!(ratio["paper"], "time_budget");
    assert_eq!(ratio["limms"], "time_budget");
    assert_eq!(
        stdout.matches("| time budget ").count(),
        2,
        "both rows say why they stopped:\n{stdout}"
    );
    assert!(
        stdout.contains("logic-seed: paper / limms total time = ")
            && stdout.contains("not a ratio of plans (paper: time budget, limms: time budget)"),
        "{stdout}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A stop raised before the MIP has any solution leaves no plan to return:
/// the planner says so (exit 5 in the CLI) instead of searching on for a
/// first solution.
#[test]
fn a_stop_before_the_first_mip_solution_is_reported_as_such() {
    use limms::output::plan::EarlyStop;
    let s = limms::scenario::Scenario::load("hardware-lift").expect("built in");
    let stop = std::sync::atomic::AtomicBool::new(true);
    let settings = limms::planner::PlanSettings::default();
    let clock = Instant::now();
    let err = limms::planner::plan(&s, &settings, &stop, &mut |_| {})
        .expect_err("no plan without a MIP solution");
    assert!(
        matches!(
            err,
            limms::Error::Stopped {
                cause: EarlyStop::Interrupted,
                ..
            }
        ),
        "{err}"
    );
    assert_eq!(
        err.to_string(),
        "interrupted before there was any plan to write (during the search for a first MIP solution)"
    );
    // No MIP was solved: the stop is seen before the first search.
    assert!(
        clock.elapsed() < Duration::from_secs(5),
        "{:?}",
        clock.elapsed()
    );
}

/// A stop raised while the iteration that plans is being polished stops
/// nothing: the plan that passes the checker is returned complete.
/// hardware-lift's first iterate passes (iteration 0), and the stop is
/// raised as that iterate is offered for polish.
#[test]
fn a_stop_during_the_iteration_that_plans_leaves_the_plan_complete() {
    use limms::progress::{Progress, Stage};
    use std::sync::atomic::{AtomicBool, Ordering};
    let s = limms::scenario::Scenario::load("hardware-lift").expect("built in");
    let stop = AtomicBool::new(false);
    let settings = limms::planner::PlanSettings::default();
    let p = limms::planner::plan(&s, &settings, &stop, &mut |e| {
        if let Progress::Stage {
            iteration: 0,
            stage: Stage::Iterate,
        } = e
        {
            stop.store(true, Ordering::SeqCst);
        }
    })
    .expect("hardware-lift plans");
    assert_eq!(p.admm.iterations.len(), 1);
    assert!(stop.load(Ordering::SeqCst), "the stop was raised");
    assert!(p.check.passed, "max violation {}", p.check.max_violation);
    assert!(p.complete);
    assert_eq!(p.stopped_early, None);
}
