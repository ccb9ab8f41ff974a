//! Steering the plan (issue 8): user rules of every kind — modes and mode
//! sets, latches, counts (with `when`), swinging legs and the crawl gait —
//! in the scenario file and as `--require` / `--forbid` flags.
//!
//! Each rule kind is shown three ways:
//! - MIP: on the small world of `tests/integration/logic_rules.rs` (one room, wall
//!   anchors w1/w2, a 0.5 kg box at (0.7, 0, 0.15), 1–4 units, Δt = 1 s,
//!   goal only a cost, no objective: a feasibility question), the solved
//!   MIP honours the rule (read with `MipFormulation::step_modes`), and the
//!   same MIP with the rule's violation fixed is infeasible — so the rule is
//!   what holds the solution, not luck;
//! - checker: the committed throwing plan (and a hand-made quadruped plan)
//!   passes the rules it honours and fails, naming the rule, those it breaks;
//! - end to end: one short `limms plan throwing` with flags whose plan.json
//!   records the rules and passes `limms check`, and `limms compare`.
//!
//! Validation errors (unknown names, ranges, contradictions, knot 0, flag
//! syntax) name the field or flag, the value and the valid values.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use limms::check::check_plan;
use limms::compare::{compare, split_words, Variant, VariantStatus};
use limms::formulation::mip::{MipFormulation, MipVars};
use limms::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use limms::model::{End, World};
use limms::output::plan::{Connection, Plan};
use limms::planner::PlanSettings;
use limms::scenario::{builtin, Scenario, UserRule};
use limms::solve::highs::Highs;
use limms::solve::{MipBackend, MipSettings, MipStatus, Var};
use limms::Error;

const FIXTURE_PLAN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/throwing.plan.json"
);

/// The logic-rules world (tests/fixtures/scenario-logic.toml: one room,
/// wall anchors w1, w2, a 0.5 kg box) with `horizon` knots, `units` units,
/// continuity 1 and `rules` (TOML appended at the end of the file).
fn world_text(horizon: usize, units: usize, rules: &str) -> String {
    let text = include_str!("../fixtures/scenario-logic.toml")
        .replace("horizon = 3", &format!("horizon = {horizon}"))
        .replace("continuity = 2", "continuity = 1")
        .replace("count = 2", &format!("count = {units}"));
    format!("{text}\n{rules}\n")
}

fn world(horizon: usize, units: usize, rules: &str) -> Scenario {
    Scenario::from_toml(&world_text(horizon, units, rules), "steering.toml")
        .unwrap_or_else(|e| panic!("fixture is valid: {e}"))
}

fn error_of(horizon: usize, units: usize, rules: &str) -> String {
    match Scenario::from_toml(&world_text(horizon, units, rules), "steering.toml") {
        Ok(_) => panic!("expected an error for {rules}"),
        Err(e) => e.to_string(),
    }
}

type Fixes = Vec<(Var, f64)>;

/// Solves the scenario's MIP (objective dropped) with `fixes`; the point, or
/// `None` when HiGHS proves it infeasible.
fn solve(s: &Scenario, fixes: &dyn Fn(&MipVars) -> Fixes) -> Option<(MipFormulation, Vec<f64>)> {
    let world = World::new(s);
    let mut mip = MipFormulation::new(s, &world);
    for (v, val) in fixes(&mip.vars) {
        mip.model.fix(v, val);
    }
    for c in &mut mip.model.columns {
        c.objective = 0.0;
    }
    let settings = MipSettings {
        time_limit: 60.0,
        relative_gap: 1e-2,
        threads: 1,
        solution_limit: None,
        node_limit: None,
        log: false,
    };
    let sol = Highs.solve(&mip.model, None, &settings);
    match sol.values {
        Some(x) => {
            assert!(mip.model.max_violation(&x) < 1e-5, "the point is feasible");
            Some((mip, x))
        }
        None => {
            assert_eq!(sol.status, MipStatus::Infeasible, "proved, not timed out");
            None
        }
    }
}

fn none(_: &MipVars) -> Fixes {
    Vec::new()
}

fn um(v: &MipVars, l: usize, t: usize, m: UnitMode) -> Var {
    v.unit_mode[l][t][m.index()]
}

