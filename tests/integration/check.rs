//! Tests of the independent plan checker on hand-computed fixture plans.
//!
//! Fixture A (T = 2, Δt = 1 s; every number below is computed by hand):
//! - regions: "floor" (ground) x ∈ [0, 2], y ∈ [−1, 1], z ∈ [0, 2.5] and
//!   "bay" (ground) x ∈ [1.2, 2] (only used to mis-name the box's region);
//! - wall anchor w1 at (0, 0, 0.15), normal +x (the wall is the plane x = 0);
//! - a 0.5 kg, 0.3 m box starting at (1.136, 0, 0.15): resting on the floor,
//!   its −x face (face 1, offset (−0.15, 0, 0)) is at x = 0.986;
//! - one unit, default robot: links 0.05 0.074 0.33 0.078 0.33 0.074 0.05, so
//!   the frames of a straight unit sit at 0, 0.05, 0.124, 0.454, 0.532, 0.862,
//!   0.936, 0.986 m from the base; joint axes twist bend bend bend bend twist;
//! - start region x ∈ [0, 1.2], y ∈ [−1.2, −0.3], z ∈ [0, 0.5] (it reaches
//!   past the floor region at y < −1 so that "outside every region" can be
//!   tested without leaving the start region).
//!
//! Knot 0: the unit is free, lying straight along +x on the floor at y = −0.5,
//! z = 0, base at x = 0.1, identity rotations; the box is stable at its start.
//! Knot 1: the unit is an arm, straight along +x at y = 0, z = 0.15, from the
//! wall anchor (base, outward −x = −normal) to the box's −x face (tip, outward
//! +x = −FACE_NORMALS[1]); the box is manipulated and at rest. Its arm force is
//! f = (0, 0, m·g) = (0, 0, 0.5 · 9.81) = (0, 0, 4.905) N and the latch moment
//! τ = −(o × f) = −((−0.15, 0, 0) × (0, 0, 4.905)) = −(0, 0.73575, 0)
//! = (0, −0.73575, 0) N·m (‖τ‖ = 0.736 ≤ 5, ‖f‖ = 4.905 ≤ 20).
//! Dynamics 0 → 1: the box is stable at knot 0 and carries no force, so
//! a = 0, v⁻ = 0 and p[1] = p[0], v[1] = 0 (manipulated: v[1] = v⁻).
//! Speed 0 → 1: every frame moves by √(0.1² + 0.5² + 0.15²) = 0.532 m ≤ 4 m/s·1 s.

use std::collections::BTreeMap;

use limms::check::{check_plan, overlap_depth, FAMILIES};
use limms::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use limms::output::plan::*;
use limms::scenario::Scenario;

const TOL: f64 = 1e-6;
const LINKS: [f64; 7] = [0.05, 0.074, 0.33, 0.078, 0.33, 0.074, 0.05];
const MG: f64 = 0.5 * 9.81;

type V3 = [f64; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Distances of the 8 frames from the base along a straight chain.
fn arc() -> [f64; 8] {
    let mut s = [0.0; 8];
    for j in 0..7 {
        s[j + 1] = s[j] + LINKS[j];
    }
    s
}

/// Rotation (rows) with columns x (link axis), y = z × x, z (bend axis).
fn rotation(x: V3, z: V3) -> [[f64; 3]; 3] {
    let y = cross(z, x);
    [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
}

/// A straight unit from `base` along unit vector `x`, bend axis `z`.
fn straight(base: V3, x: V3, z: V3) -> Vec<Frame> {
    let r = rotation(x, z);
    arc()
        .iter()
        .map(|s| Frame {
            position: [base[0] + s * x[0], base[1] + s * x[1], base[2] + s * x[2]],
            rotation: r,
        })
        .collect()
}

fn scenario_toml(
    horizon: usize,
    dt: &str,
    units: usize,
    start_region: &str,
    box_start: V3,
    goal: &str,
    extra: &str,
) -> String {
    format!(
        r#"
name = "check-fixture"
horizon = {horizon}
dt = {dt}

{extra}

[[regions]]
name = "floor"
kind = "ground"
min = [0.0, -1.0, 0.0]
max = [2.0, 1.0, 2.5]

[[regions]]
name = "bay"
kind = "ground"
min = [1.2, -1.0, 0.0]
max = [2.0, 1.0, 2.5]

[[anchors]]
name = "w1"
position = [0.0, 0.0, 0.15]
normal = [1.0, 0.0, 0.0]
surface = "wall"

[[boxes]]
name = "box"
mass = 0.5
start = [{}, {}, {}]

[boxes.goal]
{goal}
mode = "any"

[units]
count = {units}

[units.start_region]
{start_region}
"#,
        box_start[0], box_start[1], box_start[2]
    )
}

fn scenario_a(horizon: usize, extra: &str) -> Scenario {
    let text = scenario_toml(
        horizon,
        "1.0",
        1,
        "min = [0.0, -1.2, 0.0]\nmax = [1.2, -0.3, 0.5]",
        [1.136, 0.0, 0.15],
        "min = [0.9, -0.3, 0.0]\nmax = [1.4, 0.3, 0.5]",
        extra,
    );
    Scenario::from_toml(&text, "fixture").expect("fixture scenario is valid")
}

fn envelope(scenario: Scenario, steps: Vec<Step>) -> Plan {
    Plan {
        schema_version: SCHEMA_VERSION,
        limms_version: "test".into(),
        complete: true,
        stopped_early: None,
        scenario,
        steps,
        admm: AdmmSection {
            iterations: Vec::new(),
            converged: true,
        },
        polish: PolishSection {
            status: "fixture".into(),
            max_violation_before: 0.0,
            max_violation_after: 0.0,
            violation_before: BTreeMap::new(),
            violation_after: BTreeMap::new(),
            iterations: 0,
            coupled_from: None,
            joint_speed_enforced: false,
            joint_torque_enforced: false,
            blocked_by: None,
        },
        stats: Stats {
            mip_solver: String::new(),
            nlp_solver: String::new(),
            mip_continuous: 0,
            mip_binary: 0,
            mip_rows: 0,
            nlp_variables: 0,
            nlp_equalities: 0,
            nlp_inequalities: 0,
            mip_seconds: 0.0,
            nlp_seconds: 0.0,
            polish_seconds: 0.0,
            total_seconds: 0.0,
            time_limits_hit: Default::default(),
        },
        check: CheckReport {
            passed: false,
            max_violation: 0.0,
            tolerance: TOL,
            families: Vec::new(),
            executability: None,
        },
    }
}

const BOX_START: V3 = [1.136, 0.0, 0.15];
const X: V3 = [1.0, 0.0, 0.0];
const Z: V3 = [0.0, 0.0, 1.0];

fn box_at(position: V3, mode: BoxMode) -> BoxState {
    BoxState {
        position,
        velocity: [0.0; 3],
        mode,
        region: "floor".into(),
    }
}

fn free_unit(frames: Vec<Frame>) -> UnitState {
    UnitState {
        mode: UnitMode::Free,
        frames,
        connections: Vec::new(),
        ground_contact: vec![EndName::Base],
    }
}

fn arm_unit() -> UnitState {
    UnitState {
        mode: UnitMode::Arm,
        frames: straight([0.0, 0.0, 0.15], X, Z),
        connections: vec![
            Connection {
                end: EndName::Base,
                to: Target::WallAnchor { anchor: 0 },
            },
            Connection {
                end: EndName::Tip,
                to: Target::BoxAnchor {
                    box_index: 0,
                    face: 1,
                    contact: ContactKind::Arm,
                },
            },
        ],
        ground_contact: Vec::new(),
    }
}

/// The arm's force on face 1 and the latch moment balancing it: τ = −(o × f).
fn arm_force(f: V3) -> ContactForce {
    let o = [-0.15, 0.0, 0.0];
    let m = cross(o, f);
    ContactForce {
        box_index: 0,
        face: 1,
        unit: 0,
        kind: ContactKind::Arm,
        force: f,
        latch_moment: Some([-m[0], -m[1], -m[2]]),
    }
}

fn knot0() -> Step {
    Step {
        index: 0,
        time: 0.0,
        dt: Some(1.0),
        boxes: vec![box_at(BOX_START, BoxMode::Stable)],
        units: vec![free_unit(straight([0.1, -0.5, 0.0], X, Z))],
        forces: Vec::new(),
        sub_knot: None,
    }
}

fn knot_held(index: usize, dt: Option<f64>) -> Step {
    Step {
        index,
        time: index as f64,
        dt,
        boxes: vec![box_at(BOX_START, BoxMode::Manipulated)],
        units: vec![arm_unit()],
        forces: vec![arm_force([0.0, 0.0, MG])],
        sub_knot: None,
    }
}

/// Fixture A.
fn plan_a() -> Plan {
    envelope(scenario_a(2, ""), vec![knot0(), knot_held(1, None)])
}

/// Fixture A held for one more knot (T = 3): knot 2 equals knot 1; the arm's
/// force balances gravity exactly (a = 4.905/0.5 − 9.81 = 0) so the box stays.
fn plan_hold3(extra: &str) -> Plan {
    envelope(
        scenario_a(3, extra),
        vec![knot0(), knot_held(1, Some(1.0)), knot_held(2, None)],
    )
}

/// T = 4: the box is set down at knot 2 (stable again; it never moved: a = 0
/// during step 1), where the arm is still latched, carrying no force, since
/// the force of knot 1 acts until knot 2; at knot 3 the arm has let go and
/// the unit is back at its knot-0 pose.
fn plan_release4(extra: &str) -> Plan {
    let mut k2 = knot_held(2, Some(1.0));
    k2.boxes[0].mode = BoxMode::Stable;
    k2.forces.clear();
    let mut k3 = knot0();
    k3.index = 3;
    k3.time = 3.0;
    k3.dt = None;
    envelope(
        scenario_a(4, extra),
        vec![knot0(), knot_held(1, Some(1.0)), k2, k3],
    )
}

fn failed(r: &CheckReport) -> Vec<&str> {
    r.families
        .iter()
        .filter(|f| !f.passed)
        .map(|f| f.family.as_str())
        .collect()
}

fn family<'a>(r: &'a CheckReport, name: &str) -> &'a FamilyCheck {
    r.families
        .iter()
        .find(|f| f.family == name)
        .expect("family present")
}

