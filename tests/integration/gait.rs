//! Gait refinement (paper exp. 5, `limms::gait`) and its checker
//! (`limms::check::gait`): a quadruped segment becomes a crawl in which one
//! leg swings at a time in the cyclic order, stance feet stay fixed, swing
//! feet clear the floor, and the centre of mass stays over the support
//! polygon; a tampered gait is rejected.
//!
//! Most tests use `tests/fixtures/quadruped-toss.plan.json` (a real
//! `limms plan quadruped-walk` from before the scenario bounded the box's
//! speed: it carries the box on legs at knots 6–8 and drops it into the
//! goal) with its quadruped knots 6–8 replaced by a
//! regular stance (feet 0.4 m out from their faces, the box 0.2 m on per
//! knot at 0.3 m), the legs placed by the gait's own inverse kinematics,
//! so the test walks a known-good geometry in seconds.
#![allow(clippy::needless_range_loop)]

use std::path::Path;

use limms::check::gait::{check_gait, support_margin, GaitCheckReport};
use limms::gait::ik::{solve_leg, LegPose, LegTask};
use limms::gait::motion::gait_trajectory;
use limms::gait::{refine_gait, FootPhase, Gait, GaitSettings};
use limms::model::{face_offset, FACE_NORMALS};
use limms::motion::{forward_kinematics, Timing};
use limms::output::plan::Plan;

use super::common::{limms, temp_dir};

const QUADRUPED_FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/quadruped-toss.plan.json"
);

fn fixture() -> Plan {
    limms::output::read_plan(Path::new(QUADRUPED_FIXTURE)).expect("the fixture reads")
}

/// A base rotation whose link axis x points along `dir` (z horizontal).
fn along(dir: [f64; 3]) -> [[f64; 3]; 3] {
    let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
    let x = dir.map(|c| c / n);
    let h = (x[0] * x[0] + x[1] * x[1]).sqrt();
    let z = [-x[1] / h, x[0] / h, 0.0];
    let y = [
        z[1] * x[2] - z[2] * x[1],
        z[2] * x[0] - z[0] * x[2],
        z[0] * x[1] - z[1] * x[0],
    ];
    [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
}

/// The fixture with knots 6–8 a regular walk (module doc).
fn regular_plan() -> Plan {
    let mut plan = fixture();
    let robot = plan.scenario.robot.clone();
    let size = plan.scenario.boxes[0].size;
    let mut previous: Vec<Option<LegPose>> = vec![None; 4];
    for t in 6..=8 {
        let body = [0.8 + 0.2 * (t - 6) as f64, 0.0, 0.3];
        plan.steps[t].boxes[0].position = body;
        for l in 0..4 {
            let face = match plan.steps[t].units[l].connections[0].to {
                limms::formulation::Target::BoxAnchor { face, .. } => face,
                _ => panic!("unit {l} is a leg"),
            };
            let n = FACE_NORMALS[face];
            let anchor: [f64; 3] = std::array::from_fn(|k| body[k] + face_offset(size, face)[k]);
            let foot = [anchor[0] + 0.4 * n[0], anchor[1] + 0.4 * n[1], 0.0];
            let task = LegTask {
                foot,
                anchor,
                direction: n.map(|c| -c),
                floor: 0.0,
            };
            let guess = previous[l].unwrap_or(LegPose {
                base: along([-n[0], -n[1], 1.5]),
                angles: [0.0, 0.0, -1.2, 0.0, 1.2, 0.0],
            });
            let pose =
                solve_leg(&robot, &task, &guess, &guess).expect("the regular stance is reachable");
            previous[l] = Some(pose);
            let frames = forward_kinematics(
                &robot,
                &limms::motion::Pose {
                    position: foot,
                    rotation: pose.base,
                },
                &pose.angles,
            );
            let unit = &mut plan.steps[t].units[l];
            unit.frames = frames;
            unit.ground_contact = vec![limms::formulation::EndName::Base];
        }
    }
    plan
}

fn refined() -> (Plan, Gait) {
    let plan = regular_plan();
    let gait = refine_gait(&plan, &GaitSettings::default()).expect("the regular walk refines");
    (plan, gait)
}

fn family<'a>(r: &'a GaitCheckReport, name: &str) -> &'a limms::output::plan::FamilyCheck {
    r.families
        .iter()
        .find(|f| f.family == name)
        .expect("family")
}