fn bm(v: &MipVars, t: usize, m: BoxMode) -> Var {
    v.box_mode[0][t][m.index()]
}

// ---------------------------------------------------------------- MIP

#[test]
fn mode_sets_are_honoured_by_the_mip() {
    let s = world(
        3,
        1,
        "[[require]]\nunit = 0\nmodes = [\"arm\", \"add_arm\"]\nsteps = [1, 2]\n\n[[forbid]]\nbox = \"box\"\nmodes = [\"stable\", \"free\"]\nsteps = [2, 2]\n",
    );
    let (mip, x) = solve(&s, &none).expect("feasible");
    for t in 1..3 {
        let m = mip.step_modes(&x, t);
        assert!(
            matches!(m.unit_modes[0], UnitMode::Arm | UnitMode::AddArm),
            "knot {t}: {:?}",
            m.unit_modes
        );
    }
    assert_eq!(mip.step_modes(&x, 2).box_modes[0], BoxMode::Manipulated);
    // The violations are infeasible.
    assert!(solve(&s, &|v| vec![(um(v, 0, 1, UnitMode::Free), 1.0)]).is_none());
    assert!(solve(&s, &|v| vec![(bm(v, 2, BoxMode::Stable), 1.0)]).is_none());
    // Twin: without the rules both are feasible.
    let free = world(3, 1, "");
    assert!(solve(&free, &|v| vec![
        (um(v, 0, 1, UnitMode::Free), 1.0),
        (bm(v, 2, BoxMode::Stable), 1.0)
    ])
    .is_some());
}

/// Unit 1's tip holds the box's −x face as an arm at knot 2.
fn tip_arm_on_minus_x(v: &MipVars) -> Fixes {
    v.box_anchor[2]
        .iter()
        .filter(|c| c.unit == 1 && c.face == 1 && c.kind == ContactKind::Arm && c.end == End::Tip)
        .map(|c| (c.var, 1.0))
        .collect()
}

#[test]
fn latch_rules_are_honoured_by_the_mip() {
    // Unit 0's base on w2 at knot 1 (flag), no unit on the −x face (file).
    let mut s = world(3, 2, "[[forbid]]\nto = { box = \"box\", face = 1 }\n");
    s.add_flag_rules(
        &["unit0.base~anchor:w2@1".into(), "box=manipulated@2".into()],
        &[],
    )
    .unwrap();
    let (mip, x) = solve(&s, &none).expect("feasible");
    let m1 = mip.step_modes(&x, 1);
    assert!(m1.wall.contains(&(0, End::Base, 1)), "{:?}", m1.wall);
    let m2 = mip.step_modes(&x, 2);
    assert!(!m2.box_anchor.is_empty(), "a manipulated box is held");
    assert!(
        m2.box_anchor.iter().all(|c| c.3 != 1),
        "{:?}",
        m2.box_anchor
    );
    // Violations: unit 0's base on no wall anchor at knot 1; an arm on the
    // −x face (within reach of w1, see tests/integration/logic_rules.rs).
    assert!(solve(&s, &|v| {
        v.wall[1]
            .iter()
            .filter(|c| c.0 == 0 && c.1 == End::Base)
            .map(|c| (c.3, 0.0))
            .collect()
    })
    .is_none());
    assert!(solve(&s, &tip_arm_on_minus_x).is_none());
    // Twin of the last one without the face rule: feasible.
    let mut free = world(3, 2, "");
    free.add_flag_rules(&["box=manipulated@2".into()], &[])
        .unwrap();
    assert!(solve(&free, &tip_arm_on_minus_x).is_some());
}

