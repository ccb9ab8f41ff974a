//! Two boxes through the whole planner under the box physics
//! (tests/scenarios/two-boxes.toml): one tight goal shared by both, so the
//! plan must keep the boxes apart (the MIP's separating plane per pair and
//! step, polish's `box_pairs_apart`, the checker's `collision` and `path`),
//! and both end `stable`, so physics judges both set-downs. Planned from
//! scratch with the binary, and from the committed plan
//! (tests/fixtures/two-boxes.plan.json), each checked by `limms check` and
//! judged by `limms simulate`.

use std::path::{Path, PathBuf};

use limms::formulation::BoxMode;
use limms::output::plan::Plan;
use limms::output::read_plan;
use limms::scenario::Scenario;

use crate::common::{assert_box_inside_its_goal, limms, temp_dir};

fn scene() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenarios/two-boxes.toml")
}

/// How deep two axis-aligned boxes overlap (m; ≤ 0 when apart): the
/// smallest overlap over the three axes.
fn overlap(p: &Plan, t: usize) -> f64 {
    let s = &p.scenario;
    let (c1, c2) = (p.steps[t].boxes[0].position, p.steps[t].boxes[1].position);
    (0..3)
        .map(|k| (s.boxes[0].size[k] + s.boxes[1].size[k]) / 2.0 - (c1[k] - c2[k]).abs())
        .fold(f64::INFINITY, f64::min)
}

/// Asserts what a plan of the scene must show, with `limms check` and
/// `limms simulate` run on `plan` (a plan.json in a directory of its own).
fn assert_two_boxes_plan(plan: &Path) {
    let p = read_plan(plan).unwrap();
    let s = Scenario::load(scene().to_str().unwrap()).unwrap();
    assert!(
        s == p.scenario,
        "{} was planned for another version of the scene; regenerate it (tests/fixtures/README.md)",
        plan.display()
    );
    assert!(p.complete, "an interrupted run");
    // The planner takes an iterate when its polish measures it feasible;
    // the plane between the boxes counts in that measure.
    assert!(
        p.polish.max_violation_after <= 1e-6,
        "polish left {:.3e}: {:?}",
        p.polish.max_violation_after,
        p.polish.violation_after
    );

    let file = plan.to_str().unwrap();
    let (code, out, err) = limms(&["check", file]);
    assert_eq!(code, 0, "{out}{err}");
    for family in ["collision", "landing", "path", "rest"] {
        assert!(
            out.lines()
                .any(|l| l.starts_with(family) && l.contains(" ok ")),
            "{family}: {out}"
        );
    }

    // Both boxes end at rest on the floor, inside the shared goal ...
    let last = p.steps.len() - 1;
    for (b, st) in p.steps[last].boxes.iter().enumerate() {
        assert_eq!(st.mode, BoxMode::Stable, "box {b} at the last knot");
        assert_box_inside_its_goal(&p.scenario, b, st.position, "two-boxes");
    }
    // ... never overlapping at a knot (`path` checks between them) ...
    for t in 0..=last {
        assert!(
            overlap(&p, t) <= 1e-9,
            "knot {t}: overlap {}",
            overlap(&p, t)
        );
    }
    // ... side by side along y: the goal is 0.34 m deep in x and 0.5 m high,
    // so y is the only way two 0.3 m boxes fit into it.
    let y = |b: usize| p.steps[last].boxes[b].position[1];
    assert!(
        (y(0) - y(1)).abs() >= 0.3 - 1e-9,
        "a at {}, b at {}",
        y(0),
        y(1)
    );
    // b stood where a has no room beside it (0.09 m on the near side), so
    // the plan carries b out of the way or takes a past it.
    let carried = |b: usize| p.steps.iter().any(|st| st.boxes[b].mode.is_carried());
    let b_start = p.scenario.boxes[1].start[1];
    assert!(carried(0), "box a never carried");
    assert!(
        carried(1) || y(0) > b_start,
        "b never moved and a ends at y = {} before it",
        y(0)
    );

    // Physics agrees: both boxes within 2 cm of the plan at every knot, at
    // rest inside the goal 1 s after the last knot.
    let report = crate::simulate::assert_physics_agrees_with_file(plan);
    assert_eq!(report.boxes.len(), 2);
    for b in &report.boxes {
        assert!(b.inside_goal && b.worst_deviation < 0.02, "{b:?}");
        assert!(b.final_speed < 0.05, "{b:?}");
    }
}

/// The scene planned from scratch: `limms plan` (exit 0), then the checks of
/// [`assert_two_boxes_plan`]. Measured 2026-12-22 on the 2-core machine
/// beside two other builds (commit 7bb7125): `limms plan` 53 s (2 ADMM
/// iterations, MIP 49 s); this test with the fixture test beside it, 74 s.
#[test]
fn two_boxes_plan_from_scratch_into_one_tight_goal() {
    let dir = temp_dir("two-boxes");
    let (code, out, err) = limms(&[
        "plan",
        scene().to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert_two_boxes_plan(&dir.join("plan.json"));
}

/// The committed plan (tests/fixtures/two-boxes.plan.json), re-checked and
/// re-simulated: the arm carries b 0.21 m along +y (knots 3–5), then a
/// into the room left beside it (knots 6–8), their faces touching at
/// y = 0.11.
#[test]
fn the_two_boxes_fixture_passes_check_and_physics() {
    let dir = temp_dir("two-boxes-fixture");
    let plan = dir.join("plan.json");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/two-boxes.plan.json"),
        &plan,
    )
    .unwrap();
    assert_two_boxes_plan(&plan);
    let p = read_plan(&plan).unwrap();
    let y = |t: usize, b: usize| p.steps[t].boxes[b].position[1];
    let last = p.steps.len() - 1;
    assert!(
        y(last, 1) - y(0, 1) > 0.2,
        "b moved {}",
        y(last, 1) - y(0, 1)
    );
    assert!(overlap(&p, last).abs() < 1e-6, "{}", overlap(&p, last));
}