fn assert_passes(p: &Plan) {
    let r = check_plan(p, TOL);
    assert!(r.passed, "expected a passing plan, got {:#?}", r.families);
    assert!(r.max_violation <= TOL);
}

fn assert_only(p: &Plan, expected: &[&str]) -> CheckReport {
    let r = check_plan(p, TOL);
    assert_eq!(failed(&r), expected, "families: {:#?}", r.families);
    assert!(!r.passed);
    r
}

#[test]
fn fixture_passes_every_family_in_order() {
    let p = plan_a();
    let r = check_plan(&p, TOL);
    let names: Vec<&str> = r.families.iter().map(|f| f.family.as_str()).collect();
    assert_eq!(names, FAMILIES);
    assert_eq!(
        names,
        [
            "structure",
            "logic",
            "initial",
            "kinematics",
            "latching",
            "regions",
            "collision",
            "forces",
            "moments",
            "dynamics",
            "landing",
            "path",
            "contact_path",
            "speed",
            "goal",
            "rest"
        ]
    );
    for f in &r.families {
        assert!(f.passed && f.max_violation <= TOL, "{f:?}");
    }
    assert!(r.passed);
    assert_eq!(r.tolerance, TOL);
    // The tip touches the box face exactly: margin 0 passes.
    assert!(family(&r, "collision").max_violation <= 1e-12);
}

#[test]
fn fixture_survives_json_round_trip_with_documented_tags() {
    let p = plan_a();
    let text = serde_json::to_string_pretty(&p).unwrap();
    let back: Plan = serde_json::from_str(&text).unwrap();
    // serde_json's default float parser may change the last bit (0.962 →
    // 0.9620000000000001), so compare numbers to 1e-12 and the rest exactly.
    assert_eq!(back.scenario, p.scenario);
    for (a, b) in back.steps.iter().zip(&p.steps) {
        assert_eq!(
            (a.index, a.dt, a.forces.len()),
            (b.index, b.dt, b.forces.len())
        );
        for (ua, ub) in a.units.iter().zip(&b.units) {
            assert_eq!(
                (ua.mode, &ua.connections, &ua.ground_contact),
                (ub.mode, &ub.connections, &ub.ground_contact)
            );
            for (fa, fb) in ua.frames.iter().zip(&ub.frames) {
                for k in 0..3 {
                    assert!((fa.position[k] - fb.position[k]).abs() < 1e-12);
                }
            }
        }
    }
    assert!(check_plan(&back, TOL).passed);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["schema_version"], 1);
    let k1 = &v["steps"][1];
    assert_eq!(k1["dt"], serde_json::Value::Null);
    assert_eq!(k1["boxes"][0]["mode"], "manipulated");
    assert_eq!(k1["units"][0]["mode"], "arm");
    let c = &k1["units"][0]["connections"];
    assert_eq!(c[0]["end"], "base");
    assert_eq!(c[0]["to"]["kind"], "wall_anchor");
    assert_eq!(c[0]["to"]["anchor"], 0);
    assert_eq!(c[1]["to"]["kind"], "box_anchor");
    assert_eq!(c[1]["to"]["box"], 0);
    assert_eq!(c[1]["to"]["face"], 1);
    assert_eq!(c[1]["to"]["contact"], "arm");
    assert_eq!(k1["forces"][0]["box"], 0);
    assert_eq!(k1["forces"][0]["kind"], "arm");
    assert_eq!(v["steps"][0]["units"][0]["ground_contact"][0], "base");
    assert_eq!(
        v["steps"][0]["units"][0]["frames"][0]["rotation"][0][0],
        1.0
    );
    let unit_target = serde_json::to_value(Target::Unit {
        unit: 2,
        end: EndName::Tip,
    })
    .unwrap();
    assert_eq!(
        unit_target,
        serde_json::json!({"kind": "unit", "unit": 2, "end": "tip"})
    );
    assert_eq!(serde_json::to_value(UnitMode::AddArm).unwrap(), "add_arm");
    assert_eq!(
        serde_json::to_value(BoxMode::QuadrupedBody).unwrap(),
        "quadruped_body"
    );
}

#[test]
fn moved_box_fails_dynamics_and_latching() {
    let mut p = plan_a();
    p.steps[1].boxes[0].position[2] += 0.05;
    let r = assert_only(&p, &["latching", "dynamics"]);
    assert!((family(&r, "dynamics").max_violation - 0.05).abs() < 1e-9);
    assert!((family(&r, "latching").max_violation - 0.05).abs() < 1e-9);
    assert!(
        family(&r, "dynamics").worst.contains("box 0"),
        "{}",
        family(&r, "dynamics").worst
    );
}

#[test]
fn broken_link_length_fails_kinematics() {
    let mut p = plan_a();
    // Frame 3 of the arm 1 mm up: links 2 and 3 change length and direction.
    p.steps[1].units[0].frames[3].position[2] += 0.001;
    let r = assert_only(&p, &["kinematics"]);
    let k = family(&r, "kinematics");
    assert!(k.max_violation > 5e-4 && k.max_violation < 2e-3, "{k:?}");
    assert!(k.worst.starts_with("knot 1, unit 0, link"), "{}", k.worst);
}

#[test]
fn wrong_scenario_link_length_names_both_lengths() {
    let mut p = plan_a();
    p.scenario.robot.link_lengths[2] = 0.3312;
    let r = check_plan(&p, TOL);
    let k = family(&r, "kinematics");
    assert!(!k.passed);
    assert!((k.max_violation - 0.0012).abs() < 1e-9, "{k:?}");
    assert!(
        k.worst.contains("unit 0, link 2: length 0.33 vs 0.3312"),
        "{}",
        k.worst
    );
}

#[test]
fn non_orthonormal_rotation_fails_kinematics() {
    let mut p = plan_a();
    // Scale frame 3's rotation by 1.01 (frames 2–4 share the bend axis, which
    // now differs by 0.01, and link 3's direction is 1 % too long).
    for row in p.steps[0].units[0].frames[3].rotation.iter_mut() {
        for x in row.iter_mut() {
            *x *= 1.01;
        }
    }
    let r = assert_only(&p, &["kinematics"]);
    // |RᵀR − I| = 1.01² − 1 = 0.0201 and det R − 1 = 1.01³ − 1 = 0.030301.
    let k = family(&r, "kinematics");
    assert!((k.max_violation - 0.030301).abs() < 1e-9, "{k:?}");
    assert!(
        k.worst.contains("knot 0, unit 0, frame 3: det"),
        "{}",
        k.worst
    );
}