#[test]
fn conditional_counts_are_honoured_by_the_mip() {
    // Whenever the box is manipulated, both units are arms.
    let s = world(
        3,
        2,
        "[[require]]\ncount = \"arm\"\nat_least = 2\nwhen = { box = \"box\", mode = \"manipulated\" }\n",
    );
    let (mip, x) = solve(&s, &|v| vec![(bm(v, 1, BoxMode::Manipulated), 1.0)]).expect("feasible");
    assert_eq!(
        mip.step_modes(&x, 1).unit_modes,
        vec![UnitMode::Arm, UnitMode::Arm]
    );
    // Manipulated with one unit free: infeasible; with the box stable the
    // condition is off and a free unit is fine.
    assert!(solve(&s, &|v| vec![
        (bm(v, 1, BoxMode::Manipulated), 1.0),
        (um(v, 1, 1, UnitMode::Free), 1.0)
    ])
    .is_none());
    assert!(solve(&s, &|v| vec![
        (bm(v, 1, BoxMode::Stable), 1.0),
        (um(v, 1, 1, UnitMode::Free), 1.0)
    ])
    .is_some());
    // At most one arm at knots 1–2 (a flag): two arms are infeasible.
    let mut one = world(3, 2, "");
    one.add_flag_rules(&["count(arm)<=1@1..2".into()], &[])
        .unwrap();
    let (mip, x) = solve(&one, &none).expect("feasible");
    for t in 1..3 {
        let arms = mip
            .step_modes(&x, t)
            .unit_modes
            .iter()
            .filter(|&&m| m == UnitMode::Arm)
            .count();
        assert!(arms <= 1, "knot {t}");
    }
    assert!(solve(&one, &|v| vec![
        (um(v, 0, 2, UnitMode::Arm), 1.0),
        (um(v, 1, 2, UnitMode::Arm), 1.0)
    ])
    .is_none());
}

/// The four units as legs of the box at knots 1..: unit l on face l.
fn quadruped(v: &MipVars, from: usize) -> Fixes {
    let mut f = Vec::new();
    for t in from..v.box_mode[0].len() {
        f.push((bm(v, t, BoxMode::QuadrupedBody), 1.0));
        for c in &v.box_anchor[t] {
            if c.kind == ContactKind::Leg && c.end == End::Tip && c.face == c.unit {
                f.push((c.var, 1.0));
            }
        }
    }
    f
}

/// Unit l's foot (its base) leaves the floor at knot t: it swings.
fn lift(v: &MipVars, l: usize, t: usize) -> Fixes {
    vec![
        (v.ground_contact[l][t][0], 0.0),
        (v.ground_contact[l][t][1], 0.0),
    ]
}

#[test]
fn swinging_counts_are_honoured_by_the_mip() {
    // Whenever the box is a quadruped body, at most one leg swings (at least
    // 3 stand).
    let s = world(
        2,
        4,
        "[[require]]\ncount = \"swinging\"\nat_most = 1\nwhen = { box = \"box\", mode = \"quadruped_body\" }\n",
    );
    let one = |v: &MipVars| [quadruped(v, 1), lift(v, 0, 1)].concat();
    let (mip, x) = solve(&s, &one).expect("one swinging leg is fine");
    let m = mip.step_modes(&x, 1);
    let standing = (1..4)
        .filter(|&l| m.ground_contact[l].iter().any(|&g| g))
        .count();
    assert_eq!(standing, 3, "{:?}", m.ground_contact);
    let two = |v: &MipVars| [quadruped(v, 1), lift(v, 0, 1), lift(v, 2, 1)].concat();
    assert!(solve(&s, &two).is_none());
    // Twin without the rule: two swinging legs are feasible.
    assert!(solve(&world(2, 4, ""), &two).is_some());
}

#[test]
fn the_crawl_gait_is_honoured_by_the_mip() {
    let s = world(4, 4, "[[require]]\ngait = [0, 1, 2, 3]\n");
    // Unit 0 swings at knot 2, unit 1 at knot 3: in order.
    let in_order = |v: &MipVars| [quadruped(v, 1), lift(v, 0, 2), lift(v, 1, 3)].concat();
    let (mip, x) = solve(&s, &in_order).expect("in order is feasible");
    // Nobody else swung: at knot 2 units 1–3 stand, at knot 3 units 0, 2, 3.
    for (t, swinging) in [(2, 0), (3, 1)] {
        let m = mip.step_modes(&x, t);
        for l in (0..4).filter(|&l| l != swinging) {
            assert!(
                m.ground_contact[l].iter().any(|&g| g),
                "knot {t}, unit {l} stands"
            );
        }
    }
    // Unit 2 after unit 0 skips unit 1; two legs at once; unit 0 twice.
    let skip = |v: &MipVars| [quadruped(v, 1), lift(v, 0, 2), lift(v, 2, 3)].concat();
    let together = |v: &MipVars| [quadruped(v, 1), lift(v, 1, 2), lift(v, 2, 2)].concat();
    let again = |v: &MipVars| {
        let mut f = [quadruped(v, 1), lift(v, 0, 1), lift(v, 0, 3)].concat();
        f.extend(v.ground_contact[0][2].iter().map(|&g| (g, 1.0)).take(1));
        f
    };
    assert!(solve(&s, &skip).is_none());
    assert!(solve(&s, &together).is_none());
    assert!(solve(&s, &again).is_none());
    // Twin without the rule: skipping is feasible.
    assert!(solve(&world(4, 4, ""), &skip).is_some());
}

