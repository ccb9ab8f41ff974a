#![allow(clippy::needless_range_loop)]
//! Logic rules 1–12 of the paper (with DESIGN.md's readings) and the capacity
//! and continuity rules of the MIP, each tested as a pair: a fixture that
//! VIOLATES the rule must be proven infeasible, and the same fixture minus the
//! violation must be feasible — on both MIP backends (HiGHS and CBC), so a
//! test cannot pass because the fixture is infeasible for some other reason.
//!
//! Fixture world (metres; the wall is the plane x = 0, the floor z = 0):
//! - one ground region "room" x ∈ [0, 2.5], y ∈ [−1.5, 1.5], z ∈ [0, 1.5];
//! - wall anchors w1 = (0, 0, 0.3) and w2 = (0, 0.4, 0.3), normal +x;
//! - one 0.5 kg, 0.3 m box resting at (0.7, 0, 0.15): its face anchors are
//!   +x (0.85, 0, 0.15), −x (0.55, 0, 0.15), +y (0.7, 0.15, 0.15),
//!   −y (0.7, −0.15, 0.15);
//! - 1–4 default units (chain 0.986 m; as many as the rule needs: the MIP
//!   grows with the units) starting free in x ∈ [1.2, 2.4], y ∈ [−1.2, 1.2],
//!   z ∈ [0, 0.5] (at most 2.7 m from any anchor or face: one 1 s step at
//!   the 4 m/s point speed, ≥ 3.4 m in the MIP's inner polytope, reaches it);
//! - goal not required (the goal cost only), Δt = 1 s.
//!
//! Reach (the MIP relaxes ‖p_j − p_i‖ to the inner 13-direction polytope,
//! scale > 0.85): from w1 the inner frame p1 = (0.05, 0, 0.3) to the −x face's
//! inner frame (0.5, 0, 0.15) is 0.47 m ≤ 0.85·0.886 = 0.75 m; from w2,
//! p1 = (0.05, 0.4, 0.3) to the +y face's inner frame (0.7, 0.2, 0.15) is
//! 0.68 m. A 0.5 kg box needs m·g = 4.9 N, well inside one arm's 20 N and one
//! latch's 5 N·m (the −x face's moment is 0.15 m · 4.9 N = 0.74 N·m).
//! Rules are tested at knot 1 (knot 0 is the start: units free, box stable);
//! knot 2 is left to the solver, continuity is 1 unless the test is about it
//! (the continuity tests use T = 5, n = 3 and 2 units). The objective is
//! dropped: only feasibility is asked, so a solver stops at its first point.

use limms::formulation::mip::{offers_mounting, MipFormulation, MipVars};
use limms::formulation::{BoxMode, ContactKind, UnitMode};
use limms::model::{End, World};
use limms::scenario::Scenario;
#[cfg(feature = "cbc")]
use limms::solve::cbc::Cbc;
use limms::solve::highs::Highs;
use limms::solve::{MipBackend, MipSettings, MipStatus, Var};

use ContactKind::{Arm, Leg, Mount};
use End::{Base, Tip};

/// The knot at which rules are tested.
const T: usize = 1;
/// Box index.
const B: usize = 0;
/// Wall anchors.
const W1: usize = 0;
const W2: usize = 1;
/// Box faces (+x, −x, +y, −y).
const PX: usize = 0;
const MX: usize = 1;
const PY: usize = 2;
const MY: usize = 3;

type Fixes = Vec<(Var, f64)>;

/// A named assignment builder.
type Case<'a> = (&'a str, &'a dyn Fn(&MipVars) -> Fixes);

fn scenario(horizon: usize, continuity: usize, units: usize) -> Scenario {
    let text = scenario_text(horizon, continuity, units);
    Scenario::from_toml(&text, "logic-fixture").expect("fixture scenario is valid")
}

/// A third wall anchor `high` at (0, −0.8, 1.45): 1.45 m above the floor,
/// beyond the 0.986 m chain, so the MIP offers mounted mode.
const HIGH_ANCHOR: &str = r#"
[[anchors]]
name = "high"
position = [0.0, -0.8, 1.45]
normal = [1.0, 0.0, 0.0]
surface = "wall"
"#;

/// The fixture with [`HIGH_ANCHOR`].
fn mounting_scenario(horizon: usize, continuity: usize, units: usize) -> Scenario {
    let text = scenario_text(horizon, continuity, units) + HIGH_ANCHOR;
    Scenario::from_toml(&text, "logic-fixture").expect("fixture scenario is valid")
}

fn scenario_text(horizon: usize, continuity: usize, units: usize) -> String {
    format!(
        r#"
name = "logic-fixture"
horizon = {horizon}
dt = 1.0

[limits]
continuity = {continuity}

[[regions]]
name = "room"
kind = "ground"
min = [0.0, -1.5, 0.0]
max = [2.5, 1.5, 1.5]

[[anchors]]
name = "w1"
position = [0.0, 0.0, 0.3]
normal = [1.0, 0.0, 0.0]
surface = "wall"

[[anchors]]
name = "w2"
position = [0.0, 0.4, 0.3]
normal = [1.0, 0.0, 0.0]
surface = "wall"

[[boxes]]
name = "box"
size = [0.3, 0.3, 0.3]
mass = 0.5
start = [0.7, 0.0, 0.15]

[boxes.goal]
min = [0.4, -0.3, 0.0]
max = [1.0, 0.3, 0.6]
required = false

[units]
count = {units}
start_region = {{ min = [1.2, -1.2, 0.0], max = [2.4, 1.2, 0.5] }}
"#
    )
}

// ---------------------------------------------------------------- handles

fn bm(v: &MipVars, t: usize, mode: BoxMode) -> Var {
    let i = BoxMode::ALL.iter().position(|&m| m == mode).unwrap();
    v.box_mode[B][t][i]
}

fn um(v: &MipVars, l: usize, t: usize, mode: UnitMode) -> Var {
    let i = UnitMode::ALL.iter().position(|&m| m == mode).unwrap();
    v.unit_mode[l][t][i]
}

fn wall(v: &MipVars, t: usize, l: usize, e: End, w: usize) -> Var {
    v.wall[t]
        .iter()
        .find(|c| c.0 == l && c.1 == e && c.2 == w)
        .expect("wall binary exists")
        .3
}

fn anchor(v: &MipVars, t: usize, l: usize, e: End, face: usize, kind: ContactKind) -> Var {
    v.box_anchor[t]
        .iter()
        .find(|c| c.unit == l && c.end == e && c.box_index == B && c.face == face && c.kind == kind)
        .expect("box-anchor binary exists")
        .var
}

