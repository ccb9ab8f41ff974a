//! The MuJoCo replay check of `limms export --mjcf` (README "URDF and
//! MuJoCo"): tests/mujoco/replay.py, run in a venv with the pinned Python
//! `mujoco` (assets/mujoco/requirements.txt, the pin `limms simulate`
//! names too) that this test makes under
//! `target/tmp/mujoco-venv` on first use (python3 with venv and PyPI
//! needed; `.ci/run` installs python3-venv). The test fails, never skips,
//! when the venv cannot be made. Runs on the committed fixture plan.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use crate::common::{fixture, limms, temp_dir, FIXTURE};

use limms::simulate::REQUIREMENTS;

fn script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/mujoco/replay.py")
}

fn run(cmd: &mut Command, what: &str) {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{what} failed ({cmd:?}, {}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The venv's python, made once per requirements (a stamp file records
/// what it was made from). Shared by the physics judge tests
/// (`simulate.rs`).
pub(crate) fn python() -> &'static Path {
    static PYTHON: OnceLock<PathBuf> = OnceLock::new();
    PYTHON.get_or_init(|| {
        let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mujoco-venv");
        let python = venv.join("bin").join("python");
        let stamp = venv.join("limms-requirements.txt");
        if python.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(REQUIREMENTS)
        {
            return python;
        }
        let _ = std::fs::remove_dir_all(&venv);
        run(
            Command::new("python3").args(["-m", "venv"]).arg(&venv),
            "making the MuJoCo venv (needs python3 and python3-venv)",
        );
        let requirements =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/mujoco/requirements.txt");
        run(
            Command::new(&python)
                .args([
                    "-m",
                    "pip",
                    "install",
                    "--quiet",
                    "--disable-pip-version-check",
                    "-r",
                ])
                .arg(requirements),
            "installing mujoco from PyPI into the venv",
        );
        std::fs::write(&stamp, REQUIREMENTS).expect("venv stamp");
        python
    })
}

/// Runs replay.py: (exit code, stdout, stderr, report JSON).
fn replay(scene: &Path, plan: &Path, report: &Path) -> (i32, String, String, serde_json::Value) {
    let out = Command::new(python())
        .arg(script())
        .arg(scene)
        .arg(plan)
        .arg("--report")
        .arg(report)
        .output()
        .expect("runs replay.py");
    let text = std::fs::read_to_string(report).unwrap_or_else(|_| "null".into());
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        serde_json::from_str(&text).expect("report JSON"),
    )
}

