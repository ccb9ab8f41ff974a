//! The paper's 4-unit scenarios end to end, from the plans `limms plan NAME`
//! wrote (`tests/fixtures/NAME.plan.json`; how to regenerate them:
//! tests/fixtures/README.md). Planning one takes 2–21 minutes on 2 cores,
//! too long for the suite, so the planner's part is tested on the first MIP
//! solution (`paper_scenarios.rs`) and the end result here: each fixture is
//! the built-in scenario as it is now (a changed TOML fails the test until
//! the fixture is regenerated), passes a fresh run of the independent
//! checker at 1e-6, and shows the behaviour the paper reports.
//! tests/integration/simulate.rs replays the fixtures in MuJoCo.
//! quadruped-walk and truck-jump are also planned from scratch here.

use limms::check::check_plan;
use limms::formulation::{BoxMode, ContactKind, Target, UnitMode};
use limms::output::plan::{CheckReport, Plan};
use limms::output::read_plan;
use limms::scenario::Scenario;

/// The fixture plan of built-in scenario `name` and the checker's report on
/// it, after asserting that it is that scenario, complete and polished to
/// ≤ 1e-6.
fn fixture_plan(name: &str) -> (Scenario, Plan, CheckReport) {
    plan_in_fixture(name, name)
}

/// [`fixture_plan`] of the fixture `tests/fixtures/FILE.plan.json`, a plan
/// of built-in scenario `name`.
fn plan_in_fixture(name: &str, file: &str) -> (Scenario, Plan, CheckReport) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(format!("{file}.plan.json"));
    let p = read_plan(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
    let s = Scenario::load(name).expect("built in");
    assert!(
        s == p.scenario.without_flag_rules(),
        "{name}: {} was planned for another version of the scenario; regenerate it (tests/fixtures/README.md)",
        path.display()
    );
    assert!(p.complete, "{name}: an interrupted run");
    assert!(
        p.polish.max_violation_after <= 1e-6,
        "{name}: polish left {:.3e}",
        p.polish.max_violation_after
    );
    let report = check_plan(&p, 1e-6);
    (s, p, report)
}

/// The fixture plan of built-in scenario `name` ([`fixture_plan`]), after
/// asserting that it passes the checker.
fn checked_plan(name: &str) -> (Scenario, Plan) {
    let (s, p, report) = fixture_plan(name);
    assert!(
        report.passed,
        "{name}: max violation {:.3e}: {:#?}",
        report.max_violation, report.families
    );
    (s, p)
}

/// Asserts that the box ends stable, every corner inside its goal.
fn assert_put_down_in_the_goal(name: &str, s: &Scenario, p: &Plan) {
    let last = p.steps.last().expect("knots");
    let b = &last.boxes[0];
    assert_eq!(b.mode, BoxMode::Stable, "{name}: the box at the last knot");
    crate::common::assert_box_inside_goal(s, b.position, name);
}

/// The knots at which the box is a quadruped body, after asserting that at
/// each of them four units in leg mode are latched to four different faces
/// as legs.
fn four_legged_knots(name: &str, p: &Plan) -> Vec<usize> {
    let knots: Vec<usize> = (0..p.steps.len())
        .filter(|&t| p.steps[t].boxes[0].mode == BoxMode::QuadrupedBody)
        .collect();
    for &t in &knots {
        let mut faces: Vec<usize> = p.steps[t]
            .units
            .iter()
            .flat_map(|u| &u.connections)
            .filter_map(|c| match c.to {
                Target::BoxAnchor {
                    box_index: 0,
                    face,
                    contact: ContactKind::Leg,
                } => Some(face),
                _ => None,
            })
            .collect();
        faces.sort_unstable();
        assert_eq!(faces, [0, 1, 2, 3], "{name} knot {t}: leg latches");
        let modes: Vec<UnitMode> = p.steps[t].units.iter().map(|u| u.mode).collect();
        assert!(
            modes.iter().all(|&m| m == UnitMode::Leg),
            "{name} knot {t}: {modes:?}"
        );
    }
    knots
}