// ---------------------------------------------------------------- checker

fn fixture() -> Plan {
    limms::output::read_plan(Path::new(FIXTURE_PLAN)).expect("the fixture plan reads")
}

fn flag(s: &Scenario, text: &str, label: &str) -> UserRule {
    UserRule::from_flag(s, text, label).unwrap()
}

/// The `logic` family's verdict on `p`: (passed, worst).
fn logic(p: &Plan) -> (bool, String) {
    let r = check_plan(p, 1e-6);
    let f = r.families.iter().find(|f| f.family == "logic").unwrap();
    (f.passed, f.worst.clone())
}

#[test]
fn the_checker_verifies_each_rule_kind_on_the_throwing_plan() {
    // The fixture: unit 0 is an arm at knots 2–9 and 13 (free at 0–1 and
    // 10–12), holding the box's −x face (1) with its base at 2–4, its tip
    // on w1 at 2–6, its base on w1 at 7–9 and 13.
    let base = fixture();
    assert!(logic(&base).0);
    let cases: [(&str, bool, bool); 12] = [
        ("unit0=free,arm", true, true),
        ("unit0=arm@2..9", true, true),
        ("unit0=arm@2..10", true, false),
        ("unit0.tip~anchor:w1@2..6", true, true),
        ("unit0.base~anchor:w1@7..9", true, true),
        ("unit0.base~anchor:w1@2..6", true, false),
        ("any~box.1@2..4", true, true),
        ("any~box.1@2..5", true, false),
        ("any~box.1", false, false),
        ("any~box.0", false, true),
        ("count(arm)<=1", true, true),
        ("count(arm)>=1@2..10", true, false),
    ];
    for (text, require, honoured) in cases {
        let mut p = base.clone();
        let label = if require {
            "--require #1"
        } else {
            "--forbid #1"
        };
        let rule = flag(&p.scenario, text, label);
        if require {
            p.scenario.require.push(rule);
        } else {
            p.scenario.forbid.push(rule);
        }
        let (passed, worst) = logic(&p);
        assert_eq!(passed, honoured, "{label} `{text}`: {worst}");
        if !honoured {
            assert!(worst.contains(label), "{worst}");
        }
    }
    // A failure names the knot and what was found.
    let mut p = base.clone();
    p.scenario.require.push(flag(
        &p.scenario,
        "unit0.base~anchor:w1@2..6",
        "--require #1",
    ));
    let (_, worst) = logic(&p);
    assert!(
        worst.starts_with(
            "knot 2: --require #1 (require unit 0 (base end) is latched to anchor `w1`"
        ),
        "{worst}"
    );
    assert!(
        worst
            .contains("no matching connection; unit 0 has base end → box 0 face -x (arm), tip end → wall anchor 0"),
        "{worst}"
    );
}

/// The throwing plan turned into four legs of the box from knot 1 on: unit
/// l's tip on face l, its base standing on the floor. Only the logic
/// family is meant to pass.
fn quadruped_plan() -> Plan {
    let mut p = fixture();
    p.scenario.units.count = 4;
    for (t, st) in p.steps.iter_mut().enumerate() {
        let template = st.units[0].clone();
        st.units = (0..4)
            .map(|l| {
                let mut u = template.clone();
                u.connections.clear();
                u.ground_contact = vec![EndName::Base];
                if t == 0 {
                    u.mode = UnitMode::Free;
                } else {
                    u.mode = UnitMode::Leg;
                    u.connections.push(Connection {
                        end: EndName::Tip,
                        to: Target::BoxAnchor {
                            box_index: 0,
                            face: l,
                            contact: ContactKind::Leg,
                        },
                    });
                }
                u
            })
            .collect();
        st.boxes[0].mode = if t == 0 {
            BoxMode::Stable
        } else {
            BoxMode::QuadrupedBody
        };
    }
    p
}

