//! End to end, paper experiment 6 (`scenarios/hardware-lift.toml`): the unit
//! mounts on the shelved box by its base end, latches its other end to the
//! wall anchor it cannot reach from the floor, and lifts the box as an arm
//! holding the face it was mounted on.
//! Run through the CLI (`limms plan`, `limms check`, `limms export`) and
//! checked on plan.json and the exported trajectory.

use crate::common::{assert_box_inside_goal, limms, temp_dir};
use limms::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use limms::output::plan::{Connection, Plan};

/// The knots, in order, at which unit 0 holds a connection matching `pred`.
fn knots(p: &Plan, pred: impl Fn(UnitMode, &[Connection]) -> bool) -> Vec<usize> {
    p.steps
        .iter()
        .enumerate()
        .filter(|(_, st)| pred(st.units[0].mode, &st.units[0].connections))
        .map(|(t, _)| t)
        .collect()
}

fn has(cs: &[Connection], end: EndName, pred: impl Fn(&Target) -> bool) -> bool {
    cs.iter().any(|c| c.end == end && pred(&c.to))
}

fn on_box(kind: ContactKind) -> impl Fn(&Target) -> bool {
    move |t| matches!(t, Target::BoxAnchor { box_index: 0, contact, .. } if *contact == kind)
}

