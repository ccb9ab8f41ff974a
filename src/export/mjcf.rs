//! A MuJoCo (MJCF) scene of a plan (`limms export PLAN --mjcf FILE`;
//! README "URDF and MuJoCo", docs/outputs.md).
//!
//! **Environment.** Regions are free space, so what bounds them is drawn:
//! the floor of every ground region as a solid block (the floor polygon
//! extruded down to [`FLOOR_THICKNESS`] below the lowest floor, so a raised
//! floor becomes a shelf), a [`WALL_PLATE`] square plate behind every wall
//! anchor, and every region itself as a translucent volume that does not
//! collide (geom group 3, hidden by default in MuJoCo's viewer). Walls and
//! ceilings elsewhere are not drawn. Anchors are sites `anchor:<name>`.
//!
//! **Units are kinematic.** The planner does not model a unit's multi-body
//! dynamics, so a unit is a mocap body `unit<l>` (link 0, the base latch
//! frame) carrying a chain of hinge joints `unit<l>/joint<k>` and bodies
//! `unit<l>/link<j>` (the frames of `motion::joint_angles`, links as in
//! [`urdf`](super::urdf)); its geoms do not collide, its links are gravity-
//! compensated and it has no actuators, so a simulation leaves it in the
//! pose a keyframe sets. The latch points are sites `unit<l>/base` and
//! `unit<l>/tip`.
//!
//! **Boxes** are free bodies `box:<name>` (free joint of the same name)
//! that collide with the environment, with face sites `box:<name>/+x` …
//! `/-y`.
//!
//! **Keyframes.** `knot<t>` per plan knot at its time: `qpos` = the six
//! joint angles of every unit in the latch gauge of `motion::unit_motion`
//! (unit-major), then every box's position and the identity quaternion;
//! `qvel` = 0 for the joints, then every box's velocity (angular 0);
//! `mpos` / `mquat` = every unit's base frame.
//!
//! **Latch schedule.** Every latch interval (a connection held over
//! consecutive knots) is a weld equality `latch<i>:unit<l>.<end>~<target>`
//! (`<target>` is `anchor:<name>`, `box:<name>/<face>` or `unit<m>.<end>`),
//! between the unit's end body (body1) and the world, the box or the other
//! unit's end body (body2), with `relpose` body2's pose relative to body1
//! at the interval's first knot. It is written `active="false"`; a custom
//! numeric of the same name holds one value per keyframe, 1 where the weld
//! is active. MuJoCo keyframes cannot switch equalities, so a replay sets
//! `eq_active` from these numerics (tests/mujoco/replay.py does).

use crate::check::v3::{add, scale, sub, V3};
use crate::formulation::{EndName, Target};
use crate::model::{face_offset, End, World, FACE_NAMES, FACE_NORMALS, LINKS};
use crate::motion::joint_angles::{
    check_robot_shape, forward_kinematics, plan_motions, UnitMotion,
};
use crate::motion::rotation::{apply_transpose, mul, quaternion, transpose, IDENTITY, M3};
use crate::output::plan::Plan;
use crate::scenario::{RegionKind, Surface};
use crate::Result;

use super::xml::{numbers, Element};
use super::{box_inertial, joint_axis_vector, link_inertial, Inertial, LINK_RADIUS};

/// Depth of the floor blocks below the lowest floor, m.
pub const FLOOR_THICKNESS: f64 = 0.05;
/// Side and thickness of the plate drawn behind a wall anchor, m.
pub const WALL_PLATE: [f64; 2] = [0.3, 0.01];
/// Simulation time step written into the scene, s.
pub const TIMESTEP: f64 = 0.001;
/// Rotor inertia reflected at every actuated joint, kg·m²: a small motor
/// (~1e-6 kg·m²) behind a 100:1 gear, as the prototype's servos are
/// geared (an assumption: the paper gives no motor data).
pub const SERVO_ARMATURE: f64 = 0.01;
/// Radius of an actuated unit's foot spheres, m.
pub const FOOT_RADIUS: f64 = 0.005;
/// Collision bit of the feet (and the affinity of the floors they stand on).
const FOOT_BIT: u32 = 2;

/// How the units move in a scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitModel {
    /// A mocap base and gravity-compensated chains posed by keyframes
    /// ([`scene`]).
    Kinematic,
    /// Free bases, servo motors and feet ([`actuated_scene`]).
    Actuated,
}

