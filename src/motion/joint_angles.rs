//! Joint angles of a unit from its frames, forward kinematics back, and the
//! per-unit joint-space motion over the knots of a plan.
//!
//! **Zero configuration.** All six angles θ₁…θ₆ = 0 is the straight unit:
//! every frame has the base frame's orientation R₀, so the links lie along
//! x₀ and every bend axis is z₀. Joint k (1…6, at frame k, between link k−1
//! and link k) turns link k relative to link k−1 about the local axis its
//! kind names: R_k = R_{k−1}·Rot(a_k, θ_k) with a_k = x for a `twist` and
//! a_k = z for a `bend` joint, positive counter-clockwise about that axis.
//! Positions follow the links: p_{j+1} = p_j + ℓ_j·x_j, and the tip latch
//! frame carries link 6's orientation, R₇ = R₆ (docs/plan-format.md).

use std::borrow::Cow;

use crate::check::v3::{add, dist, max_abs_diff, scale, V3};
use crate::formulation::Target;
use crate::model::{joint_is_twist, End, FRAMES, LINKS};
use crate::output::plan::{held_connections, Frame, Plan, UnitState};
use crate::scenario::Robot;
use crate::{Error, Result};

use super::rotation::{about, angle_about, axis_of, mul, transpose, Axis, M3};

/// Number of joints of a unit.
pub const JOINTS: usize = LINKS - 1;

/// The six joint angles θ₁…θ₆, rad.
pub type Angles = [f64; JOINTS];

/// Position and orientation of a frame (the base frame 0 of a unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Origin p, m.
    pub position: V3,
    /// Orientation R, rows.
    pub rotation: M3,
}

/// a_k: the local axis joint `k` (1…6) turns about.
pub fn joint_axis(robot: &Robot, k: usize) -> Axis {
    if joint_is_twist(robot, k) {
        Axis::X
    } else {
        Axis::Z
    }
}

/// `Ok` when the robot has the shape the motion code indexes: 7 link
/// lengths, 6 joint axes and, if given, 7 link masses (always so for a
/// validated scenario; a plan's embedded one may not be).
pub fn check_robot_shape(robot: &Robot) -> Result<()> {
    let masses = robot.link_masses.as_ref().map_or(LINKS, Vec::len);
    if robot.link_lengths.len() == LINKS && robot.joint_axes.len() == JOINTS && masses == LINKS {
        Ok(())
    } else {
        Err(Error::Plan(format!(
            "the robot needs {LINKS} link lengths, {JOINTS} joint axes and {LINKS} link masses              (if given); it has {}, {} and {masses}",
            robot.link_lengths.len(),
            robot.joint_axes.len()
        )))
    }
}

/// Forward kinematics: the 8 frames of a unit with base frame `base` and
/// joint angles θ (R_k = R_{k−1}·Rot(a_k, θ_k), p_{j+1} = p_j + ℓ_j·x_j,
/// R₇ = R₆). The robot must pass [`check_robot_shape`].
pub fn forward_kinematics(robot: &Robot, base: &Pose, angles: &Angles) -> Vec<Frame> {
    let mut rot = [base.rotation; FRAMES];
    for k in 1..=JOINTS {
        rot[k] = mul(&rot[k - 1], &about(joint_axis(robot, k), angles[k - 1]));
    }
    rot[FRAMES - 1] = rot[FRAMES - 2];
    let mut frames = Vec::with_capacity(FRAMES);
    let mut p = base.position;
    for (j, r) in rot.iter().enumerate() {
        frames.push(Frame {
            position: p,
            rotation: *r,
        });
        if j < LINKS {
            p = add(p, scale(axis_of(r, Axis::X), robot.link_lengths[j]));
        }
    }
    frames
}

/// Largest difference between two frame lists: max over frames of ‖Δp‖ (m)
/// and of the largest rotation entry |ΔR_ij|.
pub fn frames_difference(a: &[Frame], b: &[Frame]) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    a.iter()
        .zip(b)
        .map(|(x, y)| dist(x.position, y.position).max(max_abs_diff(&x.rotation, &y.rotation)))
        .fold(
            0.0,
            |m, e| if e.is_nan() { f64::INFINITY } else { m.max(e) },
        )
}

