#![allow(clippy::needless_range_loop)]
//! Kinematics, rotation and latching rows of the per-knot NLP, evaluated at
//! hand-computed poses, and the full-row-rank requirement of DESIGN.md
//! ("write every constraint family non-redundantly and test that its Jacobian
//! has full row rank on a sample pose").
//!
//! Representation under test (src/formulation/nlp.rs): link k has a unit
//! axis x_k and a bend axis z_k ⊥ x_k; a twist joint shares x between its two
//! links, a bend joint shares z, and a twist joint next to a latch (joints 1
//! and 6 of the default robot) shares the whole frame; p_{k+1} = p_k + ℓ_k x_k.
//!
//! Fixture (metres; wall x = 0, floor z = 0): one ground region x ∈ [0, 2.5],
//! y ∈ [−1.5, 1.5], z ∈ [0, 1.5]; wall anchor w1 = (0, 0, 0.15), normal +x;
//! a 0.3 m box. Default links 0.05 0.074 0.33 0.078 0.33 0.074 0.05
//! (sum 0.986): along a straight unit the frames sit at
//! s = 0, 0.05, 0.124, 0.454, 0.532, 0.862, 0.936, 0.986 from the base.
//! A straight arm from w1 along +x ends at (0.986, 0, 0.15), the −x face
//! anchor of a box centred at (1.136, 0, 0.15).

use limms::formulation::nlp::{KnotState, KnotVars, NlpBuilder};
use limms::formulation::{BoxMode, Chain, ContactKind, Family, StepModes, UnitMode};
use limms::model::{End, World, FRAMES, LINKS};
use limms::scenario::Scenario;
use limms::solve::{CompiledNlp, Expr, NlpModel};

type V3 = [f64; 3];

const LEN: [f64; LINKS] = [0.05, 0.074, 0.33, 0.078, 0.33, 0.074, 0.05];
const ARC: [f64; FRAMES] = [0.0, 0.05, 0.124, 0.454, 0.532, 0.862, 0.936, 0.986];
const EX: V3 = [1.0, 0.0, 0.0];
const EY: V3 = [0.0, 1.0, 0.0];
const EZ: V3 = [0.0, 0.0, 1.0];
/// The knot built (not 0: knot 0 adds start-region rows and fixes the box).
const T: usize = 1;
const TOL: f64 = 1e-12;

fn scenario(units: usize, joint_axes: &str) -> Scenario {
    let text = format!(
        r#"
name = "kinematics-fixture"
horizon = 3
dt = 1.0

[robot]
joint_axes = {joint_axes}

[[regions]]
name = "room"
kind = "ground"
min = [0.0, -1.5, 0.0]
max = [2.5, 1.5, 1.5]

[[anchors]]
name = "w1"
position = [0.0, 0.0, 0.15]
normal = [1.0, 0.0, 0.0]
surface = "wall"

[[boxes]]
name = "box"
size = [0.3, 0.3, 0.3]
mass = 0.5
start = [2.0, 1.0, 0.15]

[boxes.goal]
min = [1.7, 0.7, 0.0]
max = [2.3, 1.3, 0.6]
required = false

[units]
count = {units}
start_region = {{ min = [0.0, -1.2, 0.0], max = [1.2, -0.3, 0.5] }}
"#
    );
    Scenario::from_toml(&text, "kinematics-fixture").expect("fixture scenario is valid")
}

const DEFAULT_AXES: &str = r#"["twist", "bend", "bend", "bend", "bend", "twist"]"#;
/// Joint 3 is a twist in the middle of the chain (shares x, owns z).
const MIDDLE_TWIST: &str = r#"["twist", "bend", "twist", "bend", "bend", "twist"]"#;

// ---------------------------------------------------------------- vectors

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: V3) -> V3 {
    scale(a, 1.0 / dot(a, a).sqrt())
}

/// Rodrigues: v rotated by `angle` about the unit axis `u`.
fn rotate(v: V3, u: V3, angle: f64) -> V3 {
    let (c, s) = (angle.cos(), angle.sin());
    add(
        add(scale(v, c), scale(cross(u, v), s)),
        scale(u, dot(u, v) * (1.0 - c)),
    )
}

// ---------------------------------------------------------------- poses

/// Values of one unit's NLP quantities.
#[derive(Debug, Clone, Copy)]
struct Pose {
    points: [V3; FRAMES],
    axes: [V3; LINKS],
    bends: [V3; LINKS],
}

/// A straight unit from `base` along `x` with bend axis `z`.
fn straight(base: V3, x: V3, z: V3) -> Pose {
    Pose {
        points: std::array::from_fn(|j| add(base, scale(x, ARC[j]))),
        axes: [x; LINKS],
        bends: [z; LINKS],
    }
}

/// A pose from joint angles: joint j (1..6) between links j−1 and j turns
/// link j about the shared z (bend) or the shared x (twist).
fn from_joints(base: V3, x0: V3, z0: V3, twist: [bool; 6], angles: [f64; 6]) -> Pose {
    let mut axes = [x0; LINKS];
    let mut bends = [z0; LINKS];
    for j in 1..LINKS {
        let (x, z) = (axes[j - 1], bends[j - 1]);
        if twist[j - 1] {
            axes[j] = x;
            bends[j] = rotate(z, x, angles[j - 1]);
        } else {
            axes[j] = rotate(x, z, angles[j - 1]);
            bends[j] = z;
        }
    }
    let mut points = [base; FRAMES];
    for k in 0..LINKS {
        points[k + 1] = add(points[k], scale(axes[k], LEN[k]));
    }
    Pose {
        points,
        axes,
        bends,
    }
}