fn swing(p: &mut Plan, l: usize, knots: std::ops::RangeInclusive<usize>) {
    for t in knots {
        p.steps[t].units[l].ground_contact.clear();
    }
}

#[test]
fn the_checker_verifies_swinging_and_the_gait() {
    let base = quadruped_plan();
    assert!(logic(&base).0, "{}", logic(&base).1);
    let with = |p: &Plan, text: &str| {
        let mut p = p.clone();
        p.scenario
            .require
            .push(flag(&p.scenario, text, "--require #1"));
        logic(&p)
    };
    // Unit 0 swings at 2–3, unit 1 at 4, unit 2 at 6, unit 3 at 7, unit 0 at 9.
    let mut crawl = base.clone();
    swing(&mut crawl, 0, 2..=3);
    swing(&mut crawl, 1, 4..=4);
    swing(&mut crawl, 2, 6..=6);
    swing(&mut crawl, 3, 7..=7);
    swing(&mut crawl, 0, 9..=9);
    assert!(with(&crawl, "gait(0,1,2,3)").0);
    assert!(with(&crawl, "count(swinging)<=1 when box=quadruped_body").0);
    let (passed, worst) = with(&crawl, "gait(0,2,1,3)");
    assert!(!passed);
    assert!(
        worst.contains("unit 1 swings after unit 0; the order says unit 2 is next"),
        "{worst}"
    );
    // Two at once.
    let mut both = crawl.clone();
    swing(&mut both, 2, 3..=3);
    let (passed, worst) = with(&both, "gait(0,1,2,3)");
    assert!(!passed && worst.contains("swing at once"), "{worst}");
    let (passed, worst) = with(&both, "count(swinging)<=1 when box=quadruped_body");
    assert!(
        !passed && worst.starts_with("knot 3: --require #1"),
        "{worst}"
    );
    // Counts of swinging legs at single knots: none at 5, one at 4.
    assert!(with(&crawl, "count(swinging)<=0@5").0);
    assert!(!with(&crawl, "count(swinging)<=0@4").0);
}

// ---------------------------------------------------------------- validation

#[test]
fn rules_are_validated_with_field_value_and_valid_values() {
    let cases = [
        (
            "[[require]]\nunit = 0\nto = { anchor = \"w9\" }\nsteps = [1, 2]\n",
            "field `require[0].to.anchor` = \"w9\" is invalid: expected the name of an anchor: w1, w2",
        ),
        (
            "[[forbid]]\nto = { box = \"box\", face = 4 }\n",
            "field `forbid[0].to.face` = 4 is invalid: expected a face 0, 1, 2 or 3",
        ),
        (
            "[[require]]\nunit = 1\nmodes = [\"arm\", \"wheel\"]\nsteps = [1, 2]\n",
            "field `require[0].modes[1]` = \"wheel\" is invalid: expected a unit mode: free, arm, add_arm, leg, add_leg or mounted",
        ),
        (
            "[[require]]\ncount = \"leg\"\nat_least = 5\nsteps = [1, 2]\n",
            "field `require[0].at_least` = 5 is invalid: expected a count ≤ units.count = 2",
        ),
        (
            "[[forbid]]\ncount = \"leg\"\nat_most = 1\n",
            "field `forbid[0].count` = in [[forbid]] is invalid",
        ),
        (
            "[[require]]\ngait = [0, 0]\n",
            "field `require[0].gait[1]` = 0 is invalid: expected a unit not listed before",
        ),
        (
            "[[require]]\nunit = 0\nmode = \"arm\"\nwhen = { box = \"crate\", mode = \"free\" }\n",
            "field `require[0].when.box` = \"crate\" is invalid: expected the name of a box: box",
        ),
        (
            "[[require]]\nunit = 0\nmode = \"arm\"\nto = { anchor = \"w1\" }\n",
            "expected exactly one of `mode` or `modes` (a mode rule), `to` (a latch rule)",
        ),
        (
            "[[require]]\nunit = 0\nto = { unit = 0 }\nsteps = [1, 2]\n",
            "field `require[0].to.unit` = 0 is invalid: expected a unit other than `unit` = 0",
        ),
        (
            "[[require]]\nunit = 0\nend = \"middle\"\nto = { anchor = \"w1\" }\n",
            "unknown variant `middle`, expected one of `base`, `tip`, `any`",
        ),
    ];
    for (rules, expected) in cases {
        let e = error_of(3, 2, rules);
        assert!(e.starts_with("steering.toml:"), "{e}");
        assert!(e.contains(expected), "{rules}\n→ {e}");
    }
    // The position is the rule's field in the file.
    let text = world_text(3, 2, "[[forbid]]\nto = { box = \"box\", face = 4 }\n");
    let line = text.lines().position(|l| l.contains("face = 4")).unwrap() + 1;
    let e = error_of(3, 2, "[[forbid]]\nto = { box = \"box\", face = 4 }\n");
    assert!(e.starts_with(&format!("steering.toml:{line}:")), "{e}");
}

