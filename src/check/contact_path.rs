//! `contact_path`: a latched end follows its box between the knots.
//!
//! A unit whose end is latched to the same box face at knots t and t+1
//! holds the face for the whole step, while the box's centre follows its
//! constant-acceleration path (the `path` family's). The joint frames are
//! known at the knots and at the step's sub-knot (its middle), so the
//! family verifies the sub-knot as it verifies a knot, and samples the
//! interpolation `limms export --rate` runs (cubic Hermite joint angles and
//! base pose through the knots and sub-knots, forward kinematics) in
//! between, measuring how far the latched end strays from the face centre.
//!
//! The sub-knot's equations hold to the check's tolerance (1e-6, as at a
//! knot) and count towards `passed`. The sampled stray, an interpolation
//! between exact poses rather than an equation, is reported in the
//! executability section as `contact_stray` against [`STRAY_TOLERANCE`]
//! (m), not counted: the planner places the sub-knot but does not
//! constrain the joint motion between the poses, as it does not constrain
//! joint speeds (README, "Box physics").

use super::geometry::{floor_gap, latch_errors, latch_target, unit_kinematics};
use super::physics::path_point;
use super::v3::{add, dist, g, gv};
use super::{Acc, Ctx};
use crate::formulation::{EndName, Target, UnitMode};
use crate::model::{face_offset, End, FACE_NAMES};
use crate::motion::trajectory::PlanCurves;
use crate::output::plan::{held_connections, FamilyCheck, Frame, UnitState};

/// Largest stray (m) of a latched end from its box face between knots that
/// `contact_stray` accepts: 3 mm. A latch is a mechanical coupling; its
/// alignment features centre a mating face that is off by a few
/// millimetres, and beyond that the link must deflect or the latch
/// disengage.
pub const STRAY_TOLERANCE: f64 = 3e-3;

/// Samples per step at which the stray is measured (both knots included).
pub const STRAY_SAMPLES: usize = 16;

/// An end latched to the same box face at knots t and t+1.
struct LatchedEnd {
    t: usize,
    unit: usize,
    end: End,
    box_index: usize,
    face: usize,
}

/// Every end of the plan latched to the same box face at both knots of a
/// step (indices in range; the rest is the `structure` family's).
fn latched_ends(ctx: &Ctx) -> Vec<LatchedEnd> {
    let mut out = Vec::new();
    for t in 0..ctx.steps().len().saturating_sub(1) {
        for l in 0..ctx.steps()[t].units.len() {
            let (Some(now), Some(next)) = (ctx.unit(t, l), ctx.unit(t + 1, l)) else {
                continue;
            };
            for c in held_connections(now, next) {
                if let Target::BoxAnchor {
                    box_index, face, ..
                } = c.to
                {
                    if box_index < ctx.box_count() && Ctx::face_ok(face) {
                        out.push(LatchedEnd {
                            t,
                            unit: l,
                            end: End::from(c.end),
                            box_index,
                            face,
                        });
                    }
                }
            }
        }
    }
    out
}

/// The centre of box `b` at fraction `u` of step t → t+1 (its `path`).
fn centre_at(ctx: &Ctx, t: usize, b: usize, u: f64) -> Option<[f64; 3]> {
    if b >= ctx.box_count() || t + 1 >= ctx.steps().len() {
        return None;
    }
    ctx.box_state(t, b).map(|now| path_point(ctx, t, b, now, u))
}

/// The ends of `now` standing on the ground at both knots (a free unit's
/// base counts as standing).
fn standing_both(now: &UnitState, next: &UnitState) -> Vec<End> {
    let standing = |u: &UnitState, e: EndName| {
        u.ground_contact.contains(&e) || (e == EndName::Base && u.mode == UnitMode::Free)
    };
    [EndName::Base, EndName::Tip]
        .into_iter()
        .filter(|&e| standing(now, e) && standing(next, e))
        .map(End::from)
        .collect()
}

