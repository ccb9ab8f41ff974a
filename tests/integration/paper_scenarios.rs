//! The paper's 4-unit scenarios at the MIP level: the first MIP solution
//! (relax-and-fix, as `limms plan` finds it) is a point of the full MIP and
//! already shows the behaviour the scenario is about. The end-to-end plans
//! of these scenarios take minutes each; `paper_plans.rs` checks the plans
//! `limms plan` wrote (see README, "Status").

use limms::formulation::mip::MipFormulation;
use limms::formulation::{BoxMode, ContactKind, StepModes, UnitMode};
use limms::model::World;
use limms::scenario::{builtin, Scenario};
use limms::solve::highs::Highs;
use limms::solve::relax_fix::relax_and_fix;
use limms::solve::MipSettings;

/// The first solution of a built-in scenario's MIP, found by relax-and-fix
/// with the planner's default window (2 knots) and a first-solution stop.
fn first_solution(name: &str) -> (Scenario, MipFormulation, Vec<f64>) {
    let b = builtin(name).expect("built in");
    let s = Scenario::from_toml(b.toml, name).expect("valid");
    let world = World::new(&s);
    let mip = MipFormulation::new(&s, &world);
    let settings = MipSettings {
        node_limit: None,
        solution_limit: Some(1),
        // A safety net only: every window stops at its first solution, so
        // the point found does not depend on the clock. wide-truck's took
        // about 210 s with a second job on this 2-core machine, and 79 s
        // alone since latched units keep their other end outside the face.
        time_limit: 900.0,
        ..MipSettings::default()
    };
    let stop = std::sync::atomic::AtomicBool::new(false);
    let out = relax_and_fix(
        &mip.model,
        &mip.binaries_by_knot(),
        2,
        &Highs,
        &settings,
        &stop,
    );
    let x = out
        .values
        .unwrap_or_else(|| panic!("{name}: no first solution ({})", out.status));
    let worst = mip.model.max_violation(&x);
    assert!(
        worst < 1e-6,
        "{name}: the point violates the full MIP by {worst:.2e}"
    );
    for (j, c) in mip.model.columns.iter().enumerate() {
        if c.integer {
            assert!(
                (x[j] - x[j].round()).abs() < 1e-6,
                "{name}: column {j} = {}",
                x[j]
            );
        }
    }
    (s, mip, x)
}

/// The first solution of `name` and its discrete decisions per knot. With
/// `--nocapture` it prints one line per knot (box mode, unit modes,
/// connections).
fn first_solution_modes(name: &str) -> (Scenario, MipFormulation, Vec<f64>, Vec<StepModes>) {
    let (s, mip, x) = first_solution(name);
    let modes: Vec<StepModes> = (0..s.horizon).map(|t| mip.step_modes(&x, t)).collect();
    for (t, m) in modes.iter().enumerate() {
        let p = &mip.vars.box_position[0][t];
        eprintln!(
            "{name} knot {t:2}: box {:?} at ({:.2}, {:.2}, {:.2}); units {:?}; wall {:?}; box {:?}; chains {:?}",
            m.box_modes[0],
            x[p[0].index()],
            x[p[1].index()],
            x[p[2].index()],
            m.unit_modes,
            m.wall,
            m.box_anchor,
            m.chains
        );
    }
    (s, mip, x, modes)
}

/// The knots at which the box is a quadruped body, after asserting that at
/// each of them four units are in leg mode with four leg latches on it.
fn four_legged_knots(name: &str, modes: &[StepModes]) -> Vec<usize> {
    let quadruped: Vec<usize> = (0..modes.len())
        .filter(|&t| modes[t].box_modes[0] == BoxMode::QuadrupedBody)
        .collect();
    for &t in &quadruped {
        let legs = modes[t]
            .box_anchor
            .iter()
            .filter(|c| c.4 == ContactKind::Leg)
            .count();
        assert_eq!(legs, 4, "{name} knot {t}: {:?}", modes[t].box_anchor);
        assert!(
            modes[t].unit_modes.iter().all(|&m| m == UnitMode::Leg),
            "{name} knot {t}: {:?}",
            modes[t].unit_modes
        );
    }
    quadruped
}

