//! The paper's 4-unit scenarios at the MIP level: the first MIP solution
//! (relax-and-fix, as `limms plan` finds it) is a point of the full MIP and
//! already shows the behaviour the scenario is about. The end-to-end plans
//! of these scenarios do not yet fit the test suite (see README, "Paper
//! scenarios").

use limms::formulation::mip::MipFormulation;
use limms::formulation::{BoxMode, ContactKind, UnitMode};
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
        time_limit: 300.0,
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

/// Asserts that the first solution of `name` carries the box as a
/// quadruped body (four units in leg mode, four leg latches) at some knot
/// and puts it down, stable, inside its goal at the last knot.
fn assert_carried_on_four_legs_to_the_goal(name: &str) {
    let (s, mip, x) = first_solution(name);
    let modes: Vec<_> = (0..s.horizon).map(|t| mip.step_modes(&x, t)).collect();
    let quadruped: Vec<usize> = (0..s.horizon)
        .filter(|&t| modes[t].box_modes[0] == BoxMode::QuadrupedBody)
        .collect();
    assert!(
        !quadruped.is_empty(),
        "{name}: no quadruped knot: {modes:?}"
    );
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