#[test]
fn contradictions_and_the_start_state_are_reported() {
    // A required mode that a later rule forbids at common knots.
    let e = error_of(
        6,
        1,
        "[[require]]\nbox = \"box\"\nmodes = [\"manipulated\", \"free\"]\nsteps = [3, 5]\n\n[[forbid]]\nbox = \"box\"\nmodes = [\"manipulated\", \"free\"]\nsteps = [1, 3]\n",
    );
    assert!(
        e.contains("field `forbid[0]` = \"box `box` in none of manipulated, free at knots 1..3\" is invalid: expected a rule compatible with require[0] (\"box `box` in one of manipulated, free at knots 3..5\"): at knots 3..3 no mode is left for box 0"),
        "{e}"
    );
    // Disjoint ranges do not contradict.
    world(
        6,
        1,
        "[[require]]\nbox = \"box\"\nmode = \"manipulated\"\nsteps = [3, 5]\n\n[[forbid]]\nbox = \"box\"\nmode = \"manipulated\"\nsteps = [1, 2]\n",
    );
    // A required latch that a forbid covers.
    let e = error_of(
        3,
        1,
        "[[require]]\nunit = 0\nend = \"base\"\nto = { anchor = \"w1\" }\nsteps = [1, 2]\n\n[[forbid]]\nto = { anchor = \"w1\" }\n",
    );
    assert!(
        e.contains("every connection the require rule accepts is forbidden"),
        "{e}"
    );
    // Knot 0 is the start state.
    let e = error_of(
        3,
        1,
        "[[require]]\nunit = 0\nmode = \"arm\"\nsteps = [0, 2]\n",
    );
    assert!(
        e.contains("field `require[0].steps` = [0, 2] (unit 0 in arm at knots 0..2) is invalid: expected a range starting at knot ≥ 1"),
        "{e}"
    );
    // A flag that contradicts the file names both.
    let mut s = builtin_scenario("heavy-box-forced-arms");
    let e = s
        .add_flag_rules(&["box=quadruped_body@3..5".into()], &[])
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("command line: field `--require #1` = \"box `box` in quadruped_body at knots 3..5\" is invalid: expected a rule compatible with forbid[0]"),
        "{e}"
    );
}

fn builtin_scenario(name: &str) -> Scenario {
    let b = builtin(name).unwrap();
    Scenario::from_toml(b.toml, b.name).unwrap()
}

