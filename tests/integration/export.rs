//! `limms export --urdf` and `--mjcf` (src/export/): the URDF parsed by
//! `urdf-rs` against the robot config and, through its own joint
//! transforms, against the plan's frames; the MJCF's structure (keyframes,
//! bodies, latch schedule, escaped names); bad input. Runs on the committed
//! fixture plan (no planning). The MuJoCo replay is tests/integration/mujoco.rs.
//! `limms export --rate`: retiming to the joint speed limit (the default)
//! against `--plan-time`, on the quadruped-walk fixture (no box in flight:
//! every interval stretchable) and the throwing fixture (a throw, one
//! flight from knot 5 to the landing at 12: kept intervals).

use std::collections::BTreeSet;
use std::path::Path;

use crate::common::{fixture, limms, temp_dir, FIXTURE};
use limms::export::mjcf::{latch_schedule, scene};
use limms::export::urdf::{box_urdf, unit_urdf, UNIT_FILE};
use limms::export::LINK_RADIUS;
use limms::motion::unit_motion;
use limms::scenario::{JointAxis, Robot};

const TOL: f64 = 1e-12;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOL * (1.0 + b.abs())
}

/// Rodrigues: the rotation by `angle` about the unit vector `axis`.
fn axis_angle(axis: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    let [x, y, z] = axis;
    let (c, s) = (angle.cos(), angle.sin());
    let t = 1.0 - c;
    [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ]
}

fn mat_mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn apply(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| r[i][k] * v[k]).sum())
}

