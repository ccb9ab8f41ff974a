//! The crawl generator of one quadruped segment (the schedule and the body
//! trajectory; see the module doc of `gait`).

use std::f64::consts::TAU;

use rayon::prelude::*;

use super::ik::{solve_leg, wrist_distance, IkFailure, LegPose, LegTask};
use super::{
    reverse_chain, symmetric_unit, FootPhase, GaitLeg, GaitSegment, GaitSettings, LegSample,
    Segment, SubStep, SubStepKind,
};
use crate::check::gait::{floor_below, support_margin};
use crate::check::v3::{add, dist, scale, sub, V3};
use crate::formulation::EndName;
use crate::model::{face_offset, World, FACE_NORMALS, FRAMES};
use crate::motion::rotation::{mul, slerp_rotation, transpose, M3};
use crate::motion::{forward_kinematics, UnitMotion, JOINTS};
use crate::motion::{Angles, Pose};
use crate::output::plan::Plan;
use crate::scenario::Robot;
use crate::{Error, Result};

/// A foot has moved between two knots when it travels more than this, m.
const MOVED: f64 = 1e-9;
/// Forward-difference step of the body's centre-of-mass Jacobian, m.
const BODY_STEP: f64 = 1e-3;
/// The most parts a leg's move between sub-steps is split into when its
/// inverse kinematics does not converge in one.
const HOMOTOPY_SPLITS: usize = 16;
/// Reach every leg keeps in hand when the body's target is chosen, m.
const REACH_SLACK: f64 = 0.02;
/// A swinging leg that moves more than this between sub-steps is carried
/// over by intermediate ones, each at most this far, rad ([`Ctx::bridge`]).
const BRIDGE_STEP: f64 = 0.05;
/// A swinging foot travels this much above the clearance, m: room for the
/// joint-space sub-steps of a bridge, which sag below the straight path.
const SWING_ROOM: f64 = 0.03;
/// A bridge's foot that sags below its phase's height is put back this far
/// above it, m.
const BRIDGE_LIFT: f64 = 0.005;
/// Half-width of the square the body's target is searched in, m.
const TARGET_SEARCH: f64 = 0.4;
/// Grid step of that search, m.
const TARGET_GRID: f64 = 0.01;

fn lerp(a: V3, b: V3, u: f64) -> V3 {
    add(a, scale(sub(b, a), u))
}

fn smoothstep(u: f64) -> f64 {
    u * u * (3.0 - 2.0 * u)
}

/// The pose a fraction `u` of the way from `a` to `b` (θ linear, R₀ slerped).
fn blend(a: &LegPose, b: &LegPose, u: f64) -> LegPose {
    LegPose {
        base: slerp_rotation(&a.base, &b.base, u),
        angles: std::array::from_fn(|k| a.angles[k] + u * (b.angles[k] - a.angles[k])),
    }
}

/// `angles`, each moved by a multiple of 2π to within π of `near`'s.
fn unwrapped(angles: &Angles, near: &Angles) -> Angles {
    std::array::from_fn(|k| {
        let d = angles[k] - near[k];
        near[k] + d - (d / TAU).round() * TAU
    })
}