/// One weld of the latch schedule: a connection held from knot `first` to
/// knot `last` (inclusive).
#[derive(Debug, Clone, PartialEq)]
pub struct LatchWeld {
    /// Name of the weld and of its schedule numeric.
    pub name: String,
    /// Unit l.
    pub unit: usize,
    /// Its latched end.
    pub end: EndName,
    /// What the end is latched to.
    pub target: Target,
    /// First knot of the interval.
    pub first: usize,
    /// Last knot of the interval.
    pub last: usize,
}

/// An MJCF scene and what it holds.
#[derive(Debug, Clone, PartialEq)]
pub struct MjcfScene {
    /// The MJCF document.
    pub xml: String,
    /// Number of keyframes (= knots).
    pub keyframes: usize,
    /// The latch schedule, in weld order.
    pub latches: Vec<LatchWeld>,
}

fn end_name(end: EndName) -> &'static str {
    End::from(end).name()
}

fn target_name(plan: &Plan, to: &Target) -> String {
    match *to {
        Target::Unit { unit, end } => format!("unit{unit}.{}", end_name(end)),
        _ => target_site(plan, to),
    }
}

/// The site at a unit's end: `unit<l>/base` or `unit<l>/tip`.
pub fn end_site(l: usize, end: End) -> String {
    format!("unit{l}/{}", end.name())
}

/// The site a latch target offers: `anchor:<name>`, `box:<name>/<face>` or
/// a unit's [`end_site`].
pub fn target_site(plan: &Plan, to: &Target) -> String {
    let s = &plan.scenario;
    match *to {
        Target::WallAnchor { anchor } => format!("anchor:{}", s.anchors[anchor].name),
        Target::BoxAnchor {
            box_index, face, ..
        } => format!("box:{}/{}", s.boxes[box_index].name, FACE_NAMES[face]),
        Target::Unit { unit, end } => end_site(unit, end.into()),
    }
}

/// Whether a unit-unit connection is the copy listed on the other unit
/// (each is listed on both; the schedule keeps the lower (unit, end)).
fn is_mirror(l: usize, end: End, to: &Target) -> bool {
    match *to {
        Target::Unit { unit, end: e } => (unit, End::from(e)) < (l, end),
        _ => false,
    }
}

/// The latch schedule of a plan: one [`LatchWeld`] per maximal run of
/// knots over which an end holds the same connection, ordered by first
/// knot, unit and end; a unit-unit connection once.
pub fn latch_schedule(plan: &Plan) -> Vec<LatchWeld> {
    let mut welds = Vec::new();
    let count = plan.scenario.units.count;
    for l in 0..count {
        for end in End::BOTH {
            let mut open: Option<(Target, usize)> = None;
            let at = |t: usize| {
                plan.steps[t].units[l]
                    .connection(end)
                    .copied()
                    .filter(|to| !is_mirror(l, end, to))
            };
            for t in 0..=plan.steps.len() {
                let now = (t < plan.steps.len()).then(|| at(t)).flatten();
                if let Some((to, first)) = open {
                    // A mount that becomes an arm on the same face is one weld.
                    if !now.is_some_and(|n| n.same_latch(&to)) {
                        welds.push(LatchWeld {
                            name: String::new(),
                            unit: l,
                            end: end.into(),
                            target: to,
                            first,
                            last: t - 1,
                        });
                        open = None;
                    }
                }
                if open.is_none() {
                    open = now.map(|to| (to, t));
                }
            }
        }
    }
    welds.sort_by_key(|w| (w.first, w.unit, End::from(w.end)));
    for (i, w) in welds.iter_mut().enumerate() {
        w.name = format!(
            "latch{i}:unit{}.{}~{}",
            w.unit,
            end_name(w.end),
            target_name(plan, &w.target)
        );
    }
    welds
}

/// Name of the weld that carries unit `l`'s base on its carrier.
fn drive_name(l: usize) -> String {
    format!("drive:unit{l}")
}

/// A body pose: origin and rotation (rows).
type BodyPose = (V3, M3);

/// Name of the body that carries an end of unit `l`.
fn end_body(l: usize, end: End) -> String {
    match end {
        End::Base => format!("unit{l}"),
        End::Tip => format!("unit{l}/link{}", LINKS - 1),
    }
}

/// The latch point of an end in its body's frame.
fn end_point(plan: &Plan, end: End) -> V3 {
    match end {
        End::Base => [0.0; 3],
        End::Tip => [plan.scenario.robot.link_lengths[LINKS - 1], 0.0, 0.0],
    }
}