#[test]
fn flags_follow_the_grammar_and_name_themselves_in_errors() {
    let s = world(5, 2, "");
    let rule = |t: &str| UserRule::from_flag(&s, t, "--require #1").unwrap();
    let r = rule("unit0=arm@1..4");
    assert_eq!(
        (r.unit, r.mode.as_deref(), r.steps),
        (Some(0), Some("arm"), Some([1, 4]))
    );
    let r = rule("box-mode=manipulated,free@2..");
    assert_eq!(r.box_name.as_deref(), Some("box"));
    assert_eq!(
        r.modes,
        Some(vec!["manipulated".to_string(), "free".to_string()])
    );
    assert_eq!(r.steps, Some([2, 4]));
    let r = rule("any.tip~box.+y@..3");
    assert_eq!((r.unit, r.steps), (None, Some([0, 3])));
    let to = r.to.unwrap();
    assert_eq!((to.box_name.as_deref(), to.face), (Some("box"), Some(2)));
    let r = rule("unit1~unit0.tip@2");
    assert_eq!(r.to.unwrap().unit, Some(0));
    let r = rule("count(leg)>=3 when box=quadruped_body");
    assert_eq!(
        (r.count.as_deref(), r.at_least, r.at_most),
        (Some("leg"), Some(3), None)
    );
    assert_eq!(r.when.unwrap().mode, "quadruped_body");
    let r = rule("count(swinging)=0..1");
    assert_eq!((r.at_least, r.at_most), (Some(0), Some(1)));
    assert_eq!(rule("gait(0,1)").gait, Some(vec![0, 1]));
    assert_eq!(rule("unit0=arm").flag.as_deref(), Some("--require #1"));
    // Syntax errors name the flag, the text, the character and the grammar.
    let e = UserRule::from_flag(&s, "unit0=arm@1..x", "--require #2")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("command line: field `--require #2` = `unit0=arm@1..x` is invalid: expected a rule: `x` is not a knot index at character 14; grammar: RULE [@STEPS]"),
        "{e}"
    );
    let e = UserRule::from_flag(&s, "robot=arm", "--forbid #1")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`robot` is not unitN, box or box:NAME at character 1"),
        "{e}"
    );
    // Semantic errors name the flag and its field.
    let mut t = s.clone();
    let e = t
        .add_flag_rules(&[], &["unit7=arm".into()])
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "command line: field `--forbid #1 (unit)` = 7 is invalid: expected a unit index below units.count = 2"
    );
    // Variants split like a shell.
    assert_eq!(
        split_words("--require 'count(leg)>=3 when box=quadruped_body' --forbid=x").unwrap(),
        vec![
            "--require",
            "count(leg)>=3 when box=quadruped_body",
            "--forbid=x"
        ]
    );
    let v = Variant::parse("--forbid box-mode=quadruped_body --require=unit0=arm@1", 1).unwrap();
    assert_eq!((v.forbid.len(), v.require.len()), (1, 1));
    let e = Variant::parse("--iterations 3", 2).unwrap_err().to_string();
    assert!(e.contains("field `--variant #2` = `--iterations 3`"), "{e}");
}

// ---------------------------------------------------------------- end to end

/// The heavy box with quadruped mode forbidden by a flag: the pre-check
/// names the flag, and `compare` reports it infeasible without planning;
/// a bad variant fails before anything is planned.
#[test]
fn compare_reports_an_infeasible_variant_by_its_flag() {
    let s = builtin_scenario("heavy-box");
    let stop = AtomicBool::new(false);
    let v = [Variant::parse("--forbid box-mode=quadruped_body", 1).unwrap()];
    let c = compare(&s, &v, &PlanSettings::default(), &stop, &mut |_, _| {}).unwrap();
    let r = &c.variants[0];
    assert_eq!(r.status, VariantStatus::Infeasible);
    let why = r.reason.as_deref().unwrap();
    assert!(
        why.contains("quadruped_body is forbidden (--forbid #1)"),
        "{why}"
    );
    assert!(why.contains("2 × 20 N = 40.0 N"), "{why}");
    let table = c.to_string();
    assert!(
        table.contains("--forbid box-mode=quadruped_body | infeasible |"),
        "{table}"
    );
    assert!(
        table.contains("variant 1: infeasible (load vs f_max)"),
        "{table}"
    );
    let bad = [
        Variant::parse("", 1).unwrap(),
        Variant::parse("--require unit9=arm@1", 2).unwrap(),
    ];
    let e = compare(&s, &bad, &PlanSettings::default(), &stop, &mut |_, _| {}).unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }), "{e}");
}