/// How far apart two poses are: the largest joint change or rotation of R₀, rad.
fn pose_distance(a: &LegPose, b: &LegPose) -> f64 {
    let r = mul(&transpose(&a.base), &b.base);
    let trace = r[0][0] + r[1][1] + r[2][2];
    let turn = ((trace - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
    (0..JOINTS)
        .map(|k| (a.angles[k] - b.angles[k]).abs())
        .fold(turn, f64::max)
}

/// What every sub-step of a segment is computed from.
struct Ctx<'a> {
    plan: &'a Plan,
    robot: &'a Robot,
    world: World,
    motions: &'a [UnitMotion],
    settings: &'a GaitSettings,
    segment: &'a Segment,
    size: V3,
    box_mass: f64,
}

/// The state of the walking body after a sub-step.
#[derive(Clone)]
struct State {
    body: V3,
    feet: Vec<V3>,
    phases: Vec<FootPhase>,
    poses: Vec<LegPose>,
    com: V3,
}

impl Ctx<'_> {
    fn leg(&self, i: usize) -> GaitLeg {
        self.segment.legs[i]
    }

    fn knot_foot(&self, t: usize, i: usize) -> V3 {
        self.motions[self.leg(i).unit].base[t].position
    }

    fn grounded(&self, t: usize, i: usize) -> bool {
        !self.plan.steps[t].units[self.leg(i).unit]
            .ground_contact
            .is_empty()
    }

    fn knot_body(&self, t: usize) -> V3 {
        self.plan.steps[t].boxes[self.segment.box_index].position
    }

    fn floor(&self, p: V3) -> f64 {
        let ground = self
            .world
            .regions
            .iter()
            .zip(&self.world.floors)
            .filter_map(|(r, z)| z.map(|z| (r, z)));
        floor_below(ground, p).unwrap_or(p[2])
    }

    /// The foot's point on the floor below it.
    fn ground(&self, p: V3) -> V3 {
        [p[0], p[1], self.floor(p)]
    }

    /// The plan's configuration of leg `i` at knot `t` (latch gauge).
    fn knot_pose(&self, t: usize, i: usize) -> LegPose {
        let m = &self.motions[self.leg(i).unit];
        LegPose {
            base: m.base[t].rotation,
            angles: m.angles[t],
        }
    }

    /// The plan's configuration of leg `i` interpolated at `time` in step t → t+1.
    fn reference(&self, t: usize, i: usize, time: f64) -> LegPose {
        let m = &self.motions[self.leg(i).unit];
        let u = ((time - m.times[t]) / (m.times[t + 1] - m.times[t])).clamp(0.0, 1.0);
        blend(&self.knot_pose(t, i), &self.knot_pose(t + 1, i), u)
    }

    fn task(&self, i: usize, body: V3, foot: V3) -> LegTask {
        let face = self.leg(i).face;
        LegTask {
            foot,
            anchor: add(body, face_offset(self.size, face)),
            direction: FACE_NORMALS[face].map(|x| -x),
            floor: self.floor(foot),
        }
    }

    /// Every leg placed for `body` and `feet`, from `from`'s poses.
    ///
    /// When a leg's inverse kinematics does not converge from its last pose
    /// (the foot and the box moved too far for the local solve), the move
    /// from `from` is split into 2, 4, … [`HOMOTOPY_SPLITS`] equal parts,
    /// each solved from the one before: a continuation that follows the
    /// same branch of the chain. Failing that, the plan's configurations
    /// (interpolated, then the two knots') are tried as starts; such a
    /// switch of branch is bridged when the leg swings ([`Ctx::bridge`]),
    /// and otherwise shows as a joint step in `check::gait`'s report.
    fn place(
        &self,
        t: usize,
        time: f64,
        body: V3,
        feet: &[V3],
        from: &State,
    ) -> Result<Vec<LegPose>> {
        (0..feet.len())
            .map(|i| {
                // Each solve prefers its start: the legs move as little as
                // the task asks (continuity between sub-steps).
                let solve = |body: V3, foot: V3, start: &LegPose| {
                    solve_leg(self.robot, &self.task(i, body, foot), start, start)
                };
                let mut result = solve(body, feet[i], &from.poses[i]);
                let mut parts = 2;
                while matches!(result, Err(IkFailure::NotConverged(_))) && parts <= HOMOTOPY_SPLITS {
                    result = (1..=parts).try_fold(from.poses[i], |pose, k| {
                        let u = k as f64 / parts as f64;
                        solve(lerp(from.body, body, u), lerp(from.feet[i], feet[i], u), &pose)
                    });
                    parts *= 2;
                }
                // Last, the plan's own configurations as starts: the
                // interpolated one, then the two knots' (built only when
                // needed: this is every leg at every sub-step).
                let starts: [&dyn Fn() -> LegPose; 3] = [
                    &|| self.reference(t, i, time),
                    &|| self.knot_pose(t, i),
                    &|| self.knot_pose(t + 1, i),
                ];
                for start in starts {
                    if !matches!(result, Err(IkFailure::NotConverged(_))) {
                        break;
                    }
                    tracing::trace!(
                        "gait: t = {time:.4} s, unit {} starts from the plan ({result:?})",
                        self.leg(i).unit
                    );
                    result = solve(body, feet[i], &start());
                }
                // The same configuration with each angle nearest the last
                // (θ and θ ± 2π are one joint position).
                let result = result.map(|p| LegPose {
                    angles: unwrapped(&p.angles, &from.poses[i].angles),
                    ..p
                });
                result.map_err(|e| {
                    Error::Plan(format!(
                        "gait refinement: at t = {time:.3} s (between knots {t} and {}), leg unit {} \
                         with its foot at ({:.3}, {:.3}, {:.3}) and the box at ({:.3}, {:.3}, {:.3}): {e}",
                        t + 1,
                        self.leg(i).unit,
                        feet[i][0],
                        feet[i][1],
                        feet[i][2],
                        body[0],
                        body[1],
                        body[2]
                    ))
                })
            })
            .collect()
    }

    /// c: centre of mass of the box and the four legs.
    fn com(&self, body: V3, feet: &[V3], poses: &[LegPose]) -> V3 {
        let mut m = self.box_mass;
        let mut c = scale(body, self.box_mass);
        for (foot, pose) in feet.iter().zip(poses) {
            let fr = pose.frames(self.robot, *foot);
            for j in 0..fr.len() - 1 {
                let mj = self.robot.link_mass(j);
                c = add(c, scale(add(fr[j].position, fr[j + 1].position), 0.5 * mj));
                m += mj;
            }
        }
        scale(c, 1.0 / m)
    }

    /// m_leg: the mass of one leg unit (its links), kg.
    fn leg_mass(&self) -> f64 {
        (0..FRAMES - 1).map(|j| self.robot.link_mass(j)).sum()
    }

    /// (m_box + ½ m_legs) / m: about how far c moves when the body moves 1 m.
    fn riding_share(&self) -> f64 {
        let legs = 4.0 * self.leg_mass();
        (self.box_mass + 0.5 * legs) / (self.box_mass + legs)
    }

    fn margin(&self, feet: &[V3], phases: &[FootPhase], com: V3) -> f64 {
        let stance: Vec<[f64; 2]> = feet
            .iter()
            .zip(phases)
            .filter(|(_, p)| **p == FootPhase::Stance)
            .map(|(f, _)| [f[0], f[1]])
            .collect();
        support_margin(&stance, [com[0], com[1]])
    }

    /// The state with the body at `body`, the legs placed.
    fn state_at(
        &self,
        t: usize,
        time: f64,
        body: V3,
        feet: &[V3],
        phases: &[FootPhase],
        from: &State,
    ) -> Result<State> {
        let poses = self.place(t, time, body, feet, from)?;
        Ok(State {
            body,
            feet: feet.to_vec(),
            phases: phases.to_vec(),
            com: self.com(body, feet, &poses),
            poses,
        })
    }

    /// The state whose centre of mass is at `target` (horizontally), the body
    /// at height `z`: Newton on the body's x and y with a forward-difference
    /// Jacobian.
    #[allow(clippy::too_many_arguments)]
    fn state_for_com(
        &self,
        t: usize,
        time: f64,
        target: [f64; 2],
        z: f64,
        feet: &[V3],
        phases: &[FootPhase],
        from: &State,
    ) -> Result<State> {
        let at =
            |b: [f64; 2], from: &State| self.state_at(t, time, [b[0], b[1], z], feet, phases, from);
        let mut b = [from.body[0], from.body[1]];
        let mut s = at(b, from)?;
        let err = |s: &State| [s.com[0] - target[0], s.com[1] - target[1]];
        let jac = {
            let sx = at([b[0] + BODY_STEP, b[1]], &s)?;
            let sy = at([b[0], b[1] + BODY_STEP], &s)?;
            [
                [
                    (sx.com[0] - s.com[0]) / BODY_STEP,
                    (sy.com[0] - s.com[0]) / BODY_STEP,
                ],
                [
                    (sx.com[1] - s.com[1]) / BODY_STEP,
                    (sy.com[1] - s.com[1]) / BODY_STEP,
                ],
            ]
        };
        // c moves with the body by about the share of the mass that rides
        // on it; a difference quotient far from that (a leg's inverse
        // kinematics switching branch) is replaced by that share.
        let plausible =
            (0..2).all(|r| (0.1..=1.5).contains(&jac[r][r]) && jac[r][1 - r].abs() < 0.5);
        let jac = if plausible {
            jac
        } else {
            let k = self.riding_share();
            [[k, 0.0], [0.0, k]]
        };
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        for _ in 0..15 {
            let e = err(&s);
            if e[0].hypot(e[1]) < 1e-9 || det.abs() < 1e-12 {
                break;
            }
            let dx = (jac[1][1] * e[0] - jac[0][1] * e[1]) / det;
            let dy = (-jac[1][0] * e[0] + jac[0][0] * e[1]) / det;
            // At most 5 cm per iteration: the legs follow from their last pose.
            let f = (0.05 / dx.hypot(dy)).min(1.0);
            b = [b[0] - f * dx, b[1] - f * dy];
            s = at(b, &s)?;
        }
        Ok(s)
    }

    /// Leg `i`'s pose (read from its foot) in the unit's own convention:
    /// (R₀, θ, the 8 points base to tip).
    fn unit_pose(&self, i: usize, pose: &LegPose, foot: V3) -> (M3, Angles, Vec<V3>) {
        let frames = pose.frames(self.robot, foot);
        let mut points: Vec<V3> = frames.iter().map(|f| f.position).collect();
        match self.leg(i).latch {
            EndName::Tip => (pose.base, pose.angles, points),
            EndName::Base => {
                let (base, angles) =
                    reverse_chain(self.robot, &frames[FRAMES - 2].rotation, &pose.angles);
                points.reverse();
                (base, angles, points)
            }
        }
    }

    /// Leg `i`'s chain read from its latch, for a pose read from its foot
    /// at `foot`: (the latched end's frame rotation, the reversed angles).
    fn latch_rooted(&self, pose: &LegPose, foot: V3) -> LegPose {
        let frames = pose.frames(self.robot, foot);
        let (base, angles) = reverse_chain(self.robot, &frames[FRAMES - 2].rotation, &pose.angles);
        LegPose { base, angles }
    }

    /// The sub-steps that carry swinging leg `i` from its pose in `prev`
    /// to its pose in `next` when that is more than [`BRIDGE_STEP`] rad
    /// (its inverse kinematics changed configuration, or the foot's path
    /// passed close to a singular one): the leg moves in joint space read
    /// from its latch, which stays on the face of `prev`'s body, while the
    /// body and the other legs wait. Each intermediate foot must keep the
    /// phase's height (at least the clearance in `swing`, the floor in
    /// `lift` and `land`), every link stays above the floor and the centre
    /// of mass in the support polygon; `None` when one does not (or the
    /// unit cannot be read from its latch, [`symmetric_unit`]): the jump is
    /// then left as it is, and shows as a joint step in `check::gait`.
    fn bridge(&self, prev: &State, next: &State, i: usize) -> Option<Vec<State>> {
        // The phase in between: the swing's own, or lift (land) when the
        // foot leaves (reaches) the floor.
        let phase = match (prev.phases[i], next.phases[i]) {
            (FootPhase::Stance, FootPhase::Lift) => FootPhase::Lift,
            (FootPhase::Land, FootPhase::Stance) => FootPhase::Land,
            (a, b) if a == b && a != FootPhase::Stance => a,
            _ => return None,
        };
        if !symmetric_unit(self.robot) {
            return None;
        }
        let a = self.latch_rooted(&prev.poses[i], prev.feet[i]);
        let mut b = self.latch_rooted(&next.poses[i], next.feet[i]);
        b.angles = unwrapped(&b.angles, &a.angles);
        let parts = (pose_distance(&a, &b) / BRIDGE_STEP).ceil() as usize;
        if parts < 2 {
            return None;
        }
        let anchor = self.task(i, prev.body, prev.feet[i]).anchor;
        let h = self.settings.clearance;
        (1..parts)
            .map(|k| {
                let latch = blend(&a, &b, k as f64 / parts as f64);
                let base = Pose {
                    position: anchor,
                    rotation: latch.base,
                };
                let frames = forward_kinematics(self.robot, &base, &latch.angles);
                let (rotation, angles) =
                    reverse_chain(self.robot, &frames[FRAMES - 2].rotation, &latch.angles);
                let mut foot = frames[FRAMES - 1].position;
                let mut pose = LegPose {
                    base: rotation,
                    angles: unwrapped(&angles, &prev.poses[i].angles),
                };
                let floor = self.floor(foot);
                let least = if phase == FootPhase::Swing {
                    floor + h
                } else {
                    floor
                };
                if foot[2] < least {
                    // The blend sags below the phase's height: the foot is
                    // lifted back to it (the nearest pose that has it there).
                    foot[2] = least + BRIDGE_LIFT;
                    pose =
                        solve_leg(self.robot, &self.task(i, prev.body, foot), &pose, &pose).ok()?;
                }
                let low = pose
                    .frames(self.robot, foot)
                    .iter()
                    .any(|f| f.position[2] < self.floor(f.position));
                if low {
                    return None;
                }
                let mut s = prev.clone();
                s.feet[i] = foot;
                s.poses[i] = pose;
                s.phases[i] = phase;
                s.com = self.com(s.body, &s.feet, &s.poses);
                (self.margin(&s.feet, &s.phases, s.com) >= 0.0).then_some(s)
            })
            .collect()
    }

    fn sample(&self, time: f64, knot: Option<usize>, kind: SubStepKind, s: &State) -> SubStep {
        let swing_unit = s
            .phases
            .iter()
            .position(|p| *p != FootPhase::Stance)
            .map(|i| self.leg(i).unit);
        let legs = (0..s.feet.len())
            .map(|i| {
                let (base_rotation, angles, points) = self.unit_pose(i, &s.poses[i], s.feet[i]);
                LegSample {
                    unit: self.leg(i).unit,
                    phase: s.phases[i],
                    foot: s.feet[i],
                    base_rotation,
                    angles,
                    points,
                }
            })
            .collect();
        SubStep {
            time,
            knot,
            kind,
            swing_unit,
            body: s.body,
            com: s.com,
            margin: self.margin(&s.feet, &s.phases, s.com),
            legs,
        }
    }

    /// The plan's own state at knot `t`.
    fn knot_state(&self, t: usize) -> State {
        let n = self.segment.legs.len();
        let feet: Vec<V3> = (0..n).map(|i| self.knot_foot(t, i)).collect();
        let phases: Vec<FootPhase> = (0..n)
            .map(|i| {
                if self.grounded(t, i) {
                    FootPhase::Stance
                } else {
                    FootPhase::Swing
                }
            })
            .collect();
        let poses: Vec<LegPose> = (0..n).map(|i| self.knot_pose(t, i)).collect();
        let body = self.knot_body(t);
        State {
            com: self.com(body, &feet, &poses),
            body,
            feet,
            phases,
            poses,
        }
    }

    /// How much reach leg `i` has left with the body at `body` and its
    /// foot at `foot`, m ([`wrist_distance`]: the span of links 0…5 less
    /// the distance it must bridge).
    fn reach_slack(&self, i: usize, body: V3, foot: V3) -> f64 {
        let (distance, reach) = wrist_distance(self.robot, &self.task(i, body, foot));
        reach - distance
    }

    /// Where c should be while leg `swing` is up, on its way to `target`.
    ///
    /// The body keeps every leg [`REACH_SLACK`] inside its reach (the
    /// stance legs at their feet, the swing leg at both ends of its swing):
    /// a convex set of body positions, so the straight shifts between them
    /// stay in reach too. Within it, c goes to the nominal point (c moved
    /// with the body's straight path to the swing's middle) when that has
    /// the design margin (or 0.8 of the triangle centre's margin, when that
    /// is smaller); else to the reachable point nearest the nominal one
    /// that has it; else to the reachable point of largest margin. c is
    /// modelled as moving with the body by the riding share; the Newton
    /// solve of each sub-step then puts the true c there.
    fn com_target(
        &self,
        s: &State,
        swing: usize,
        target: V3,
        nominal_body: V3,
    ) -> Result<[f64; 2]> {
        let stance: Vec<[f64; 2]> = (0..s.feet.len())
            .filter(|&i| i != swing)
            .map(|i| [s.feet[i][0], s.feet[i][1]])
            .collect();
        let want = self
            .settings
            .margin
            .min(0.8 * support_margin(&stance, incentre(&stance)));
        // c moves with the body by the riding share k; while the swing leg
        // moves its foot by Δf, its mass m_leg moves c by about
        // m_leg·Δf/(2m), which the body makes up by moving −m_leg·Δf/(2mk).
        let k = self.riding_share();
        let leg_share = self.leg_mass() / (self.box_mass + 4.0 * self.leg_mass());
        let drift = [0, 1].map(|d| -0.5 * leg_share * (target[d] - s.feet[swing][d]) / k);
        let com = |b: [f64; 2]| [0, 1].map(|d| s.com[d] + k * (b[d] - s.body[d]));
        let slack = |b: [f64; 2]| {
            let end = [b[0] + drift[0], b[1] + drift[1], nominal_body[2]];
            let body = [b[0], b[1], nominal_body[2]];
            (0..s.feet.len())
                .map(|i| {
                    self.reach_slack(i, body, s.feet[i])
                        .min(self.reach_slack(i, end, s.feet[i]))
                })
                .fold(self.reach_slack(swing, end, target), f64::min)
        };
        let margin = |b: [f64; 2]| support_margin(&stance, com(b));
        let nominal = [nominal_body[0], nominal_body[1]];
        if margin(nominal) >= want && slack(nominal) >= REACH_SLACK {
            return Ok(com(nominal));
        }
        // A grid search over the body's horizontal position around the
        // nominal one, reachable points only: the nearest with the wanted
        // margin, and the one of largest margin.
        let n = (TARGET_SEARCH / TARGET_GRID).round() as i32;
        let mut nearest: Option<(f64, [f64; 2])> = None;
        let mut steadiest: Option<(f64, [f64; 2])> = None;
        for i in -n..=n {
            for j in -n..=n {
                let b = [
                    nominal[0] + f64::from(i) * TARGET_GRID,
                    nominal[1] + f64::from(j) * TARGET_GRID,
                ];
                if slack(b) < REACH_SLACK {
                    continue;
                }
                let m = margin(b);
                let d = (b[0] - nominal[0]).hypot(b[1] - nominal[1]);
                if m >= want && nearest.is_none_or(|(best, _)| d < best) {
                    nearest = Some((d, b));
                }
                if steadiest.is_none_or(|(best, _)| m > best) {
                    steadiest = Some((m, b));
                }
            }
        }
        match (nearest, steadiest) {
            (Some((_, b)), _) => Ok(com(b)),
            (None, Some((m, b))) if m > 0.0 => Ok(com(b)),
            (_, best) => Err(Error::Plan(format!(
                "gait refinement: while leg unit {} swings from ({:.3}, {:.3}) to ({:.3}, {:.3}), \
                 no body position within {TARGET_SEARCH} m of ({:.3}, {:.3}) keeps every leg \
                 {REACH_SLACK} m inside its reach with the centre of mass over the other three \
                 feet{}",
                self.leg(swing).unit,
                s.feet[swing][0],
                s.feet[swing][1],
                target[0],
                target[1],
                nominal[0],
                nominal[1],
                best.map_or(String::from(" (none is in reach)"), |(m, _)| format!(
                    " (best margin {m:.3} m)"
                ))
            ))),
        }
    }

    /// The foot path of a swing from `a` to `b` at parameter s ∈ (0, 1]:
    /// vertical lift to the clearance height (s ≤ 0.2, unless it starts in
    /// the air), travel (smoothstep in x, y), vertical landing (s ≥ 0.8,
    /// unless it ends in the air); with its phase.
    fn foot_path(&self, a: V3, b: V3, s: f64, air_start: bool, air_end: bool) -> (V3, FootPhase) {
        let h = self.settings.clearance + SWING_ROOM;
        let (s1, s2) = (
            if air_start { 0.0 } else { 0.2 },
            if air_end { 1.0 } else { 0.8 },
        );
        let top_a = [a[0], a[1], a[2].max(self.floor(a) + h)];
        let top_b = [b[0], b[1], b[2].max(self.floor(b) + h)];
        let top_b = if air_end { b } else { top_b };
        let p = if s < s1 {
            lerp(a, top_a, s / s1)
        } else if s <= s2 {
            let u = if s2 > s1 { (s - s1) / (s2 - s1) } else { 1.0 };
            let mut p = lerp(top_a, top_b, smoothstep(u));
            // Never lower than the clearance over the floor below the path.
            if !(air_end && u >= 1.0) {
                p[2] = p[2].max(self.floor(p) + h);
            }
            p
        } else {
            lerp(top_b, b, (s - s2) / (1.0 - s2))
        };
        let phase = if s >= 1.0 && !air_end {
            FootPhase::Stance
        } else if p[2] >= self.floor(p) + self.settings.clearance - 1e-9 {
            FootPhase::Swing
        } else if s < 0.5 {
            FootPhase::Lift
        } else {
            FootPhase::Land
        };
        (if s >= 1.0 { b } else { p }, phase)
    }
}