#[test]
fn reflected_rotation_fails_kinematics() {
    let mut p = plan_a();
    for f in p.steps[0].units[0].frames.iter_mut() {
        for row in f.rotation.iter_mut() {
            row[1] = -row[1]; // y = −(z × x): orthonormal, det −1
        }
    }
    let r = assert_only(&p, &["kinematics"]);
    assert!((family(&r, "kinematics").max_violation - 2.0).abs() < 1e-12);
    assert!(family(&r, "kinematics").worst.contains("det"));
}

#[test]
fn force_of_25_newton_fails_forces() {
    let mut p = plan_a();
    // Still balanced in moment (τ = −(o × f) = (0, −3.75, 0), ‖τ‖ ≤ 5), so
    // the force bound is broken, 25 − 20 = 5 N, and, at the last knot, the
    // box is no longer held at rest: 25 − 4.905 = 20.095 N too much.
    p.steps[1].forces[0] = arm_force([0.0, 0.0, 25.0]);
    let r = assert_only(&p, &["forces", "rest"]);
    assert!((family(&r, "forces").max_violation - 5.0).abs() < 1e-12);
    assert!((family(&r, "rest").max_violation - 20.095).abs() < 1e-9);
}

#[test]
fn unbalanced_latch_moment_fails_moments() {
    let mut p = plan_a();
    p.steps[1].forces[0].latch_moment = Some([0.0, 0.0, 0.0]);
    let r = assert_only(&p, &["moments"]);
    assert!((family(&r, "moments").max_violation - 0.73575).abs() < 1e-12);
}

#[test]
fn missing_latch_moment_or_connection_fails_forces() {
    let mut p = plan_a();
    p.steps[1].forces[0].latch_moment = None;
    assert!(failed(&check_plan(&p, TOL)).contains(&"forces"));
    let mut p = plan_a();
    p.steps[1].forces[0].face = 0; // no connection on face 0
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"forces"));
    assert_eq!(family(&r, "forces").max_violation, f64::INFINITY);
}

#[test]
fn box_in_wrongly_named_region_fails_regions() {
    let mut p = plan_a();
    // "bay" starts at x = 1.2; the box spans x ∈ [0.986, 1.286]: a corner is
    // 1.2 − 0.986 = 0.214 m outside it.
    p.steps[1].boxes[0].region = "bay".into();
    let r = assert_only(&p, &["regions"]);
    assert!((family(&r, "regions").max_violation - 0.214).abs() < 1e-9);
    assert!(family(&r, "regions").worst.contains("box 0"));
}

#[test]
fn unit_outside_every_region_fails_regions() {
    let mut p = plan_a();
    // Knot 0 at y = −1.05: inside the start region (y ≥ −1.2), 0.05 m outside
    // the floor region (y ≥ −1).
    p.steps[0].units[0].frames = straight([0.1, -1.05, 0.0], X, Z);
    let r = assert_only(&p, &["regions"]);
    assert!((family(&r, "regions").max_violation - 0.05).abs() < 1e-9);
}

#[test]
fn free_unit_off_the_floor_fails_regions() {
    let mut p = plan_a();
    p.steps[0].units[0].frames = straight([0.1, -0.5, 0.02], X, Z);
    let r = assert_only(&p, &["regions"]);
    assert!((family(&r, "regions").max_violation - 0.02).abs() < 1e-9);
    assert!(
        family(&r, "regions")
            .worst
            .contains("base end on the ground"),
        "{}",
        family(&r, "regions").worst
    );
}

#[test]
fn leg_connection_on_manipulated_box_fails_logic() {
    let mut p = plan_a();
    p.steps[1].units[0].connections[1].to = Target::BoxAnchor {
        box_index: 0,
        face: 1,
        contact: ContactKind::Leg,
    };
    p.steps[1].forces.clear(); // keep `forces`/`moments` out of it
                               // (without its force the box is not held at rest at the last knot)
    let r = assert_only(&p, &["logic", "rest"]);
    assert_eq!(family(&r, "logic").max_violation, 1.0);
    assert!(
        family(&r, "logic").worst.contains("leg"),
        "{}",
        family(&r, "logic").worst
    );
}

#[test]
fn logic_rules_each_break_alone() {
    // Arm without its wall anchor.
    let mut p = plan_a();
    p.steps[1].units[0].connections.remove(0);
    let r = assert_only(&p, &["logic"]);
    assert!(
        family(&r, "logic").worst.contains("wall-anchor"),
        "{}",
        family(&r, "logic").worst
    );
    // A stable box may host no arm (it was not carried the knot before).
    let mut p = plan_a();
    p.steps[1].boxes[0].mode = BoxMode::Stable;
    p.steps[1].forces.clear();
    let r = assert_only(&p, &["logic"]);
    assert!(
        family(&r, "logic").worst.contains("manipulated"),
        "{}",
        family(&r, "logic").worst
    );
    // A manipulated box needs an arm (and, unheld at the last knot, is not
    // at rest).
    let mut p = plan_a();
    p.steps[1].units[0].connections.remove(1);
    p.steps[1].forces.clear();
    let r = assert_only(&p, &["logic", "rest"]);
    assert!(
        family(&r, "logic").worst.contains("no arm holds it"),
        "{}",
        family(&r, "logic").worst
    );
    // A free unit has no connections.
    let mut p = plan_a();
    p.steps[1].units[0].mode = UnitMode::Free;
    p.steps[1].units[0].ground_contact.clear();
    // (free ⇒ base on the floor: the base at z = 0.15 also breaks `regions`)
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"logic"));
    // An add_arm without a root arm.
    let mut p = plan_a();
    p.steps[1].units[0].mode = UnitMode::AddArm;
    p.steps[1].units[0].connections.remove(0);
    let r = assert_only(&p, &["logic"]);
    assert!(
        family(&r, "logic").worst.contains("chain"),
        "{}",
        family(&r, "logic").worst
    );
    // Two connections on one end.
    let mut p = plan_a();
    p.steps[1].units[0].connections[0].end = EndName::Tip;
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"logic"));
    assert!(
        family(&r, "logic").worst.contains("tip end holds 2"),
        "{}",
        family(&r, "logic").worst
    );
}

/// Fixture A with the unit mounted at knot 1 instead of holding: no wall
/// anchor, its tip on the box's −x face as a mount, the box stable, no force.
fn plan_mounted() -> Plan {
    let mut p = plan_a();
    let st = &mut p.steps[1];
    st.units[0].mode = UnitMode::Mounted;
    st.units[0].connections.remove(0);
    st.units[0].connections[0].to = Target::BoxAnchor {
        box_index: 0,
        face: 1,
        contact: ContactKind::Mount,
    };
    st.boxes[0].mode = BoxMode::Stable;
    st.forces.clear();
    p
}

#[test]
fn rule_12_a_stable_box_hosts_mounted_units_only() {
    // Mounted on a stable box: allowed (latched at the face centre, the end
    // link into the face, the box at rest on the floor).
    assert_passes(&plan_mounted());
    // Mounted on a manipulated box: rule 12 (and no arm holds it, so at the
    // last knot nothing holds it at rest).
    let mut p = plan_mounted();
    p.steps[1].boxes[0].mode = BoxMode::Manipulated;
    let r = assert_only(&p, &["logic", "rest"]);
    assert!(
        family(&r, "logic")
            .worst
            .contains("a mount needs a stable box"),
        "{}",
        family(&r, "logic").worst
    );
    // An arm on a stable box (the fixture's arm, box stable): rule 12.
    let mut p = plan_a();
    p.steps[1].boxes[0].mode = BoxMode::Stable;
    p.steps[1].forces.clear();
    let r = assert_only(&p, &["logic"]);
    assert!(
        family(&r, "logic").worst.contains("only mounts allowed")
            || family(&r, "logic").worst.contains("manipulated"),
        "{}",
        family(&r, "logic").worst
    );
    // A mount by a unit in another mode, and a mounted unit with a second
    // connection (its other end is free).
    let mut p = plan_mounted();
    p.steps[1].units[0].mode = UnitMode::Arm;
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"logic"));
    let mut p = plan_mounted();
    let wall = plan_a().steps[1].units[0].connections[0].clone();
    p.steps[1].units[0].connections.insert(0, wall);
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"logic"));
    // A force entry of kind mount is malformed.
    let mut p = plan_mounted();
    let mut f = plan_a().steps[1].forces[0].clone();
    f.kind = ContactKind::Mount;
    f.latch_moment = None;
    p.steps[1].forces.push(f);
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"forces"));
}

