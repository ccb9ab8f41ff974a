//! The physics judge, `limms simulate` (README "Physics replay"), on the
//! committed fixture plans, in the MuJoCo venv of `mujoco.rs` (made on
//! first use; the tests fail, never skip, when it cannot be made).
//!
//! The figures asserted are what physics says of the fixtures today: the
//! plans of the box-physics model pass, and the plans of the idealised
//! model before it (`*-idealised`) fail where that model parts
//! from physics.

use std::path::{Path, PathBuf};

use limms::output::plan::Plan;
use limms::output::simulation::{read_simulation, BoxVerdict, SimulationReport};

use crate::common::{assert_no_temp_files, limms, temp_dir};
use crate::mujoco::python;

fn fixture_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/fixtures/{name}.plan.json"))
}

/// Copies the fixture into a fresh directory and runs `limms simulate` on
/// it: (exit code, stdout, stderr, the report beside the plan).
fn simulate_fixture(name: &str) -> (i32, String, String, SimulationReport) {
    let dir = temp_dir(&format!("simulate-{name}"));
    let plan = dir.join("plan.json");
    std::fs::copy(fixture_path(name), &plan).unwrap();
    run(&plan)
}

/// Runs `limms simulate` on `plan` in the venv: (exit code, stdout, stderr,
/// the report it wrote beside the plan), after asserting one line per box
/// and an exit code that agrees with the report.
fn run(plan: &Path) -> (i32, String, String, SimulationReport) {
    let (code, out, err) = limms(&[
        "simulate",
        plan.to_str().unwrap(),
        "--python",
        python().to_str().unwrap(),
    ]);
    println!("{out}{err}");
    assert!(code == 0 || code == 1, "exit {code}:\n{out}{err}");
    let dir = plan.parent().unwrap();
    assert_no_temp_files(dir);
    let report = read_simulation(&dir.join("simulation.json")).expect("simulation.json");
    // One line per box, with its verdict.
    for b in &report.boxes {
        assert!(
            out.contains(&format!("box {}: worst deviation", b.name)),
            "{out}"
        );
    }
    assert_eq!(code == 0, report.passed, "{out}");
    (code, out, err, report)
}

/// Writes `plan` into a fresh directory and asserts that the physics judge
/// (`limms simulate`) agrees with every box of it.
pub(crate) fn assert_physics_agrees(name: &str, plan: &Plan) {
    let dir = temp_dir(&format!("simulate-fresh-{name}"));
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, plan).unwrap();
    assert_physics_agrees_with_file(&path);
}

/// Runs the physics judge on the plan file `plan` and asserts that it
/// agrees with every box (within 2 cm at every knot); returns its report.
pub(crate) fn assert_physics_agrees_with_file(plan: &Path) -> SimulationReport {
    let (code, out, _, report) = run(plan);
    assert_eq!(
        code,
        0,
        "{}: physics does not agree:\n{out}",
        plan.display()
    );
    for b in &report.boxes {
        assert!(b.passed && b.worst_deviation <= 0.02, "{b:?}");
    }
    report
}

fn only_box(report: &SimulationReport) -> &BoxVerdict {
    assert_eq!(report.boxes.len(), 1);
    &report.boxes[0]
}