const DEFAULT_TWIST: [bool; 6] = [true, false, false, false, false, true];

// ---------------------------------------------------------------- knots

fn modes(units: &[UnitMode], box_mode: BoxMode) -> StepModes {
    StepModes {
        box_modes: vec![box_mode],
        box_regions: vec![0],
        box_path_regions: vec![None],
        box_pair_sides: Vec::new(),
        unit_modes: units.to_vec(),
        point_regions: vec![[0; FRAMES]; units.len()],
        ground_contact: units
            .iter()
            .map(|&m| [m == UnitMode::Free, false])
            .collect(),
        wall: Vec::new(),
        box_anchor: Vec::new(),
        opening: Vec::new(),
        chains: Vec::new(),
    }
}

fn guess(poses: &[Pose], box_position: V3) -> KnotState {
    KnotState {
        box_position: vec![box_position],
        box_velocity: vec![[0.0; 3]],
        points: poses.iter().map(|p| p.points).collect(),
        axes: poses.iter().map(|p| p.axes).collect(),
        bends: poses.iter().map(|p| p.bends).collect(),
        ..KnotState::default()
    }
}

/// One knot built from `modes`, warm-started at the poses.
fn knot<'a>(
    s: &'a Scenario,
    w: &'a World,
    m: &StepModes,
    poses: &[Pose],
    box_position: V3,
) -> NlpBuilder<'a> {
    let mut nb = NlpBuilder::new(s, w);
    let k = nb.add_knot(T, m, &guess(poses, box_position));
    assert_eq!(k, 0);
    nb
}

/// The evaluation point: the model's start vector with every pose value
/// written through the knot's variable handles.
fn point(nb: &NlpBuilder, poses: &[Pose], box_position: V3) -> Vec<f64> {
    let kv: &KnotVars = &nb.knots[0];
    let mut x = nb.model.initial.clone();
    assert_eq!(x.len(), nb.model.len());
    for (l, p) in poses.iter().enumerate() {
        for j in 0..FRAMES {
            for c in 0..3 {
                x[kv.points[l][j][c].index()] = p.points[j][c];
            }
        }
        for k in 0..LINKS {
            for c in 0..3 {
                x[kv.axes[l][k][c].index()] = p.axes[k][c];
                x[kv.bends[l][k][c].index()] = p.bends[k][c];
            }
        }
    }
    for c in 0..3 {
        x[kv.box_position[0][c].index()] = box_position[c];
    }
    x
}

fn violations(nb: &NlpBuilder, x: &[f64]) -> Vec<f64> {
    nb.model
        .violations(x, Family::ALL.len(), Family::Bounds.index())
}

fn fam(v: &[f64], f: Family) -> f64 {
    v[f.index()]
}

/// Rows of `family` whose residual at x exceeds 1e-9: (value, lower, upper).
fn broken_rows(model: &NlpModel, x: &[f64], family: Family) -> Vec<(f64, f64, f64)> {
    model
        .rows
        .iter()
        .filter(|r| r.family == family.index())
        .map(|r| (r.expr.eval(x), r.lower, r.upper))
        .filter(|&(g, lo, hi)| (lo - g).max(g - hi) > 1e-9)
        .collect()
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= 1e-12,
        "{what}: got {got:.15}, want {want}"
    );
}

fn free_unit_knot(s: &Scenario) -> StepModes {
    modes(&vec![UnitMode::Free; s.units.count], BoxMode::Stable)
}

// A box far from every test unit (the scenario's start position).
const BOX_AWAY: V3 = [2.0, 1.0, 0.15];

// ---------------------------------------------------------------- straight and bent poses

#[test]
fn straight_unit_on_the_floor_satisfies_kinematics() {
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let pose = straight([0.2, -0.6, 0.0], EX, EZ);
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    let v = violations(&nb, &x);
    assert!(fam(&v, Family::Kinematics) <= TOL, "{v:?}");
    // It also lies on the floor inside the room: no region row is broken.
    assert!(fam(&v, Family::Regions) <= TOL, "{v:?}");
    assert!(fam(&v, Family::Bounds) <= TOL, "{v:?}");
    // Another straight pose: along (1, 2, 2)/3 with bend axis (2, −2, 1)/3.
    let x_axis = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
    let z_axis = [2.0 / 3.0, -2.0 / 3.0, 1.0 / 3.0];
    let pose = straight([0.2, -0.6, 0.0], x_axis, z_axis);
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    let v = violations(&nb, &x);
    assert!(fam(&v, Family::Kinematics) <= TOL, "{v:?}");
}

