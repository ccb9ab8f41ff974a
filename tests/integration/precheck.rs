//! Physics pre-checks: each certainly-infeasible scenario is paired with a
//! twin that differs only in the blocking number and passes, so a check can
//! neither pass by never firing nor fire on a feasible scenario.

use limms::precheck::precheck;
use limms::scenario::{builtin, Scenario};
use limms::Error;

/// One 0.3 m, 0.5 kg box on a floor x ∈ [0, 3], y ∈ [−1, 1], z ∈ [0, 1000],
/// with an air corridor x ∈ [0, 100], z ∈ [2, 3], a wall anchor at the
/// back of the floor; T = 3 knots of 1 s (2 s in
/// all), one unit (chain 0.986 m), f_max 20 N.
fn scenario(goal: &str, extra: &str) -> Scenario {
    let text = format!(
        r#"
name = "precheck-fixture"
horizon = 3
dt = 1.0

[[regions]]
name = "floor"
kind = "ground"
min = [0.0, -1.0, 0.0]
max = [3.0, 1.0, 1000.0]

[[regions]]
name = "corridor"
kind = "air"
min = [0.0, -1.0, 2.0]
max = [100.0, 1.0, 3.0]

# A wall anchor at the back of the floor, so one arm can lift the box
# (without one no box can rise at all: the `rise` pre-check).
[[anchors]]
name = "w1"
position = [0.0, 0.0, 0.5]
normal = [1.0, 0.0, 0.0]
surface = "wall"

{extra}

[[boxes]]
name = "box"
mass = 0.5
start = [1.0, 0.0, 0.15]

[boxes.goal]
{goal}

[units]
count = 1
start_region = {{ min = [0.0, -1.0, 0.0], max = [1.0, -0.5, 0.5] }}
"#
    );
    Scenario::from_toml(&text, "precheck-fixture").expect("fixture scenario is valid")
}

fn infeasible(s: &Scenario) -> (String, String) {
    match precheck(s) {
        Err(Error::Infeasible(i)) => (i.family, i.detail),
        other => panic!("expected infeasible, got {other:?}"),
    }
}

/// Reach from the wall anchor (x = 0; one unit makes no quadruped, so only
/// an arm chain from an anchor can hold the box): 0.986 m chain + 0.520 m
/// box diagonal = 1.506 m held; a flight adds a·T²/4 = (20 N / 0.5 kg) ·
/// 2² / 4 = 40 m (its landing bound, 4·μ·H = 4 × 0.6 × 999.7 m, is larger).
#[test]
fn goal_beyond_every_support_and_throw_is_infeasible() {
    let far = scenario("min = [80.0, -0.3, 2.2]\nmax = [80.6, 0.3, 2.8]", "");
    let (family, detail) = infeasible(&far);
    assert_eq!(family, "goal reach");
    assert!(detail.contains("80.000 m sideways"), "{detail}");
    assert!(detail.contains("anchor `w1`"), "{detail}");
    assert!(detail.contains("reach 1.506 m"), "{detail}");
    assert!(detail.contains("40.000 m sideways"), "{detail}");
    // Twin: 37 m beyond the floor's edge is within a throw.
    let near = scenario("min = [40.0, -0.3, 2.2]\nmax = [40.6, 0.3, 2.8]", "");
    assert!(precheck(&near).is_ok());
}

/// Height: held 1.506 m plus a throw's climb: launched at ≤ (40 − 9.81) m/s²
/// · 2 s = 60.380 m/s, v²/2g = 185.818 m.
#[test]
fn goal_too_high_above_the_floor_is_infeasible() {
    let high = scenario("min = [1.0, -0.3, 400.0]\nmax = [1.6, 0.3, 400.6]", "");
    let (family, detail) = infeasible(&high);
    assert_eq!(family, "goal reach");
    assert!(detail.contains("399.500 m above"), "{detail}");
    assert!(detail.contains("185.818 m up"), "{detail}");
    // Twin: 150 m above the floor is within held reach plus a throw's climb.
    let reachable = scenario("min = [1.0, -0.3, 150.0]\nmax = [1.6, 0.3, 150.6]", "");
    assert!(precheck(&reachable).is_ok());
}