/// `contact_path`: the sub-knots checked like knots: each placed unit's frames (kinematics),
/// its connections that hold over the step at the box's mid-step position
/// (latching: a chained unit's end must be placed by the same sub-knot), and
/// its ends standing at both knots on a floor.
pub(crate) fn sub_knots(ctx: &Ctx, acc: &mut Acc) {
    for t in 0..ctx.steps().len().saturating_sub(1) {
        let Some(sub) = &ctx.steps()[t].sub_knot else {
            continue;
        };
        let centre = |b: usize| centre_at(ctx, t, b, 0.5);
        let frames = |m: usize| sub.frames(m).filter(|f| f.len() == crate::model::FRAMES);
        for su in &sub.units {
            let l = su.unit;
            let (Some(fr), Some(now), Some(next)) = (frames(l), ctx.unit(t, l), ctx.unit(t + 1, l))
            else {
                continue; // reported by `structure`
            };
            let at = |what: String| format!("sub-knot of step {t}→{}, unit {l}, {what}", t + 1);
            unit_kinematics(ctx, fr, acc, &at);
            for c in held_connections(now, next) {
                let end = End::from(c.end);
                let at = |what: String| at(format!("{} end: {what}", end.name()));
                match latch_target(ctx, &c.to, &centre, &frames) {
                    Some(target) => latch_errors(fr, end, target, acc, &at),
                    None => acc.add(f64::INFINITY, || {
                        at(format!(
                            "latched to {:?} over the step, which the sub-knot does not place",
                            c.to
                        ))
                    }),
                }
            }
            for e in standing_both(now, next) {
                let p = fr[e.frame()].position;
                let gap = floor_gap(ctx, &[p], p[2]).map_or(f64::INFINITY, |(v, _)| v);
                acc.add(gap, || {
                    at(format!(
                        "{} end stands on the ground at both knots but is {} m off every floor at {}",
                        e.name(),
                        g(gap),
                        gv(p)
                    ))
                });
            }
        }
    }
}

/// The largest stray (m) of a latched end from its box face, sampled at
/// [`STRAY_SAMPLES`] + 1 points per step of the interpolation the export
/// runs, and where it is; `(0, "none")` when no end stays latched to a box
/// over a step, `None` when the frames cannot be interpolated.
fn largest(ctx: &Ctx) -> Option<(f64, String)> {
    let ends = latched_ends(ctx);
    if ends.is_empty() {
        return Some((0.0, "none".into()));
    }
    let robot = &ctx.s.robot;
    let traj = PlanCurves::new(ctx.plan).ok()?;
    let mut best = (0.0, "none".to_string());
    for e in &ends {
        let (ta, tb) = (ctx.steps()[e.t].time, ctx.steps()[e.t + 1].time);
        let spec = &ctx.s.boxes[e.box_index];
        let with = ctx.steps()[e.t]
            .sub_knot
            .as_ref()
            .is_some_and(|k| k.frames(e.unit).is_some());
        for k in 0..=STRAY_SAMPLES {
            let u = k as f64 / STRAY_SAMPLES as f64;
            let frames: Vec<Frame> = traj.frames_at(robot, e.unit, ta + u * (tb - ta))?;
            let Some(centre) = centre_at(ctx, e.t, e.box_index, u) else {
                continue;
            };
            let face = add(centre, face_offset(spec.size, e.face));
            let p = frames[e.end.frame()].position;
            let stray = dist(p, face);
            let stray = if stray.is_nan() { f64::INFINITY } else { stray };
            if stray > best.0 {
                best = (
                    stray,
                    format!(
                        "step {}→{}, unit {}, {} end on box {} face {}: {} m from the face at {:.0} % of the step ({} at {}, the face centre at {}; {})",
                        e.t,
                        e.t + 1,
                        e.unit,
                        e.end.name(),
                        e.box_index,
                        FACE_NAMES[e.face],
                        g(stray),
                        100.0 * u,
                        e.end.name(),
                        gv(p),
                        gv(face),
                        if with {
                            "through the step's sub-knot"
                        } else {
                            "no sub-knot: the knots interpolated"
                        }
                    ),
                );
            }
        }
    }
    Some(best)
}

/// The largest stray (m) of an end latched to a box face over a step from
/// that face, along the interpolation `limms export --rate` runs (through
/// the sub-knots where the plan has them, else between the knots alone),
/// and where it is: `(0, "none")` when no end stays latched to a box over a
/// step, `None` when the plan's frames cannot be interpolated.
pub fn largest_stray(plan: &crate::output::plan::Plan) -> Option<(f64, String)> {
    let ctx = Ctx::new(plan);
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| largest(&ctx)))
        .ok()
        .flatten()
}

/// The `contact_stray` family of the executability section: the largest
/// stray ([`largest_stray`]) against [`STRAY_TOLERANCE`]. Its violation is
/// the stray's excess over that tolerance (as joint speeds report theirs
/// over the limit); `worst` names the largest stray even when it is within.
pub(crate) fn contact_stray(plan: &crate::output::plan::Plan, tolerance: f64) -> FamilyCheck {
    let (stray, at) = largest_stray(plan).unwrap_or_else(|| {
        (
            f64::INFINITY,
            "the frames cannot be interpolated (see `structure`)".into(),
        )
    });
    let excess = (stray - STRAY_TOLERANCE).max(0.0);
    let worst = if excess > 0.0 {
        format!(
            "stray {} m > tolerance {} m: {at}",
            g(stray),
            g(STRAY_TOLERANCE)
        )
    } else if stray > 0.0 {
        format!(
            "largest stray {} m (tolerance {} m): {at}",
            g(stray),
            g(STRAY_TOLERANCE)
        )
    } else {
        "none".into()
    };
    FamilyCheck {
        family: "contact_stray".into(),
        max_violation: excess,
        worst,
        passed: excess <= tolerance,
    }
}