#[test]
fn bent_pose_satisfies_kinematics() {
    // Bend joint 3 (frame 3, between links 2 and 3) by +90° about z = +z:
    // links 0–2 run along +x, links 3–6 along +y. Base (0.2, −0.6, 0).
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let pose = Pose {
        points: [
            [0.2, -0.6, 0.0],
            [0.25, -0.6, 0.0],
            [0.324, -0.6, 0.0],
            [0.654, -0.6, 0.0],
            [0.654, -0.522, 0.0],
            [0.654, -0.192, 0.0],
            [0.654, -0.118, 0.0],
            [0.654, -0.068, 0.0],
        ],
        axes: [EX, EX, EX, EY, EY, EY, EY],
        bends: [EZ; LINKS],
    };
    // The same pose from the joint angles.
    let by_angles = from_joints(
        [0.2, -0.6, 0.0],
        EX,
        EZ,
        DEFAULT_TWIST,
        [0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0],
    );
    for j in 0..FRAMES {
        for c in 0..3 {
            assert!(
                (by_angles.points[j][c] - pose.points[j][c]).abs() < 1e-12,
                "frame {j}"
            );
        }
    }
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    let v = violations(&nb, &x);
    assert!(fam(&v, Family::Kinematics) <= TOL, "{v:?}");
    assert!(fam(&v, Family::Regions) <= TOL, "{v:?}");
    // A generic pose: four bends, a tilted bend plane.
    let x0 = unit([1.0, 0.3, 0.2]);
    let z0 = unit(cross(x0, [0.2, 1.0, -0.4]));
    let pose = from_joints(
        [0.3, -0.8, 0.0],
        x0,
        z0,
        DEFAULT_TWIST,
        [0.0, 0.5, -0.9, 1.2, 0.35, 0.0],
    );
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    assert!(fam(&violations(&nb, &x), Family::Kinematics) <= 1e-12);
}

#[test]
fn broken_link_length_is_a_kinematics_violation_of_its_size() {
    // Link 2 (0.33 m) made 1 cm too long: frames 3..7 move by +1 cm in x.
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let mut pose = straight([0.2, -0.6, 0.0], EX, EZ);
    for j in 3..FRAMES {
        pose.points[j][0] += 0.01;
    }
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    let v = violations(&nb, &x);
    assert_close(fam(&v, Family::Kinematics), 0.01, "kinematics violation");
    // Exactly one row is broken: the x component of p3 = p2 + ℓ2·x2.
    let broken = broken_rows(&nb.model, &x, Family::Kinematics);
    assert_eq!(broken.len(), 1, "{broken:?}");
    assert!((broken[0].0.abs() - 0.01).abs() < 1e-12);
}

#[test]
fn non_unit_axis_is_a_kinematics_violation() {
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    // Bend axis 1 % too long: ‖z‖² − 1 = 1.01² − 1 = 0.0201.
    let mut pose = straight([0.2, -0.6, 0.0], EX, EZ);
    pose.bends = [scale(EZ, 1.01); LINKS];
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    assert_close(
        fam(&violations(&nb, &x), Family::Kinematics),
        0.0201,
        "‖z‖ = 1.01",
    );
    // Link axis x_2 1 % too long, frames placed along it (positions exact):
    // only its norm row breaks, by 0.0201.
    let mut pose = straight([0.2, -0.6, 0.0], EX, EZ);
    pose.axes[2] = scale(EX, 1.01);
    for j in 3..FRAMES {
        pose.points[j][0] += 0.01 * LEN[2];
    }
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    assert_close(
        fam(&violations(&nb, &x), Family::Kinematics),
        0.0201,
        "‖x_2‖ = 1.01",
    );
    assert_eq!(broken_rows(&nb.model, &x, Family::Kinematics).len(), 1);
}

#[test]
fn link_axis_not_orthogonal_to_bend_axis_is_a_kinematics_violation() {
    // z = (0.28, 0, 0.96) is a unit vector with x·z = 0.28 for x = +x.
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let pose = straight([0.2, -0.6, 0.0], EX, [0.28, 0.0, 0.96]);
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    assert_close(fam(&violations(&nb, &x), Family::Kinematics), 0.28, "x·z");
}

#[test]
fn twist_joint_keeps_the_shared_link_axis() {
    // Default robot: joint 1 twists, so link 1 has the axis of link 0 (+x).
    // "Twisting" it into +y (frames 2..7 along +y) breaks p2 = p1 + ℓ1·x1 by
    // ℓ1·(+y − +x): largest component 0.074.
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let base = [0.2, -0.6, 0.0];
    let mut pose = straight(base, EY, EZ);
    pose.axes[0] = EX;
    pose.axes[1] = EX; // the same variable as axes[0]
    pose.points[1] = add(base, scale(EX, 0.05));
    for j in 2..FRAMES {
        pose.points[j] = add(pose.points[1], scale(EY, ARC[j] - ARC[1]));
    }
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    assert_eq!(
        nb.knots[0].axes[0][0], nb.knots[0].axes[0][1],
        "twist next to a latch shares x"
    );
    let x = point(&nb, &[pose], BOX_AWAY);
    assert_close(
        fam(&violations(&nb, &x), Family::Kinematics),
        0.074,
        "joint 1 bent",
    );

    // Robot with a middle twist (joint 3): a real twist (z rotated about the
    // shared x by 90°, then joint 4 bends 90° about the new z) is exact…
    let s = scenario(1, MIDDLE_TWIST);
    let w = World::new(&s);
    let twist = [true, false, true, false, false, true];
    let half_pi = std::f64::consts::FRAC_PI_2;
    let pose = from_joints(base, EX, EZ, twist, [0.0, 0.0, half_pi, half_pi, 0.0, 0.0]);
    // Hand check: z3 = R_x(90°)·(0,0,1) = (0,−1,0); x4 = R_{(0,−1,0)}(90°)·(1,0,0)
    // = (0,0,1): links 4–6 stand up from frame 4 = (0.2 + 0.532, −0.6, 0).
    for (got, want) in [(pose.bends[3], [0.0, -1.0, 0.0]), (pose.axes[4], EZ)] {
        for c in 0..3 {
            assert!((got[c] - want[c]).abs() < 1e-12);
        }
    }
    assert!((pose.points[7][2] - (0.33 + 0.074 + 0.05)).abs() < 1e-12);
    assert!((pose.points[7][0] - 0.732).abs() < 1e-12);
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    assert_eq!(
        nb.knots[0].axes[0][2], nb.knots[0].axes[0][3],
        "twist joint 3 shares x"
    );
    assert_ne!(
        nb.knots[0].bends[0][2], nb.knots[0].bends[0][3],
        "twist joint 3 owns z"
    );
    let x = point(&nb, &[pose], BOX_AWAY);
    assert!(fam(&violations(&nb, &x), Family::Kinematics) <= TOL);
    // …while a "twist" that turns link 3 into +y breaks p4 = p3 + ℓ3·x3 by 0.078.
    let mut pose = straight(base, EX, EZ);
    for k in 3..LINKS {
        pose.axes[k] = EY;
    }
    pose.axes[3] = EX; // shared with link 2
    for j in 4..FRAMES {
        pose.points[j] = add(pose.points[3], scale(EY, ARC[j] - ARC[3]));
    }
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    assert_close(
        fam(&violations(&nb, &x), Family::Kinematics),
        0.078,
        "joint 3 bent",
    );
}