#[test]
fn continuity_is_a_minimum_dwell() {
    // T = 3 holding at knots 1 and 2: passes with the default n = 3 (clipped
    // at the horizon).
    assert_passes(&plan_hold3(""));
    // Letting go at knot 3 breaks n = 3 (the connection made at knot 1 must
    // be there at knots 1 to 3) ...
    let r = assert_only(&plan_release4(""), &["logic"]);
    assert!(
        family(&r, "logic").worst.contains("continuity"),
        "{}",
        family(&r, "logic").worst
    );
    // ... and is fine with n = 2.
    assert_passes(&plan_release4("[limits]\ncontinuity = 2"));
}

#[test]
fn unbalanced_force_fails_dynamics() {
    // f = 6 N up on a 0.5 kg box: a = 6/0.5 − 9.81 = 2.19 m/s², so a box that
    // stays put is 2.19/2 = 1.095 m off and 2.19 m/s off.
    let mut p = plan_hold3("");
    p.steps[1].forces[0] = arm_force([0.0, 0.0, 6.0]);
    let r = assert_only(&p, &["dynamics"]);
    assert!(
        (family(&r, "dynamics").max_violation - 2.19).abs() < 1e-9,
        "{:?}",
        family(&r, "dynamics")
    );
}

#[test]
fn dynamics_accepts_the_exact_trapezoid() {
    let mut p = plan_hold3("");
    p.steps[1].forces[0] = arm_force([0.0, 0.0, 6.0]);
    p.steps[2].boxes[0].position[2] = 0.15 + 0.5 * 2.19; // p + ½(v + v⁻)Δt, v⁻ = 2.19
    p.steps[2].boxes[0].velocity = [0.0, 0.0, 2.19];
    let r = check_plan(&p, TOL);
    assert!(
        family(&r, "dynamics").max_violation < 1e-12,
        "{:?}",
        family(&r, "dynamics")
    );
    // (the arm is no longer at the box: latching fails, dynamics holds)
    assert!(failed(&r).contains(&"latching"));
    p.steps[2].boxes[0].velocity = [0.0, 0.0, 2.0];
    assert!((family(&check_plan(&p, TOL), "dynamics").max_violation - 0.19).abs() < 1e-9);
    // A stable box must be at rest; one sliding on at 0.1 m/s also arrives
    // at knot 3 sideways with no speed down, outside the friction cone.
    let mut p = plan_release4("[limits]\ncontinuity = 1");
    p.steps[2].boxes[0].velocity = [0.1, 0.0, 0.0];
    let r = assert_only(&p, &["dynamics", "landing"]);
    assert!((family(&r, "dynamics").max_violation - 0.1).abs() < 1e-12);
    assert!((family(&r, "landing").max_violation - 0.1).abs() < 1e-12);
}

#[test]
fn a_force_needs_its_latch_until_the_next_knot() {
    // Fixture release4 with the arm gone already at knot 2: the 4.905 N of
    // knot 1 would act over step 1 → 2 with no latch at its end.
    let mut p = plan_release4("[limits]\ncontinuity = 1");
    let mut k2 = knot0();
    k2.index = 2;
    k2.time = 2.0;
    p.steps[2] = k2;
    let r = assert_only(&p, &["forces"]);
    let f = family(&r, "forces");
    assert!((f.max_violation - MG).abs() < 1e-12, "{f:?}");
    assert!(
        f.worst.contains("the latch is open at knot 2"),
        "{}",
        f.worst
    );
    // At the release knot the latch may stay closed on the stable box, but
    // it carries no force.
    assert_passes(&plan_release4("[limits]\ncontinuity = 1"));
    let mut p = plan_release4("[limits]\ncontinuity = 1");
    p.steps[2].forces.push(arm_force([0.0, 0.0, 1.0]));
    let r = check_plan(&p, TOL);
    let f = family(&r, "forces");
    assert!((f.max_violation - 1.0).abs() < 1e-12, "{f:?}");
    assert!(f.worst.contains("not carried"), "{}", f.worst);
}

/// Fixture release4 with the box pushed sideways at knot 1 by `fx` N (its
/// weight still held): it arrives at knot 2 with v⁻ = (fx/m, 0, 0) and lands.
fn plan_slid(fx: f64) -> Plan {
    let mut p = plan_release4("[limits]\ncontinuity = 1");
    let a = fx / 0.5;
    p.steps[1].forces[0] = arm_force([fx, 0.0, MG]);
    for t in 2..4 {
        p.steps[t].boxes[0].position[0] += a / 2.0;
    }
    p
}

#[test]
fn a_sideways_landing_fails_landing() {
    // 0.05 N sideways: v⁻ = (0.1, 0, 0) at knot 2 with no speed down, so no
    // friction impulse can stop it (μ·0 = 0): 0.1 m/s too fast.
    let r = check_plan(&plan_slid(0.05), TOL);
    let f = family(&r, "landing");
    assert!((f.max_violation - 0.1).abs() < 1e-12, "{f:?}");
    assert!(f.worst.contains("knot 2, box 0: lands with"), "{}", f.worst);
    assert!(
        family(&r, "dynamics").passed,
        "{:?}",
        family(&r, "dynamics")
    );
    // Without the push the landing is a set-down at rest.
    assert!(family(&check_plan(&plan_slid(0.0), TOL), "landing").passed);
}

#[test]
fn a_path_that_leaves_the_regions_between_knots_fails_path() {
    // T = 4, held at knots 1–3: pushed +x at knot 1 (a = 1.4 m/s²) and
    // braked at knot 2 (−2.8 m/s²). Knot 2 (x = 1.836, the box to 1.986) and
    // knot 3 (the same) lie in the floor region (x ≤ 2), but mid-step 2 → 3
    // the box reaches x = 1.836 + 1.4·½ − 2.8·⅛ = 2.186, its far side 0.336 m
    // beyond the region.
    let mut p = envelope(
        scenario_a(4, ""),
        vec![
            knot0(),
            knot_held(1, Some(1.0)),
            knot_held(2, Some(1.0)),
            knot_held(3, None),
        ],
    );
    p.steps[1].forces[0] = arm_force([0.7, 0.0, MG]);
    p.steps[2].forces[0] = arm_force([-1.4, 0.0, MG]);
    for t in 2..4 {
        p.steps[t].boxes[0].position[0] = BOX_START[0] + 0.7;
    }
    p.steps[2].boxes[0].velocity = [1.4, 0.0, 0.0];
    p.steps[3].boxes[0].velocity = [0.0, 0.0, 0.0];
    p.steps[3].forces[0] = arm_force([0.0, 0.0, MG]);
    let r = check_plan(&p, TOL);
    let f = family(&r, "path");
    assert!((f.max_violation - 0.336).abs() < 1e-9, "{f:?}");
    assert!(f.worst.contains("knots 2→3"), "{}", f.worst);
    assert!(family(&r, "regions").passed, "{:?}", family(&r, "regions"));
}

#[test]
fn a_box_still_moving_at_the_end_fails_rest() {
    // plan_hold3 with the box thrown up at knot 1 (6 N): at the last knot it
    // rises at 2.19 m/s while the arm holds only its weight.
    let mut p = plan_hold3("");
    p.steps[1].forces[0] = arm_force([0.0, 0.0, 6.0]);
    p.steps[2].boxes[0].position[2] = 0.15 + 0.5 * 2.19;
    p.steps[2].boxes[0].velocity = [0.0, 0.0, 2.19];
    let r = check_plan(&p, TOL);
    let f = family(&r, "rest");
    assert!((f.max_violation - 2.19).abs() < 1e-9, "{f:?}");
    assert!(f.worst.contains("a plan ends at rest"), "{}", f.worst);
}