/// The pose of the body carrying `end` of a unit at knot `t`, from its
/// motion in the latch gauge.
fn end_pose(plan: &Plan, motion: &UnitMotion, t: usize, end: End) -> BodyPose {
    let frames = forward_kinematics(&plan.scenario.robot, &motion.base[t], &motion.angles[t]);
    let f = &frames[match end {
        End::Base => 0,
        End::Tip => LINKS - 1,
    }];
    (f.position, f.rotation)
}

/// The `<weld>` of one latch interval: `relpose` = body2's pose relative
/// to body1 at the interval's first knot (MuJoCo then welds at body2's
/// origin; `anchor` is left at 0, where MuJoCo reads both the same way).
fn weld(plan: &Plan, motions: &[UnitMotion], w: &LatchWeld) -> Element {
    let end = End::from(w.end);
    let t = w.first;
    let (p1, r1) = end_pose(plan, &motions[w.unit], t, end);
    let (body2, (p2, r2)): (Option<String>, BodyPose) = match w.target {
        Target::WallAnchor { .. } => (None, ([0.0; 3], IDENTITY)),
        Target::BoxAnchor { box_index, .. } => (
            Some(format!("box:{}", plan.scenario.boxes[box_index].name)),
            (plan.steps[t].boxes[box_index].position, IDENTITY),
        ),
        Target::Unit { unit, end: e } => (
            Some(end_body(unit, e.into())),
            end_pose(plan, &motions[unit], t, e.into()),
        ),
    };
    let rel_p = apply_transpose(&r1, sub(p2, p1));
    let rel_q = quaternion(&mul(&transpose(&r1), &r2));
    let mut e = Element::new("weld")
        .attr("name", &w.name)
        .attr("body1", end_body(w.unit, end));
    if let Some(b) = body2 {
        e = e.attr("body2", b);
    }
    e.attr("relpose", numbers(&[rel_p.as_slice(), &rel_q].concat()))
        .attr("active", "false")
}

fn inertial(i: &Inertial) -> Element {
    Element::new("inertial")
        .attr("pos", numbers(&i.com))
        .attr("mass", i.mass)
        .attr("diaginertia", numbers(&i.diagonal))
}

/// The `friction` of every colliding geom: μ = `limits.friction`
/// (sliding), then MuJoCo's torsional and rolling defaults.
fn friction(plan: &Plan) -> String {
    numbers(&[plan.scenario.limits.friction, 0.005, 0.0001])
}

/// A geom that does not collide.
fn ghost(e: Element) -> Element {
    e.attr("contype", 0).attr("conaffinity", 0)
}

/// Colour of unit `l` (cycled).
fn unit_rgba(l: usize) -> &'static str {
    [
        "0.85 0.35 0.1 1",
        "0.1 0.45 0.85 1",
        "0.2 0.65 0.25 1",
        "0.6 0.3 0.75 1",
    ][l % 4]
}