// ---------------------------------------------------------------- latching

const W1: V3 = [0.0, 0.0, 0.15];
/// Box whose −x face anchor (face 1) is the tip of a straight arm from w1.
const BOX_AT_ARM: V3 = [1.136, 0.0, 0.15];

#[test]
fn base_latched_to_wall_anchor_along_its_normal() {
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let mut m = modes(&[UnitMode::Arm], BoxMode::Stable);
    m.wall = vec![(0, End::Base, 0)];
    let pose = straight(W1, EX, EZ); // x_0 = anchor normal
    let nb = knot(&s, &w, &m, &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= TOL, "{f:?}: {v:?}");
    }
    // 1 cm off the anchor (whole unit shifted in y): a 0.01 latching error
    // (the wall latch may be written as fixed bounds or as rows).
    let shifted = straight(add(W1, [0.0, 0.01, 0.0]), EX, EZ);
    let x = point(&nb, &[shifted], BOX_AWAY);
    let v = violations(&nb, &x);
    assert!(fam(&v, Family::Kinematics) <= TOL);
    assert_close(
        fam(&v, Family::Latching).max(fam(&v, Family::Bounds)),
        0.01,
        "base off the anchor",
    );
    // End link not along the normal: x_0 = (0.6, 0.8, 0) instead of (1, 0, 0).
    let tilted = straight(W1, [0.6, 0.8, 0.0], EZ);
    let x = point(&nb, &[tilted], BOX_AWAY);
    let v = violations(&nb, &x);
    assert!(fam(&v, Family::Kinematics) <= TOL);
    assert_close(
        fam(&v, Family::Latching).max(fam(&v, Family::Bounds)),
        0.8,
        "tilted end link",
    );
}

#[test]
fn arm_from_wall_to_box_face_satisfies_the_face_equation() {
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let mut m = modes(&[UnitMode::Arm], BoxMode::Manipulated);
    m.wall = vec![(0, End::Base, 0)];
    m.box_anchor = vec![(0, End::Tip, 0, 1, ContactKind::Arm)];
    let pose = straight(W1, EX, EZ);
    let nb = knot(&s, &w, &m, &[pose], BOX_AT_ARM);
    let x = point(&nb, &[pose], BOX_AT_ARM);
    let v = violations(&nb, &x);
    for f in [
        Family::Kinematics,
        Family::Latching,
        Family::Bounds,
        Family::Collision,
    ] {
        assert!(fam(&v, f) <= TOL, "{f:?}: {v:?}");
    }
    // The face equation p7 = p_B + o[−x] = (1.136 − 0.15, 0, 0.15) is there
    // and holds: at least 3 latching rows, all exact.
    let latching: Vec<&limms::solve::nlp::NlpRow> = nb
        .model
        .rows
        .iter()
        .filter(|r| r.family == Family::Latching.index())
        .collect();
    assert!(latching.len() >= 3, "{} latching rows", latching.len());
    for r in &latching {
        assert!(r.expr.eval(&x).abs() <= TOL);
    }
    // Box 1 cm off in y: the face equation is broken by 0.01.
    let off = add(BOX_AT_ARM, [0.0, 0.01, 0.0]);
    let x = point(&nb, &[pose], off);
    let v = violations(&nb, &x);
    assert_close(fam(&v, Family::Latching), 0.01, "box moved 1 cm");
    assert!(fam(&v, Family::Kinematics) <= TOL);
}