/// The incentre of a triangle (the point of largest margin); the mean of
/// the points otherwise.
fn incentre(p: &[[f64; 2]]) -> [f64; 2] {
    let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    let w: Vec<f64> = if p.len() == 3 {
        vec![d(p[1], p[2]), d(p[0], p[2]), d(p[0], p[1])]
    } else {
        vec![1.0; p.len()]
    };
    let total: f64 = w.iter().sum();
    if total <= 0.0 {
        return p.first().copied().unwrap_or([0.0, 0.0]);
    }
    [0, 1].map(|k| p.iter().zip(&w).map(|(q, wi)| q[k] * wi).sum::<f64>() / total)
}

/// One candidate walk of a segment: crawl order (leg indices, cyclic, each
/// cycle from `order[0]`) and cycles per step.
struct Walk<'a, 'b> {
    ctx: &'a Ctx<'b>,
    order: Vec<usize>,
    /// Position in `order` of the next leg to swing.
    next: usize,
    /// Swings so far.
    swings: usize,
    out: Vec<SubStep>,
    cycles: Vec<usize>,
}

impl Walk<'_, '_> {
    /// One swing of leg `i` to `target` (shift, then the swing), the body
    /// nominally at `nominal` in its middle; `(t, t_a, h, k)` place the
    /// sub-steps in step t: time t_a + k·h, k counting up.
    #[allow(clippy::too_many_arguments)]
    fn swing(
        &mut self,
        s: &mut State,
        i: usize,
        target: V3,
        air_end: bool,
        t: usize,
        clock: &mut Clock,
    ) -> Result<()> {
        let ctx = self.ctx;
        let st = ctx.settings;
        let air_start = s.phases[i] != FootPhase::Stance;
        let mid_time = clock.at(clock.k + st.shift_substeps + st.swing_substeps / 2);
        let nominal = lerp(
            ctx.knot_body(t),
            ctx.knot_body(t + 1),
            clock.fraction(mid_time),
        );
        let goal = ctx.com_target(s, i, target, nominal)?;
        let start_com = [s.com[0], s.com[1]];
        for n in 1..=st.shift_substeps {
            let u = smoothstep(n as f64 / st.shift_substeps as f64);
            let c = [
                start_com[0] + u * (goal[0] - start_com[0]),
                start_com[1] + u * (goal[1] - start_com[1]),
            ];
            let time = clock.tick();
            let z = clock.body_z(time);
            let phases = s.phases.clone();
            *s = ctx.state_for_com(t, time, c, z, &s.feet.clone(), &phases, s)?;
            self.out.push(ctx.sample(time, None, SubStepKind::Shift, s));
        }
        let a = s.feet[i];
        for n in 1..=st.swing_substeps {
            let u = n as f64 / st.swing_substeps as f64;
            let (foot, phase) = ctx.foot_path(a, target, u, air_start, air_end);
            let mut feet = s.feet.clone();
            let mut phases = s.phases.clone();
            feet[i] = foot;
            phases[i] = phase;
            let time = clock.tick();
            let z = clock.body_z(time);
            let prev = s.clone();
            *s = ctx.state_for_com(t, time, goal, z, &feet, &phases, s)?;
            if let (Some(bridge), Some(last)) = (ctx.bridge(&prev, s, i), self.out.last()) {
                let (t0, parts) = (last.time, bridge.len() + 1);
                for (k, b) in bridge.iter().enumerate() {
                    let at = t0 + (time - t0) * (k + 1) as f64 / parts as f64;
                    self.out.push(ctx.sample(at, None, SubStepKind::Swing, b));
                }
            }
            self.out.push(ctx.sample(time, None, SubStepKind::Swing, s));
        }
        Ok(())
    }