#[test]
fn the_unit_mounts_by_its_base_then_latches_the_wall_and_lifts_the_box() {
    let dir = temp_dir("hardware-lift");
    let out = dir.to_str().unwrap();
    let (code, stdout, stderr) = limms(&["plan", "hardware-lift", "--out", out, "--quiet"]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    let plan_path = dir.join("plan.json");
    let plan_file = plan_path.to_str().unwrap();

    // Verified twice: the plan's own report and a fresh `limms check`.
    let p = limms::output::read_plan(&plan_path).unwrap();
    assert!(
        p.polish.max_violation_after <= 1e-6,
        "polish left {}",
        p.polish.max_violation_after
    );
    let (code, stdout, stderr) = limms(&["check", plan_file, "--scenario", "hardware-lift"]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    // And physics agrees: MuJoCo under the plan's own forces, the box held
    // by the last knot's forces for a second after it (goal mode `any`).
    crate::simulate::assert_physics_agrees("hardware-lift", &p);

    // The box is lifted into the goal: every corner inside, the centre at
    // least 0.15 m above its start.
    let s = &p.scenario;
    let last = p.steps.last().unwrap();
    assert_box_inside_goal(s, last.boxes[0].position, "hardware-lift");
    let rise = last.boxes[0].position[2] - s.boxes[0].start[2];
    assert!(rise >= 0.15 - 1e-6, "lifted by {rise} m");

    // Mounted by the base end on the (stable) box at some knot …
    let mounted = knots(&p, |m, cs| {
        m == UnitMode::Mounted && has(cs, EndName::Base, on_box(ContactKind::Mount))
    });
    let first = *mounted.first().expect("never mounted by its base end");
    assert_eq!(p.steps[first].boxes[0].mode, BoxMode::Stable);
    // … then, later, its tip on the wall anchor while its base holds the box
    // as an arm: the end it was mounted with.
    let lifting = knots(&p, |m, cs| {
        m == UnitMode::Arm
            && has(cs, EndName::Tip, |t| {
                matches!(t, Target::WallAnchor { anchor: 0 })
            })
            && has(cs, EndName::Base, on_box(ContactKind::Arm))
    });
    assert!(
        lifting.iter().any(|&t| t > first),
        "mounted at {mounted:?}, lifting at {lifting:?}"
    );
    // The arm holds the box on the face it was mounted on.
    let face = |t: usize| match p.steps[t].units[0].connection(limms::model::End::Base) {
        Some(Target::BoxAnchor { face, .. }) => Some(*face),
        _ => None,
    };
    let t = *lifting.iter().find(|&&t| t > first).unwrap();
    assert_eq!(p.steps[t].boxes[0].mode, BoxMode::Manipulated);
    assert_eq!(face(t), face(first), "knot {t}");

    // The single unit's trajectory for the hardware starts and ends at rest.
    let traj = dir.join("traj");
    let (code, stdout, stderr) = limms(&[
        "export",
        plan_file,
        "--rate",
        "100",
        "--out",
        traj.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(traj.join("trajectory.json")).unwrap())
            .unwrap();
    let units = json["units"].as_array().unwrap();
    assert_eq!(units.len(), 1);
    let samples = units[0]["samples"].as_array().unwrap();
    // Retimed to the joint speed limit (no box flies here: every interval
    // may stretch), from the plan's duration.
    let duration: f64 = s.step_durations().iter().sum();
    assert!((json["plan_duration"].as_f64().unwrap() - duration).abs() < 1e-9);
    let retimed = json["duration"].as_f64().unwrap();
    assert!(retimed >= duration, "{retimed} s");
    assert_eq!(
        samples.len(),
        limms::motion::trajectory::sample_times(retimed, 100.0).len()
    );
    assert!(
        stdout.contains("every joint is within the speed limit"),
        "{stdout}"
    );
    for sample in [&samples[0], samples.last().unwrap()] {
        for v in sample["velocities"].as_array().unwrap() {
            assert!(v.as_f64().unwrap().abs() < 1e-12, "{sample}");
        }
    }
    // The base end's first latch is the mount on the box.
    let events = units[0]["latch_events"].as_array().unwrap();
    let base = events
        .iter()
        .find(|e| e["end"] == "base")
        .expect("latch events");
    assert_eq!(base["event"], "latch", "{events:?}");
    assert_eq!(base["target"]["contact"], "mount", "{events:?}");
    assert_eq!(base["knot"].as_u64(), Some(first as u64), "{events:?}");
    assert!(std::path::Path::new(&traj.join("unit0.csv")).exists());
}

/// `--joint-speed enforce --joint-torque enforce`: polish holds every
/// joint's turn per step to ω·Δt/1.5 and every NLP its static torque to
/// 31 N·m, so the plan runs at the motors' 2 rad/s on its own clock (the
/// export's curve through the knots needs no retiming) within their
/// torque. The plan still passes the checker and physics, and still lifts
/// the box into its goal.
#[test]
fn with_the_joint_speed_enforced_the_plan_needs_no_retiming() {
    let dir = temp_dir("hardware-lift-joint-speed");
    let out = dir.to_str().unwrap();
    let args = [
        "plan",
        "hardware-lift",
        "--joint-speed",
        "enforce",
        "--joint-torque",
        "enforce",
    ];
    let (code, stdout, stderr) = limms(&[&args[..], &["--out", out, "--quiet"]].concat());
    assert_eq!(code, 0, "{stdout}{stderr}");
    let plan_path = dir.join("plan.json");
    let p = limms::output::read_plan(&plan_path).unwrap();
    assert!(p.polish.joint_speed_enforced);
    assert!(p.check.passed, "{:#?}", p.check.families);
    crate::simulate::assert_physics_agrees("hardware-lift", &p);
    let s = &p.scenario;
    let last = p.steps.last().unwrap();
    assert_box_inside_goal(s, last.boxes[0].position, "hardware-lift");
    assert!(last.boxes[0].position[2] - s.boxes[0].start[2] >= 0.15 - 1e-6);

    // Knot to knot within ω/1.5, by the checker's own joint-angle recovery.
    let ex = p.check.executability.as_ref().expect("executability");
    let limit = s.robot.joint_speed;
    for j in &ex.joints {
        assert!(j.max_speed <= limit / 1.5 + 1e-6, "{j:?}");
        assert!(j.max_torque <= s.robot.joint_torque + 1e-6, "{j:?}");
    }
    assert!(p.polish.joint_torque_enforced);
    // The curve at 50 Hz on the plan's own clock: within ω everywhere.
    let traj = dir.join("traj");
    let (code, stdout, stderr) = limms(&[
        "export",
        plan_path.to_str().unwrap(),
        "--rate",
        "50",
        "--plan-time",
        "--out",
        traj.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(
        stdout.contains("every joint is within the speed limit"),
        "{stdout}"
    );
}

/// The scene with the joint torque limit cut from 31 to 6 N·m: planned
/// with `--joint-torque report`, it holds up to 14.6 N·m; with the default
/// `enforce` the planner must find another plan, with every joint's static torque (the links'
/// weights, the box's force and latch moment) within 6 N·m by the
/// checker's own statics. It still passes the checker and physics, and
/// still lifts the box into its goal.
#[test]
fn a_tighter_joint_torque_limit_changes_the_plan_and_holds() {
    const LIMIT: f64 = 6.0;
    let dir = temp_dir("hardware-lift-joint-torque");
    let scene = dir.join("hardware-lift-6nm.toml");
    let toml = limms::scenario::builtin("hardware-lift").unwrap().toml;
    std::fs::write(&scene, format!("{toml}\n[robot]\njoint_torque = {LIMIT}\n")).unwrap();
    let worst_torque = |p: &Plan| {
        let ex = p.check.executability.as_ref().expect("executability");
        ex.joints.iter().map(|j| j.max_torque).fold(0.0, f64::max)
    };
    let plan = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let args = [
            &["plan", scene.to_str().unwrap()][..],
            extra,
            &["--out", out.to_str().unwrap(), "--quiet"],
        ]
        .concat();
        let (code, stdout, stderr) = limms(&args);
        assert_eq!(code, 0, "{stdout}{stderr}");
        limms::output::read_plan(&out.join("plan.json")).unwrap()
    };
    let free = plan("reported", &["--joint-torque", "report"]);
    assert!(worst_torque(&free) > LIMIT + 1.0, "{}", worst_torque(&free));

    let p = plan("enforced", &[]);
    assert!(p.polish.joint_torque_enforced && !free.polish.joint_torque_enforced);
    assert!(p.check.passed, "{:#?}", p.check.families);
    assert!(worst_torque(&p) <= LIMIT + 1e-6, "{}", worst_torque(&p));
    crate::simulate::assert_physics_agrees("hardware-lift", &p);
    let s = &p.scenario;
    let last = p.steps.last().unwrap();
    assert_box_inside_goal(s, last.boxes[0].position, "hardware-lift");
    assert!(last.boxes[0].position[2] - s.boxes[0].start[2] >= 0.15 - 1e-6);
}

/// With the joint torque limit cut to 3 N·m no plan holds it (the lifted
/// arm needs more): the plan fails the checker (exit 1), and the planner
/// says which limit blocks it, with the numbers of the plan it makes
/// without holding it.
#[test]
fn a_torque_limit_no_plan_meets_is_named_with_its_numbers() {
    let dir = temp_dir("hardware-lift-3nm");
    let scene = dir.join("hardware-lift-3nm.toml");
    let toml = limms::scenario::builtin("hardware-lift").unwrap().toml;
    std::fs::write(&scene, format!("{toml}\n[robot]\njoint_torque = 3.0\n")).unwrap();
    let out = dir.join("out");
    let (code, stdout, stderr) = limms(&[
        "plan",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 1, "{stdout}{stderr}");
    assert!(
        stderr.contains("the plan does not pass the checker: "),
        "{stderr}"
    );
    let line = stderr
        .lines()
        .find(|l| l.starts_with("a joint limit blocks it: "))
        .unwrap_or_else(|| panic!("no blocking limit named: {stderr}"));
    assert!(
        line.contains("without holding joint_torque") && line.contains("N·m (limit 3 N·m)"),
        "{line}"
    );
    let p = limms::output::read_plan(&out.join("plan.json")).unwrap();
    assert!(!p.check.passed);
    let why = p.polish.blocked_by.expect("plan.json names it");
    assert!(line.ends_with(&why), "{line} vs {why}");
    // The number is the torque that plan needs: above the limit.
    let needed: f64 = why
        .split(": ")
        .last()
        .and_then(|v| v.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no torque in {why}"));
    assert!(needed > 3.0, "{why}");
}