#[test]
fn either_end_may_latch_tip_on_wall_base_on_box() {
    // The same straight arm run backwards: base on the box's −x face with
    // x_0 = face normal (−1, 0, 0), tip on w1 with x_6 = −(wall normal).
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let mut m = modes(&[UnitMode::Arm], BoxMode::Manipulated);
    m.wall = vec![(0, End::Tip, 0)];
    m.box_anchor = vec![(0, End::Base, 0, 1, ContactKind::Arm)];
    let pose = straight([0.986, 0.0, 0.15], [-1.0, 0.0, 0.0], EZ);
    assert!(pose.points[7][0].abs() < 1e-12);
    let nb = knot(&s, &w, &m, &[pose], BOX_AT_ARM);
    let x = point(&nb, &[pose], BOX_AT_ARM);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= TOL, "{f:?}: {v:?}");
    }
    // Pointing the wrong way (the forward pose): the ends' axes are off by 2.
    let wrong = straight(W1, EX, EZ);
    let x = point(&nb, &[wrong], BOX_AT_ARM);
    let v = violations(&nb, &x);
    assert!(
        fam(&v, Family::Latching).max(fam(&v, Family::Bounds)) >= 2.0 - 1e-12,
        "{v:?}"
    );
}

/// Two units: u0 an arm from w1 along +x, u1 an add-arm whose base is
/// latched to u0's tip (leader tip → follower base: x_F = x_L), u1's tip on
/// the box's −x face, box centre (0.986·2 + 0.15, 0, 0.15).
fn chained_arm() -> (StepModes, [Pose; 2], V3) {
    let mut m = modes(&[UnitMode::Arm, UnitMode::AddArm], BoxMode::Manipulated);
    m.wall = vec![(0, End::Base, 0)];
    m.chains = vec![Chain {
        leader: 0,
        leader_end: End::Tip,
        follower: 1,
        follower_end: End::Base,
        kind: ContactKind::Arm,
    }];
    m.box_anchor = vec![(1, End::Tip, 0, 1, ContactKind::Arm)];
    let u0 = straight(W1, EX, EZ);
    let u1 = straight([0.986, 0.0, 0.15], EX, EY);
    (m, [u0, u1], [2.122, 0.0, 0.15])
}

#[test]
fn chained_add_arm_latches_to_the_leader_end() {
    let s = scenario(2, DEFAULT_AXES);
    let w = World::new(&s);
    let (m, poses, b) = chained_arm();
    let nb = knot(&s, &w, &m, &poses, b);
    let x = point(&nb, &poses, b);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= TOL, "{f:?}: {v:?}");
    }
    // u1 (and the box) 1 cm off in z: its base leaves u0's tip by 0.01.
    let mut moved = poses;
    for j in 0..FRAMES {
        moved[1].points[j][2] += 0.01;
    }
    let x = point(&nb, &moved, add(b, [0.0, 0.0, 0.01]));
    let v = violations(&nb, &x);
    assert_close(fam(&v, Family::Latching), 0.01, "chain end 1 cm off");
    assert!(fam(&v, Family::Kinematics) <= TOL);
}

// ---------------------------------------------------------------- Jacobian rank

/// Rank of a dense matrix by Gaussian elimination with full pivoting.
fn rank(mut a: Vec<Vec<f64>>, tol: f64) -> usize {
    let rows = a.len();
    let cols = if rows == 0 { 0 } else { a[0].len() };
    let mut r = 0;
    let mut used_col = vec![false; cols];
    while r < rows {
        // Largest remaining entry.
        let (mut bi, mut bj, mut best) = (0, 0, 0.0f64);
        for (i, row) in a.iter().enumerate().skip(r) {
            for (j, &v) in row.iter().enumerate() {
                if !used_col[j] && v.abs() > best {
                    (bi, bj, best) = (i, j, v.abs());
                }
            }
        }
        if best <= tol {
            break;
        }
        a.swap(r, bi);
        used_col[bj] = true;
        let pivot = a[r][bj];
        for i in r + 1..rows {
            let f = a[i][bj] / pivot;
            if f != 0.0 {
                for j in 0..cols {
                    a[i][j] -= f * a[r][j];
                }
            }
        }
        r += 1;
    }
    r
}

/// (rows, rank) of the Jacobian of the equality rows of `families` at x,
/// over the free (not fixed) variables, as the NLP backend sees them (after
/// `CompiledNlp::new` substitutes fixed variables and drops constant rows).
fn jacobian_rank(model: &NlpModel, x: &[f64], families: &[Family]) -> (usize, usize) {
    let mut m = model.clone();
    m.rows
        .retain(|r| r.lower == r.upper && families.iter().any(|f| f.index() == r.family));
    m.initial = x.to_vec();
    m.objective = Expr::zero();
    let c = CompiledNlp::new(&m);
    let xf: Vec<f64> = c.free.iter().map(|&i| x[i]).collect();
    let (jr, jc) = c.jacobian_structure();
    let mut vals = vec![0.0; jr.len()];
    c.jacobian_values(&xf, &mut vals);
    let mut dense = vec![vec![0.0; c.num_variables()]; c.num_constraints()];
    for k in 0..jr.len() {
        dense[jr[k]][jc[k]] += vals[k];
    }
    (c.num_constraints(), rank(dense, 1e-9))
}

#[test]
fn rank_helper_detects_dependent_rows() {
    let full = vec![vec![1.0, 2.0, 0.0], vec![0.0, 1.0, 1.0]];
    assert_eq!(rank(full, 1e-9), 2);
    let dependent = vec![
        vec![1.0, 2.0, 0.0],
        vec![0.0, 1.0, 1.0],
        vec![1.0, 3.0, 1.0],
    ];
    assert_eq!(rank(dependent, 1e-9), 2);
}