/// Units in arm mode with an arm latch on the box at knot t.
fn arms_on_the_box(p: &Plan, t: usize) -> usize {
    p.steps[t]
        .units
        .iter()
        .filter(|u| {
            u.mode == UnitMode::Arm
                && u.connections.iter().any(|c| {
                    matches!(
                        c.to,
                        Target::BoxAnchor {
                            contact: ContactKind::Arm,
                            ..
                        }
                    )
                })
        })
        .count()
}

/// Exp. 3a: two wall-anchored arms hold the 0.5 kg box together and carry
/// it onto the step; no legs.
#[test]
fn light_box_plan_lifts_the_box_with_two_arms_onto_the_step() {
    let name = "light-box";
    let (s, p) = checked_plan(name);
    let dual: Vec<usize> = (0..p.steps.len())
        .filter(|&t| {
            p.steps[t].boxes[0].mode == BoxMode::Manipulated && arms_on_the_box(&p, t) >= 2
        })
        .collect();
    assert!(!dual.is_empty(), "{name}: never two arms on the box");
    assert!(
        four_legged_knots(name, &p).is_empty(),
        "{name}: the light box needs no quadruped"
    );
    assert_put_down_in_the_goal(name, &s, &p);
}

/// Exp. 5 setup: no anchors; four legs carry the box over flat ground for
/// several knots into the goal.
#[test]
fn quadruped_walk_plan_walks_the_box_on_four_legs_into_the_goal() {
    let name = "quadruped-walk";
    let (s, p) = checked_plan(name);
    let legs = four_legged_knots(name, &p);
    assert!(legs.len() >= 3, "{name}: quadruped knots {legs:?}");
    assert_put_down_in_the_goal(name, &s, &p);
}

/// Built-in scenario `name` planned from scratch with the defaults, as
/// `limms plan NAME` does, after asserting that the plan is complete,
/// passes the checker and that physics agrees with it (MuJoCo replay).
/// The defaults but for the MIP's wall-clock limits: the work limits (100
/// nodes) end its solves, and on a loaded 2-core machine the first solve of
/// quadruped-walk hit its 120 s safety limit before any solution (beside
/// the rest of the suite, 2026-12-22), so here the limits are a wider
/// safety net.
fn plan_fresh(name: &str) -> (Scenario, Plan) {
    let s = Scenario::load(name).unwrap();
    let mut settings = limms::planner::PlanSettings::default();
    settings.admm.first_mip.time_limit = 900.0;
    settings.admm.mip.time_limit = 900.0;
    let p = limms::planner::plan(
        &s,
        &settings,
        &std::sync::atomic::AtomicBool::new(false),
        &mut |_| {},
    )
    .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(p.complete);
    let report = check_plan(&p, 1e-6);
    assert!(report.passed, "{name}: {:#?}", report.families);
    crate::simulate::assert_physics_agrees(name, &p);
    (s, p)
}

/// quadruped-walk planned from scratch ([`plan_fresh`]; 100 s on 2 cores,
/// 2026-12-22), and for the behaviour: four legs carry the box into its
/// goal.
#[test]
fn quadruped_walk_plans_fresh_on_four_legs_and_physics_agrees() {
    let name = "quadruped-walk";
    let (s, p) = plan_fresh(name);
    let legs = four_legged_knots(name, &p);
    assert!(legs.len() >= 3, "{name}: quadruped knots {legs:?}");
    assert_put_down_in_the_goal(name, &s, &p);
}