#[test]
fn a_regular_walk_refines_into_a_crawl_that_passes_the_checker() {
    let (plan, gait) = refined();
    let report = check_gait(&plan, &gait, 1e-6);
    assert!(report.passed, "{:#?}", report.families);
    assert!(report.min_margin >= 0.0);
    let seg = &gait.segments[0];
    assert_eq!((seg.first_knot, seg.last_knot), (6, 8));
    // One leg up at a time, each swing by the successor in the order.
    let mut swingers = Vec::new();
    for s in &seg.substeps {
        let up: Vec<usize> = s
            .legs
            .iter()
            .filter(|l| l.phase != FootPhase::Stance)
            .map(|l| l.unit)
            .collect();
        assert!(up.len() <= 1, "{up:?} at t = {}", s.time);
        if let Some(&u) = up.first() {
            if swingers.last() != Some(&u) {
                swingers.push(u);
            }
        }
        // Recompute the margin from the stance feet alone.
        let feet: Vec<[f64; 2]> = s
            .legs
            .iter()
            .filter(|l| l.phase == FootPhase::Stance)
            .map(|l| [l.foot[0], l.foot[1]])
            .collect();
        assert!(feet.len() >= 3);
        assert!(support_margin(&feet, [s.com[0], s.com[1]]) >= 0.0);
    }
    assert_eq!(swingers.len(), seg.swings);
    assert!(
        swingers.len() >= 8,
        "every leg swings in both steps: {swingers:?}"
    );
    for w in swingers.windows(2) {
        let i = seg.order.iter().position(|&u| u == w[0]).unwrap();
        assert_eq!(
            w[1],
            seg.order[(i + 1) % 4],
            "order {:?}: {swingers:?}",
            seg.order
        );
    }
    // The box advances 0.4 m; swing feet rise to the clearance.
    let first = &seg.substeps[0];
    let last = seg.substeps.last().unwrap();
    assert!((last.body[0] - first.body[0] - 0.4).abs() < 1e-9);
    let top = seg
        .substeps
        .iter()
        .flat_map(|s| &s.legs)
        .filter(|l| l.phase == FootPhase::Swing)
        .map(|l| l.foot[2])
        .fold(f64::INFINITY, f64::min);
    assert!(top >= gait.settings.clearance - 1e-9, "{top}");
}

#[test]
fn the_checker_rejects_a_tampered_gait() {
    let (plan, gait) = refined();
    assert!(check_gait(&plan, &gait, 1e-6).passed);
    let seg = &gait.segments[0];
    // A sub-step in the middle of a swing, and a stance leg there.
    let i = seg
        .substeps
        .iter()
        .position(|s| s.legs.iter().any(|l| l.phase == FootPhase::Swing))
        .unwrap();
    let swing = seg.substeps[i]
        .legs
        .iter()
        .position(|l| l.phase == FootPhase::Swing)
        .unwrap();
    let stance = (swing + 1) % 4;

    let mut moved = gait.clone();
    moved.segments[0].substeps[i].legs[stance].foot[0] += 1e-3;
    let r = check_gait(&plan, &moved, 1e-6);
    assert!(!family(&r, "stance").passed, "{:#?}", r.families);
    assert!(!r.passed);

    let mut outside = gait.clone();
    outside.segments[0].substeps[i].body[1] += 2.0;
    let r = check_gait(&plan, &outside, 1e-6);
    assert!(!family(&r, "stability").passed, "{:#?}", r.families);

    let mut floor = gait.clone();
    floor.segments[0].substeps[i].legs[swing].foot[2] = -0.05;
    let r = check_gait(&plan, &floor, 1e-6);
    assert!(!family(&r, "clearance").passed, "{:#?}", r.families);

    let mut angles = gait.clone();
    angles.segments[0].substeps[i].legs[stance].angles[2] += 0.01;
    let r = check_gait(&plan, &angles, 1e-6);
    assert!(!family(&r, "kinematics").passed, "{:#?}", r.families);
}