/// The largest deviation from the plan at knots `knots` (m).
fn deviation_at(name: &str, b: &BoxVerdict, knots: std::ops::Range<usize>) -> f64 {
    let plan = limms::output::read_plan(&fixture_path(name)).unwrap();
    b.samples
        .iter()
        .filter_map(|s| Some((s.knot.filter(|k| knots.contains(k))?, s)))
        .map(|(k, s)| {
            let q = plan.steps[k].boxes[0].position;
            (0..3)
                .map(|k| (s.position[k] - q[k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max)
}

#[test]
fn throwing_box_lands_in_its_goal_and_stays() {
    // Physics follows the throw to the landing (knot 12, 4.2 m/s down and
    // 1.9 m/s sideways, inside the cone of μ = 0.6) and the box stops
    // there, inside its goal.
    let (code, out, _, report) = simulate_fixture("throwing");
    assert_eq!(code, 0, "{out}");
    assert_eq!(report.engine.mujoco_version, "3.3.7");
    assert!(report.engine.multiccd);
    let b = only_box(&report);
    assert_eq!(b.samples.len(), 14);
    assert!(b.worst_deviation < 5e-3, "{b:?}");
    assert!(b.inside_goal && b.final_speed < 0.05, "{b:?}");
    assert!(b.passed && out.contains("PASS"), "{out}");
}

#[test]
fn a_landing_outside_the_friction_cone_slides_off_the_shelf() {
    // The throwing plan of the model before box physics stops the box dead
    // on the shelf from 7.8 m/s sideways and 1.0 m/s down, far outside the
    // cone: physics follows it to the landing and then the box slides off
    // the shelf's far side and falls.
    let (code, out, _, report) = simulate_fixture("throwing-idealised");
    assert_eq!(code, 1, "{out}");
    let b = only_box(&report);
    let landing = b.samples.len() - 1;
    assert!(
        deviation_at("throwing-idealised", b, 0..landing) < 5e-3,
        "{b:?}"
    );
    assert!(!b.passed && !b.inside_goal, "{b:?}");
    assert!(b.final_speed > 1.0, "{b:?}");
    assert!(b.final_position[0] > 3.0, "{b:?}");
}

/// The render beside a simulation.json embeds the simulated boxes.
#[test]
fn render_embeds_the_simulation() {
    let dir = temp_dir("simulate-render");
    let plan = dir.join("plan.json");
    std::fs::copy(fixture_path("wide-truck"), &plan).unwrap();
    let _ = run(&plan);
    let (code, out, err) = limms(&["render", plan.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let html = std::fs::read_to_string(dir.join("viewer.html")).unwrap();
    assert!(
        html.contains("\"simulation\":{\"engine\""),
        "no simulation data"
    );
}

#[test]
fn the_new_model_fixtures_agree_with_physics() {
    // Four legs set heavy-box and quadruped-walk down inside the landing
    // cone, and two arms (light-box) or two chains (wide-truck) set the box
    // down on the ledge; truck-jump's legs drop the box onto the ground
    // (2.6 m/s down, 1.3 m/s sideways: inside the cone, near its edge).
    // MuJoCo keeps each within a few mm of the plan and at rest in its goal.
    for name in [
        "heavy-box",
        "light-box",
        "quadruped-walk",
        "truck-jump",
        "wide-truck",
    ] {
        let (code, out, _, report) = simulate_fixture(name);
        assert_eq!(code, 0, "{name}: {out}");
        let b = only_box(&report);
        assert!(b.passed && b.inside_goal, "{name}: {b:?}");
        assert!(b.worst_deviation < 0.01, "{name}: {b:?}");
        assert!(b.final_speed < 0.05, "{name}: {b:?}");
    }
}

#[test]
fn the_old_light_box_plan_cuts_the_ledge_and_falls_back() {
    // light-box-idealised.plan.json is a plan of the model before box physics: its
    // path cuts the ledge's edge between knots, and in MuJoCo the box hits
    // the ledge and falls back to the floor.
    let (code, _, _, report) = simulate_fixture("light-box-idealised");
    assert_eq!(code, 1);
    let b = only_box(&report);
    assert!(!b.passed && !b.inside_goal, "{b:?}");
    assert!(b.end_deviation > 0.5, "{}", b.end_deviation);
}

/// A plan physics agrees with: heavy-box's box sitting at its start for
/// every knot with no forces, its goal around it.
#[test]
fn a_box_at_rest_passes() {
    let mut plan: Plan = limms::output::read_plan(&fixture_path("heavy-box")).unwrap();
    let start = plan.scenario.boxes[0].start;
    let half = plan.scenario.boxes[0].size.map(|s| s / 2.0 + 0.05);
    plan.scenario.boxes[0].goal.shape.min = Some([0, 1, 2].map(|k| start[k] - half[k]));
    plan.scenario.boxes[0].goal.shape.max = Some([0, 1, 2].map(|k| start[k] + half[k]));
    for step in &mut plan.steps {
        step.boxes[0].position = start;
        step.boxes[0].velocity = [0.0; 3];
        step.boxes[0].mode = limms::formulation::BoxMode::Stable;
        step.forces.clear();
    }
    let dir = temp_dir("simulate-rest");
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, &plan).unwrap();
    let (code, out, _, report) = run(&path);
    assert_eq!(code, 0, "{out}");
    let b = only_box(&report);
    assert!(b.passed && b.inside_goal, "{b:?}");
    assert!(b.worst_deviation < 2e-3, "{}", b.worst_deviation);
    assert!(b.final_speed < 1e-3, "{}", b.final_speed);
    // The library call says the same.
    let settings = limms::simulate::SimulateSettings {
        python: python().to_path_buf(),
        settle: 0.5,
    };
    let r = limms::simulate::simulate(&plan, &settings).unwrap();
    assert!(r.passed && r.settle == 0.5, "{r:?}");
}

#[test]
fn missing_python_is_a_clear_error() {
    let dir = temp_dir("simulate-nopython");
    let plan = dir.join("plan.json");
    std::fs::copy(fixture_path("throwing"), &plan).unwrap();
    let (code, out, err) = limms(&[
        "simulate",
        plan.to_str().unwrap(),
        "--python",
        "/nonexistent/python",
    ]);
    assert_eq!(code, 7, "{out}{err}");
    for part in [
        "/nonexistent/python",
        "python3 -m venv .venv && .venv/bin/pip install mujoco==3.3.7",
        "--python .venv/bin/python",
        "LIMMS_PYTHON",
    ] {
        assert!(err.contains(part), "{part}: {err}");
    }
    assert!(!dir.join("simulation.json").exists());
    let settings = limms::simulate::SimulateSettings {
        python: "/nonexistent/python".into(),
        settle: 1.0,
    };
    let plan = limms::output::read_plan(&plan).unwrap();
    assert!(matches!(
        limms::simulate::simulate(&plan, &settings),
        Err(limms::Error::PhysicsUnavailable { .. })
    ));
}

#[test]
fn bad_settle_is_an_input_error() {
    let plan = fixture_path("throwing");
    for bad in ["-1", "0", "NaN", "61"] {
        let (code, out, err) = limms(&["simulate", plan.to_str().unwrap(), "--settle", bad]);
        assert_eq!(code, 2, "{bad}: {out}{err}");
        assert!(err.contains("--settle") && err.contains("≤ 60"), "{err}");
    }
}