#[test]
fn thrown_box_fails_the_box_speed_limit() {
    // The exact trapezoid above: 6 N up accelerates the box to v⁻ = 2.19 m/s.
    let thrown = |extra: &str| {
        let mut p = plan_hold3(extra);
        p.steps[1].forces[0] = arm_force([0.0, 0.0, 6.0]);
        p.steps[2].boxes[0].position[2] = 0.15 + 0.5 * 2.19;
        p.steps[2].boxes[0].velocity = [0.0, 0.0, 2.19];
        check_plan(&p, TOL)
    };
    // Without a limit the throw is allowed (speed holds) ...
    assert!(family(&thrown(""), "speed").passed);
    // ... with box_speed = 1 m/s it is 1.19 m/s too fast ...
    let r = thrown("[limits]\nbox_speed = 1.0");
    let speed = family(&r, "speed");
    assert!((speed.max_violation - 1.19).abs() < 1e-9, "{speed:?}");
    assert!(
        speed.worst.contains("limits.box_speed 1 m/s"),
        "{}",
        speed.worst
    );
    // ... and 2.5 m/s allows it.
    assert!(family(&thrown("[limits]\nbox_speed = 2.5"), "speed").passed);
}

#[test]
fn unit_not_in_start_region_fails_initial() {
    let mut p = plan_a();
    // y = −0.2 > −0.3: 0.1 m outside the start region, still clear of the box
    // (y ≥ −0.15) and inside the floor region.
    p.steps[0].units[0].frames = straight([0.1, -0.2, 0.0], X, Z);
    let r = assert_only(&p, &["initial"]);
    assert!((family(&r, "initial").max_violation - 0.1).abs() < 1e-9);
}

#[test]
fn initial_mode_and_box_start() {
    let mut p = plan_a();
    p.steps[0].units[0].mode = UnitMode::Arm;
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"initial"));
    let mut p = plan_a();
    p.scenario.boxes[0].start = [1.2, 0.0, 0.15];
    let r = check_plan(&p, TOL);
    assert!((family(&r, "initial").max_violation - 0.064).abs() < 1e-9);
}

#[test]
fn too_fast_fails_speed() {
    // Δt = 0.1 s: the unit's frames move 0.532 m > 4 m/s · 0.1 s = 0.4 m.
    let mut p = plan_a();
    p.scenario.dt = limms::scenario::StepDurations::Uniform(0.1);
    p.steps[0].dt = Some(0.1);
    p.steps[1].time = 0.1;
    let r = assert_only(&p, &["speed"]);
    let d = (0.1f64 * 0.1 + 0.5 * 0.5 + 0.15 * 0.15).sqrt();
    assert!(
        (family(&r, "speed").max_violation - (d - 0.4)).abs() < 1e-9,
        "{:?}",
        family(&r, "speed")
    );
}

#[test]
fn ground_speed_of_free_units() {
    // Free at both knots, the base rolls 0.6 m in 1 s > 0.5 m/s.
    let mut p = plan_release4("[limits]\ncontinuity = 1");
    for t in 1..3 {
        p.steps[t] = knot0();
        p.steps[t].index = t;
        p.steps[t].time = t as f64;
    }
    p.steps[1].units[0].frames = straight([0.7, -0.5, 0.0], X, Z);
    // x up to 1.686 leaves the start region, which only matters at knot 0.
    let r = assert_only(&p, &["speed"]);
    assert!(
        (family(&r, "speed").max_violation - 0.1).abs() < 1e-9,
        "{:?}",
        family(&r, "speed")
    );
}

#[test]
fn goal_region_and_mode() {
    let mut p = plan_a();
    p.scenario.boxes[0].goal.shape.min = Some([1.0, -0.3, 0.0]);
    let r = assert_only(&p, &["goal"]);
    assert!((family(&r, "goal").max_violation - 0.014).abs() < 1e-9);
    p.scenario.boxes[0].goal.required = false;
    assert_passes(&p);
    let mut p = plan_a();
    p.scenario.boxes[0].goal.mode = limms::scenario::GoalMode::Stable;
    assert_only(&p, &["goal"]);
}

#[test]
fn mismatched_dt_fails_structure() {
    let mut p = plan_a();
    p.steps[0].dt = Some(0.5);
    let r = assert_only(&p, &["structure"]);
    assert!((family(&r, "structure").max_violation - 0.5).abs() < 1e-12);
    let mut p = plan_a();
    p.steps[1].time = 1.25;
    let r = assert_only(&p, &["structure"]);
    assert!((family(&r, "structure").max_violation - 0.25).abs() < 1e-12);
    let mut p = plan_a();
    p.steps[1].dt = Some(1.0); // the last knot has no step after it
    assert_only(&p, &["structure"]);
}

#[test]
fn malformed_plans_fail_structure_without_panicking() {
    let structure_fails = |p: &Plan, what: &str| {
        let r = check_plan(p, TOL);
        assert_eq!(r.families.len(), FAMILIES.len(), "{what}");
        let s = family(&r, "structure");
        assert!(
            !s.passed && s.max_violation == f64::INFINITY,
            "{what}: {s:?}"
        );
        assert!(!r.passed && r.max_violation == f64::INFINITY, "{what}");
    };
    let mut p = plan_a();
    p.steps.pop();
    structure_fails(&p, "truncated steps");
    let mut p = plan_a();
    p.steps.clear();
    structure_fails(&p, "no steps");
    let mut p = plan_a();
    p.steps[1].units[0].frames[5].position[1] = f64::NAN;
    structure_fails(&p, "NaN position");
    let mut p = plan_a();
    p.steps[0].units[0].frames[2].rotation[1][1] = f64::INFINITY;
    structure_fails(&p, "infinite rotation");
    let mut p = plan_a();
    p.steps[1].forces[0].force[2] = f64::NAN;
    structure_fails(&p, "NaN force");
    let mut p = plan_a();
    p.steps[1].boxes[0].velocity[0] = f64::NAN;
    structure_fails(&p, "NaN velocity");
    let mut p = plan_a();
    p.steps[1].time = f64::NAN;
    structure_fails(&p, "NaN time");
    let mut p = plan_a();
    p.steps[1].units[0].frames.truncate(5);
    structure_fails(&p, "5 frames");
    let mut p = plan_a();
    p.steps[1].units.clear();
    structure_fails(&p, "no units");
    let mut p = plan_a();
    p.steps[0].boxes.push(box_at(BOX_START, BoxMode::Stable));
    structure_fails(&p, "extra box");
    let mut p = plan_a();
    p.steps[1].units[0].connections[0].to = Target::WallAnchor { anchor: 9 };
    structure_fails(&p, "dangling anchor");
    let mut p = plan_a();
    p.steps[1].units[0].connections[1].to = Target::BoxAnchor {
        box_index: usize::MAX,
        face: 1,
        contact: ContactKind::Arm,
    };
    structure_fails(&p, "dangling box");
    let mut p = plan_a();
    p.steps[1].units[0].connections[1].to = Target::BoxAnchor {
        box_index: 0,
        face: 7,
        contact: ContactKind::Arm,
    };
    structure_fails(&p, "face 7");
    let mut p = plan_a();
    p.steps[1].units[0].connections[1].to = Target::Unit {
        unit: 3,
        end: EndName::Base,
    };
    structure_fails(&p, "dangling unit");
    let mut p = plan_a();
    p.steps[1].forces[0].unit = 5;
    structure_fails(&p, "force of a missing unit");
    let mut p = plan_a();
    p.steps[1].boxes[0].region = "nowhere".into();
    structure_fails(&p, "unknown region");
    let mut p = plan_a();
    p.schema_version = 2;
    structure_fails(&p, "schema 2");
    let mut p = plan_a();
    p.scenario.horizon = usize::MAX;
    structure_fails(&p, "huge horizon");
    let mut p = plan_a();
    p.scenario.limits.continuity = usize::MAX;
    p.scenario.boxes[0].mass = f64::NAN;
    structure_fails(&p, "NaN mass");
    let mut p = plan_a();
    p.scenario.robot.link_lengths.pop();
    p.scenario.robot.joint_axes.clear();
    structure_fails(&p, "short robot");
    let mut p = plan_a();
    p.scenario.regions[0].shape.max = Some([f64::NAN, 1.0, 2.5]);
    structure_fails(&p, "NaN region");
    let mut p = plan_a();
    p.scenario.boxes.clear();
    structure_fails(&p, "no boxes in the scenario");
    let mut p = plan_a();
    p.scenario.units.count = 0;
    structure_fails(&p, "no units in the scenario");
    let mut p = plan_a();
    p.steps[1].index = 4;
    structure_fails(&p, "wrong index");
    let mut p = plan_a();
    p.steps[0].dt = None;
    structure_fails(&p, "missing dt");
}