/// Exp. 3b: 68.7 N is more than two anchored arms give (40 N), so four legs
/// carry the 7 kg box as a quadruped body up onto the step.
#[test]
fn heavy_box_plan_climbs_the_step_on_four_legs() {
    let name = "heavy-box";
    let (s, p) = checked_plan(name);
    let legs = four_legged_knots(name, &p);
    assert!(!legs.is_empty(), "{name}: no quadruped knot");
    // The legs lift it: the box rises from the floor to the ledge only
    // while it is a quadruped body (or just after, in flight).
    let z = |t: usize| p.steps[t].boxes[0].position[2];
    let last = p.steps.len() - 1;
    assert!(z(last) > z(0) + 0.3, "{name}: the box did not climb");
    assert_put_down_in_the_goal(name, &s, &p);
    // Planned with `--joint-torque enforce`: every joint's static torque,
    // by the checker's statics, within the motors' limit (the plan of the
    // same model without it held 58 N·m).
    assert!(p.polish.joint_torque_enforced, "{name}");
    let worst = worst_torque(&s, &p);
    assert!(worst <= s.robot.joint_torque + 1e-6, "{name}: {worst} N·m");
}

/// Exp. 2: a wall-anchored arm holds the box first (it stands against the
/// front wall, where no quadruped can form); later four legs carry it out
/// of the truck and down to the goal on the ground.
fn assert_lifted_by_an_arm_then_carried_down_on_four_legs(name: &str, s: &Scenario, p: &Plan) {
    let arm = (0..p.steps.len())
        .find(|&t| p.steps[t].boxes[0].mode == BoxMode::Manipulated && arms_on_the_box(p, t) > 0)
        .unwrap_or_else(|| panic!("{name}: no arm ever holds the box"));
    let legs = four_legged_knots(name, p);
    assert!(
        legs.iter().any(|&t| t > arm),
        "{name}: no quadruped knot after the arm at knot {arm}: {legs:?}"
    );
    // Down from the bed (box centre 0.55 m) to the ground (0.15 m).
    let z = |t: usize| p.steps[t].boxes[0].position[2];
    assert!(z(0) > 0.5 && z(p.steps.len() - 1) < 0.2, "{name}: heights");
    assert_put_down_in_the_goal(name, s, p);
}

#[test]
fn truck_jump_plan_lifts_with_an_arm_then_climbs_down_on_four_legs() {
    let name = "truck-jump";
    let (s, p) = checked_plan(name);
    assert_lifted_by_an_arm_then_carried_down_on_four_legs(name, &s, &p);
}

/// truck-jump planned from scratch ([`plan_fresh`]; 92 s alone on 2 cores,
/// 2026-12-25): the quadruped body it hands the box to must balance on its
/// feet, which the MIP sees only through the knot NLPs' linearised moment
/// balance.
#[test]
fn truck_jump_plans_fresh_with_an_arm_then_four_legs_and_physics_agrees() {
    let name = "truck-jump";
    let (s, p) = plan_fresh(name);
    assert_lifted_by_an_arm_then_carried_down_on_four_legs(name, &s, &p);
}

/// The wall anchor that unit `u`'s chain hangs from at knot t: followed
/// through its unit-to-unit latches (add-arms) to a unit on a wall anchor;
/// returns the anchor and the number of units in the chain.
fn chain_to_a_wall(p: &Plan, t: usize, u: usize) -> Option<(usize, usize)> {
    let mut seen = vec![u];
    let mut at = u;
    loop {
        let unit = &p.steps[t].units[at];
        if let Some(anchor) = unit.connections.iter().find_map(|c| match c.to {
            Target::WallAnchor { anchor } => Some(anchor),
            _ => None,
        }) {
            return Some((anchor, seen.len()));
        }
        at = unit.connections.iter().find_map(|c| match c.to {
            Target::Unit { unit, .. } if !seen.contains(&unit) => Some(unit),
            _ => None,
        })?;
        seen.push(at);
    }
}

/// The largest static joint torque of a plan, N·m, by the checker's statics.
fn worst_torque(s: &Scenario, p: &Plan) -> f64 {
    p.steps
        .iter()
        .flat_map(|st| limms::motion::joint_torques(&s.robot, s.limits.gravity, st))
        .flatten()
        .fold(0.0, f64::max)
}