fn run_limms(args: &[&str]) -> (Option<i32>, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_limms"))
        .args(args)
        .output()
        .expect("limms runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// One short plan of `hardware-lift` with rule flags: the plan records them
/// (with their flags) in plan.json, honours them, and `limms check` (also
/// against the scenario file, which lacks the flags) verifies them in its
/// `logic` family. Two ADMM iterations keep the test short; whether the
/// other families pass after so few depends on ADMM convergence, which is
/// not robust yet (README, Status), so the exit code may be 0 or 1 (the
/// checker's verdict), never an error. (On `throwing` with these flags the
/// first MIP under the box physics finds no solution in its 120 s.)
#[test]
fn plan_with_flags_records_and_honours_them() {
    let dir = std::env::temp_dir().join(format!("limms-steering-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.display().to_string();
    let (code, stdout, stderr) = run_limms(&[
        "plan",
        "hardware-lift",
        "--out",
        &out,
        "--iterations",
        "2",
        "--quiet",
        "--forbid",
        "any~box.0",
        "--require",
        "count(arm)<=1",
        "--require",
        "unit0=free,arm,mounted",
    ]);
    assert!(matches!(code, Some(0 | 1)), "{stdout}\n{stderr}");
    let plan_path = dir.join("plan.json");
    let p = limms::output::read_plan(&plan_path).unwrap();
    let flags: Vec<&str> = p
        .scenario
        .require
        .iter()
        .chain(&p.scenario.forbid)
        .filter_map(|r| r.flag.as_deref())
        .collect();
    assert_eq!(flags, vec!["--require #1", "--require #2", "--forbid #1"]);
    // Honoured, read directly off the plan.
    for st in &p.steps {
        assert!(st.units[0]
            .connections
            .iter()
            .all(|c| !matches!(c.to, Target::BoxAnchor { face: 0, .. })));
    }
    let plan_text = plan_path.display().to_string();
    let (code2, stdout, stderr) = run_limms(&["check", &plan_text, "--scenario", "hardware-lift"]);
    assert_eq!(code2, code, "{stdout}\n{stderr}");
    assert!(!stderr.contains("differs"), "{stderr}");
    assert!(stdout.contains("logic        ok"), "{stdout}");
    // The same plan with the flag turned around fails the check.
    let mut q = p.clone();
    let uses = q
        .steps
        .iter()
        .flat_map(|s| &s.units[0].connections)
        .find_map(|c| match c.to {
            Target::BoxAnchor { face, .. } => Some(face),
            _ => None,
        });
    let face = uses.expect("the box is held");
    q.scenario
        .forbid
        .push(UserRule::from_flag(&q.scenario, &format!("any~box.{face}"), "--forbid #2").unwrap());
    let (passed, worst) = logic(&q);
    assert!(!passed && worst.contains("--forbid #2"), "{worst}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Two rules that cannot hold together (both units' bases on anchor w1 at
/// knot 1; an anchor holds one end) pass validation and the pre-checks;
/// the MIP is infeasible, and the error names exactly those two flags.
#[test]
fn conflicting_requirements_are_named_when_the_mip_is_infeasible() {
    let mut s = world(
        3,
        2,
        "[[require]]\nunit = 0\nmode = \"arm\"\nsteps = [2, 2]\n",
    );
    s.add_flag_rules(
        &["unit0.base~anchor:w1@1", "unit1.base~anchor:w1@1"].map(String::from),
        &[],
    )
    .unwrap();
    let stop = AtomicBool::new(false);
    match limms::planner::plan(&s, &PlanSettings::default(), &stop, &mut |_| {}) {
        Err(Error::Infeasible(why)) => {
            assert_eq!(why.family, "user rules", "{why}");
            assert!(
                why.detail.starts_with("--require #1 (unit 0 (base end) is latched to anchor `w1` at knots 1..1) and --require #2 (unit 1 (base end) is latched to anchor `w1` at knots 1..1) cannot hold together"),
                "{why}"
            );
            assert!(!why.detail.contains("require[0]"), "{why}");
        }
        Err(e) => panic!("expected infeasible, got {e}"),
        Ok(_) => panic!("expected infeasible, got a plan"),
    }
}