    /// Steps t → t+1 of the segment: the swings continue the crawl order
    /// from `self.next`; each leg swings `cycles` times (the stride), except
    /// that when a leg is in the air at knot t+1 the sequence ends with it,
    /// and the legs after it in the order swing once less.
    fn step(&mut self, s: &mut State, t: usize, factor: usize) -> Result<()> {
        let ctx = self.ctx;
        let st = ctx.settings;
        let n_legs = ctx.segment.legs.len();
        let air_end: Vec<usize> = (0..n_legs).filter(|&i| !ctx.grounded(t + 1, i)).collect();
        if air_end.len() > 1 {
            return Err(Error::Plan(format!(
                "gait refinement: {} legs are in the air at knot {}; a crawl lifts one at a time",
                air_end.len(),
                t + 1
            )));
        }
        let moved = (0..n_legs).any(|i| {
            dist(s.feet[i], ctx.knot_foot(t + 1, i)) > MOVED || s.phases[i] != FootPhase::Stance
        }) || !air_end.is_empty();
        let from: Vec<V3> = (0..n_legs).map(|i| ctx.ground(s.feet[i])).collect();
        let to: Vec<V3> = (0..n_legs)
            .map(|i| ctx.ground(ctx.knot_foot(t + 1, i)))
            .collect();
        let travel = (0..n_legs)
            .map(|i| (to[i][0] - from[i][0]).hypot(to[i][1] - from[i][1]))
            .fold(0.0, f64::max);
        let mut cycles = if moved {
            ((travel / st.stride).ceil() as usize).max(1) * factor
        } else {
            0
        };
        let mut sequence: Vec<usize> = Vec::new();
        if let Some(&a) = air_end.first() {
            let d = (self.order.iter().position(|&x| x == a).unwrap_or(0) + n_legs - self.next)
                % n_legs;
            if d + 1 < n_legs {
                cycles = cycles.max(2);
            }
            let len = (cycles - 1) * n_legs + d + 1;
            sequence.extend((0..len).map(|k| self.order[(self.next + k) % n_legs]));
        } else {
            sequence.extend((0..cycles * n_legs).map(|k| self.order[(self.next + k) % n_legs]));
        }
        self.next = (self.next + sequence.len()) % n_legs;
        let swings: Vec<usize> = (0..n_legs)
            .map(|i| sequence.iter().filter(|&&x| x == i).count())
            .collect();
        // Legs still in the air at knot t finish their swing first.
        let landing: Vec<usize> = (0..n_legs)
            .filter(|&i| s.phases[i] != FootPhase::Stance)
            .collect();
        let per_swing = st.shift_substeps + st.swing_substeps;
        let intervals = (sequence.len() + landing.len()) * per_swing + st.settle_substeps;
        let (ta, tb) = (ctx.plan.steps[t].time, ctx.plan.steps[t + 1].time);
        let mut clock = Clock {
            ta,
            tb,
            h: (tb - ta) / intervals as f64,
            k: 0,
            za: ctx.knot_body(t)[2],
            zb: ctx.knot_body(t + 1)[2],
        };
        // A foothold before a leg's last swing of the step is its neutral
        // one: `settings.spread` out from its face centre, with the body
        // on its straight path at the end of the swing (k-th of the step).
        let count = sequence.len().max(1) as f64;
        let foothold = |i: usize, j: usize, k: usize| {
            if j >= swings[i] {
                return ctx.knot_foot(t + 1, i);
            }
            let body = lerp(
                ctx.knot_body(t),
                ctx.knot_body(t + 1),
                (k + 1) as f64 / count,
            );
            let face = ctx.leg(i).face;
            let p = add(
                add(body, face_offset(ctx.size, face)),
                scale(FACE_NORMALS[face], st.spread),
            );
            ctx.ground(p)
        };
        for &i in &landing {
            let target = foothold(i, 1, 0);
            self.swing(s, i, target, false, t, &mut clock)?;
        }
        let mut done = vec![0; n_legs];
        for (k, &i) in sequence.iter().enumerate() {
            done[i] += 1;
            let last = k + 1 == sequence.len() && air_end.contains(&i);
            self.swing(s, i, foothold(i, done[i], k), last, t, &mut clock)?;
        }
        // Settle: c moves on a straight line to the next knot's (both lie
        // over the same support polygon, which is convex), then the knot.
        let c0 = [s.com[0], s.com[1]];
        let knot = ctx.knot_state(t + 1);
        for n in 1..=st.settle_substeps {
            let time = clock.tick();
            if n == st.settle_substeps {
                // The knot's body, feet and contacts; the legs placed from
                // their last poses (the plan's configuration of the legs is
                // one of many for the same task, and snapping to it would
                // jump).
                *s = ctx.state_at(t, tb, knot.body, &knot.feet, &knot.phases, s)?;
                self.out
                    .push(ctx.sample(tb, Some(t + 1), SubStepKind::Knot, s));
            } else {
                let u = smoothstep(n as f64 / st.settle_substeps as f64);
                let c = [
                    c0[0] + u * (knot.com[0] - c0[0]),
                    c0[1] + u * (knot.com[1] - c0[1]),
                ];
                let (feet, phases) = (s.feet.clone(), s.phases.clone());
                *s = ctx.state_for_com(t, time, c, clock.body_z(time), &feet, &phases, s)?;
                self.out
                    .push(ctx.sample(time, None, SubStepKind::Settle, s));
            }
        }
        self.cycles.push(cycles);
        self.swings += sequence.len();
        Ok(())
    }
}