// ---- collision -------------------------------------------------------------

fn big_start() -> &'static str {
    "min = [0.0, -1.0, 0.0]\nmax = [2.0, 1.0, 0.5]"
}

/// Fixture B: one free unit, tilted up by asin(0.1) in the xz-plane from a base
/// on the floor, standing still at both knots next to (or into) the box.
fn plan_tilted(base: V3) -> Plan {
    let text = scenario_toml(
        2,
        "1.0",
        1,
        big_start(),
        BOX_START,
        "min = [0.9, -0.3, 0.0]\nmax = [1.4, 0.3, 0.5]",
        "",
    );
    let s = Scenario::from_toml(&text, "fixture-b").unwrap();
    let (sn, cs) = (0.1f64, (1.0f64 - 0.01).sqrt());
    let frames = straight(base, [cs, 0.0, sn], [0.0, 1.0, 0.0]);
    let step = |t: usize| Step {
        index: t,
        time: t as f64,
        dt: (t == 0).then_some(1.0),
        boxes: vec![box_at(BOX_START, BoxMode::Stable)],
        units: vec![free_unit(frames.clone())],
        forces: Vec::new(),
        sub_knot: None,
    };
    envelope(s, vec![step(0), step(1)])
}

#[test]
fn unit_through_the_box_fails_collision() {
    // Control: at y = −0.5 the unit is clear of the box (y ≥ −0.15).
    assert_passes(&plan_tilted([0.1, -0.5, 0.0]));
    // At y = 0 its last two frames, x = 0.1 + 0.936·0.995 = 1.031 and 1.081,
    // z = 0.094 and 0.099, are inside the box (x ≥ 0.986, z ≤ 0.3).
    let r = assert_only(&plan_tilted([0.1, 0.0, 0.0]), &["collision"]);
    let c = family(&r, "collision");
    assert!(c.max_violation > 0.01 && c.max_violation < 0.1, "{c:?}");
    assert!(c.worst.contains("unit 0 vs box 0"), "{}", c.worst);
}

/// Fixture C: two free units standing still; unit 0 is a ∧ in the plane y = 0
/// (links 0–3 rise at 30°, links 4–6 fall at 30°, one bend at joint 4), unit 1
/// is straight, from (x1, −0.5, 0) rising at atan(0.2) along +y, so it crosses
/// y = 0 at height 0.1. The box is out of the way at (1.6, 0.6, 0.15).
fn plan_two_units(x1: f64) -> Plan {
    let box_start = [1.6, 0.6, 0.15];
    let text = scenario_toml(
        2,
        "1.0",
        2,
        big_start(),
        box_start,
        "min = [1.4, 0.4, 0.0]\nmax = [1.8, 0.8, 0.5]",
        "",
    );
    let s = Scenario::from_toml(&text, "fixture-c").unwrap();
    let (c30, s30) = (3f64.sqrt() / 2.0, 0.5);
    let up = [c30, 0.0, s30];
    let down = [c30, 0.0, -s30];
    let y_axis = [0.0, 1.0, 0.0];
    let a = arc();
    // Frames 0–4 on the rising line, 5–7 on the falling one; link j has the
    // orientation of frame j: links 0–3 rise, links 4–6 fall (bend at joint 4).
    let base0 = [0.3, 0.0, 0.0];
    let apex = [base0[0] + a[4] * up[0], 0.0, a[4] * up[2]];
    let frames0: Vec<Frame> = (0..8)
        .map(|j| {
            let position = if j <= 4 {
                [base0[0] + a[j] * up[0], 0.0, a[j] * up[2]]
            } else {
                let d = a[j] - a[4];
                [apex[0] + d * down[0], 0.0, apex[2] + d * down[2]]
            };
            let rotation = if j <= 3 {
                rotation(up, y_axis)
            } else {
                rotation(down, y_axis)
            };
            Frame { position, rotation }
        })
        .collect();
    let norm = (1.0f64 + 0.04).sqrt();
    let dir1 = [0.0, 1.0 / norm, 0.2 / norm];
    let frames1 = straight([x1, -0.5, 0.0], dir1, [1.0, 0.0, 0.0]);
    let step = |t: usize| Step {
        index: t,
        time: t as f64,
        dt: (t == 0).then_some(1.0),
        boxes: vec![box_at(box_start, BoxMode::Stable)],
        units: vec![free_unit(frames0.clone()), free_unit(frames1.clone())],
        forces: Vec::new(),
        sub_knot: None,
    };
    envelope(s, vec![step(0), step(1)])
}

#[test]
fn crossing_units_fail_collision() {
    // Control: at x = 1.3 unit 1 is beyond unit 0's largest x (1.154).
    assert_passes(&plan_two_units(1.3));
    // At x = 0.74 unit 1 pierces the triangle (base, apex, tip) of unit 0 at
    // (0.74, 0, 0.1): above its lower edge (z = 0.02) and below its upper edge
    // (z = 0.254).
    let r = assert_only(&plan_two_units(0.74), &["collision"]);
    let c = family(&r, "collision");
    assert!(c.max_violation > 0.01, "{c:?}");
    assert!(c.worst.contains("unit 0 vs unit 1"), "{}", c.worst);
}