/// Joint angles recovered from one knot's frames.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KnotAngles {
    /// θ_k = the angle about a_k of R_{k−1}ᵀR_k (nearest rotation about that
    /// axis), in (−π, π].
    pub angles: Angles,
    /// The round-trip residual: [`frames_difference`] between the frames and
    /// the forward kinematics of `angles` from frame 0 (0 for exact frames;
    /// off-axis relative rotations and wrong link vectors show up here).
    pub residual: f64,
}

/// Recovers θ₁…θ₆ from a unit's 8 frames. Errors when there are not 8 or
/// the robot is malformed ([`check_robot_shape`]).
pub fn recover_joint_angles(robot: &Robot, frames: &[Frame]) -> Result<KnotAngles> {
    check_robot_shape(robot)?;
    if frames.len() != FRAMES {
        return Err(Error::Plan(format!(
            "a unit has {} frames, expected {FRAMES}",
            frames.len()
        )));
    }
    let angles: Angles = std::array::from_fn(|i| {
        let k = i + 1;
        let rel = mul(&transpose(&frames[k - 1].rotation), &frames[k].rotation);
        angle_about(joint_axis(robot, k), &rel)
    });
    let base = Pose {
        position: frames[0].position,
        rotation: frames[0].rotation,
    };
    let residual = frames_difference(frames, &forward_kinematics(robot, &base, &angles));
    Ok(KnotAngles { angles, residual })
}

/// θ shifted by a multiple of 2π to lie within π of `previous`.
pub fn unwrap_angle(angle: f64, previous: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    angle + tau * ((previous - angle) / tau).round()
}

/// The joint-space motion of one unit over the knots of a plan.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitMotion {
    /// Unit index l.
    pub unit: usize,
    /// Knot times, s.
    pub times: Vec<f64>,
    /// θ(t) per knot, unwrapped: consecutive knots differ by < π per joint.
    pub angles: Vec<Angles>,
    /// Base frame (frame 0) per knot, in the latch gauge (see [`unit_motion`]).
    pub base: Vec<Pose>,
    /// Largest [`KnotAngles::residual`] over the knots.
    pub residual: f64,
}

/// The fixed-orientation target an end is latched to at a knot (wall
/// anchors and box faces: boxes never rotate), if any.
fn fixed_latch(unit: &UnitState, end: End) -> Option<&Target> {
    unit.connection(end)
        .filter(|t| !matches!(t, Target::Unit { .. }))
}

/// The joint-space motion of unit `l`: [`recover_joint_angles`] at every
/// knot, unwrapped across knots, in the **latch gauge**.
///
/// A twist joint next to a latch (joint 1 of the base link, joint 6 of the
/// tip link, when they are twists) turns the end link about its own axis,
/// which the latch's radial symmetry makes invisible in the frames; the
/// planner fixes that gauge by giving the end link its neighbour's frame
/// (θ = 0). A latched end cannot spin in its latch, so here an end latched
/// to the same wall anchor or box face at knots t−1 and t keeps its
/// orientation about its axis from t−1 and the twist joint takes up the
/// difference; at other knots the twist angle holds its previous value (an
/// unlatched end turns freely). Every frame position and the orientations
/// of frames 1…5 are the plan's; those of the end links differ from the
/// plan's by a rotation about their own x axis only.
pub fn unit_motion(plan: &Plan, l: usize) -> Result<UnitMotion> {
    let poses = plan
        .steps
        .iter()
        .enumerate()
        .map(|(t, step)| {
            step.units
                .get(l)
                .map(|u| (step.time, Cow::Borrowed(u)))
                .ok_or_else(|| Error::Plan(format!("knot {t} has no unit {l}")))
        })
        .collect::<Result<Vec<_>>>()?;
    motion_through(&plan.scenario.robot, l, &poses)
}

/// The time of the sub-knot of step t → t+1: the step's middle.
pub fn sub_knot_time(plan: &Plan, t: usize) -> Option<f64> {
    let (a, b) = (plan.steps.get(t)?, plan.steps.get(t + 1)?);
    Some(0.5 * (a.time + b.time))
}