/// The time of sub-steps within one coarse step: t_a + k·h.
struct Clock {
    ta: f64,
    tb: f64,
    h: f64,
    k: usize,
    za: f64,
    zb: f64,
}

impl Clock {
    fn at(&self, k: usize) -> f64 {
        (self.ta + k as f64 * self.h).min(self.tb)
    }
    fn tick(&mut self) -> f64 {
        self.k += 1;
        self.at(self.k)
    }
    fn fraction(&self, time: f64) -> f64 {
        ((time - self.ta) / (self.tb - self.ta)).clamp(0.0, 1.0)
    }
    /// The body height at `time`: linear between the knots.
    fn body_z(&self, time: f64) -> f64 {
        self.za + self.fraction(time) * (self.zb - self.za)
    }
}

/// Walks a segment with one crawl order (leg indices) and cycle factor.
fn walk(ctx: &Ctx, order: &[usize], factor: usize) -> Result<GaitSegment> {
    let seg = ctx.segment;
    let mut w = Walk {
        ctx,
        order: order.to_vec(),
        next: 0,
        swings: 0,
        out: Vec::new(),
        cycles: Vec::new(),
    };
    let mut s = ctx.knot_state(seg.first_knot);
    tracing::trace!(
        "gait: knot {} feet {:?} body {:?}",
        seg.first_knot,
        s.feet,
        s.body
    );
    w.out.push(ctx.sample(
        ctx.plan.steps[seg.first_knot].time,
        Some(seg.first_knot),
        SubStepKind::Knot,
        &s,
    ));
    for t in seg.first_knot..seg.last_knot {
        w.step(&mut s, t, factor).map_err(|e| {
            let units: Vec<usize> = order.iter().map(|&i| seg.legs[i].unit).collect();
            Error::Plan(format!(
                "{e} (crawl order {units:?}, {} cycle(s) per stride)",
                factor
            ))
        })?;
    }
    if let Some(bad) = w.out.iter().find(|x| x.margin < 0.0) {
        return Err(Error::Plan(format!(
            "gait refinement: the centre of mass leaves the support polygon at t = {:.3} s \
             (margin {:.4} m{})",
            bad.time,
            bad.margin,
            bad.swing_unit
                .map_or(String::new(), |u| format!(", unit {u} swinging"))
        )));
    }
    Ok(GaitSegment {
        box_index: seg.box_index,
        first_knot: seg.first_knot,
        last_knot: seg.last_knot,
        legs: seg.legs.clone(),
        order: order.iter().map(|&i| seg.legs[i].unit).collect(),
        cycles: w.cycles,
        swings: w.swings,
        substeps: w.out,
    })
}