#[test]
fn overlap_depth_of_simple_shapes() {
    let cube = |c: V3, h: f64| -> Vec<V3> {
        (0..8)
            .map(|i| {
                let s = |k: usize| if (i >> k) & 1 == 1 { h } else { -h };
                [c[0] + s(0), c[1] + s(1), c[2] + s(2)]
            })
            .collect()
    };
    let a = cube([0.0; 3], 0.5);
    // Touching faces, apart, overlapping by 0.2 along x (half: 0.1).
    assert_eq!(overlap_depth(&a, &cube([1.0, 0.0, 0.0], 0.5)), 0.0);
    assert_eq!(overlap_depth(&a, &cube([1.5, 1.5, 1.5], 0.5)), 0.0);
    assert!((overlap_depth(&a, &cube([0.8, 0.0, 0.0], 0.5)) - 0.1).abs() < 1e-12);
    // A segment through the middle of the cube along z: it must move 0.5 sideways.
    let seg = vec![[0.0, 0.0, -2.0], [0.0, 0.0, 2.0]];
    assert!((overlap_depth(&seg, &a) - 0.25).abs() < 1e-12);
    // A segment touching an edge, and a point inside (depth 0.5 − 0.3 = 0.2 → 0.1).
    assert_eq!(overlap_depth(&[[0.5, 0.5, -2.0], [0.5, 0.5, 2.0]], &a), 0.0);
    assert!((overlap_depth(&[[0.3, 0.0, 0.0]], &a) - 0.1).abs() < 1e-12);
    // Coplanar crossing segments can be separated by their plane (touching).
    assert_eq!(
        overlap_depth(
            &[[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
            &[[0.0, -1.0, 0.0], [0.0, 1.0, 0.0]]
        ),
        0.0
    );
    assert_eq!(overlap_depth(&[[f64::NAN, 0.0, 0.0]], &a), f64::INFINITY);
}

#[test]
fn box_box_overlap_is_a_collision() {
    let mut p = plan_a();
    let mut s2 = p.scenario.boxes[0].clone();
    s2.name = "second".into();
    s2.start = [1.336, 0.0, 0.15]; // overlaps the first box by 0.1 m along x
    p.scenario.boxes.push(s2);
    for st in p.steps.iter_mut() {
        st.boxes.push(box_at([1.336, 0.0, 0.15], BoxMode::Stable));
    }
    let r = check_plan(&p, TOL);
    let c = family(&r, "collision");
    assert!((c.max_violation - 0.05).abs() < 1e-9, "{c:?}");
    assert!(c.worst.contains("box 0 vs box 1"), "{}", c.worst);
}

// ---- robustness ------------------------------------------------------------

/// xorshift64*: a tiny deterministic generator (no extra dependency).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn count(v: &serde_json::Value) -> usize {
    1 + match v {
        serde_json::Value::Array(a) => a.iter().map(count).sum(),
        serde_json::Value::Object(o) => o.values().map(count).sum(),
        _ => 0,
    }
}

/// Mutates the `k`-th node (pre-order) of `v`.
fn mutate_at(v: &mut serde_json::Value, k: &mut usize, rng: &mut Rng) -> bool {
    if *k == 0 {
        edit(v, rng);
        return true;
    }
    *k -= 1;
    match v {
        serde_json::Value::Array(a) => a.iter_mut().any(|x| mutate_at(x, k, rng)),
        serde_json::Value::Object(o) => o.values_mut().any(|x| mutate_at(x, k, rng)),
        _ => false,
    }
}

fn edit(node: &mut serde_json::Value, rng: &mut Rng) {
    let numbers = [
        0.0, -1.0, 1.0, 2.0, 3.0, 7.0, 0.5, 1e9, -1e300, 1e300, 4.2e-7,
    ];
    let words = [
        "arm",
        "leg",
        "free",
        "stable",
        "manipulated",
        "quadruped_body",
        "add_arm",
        "add_leg",
        "base",
        "tip",
        "unit",
        "box_anchor",
        "wall_anchor",
        "floor",
    ];
    match node {
        serde_json::Value::Number(_) => {
            *node = if rng.below(3) == 0 {
                serde_json::json!(rng.below(12))
            } else {
                serde_json::json!(numbers[rng.below(numbers.len())])
            }
        }
        serde_json::Value::String(_) => *node = serde_json::json!(words[rng.below(words.len())]),
        serde_json::Value::Array(a) if !a.is_empty() => {
            let i = rng.below(a.len());
            if rng.below(2) == 0 {
                a.remove(i);
            } else {
                let x = a[i].clone();
                a.insert(i, x);
            }
        }
        serde_json::Value::Bool(b) => *b = !*b,
        _ => {}
    }
}

fn mutate(v: &mut serde_json::Value, rng: &mut Rng) {
    let mut k = rng.below(count(v));
    mutate_at(v, &mut k, rng);
}

#[test]
fn random_mutations_never_panic() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let bases = [
        serde_json::to_value(plan_a()).unwrap(),
        serde_json::to_value(plan_hold3("")).unwrap(),
        serde_json::to_value(plan_two_units(0.74)).unwrap(),
        serde_json::to_value(plan_quadruped()).unwrap(),
    ];
    let mut checked = 0;
    let mut failed_structure = 0;
    for i in 0..1200 {
        let mut v = bases[i % bases.len()].clone();
        for _ in 0..1 + rng.below(4) {
            mutate(&mut v, &mut rng);
        }
        let Ok(plan) = serde_json::from_value::<Plan>(v) else {
            continue;
        };
        let r = check_plan(&plan, TOL);
        assert_eq!(r.families.len(), FAMILIES.len());
        assert!(!r.max_violation.is_nan());
        assert!(r
            .families
            .iter()
            .all(|f| !f.max_violation.is_nan() && f.max_violation >= 0.0));
        // A panic inside a family is caught and reported as "internal error";
        // there must be none.
        assert!(
            r.families
                .iter()
                .all(|f| !f.worst.contains("internal error")),
            "{:#?}",
            r.families
        );
        if !family(&r, "structure").passed {
            failed_structure += 1;
        }
        checked += 1;
    }
    assert!(checked > 300, "only {checked} mutated plans deserialised");
    assert!(failed_structure > 20, "{failed_structure}");
    // NaN and ∞ cannot be written in JSON; inject them directly.
    for i in 0..400 {
        let mut p = match i % 3 {
            0 => plan_a(),
            1 => plan_hold3(""),
            _ => plan_two_units(0.74),
        };
        let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][rng.below(3)];
        let t = rng.below(p.steps.len());
        let st = &mut p.steps[t];
        match rng.below(5) {
            0 => {
                let u = rng.below(st.units.len());
                let j = rng.below(8);
                st.units[u].frames[j].position[rng.below(3)] = bad;
            }
            1 => {
                let u = rng.below(st.units.len());
                let j = rng.below(8);
                st.units[u].frames[j].rotation[rng.below(3)][rng.below(3)] = bad;
            }
            2 => st.boxes[0].position[rng.below(3)] = bad,
            3 => st.boxes[0].velocity[rng.below(3)] = bad,
            _ => st.time = bad,
        }
        let r = check_plan(&p, TOL);
        assert!(
            !family(&r, "structure").passed,
            "non-finite number not flagged"
        );
        assert!(!r.passed);
    }
}

/// Reference: half the distance from the origin to the nearest facet of
/// conv{q − p}, facets by brute force over all point triples (0 if the origin
/// is outside or the set is flat).
fn brute_force_overlap(p: &[V3], q: &[V3]) -> f64 {
    let sub = |a: V3, b: V3| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: V3, b: V3| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let d: Vec<V3> = q
        .iter()
        .flat_map(|a| p.iter().map(move |b| sub(*a, *b)))
        .collect();
    let mut nearest = f64::INFINITY;
    for i in 0..d.len() {
        for j in i + 1..d.len() {
            for k in j + 1..d.len() {
                let c = cross(sub(d[j], d[i]), sub(d[k], d[i]));
                let len = dot(c, c).sqrt();
                if len < 1e-9 {
                    continue;
                }
                let a = [c[0] / len, c[1] / len, c[2] / len];
                let b = dot(a, d[i]);
                let hi = d
                    .iter()
                    .map(|x| dot(a, *x) - b)
                    .fold(f64::NEG_INFINITY, f64::max);
                let lo = d
                    .iter()
                    .map(|x| dot(a, *x) - b)
                    .fold(f64::INFINITY, f64::min);
                if hi <= 1e-12 {
                    nearest = nearest.min(b);
                }
                if lo >= -1e-12 {
                    nearest = nearest.min(-b);
                }
            }
        }
    }
    if nearest.is_finite() && nearest > 0.0 {
        nearest / 2.0
    } else {
        0.0
    }
}