#[test]
fn refine_gait_cli_writes_the_gait_and_export_uses_it() {
    let dir = temp_dir("gait-cli");
    let plan_path = dir.join("plan.json");
    limms::output::write_plan(&plan_path, &regular_plan()).unwrap();
    let p = plan_path.to_str().unwrap();
    let (code, out, err) = limms(&["refine-gait", p]);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("gait passes"), "{out}");
    assert!(dir.join("gait.json").is_file());
    let html = std::fs::read_to_string(dir.join("viewer.html")).unwrap();
    assert!(html.contains("\"gait\":{"));
    // The edited knots keep the fixture's forces, so the plan itself fails
    // its physics families (exit 1); the gait beside it is checked too.
    let (code, out, err) = limms(&["check", p]);
    assert_eq!(code, 1, "{out}\n{err}");
    assert!(
        out.contains("plan FAILS") && out.contains("gait passes"),
        "{out}"
    );
    let (code, out, err) = limms(&["export", p, "--rate", "100", "--plan-time"]);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("gait.json"), "{out}");
    let csv = std::fs::read_to_string(dir.join("unit0.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 901);
}

#[test]
fn a_plan_without_a_quadruped_segment_is_a_clear_error() {
    let plan = super::common::fixture();
    let err = refine_gait(&plan, &GaitSettings::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("no quadruped segment"), "{err}");
    assert!(err.contains("quadruped_body"), "{err}");
    assert!(err.contains("box `box`"), "{err}");
    let dir = temp_dir("gait-none");
    let path = dir.join("plan.json");
    limms::output::write_plan(&path, &plan).unwrap();
    let (code, _, err) = limms(&["refine-gait", path.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no quadruped segment"), "{err}");
}

/// The real coarse plan of `limms plan quadruped-walk`
/// (`tests/fixtures/quadruped-walk-idealised.plan.json`: four legs at knots 4–8, two
/// of them latched by their base end) refines into a crawl that passes the
/// gait check.
#[test]
fn the_real_quadruped_walk_plan_refines_into_a_checked_crawl() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/quadruped-walk-idealised.plan.json");
    let plan = limms::output::read_plan(&path).expect("the fixture reads");
    let gait = refine_gait(&plan, &GaitSettings::default()).expect("the plan refines");
    assert_eq!(gait.segments.len(), 1);
    let seg = &gait.segments[0];
    assert_eq!((seg.first_knot, seg.last_knot), (4, 8));
    assert!(
        seg.legs
            .iter()
            .any(|l| l.latch == limms::formulation::EndName::Base),
        "a leg stands on its tip: {:?}",
        seg.legs
    );
    // One foot at most in the air, and every leg swings.
    for s in &seg.substeps {
        let up = s
            .legs
            .iter()
            .filter(|l| l.phase != FootPhase::Stance)
            .count();
        assert!(up <= 1, "t = {}: {up} feet up", s.time);
    }
    for leg in &seg.legs {
        assert!(seg.substeps.iter().any(|s| s.swing_unit == Some(leg.unit)));
    }
    assert!(gait.summary.min_margin >= 0.0);
    let report = check_gait(&plan, &gait, 1e-6);
    assert!(report.passed, "{report:?}");
    // Continuous: no configuration jumps between sub-steps, so a joint
    // trajectory through them keeps stance feet and latches in place
    // (measured 0.294 rad and 5.6 mm on 2026-12-16).
    assert!(report.max_joint_step < 0.5, "{}", report.max_joint_step);
    assert!(report.max_blend_drift < 0.01, "{}", report.max_blend_drift);
    // Retimed (the gait is static), the export keeps every joint within
    // the speed limit; on the plan's clock it does not.
    let retimed = gait_trajectory(&plan, &gait, 50.0, Timing::Retimed).expect("exports");
    assert!(retimed.within_speed_limit(), "{}", retimed.speed_report());
    assert!(retimed.duration > plan.steps.last().expect("knots").time);
    let plan_clock = gait_trajectory(&plan, &gait, 50.0, Timing::Plan).expect("exports");
    assert!(!plan_clock.within_speed_limit());
}