/// The crawl orders to try (leg indices, the first swing by the first): the
/// given one, else the scenario's gait rule over these legs, else all six
/// cyclic orders; each with every leg first.
fn candidate_orders(ctx: &Ctx) -> Result<Vec<Vec<usize>>> {
    let seg = ctx.segment;
    let index_of = |unit: usize| seg.legs.iter().position(|g| g.unit == unit);
    let units: Vec<usize> = seg.legs.iter().map(|g| g.unit).collect();
    let as_legs = |order: &[usize]| -> Option<Vec<usize>> {
        let mut sorted = order.to_vec();
        sorted.sort_unstable();
        let mut all = units.clone();
        all.sort_unstable();
        (sorted == all).then(|| order.iter().filter_map(|&u| index_of(u)).collect())
    };
    let orders: Vec<Vec<usize>> = if let Some(o) = &ctx.settings.order {
        vec![as_legs(o).ok_or_else(|| {
            Error::invalid(
                "gait settings",
                "order",
                format!("{o:?}"),
                format!(
                    "the four leg units {units:?} of the segment at knots {}–{}, each once",
                    seg.first_knot, seg.last_knot
                ),
            )
        })?]
    } else if let Some(o) = ctx
        .plan
        .scenario
        .require
        .iter()
        .filter_map(|r| r.gait.as_deref())
        .find_map(as_legs)
    {
        vec![o]
    } else {
        let mut all = Vec::new();
        for a in 1..4 {
            for b in 1..4 {
                for c in 1..4 {
                    if a != b && b != c && a != c {
                        all.push(vec![0, a, b, c]);
                    }
                }
            }
        }
        all
    };
    // Every leg may start: the four rotations of each order.
    let orders = orders
        .iter()
        .flat_map(|o| {
            (0..4).map(move |r| {
                let mut o = o.clone();
                o.rotate_left(r);
                o
            })
        })
        .collect::<Vec<_>>();
    Ok(orders)
}