/// The body tree of unit `l`, posed at knot 0.
fn unit_body(plan: &Plan, motion: &UnitMotion, l: usize, model: UnitModel) -> Element {
    let robot = &plan.scenario.robot;
    let actuated = model == UnitModel::Actuated;
    let foot = |end: End| {
        Element::new("geom")
            .attr("name", format!("unit{l}/foot:{}", end.name()))
            .attr("type", "sphere")
            .attr("size", FOOT_RADIUS)
            .attr("pos", numbers(&end_point(plan, end)))
            .attr("contype", FOOT_BIT)
            .attr("conaffinity", 0)
            .attr("friction", friction(plan))
            .attr("rgba", unit_rgba(l))
    };
    let link = |j: usize| {
        ghost(
            Element::new("geom")
                .attr("name", format!("unit{l}/link{j}"))
                .attr("type", "cylinder")
                .attr("size", LINK_RADIUS)
                .attr(
                    "fromto",
                    numbers(&[0.0, 0.0, 0.0, robot.link_lengths[j], 0.0, 0.0]),
                )
                .attr("rgba", unit_rgba(l)),
        )
    };
    let site = |name: &str, pos: V3| {
        Element::new("site")
            .attr("name", format!("unit{l}/{name}"))
            .attr("pos", numbers(&pos))
            .attr("size", LINK_RADIUS * 1.2)
    };
    // Built from the tip inwards: body j holds body j+1.
    let mut inner = site("tip", end_point(plan, End::Tip));
    for j in (1..LINKS).rev() {
        let mut joint = Element::new("joint")
            .attr("name", format!("unit{l}/joint{j}"))
            .attr("type", "hinge")
            .attr("axis", numbers(&joint_axis_vector(robot, j)));
        if actuated {
            joint = joint.attr("armature", SERVO_ARMATURE);
        }
        let mut body = Element::new("body")
            .attr("name", format!("unit{l}/link{j}"))
            .attr("pos", numbers(&[robot.link_lengths[j - 1], 0.0, 0.0]))
            .attr("gravcomp", u8::from(!actuated))
            .child(joint)
            .child(inertial(&link_inertial(robot, j)))
            .child(link(j));
        if actuated && j == LINKS - 1 {
            body.push(foot(End::Tip));
        }
        body.push(inner);
        inner = body;
    }
    let base = &motion.base[0];
    let mut body = Element::new("body")
        .attr("name", format!("unit{l}"))
        .attr("pos", numbers(&base.position))
        .attr("quat", numbers(&quaternion(&base.rotation)));
    body = match model {
        UnitModel::Kinematic => body.attr("mocap", "true"),
        UnitModel::Actuated => body
            .child(Element::new("freejoint").attr("name", format!("unit{l}")))
            .child(foot(End::Base)),
    };
    body.child(inertial(&link_inertial(robot, 0)))
        .child(link(0))
        .child(site("base", [0.0; 3]))
        .child(inner)
}

/// The mocap body that carries unit `l`'s base while the unit is free
/// (actuated scenes).
fn carrier_body(motion: &UnitMotion, l: usize) -> Element {
    let base = &motion.base[0];
    Element::new("body")
        .attr("name", format!("unit{l}/carrier"))
        .attr("mocap", "true")
        .attr("pos", numbers(&base.position))
        .attr("quat", numbers(&quaternion(&base.rotation)))
}

/// The servo motors of unit `l`: joint torque within ±`robot.joint_torque`.
fn servos(plan: &Plan, l: usize) -> impl Iterator<Item = Element> + '_ {
    let tau = plan.scenario.robot.joint_torque;
    (1..LINKS).map(move |k| {
        Element::new("motor")
            .attr("name", format!("unit{l}/servo{k}"))
            .attr("joint", format!("unit{l}/joint{k}"))
            .attr("ctrlrange", numbers(&[-tau, tau]))
            .attr("ctrllimited", "true")
    })
}

/// The environment geoms, meshes and sites (see the module docs).
fn environment(plan: &Plan, world: &World, model: UnitModel) -> (Vec<Element>, Vec<Element>) {
    let s = &plan.scenario;
    let friction = friction(plan);
    let lowest = world
        .floors
        .iter()
        .flatten()
        .fold(f64::INFINITY, |m, &z| m.min(z));
    let bottom = lowest - FLOOR_THICKNESS;
    let (mut meshes, mut geoms) = (Vec::new(), Vec::new());
    for (r, p) in s.regions.iter().zip(&world.regions) {
        let volume = format!("region:{}", r.name);
        meshes.push(
            Element::new("mesh")
                .attr("name", &volume)
                .attr("vertex", numbers(&p.vertices.concat())),
        );
        geoms.push(ghost(
            Element::new("geom")
                .attr("name", &volume)
                .attr("type", "mesh")
                .attr("mesh", &volume)
                .attr("group", 3)
                .attr("rgba", "0.4 0.6 0.9 0.08"),
        ));
        let floor = match (r.kind, p.floor()) {
            (RegionKind::Ground, Some(z)) => z,
            _ => continue,
        };
        let tol = 1e-9 * (1.0 + floor.abs());
        let slab = |top: f64| -> Vec<f64> {
            p.vertices
                .iter()
                .filter(|v| (v[2] - floor).abs() <= tol)
                .flat_map(|v| [v[0], v[1], top, v[0], v[1], bottom])
                .collect()
        };
        let name = format!("floor:{}", r.name);
        meshes.push(
            Element::new("mesh")
                .attr("name", &name)
                .attr("vertex", numbers(&slab(floor))),
        );
        geoms.push(
            Element::new("geom")
                .attr("name", &name)
                .attr("type", "mesh")
                .attr("mesh", &name)
                .attr("friction", &friction)
                .attr("rgba", "0.55 0.55 0.5 1"),
        );
        if model == UnitModel::Actuated {
            // What the feet stand on: the floor lowered by a foot's radius,
            // so a foot touches it when its end is on the floor.
            let name = format!("feet:{}", r.name);
            meshes.push(
                Element::new("mesh")
                    .attr("name", &name)
                    .attr("vertex", numbers(&slab(floor - FOOT_RADIUS))),
            );
            geoms.push(
                Element::new("geom")
                    .attr("name", &name)
                    .attr("type", "mesh")
                    .attr("mesh", &name)
                    .attr("contype", 0)
                    .attr("conaffinity", FOOT_BIT)
                    .attr("friction", &friction)
                    .attr("group", 3)
                    .attr("rgba", "0 0 0 0"),
            );
        }
    }
    for a in &s.anchors {
        if a.surface == Surface::Wall {
            let [side, thick] = WALL_PLATE;
            geoms.push(
                Element::new("geom")
                    .attr("name", format!("wall:{}", a.name))
                    .attr("type", "box")
                    .attr("size", numbers(&[side / 2.0, side / 2.0, thick / 2.0]))
                    .attr(
                        "pos",
                        numbers(&sub(a.position, scale(a.normal, thick / 2.0))),
                    )
                    .attr("zaxis", numbers(&a.normal))
                    .attr("friction", &friction)
                    .attr("rgba", "0.7 0.7 0.65 1"),
            );
        }
        geoms.push(
            Element::new("site")
                .attr("name", format!("anchor:{}", a.name))
                .attr("pos", numbers(&a.position))
                .attr("zaxis", numbers(&a.normal))
                .attr("size", 0.02)
                .attr("rgba", "0.9 0.2 0.2 1"),
        );
    }
    (meshes, geoms)
}