#[test]
fn an_anchor_near_the_goal_is_a_support() {
    // The same high goal with a wall anchor at 400 m on the wall x = 0.
    let anchor = "[[anchors]]\nname = \"w\"\nposition = [0.0, 0.0, 400.0]\nnormal = [1.0, 0.0, 0.0]\nsurface = \"wall\"";
    let s = scenario("min = [1.0, -0.3, 400.0]\nmax = [1.6, 0.3, 400.6]", anchor);
    assert!(precheck(&s).is_ok());
}

/// An icy shelf: throwing with μ = 0.02. A thrown box keeps its sideways
/// speed in flight and lands in the friction cone only with sideways speed
/// ≤ μ·(down speed); with H = 2.2 m of vertical room for the box centre it
/// flies at most 4·μ·H = 0.176 m sideways, short of the 2.0 − 1.506 m the
/// goal lies beyond the arm's reach: no physically valid landing exists.
/// The twin is the built-in throwing (μ = 0.6: 5.28 m).
#[test]
fn a_throw_onto_an_icy_shelf_cannot_land_and_is_infeasible() {
    let b = builtin("throwing").unwrap();
    let icy = b.toml.replace("friction = 0.6", "friction = 0.02");
    assert_ne!(icy, b.toml);
    let s = Scenario::from_toml(&icy, "icy-shelf").unwrap();
    let (family, detail) = infeasible(&s);
    assert_eq!(family, "goal reach");
    for part in [
        "2.000 m sideways",
        "anchor `w1`",
        "reach 1.506 m",
        "a throw adds at most 0.176 m sideways",
        "4·μ·H = 0.176 m, μ = 0.02, H = 2.200 m",
    ] {
        assert!(detail.contains(part), "{part}: {detail}");
    }
    // `limms plan` reports it with exit 3.
    let dir = crate::common::temp_dir("icy-shelf");
    let path = dir.join("icy.toml");
    std::fs::write(&path, &icy).unwrap();
    let (code, _, err) = crate::common::limms(&[
        "plan",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 3, "{err}");
    assert!(
        err.contains("infeasible (goal reach)") && err.contains("4·μ·H"),
        "{err}"
    );
}

#[test]
fn the_throwing_goal_beyond_arm_reach_passes() {
    let b = builtin("throwing").unwrap();
    let s = Scenario::from_toml(b.toml, b.name).unwrap();
    assert!(precheck(&s).is_ok());
}

/// The goal x ∈ [2.75, 3.15] overlaps the floor (x ≤ 3) by 0.25 m < 0.3 m.
#[test]
fn goal_overlapping_the_regions_too_little_is_infeasible() {
    let (family, detail) = infeasible(&scenario(
        "min = [2.75, -0.3, 0.0]\nmax = [3.15, 0.3, 1.0]",
        "",
    ));
    assert_eq!(family, "goal region vs box size");
    assert!(detail.contains("0.250 × 0.600 × 1.000 m"), "{detail}");
    // Twin: an overlap of 0.35 m leaves room for the box.
    let s = scenario("min = [2.65, -0.3, 0.0]\nmax = [3.05, 0.3, 1.0]", "");
    assert!(precheck(&s).is_ok());
}

#[test]
fn stable_goal_above_every_floor_is_infeasible() {
    let goal = "min = [1.0, -0.3, 0.5]\nmax = [1.6, 0.3, 1.1]";
    let (family, detail) = infeasible(&scenario(&format!("{goal}\nmode = \"stable\""), ""));
    assert_eq!(family, "goal region vs box size");
    assert!(detail.contains("resting on a ground floor"), "{detail}");
    assert!(detail.contains("z ∈ [0.000, 0.300]"), "{detail}");
    // Twin: the same goal with any final mode (the box may be held there).
    assert!(precheck(&scenario(&format!("{goal}\nmode = \"any\""), "")).is_ok());
    // Twin: a goal reaching down to the floor.
    let low = "min = [1.0, -0.3, 0.0]\nmax = [1.6, 0.3, 1.1]\nmode = \"stable\"";
    assert!(precheck(&scenario(low, "")).is_ok());
}

#[test]
fn an_unrequired_goal_is_never_infeasible() {
    let s = scenario(
        "min = [80.0, -0.3, 2.2]\nmax = [80.6, 0.3, 2.8]\nrequired = false",
        "",
    );
    assert!(precheck(&s).is_ok());
}

/// The paper's forced-manipulation case: lifting 68.7 N onto the step with
/// quadruped mode forbidden leaves 2 arms (2 wall anchors) × 20 N = 40 N.
#[test]
fn heavy_box_with_quadruped_forbidden_cannot_rise() {
    let b = builtin("heavy-box-forced-arms").unwrap();
    let s = Scenario::from_toml(b.toml, b.name).unwrap();
    let (family, detail) = infeasible(&s);
    assert_eq!(family, "load vs f_max");
    assert!(detail.contains("weight 68.7 N"), "{detail}");
    assert!(detail.contains("2 × 20 N = 40.0 N"), "{detail}");
    assert!(
        detail.contains("quadruped_body is forbidden (forbid[0])"),
        "{detail}"
    );
    // Twin: the same scene with quadruped mode allowed (4 legs × 20 N = 80 N).
    let b = builtin("heavy-box").unwrap();
    assert!(precheck(&Scenario::from_toml(b.toml, b.name).unwrap()).is_ok());
}

/// A box that must rise needs an anchor for an arm or four units for legs.
#[test]
fn a_box_cannot_rise_without_anchors_or_four_units() {
    let b = builtin("light-box").unwrap();
    let mut s = Scenario::from_toml(b.toml, b.name).unwrap();
    s.anchors.clear();
    s.units.count = 3;
    let (family, detail) = infeasible(&s);
    assert_eq!(family, "load vs f_max");
    assert!(
        detail.contains("a quadruped needs 4 units, the scenario has 3"),
        "{detail}"
    );
    // Twin: a fourth unit makes legs possible.
    s.units.count = 4;
    assert!(precheck(&s).is_ok());
}

/// The smallest team the pre-checks allow seeds the first MIP.
#[test]
fn smallest_team_counts_the_units_a_lift_needs() {
    let team = |name: &str| limms::precheck::smallest_team(&Scenario::load(name).unwrap());
    assert_eq!(team("light-box"), 1);
    assert_eq!(team("heavy-box"), 4);
}

/// The first-solution search starts with the team a first lift needs: in
/// wide-truck one unit cannot reach the box from a wall (1.13 m > 0.986 m)
/// and one chain cannot balance it through its latch (0.15 m × 4.9 N >
/// 0.5 N·m), so two chains of two; in light-box one unit reaches, but the
/// same moment needs two arms; a quadruped needs four.
#[test]
fn seed_team_counts_the_units_a_first_lift_needs() {
    let team = |name: &str| limms::precheck::seed_team(&Scenario::load(name).unwrap());
    assert_eq!(team("wide-truck"), 4);
    assert_eq!(team("light-box"), 2);
    assert_eq!(team("heavy-box"), 4);
    assert_eq!(team("hardware-lift"), 1);
    // Twin: with a latch that balances 0.74 N·m, one chain (of two) lifts it.
    let mut s = Scenario::load("wide-truck").unwrap();
    s.limits.latch_moment_max = 1.0;
    assert_eq!(limms::precheck::seed_team(&s), 2);
}

/// `limits.box_speed`: the box moves at most v_box·Δt per step, so a goal
/// 1 m from the start needs v_box ≥ 1 m / 2 s = 0.5 m/s.
#[test]
fn goal_beyond_the_box_speed_is_infeasible() {
    let goal = "min = [2.0, -0.3, 0.0]\nmax = [2.6, 0.3, 1.0]";
    let slow = scenario(goal, "[limits]\nbox_speed = 0.4");
    let (family, detail) = infeasible(&slow);
    assert_eq!(family, "box speed");
    assert!(detail.contains("starts 1.000 m from its goal"), "{detail}");
    assert!(detail.contains("at most 0.800 m"), "{detail}");
    assert!(detail.contains("above 0.500 m/s"), "{detail}");
    // Twin: 0.6 m/s covers 1.2 m in the horizon.
    assert!(precheck(&scenario(goal, "[limits]\nbox_speed = 0.6")).is_ok());
}