/// The motions with every leg of the segment read from its foot: a leg
/// latched by its base gets its chain reversed ([`reverse_chain`]; the
/// unit must be [`symmetric_unit`]), so that frame 0 is the foot.
fn foot_first(robot: &Robot, motions: &[UnitMotion], segment: &Segment) -> Result<Vec<UnitMotion>> {
    let mut out = motions.to_vec();
    for leg in segment.legs.iter().filter(|l| l.latch == EndName::Base) {
        if !symmetric_unit(robot) {
            return Err(Error::Plan(format!(
                "gait refinement: unit {} stands on box face {} by its base end, which needs a \
                 unit that reads the same from both ends (mirrored link lengths and joint \
                 kinds); this robot's are {:?} and {:?}",
                leg.unit, leg.face, robot.link_lengths, robot.joint_axes
            )));
        }
        let m = &mut out[leg.unit];
        for (base, angles) in m.base.iter_mut().zip(m.angles.iter_mut()) {
            let frames = forward_kinematics(robot, base, angles);
            let (rotation, reversed) = reverse_chain(robot, &frames[FRAMES - 2].rotation, angles);
            *base = Pose {
                position: frames[FRAMES - 1].position,
                rotation,
            };
            *angles = reversed;
        }
    }
    Ok(out)
}

