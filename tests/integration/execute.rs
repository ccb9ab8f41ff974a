//! Plans executed by actuated units in MuJoCo (`limms simulate --execute`,
//! README "Executed by the robots"), in the MuJoCo venv of `mujoco.rs`.
//!
//! The plan executed is hardware-lift's lifted arm (planned fresh) held
//! for two steps: the unit's base latched on the box, its tip on the wall
//! anchor, the box in the air. At the prototype's 31 N·m the servos hold
//! it; at 5 N·m one cannot, and the box sinks.

use std::path::Path;

use limms::output::plan::Plan;
use limms::output::simulation::ExecutionReport;

use crate::common::{assert_no_temp_files, limms, temp_dir};
use crate::mujoco::python;

/// hardware-lift's last knot (the box lifted, held by the arm) as a plan
/// of three knots 1 s apart.
fn held_arm() -> Plan {
    let dir = temp_dir("execute-plan");
    let (code, out, err) = limms(&[
        "plan",
        "hardware-lift",
        "--out",
        dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{out}{err}");
    let mut plan = limms::output::read_plan(&dir.join("plan.json")).unwrap();
    let last = plan.steps.last().unwrap().clone();
    assert!(last.boxes[0].position[2] > plan.scenario.boxes[0].start[2] + 0.1);
    plan.steps = (0..3)
        .map(|t| {
            let mut st = last.clone();
            st.index = t;
            st.time = t as f64;
            st.dt = (t < 2).then_some(1.0);
            st
        })
        .collect();
    plan.scenario.horizon = 3;
    plan
}

/// Writes `plan` and runs `limms simulate --execute` on it: (exit code,
/// stdout, the report beside the plan).
fn execute(name: &str, plan: &Plan) -> (i32, String, ExecutionReport) {
    let dir = temp_dir(name);
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, plan).unwrap();
    let (code, out, err) = limms(&[
        "simulate",
        path.to_str().unwrap(),
        "--execute",
        "--python",
        python().to_str().unwrap(),
    ]);
    println!("{out}{err}");
    assert!(code == 0 || code == 1, "exit {code}:\n{out}{err}");
    assert_no_temp_files(&dir);
    let report = read(&dir.join("execution.json"));
    assert_eq!(code == 0, report.passed, "{out}");
    assert!(out.contains("box box: worst deviation"), "{out}");
    assert!(out.contains("unit0: largest torque"), "{out}");
    (code, out, report)
}

fn read(path: &Path) -> ExecutionReport {
    serde_json::from_str(&std::fs::read_to_string(path).expect("execution.json")).unwrap()
}

#[test]
fn the_servos_hold_the_lifted_box_within_their_torque() {
    let plan = held_arm();
    let (code, out, r) = execute("execute-hold", &plan);
    assert_eq!(code, 0, "{out}");
    assert!(
        out.contains("the executed plan agrees with the plan"),
        "{out}"
    );
    let b = &r.boxes[0];
    assert!(b.worst_deviation < 2e-3, "{}", b.worst_deviation);
    assert!(b.final_speed < 1e-3, "{}", b.final_speed);
    // Both latches hold: the base on the box face, the tip on the anchor.
    assert_eq!(r.latches.len(), 2, "{:?}", r.latches);
    for w in &r.latches {
        assert!(w.worst < 1e-3, "{w:?}");
        assert_eq!(w.gaps.len(), 3, "{w:?}");
    }
    // Every servo works below the prototype's 31 N·m and never saturates;
    // the load is real (the arm holds the box and its own links).
    let joints = &r.units[0].joints;
    assert!(joints.iter().all(|j| j.saturated == 0.0), "{joints:?}");
    let worst = joints.iter().map(|j| j.max_torque).fold(0.0, f64::max);
    assert!(worst > 3.0 && worst < 31.0, "{worst}");
    assert!(r.clock.knot_times == vec![0.0, 1.0, 2.0], "{:?}", r.clock);
}

#[test]
fn servos_too_weak_for_the_load_let_the_box_sink() {
    let mut plan = held_arm();
    plan.scenario.robot.joint_torque = 5.0;
    let (code, out, r) = execute("execute-weak", &plan);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("does NOT agree"), "{out}");
    assert!(r.boxes[0].worst_deviation > 0.05, "{:?}", r.boxes[0]);
    // The failure names a servo held at its limit for longer than a step.
    assert!(
        r.failures
            .iter()
            .any(|f| f.starts_with("unit0 joint ") && f.contains("at its 5 N·m limit")),
        "{:?}",
        r.failures
    );
    assert!(r.units[0].joints.iter().all(|j| j.max_torque <= 5.0 + 1e-9));
}

#[test]
fn execute_without_mujoco_is_a_clear_error_and_writes_nothing() {
    let dir = temp_dir("execute-nopython");
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, &held_arm()).unwrap();
    let (code, out, err) = limms(&[
        "simulate",
        path.to_str().unwrap(),
        "--execute",
        "--python",
        "/nonexistent/python3",
    ]);
    assert_ne!(code, 0, "{out}{err}");
    assert!(err.contains("/nonexistent/python3"), "{err}");
    assert!(!dir.join("execution.json").exists());
}

/// A plan whose unit lets go of everything at its last knot (two-boxes'
/// arm: from the wall anchor to free on the floor in one step, through the
/// air): the execution says the motion turned unstable, and MuJoCo's log
/// stays out of the working directory.
#[test]
fn an_unsupported_step_is_reported_unstable() {
    let dir = temp_dir("execute-unstable");
    let path = dir.join("plan.json");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/two-boxes.plan.json"),
        &path,
    )
    .unwrap();
    let work = temp_dir("execute-unstable-cwd");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .current_dir(&work)
        .args(["simulate", path.to_str().unwrap(), "--execute", "--python"])
        .arg(python())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    let r = read(&dir.join("execution.json"));
    let last = *r.clock.knot_times.last().unwrap();
    // Up to the last knot the arm moves both boxes as planned …
    for b in &r.boxes {
        assert!(b.worst_deviation < 0.01, "{b:?}");
    }
    assert!(
        r.units[0].knot_errors.iter().all(|&e| e < 0.05),
        "{:?}",
        r.units[0].knot_errors
    );
    // … then the unit falls from the wall and the simulation blows up.
    let at = r.unstable_at.expect("unstable");
    assert!(at >= last - 1e-6, "{at} < {last}");
    assert!(
        r.failures.iter().any(|f| f.contains("unstable")),
        "{:?}",
        r.failures
    );
    assert!(
        std::fs::read_dir(&work).unwrap().next().is_none(),
        "the working directory got a file"
    );
}