fn chain(
    v: &MipVars,
    t: usize,
    leader: usize,
    le: End,
    follower: usize,
    fe: End,
    kind: ContactKind,
) -> Var {
    v.chains[t]
        .iter()
        .find(|(c, _)| {
            c.leader == leader
                && c.leader_end == le
                && c.follower == follower
                && c.follower_end == fe
                && c.kind == kind
        })
        .expect("chain binary exists")
        .1
}

fn on(v: Var) -> (Var, f64) {
    (v, 1.0)
}

fn off(v: Var) -> (Var, f64) {
    (v, 0.0)
}

/// An arm: unit `l` in arm mode with end `e` on wall anchor `w` at knot `t`.
fn arm_on_wall(v: &MipVars, t: usize, l: usize, e: End, w: usize) -> Fixes {
    vec![on(um(v, l, t, UnitMode::Arm)), on(wall(v, t, l, e, w))]
}

// ---------------------------------------------------------------- runner

/// HiGHS, and CBC where the build has it (`--features cbc`, as README's
/// test command builds).
fn backends() -> Vec<Box<dyn MipBackend>> {
    vec![
        Box::new(Highs),
        #[cfg(feature = "cbc")]
        Box::new(Cbc),
    ]
}

fn settings() -> MipSettings {
    MipSettings {
        time_limit: 30.0,
        relative_gap: 1e-2,
        threads: 1,
        solution_limit: None,
        node_limit: None,
        log: false,
    }
}

/// Builds the MIP, applies `fixes`, solves; returns the status and, when
/// feasible, a description of any problem with the returned point.
fn solve(
    s: &Scenario,
    backend: &dyn MipBackend,
    fixes: &dyn Fn(&MipVars) -> Fixes,
) -> (MipStatus, Option<String>) {
    let world = World::new(s);
    let mut mip = MipFormulation::new(s, &world);
    let fx = fixes(&mip.vars);
    assert!(!fx.is_empty(), "a fixture fixes something");
    for &(v, val) in &fx {
        mip.model.fix(v, val);
    }
    // Feasibility is the question: without an objective the solvers stop at
    // the first feasible point (the goal cost does not change the feasible set).
    for c in &mut mip.model.columns {
        c.objective = 0.0;
    }
    // As in ADMM's MIP step: the lazy planar-arm rows a solution breaks join
    // the model, which is solved again, until none is broken.
    let mut sol = backend.solve(&mip.model, None, &settings());
    while let Some(x) = sol.values.as_ref() {
        if mip.add_broken_planar_rows(s, &world, x) == 0 {
            break;
        }
        sol = backend.solve(&mip.model, None, &settings());
    }
    eprintln!(
        "  [{}] {} in {:.2} s ({} units, T = {})",
        backend.name(),
        sol.status,
        sol.seconds,
        s.units.count,
        s.horizon
    );
    let mut problem = None;
    if let Some(x) = &sol.values {
        let viol = mip.model.max_violation(x);
        if viol > 1e-5 {
            problem = Some(format!("returned point violates the model by {viol:.3e}"));
        }
        for &(v, val) in &fx {
            if (x[v.index()] - val).abs() > 1e-6 {
                problem = Some(format!(
                    "fixed binary {v:?} = {val} came back as {}",
                    x[v.index()]
                ));
            }
        }
    }
    (sol.status, problem)
}