/// wide-truck planned without and with `--joint-torque enforce` (the
/// fixtures `wide-truck-torque-reported` and `wide-truck`): without it the
/// chains hold poses at 165 N·m, five times the motors' 31 N·m; with it the
/// planner finds other poses for the same two chains, every joint within
/// the limit, and the checker counts the limit in its verdict. Physics
/// still agrees (tests/integration/simulate.rs replays the fixture).
#[test]
fn holding_the_joint_torque_changes_wide_trucks_plan() {
    let name = "wide-truck";
    let (s, free, report) = plan_in_fixture(name, "wide-truck-torque-reported");
    assert!(report.passed, "{name}: {:#?}", report.families);
    assert!(!free.polish.joint_torque_enforced);
    let over = worst_torque(&s, &free);
    assert!(over > 5.0 * s.robot.joint_torque, "{name}: {over} N·m");
    let executability = report.executability.expect("the section");
    assert!(executability.counted.is_empty(), "reported, not counted");

    let (s, held) = checked_plan(name);
    assert!(held.polish.joint_torque_enforced, "{name}");
    let worst = worst_torque(&s, &held);
    assert!(worst <= s.robot.joint_torque + 1e-6, "{name}: {worst} N·m");
    let report = check_plan(&held, 1e-6);
    let executability = report.executability.expect("the section");
    assert_eq!(executability.counted, ["joint_torque"]);
    assert!(report.passed);
    // Another plan, not the same poses re-labelled: the units' frames differ.
    let moved = (0..held.steps.len().min(free.steps.len())).any(|t| {
        held.steps[t]
            .units
            .iter()
            .zip(&free.steps[t].units)
            .any(|(a, b)| {
                a.frames
                    .iter()
                    .zip(&b.frames)
                    .any(|(fa, fb)| (0..3).any(|k| (fa.position[k] - fb.position[k]).abs() > 0.05))
            })
    });
    assert!(moved, "{name}: the same poses");
}

/// Exp. 4: the truck is too wide for one unit to reach the box from a wall
/// (1.13 m against a 0.986 m chain), so while the box is held each unit on
/// it is an add-arm at the end of a chain of two or more units hanging from
/// a wall anchor; two such chains, from the two walls, hold it together
/// (one latch cannot balance it), and it ends in the goal on the ledge.
#[test]
fn wide_truck_plan_lifts_the_box_with_two_add_arm_chains() {
    let name = "wide-truck";
    let (s, p) = checked_plan(name);
    let held: Vec<usize> = (0..p.steps.len())
        .filter(|&t| p.steps[t].boxes[0].mode == BoxMode::Manipulated)
        .collect();
    assert!(!held.is_empty(), "{name}: the box is never held");
    for &t in &held {
        let holders: Vec<usize> = (0..p.steps[t].units.len())
            .filter(|&u| {
                p.steps[t].units[u].connections.iter().any(|c| {
                    matches!(
                        c.to,
                        Target::BoxAnchor {
                            contact: ContactKind::Arm,
                            ..
                        }
                    )
                })
            })
            .collect();
        let mut walls = Vec::new();
        for &u in &holders {
            assert_eq!(
                p.steps[t].units[u].mode,
                UnitMode::AddArm,
                "{name} knot {t}: unit {u} holds the box"
            );
            let (anchor, units) = chain_to_a_wall(&p, t, u)
                .unwrap_or_else(|| panic!("{name} knot {t}: unit {u}'s chain reaches no wall"));
            assert!(units >= 2, "{name} knot {t}: unit {u}'s chain");
            walls.push(anchor);
        }
        walls.sort_unstable();
        walls.dedup();
        assert_eq!(walls.len(), 2, "{name} knot {t}: chains from {walls:?}");
    }
    assert!(
        four_legged_knots(name, &p).is_empty(),
        "{name}: no quadruped"
    );
    assert_put_down_in_the_goal(name, &s, &p);
}