#[test]
fn overlap_depth_matches_brute_force_hull() {
    let mut rng = Rng(12345);
    let mut uniform = || (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut overlapping = 0;
    for trial in 0..300 {
        let (np, nq) = (2 + trial % 5, 3 + trial % 6);
        let shift = [
            uniform() * 1.2 - 0.6,
            uniform() * 1.2 - 0.6,
            uniform() * 1.2 - 0.6,
        ];
        let p: Vec<V3> = (0..np).map(|_| [uniform(), uniform(), uniform()]).collect();
        let q: Vec<V3> = (0..nq)
            .map(|_| {
                [
                    uniform() + shift[0],
                    uniform() + shift[1],
                    uniform() + shift[2],
                ]
            })
            .collect();
        let fast = overlap_depth(&p, &q);
        let slow = brute_force_overlap(&p, &q);
        assert!(
            (fast - slow).abs() < 1e-9,
            "trial {trial}: {fast} vs {slow}\n{p:?}\n{q:?}"
        );
        if slow > 0.0 {
            overlapping += 1;
        }
    }
    assert!(overlapping > 50 && overlapping < 290, "{overlapping}");
}

// ---- legs ------------------------------------------------------------------

/// Fixture D: a quadruped standing still at knot 1. Box (0.3 m, 0.5 kg)
/// starts at (1, 0, 0.15); at knot 1 it is a quadruped body at (1, 0, 0.43).
/// Unit s holds face s (n_s = +x, −x, +y, −y) with its tip: links 5–6
/// (0.074 + 0.05 = 0.124 m) run horizontally along −n_s into the face, links
/// 0–4 (0.862 m) rise from the foot at z = 0 to frame 5 at z = 0.43, so their
/// horizontal run is 0.862·√(1 − (0.43/0.862)²) and the foot is
/// r = 0.15 + 0.124 + that from the box centre. One bend, at joint 5, about
/// b = ẑ × n_s. Leg forces (0, 0, m·g/4) = (0, 0, 1.22625) N: their moments
/// r·F·(n_s × ẑ) cancel in opposite pairs.
fn plan_quadruped() -> Plan {
    let text = r#"
name = "quadruped-fixture"
horizon = 2
dt = 1.0

[[regions]]
name = "floor"
kind = "ground"
min = [-1.0, -2.0, 0.0]
max = [3.0, 2.0, 2.5]

[[boxes]]
name = "box"
mass = 0.5
start = [1.0, 0.0, 0.15]

[boxes.goal]
min = [0.5, -0.5, 0.0]
max = [1.5, 0.5, 1.0]

[units]
count = 4

[units.start_region]
min = [-1.0, -2.0, 0.0]
max = [3.0, -1.2, 0.5]
"#;
    let s = Scenario::from_toml(text, "fixture-d").unwrap();
    let pb = [1.0, 0.0, 0.43];
    let a = arc();
    let normals = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
    ];
    let legs: Vec<UnitState> = normals
        .iter()
        .enumerate()
        .map(|(face, n)| {
            let f = [pb[0] + 0.15 * n[0], pb[1] + 0.15 * n[1], pb[2]];
            let p5 = [f[0] + 0.124 * n[0], f[1] + 0.124 * n[1], f[2]];
            let run = (a[5] * a[5] - pb[2] * pb[2]).sqrt();
            let foot = [p5[0] + run * n[0], p5[1] + run * n[1], 0.0];
            let d1 = [
                (p5[0] - foot[0]) / a[5],
                (p5[1] - foot[1]) / a[5],
                (p5[2] - foot[2]) / a[5],
            ];
            let d2 = [-n[0], -n[1], 0.0];
            let b = cross([0.0, 0.0, 1.0], *n);
            let frames = (0..8)
                .map(|j| {
                    if j <= 5 {
                        let p = [
                            foot[0] + a[j] * d1[0],
                            foot[1] + a[j] * d1[1],
                            foot[2] + a[j] * d1[2],
                        ];
                        Frame {
                            position: p,
                            rotation: rotation(if j <= 4 { d1 } else { d2 }, b),
                        }
                    } else {
                        let d = a[j] - a[5];
                        Frame {
                            position: [p5[0] + d * d2[0], p5[1] + d * d2[1], p5[2]],
                            rotation: rotation(d2, b),
                        }
                    }
                })
                .collect();
            UnitState {
                mode: UnitMode::Leg,
                frames,
                connections: vec![Connection {
                    end: EndName::Tip,
                    to: Target::BoxAnchor {
                        box_index: 0,
                        face,
                        contact: ContactKind::Leg,
                    },
                }],
                ground_contact: vec![EndName::Base],
            }
        })
        .collect();
    let forces = (0..4)
        .map(|face| ContactForce {
            box_index: 0,
            face,
            unit: face,
            kind: ContactKind::Leg,
            force: [0.0, 0.0, MG / 4.0],
            latch_moment: None,
        })
        .collect();
    let k0 = Step {
        index: 0,
        time: 0.0,
        dt: Some(1.0),
        boxes: vec![box_at([1.0, 0.0, 0.15], BoxMode::Stable)],
        units: (0..4)
            .map(|l| free_unit(straight([0.0, -1.3 - 0.2 * l as f64, 0.0], X, Z)))
            .collect(),
        forces: Vec::new(),
        sub_knot: None,
    };
    let k1 = Step {
        index: 1,
        time: 1.0,
        dt: None,
        boxes: vec![box_at(pb, BoxMode::QuadrupedBody)],
        units: legs,
        forces,
        sub_knot: None,
    };
    envelope(s, vec![k0, k1])
}

const LEG_FAMILIES: [&str; 9] = [
    "structure",
    "logic",
    "initial",
    "kinematics",
    "latching",
    "regions",
    "collision",
    "forces",
    "moments",
];

fn failed_among(p: &Plan) -> Vec<String> {
    let r = check_plan(p, TOL);
    r.families
        .iter()
        .filter(|f| !f.passed && LEG_FAMILIES.contains(&f.family.as_str()))
        .map(|f| format!("{}: {} ({})", f.family, f.max_violation, f.worst))
        .collect()
}

#[test]
fn quadruped_fixture_holds_its_legs() {
    let p = plan_quadruped();
    // The box rose from the floor in one step without forces at knot 0, so
    // `dynamics` fails by construction; everything about the legs holds.
    assert_eq!(failed_among(&p), Vec::<String>::new());
    let r = check_plan(&p, TOL);
    assert!(failed(&r).contains(&"dynamics"));
}

#[test]
fn leg_forces_friction_swing_and_moments() {
    // Outward push of 1 N on every foot: moments still cancel, but
    // 1 > μ·f_z = 0.6 · 1.22625 = 0.73575.
    let mut p = plan_quadruped();
    for (f, n) in
        p.steps[1]
            .forces
            .iter_mut()
            .zip([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    {
        f.force[0] = n[0];
        f.force[1] = n[1];
    }
    let bad = failed_among(&p);
    assert_eq!(bad.len(), 1, "{bad:?}");
    assert!(bad[0].starts_with("forces: 0.2642"), "{bad:?}");
    // A foot in the air must carry no force.
    let mut p = plan_quadruped();
    p.steps[1].units[2].ground_contact.clear();
    let bad = failed_among(&p);
    assert!(
        bad.iter()
            .any(|b| b.starts_with("forces: 1.22625") && b.contains("not on the ground")),
        "{bad:?}"
    );
    // Unequal legs: the moments no longer cancel.
    let mut p = plan_quadruped();
    p.steps[1].forces[0].force[2] = MG / 2.0;
    p.steps[1].forces[1].force[2] = 0.0;
    let bad = failed_among(&p);
    assert_eq!(bad.len(), 1, "{bad:?}");
    assert!(bad[0].starts_with("moments"), "{bad:?}");
    // A leg has no latch moment.
    let mut p = plan_quadruped();
    p.steps[1].forces[3].latch_moment = Some([0.0, 0.1, 0.0]);
    let bad = failed_among(&p);
    assert!(bad.iter().any(|b| b.starts_with("forces")), "{bad:?}");
}

#[test]
fn quadruped_needs_four_legs() {
    let mut p = plan_quadruped();
    p.steps[1].units[3].connections.clear();
    p.steps[1].forces.truncate(3);
    // Keep the moments balanced: ±x carry m·g/2 each, +y nothing.
    p.steps[1].forces[0].force[2] = MG / 2.0;
    p.steps[1].forces[1].force[2] = MG / 2.0;
    p.steps[1].forces[2].force[2] = 0.0;
    let bad = failed_among(&p);
    assert!(bad.len() == 1 && bad[0].starts_with("logic"), "{bad:?}");
    // Back to a complete body, but one leg listed as an arm contact.
    let mut p = plan_quadruped();
    p.steps[1].units[0].connections[0].to = Target::BoxAnchor {
        box_index: 0,
        face: 0,
        contact: ContactKind::Arm,
    };
    p.steps[1].forces[0].kind = ContactKind::Arm;
    p.steps[1].forces[0].latch_moment = Some([0.0; 3]);
    assert!(failed_among(&p).iter().any(|b| b.starts_with("logic")));
}

#[test]
fn add_arm_chains() {
    // Logic only (the poses of fixture C are not latched anywhere): unit 0 is
    // an arm on the wall anchor, unit 1 an add_arm on its tip.
    let chained = || {
        let mut p = plan_two_units(1.3);
        let st = &mut p.steps[1];
        st.units[0].mode = UnitMode::Arm;
        st.units[0].connections = vec![
            Connection {
                end: EndName::Base,
                to: Target::WallAnchor { anchor: 0 },
            },
            Connection {
                end: EndName::Tip,
                to: Target::Unit {
                    unit: 1,
                    end: EndName::Base,
                },
            },
        ];
        st.units[1].mode = UnitMode::AddArm;
        st.units[1].connections = vec![Connection {
            end: EndName::Base,
            to: Target::Unit {
                unit: 0,
                end: EndName::Tip,
            },
        }];
        p
    };
    let logic = |p: &Plan| family(&check_plan(p, TOL), "logic").clone();
    let ok = logic(&chained());
    assert!(ok.passed, "{ok:?}");
    // Listed on one side only.
    let mut p = chained();
    p.steps[1].units[1].connections.clear();
    let l = logic(&p);
    assert!(
        !l.passed && l.worst.contains("does not list the connection back"),
        "{l:?}"
    );
    // Two arms chained to each other.
    let mut p = chained();
    p.steps[1].units[1].mode = UnitMode::Arm;
    let l = logic(&p);
    assert!(!l.passed && l.worst.contains("not arm to arm"), "{l:?}");
    // An add_arm chained to a leg-family unit.
    let mut p = chained();
    p.steps[1].units[0].mode = UnitMode::AddLeg;
    assert!(!logic(&p).passed);
}