/// Every violating fixture is infeasible and the twin is feasible, on both backends.
fn check_pairs(name: &str, s: &Scenario, violating: &[Case], feasible: &[Case]) {
    let mut failures = Vec::new();
    for backend in backends() {
        for (label, f) in violating {
            eprintln!("{name} / {label} (violating):");
            let (status, _) = solve(s, backend.as_ref(), f);
            if status != MipStatus::Infeasible {
                failures.push(format!(
                    "[{}] {name}: violating fixture `{label}` should be infeasible, got {status}",
                    backend.name()
                ));
            }
        }
        for (label, f) in feasible {
            eprintln!("{name} / {label} (twin):");
            let (status, problem) = solve(s, backend.as_ref(), f);
            if !status.has_solution() {
                failures.push(format!(
                    "[{}] {name}: feasible twin `{label}` should have a solution, got {status}",
                    backend.name()
                ));
            }
            if let Some(p) = problem {
                failures.push(format!(
                    "[{}] {name}: feasible twin `{label}`: {p}",
                    backend.name()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Three knots, continuity 1, `units` units (as few as the rule needs: the
/// MIP grows with the units, and the quadruped rules need four).
fn base(units: usize) -> Scenario {
    scenario(3, 1, units)
}

// ---------------------------------------------------------------- quadruped rules 1–4

/// Legs on three faces: u0 tip → +x, u1 tip → −x, u2 base → +y (either end).
fn three_legs(v: &MipVars) -> Fixes {
    vec![
        on(bm(v, T, BoxMode::QuadrupedBody)),
        on(anchor(v, T, 0, Tip, PX, Leg)),
        on(anchor(v, T, 1, Tip, MX, Leg)),
        on(anchor(v, T, 2, Base, PY, Leg)),
    ]
}

#[test]
fn rule_01_quadruped_body_needs_legs_on_all_four_faces() {
    let s = base(4);
    // Violation: quadruped, but the −y face holds nothing.
    let violating = |v: &MipVars| {
        let mut f = three_legs(v);
        for c in v.box_anchor[T].iter().filter(|c| c.face == MY) {
            f.push(off(c.var));
        }
        f
    };
    // Twin: the fourth unit is a leg on the −y face.
    let feasible = |v: &MipVars| {
        let mut f = three_legs(v);
        f.push(on(anchor(v, T, 3, Base, MY, Leg)));
        f.extend((0..4).map(|l| on(um(v, l, T, UnitMode::Leg))));
        f
    };
    check_pairs(
        "rule 1",
        &s,
        &[("3 legs", &violating)],
        &[("4 legs", &feasible)],
    );
}

/// A standing leg pushes within its friction cone and ‖f‖ ≤ f_max, and up
/// to the whole f_max when it pushes straight up. The box weighs 8 kg
/// (78.5 N), so four legs hold it only near 20 N each: with the ball's inner
/// polytope alone (0.886·20 N per leg) the box would fall through the floor.
/// 20.1 N up, or 19.9 N up with 3 N to each side (‖f‖ = 20.35 N, inside the
/// friction pyramid), break the limit.
#[test]
fn a_standing_leg_pushes_up_with_up_to_the_whole_force_max() {
    let mut s = base(4);
    s.boxes[B].mass = 8.0;
    let legs_with_force = |f_px: [f64; 3]| {
        move |v: &MipVars| {
            let mut f = Vec::new();
            for t in [T, T + 1] {
                f.push(on(bm(v, t, BoxMode::QuadrupedBody)));
                f.push(on(anchor(v, t, 0, Tip, PX, Leg)));
                f.push(on(anchor(v, t, 1, Tip, MX, Leg)));
                f.push(on(anchor(v, t, 2, Base, PY, Leg)));
                f.push(on(anchor(v, t, 3, Base, MY, Leg)));
                f.extend((0..4).map(|l| on(um(v, l, t, UnitMode::Leg))));
            }
            f.extend((0..3).map(|k| (v.force[B][PX][T][k], f_px[k])));
            f
        }
    };
    let too_strong = legs_with_force([0.0, 0.0, 20.1]);
    let outside_the_ball = legs_with_force([3.0, 3.0, 19.9]);
    let straight_up = legs_with_force([0.0, 0.0, 19.9]);
    check_pairs(
        "leg force cap",
        &s,
        &[
            ("20.1 N up", &too_strong),
            ("19.9 N up, 3 N to each side", &outside_the_ball),
        ],
        &[("19.9 N up", &straight_up)],
    );
}

/// The quadruped moment balance that ADMM gives the MIP, linearised about
/// the knot NLP's point (r̄, f̄) (`formulation/mip/leg_moments.rs`): at a MIP
/// point (r̄ + Δr, f̄ + Δf) each component reads Σ (p_foot − p_B) × f − Σ
/// Δr × Δf, the true balance but for the product of the deviations; the
/// point's slack is set to |M_lin| so it stays feasible; the rows void
/// themselves when the MIP's point drops one of the NLP's legs, and when
/// the knot's box is no longer on legs.
#[test]
fn the_linearised_leg_moment_is_exact_but_for_the_product_of_deviations() {
    use limms::formulation::nlp::KnotState;
    use limms::formulation::StepModes;
    use limms::model::FRAMES;
    let s = base(4);
    let world = World::new(&s);
    let mut mip = MipFormulation::new(&s, &world);
    let faces = [PX, MX, PY, MY];
    let mut modes = StepModes {
        box_modes: vec![BoxMode::QuadrupedBody],
        box_regions: vec![0],
        box_path_regions: vec![None],
        box_pair_sides: Vec::new(),
        unit_modes: vec![UnitMode::Leg; 4],
        point_regions: vec![[0; FRAMES]; 4],
        ground_contact: vec![[true, false]; 4],
        wall: Vec::new(),
        box_anchor: (0..4).map(|l| (l, Tip, B, faces[l], Leg)).collect(),
        opening: Vec::new(),
        chains: Vec::new(),
    };
    let pb_bar = [0.7, 0.05, 0.5];
    let feet_bar = [
        [1.3, 0.1, 0.0],
        [0.2, -0.1, 0.0],
        [0.6, 0.7, 0.0],
        [0.8, -0.6, 0.0],
    ];
    let f_bar = [
        [-1.0, 0.2, 2.0],
        [1.1, 0.0, 1.5],
        [0.1, -0.9, 1.2],
        [0.0, 1.0, 1.3],
    ];
    let mut state = KnotState {
        box_position: vec![pb_bar],
        points: vec![[[0.0; 3]; FRAMES]; 4],
        ..KnotState::default()
    };
    for l in 0..4 {
        state.points[l][0] = feet_bar[l];
        state.forces.insert((B, faces[l], l), f_bar[l]);
    }
    // The MIP's point: deviations from the NLP's, gates on.
    let (dpb, dfoot, df) = ([0.03, -0.02, 0.05], [-0.04, 0.06, 0.01], [0.3, -0.2, 0.4]);
    let v = mip.vars.clone();
    let mut x = vec![0.0; mip.model.columns.len()];
    x[bm(&v, T, BoxMode::QuadrupedBody).index()] = 1.0;
    for k in 0..3 {
        x[v.box_position[B][T][k].index()] = pb_bar[k] + dpb[k];
    }
    for l in 0..4 {
        x[anchor(&v, T, l, Tip, faces[l], Leg).index()] = 1.0;
        x[v.ground_contact[l][T][0].index()] = 1.0;
        for k in 0..3 {
            x[v.point[l][T][0][k].index()] = feet_bar[l][k] + dfoot[k];
            x[v.force[B][faces[l]][T][k].index()] = f_bar[l][k] + df[k];
        }
    }
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let mut expected = [0.0; 3];
    let dr: [f64; 3] = std::array::from_fn(|k| dfoot[k] - dpb[k]);
    for l in 0..4 {
        let r: [f64; 3] = std::array::from_fn(|k| feet_bar[l][k] + dfoot[k] - pb_bar[k] - dpb[k]);
        let f: [f64; 3] = std::array::from_fn(|k| f_bar[l][k] + df[k]);
        let (m, second) = (cross(r, f), cross(dr, df));
        for k in 0..3 {
            expected[k] += m[k] - second[k];
        }
    }
    let (rows, columns) = (mip.model.rows.len(), mip.model.columns.len());
    mip.linearise_leg_moments(&s, T, &modes, &state, 7.0, &mut x);
    assert_eq!(
        mip.model.rows.len(),
        rows + 6,
        "rows ±M_k − σ_k ≤ big-M·(1 − active)"
    );
    assert_eq!(mip.model.columns.len(), columns + 3, "slacks σ_k");
    assert_eq!(
        x.len(),
        mip.model.columns.len(),
        "the point grows with the model"
    );
    // Row 2k + side at σ = 0 with every gate on: ±M_lin,k ≤ 0 moved to bounds.
    let value = |mip: &MipFormulation, row: usize, x: &[f64]| {
        let r = &mip.model.rows[row];
        r.terms.iter().map(|&(v, a)| a * x[v.index()]).sum::<f64>() - r.upper
    };
    for k in 0..3 {
        let sigma = columns + k;
        let mut y = x.clone();
        y[sigma] = 0.0;
        let m = value(&mip, rows + 2 * k, &y);
        assert!(
            (m - expected[k]).abs() < 1e-9,
            "M_lin[{k}] = {m}, expected {}",
            expected[k]
        );
        assert!(
            (value(&mip, rows + 2 * k + 1, &y) + m).abs() < 1e-9,
            "its other side"
        );
        assert!((x[sigma] - m.abs()).abs() < 1e-9, "σ_{k} = |M_lin,k|");
        assert_eq!(mip.model.columns[sigma].objective, 7.0);
    }
    // A leg the MIP's point drops: the rows hold whatever M_lin, σ = 0.
    x[anchor(&v, T, 2, Tip, PY, Leg).index()] = 0.0;
    mip.linearise_leg_moments(&s, T, &modes, &state, 7.0, &mut x);
    for k in 0..3 {
        assert_eq!(x[columns + k], 0.0);
        assert!(value(&mip, rows + 2 * k, &x) <= 1e-9);
        assert!(value(&mip, rows + 2 * k + 1, &x) <= 1e-9);
    }
    // The box no longer on legs: the rows are void (σ ≥ 0) and cost nothing.
    modes.box_modes = vec![BoxMode::Stable];
    mip.linearise_leg_moments(&s, T, &modes, &state, 7.0, &mut x);
    assert_eq!(mip.model.rows.len(), rows + 6, "the same rows, rewritten");
    for k in 0..3 {
        let row = &mip.model.rows[rows + 2 * k];
        let terms: Vec<(usize, f64)> = row.terms.iter().map(|&(v, a)| (v.index(), a)).collect();
        assert_eq!(terms, [(columns + k, 1.0)]);
        assert_eq!(mip.model.columns[columns + k].objective, 0.0);
    }
}

#[test]
fn rule_02_leg_on_box_makes_it_a_quadruped_body() {
    let s = base(4);
    let leg = |v: &MipVars| vec![on(anchor(v, T, 0, Tip, PX, Leg))];
    let violating = |v: &MipVars| {
        let mut f = leg(v);
        f.push(off(bm(v, T, BoxMode::QuadrupedBody)));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = leg(v);
        f.push(on(bm(v, T, BoxMode::QuadrupedBody)));
        f
    };
    // A leg on a manipulated box (held by another unit's arm) is the
    // sharpest violation: every other rule is satisfiable.
    let violating_manip = |v: &MipVars| {
        let mut f = leg(v);
        f.push(on(bm(v, T, BoxMode::Manipulated)));
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f.push(on(anchor(v, T, 1, Tip, MX, Arm)));
        f
    };
    check_pairs(
        "rule 2",
        &s,
        &[
            ("leg, not quadruped", &violating),
            ("leg on a manipulated box", &violating_manip),
        ],
        &[("leg, quadruped", &feasible)],
    );
}

#[test]
fn rule_03_leg_connection_means_leg_mode() {
    let s = base(4);
    let leg = |v: &MipVars| vec![on(anchor(v, T, 0, Tip, PX, Leg))];
    let violating = |v: &MipVars| {
        let mut f = leg(v);
        f.push(off(um(v, 0, T, UnitMode::Leg)));
        f
    };
    let violating_add_leg = |v: &MipVars| {
        let mut f = leg(v);
        f.push(on(um(v, 0, T, UnitMode::AddLeg)));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = leg(v);
        f.push(on(um(v, 0, T, UnitMode::Leg)));
        f
    };
    check_pairs(
        "rule 3",
        &s,
        &[
            ("leg connection, not leg mode", &violating),
            ("leg connection, add-leg mode", &violating_add_leg),
        ],
        &[("leg connection, leg mode", &feasible)],
    );
}

#[test]
fn rule_04_leg_mode_means_exactly_one_leg_connection() {
    let s = base(4);
    let leg_mode = |v: &MipVars| vec![on(um(v, 0, T, UnitMode::Leg))];
    let violating_none = |v: &MipVars| {
        let mut f = leg_mode(v);
        for c in v.box_anchor[T]
            .iter()
            .filter(|c| c.unit == 0 && c.kind == Leg)
        {
            f.push(off(c.var));
        }
        f
    };
    let violating_two = |v: &MipVars| {
        let mut f = leg_mode(v);
        f.push(on(anchor(v, T, 0, Base, PX, Leg)));
        f.push(on(anchor(v, T, 0, Tip, PY, Leg)));
        f
    };
    // Either end may carry the box: here the base, the foot is the tip.
    let feasible = |v: &MipVars| {
        let mut f = leg_mode(v);
        f.push(on(anchor(v, T, 0, Base, PX, Leg)));
        f
    };
    check_pairs(
        "rule 4",
        &s,
        &[
            ("leg mode, no leg", &violating_none),
            ("leg mode, two legs", &violating_two),
        ],
        &[("leg mode, one leg (base end)", &feasible)],
    );
}

// ---------------------------------------------------------------- manipulation rules 5–11

/// u0: arm from w1 (base) holding the −x face (tip).
fn single_arm(v: &MipVars) -> Fixes {
    let mut f = arm_on_wall(v, T, 0, Base, W1);
    f.push(on(anchor(v, T, 0, Tip, MX, Arm)));
    f
}

#[test]
fn rule_05_manipulated_box_needs_an_arm() {
    let s = base(1);
    let violating = |v: &MipVars| {
        let mut f = vec![on(bm(v, T, BoxMode::Manipulated))];
        for c in v.box_anchor[T].iter().filter(|c| c.kind == Arm) {
            f.push(off(c.var));
        }
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = vec![on(bm(v, T, BoxMode::Manipulated))];
        f.extend(single_arm(v));
        f
    };
    check_pairs(
        "rule 5",
        &s,
        &[("manipulated, no arm", &violating)],
        &[("manipulated, one arm", &feasible)],
    );
}

#[test]
fn rule_06_arm_connection_means_arm_or_add_arm_mode() {
    let s = base(2);
    let holds = |v: &MipVars| vec![on(anchor(v, T, 0, Tip, MX, Arm))];
    let violating = |v: &MipVars| {
        let mut f = holds(v);
        f.push(off(um(v, 0, T, UnitMode::Arm)));
        f.push(off(um(v, 0, T, UnitMode::AddArm)));
        f
    };
    let violating_leg = |v: &MipVars| {
        let mut f = holds(v);
        f.push(on(um(v, 0, T, UnitMode::Leg)));
        f
    };
    let feasible_arm = |v: &MipVars| {
        let mut f = holds(v);
        f.push(on(um(v, 0, T, UnitMode::Arm)));
        f
    };
    // Add-arm: u1 is the arm on w1, u0 is chained to u1's tip by its base.
    let feasible_add_arm = |v: &MipVars| {
        let mut f = holds(v);
        f.push(on(um(v, 0, T, UnitMode::AddArm)));
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
        f
    };
    check_pairs(
        "rule 6",
        &s,
        &[
            ("arm connection, neither arm nor add-arm", &violating),
            ("arm connection, leg mode", &violating_leg),
        ],
        &[
            ("arm connection, arm mode", &feasible_arm),
            ("arm connection, add-arm mode", &feasible_add_arm),
        ],
    );
}

#[test]
fn rule_07_arm_mode_means_exactly_one_wall_anchor() {
    let s = base(1);
    let arm = |v: &MipVars| vec![on(um(v, 0, T, UnitMode::Arm))];
    let violating_none = |v: &MipVars| {
        let mut f = arm(v);
        for c in v.wall[T].iter().filter(|c| c.0 == 0) {
            f.push(off(c.3));
        }
        f
    };
    let violating_two = |v: &MipVars| {
        let mut f = arm(v);
        f.push(on(wall(v, T, 0, Base, W1)));
        f.push(on(wall(v, T, 0, Tip, W2)));
        f
    };
    let feasible_base = |v: &MipVars| {
        let mut f = arm(v);
        f.push(on(wall(v, T, 0, Base, W1)));
        f
    };
    // Either end may be the wall end.
    let feasible_tip = |v: &MipVars| {
        let mut f = arm(v);
        f.push(on(wall(v, T, 0, Tip, W2)));
        f
    };
    check_pairs(
        "rule 7",
        &s,
        &[
            ("arm, no wall anchor", &violating_none),
            ("arm, two wall anchors", &violating_two),
        ],
        &[
            ("arm, base on w1", &feasible_base),
            ("arm, tip on w2", &feasible_tip),
        ],
    );
}

#[test]
fn rule_08_wall_latch_means_arm_mode_of_that_unit() {
    // DESIGN.md reading: z_W,2[s_w, l, t] ⇒ z_L,2[l, t] (the paper prints
    // [1, t]). Unit 1 is an arm on w2 in both fixtures, so an encoding that
    // looked at unit 1's mode would accept the violation.
    let s = base(2);
    let common = |v: &MipVars| {
        let mut f = vec![on(wall(v, T, 0, Base, W1))];
        f.extend(arm_on_wall(v, T, 1, Base, W2));
        f
    };
    let violating = |v: &MipVars| {
        let mut f = common(v);
        f.push(off(um(v, 0, T, UnitMode::Arm)));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = common(v);
        f.push(on(um(v, 0, T, UnitMode::Arm)));
        f
    };
    check_pairs(
        "rule 8",
        &s,
        &[("u0 on w1, not an arm", &violating)],
        &[("u0 on w1, arm", &feasible)],
    );
}

#[test]
fn rule_09_add_arm_has_exactly_one_leader() {
    let s = base(3);
    let add_arm = |v: &MipVars| vec![on(um(v, 0, T, UnitMode::AddArm))];
    let violating_none = |v: &MipVars| {
        let mut f = add_arm(v);
        for (_, var) in v.chains[T]
            .iter()
            .filter(|(c, _)| c.follower == 0 && c.kind == Arm)
        {
            f.push(off(*var));
        }
        f
    };
    // Two leaders: u1 (arm on w1) at u0's base and u2 (arm on w2) at u0's tip.
    let violating_two = |v: &MipVars| {
        let mut f = add_arm(v);
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f.extend(arm_on_wall(v, T, 2, Base, W2));
        f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
        f.push(on(chain(v, T, 2, Tip, 0, Tip, Arm)));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = add_arm(v);
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f.extend(arm_on_wall(v, T, 2, Base, W2));
        f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
        f.push(off(chain(v, T, 2, Tip, 0, Tip, Arm)));
        f
    };
    check_pairs(
        "rule 9",
        &s,
        &[
            ("add-arm, no leader", &violating_none),
            ("add-arm, two leaders", &violating_two),
        ],
        &[("add-arm, one leader", &feasible)],
    );
}

#[test]
fn rule_10_chain_leader_is_arm_or_add_arm() {
    // DESIGN.md reading: l_pr in arm OR add-arm mode.
    let s = base(3);
    let link = |v: &MipVars| {
        vec![
            on(chain(v, T, 1, Tip, 0, Base, Arm)),
            on(um(v, 0, T, UnitMode::AddArm)),
        ]
    };
    let violating = |v: &MipVars| {
        let mut f = link(v);
        f.push(off(um(v, 1, T, UnitMode::Arm)));
        f.push(off(um(v, 1, T, UnitMode::AddArm)));
        f
    };
    let violating_free = |v: &MipVars| {
        let mut f = link(v);
        f.push(on(um(v, 1, T, UnitMode::Free)));
        f
    };
    let feasible_arm = |v: &MipVars| {
        let mut f = link(v);
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f
    };
    // Leader in add-arm mode: w1 → u2 → u1 → u0, and u0 holds the box.
    let feasible_add_arm = |v: &MipVars| {
        let mut f = link(v);
        f.push(on(um(v, 1, T, UnitMode::AddArm)));
        f.extend(arm_on_wall(v, T, 2, Base, W1));
        f.push(on(chain(v, T, 2, Tip, 1, Base, Arm)));
        f.push(on(anchor(v, T, 0, Tip, MX, Arm)));
        f.push(on(bm(v, T, BoxMode::Manipulated)));
        f
    };
    check_pairs(
        "rule 10 (leader)",
        &s,
        &[
            ("leader neither arm nor add-arm", &violating),
            ("leader free", &violating_free),
        ],
        &[
            ("leader arm", &feasible_arm),
            ("leader add-arm", &feasible_add_arm),
        ],
    );
}

#[test]
fn rule_10_chain_follower_is_add_arm() {
    let s = base(2);
    let link = |v: &MipVars| {
        let mut f = vec![on(chain(v, T, 1, Tip, 0, Base, Arm))];
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f
    };
    let violating = |v: &MipVars| {
        let mut f = link(v);
        f.push(off(um(v, 0, T, UnitMode::AddArm)));
        f
    };
    let violating_arm = |v: &MipVars| {
        // The follower in arm mode on w2 (its tip at the wall, base chained).
        let mut f = link(v);
        f.extend(arm_on_wall(v, T, 0, Tip, W2));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = link(v);
        f.push(on(um(v, 0, T, UnitMode::AddArm)));
        f
    };
    check_pairs(
        "rule 10 (follower)",
        &s,
        &[
            ("follower not add-arm", &violating),
            ("follower an arm", &violating_arm),
        ],
        &[("follower add-arm", &feasible)],
    );
}

#[test]
fn rule_11_leader_of_an_add_arm_holds_no_box() {
    let s = base(2);
    let chained = |v: &MipVars| {
        let mut f = arm_on_wall(v, T, 1, Base, W1);
        f.push(on(um(v, 0, T, UnitMode::AddArm)));
        f.push(on(bm(v, T, BoxMode::Manipulated)));
        f
    };
    // The leader u1 holds the box with the end it also leads u0 with: the
    // rule (and the one-connection-per-end capacity) forbid it.
    let violating = |v: &MipVars| {
        let mut f = chained(v);
        f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
        f.push(on(anchor(v, T, 1, Tip, MX, Arm)));
        f
    };
    // The follower holds it instead.
    let feasible = |v: &MipVars| {
        let mut f = chained(v);
        f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
        f.push(on(anchor(v, T, 0, Tip, MX, Arm)));
        f
    };
    check_pairs(
        "rule 11",
        &s,
        &[("leader holds the box", &violating)],
        &[("follower holds the box", &feasible)],
    );
}

// ---------------------------------------------------------------- rule 12

#[test]
fn rule_12_stable_or_free_box_has_empty_anchors() {
    let s = base(1);
    let violating_stable = |v: &MipVars| {
        let mut f = single_arm(v);
        f.push(on(bm(v, T, BoxMode::Stable)));
        f
    };
    let violating_free = |v: &MipVars| {
        let mut f = single_arm(v);
        f.push(on(bm(v, T, BoxMode::Free)));
        f
    };
    let feasible_manip = |v: &MipVars| {
        let mut f = single_arm(v);
        f.push(on(bm(v, T, BoxMode::Manipulated)));
        f
    };
    // A stable box with nothing latched is fine (it stays where it is).
    let feasible_stable = |v: &MipVars| {
        let mut f = arm_on_wall(v, T, 0, Base, W1);
        f.push(off(anchor(v, T, 0, Tip, MX, Arm)));
        f.push(on(bm(v, T, BoxMode::Stable)));
        f
    };
    check_pairs(
        "rule 12",
        &s,
        &[
            ("stable box held", &violating_stable),
            ("free box held", &violating_free),
        ],
        &[
            ("manipulated box held", &feasible_manip),
            ("stable box, arm holds nothing", &feasible_stable),
        ],
    );
}

/// u0 mounted on the box by its base end on the +x face.
fn mounted(v: &MipVars, l: usize) -> Fixes {
    vec![
        on(um(v, l, T, UnitMode::Mounted)),
        on(anchor(v, T, l, Base, PX, Mount)),
    ]
}

#[test]
fn rule_12_stable_box_hosts_only_mounted_units() {
    // Mounted mode (DESIGN.md): a stable box hosts no arm or leg, only
    // mounted units, and a mount needs a stable box.
    let s = mounting_scenario(3, 1, 2);
    let feasible_mounted = |v: &MipVars| {
        let mut f = mounted(v, 0);
        f.push(on(bm(v, T, BoxMode::Stable)));
        f
    };
    let violating_arm = |v: &MipVars| {
        let mut f = single_arm(v);
        f.push(on(bm(v, T, BoxMode::Stable)));
        f
    };
    // u1's arm (from w1) holds the box by its −x face; u0 is mounted on +x.
    let held = |v: &MipVars| {
        let mut f = arm_on_wall(v, T, 1, Base, W1);
        f.push(on(anchor(v, T, 1, Tip, MX, Arm)));
        f.push(on(bm(v, T, BoxMode::Manipulated)));
        f
    };
    let violating_manipulated = |v: &MipVars| {
        let mut f = held(v);
        f.extend(mounted(v, 0));
        f
    };
    // Its twin: the same held box, u0 free.
    let feasible_held = |v: &MipVars| {
        let mut f = held(v);
        f.push(on(um(v, 0, T, UnitMode::Free)));
        f
    };
    let violating_free = |v: &MipVars| {
        let mut f = mounted(v, 0);
        f.push(on(bm(v, T, BoxMode::Free)));
        f
    };
    // A mount is a unit in mounted mode, and mounted mode is exactly one mount.
    let violating_mode = |v: &MipVars| {
        vec![
            on(anchor(v, T, 0, Base, PX, Mount)),
            on(bm(v, T, BoxMode::Stable)),
            on(um(v, 0, T, UnitMode::Free)),
        ]
    };
    let violating_unlatched = |v: &MipVars| {
        let mut f = vec![
            on(um(v, 0, T, UnitMode::Mounted)),
            on(bm(v, T, BoxMode::Stable)),
        ];
        for c in v.box_anchor[T].iter().filter(|c| c.unit == 0) {
            f.push(off(c.var));
        }
        f
    };
    check_pairs(
        "rule 12 (mounted)",
        &s,
        &[
            ("arm on a stable box", &violating_arm),
            ("mounted on a manipulated box", &violating_manipulated),
            ("mounted on a free box", &violating_free),
            ("mount of a free unit", &violating_mode),
            ("mounted with no mount", &violating_unlatched),
        ],
        &[
            ("mounted on a stable box", &feasible_mounted),
            ("manipulated box, the other unit free", &feasible_held),
        ],
    );
}

#[test]
fn mount_binaries_only_where_an_anchor_is_out_of_reach_from_the_floor() {
    // The fixture's anchors are 0.3 m above the floor: no mount columns,
    // five unit modes (the model of a scene without a use for mounting is
    // the one it was before the mode existed).
    for (s, expect) in [(base(1), false), (mounting_scenario(3, 1, 1), true)] {
        let world = World::new(&s);
        let mip = MipFormulation::new(&s, &world);
        assert_eq!(mip.mounting, expect);
        let mounts = mip.vars.box_anchor[T]
            .iter()
            .filter(|c| c.kind == Mount)
            .count();
        assert_eq!(mounts, if expect { 2 * 4 } else { 0 });
        assert_eq!(mip.vars.unit_mode[0][T].len(), if expect { 6 } else { 5 });
    }
    for (name, expect) in [
        ("throwing", false),
        ("light-box", false),
        ("hardware-lift", true),
    ] {
        let s = Scenario::load(name).unwrap();
        let world = World::new(&s);
        assert_eq!(offers_mounting(&s, &world), expect, "{name}");
    }
}

#[test]
fn continuity_lets_a_mount_become_the_arm_of_the_same_latch() {
    // T = 4 knots, continuity 3: a mount made at knot 1 may be an arm on the
    // same face from knot 2 on (the latch stays), but not be dropped.
    let s = mounting_scenario(4, 3, 1);
    let mount = |v: &MipVars| {
        vec![
            on(anchor(v, 1, 0, Base, MX, Mount)),
            on(bm(v, 1, BoxMode::Stable)),
        ]
    };
    let handover = |v: &MipVars| {
        let mut f = mount(v);
        f.extend([
            off(anchor(v, 2, 0, Base, MX, Mount)),
            on(anchor(v, 2, 0, Base, MX, Arm)),
            on(wall(v, 2, 0, Tip, W1)),
        ]);
        f
    };
    let dropped = |v: &MipVars| {
        let mut f = mount(v);
        f.push(on(um(v, 0, 2, UnitMode::Free)));
        f
    };
    check_pairs(
        "continuity (mount)",
        &s,
        &[("mount dropped after one knot", &dropped)],
        &[("mount becomes an arm", &handover)],
    );
}

// ---------------------------------------------------------------- capacity rules

#[test]
fn capacity_each_unit_end_holds_at_most_one_connection() {
    // u1 arm on w1 leads u0 (add-arm); u0 holds the −x face.
    let s = base(2);
    let common = |v: &MipVars| {
        let mut f = arm_on_wall(v, T, 1, Base, W1);
        f.push(on(um(v, 0, T, UnitMode::AddArm)));
        f.push(on(anchor(v, T, 0, Tip, MX, Arm)));
        f
    };
    // u0's tip holds the box AND the chain to u1.
    let violating = |v: &MipVars| {
        let mut f = common(v);
        f.push(on(chain(v, T, 1, Tip, 0, Tip, Arm)));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = common(v);
        f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
        f
    };
    check_pairs(
        "end capacity",
        &s,
        &[("tip holds box and chain", &violating)],
        &[("chain on the base", &feasible)],
    );
}

/// A unit latched to a face keeps its other end on the outer side of the
/// face's plane (a row of the NLP's linear unit–box separation of a latched
/// pair): u1 on w1 leads u0, whose tip holds the −x face (plane x = 0.55,
/// outer side x ≤ 0.55) and whose base meets u1's tip. That base at
/// x = 0.65, inside the box's slab (above it: z is free), is excluded; at
/// x = 0.3 it is not.
#[test]
fn latched_unit_keeps_its_other_end_on_the_outer_side_of_its_face() {
    let s = base(2);
    let base_at = |x: f64| {
        move |v: &MipVars| {
            let mut f = arm_on_wall(v, T, 1, Base, W1);
            f.push(on(um(v, 0, T, UnitMode::AddArm)));
            f.push(on(anchor(v, T, 0, Tip, MX, Arm)));
            f.push(on(chain(v, T, 1, Tip, 0, Base, Arm)));
            f.push((v.point[0][T][0][0], x));
            f
        }
    };
    let (behind, in_front) = (base_at(0.65), base_at(0.3));
    check_pairs(
        "outer side of the latched face",
        &s,
        &[("other end behind the face plane", &behind)],
        &[("other end in front of it", &in_front)],
    );
}

/// A unit is planar, so an arm's two end links lie in one plane: u0's base
/// on w1 (end link along +x from (0, 0, 0.3)) and its tip on the +y face
/// (end link along +y from the face centre) are coplanar only with the face
/// centre at w1's height, z = 0.3. The rows are lazy (added once a solution
/// breaks them), which `solve` does as ADMM does. Tested at knot 2, since a
/// box resting at knot 0 cannot move by knot 1: held at z = 0.15 it is
/// excluded, lifted to z = 0.3 (at knot 1, by either unit) not; on the −x
/// face (normals parallel) any height is, and so is the +y face for a robot
/// with a twist among its interior joints (it is not planar).
#[test]
fn an_arm_holds_a_face_only_in_the_plane_of_its_anchor() {
    // The plan ends at rest, so knot 2 is not the last one (the box could
    // not rise in a last step that ends with v = 0).
    const T2: usize = 2;
    let s = scenario(4, 1, 2);
    let held = |face: usize, z: f64| {
        move |v: &MipVars| {
            let mut f = arm_on_wall(v, T2, 0, Base, W1);
            f.push(on(bm(v, T2, BoxMode::Manipulated)));
            f.push(on(anchor(v, T2, 0, Tip, face, Arm)));
            f.push((v.box_position[B][T2][2], z));
            f
        }
    };
    let (low, level, back) = (held(PY, 0.15), held(PY, 0.3), held(MX, 0.15));
    check_pairs(
        "planar arm",
        &s,
        &[("+y face below the anchor's height", &low)],
        &[
            ("+y face at the anchor's height", &level),
            ("−x face, normals parallel", &back),
        ],
    );
    let mut twisting = s.clone();
    twisting.robot.joint_axes[2] = limms::scenario::JointAxis::Twist;
    check_pairs(
        "arm with a twist at joint 3",
        &twisting,
        &[],
        &[("+y face below the anchor's height", &low)],
    );
}

#[test]
fn capacity_each_wall_anchor_holds_at_most_one_unit() {
    let s = base(2);
    let violating = |v: &MipVars| {
        let mut f = arm_on_wall(v, T, 0, Base, W1);
        f.extend(arm_on_wall(v, T, 1, Base, W1));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = arm_on_wall(v, T, 0, Base, W1);
        f.extend(arm_on_wall(v, T, 1, Base, W2));
        f
    };
    check_pairs(
        "wall-anchor capacity",
        &s,
        &[("two units on w1", &violating)],
        &[("one unit per anchor", &feasible)],
    );
}

#[test]
fn capacity_each_box_face_holds_at_most_one_unit() {
    // At knot 2: an arm from w2 (normal +x) holds the +y face only at w2's
    // height (an_arm_holds_a_face_only_in_the_plane_of_its_anchor), which the
    // box reaches by knot 2, not by knot 1.
    // The plan ends at rest, so knot 2 is not the last one (the box could
    // not rise in a last step that ends with v = 0).
    const T2: usize = 2;
    let s = scenario(4, 1, 2);
    let arms = |v: &MipVars| {
        let mut f = arm_on_wall(v, T2, 0, Base, W1);
        f.push(on(anchor(v, T2, 0, Tip, MX, Arm)));
        f.extend(arm_on_wall(v, T2, 1, Base, W2));
        f.push(on(bm(v, T2, BoxMode::Manipulated)));
        f
    };
    let violating = |v: &MipVars| {
        let mut f = arms(v);
        f.push(on(anchor(v, T2, 1, Tip, MX, Arm)));
        f
    };
    let feasible = |v: &MipVars| {
        let mut f = arms(v);
        f.push(on(anchor(v, T2, 1, Tip, PY, Arm)));
        f
    };
    check_pairs(
        "box-face capacity",
        &s,
        &[("two arms on −x", &violating)],
        &[("arms on −x and +y", &feasible)],
    );
}

#[test]
fn capacity_a_unit_holds_at_most_one_box_anchor() {
    // (Also implied by the end capacity with rules 4, 6, 7 and 9: a unit
    // holding two faces has no end left for its wall or its leader.)
    let s = base(1);
    let violating = |v: &MipVars| {
        vec![
            on(bm(v, T, BoxMode::Manipulated)),
            on(anchor(v, T, 0, Tip, MX, Arm)),
            on(anchor(v, T, 0, Base, PY, Arm)),
        ]
    };
    let feasible = |v: &MipVars| {
        vec![
            on(bm(v, T, BoxMode::Manipulated)),
            on(anchor(v, T, 0, Tip, MX, Arm)),
            off(anchor(v, T, 0, Base, PY, Arm)),
        ]
    };
    check_pairs(
        "box-anchor per unit",
        &s,
        &[("one unit on two faces", &violating)],
        &[("one face", &feasible)],
    );
}

#[test]
fn free_unit_has_no_connection() {
    type F = fn(&MipVars) -> Fixes;
    // (name, units, the connection, the mode that makes it legal)
    let cases: [(&str, usize, F, UnitMode); 5] = [
        (
            "tip on a wall anchor",
            1,
            |v| vec![on(wall(v, T, 0, Tip, W1))],
            UnitMode::Arm,
        ),
        (
            "tip holds the box as an arm",
            1,
            |v| vec![on(anchor(v, T, 0, Tip, MX, Arm))],
            UnitMode::Arm,
        ),
        (
            "tip carries the box as a leg",
            4,
            |v| vec![on(anchor(v, T, 0, Tip, PX, Leg))],
            UnitMode::Leg,
        ),
        (
            "tip follows u1's arm",
            2,
            |v| {
                let mut f = arm_on_wall(v, T, 1, Base, W1);
                f.push(on(chain(v, T, 1, Tip, 0, Tip, Arm)));
                f
            },
            UnitMode::AddArm,
        ),
        (
            "tip leads u1",
            2,
            |v| {
                let mut f = vec![on(wall(v, T, 0, Base, W1))];
                f.push(on(um(v, 1, T, UnitMode::AddArm)));
                f.push(on(chain(v, T, 0, Tip, 1, Base, Arm)));
                f
            },
            UnitMode::Arm,
        ),
    ];
    for (name, units, conn, legal) in cases {
        let s = base(units);
        let violating = move |v: &MipVars| {
            let mut f = conn(v);
            f.push(on(um(v, 0, T, UnitMode::Free)));
            f
        };
        let feasible = move |v: &MipVars| {
            let mut f = conn(v);
            f.push(on(um(v, 0, T, legal)));
            f
        };
        // The twin differs only in u0's mode (for "tip leads u1" the base on
        // w1 is part of the connection set: an arm leader needs its wall).
        check_pairs(
            &format!("free unit: {name}"),
            &s,
            &[("free", &violating)],
            &[("legal mode", &feasible)],
        );
    }
}

// ---------------------------------------------------------------- continuity

/// Fixes the series of one connection binary over knots 0..T.
fn series(vars: Vec<Var>, values: &[f64]) -> Fixes {
    vars.into_iter().zip(values.iter().copied()).collect()
}

#[test]
fn continuity_connection_is_kept_for_n_knots() {
    // n = 3, T = 5: a connection made at knot 1 must be held at knots 1, 2, 3.
    let s = scenario(5, 3, 2);
    let walls = |v: &MipVars| (0..5).map(|t| wall(v, t, 0, Base, W1)).collect::<Vec<_>>();
    let violating_2 = move |v: &MipVars| series(walls(v), &[0.0, 1.0, 1.0, 0.0, 0.0]);
    let violating_1 = move |v: &MipVars| series(walls(v), &[0.0, 1.0, 0.0, 0.0, 0.0]);
    let feasible_3 = move |v: &MipVars| series(walls(v), &[0.0, 1.0, 1.0, 1.0, 0.0]);
    // Made at the last knots: the horizon ends first, that is allowed.
    let feasible_end = move |v: &MipVars| series(walls(v), &[0.0, 0.0, 0.0, 1.0, 1.0]);
    let feasible_last = move |v: &MipVars| series(walls(v), &[0.0, 0.0, 0.0, 0.0, 1.0]);
    check_pairs(
        "continuity (wall)",
        &s,
        &[
            ("kept 2 knots", &violating_2),
            ("kept 1 knot", &violating_1),
        ],
        &[
            ("kept 3 knots", &feasible_3),
            ("made at knot 3", &feasible_end),
            ("made at knot 4", &feasible_last),
        ],
    );
}

#[test]
fn continuity_applies_to_box_anchors_and_chains() {
    let s = scenario(5, 3, 2);
    // u0 (arm on w1 from knot 1 on) grabs the −x face at knot 1.
    let grab = |v: &MipVars| {
        (0..5)
            .map(|t| anchor(v, t, 0, Tip, MX, Arm))
            .collect::<Vec<_>>()
    };
    let violating_box = move |v: &MipVars| series(grab(v), &[0.0, 1.0, 1.0, 0.0, 0.0]);
    let feasible_box = move |v: &MipVars| series(grab(v), &[0.0, 1.0, 1.0, 1.0, 0.0]);
    // u1 chains to u0's tip as an add-arm at knot 1.
    let link = |v: &MipVars| {
        (0..5)
            .map(|t| chain(v, t, 0, Tip, 1, Base, Arm))
            .collect::<Vec<_>>()
    };
    let violating_chain = move |v: &MipVars| series(link(v), &[0.0, 1.0, 0.0, 0.0, 0.0]);
    let feasible_chain = move |v: &MipVars| series(link(v), &[0.0, 1.0, 1.0, 1.0, 0.0]);
    check_pairs(
        "continuity (box anchor, chain)",
        &s,
        &[
            ("box released after 2", &violating_box),
            ("chain released after 1", &violating_chain),
        ],
        &[
            ("box kept 3", &feasible_box),
            ("chain kept 3", &feasible_chain),
        ],
    );
}

/// A twist joint next to an end (joints 1 and 6) turns its link about the
/// end link's axis, so the two links stay collinear: with the base latched
/// to w1, frame 2 sits on the anchor's normal line, ℓ0 + ℓ1 = 0.124 m out.
/// The MIP's link polytopes alone would let frame 2 swing 0.074 m about
/// frame 1 (here to (0.11, 0.03, 0.3), 0.067 m from it), which no pose
/// reaches: light-box's MIP held a latched box 2.8 cm below where its
/// arm's frame 2 had to be.
#[test]
fn twist_end_links_stay_collinear() {
    let s = base(1);
    let frame_2_at = |p: [f64; 3]| {
        move |v: &MipVars| {
            let mut f = arm_on_wall(v, T, 0, Base, W1);
            f.extend((0..3).map(|k| (v.point[0][T][2][k], p[k])));
            f
        }
    };
    let off_line = frame_2_at([0.11, 0.03, 0.3]);
    let on_line = frame_2_at([0.124, 0.0, 0.3]);
    check_pairs(
        "twist end links collinear",
        &s,
        &[("frame 2 off the normal line", &off_line)],
        &[("frame 2 on the normal line", &on_line)],
    );
}