/// Refines one segment: the first candidate order that walks with the
/// cycles the stride asks for, else with twice as many.
pub(super) fn refine_segment(
    plan: &Plan,
    motions: &[UnitMotion],
    segment: &Segment,
    settings: &GaitSettings,
) -> Result<GaitSegment> {
    let b = &plan.scenario.boxes[segment.box_index];
    let motions = &foot_first(&plan.scenario.robot, motions, segment)?;
    let ctx = Ctx {
        plan,
        robot: &plan.scenario.robot,
        world: World::new(&plan.scenario),
        motions,
        settings,
        segment,
        size: b.size,
        box_mass: b.mass,
    };
    debug_assert!(motions
        .iter()
        .all(|m| m.angles.iter().all(|a| a.len() == JOINTS)));
    let orders = candidate_orders(&ctx)?;
    // The first candidate, in order, that walks (rayon stops the others).
    let failure = std::sync::Mutex::new(None);
    for factor in 1..=2 {
        let found = orders.par_iter().find_map_first(|o| {
            walk(&ctx, o, factor)
                .map_err(|e| {
                    tracing::debug!("gait: {e}");
                    if let Ok(mut f) = failure.lock() {
                        f.get_or_insert(e);
                    }
                })
                .ok()
        });
        if let Some(g) = found {
            return Ok(g);
        }
    }
    let failure = failure.into_inner().ok().flatten();
    Err(failure.unwrap_or_else(|| Error::Plan("gait refinement: no crawl order to try".into())))
}