#[test]
fn unit_urdf_parses_and_matches_the_robot_config() {
    let dir = temp_dir("export-urdf");
    let (code, out, err) = limms(&["export", FIXTURE, "--urdf", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains(UNIT_FILE) && out.contains("box0.urdf"),
        "{out}"
    );
    let robot = fixture().scenario.robot;
    let urdf = urdf_rs::read_file(dir.join(UNIT_FILE)).expect("urdf-rs parses the unit");
    assert_eq!(urdf.name, "limms_unit");
    // 7 links with mass and a cylinder each, and the massless tip frame.
    assert_eq!(urdf.links.len(), 8);
    for (j, link) in urdf.links.iter().take(7).enumerate() {
        assert_eq!(link.name, format!("link{j}"));
        let len = robot.link_lengths[j];
        assert!(
            close(link.inertial.mass.value, robot.link_mass(j)),
            "link {j}"
        );
        assert!(close(link.inertial.origin.xyz[0], len / 2.0));
        assert_eq!(link.collision.len(), 1);
        match link.collision[0].geometry {
            urdf_rs::Geometry::Cylinder { radius, length } => {
                assert!(close(radius, LINK_RADIUS) && close(length, len), "link {j}");
            }
            ref g => panic!("link {j}: collision {g:?}"),
        }
        assert!(close(link.collision[0].origin.xyz[0], len / 2.0));
    }
    let total: f64 = urdf.links.iter().map(|l| l.inertial.mass.value).sum();
    assert!(close(total, robot.mass), "{total}");
    assert_eq!(urdf.links[7].name, "tip");
    // 6 joints: origin = the previous link's length, axis per config,
    // limits = joint speed and torque; then the fixed tip latch.
    assert_eq!(urdf.joints.len(), 7);
    for (i, joint) in urdf.joints.iter().take(6).enumerate() {
        let k = i + 1;
        assert_eq!(joint.name, format!("joint{k}"));
        assert_eq!(joint.joint_type, urdf_rs::JointType::Continuous);
        assert_eq!(joint.parent.link, format!("link{i}"));
        assert_eq!(joint.child.link, format!("link{k}"));
        assert_eq!(*joint.origin.xyz, [robot.link_lengths[i], 0.0, 0.0]);
        assert_eq!(*joint.origin.rpy, [0.0; 3]);
        let axis = match robot.joint_axes[i] {
            JointAxis::Twist => [1.0, 0.0, 0.0],
            JointAxis::Bend => [0.0, 0.0, 1.0],
        };
        assert_eq!(*joint.axis.xyz, axis, "joint {k}");
        assert_eq!(joint.limit.velocity, robot.joint_speed);
        assert_eq!(joint.limit.effort, robot.joint_torque);
    }
    let tip = &urdf.joints[6];
    assert_eq!(tip.joint_type, urdf_rs::JointType::Fixed);
    assert_eq!(
        (tip.parent.link.as_str(), tip.child.link.as_str()),
        ("link6", "tip")
    );
    let reach: f64 = urdf.joints.iter().map(|j| j.origin.xyz[0]).sum();
    assert!(close(reach, robot.link_lengths.iter().sum()), "{reach}");

    let b = urdf_rs::read_file(dir.join("box0.urdf")).expect("urdf-rs parses the box");
    let spec = &fixture().scenario.boxes[0];
    assert_eq!(b.name, spec.name);
    assert_eq!(b.links.len(), 1);
    assert!(close(b.links[0].inertial.mass.value, spec.mass));
    let izz = spec.mass * (spec.size[0].powi(2) + spec.size[1].powi(2)) / 12.0;
    assert!(close(b.links[0].inertial.inertia.izz, izz));
    match b.links[0].collision[0].geometry {
        urdf_rs::Geometry::Box { ref size } => assert_eq!(**size, spec.size),
        ref g => panic!("box collision {g:?}"),
    }
}

/// The URDF's own joint transforms, driven by the plan's joint angles from
/// the plan's base frame, land every link frame (and the tip) on the plan's
/// frames at every knot.
#[test]
fn urdf_kinematics_reproduce_the_plan_frames() {
    let plan = fixture();
    let urdf = urdf_rs::read_from_string(&unit_urdf(&plan.scenario.robot).unwrap()).unwrap();
    let motion = unit_motion(&plan, 0).unwrap();
    let mut worst: f64 = 0.0;
    for (t, step) in plan.steps.iter().enumerate() {
        let frames = &step.units[0].frames;
        let (mut p, mut r) = (motion.base[t].position, motion.base[t].rotation);
        let mut origins = vec![p];
        for (i, joint) in urdf.joints.iter().enumerate() {
            let offset = apply(&r, *joint.origin.xyz);
            p = std::array::from_fn(|c| p[c] + offset[c]);
            if i < 6 {
                r = mat_mul(&r, &axis_angle(*joint.axis.xyz, motion.angles[t][i]));
            }
            origins.push(p);
        }
        assert_eq!(origins.len(), frames.len());
        for (o, f) in origins.iter().zip(frames) {
            let d = (0..3).map(|c| (o[c] - f.position[c]).powi(2)).sum::<f64>();
            worst = worst.max(d.sqrt());
        }
    }
    assert!(
        worst < 1e-6,
        "URDF forward kinematics off the plan by {worst} m"
    );
}

#[test]
fn urdf_follows_a_non_default_robot() {
    let robot = Robot {
        link_lengths: vec![0.1, 0.2, 0.3, 0.4, 0.3, 0.2, 0.1],
        joint_axes: vec![JointAxis::Bend; 6],
        link_masses: Some(vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]),
        joint_speed: 1.5,
        joint_torque: 12.0,
        ..Robot::default()
    };
    let urdf = urdf_rs::read_from_string(&unit_urdf(&robot).unwrap()).unwrap();
    for (j, link) in urdf.links.iter().take(7).enumerate() {
        assert_eq!(link.inertial.mass.value, (j + 1) as f64);
    }
    for (i, joint) in urdf.joints.iter().take(6).enumerate() {
        assert_eq!(*joint.axis.xyz, [0.0, 0.0, 1.0]);
        assert_eq!(joint.origin.xyz[0], robot.link_lengths[i]);
        assert_eq!((joint.limit.velocity, joint.limit.effort), (1.5, 12.0));
    }
    assert_eq!(urdf.joints[6].origin.xyz[0], 0.1);
    let bad = Robot {
        joint_axes: vec![JointAxis::Bend; 5],
        ..Robot::default()
    };
    let e = unit_urdf(&bad).unwrap_err().to_string();
    assert!(e.contains("6 joint axes"), "{e}");
}