fn export_scene(dir: &Path) -> PathBuf {
    let scene = dir.join("scene.xml");
    let (code, out, err) = limms(&["export", FIXTURE, "--mjcf", scene.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    scene
}

#[test]
fn mujoco_replays_the_throwing_plan() {
    let dir = temp_dir("mujoco-replay");
    let scene = export_scene(&dir);
    let (code, out, err, report) = replay(&scene, Path::new(FIXTURE), &dir.join("report.json"));
    println!("{out}");
    assert_eq!(code, 0, "replay failed:\n{out}{err}");
    assert!(report["failures"].as_array().unwrap().is_empty());
    assert_eq!(report["keyframes"], 14);
    // Base on the box 2..4, tip on w1 2..6, base on w1 7..9 and 13.
    assert_eq!(report["welds"], 4);
    // Connections at knots 2..4 (3 × 2), 5..6 (2 × 1), 7..9 (3 × 1), 13 (1).
    assert_eq!(report["latched_end_checks"], 12);
    let worst = &report["worst"];
    for k in ["end_position", "frame_position", "box_position"] {
        assert!(worst[k].as_f64().unwrap() <= 1e-3, "{k}: {worst}");
    }
    // One throw: free at knots 5..11, simulated from knot 5 until its first
    // contact, on the shelf at the plan's landing time (knot 12, 2.9 s).
    let flights = report["flights"].as_array().unwrap();
    assert_eq!(flights.len(), 1, "{flights:?}");
    let landing = &flights[0];
    assert_eq!(landing["kind"], "landing");
    assert_eq!(
        (landing["from_knot"].as_u64(), landing["to_knot"].as_u64()),
        (Some(5), Some(12))
    );
    assert_eq!(landing["contact"], serde_json::json!(["floor:shelf"]));
    let (seen, planned) = (
        landing["mujoco_time"].as_f64().unwrap(),
        landing["plan_time"].as_f64().unwrap(),
    );
    assert!((seen - planned).abs() < 2e-3, "{landing}");
    for f in flights {
        let (d, tol) = (
            f["distance"].as_f64().unwrap(),
            f["tolerance"].as_f64().unwrap(),
        );
        assert!(d <= tol && tol < 3e-3, "{f}");
    }
}

/// The replay is not vacuous: a plan whose landing point or wall anchor is
/// moved by 5 mm against the same scene fails, naming what is off.
#[test]
fn mujoco_replay_catches_a_moved_landing_and_anchor() {
    let dir = temp_dir("mujoco-tampered");
    let scene = export_scene(&dir);
    let mut plan = fixture();
    plan.steps[12].boxes[0].position[0] += 5e-3;
    let moved = dir.join("landing.json");
    limms::output::write_plan(&moved, &plan).unwrap();
    let (code, out, err, report) = replay(&scene, &moved, &dir.join("r1.json"));
    assert_eq!(code, 1, "{out}{err}");
    assert!(err.contains("landing from knot 5 to 12"), "{err}");
    let d = report["flights"][0]["distance"].as_f64().unwrap();
    assert!((d - 5e-3).abs() < 1e-3, "{d}");

    let mut plan = fixture();
    plan.scenario.anchors[0].position[2] += 5e-3;
    let moved = dir.join("anchor.json");
    limms::output::write_plan(&moved, &plan).unwrap();
    let (code, out, err, _) = replay(&scene, &moved, &dir.join("r2.json"));
    assert_eq!(code, 1, "{out}{err}");
    // Both ends that latch to w1: the tip (knots 2..6) and the base (7..9, 13).
    assert!(
        err.contains("knot 2 unit 0 tip on anchor:w1: 0.005 m"),
        "{err}"
    );
    assert!(
        err.contains("knot 7 unit 0 base on anchor:w1: 0.005 m"),
        "{err}"
    );
}

/// Scenario names with XML metacharacters and spaces survive into MuJoCo.
#[test]
fn mujoco_compiles_escaped_names() {
    let dir = temp_dir("mujoco-names");
    let mut plan = fixture();
    plan.scenario.boxes[0].name = "crate <A&B> \"fragile\"".into();
    plan.scenario.anchors[0].name = "w'1".into();
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, &plan).unwrap();
    let scene = dir.join("scene.xml");
    let (code, out, err) = limms(&[
        "export",
        path.to_str().unwrap(),
        "--mjcf",
        scene.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    let (code, out, err, _) = replay(&scene, &path, &dir.join("report.json"));
    assert_eq!(code, 0, "{out}{err}");
}

/// A unit-unit latch (an add-arm chain): unit 1 stands straight out of
/// unit 0's tip, its base latched there at knots 8..11 (listed on both
/// units; unit 0's tip is free there, off the wall from knot 7). The schedule has one weld for the pair, and the replay finds
/// the ends together, the weld active exactly there and holding.
#[test]
fn mujoco_replays_a_unit_to_unit_latch() {
    use limms::formulation::{EndName, Target};
    use limms::motion::{forward_kinematics, Pose};
    use limms::output::plan::Connection;

    let dir = temp_dir("mujoco-chain");
    let mut plan = fixture();
    plan.scenario.units.count = 2;
    let robot = plan.scenario.robot.clone();
    for (t, step) in plan.steps.iter_mut().enumerate() {
        let tip = step.units[0].frames[7].clone();
        let mut second = step.units[0].clone();
        let base = Pose {
            position: tip.position,
            rotation: tip.rotation,
        };
        second.frames = forward_kinematics(&robot, &base, &[0.3, 0.2, -0.1, 0.4, 0.0, 0.0]);
        second.connections.clear();
        if (8..=11).contains(&t) {
            step.units[0].connections.push(Connection {
                end: EndName::Tip,
                to: Target::Unit {
                    unit: 1,
                    end: EndName::Base,
                },
            });
            second.connections.push(Connection {
                end: EndName::Base,
                to: Target::Unit {
                    unit: 0,
                    end: EndName::Tip,
                },
            });
        }
        step.units.push(second);
    }
    let scene = limms::export::mjcf::scene(&plan).unwrap();
    let chain: Vec<_> = scene
        .latches
        .iter()
        .filter(|w| w.name.contains("~unit"))
        .collect();
    assert_eq!(chain.len(), 1, "{:?}", scene.latches);
    assert!(
        chain[0].name.ends_with(":unit0.tip~unit1.base"),
        "{}",
        chain[0].name
    );
    assert_eq!((chain[0].first, chain[0].last), (8, 11));
    let (scene_path, plan_path) = (dir.join("scene.xml"), dir.join("plan.json"));
    std::fs::write(&scene_path, &scene.xml).unwrap();
    limms::output::write_plan(&plan_path, &plan).unwrap();
    let (code, out, err, report) = replay(&scene_path, &plan_path, &dir.join("report.json"));
    assert_eq!(code, 0, "{out}{err}");
    // 12 latched ends of unit 0 as before, plus both ends of the chain
    // latch at 4 knots.
    assert_eq!(report["latched_end_checks"], 12 + 8);
    assert!(
        report["worst"]["weld_residual"].as_f64().unwrap() < 1e-6,
        "{report}"
    );
}