#[test]
fn kinematics_jacobian_has_full_row_rank_for_a_free_unit() {
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let x0 = unit([1.0, 0.3, 0.2]);
    let z0 = unit(cross(x0, [0.2, 1.0, -0.4]));
    let pose = from_joints(
        [0.3, -0.8, 0.0],
        x0,
        z0,
        DEFAULT_TWIST,
        [0.0, 0.5, -0.9, 1.2, 0.35, 0.0],
    );
    let nb = knot(&s, &w, &free_unit_knot(&s), &[pose], BOX_AWAY);
    let x = point(&nb, &[pose], BOX_AWAY);
    assert!(fam(&violations(&nb, &x), Family::Kinematics) <= 1e-12);
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics]);
    // 21 position rows + ‖x‖ = 1 for x0, x2..x5 and ‖z0‖ = 1 + x·z = 0 for
    // the 5 distinct (x, z) pairs: 32 rows.
    assert_eq!(rows, 32);
    assert_eq!(r, rows, "kinematics rows are dependent");
    // Also at the straight pose along +x.
    let pose = straight([0.2, -0.6, 0.0], EX, EZ);
    let x = point(&nb, &[pose], BOX_AWAY);
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics]);
    assert_eq!(
        r, rows,
        "kinematics rows are dependent at the straight pose"
    );
}

#[test]
fn kinematics_jacobian_has_full_row_rank_with_a_middle_twist() {
    let s = scenario(2, MIDDLE_TWIST);
    let w = World::new(&s);
    let twist = [true, false, true, false, false, true];
    let x0 = unit([1.0, -0.2, 0.3]);
    let z0 = unit(cross(x0, [0.1, 0.3, 1.0]));
    let a = from_joints(
        [0.3, -0.8, 0.0],
        x0,
        z0,
        twist,
        [0.0, 0.4, 0.8, -0.6, 0.9, 0.0],
    );
    let b = from_joints(
        [0.5, 0.6, 0.0],
        EX,
        EZ,
        twist,
        [0.0, -0.3, 1.1, 0.7, -0.4, 0.0],
    );
    let nb = knot(&s, &w, &free_unit_knot(&s), &[a, b], BOX_AWAY);
    let x = point(&nb, &[a, b], BOX_AWAY);
    assert!(fam(&violations(&nb, &x), Family::Kinematics) <= 1e-12);
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics]);
    assert_eq!(r, rows, "kinematics rows are dependent");
}

#[test]
fn latched_arm_jacobian_has_full_row_rank_with_skew_ends() {
    // Base on w1 (x_0 = +x), tip on the box's +y face (x_6 = −y): joint 5
    // bends −90°; frame 7 = (0.862, −0.124, 0.15) is the +y face anchor of a
    // box centred at (0.862, −0.274, 0.15).
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let pose = from_joints(
        W1,
        EX,
        EZ,
        DEFAULT_TWIST,
        [0.0, 0.0, 0.0, 0.0, -std::f64::consts::FRAC_PI_2, 0.0],
    );
    let tip = pose.points[7];
    assert!((tip[0] - 0.862).abs() < 1e-12 && (tip[1] + 0.124).abs() < 1e-12);
    let b = [0.862, -0.274, 0.15];
    let mut m = modes(&[UnitMode::Arm], BoxMode::Manipulated);
    m.wall = vec![(0, End::Base, 0)];
    m.box_anchor = vec![(0, End::Tip, 0, 2, ContactKind::Arm)];
    let nb = knot(&s, &w, &m, &[pose], b);
    let x = point(&nb, &[pose], b);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= TOL, "{f:?}: {v:?}");
    }
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics, Family::Latching]);
    assert_eq!(r, rows, "kinematics + latching rows are dependent");
}