fn attr<'a>(n: &roxmltree::Node<'a, '_>, key: &str) -> &'a str {
    n.attribute(key)
        .unwrap_or_else(|| panic!("<{}> has no {key}", n.tag_name().name()))
}

fn numbers(s: &str) -> Vec<f64> {
    s.split_whitespace().map(|x| x.parse().unwrap()).collect()
}

#[test]
fn mjcf_has_the_scene_keyframes_and_latch_schedule() {
    let plan = fixture();
    let dir = temp_dir("export-mjcf");
    let file = dir.join("scene.xml");
    let (code, out, err) = limms(&["export", FIXTURE, "--mjcf", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let text = std::fs::read_to_string(&file).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    let all = |tag: &str| -> Vec<roxmltree::Node> {
        doc.descendants().filter(|n| n.has_tag_name(tag)).collect()
    };
    let t_count = plan.steps.len();
    // Floors of the two ground regions, a wall plate, translucent regions.
    let geoms: BTreeSet<&str> = all("geom").iter().map(|g| attr(g, "name")).collect();
    for g in [
        "floor:floor",
        "floor:shelf",
        "wall:w1",
        "region:air",
        "box:box",
    ] {
        assert!(geoms.contains(g), "no geom {g}: {geoms:?}");
    }
    assert!(!geoms.contains("floor:air"), "an air region has no floor");
    // One mocap unit with 6 hinges, one free box.
    let mocap: Vec<_> = all("body")
        .into_iter()
        .filter(|b| b.attribute("mocap") == Some("true"))
        .collect();
    assert_eq!(mocap.len(), plan.scenario.units.count);
    let hinges = mocap[0]
        .descendants()
        .filter(|n| n.has_tag_name("joint"))
        .count();
    assert_eq!(hinges, 6);
    assert_eq!(all("freejoint").len(), plan.scenario.boxes.len());
    // One keyframe per knot at its time, with the joint angles and box pose.
    let keys = all("key");
    assert_eq!(keys.len(), t_count);
    let motion = unit_motion(&plan, 0).unwrap();
    for (t, key) in keys.iter().enumerate() {
        assert_eq!(attr(key, "name"), format!("knot{t}"));
        assert_eq!(numbers(attr(key, "time")), [plan.steps[t].time]);
        let qpos = numbers(attr(key, "qpos"));
        assert_eq!(qpos.len(), 6 + 7);
        assert_eq!(qpos[..6], motion.angles[t]);
        assert_eq!(qpos[6..9], plan.steps[t].boxes[0].position);
        assert_eq!(qpos[9..], [1.0, 0.0, 0.0, 0.0]);
        let qvel = numbers(attr(key, "qvel"));
        assert_eq!(qvel[6..9], plan.steps[t].boxes[0].velocity);
        assert_eq!(numbers(attr(key, "mpos")), motion.base[t].position);
    }
    // The latch schedule: welds named after the connection, inactive by
    // default, and per keyframe active exactly where the plan latches.
    let welds = all("weld");
    let schedule = latch_schedule(&plan);
    assert_eq!(welds.len(), schedule.len());
    assert!(out.contains(&format!("{t_count} keyframes, {} latch welds", welds.len())));
    let numerics: Vec<_> = all("numeric");
    assert_eq!(numerics.len(), welds.len());
    for (w, n) in welds.iter().zip(&numerics) {
        assert_eq!(attr(w, "name"), attr(n, "name"));
        assert_eq!(attr(w, "active"), "false");
        assert_eq!(numbers(attr(n, "data")).len(), t_count);
    }
    for t in 0..t_count {
        let mut active: Vec<String> = welds
            .iter()
            .zip(&numerics)
            .filter(|(_, n)| numbers(attr(n, "data"))[t] == 1.0)
            .map(|(w, _)| attr(w, "name").split_once(':').unwrap().1.to_string())
            .collect();
        active.sort();
        let mut expected: Vec<String> = plan.steps[t].units[0]
            .connections
            .iter()
            .map(|c| {
                let end = if c.end == limms::formulation::EndName::Base {
                    "base"
                } else {
                    "tip"
                };
                let target = match c.to {
                    limms::formulation::Target::WallAnchor { .. } => "anchor:w1",
                    limms::formulation::Target::BoxAnchor { face: 1, .. } => "box:box/-x",
                    ref other => panic!("unexpected target {other:?}"),
                };
                format!("unit0.{end}~{target}")
            })
            .collect();
        expected.sort();
        assert_eq!(active, expected, "knot {t}");
    }
    // The throw: the base holds the box's −x face at knots 2..4 and lets go
    // at the release; the tip's wall latch is held from the grasp through
    // the release to knot 6; then the unit swaps ends on the wall, its base
    // on w1 at 7..9 and again at 13 (a re-made latch is a new weld).
    let spans: Vec<(&str, usize, usize)> = schedule
        .iter()
        .map(|w| (w.name.as_str(), w.first, w.last))
        .collect();
    assert_eq!(
        spans,
        [
            ("latch0:unit0.base~box:box/-x", 2, 4),
            ("latch1:unit0.tip~anchor:w1", 2, 6),
            ("latch2:unit0.base~anchor:w1", 7, 9),
            ("latch3:unit0.base~anchor:w1", 13, 13),
        ]
    );
}

#[test]
fn mjcf_names_are_escaped() {
    let mut plan = fixture();
    let weird = "crate <A&B> \"fragile\"";
    plan.scenario.boxes[0].name = weird.into();
    plan.scenario.anchors[0].name = "w'1".into();
    let xml = scene(&plan).unwrap().xml;
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let names: BTreeSet<&str> = doc
        .descendants()
        .filter_map(|n| n.attribute("name"))
        .collect();
    for n in [
        format!("box:{weird}"),
        format!("box:{weird}/-x"),
        "anchor:w'1".to_string(),
        format!("latch0:unit0.base~box:{weird}/-x"),
        "latch1:unit0.tip~anchor:w'1".to_string(),
        "latch3:unit0.base~anchor:w'1".to_string(),
    ] {
        assert!(names.contains(n.as_str()), "no {n:?} in {names:?}");
    }
    let b = urdf_rs::read_from_string(&box_urdf(&plan.scenario.boxes[0])).unwrap();
    assert_eq!(b.name, weird);
}

#[test]
fn export_rejects_bad_input() {
    let dir = temp_dir("export-bad");
    let d = |p: &str| dir.join(p).to_str().unwrap().to_string();
    // Missing plan: I/O error.
    let (code, _, err) = limms(&["export", &d("none.json"), "--mjcf", &d("s.xml")]);
    assert_eq!(code, 6, "{err}");
    assert!(err.contains("none.json"), "{err}");
    // Malformed plan: invalid input, with file and position.
    std::fs::write(dir.join("trunc.json"), "{\"schema_version\": 1,").unwrap();
    let (code, _, err) = limms(&["export", &d("trunc.json"), "--urdf", &d("u")]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("trunc.json:1:"), "{err}");
    // Unwritable destination: a directory below a regular file.
    std::fs::write(dir.join("file"), "").unwrap();
    let (code, _, err) = limms(&["export", FIXTURE, "--urdf", &d("file/u")]);
    assert_eq!(code, 6, "{err}");
    assert!(err.contains("file/u"), "{err}");
    let (code, _, err) = limms(&["export", FIXTURE, "--mjcf", &d("file/s.xml")]);
    assert_eq!(code, 6, "{err}");
    // No format, or --out without --rate: usage errors.
    let (code, _, err) = limms(&["export", FIXTURE]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--rate") && err.contains("--mjcf"), "{err}");
    let (code, _, err) = limms(&["export", FIXTURE, "--urdf", &d("u"), "--out", &d("o")]);
    assert_eq!(code, 2, "{err}");
    // A bad rate fails before anything is written.
    let (code, _, err) = limms(&["export", FIXTURE, "--rate", "0", "--mjcf", &d("s.xml")]);
    assert_eq!(code, 2, "{err}");
    assert!(!Path::new(&d("s.xml")).exists());
    // All three at once.
    let (code, out, err) = limms(&[
        "export",
        FIXTURE,
        "--rate",
        "5",
        "--out",
        &d("traj"),
        "--urdf",
        &d("u"),
        "--mjcf",
        &d("s.xml"),
    ]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "traj/unit0.csv",
        "traj/trajectory.json",
        "u/limms_unit.urdf",
        "s.xml",
    ] {
        assert!(dir.join(f).exists(), "{f} missing: {out}");
    }
}

/// The committed quadruped-walk plan (no box is ever free).
const WALK_FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/quadruped-walk-idealised.plan.json"
);

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn json_numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn retimed_export_respects_the_joint_speed_limit() {
    let dir = temp_dir("export-retimed");
    let out = |name: &str| dir.join(name).to_str().unwrap().to_string();
    // On the plan's clock the walk is too fast for the 2 rad/s limit.
    let (code, stdout, err) = limms(&[
        "export",
        WALK_FIXTURE,
        "--rate",
        "200",
        "--plan-time",
        "--out",
        &out("plan"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        stdout.contains("on the plan's clock (--plan-time), not retimed: 9.000 s"),
        "{stdout}"
    );
    assert!(stdout.contains("EXCEEDS the joint speed limit"), "{stdout}");
    let plan_json = read_json(&dir.join("plan/trajectory.json"));
    assert_eq!(plan_json["retimed"], false);
    assert_eq!(plan_json["retiming"], serde_json::Value::Null);

    let (code, stdout, err) = limms(&[
        "export",
        WALK_FIXTURE,
        "--rate",
        "200",
        "--out",
        &out("retimed"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        stdout.contains("retimed to the 2 rad/s limit: "),
        "{stdout}"
    );
    assert!(stdout.contains("instead of 9.000 s"), "{stdout}");
    assert!(
        stdout.ends_with("every joint is within the speed limit\n"),
        "{stdout}"
    );
    let json = read_json(&dir.join("retimed/trajectory.json"));
    assert_eq!(
        json["version"],
        limms::motion::trajectory::TRAJECTORY_VERSION
    );
    assert_eq!(json["retimed"], true);
    let (duration, plan_duration) = (
        json["duration"].as_f64().unwrap(),
        json["plan_duration"].as_f64().unwrap(),
    );
    assert_eq!(plan_duration, 9.0);
    assert!(duration > plan_duration, "{duration}");
    let retiming = &json["retiming"];
    assert_eq!(retiming["converged"], true);
    assert_eq!(retiming["kept"], 0);
    assert!(retiming["stretched"].as_u64().unwrap() > 0, "{retiming}");
    // The knots' trajectory times increase, from the first knot's time to
    // the retimed duration, and no interval is shorter than planned.
    let knots = json_numbers(&json["knot_times"]);
    let plan_knots = json_numbers(&plan_json["knot_times"]);
    assert_eq!(knots[0], plan_knots[0]);
    assert!((knots.last().unwrap() - knots[0] - duration).abs() < 1e-12);
    for (k, p) in knots.windows(2).zip(plan_knots.windows(2)) {
        assert!(k[1] - k[0] >= (p[1] - p[0]) * (1.0 - 1e-12), "{k:?} {p:?}");
    }
    let limit = json["joint_speed_limit"].as_f64().unwrap();
    for unit in json["units"].as_array().unwrap() {
        let samples = unit["samples"].as_array().unwrap();
        assert_eq!(
            samples.len(),
            limms::motion::trajectory::sample_times(duration, 200.0).len()
        );
        let time = |s: &serde_json::Value| s["time"].as_f64().unwrap();
        let plan_time = |s: &serde_json::Value| s["plan_time"].as_f64().unwrap();
        assert_eq!(plan_time(&samples[0]), 0.0);
        assert!((plan_time(samples.last().unwrap()) - plan_duration).abs() < 1e-9);
        for s in samples {
            for v in json_numbers(&s["velocities"]) {
                assert!(v.abs() <= limit, "unit {}: {v} at {s}", unit["unit"]);
            }
        }
        // Mean value theorem: a secant of the samples is no faster than the
        // curve between them.
        for w in samples.windows(2) {
            assert!(time(&w[1]) > time(&w[0]) && plan_time(&w[1]) > plan_time(&w[0]));
            let (a, b) = (json_numbers(&w[0]["angles"]), json_numbers(&w[1]["angles"]));
            for k in 0..6 {
                let fd = (b[k] - a[k]).abs() / (time(&w[1]) - time(&w[0]));
                assert!(
                    fd <= limit * (1.0 + 1e-9),
                    "joint {}: {fd} at {}",
                    k + 1,
                    w[0]
                );
            }
        }
        // The latch events sit at their knots' trajectory times.
        for e in unit["latch_events"].as_array().unwrap() {
            let knot = e["knot"].as_u64().unwrap() as usize;
            assert_eq!(e["time"].as_f64().unwrap(), knots[knot], "{e}");
        }
        for j in unit["joint_speeds"].as_array().unwrap() {
            assert_eq!(j["within_limit"], true, "{j}");
        }
    }
    // The CSV's last column is the plan time, the first the trajectory time.
    let csv = std::fs::read_to_string(dir.join("retimed/unit0.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header.len(), 21);
    assert_eq!(
        (header[0], header[19], header[20]),
        ("time", "base_qz", "plan_time")
    );
    let samples = json["units"][0]["samples"].as_array().unwrap();
    for (line, s) in csv.lines().skip(1).zip(samples) {
        let row: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert!((row[0] - s["time"].as_f64().unwrap()).abs() < 1e-9);
        assert!((row[20] - s["plan_time"].as_f64().unwrap()).abs() < 1e-9);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Retiming changes the clock, not the path: at every knot's mapped time
/// the retimed curves have the plan-clock curves' values at the knot.
#[test]
fn retimed_curves_pass_through_the_plan_knots() {
    use limms::motion::{Timing, Trajectory};
    for path in [WALK_FIXTURE, FIXTURE] {
        let plan = limms::output::read_plan(Path::new(path)).unwrap();
        let on_plan = Trajectory::from_plan_with_timing(&plan, 50.0, Timing::Plan).unwrap();
        let retimed = Trajectory::from_plan_with_timing(&plan, 50.0, Timing::Retimed).unwrap();
        assert!(retimed.retimed && !on_plan.retimed);
        assert!(retimed.duration >= on_plan.duration);
        // The motions the export interpolates, through the sub-knots.
        let motions = limms::motion::plan_motions_with_sub_knots(&plan).unwrap();
        for (l, m) in motions.iter().enumerate() {
            for (i, step) in plan.steps.iter().enumerate() {
                let j = m
                    .times
                    .iter()
                    .position(|&x| x == step.time)
                    .expect("a knot time");
                let tau = retimed.knot_times[i];
                assert_eq!(on_plan.knot_times[i], step.time);
                assert!((retimed.clock.plan_time_at(tau) - step.time).abs() < 1e-9);
                let a = retimed.sample_at(l, tau).unwrap();
                let b = on_plan.sample_at(l, step.time).unwrap();
                for k in 0..6 {
                    assert!((a.angles[k] - b.angles[k]).abs() < 1e-9, "{path} knot {i}");
                    assert!(
                        (a.angles[k] - m.angles[j][k]).abs() < 1e-9,
                        "{path} knot {i}"
                    );
                }
                for c in 0..3 {
                    assert!((a.base_position[c] - b.base_position[c]).abs() < 1e-9);
                }
                assert!((a.plan_time - step.time).abs() < 1e-9);
            }
        }
    }
}

/// The throw of the throwing fixture: the box is free at knots 5–11 (one
/// flight from the release after knot 4 to the landing on the shelf at
/// knot 12), so the intervals 3–12 keep their planned durations (release
/// and flight) and only 0–3 and 12–13 stretch; the report names the kept
/// ones and says the trajectory exceeds the limit because of them.
#[test]
fn retiming_keeps_the_intervals_of_a_throw() {
    use limms::formulation::BoxMode;
    use limms::motion::retiming::{keep_rule, KeepReason};
    use limms::motion::{Timing, Trajectory};
    let plan = fixture();
    let free: Vec<usize> = (0..plan.steps.len())
        .filter(|&t| plan.steps[t].boxes[0].mode == BoxMode::Free)
        .collect();
    assert_eq!(free, [5, 6, 7, 8, 9, 10, 11], "the fixture's flight");
    let traj = Trajectory::from_plan_with_timing(&plan, 50.0, Timing::Retimed).unwrap();
    let retiming = traj.retiming.as_ref().unwrap();
    let kept: Vec<(usize, KeepReason)> = retiming
        .kept_intervals
        .iter()
        .map(|k| (k.first_knot, k.rule.reason))
        .collect();
    use KeepReason::{Flight, Release};
    assert_eq!(
        kept,
        [
            (3, Release),
            (4, Flight),
            (5, Flight),
            (6, Flight),
            (7, Flight),
            (8, Flight),
            (9, Flight),
            (10, Flight),
            (11, Flight),
        ]
    );
    // The interval after the landing (12–13: the box at rest on the shelf)
    // is no longer tied to the flight.
    assert!(keep_rule(&plan, 12).is_none());
    for t in 0..plan.steps.len() - 1 {
        let planned = plan.steps[t + 1].time - plan.steps[t].time;
        let retimed = traj.knot_times[t + 1] - traj.knot_times[t];
        if keep_rule(&plan, t).is_some() {
            assert!((retimed - planned).abs() < 1e-12, "interval {t}: {retimed}");
        } else {
            assert!(
                retimed >= planned * (1.0 - 1e-12),
                "interval {t}: {retimed}"
            );
        }
    }
    // The stretchable intervals are within the limit; the throw is not.
    // The clock's intervals are the 13 plan intervals, split at the
    // sub-knots of steps 2 and 3 (the arm pushing the box); the release
    // interval 3–4 is kept in both halves.
    let subs: Vec<usize> = (0..plan.steps.len())
        .filter(|&t| plan.steps[t].sub_knot.is_some())
        .collect();
    assert_eq!(subs, [2, 3], "the fixture's sub-knots");
    assert_eq!(retiming.intervals, 13 + 2);
    assert_eq!(retiming.kept, 9 + 1);
    assert!(
        retiming.stretched > 0 && retiming.stretched <= 15 - 10,
        "{retiming:?}"
    );
    assert!(retiming.converged);
    let limit = plan.scenario.robot.joint_speed;
    let knot_of = |time: f64| traj.knot_times.partition_point(|&k| k <= time) - 1;
    for s in &traj.units[0].samples {
        let t = knot_of(s.time).min(plan.steps.len() - 2);
        if keep_rule(&plan, t).is_none() {
            for v in s.velocities {
                assert!(v.abs() <= limit, "{v} at {} (interval {t})", s.time);
            }
        }
    }
    assert!(!traj.kept_over_limit().is_empty());
    assert!(!traj.within_speed_limit());
    let report = traj.speed_report();
    assert!(
        report.contains(
            "10 kept: knots 3–4, box 0 about to be released; knots 4–12, box 0 in flight)"
        ),
        "{report}"
    );
    for interval in [
        "3–4 (box 0 about to be released)",
        "4–5 (box 0 in flight)",
        "11–12 (box 0 in flight)",
    ] {
        assert!(
            report.contains(&format!("kept interval knots {interval}: unit 0 joint")),
            "{report}"
        );
    }
    assert!(!report.contains("kept interval knots 12–13"), "{report}");
    assert!(
        report.ends_with("9 kept interval(s) (a box in flight or about to be released keeps its planned timing) are over it"),
        "{report}"
    );
    // Latch events keep their knot and move to its trajectory time.
    for e in &traj.units[0].latch_events {
        assert_eq!(e.time, traj.knot_times[e.knot]);
    }
}