/// [`unit_motion`] through the plan's sub-knots too: after knot t, the
/// sub-knot of step t → t+1 where it places unit `l`, at the step's middle
/// ([`sub_knot_time`]), with the connections that hold over the step
/// (`output::plan::held_connections`), so its latched ends keep their
/// gauge. This is the motion `limms export --rate` interpolates.
pub fn unit_motion_with_sub_knots(plan: &Plan, l: usize) -> Result<UnitMotion> {
    let mut poses = Vec::with_capacity(2 * plan.steps.len());
    for (t, step) in plan.steps.iter().enumerate() {
        let unit = step
            .units
            .get(l)
            .ok_or_else(|| Error::Plan(format!("knot {t} has no unit {l}")))?;
        poses.push((step.time, Cow::Borrowed(unit)));
        let sub = step.sub_knot.as_ref().and_then(|k| k.frames(l));
        let next = plan.steps.get(t + 1).and_then(|n| n.units.get(l));
        if let (Some(frames), Some(next), Some(time)) = (sub, next, sub_knot_time(plan, t)) {
            let mid = UnitState {
                mode: unit.mode,
                frames: frames.to_vec(),
                connections: held_connections(unit, next).into_iter().cloned().collect(),
                ground_contact: Vec::new(),
            };
            poses.push((time, Cow::Owned(mid)));
        }
    }
    motion_through(&plan.scenario.robot, l, &poses)
}

/// The motion of unit `l` through `poses` (time, state), in the latch
/// gauge of [`unit_motion`].
fn motion_through(
    robot: &Robot,
    l: usize,
    poses: &[(f64, Cow<'_, UnitState>)],
) -> Result<UnitMotion> {
    check_robot_shape(robot)?;
    let twist_base = joint_is_twist(robot, 1);
    let twist_tip = joint_is_twist(robot, JOINTS);
    let mut motion = UnitMotion {
        unit: l,
        times: Vec::with_capacity(poses.len()),
        angles: Vec::with_capacity(poses.len()),
        base: Vec::with_capacity(poses.len()),
        residual: 0.0,
    };
    let mut tip_rot: Option<M3> = None;
    for (t, (time, unit)) in poses.iter().enumerate() {
        let unit: &UnitState = unit;
        let fr = &unit.frames;
        let knot = recover_joint_angles(robot, fr)?;
        motion.residual = motion.residual.max(knot.residual);
        let mut th = knot.angles;
        let mut base_rot = fr[0].rotation;
        let prev = (t > 0).then(|| (&*poses[t - 1].1, motion.angles[t - 1]));
        let held = |end: End| match prev {
            Some((p, _)) => {
                let now = fixed_latch(unit, end);
                now.is_some() && now == fixed_latch(p, end)
            }
            None => false,
        };
        if let Some((_, prev_th)) = prev {
            if twist_base {
                th[0] = if held(End::Base) {
                    let rel = mul(&transpose(&motion.base[t - 1].rotation), &fr[1].rotation);
                    angle_about(Axis::X, &rel)
                } else {
                    prev_th[0]
                };
                base_rot = mul(&fr[1].rotation, &about(Axis::X, -th[0]));
            }
            if twist_tip {
                if let (true, Some(r6)) = (held(End::Tip), tip_rot) {
                    th[JOINTS - 1] = angle_about(Axis::X, &mul(&transpose(&fr[5].rotation), &r6));
                } else {
                    th[JOINTS - 1] = prev_th[JOINTS - 1];
                }
            }
            for k in 0..JOINTS {
                th[k] = unwrap_angle(th[k], prev_th[k]);
            }
        }
        tip_rot = Some(mul(&fr[5].rotation, &about(Axis::X, th[JOINTS - 1])));
        motion.times.push(*time);
        motion.angles.push(th);
        motion.base.push(Pose {
            position: fr[0].position,
            rotation: base_rot,
        });
    }
    Ok(motion)
}

/// [`unit_motion`] of every unit of a plan.
pub fn plan_motions(plan: &Plan) -> Result<Vec<UnitMotion>> {
    (0..plan.scenario.units.count)
        .map(|l| unit_motion(plan, l))
        .collect()
}

/// [`unit_motion_with_sub_knots`] of every unit of a plan.
pub fn plan_motions_with_sub_knots(plan: &Plan) -> Result<Vec<UnitMotion>> {
    (0..plan.scenario.units.count)
        .map(|l| unit_motion_with_sub_knots(plan, l))
        .collect()
}