#[test]
fn latched_arm_jacobian_has_full_row_rank_with_parallel_ends() {
    // The common arm: wall normal +x, box's −x face, so both latched end
    // links are along +x (x_0 and x_6 fixed to the same vector). A bent
    // pose: joints 2–5 bend +0.4, −0.8, +0.8, −0.4 rad in the plane z = +z
    // (net 0, so link 6 ends along +x again); the box sits at the tip.
    let s = scenario(1, DEFAULT_AXES);
    let w = World::new(&s);
    let pose = from_joints(W1, EX, EZ, DEFAULT_TWIST, [0.0, 0.4, -0.8, 0.8, -0.4, 0.0]);
    for c in 0..3 {
        assert!((pose.axes[6][c] - EX[c]).abs() < 1e-12);
    }
    let b = add(pose.points[7], [0.15, 0.0, 0.0]);
    let mut m = modes(&[UnitMode::Arm], BoxMode::Manipulated);
    m.wall = vec![(0, End::Base, 0)];
    m.box_anchor = vec![(0, End::Tip, 0, 1, ContactKind::Arm)];
    let nb = knot(&s, &w, &m, &[pose], b);
    let x = point(&nb, &[pose], b);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= 1e-12, "{f:?}: {v:?}");
    }
    // With x_0 and x_6 both fixed to +x the model's rows x_0·z = 0 and
    // x_6·z = 0 are the same linear row z_x = 0; what the NLP backend sees
    // (the compiled problem) must hold it once.
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics, Family::Latching]);
    assert_eq!(
        r, rows,
        "kinematics + latching rows are dependent (parallel latched ends)"
    );
    let (rows, r) = jacobian_rank(&nb.model, &x, &ALL_EQUALITIES);
    assert_eq!(
        r, rows,
        "the knot's equality rows are dependent (parallel latched ends)"
    );

    // Anti-parallel ends: base on the box's +x face (x_0 = +x), tip on w1
    // (x_6 = −x). Joints 2 and 4 bend +90° about +z: links 2–3 along +y,
    // links 4–6 along −x, so frame 7 = frame 0 + (0.124 − 0.454, 0.408, 0).
    // Frame 7 = w1 puts frame 0 at (0.33, −0.408, 0.15), the +x face anchor
    // of a box centred at (0.18, −0.408, 0.15).
    let half_pi = std::f64::consts::FRAC_PI_2;
    let pose = from_joints(
        [0.33, -0.408, 0.15],
        EX,
        EZ,
        DEFAULT_TWIST,
        [0.0, half_pi, 0.0, half_pi, 0.0, 0.0],
    );
    for c in 0..3 {
        assert!(
            (pose.points[7][c] - W1[c]).abs() < 1e-12,
            "tip at w1: {:?}",
            pose.points[7]
        );
    }
    let b = [0.18, -0.408, 0.15];
    let mut m = modes(&[UnitMode::Arm], BoxMode::Manipulated);
    m.wall = vec![(0, End::Tip, 0)];
    m.box_anchor = vec![(0, End::Base, 0, 0, ContactKind::Arm)];
    let nb = knot(&s, &w, &m, &[pose], b);
    let x = point(&nb, &[pose], b);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= 1e-12, "{f:?}: {v:?}");
    }
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics, Family::Latching]);
    assert_eq!(
        r, rows,
        "kinematics + latching rows are dependent (anti-parallel latched ends)"
    );
    let (rows, r) = jacobian_rank(&nb.model, &x, &ALL_EQUALITIES);
    assert_eq!(
        r, rows,
        "the knot's equality rows are dependent (anti-parallel latched ends)"
    );
}

/// Every family: `jacobian_rank` keeps only their equality rows.
const ALL_EQUALITIES: [Family; Family::ALL.len()] = Family::ALL;

/// Four legs, one per side face, each the same leg turned about the
/// vertical through the box centre. A leg stands on its base (the foot, on
/// the floor z = 0), rises along +z and bends by 0.3, 0.5, 0.4 and
/// π/2 − 1.2 rad (net 90°) about z = n × (+z) so that its tip link runs
/// along −n into the face anchor p_B + 0.15·n. With D = frame 7 − frame 0
/// the box centre is at height D_z and the foot at p_B + 0.15·n − D.
/// Leg l latches face l (forces keyed (box 0, face l, unit l)).
fn quadruped() -> (StepModes, Vec<Pose>, V3) {
    let up = EZ;
    let angles = [0.0, 0.3, 0.5, 0.4, std::f64::consts::FRAC_PI_2 - 1.2, 0.0];
    let normals = [EX, [-1.0, 0.0, 0.0], EY, [0.0, -1.0, 0.0]];
    let probe = from_joints([0.0; 3], up, cross(normals[0], up), DEFAULT_TWIST, angles);
    let b = [1.2, 0.0, probe.points[7][2]];
    let mut legs = Vec::new();
    for n in normals {
        let z = cross(n, up);
        let rel = from_joints([0.0; 3], up, z, DEFAULT_TWIST, angles);
        let foot = add(add(b, scale(n, 0.15)), scale(rel.points[7], -1.0));
        assert!(foot[2].abs() < 1e-12);
        let leg = from_joints(foot, up, z, DEFAULT_TWIST, angles);
        for c in 0..3 {
            assert!((leg.axes[6][c] + n[c]).abs() < 1e-12, "tip link along −n");
        }
        legs.push(leg);
    }
    let mut m = modes(&[UnitMode::Leg; 4], BoxMode::QuadrupedBody);
    m.ground_contact = vec![[true, false]; 4];
    m.box_anchor = (0..4)
        .map(|l| (l, End::Tip, 0, l, ContactKind::Leg))
        .collect();
    (m, legs, b)
}

#[test]
fn quadruped_knot_equalities_have_full_row_rank() {
    let s = scenario(4, DEFAULT_AXES);
    let w = World::new(&s);
    let (m, legs, b) = quadruped();
    let nb = knot(&s, &w, &m, &legs, b);
    let x = point(&nb, &legs, b);
    let v = violations(&nb, &x);
    for f in [
        Family::Kinematics,
        Family::Latching,
        Family::Regions,
        Family::Moments,
        Family::Bounds,
    ] {
        assert!(fam(&v, f) <= 1e-12, "{f:?}: {v:?}");
    }
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics, Family::Latching]);
    assert_eq!(
        r, rows,
        "kinematics + latching rows of a quadruped are dependent"
    );
    let (rows, r) = jacobian_rank(&nb.model, &x, &ALL_EQUALITIES);
    assert_eq!(
        r, rows,
        "the equality rows of a quadruped knot are dependent"
    );
}