/// The body of box `i` at its start.
fn box_body(plan: &Plan, i: usize) -> Element {
    let b = &plan.scenario.boxes[i];
    let name = format!("box:{}", b.name);
    let mut body = Element::new("body")
        .attr("name", &name)
        .attr("pos", numbers(&b.start))
        .child(Element::new("freejoint").attr("name", &name))
        .child(inertial(&box_inertial(b.mass, b.size)))
        .child(
            Element::new("geom")
                .attr("name", &name)
                .attr("type", "box")
                .attr("size", numbers(&b.size.map(|x| x / 2.0)))
                .attr("friction", friction(plan))
                .attr("rgba", "0.8 0.65 0.35 1"),
        );
    for (face, n) in FACE_NORMALS.iter().enumerate() {
        body.push(
            Element::new("site")
                .attr("name", format!("{name}/{}", FACE_NAMES[face]))
                .attr("pos", numbers(&face_offset(b.size, face)))
                .attr("zaxis", numbers(n))
                .attr("size", 0.015),
        );
    }
    body
}

/// Keyframe `knot<t>` (see the module docs).
fn keyframe(plan: &Plan, motions: &[UnitMotion], t: usize, model: UnitModel) -> Element {
    let step = &plan.steps[t];
    let mut qpos: Vec<f64> = Vec::new();
    for m in motions {
        if model == UnitModel::Actuated {
            qpos.extend(m.base[t].position);
            qpos.extend(quaternion(&m.base[t].rotation));
        }
        qpos.extend(m.angles[t]);
    }
    let unit_dofs = match model {
        UnitModel::Kinematic => LINKS - 1,
        UnitModel::Actuated => LINKS - 1 + 6,
    };
    let mut qvel = vec![0.0; unit_dofs * motions.len()];
    for b in &step.boxes {
        qpos.extend(b.position.iter().chain(&[1.0, 0.0, 0.0, 0.0]));
        qvel.extend(b.velocity.iter().chain(&[0.0; 3]));
    }
    let mpos: Vec<f64> = motions.iter().flat_map(|m| m.base[t].position).collect();
    let mquat: Vec<f64> = motions
        .iter()
        .flat_map(|m| quaternion(&m.base[t].rotation))
        .collect();
    let mut key = Element::new("key")
        .attr("name", format!("knot{t}"))
        .attr("time", step.time)
        .attr("qpos", numbers(&qpos))
        .attr("qvel", numbers(&qvel));
    if !motions.is_empty() {
        key = key
            .attr("mpos", numbers(&mpos))
            .attr("mquat", numbers(&mquat));
    }
    key
}