/// Asserts that the box is stable, whole inside its goal, at the last knot.
fn assert_put_down_in_the_goal(
    name: &str,
    s: &Scenario,
    mip: &MipFormulation,
    x: &[f64],
    modes: &[StepModes],
) {
    let last = s.horizon - 1;
    assert_eq!(modes[last].box_modes[0], BoxMode::Stable, "{name}");
    let goal = &s.boxes[0].goal.shape;
    let (lo, hi) = (goal.min.expect("box goal"), goal.max.expect("box goal"));
    let half = s.boxes[0].size.map(|e| e / 2.0);
    for k in 0..3 {
        let p = x[mip.vars.box_position[0][last][k].index()];
        assert!(
            p - half[k] >= lo[k] - 1e-6 && p + half[k] <= hi[k] + 1e-6,
            "{name} axis {k}: box centre {p} not inside the goal {lo:?}..{hi:?}"
        );
    }
}

/// Asserts that the first solution of `name` carries the box as a
/// quadruped body (four units in leg mode, four leg latches) at some knot
/// and puts it down, stable, inside its goal at the last knot.
fn assert_carried_on_four_legs_to_the_goal(name: &str) {
    let (s, mip, x, modes) = first_solution_modes(name);
    let quadruped = four_legged_knots(name, &modes);
    assert!(
        !quadruped.is_empty(),
        "{name}: no quadruped knot: {modes:?}"
    );
    assert_put_down_in_the_goal(name, &s, &mip, &x, &modes);
}

/// Exp. 3b: 68.7 N is more than two anchored arms can give (40 N), so the
/// MIP must carry the 7 kg box as a quadruped body on four legs, and put it
/// down inside the goal on the ledge.
#[test]
fn heavy_box_first_solution_carries_the_box_on_four_legs_to_the_goal() {
    assert_carried_on_four_legs_to_the_goal("heavy-box");
}

/// Exp. 5 setup: no wall anchors, so only legs can move the box; it walks
/// 1.2 m over flat ground on four legs.
#[test]
fn quadruped_walk_first_solution_walks_the_box_on_four_legs_to_the_goal() {
    assert_carried_on_four_legs_to_the_goal("quadruped-walk");
}

/// Exp. 2: the box stands against the truck's front wall, so no quadruped
/// can form there; a unit on a wall anchor holds it first (arm mode, an arm
/// latch on the box). One-unit arms cannot take it out of the truck (the
/// scene forbids add-arms and requires legs at knot 13 against a toss, see
/// its TOML), so four legs carry it down to the goal on the ground outside.
#[test]
fn truck_jump_first_solution_lifts_with_an_arm_then_carries_on_four_legs() {
    let name = "truck-jump";
    let (s, mip, x, modes) = first_solution_modes(name);
    let arm_knot = (0..s.horizon).find(|&t| {
        modes[t].box_modes[0] == BoxMode::Manipulated
            && modes[t]
                .box_anchor
                .iter()
                .any(|c| c.4 == ContactKind::Arm && modes[t].unit_modes[c.0] == UnitMode::Arm)
    });
    let arm_knot =
        arm_knot.unwrap_or_else(|| panic!("{name}: no knot with an arm on the box: {modes:?}"));
    let quadruped = four_legged_knots(name, &modes);
    assert!(
        quadruped.iter().any(|&t| t > arm_knot),
        "{name}: no quadruped knot after the arm knot {arm_knot}: {quadruped:?}"
    );
    assert_put_down_in_the_goal(name, &s, &mip, &x, &modes);
}

/// Exp. 4: no wall anchor is within one unit's length of a box face, so
/// the box is held through a unit-unit chain: an add-arm latched to the
/// free end of a wall-anchored arm, while the box is manipulated (the
/// scene forbids quadruped mode, see its TOML).
#[test]
fn wide_truck_first_solution_chains_an_add_arm_to_reach_the_box() {
    let name = "wide-truck";
    let (s, mip, x, modes) = first_solution_modes(name);
    let chained = (0..s.horizon).any(|t| {
        modes[t].box_modes[0] == BoxMode::Manipulated
            && modes[t].chains.iter().any(|c| {
                c.kind == ContactKind::Arm && modes[t].unit_modes[c.follower] == UnitMode::AddArm
            })
    });
    assert!(
        chained,
        "{name}: no add-arm chain while the box is held: {modes:?}"
    );
    assert_put_down_in_the_goal(name, &s, &mip, &x, &modes);
}