#[test]
fn friction_pyramid_counts_a_sideways_leg_force_by_its_size() {
    // The friction cone f_x² + f_y² ≤ μ² f_z² of a standing leg measures a
    // force off its cone by its square; polish adds the cone's outer
    // pyramid |f_x|, |f_y| ≤ μ f_z, which measures it in newtons, as the
    // checker does. Leg 0 pushes 2e-5 N sideways with no normal force.
    let s = scenario(4, DEFAULT_AXES);
    let w = World::new(&s);
    let (m, legs, b) = quadruped();
    let mu = s.limits.friction;
    let forces_violation = |pyramid: bool, f: V3| {
        let mut nb = NlpBuilder::new(&s, &w);
        nb.friction_pyramid = pyramid;
        nb.add_knot(T, &m, &guess(&legs, b));
        let mut x = point(&nb, &legs, b);
        let fv = nb.knots[0].forces[&(0, 0, 0)];
        for c in 0..3 {
            x[fv[c].index()] = f[c];
        }
        fam(&violations(&nb, &x), Family::Forces)
    };
    let off_cone = [2e-5, 0.0, 0.0];
    let cone_only = forces_violation(false, off_cone);
    assert!(
        (cone_only - 4e-10).abs() < 1e-15,
        "the cone alone measures 2e-5 N as its square: {cone_only:e}"
    );
    let with_pyramid = forces_violation(true, off_cone);
    assert!(
        (with_pyramid - 2e-5).abs() < 1e-15,
        "the pyramid measures 2e-5 N as 2e-5: {with_pyramid:e}"
    );
    // The pyramid is outside the cone: a force on the cone's edge, half
    // way between the pyramid's faces, breaks neither.
    let fz = 3.0;
    let side = mu * fz / 2f64.sqrt();
    for pyramid in [false, true] {
        let v = forces_violation(pyramid, [side, -side, fz]);
        assert!(v <= 1e-12, "pyramid {pyramid}: a force on the cone: {v:e}");
    }
}

#[test]
fn chained_arm_jacobian_has_full_row_rank() {
    // u0 from w1 bends in a plane tilted about +x (bend axis ⊥ x_0 = +x),
    // net −0.3 rad, so its tip link d points up and sideways; u1 continues
    // from u0's tip (x_F = x_L = d) and bends about z1 = d × (+x)/‖·‖ — a
    // different plane — by a net angle φ = ∠(d, +x), so that its last link
    // ends along +x into the box's −x face.
    let s = scenario(2, DEFAULT_AXES);
    let w = World::new(&s);
    let u0 = from_joints(
        W1,
        EX,
        unit([0.0, -0.5, 1.0]),
        DEFAULT_TWIST,
        [0.0, 0.5, -0.4, 0.2, -0.6, 0.0],
    );
    let d = u0.axes[6];
    let z1 = unit(cross(d, EX));
    let phi = dot(cross(d, EX), z1).atan2(dot(d, EX));
    let u1 = from_joints(
        u0.points[7],
        d,
        z1,
        DEFAULT_TWIST,
        [0.0, 0.7, -0.5, phi - 0.9, 0.7, 0.0],
    );
    for c in 0..3 {
        assert!(
            (u1.axes[6][c] - EX[c]).abs() < 1e-9,
            "u1 ends along +x: {:?}",
            u1.axes[6]
        );
    }
    let b = add(u1.points[7], [0.15, 0.0, 0.0]);
    let (m, _, _) = chained_arm();
    let nb = knot(&s, &w, &m, &[u0, u1], b);
    let x = point(&nb, &[u0, u1], b);
    let v = violations(&nb, &x);
    for f in [Family::Kinematics, Family::Latching, Family::Bounds] {
        assert!(fam(&v, f) <= 1e-9, "{f:?}: {v:?}");
    }
    let (rows, r) = jacobian_rank(&nb.model, &x, &[Family::Kinematics, Family::Latching]);
    assert_eq!(
        r, rows,
        "kinematics + latching rows of a chained arm are dependent"
    );
}

proptest::proptest! {
    /// The joint speed rows' cos θ_k and sin θ_k (`joint_cos_sin`, from the
    /// link vectors polish carries) give the angle the checker recovers
    /// from the frames, for every joint the vectors carry (2–5; the
    /// twists next to the latches are gauge-fixed).
    #[test]
    fn joint_cos_sin_gives_the_recovered_joint_angle(
        angles in proptest::array::uniform6(-3.1f64..3.1),
        yaw in -3.1f64..3.1,
    ) {
        use limms::formulation::nlp::joint_cos_sin;
        use limms::motion::joint_angles::{forward_kinematics, recover_joint_angles, Pose};
        let robot = limms::scenario::Robot::default();
        let mut angles = angles;
        angles[0] = 0.0;
        angles[5] = 0.0;
        let (c, s) = (yaw.cos(), yaw.sin());
        let base = Pose {
            position: [0.3, -0.2, 0.4],
            rotation: [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        };
        let frames = forward_kinematics(&robot, &base, &angles);
        let column = |k: usize, i: usize| std::array::from_fn(|r| frames[k].rotation[r][i]);
        let x: [V3; LINKS] = std::array::from_fn(|k| column(k, 0));
        let z: [V3; LINKS] = std::array::from_fn(|k| column(k, 2));
        let recovered = recover_joint_angles(&robot, &frames).unwrap().angles;
        for k in 2..LINKS - 1 {
            let (cos, sin, _) = joint_cos_sin(robot.joint_axes[k - 1], k, &x, &z).unwrap();
            let err = (sin.atan2(cos) - recovered[k - 1] + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            proptest::prop_assert!(err.abs() < 1e-9, "joint {k}: {err}");
        }
        proptest::prop_assert!(joint_cos_sin(robot.joint_axes[0], 1, &x, &z).is_none());
    }
}