/// The MJCF scene of a well-formed plan (`check::require_well_formed`)
/// with kinematic units. Errors when the embedded scenario does not
/// validate or a unit's frames cannot be read as joint angles.
pub fn scene(plan: &Plan) -> Result<MjcfScene> {
    scene_with(plan, UnitModel::Kinematic)
}

/// [`scene`] with actuated units (see the module docs), for executing the
/// plan's joint trajectories.
pub fn actuated_scene(plan: &Plan) -> Result<MjcfScene> {
    scene_with(plan, UnitModel::Actuated)
}

/// The MJCF scene of a plan with the given unit model.
fn scene_with(plan: &Plan, model: UnitModel) -> Result<MjcfScene> {
    let s = &plan.scenario;
    s.validate("plan scenario")?;
    check_robot_shape(&s.robot)?;
    let world = World::new(s);
    let motions = plan_motions(plan)?;
    let latches = latch_schedule(plan);
    let (meshes, env) = environment(plan, &world, model);
    let (lo, hi) = world.bounds;
    let centre = scale(add(lo, hi), 0.5);
    let top = add(centre, [0.0, 0.0, 0.5 * world.extent() + 2.0]);
    let mut worldbody = Element::new("worldbody").child(
        Element::new("light")
            .attr("pos", numbers(&top))
            .attr("dir", "0 0 -1")
            .attr("directional", "true"),
    );
    for e in env {
        worldbody.push(e);
    }
    for (l, m) in motions.iter().enumerate() {
        worldbody.push(unit_body(plan, m, l, model));
        if model == UnitModel::Actuated {
            worldbody.push(carrier_body(m, l));
        }
    }
    for i in 0..s.boxes.len() {
        worldbody.push(box_body(plan, i));
    }
    let mut equality = Element::new("equality");
    let mut custom = Element::new("custom");
    if model == UnitModel::Actuated {
        for l in 0..motions.len() {
            equality.push(
                Element::new("weld")
                    .attr("name", drive_name(l))
                    .attr("body1", format!("unit{l}"))
                    .attr("body2", format!("unit{l}/carrier"))
                    .attr("relpose", "0 0 0 1 0 0 0")
                    .attr("active", "false"),
            );
        }
    }
    for w in &latches {
        equality.push(weld(plan, &motions, w));
        let active: Vec<f64> = (0..plan.steps.len())
            .map(|t| f64::from(u8::from((w.first..=w.last).contains(&t))))
            .collect();
        custom.push(
            Element::new("numeric")
                .attr("name", &w.name)
                .attr("size", active.len())
                .attr("data", numbers(&active)),
        );
    }
    let units = match model {
        UnitModel::Kinematic => {
            "Units are kinematic: a mocap base and gravity-compensated hinge chains, no \
             actuators, no collisions."
        }
        UnitModel::Actuated => {
            "Units are actuated: a free base, torque-limited servo motors on every joint, \
             feet that touch the floors, a mocap carrier welded to a free unit's base."
        }
    };
    let mut root = Element::new("mujoco")
        .attr("model", format!("limms {}", s.name))
        .comment(&format!(
            "Generated by limms (MJCF; docs/outputs.md). {units} Boxes are free bodies. One \
             keyframe per plan knot; the latch schedule is the weld equalities, switched per \
             keyframe by the custom numeric of the same name."
        ))
        .child(
            Element::new("compiler")
                .attr("angle", "radian")
                .attr("autolimits", "true"),
        )
        .child(
            Element::new("option")
                .attr("timestep", TIMESTEP)
                .attr("gravity", numbers(&[0.0, 0.0, -s.limits.gravity])),
        )
        .child(
            Element::new("statistic")
                .attr("center", numbers(&centre))
                .attr("extent", world.extent().max(1.0)),
        )
        .child(Element::new("asset").children(meshes))
        .child(worldbody);
    if model == UnitModel::Actuated && !motions.is_empty() {
        root = root.child(
            Element::new("actuator").children((0..motions.len()).flat_map(|l| servos(plan, l))),
        );
    }
    if !latches.is_empty() || model == UnitModel::Actuated && !motions.is_empty() {
        root = root.child(equality);
    }
    if !latches.is_empty() {
        root = root.child(custom);
    }
    root = root.child(
        Element::new("keyframe")
            .children((0..plan.steps.len()).map(|t| keyframe(plan, &motions, t, model))),
    );
    Ok(MjcfScene {
        xml: root.to_document(),
        keyframes: plan.steps.len(),
        latches,
    })
}
