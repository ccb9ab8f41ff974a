//! Geometric families: `initial`, `kinematics`, `latching`, `regions`,
//! `collision`, `speed`, `goal`.

use super::separation::overlap_depth;
use super::v3::{
    add, col, det, dist, finite, g, gv, max_abs_diff, neg, norm, orthonormality_error, scale, sub,
    unit, V3,
};
use super::{box_mode_name, mode_name, Acc, Ctx};
use crate::formulation::{BoxMode, EndName, Target, UnitMode};
use crate::model::{
    corner_offsets, face_offset, End, Polytope, FACE_NAMES, FACE_NORMALS, FRAMES, LINKS,
};
use crate::output::plan::Frame;
use crate::scenario::{GoalMode, JointAxis};

/// Violation of `p` in `poly`, clipped at 0.
fn outside(poly: &Polytope, p: V3) -> f64 {
    poly.violation(p).max(0.0)
}

/// Corners of a box of size `size` centred at `c`.
fn corners(size: [f64; 3], c: V3) -> [V3; 8] {
    let mut out = [[0.0; 3]; 8];
    for (o, k) in out.iter_mut().zip(corner_offsets(size)) {
        *o = add(c, k);
    }
    out
}

/// How far (m) a box of `size` centred at `centre` is from lying wholly in
/// one region: the smallest, over the usable regions, of its worst corner's
/// distance outside (infinite when no region is usable).
pub(crate) fn box_outside_every_region(ctx: &Ctx, size: [f64; 3], centre: V3) -> f64 {
    let cs = corners(size, centre);
    ctx.regions
        .iter()
        .flatten()
        .map(|poly| cs.iter().map(|c| outside(poly, *c)).fold(0.0, f64::max))
        .fold(f64::INFINITY, f64::min)
}

/// Outward direction of an end: base −x of frame 0, tip +x of frame 6.
pub(crate) fn outward(frames: &[Frame], end: End) -> V3 {
    match end {
        End::Base => neg(col(&frames[0].rotation, 0)),
        End::Tip => col(&frames[FRAMES - 2].rotation, 0),
    }
}

pub(crate) fn end_position(frames: &[Frame], end: End) -> V3 {
    frames[end.frame()].position
}

pub(crate) fn initial(ctx: &Ctx, acc: &mut Acc) {
    let Some(step) = ctx.steps().first() else {
        return;
    };
    for (b, (bs, spec)) in step.boxes.iter().zip(&ctx.s.boxes).enumerate() {
        acc.add(dist(bs.position, spec.start), || {
            format!(
                "knot 0, box {b}: position {} vs start {}",
                gv(bs.position),
                gv(spec.start)
            )
        });
        acc.add(norm(bs.velocity), || {
            format!("knot 0, box {b}: velocity {} (must be 0)", gv(bs.velocity))
        });
        acc.rule(bs.mode != BoxMode::Stable, || {
            format!(
                "knot 0, box {b}: mode {} (must be stable)",
                box_mode_name(bs.mode)
            )
        });
    }
    for (l, u) in step.units.iter().enumerate() {
        acc.rule(u.mode != UnitMode::Free, || {
            format!(
                "knot 0, unit {l}: mode {} (must be free)",
                mode_name(u.mode)
            )
        });
        if let Some(start) = &ctx.start {
            for (j, f) in u.frames.iter().enumerate() {
                acc.add(outside(start, f.position), || {
                    format!(
                        "knot 0, unit {l}, frame {j}: {} is {} m outside the start region",
                        gv(f.position),
                        g(outside(start, f.position))
                    )
                });
            }
        }
    }
}

pub(crate) fn kinematics(ctx: &Ctx, acc: &mut Acc) {
    for t in 0..ctx.steps().len() {
        for l in 0..ctx.steps()[t].units.len() {
            let Some(fr) = ctx.frames(t, l) else { continue };
            unit_kinematics(ctx, fr, acc, &|what| format!("knot {t}, unit {l}, {what}"));
        }
    }
}

/// The `kinematics` family of one unit's 8 frames `fr`: orthonormal
/// rotations with det +1, link vectors ℓ_j·x_j, shared joint axes, frame 7
/// as frame 6; `at` prefixes each message with where the frames are.
pub(crate) fn unit_kinematics(
    ctx: &Ctx,
    fr: &[Frame],
    acc: &mut Acc,
    at: &dyn Fn(String) -> String,
) {
    let axes = &ctx.s.robot.joint_axes;
    for (j, f) in fr.iter().enumerate() {
        let e = orthonormality_error(&f.rotation);
        acc.add(e, || {
            at(format!(
                "frame {j}: rotation not orthonormal (|RᵀR − I| = {})",
                g(e)
            ))
        });
        let d = det(&f.rotation);
        acc.add((d - 1.0).abs(), || {
            at(format!("frame {j}: det R = {} (must be +1)", g(d)))
        });
    }
    for j in 0..LINKS {
        let Some(len) = ctx.link(j) else { continue };
        let v = sub(fr[j + 1].position, fr[j].position);
        let n = norm(v);
        acc.add((n - len).abs(), || {
            at(format!("link {j}: length {} vs {}", g(n), g(len)))
        });
        let x = col(&fr[j].rotation, 0);
        let e = norm(sub(v, scale(x, len)));
        acc.add(e, || {
            at(format!(
                "link {j}: p[{}] − p[{j}] = {} vs ℓ·x = {} (off by {})",
                j + 1,
                gv(v),
                gv(scale(x, len)),
                g(e)
            ))
        });
    }
    for k in 1..LINKS {
        let Some(axis) = axes.get(k - 1) else {
            continue;
        };
        let (a, b) = (&fr[k - 1].rotation, &fr[k].rotation);
        let (c, which) = match axis {
            JointAxis::Twist => (0, "twist: link axes x"),
            JointAxis::Bend => (2, "bend: bend axes z"),
        };
        let e = norm(sub(col(a, c), col(b, c)));
        acc.add(e, || {
            at(format!(
                "joint {k} ({which} of frames {} and {k} differ by {})",
                k - 1,
                g(e)
            ))
        });
    }
    let e = max_abs_diff(&fr[FRAMES - 1].rotation, &fr[FRAMES - 2].rotation);
    acc.add(e, || {
        at(format!("frame 7 rotation differs from frame 6 by {}", g(e)))
    });
}

/// Where a latch target holds an end: (position, the end's outward
/// direction there, the target's name), with box `b`'s centre from
/// `box_centre` and unit `m`'s frames from `frames_of`; `None` when an
/// index is out of range or the state is missing.
pub(crate) fn latch_target<'a>(
    ctx: &Ctx,
    to: &Target,
    box_centre: &dyn Fn(usize) -> Option<V3>,
    frames_of: &dyn Fn(usize) -> Option<&'a [Frame]>,
) -> Option<(V3, V3, String)> {
    let s = ctx.s;
    match *to {
        Target::WallAnchor { anchor } => {
            let a = s.anchors.get(anchor)?;
            Some((
                a.position,
                neg(unit(a.normal)),
                format!("wall anchor {}", a.name),
            ))
        }
        Target::BoxAnchor {
            box_index, face, ..
        } => {
            let (centre, spec) = (box_centre(box_index)?, s.boxes.get(box_index)?);
            if face >= FACE_NORMALS.len() {
                return None;
            }
            Some((
                add(centre, face_offset(spec.size, face)),
                neg(FACE_NORMALS[face]),
                format!("box {box_index} face {}", FACE_NAMES[face]),
            ))
        }
        Target::Unit { unit: m, end: f } => {
            let fm = frames_of(m)?;
            let fe = End::from(f);
            Some((
                end_position(fm, fe),
                neg(outward(fm, fe)),
                format!("unit {m} {} end", fe.name()),
            ))
        }
    }
}

/// The `latching` family of one end: its position at the target and its
/// outward direction along the target's (`latch_target`); `at` prefixes
/// each message.
pub(crate) fn latch_errors(
    fr: &[Frame],
    end: End,
    (target, dir, name): (V3, V3, String),
    acc: &mut Acc,
    at: &dyn Fn(String) -> String,
) {
    let p = end_position(fr, end);
    let out = outward(fr, end);
    let e = dist(p, target);
    acc.add(e, || {
        at(format!(
            "position {} vs {name} at {} ({} m apart)",
            gv(p),
            gv(target),
            g(e)
        ))
    });
    let e = dist(out, dir);
    acc.add(e, || {
        at(format!(
            "outward direction {} vs {} for {name}",
            gv(out),
            gv(dir)
        ))
    });
}

pub(crate) fn latching(ctx: &Ctx, acc: &mut Acc) {
    for t in 0..ctx.steps().len() {
        for l in 0..ctx.steps()[t].units.len() {
            let Some(fr) = ctx.frames(t, l) else { continue };
            let Some(u) = ctx.unit(t, l) else { continue };
            let centre = |b: usize| ctx.box_state(t, b).map(|bs| bs.position);
            let frames = |m: usize| ctx.frames(t, m);
            for c in &u.connections {
                let end = End::from(c.end);
                let Some(target) = latch_target(ctx, &c.to, &centre, &frames) else {
                    continue;
                };
                let at = |what: String| format!("knot {t}, unit {l}, {} end: {what}", end.name());
                latch_errors(fr, end, target, acc, &at);
            }
        }
    }
}

/// min over ground regions of max(containment violation, |z − floor|) of `pts`,
/// whose lowest point is `bottom`.
pub(crate) fn floor_gap(ctx: &Ctx, pts: &[V3], bottom: f64) -> Option<(f64, usize)> {
    let mut best: Option<(f64, usize)> = None;
    for (r, (poly, floor)) in ctx.regions.iter().zip(&ctx.floors).enumerate() {
        let (Some(poly), Some(floor)) = (poly, floor) else {
            continue;
        };
        let inside = pts.iter().map(|p| outside(poly, *p)).fold(0.0, f64::max);
        let v = inside.max((bottom - floor).abs());
        let v = if v.is_nan() { f64::INFINITY } else { v };
        if best.is_none_or(|(b, _)| v < b) {
            best = Some((v, r));
        }
    }
    best
}

pub(crate) fn regions(ctx: &Ctx, acc: &mut Acc) {
    let s = ctx.s;
    let usable: Vec<&Polytope> = ctx.regions.iter().flatten().collect();
    if usable.is_empty() {
        return; // reported by `structure`
    }
    let in_some = |p: V3| {
        usable
            .iter()
            .map(|r| outside(r, p))
            .fold(f64::INFINITY, f64::min)
    };
    for (t, step) in ctx.steps().iter().enumerate() {
        for (l, u) in step.units.iter().enumerate() {
            for (j, f) in u.frames.iter().enumerate() {
                let v = in_some(f.position);
                acc.add(v, || {
                    format!(
                        "knot {t}, unit {l}, frame {j}: {} is {} m outside every region",
                        gv(f.position),
                        g(v)
                    )
                });
            }
            let mut standing: Vec<EndName> = u.ground_contact.clone();
            if u.mode == UnitMode::Free && !standing.contains(&EndName::Base) {
                standing.push(EndName::Base);
            }
            let Some(fr) = ctx.frames(t, l) else { continue };
            for e in standing {
                let p = end_position(fr, End::from(e));
                match floor_gap(ctx, &[p], p[2]) {
                    Some((v, r)) => acc.add(v, || {
                        format!(
                            "knot {t}, unit {l}, {} end on the ground at {}: {} m off the floor of {}",
                            End::from(e).name(),
                            gv(p),
                            g(v),
                            s.regions[r].name
                        )
                    }),
                    None => acc.add(f64::INFINITY, || {
                        format!("knot {t}, unit {l}: {} end on the ground but no ground region", End::from(e).name())
                    }),
                }
            }
        }
        for (b, (bs, spec)) in step.boxes.iter().zip(&s.boxes).enumerate() {
            let cs = corners(spec.size, bs.position);
            let named = s
                .regions
                .iter()
                .position(|r| r.name == bs.region)
                .and_then(|r| ctx.regions[r].as_ref());
            let v = match named {
                Some(poly) => cs.iter().map(|c| outside(poly, *c)).fold(0.0, f64::max),
                None => box_outside_every_region(ctx, spec.size, bs.position),
            };
            acc.add(v, || {
                format!(
                    "knot {t}, box {b} at {}: a corner is {} m outside {}",
                    gv(bs.position),
                    g(v),
                    if named.is_some() {
                        format!("its region \"{}\"", bs.region)
                    } else {
                        "every region".into()
                    }
                )
            });
            if bs.mode == BoxMode::Stable {
                let bottom = bs.position[2] - spec.size[2] / 2.0;
                match floor_gap(ctx, &cs, bottom) {
                    Some((v, r)) => acc.add(v, || {
                        format!(
                            "knot {t}, box {b} is stable with its bottom at z = {}: {} m from resting on the floor of {}",
                            g(bottom),
                            g(v),
                            s.regions[r].name
                        )
                    }),
                    None => acc.add(f64::INFINITY, || format!("knot {t}, box {b} is stable but there is no ground region")),
                }
            }
        }
    }
}

pub(crate) fn collision(ctx: &Ctx, acc: &mut Acc) {
    let s = ctx.s;
    for t in 0..ctx.steps().len() {
        let step = &ctx.steps()[t];
        let units: Vec<(usize, Vec<V3>)> = (0..step.units.len())
            .filter_map(|l| {
                let fr = ctx.frames(t, l)?;
                let pts: Vec<V3> = fr.iter().map(|f| f.position).collect();
                pts.iter().all(|p| finite(*p)).then_some((l, pts))
            })
            .collect();
        let boxes: Vec<(usize, Vec<V3>)> = step
            .boxes
            .iter()
            .zip(&s.boxes)
            .enumerate()
            .filter(|(_, (bs, _))| finite(bs.position))
            .map(|(b, (bs, spec))| (b, corners(spec.size, bs.position).to_vec()))
            .collect();
        for (i, (l1, p1)) in units.iter().enumerate() {
            for (l2, p2) in &units[i + 1..] {
                let v = overlap_depth(p1, p2);
                acc.add(v, || {
                    format!(
                        "knot {t}, unit {l1} vs unit {l2}: hulls overlap (half penetration {} m)",
                        g(v)
                    )
                });
            }
            for (b, q) in &boxes {
                let v = overlap_depth(p1, q);
                acc.add(v, || {
                    format!(
                        "knot {t}, unit {l1} vs box {b}: hulls overlap (half penetration {} m)",
                        g(v)
                    )
                });
            }
        }
        for (i, (b1, q1)) in boxes.iter().enumerate() {
            for (b2, q2) in &boxes[i + 1..] {
                let v = overlap_depth(q1, q2);
                acc.add(v, || {
                    format!(
                        "knot {t}, box {b1} vs box {b2}: boxes overlap (half penetration {} m)",
                        g(v)
                    )
                });
            }
        }
    }
}

pub(crate) fn speed(ctx: &Ctx, acc: &mut Acc) {
    let lim = &ctx.s.limits;
    let steps = ctx.steps();
    for t in 0..steps.len().saturating_sub(1) {
        let dt = ctx.dt(t);
        for l in 0..steps[t].units.len() {
            let (Some(a), Some(b)) = (ctx.frames(t, l), ctx.frames(t + 1, l)) else {
                continue;
            };
            for j in 0..FRAMES {
                let d = dist(a[j].position, b[j].position);
                let v = d - lim.point_speed * dt;
                acc.add(v, || {
                    format!(
                        "knots {t}→{}, unit {l}, frame {j}: moves {} m in {} s (limit {} m/s)",
                        t + 1,
                        g(d),
                        g(dt),
                        g(lim.point_speed)
                    )
                });
            }
            let free = |k: usize| ctx.mode(k, l) == Some(UnitMode::Free);
            if free(t) && free(t + 1) {
                let d = dist(a[0].position, b[0].position);
                let v = d - lim.ground_speed * dt;
                acc.add(v, || {
                    format!(
                        "knots {t}→{}, free unit {l}: base rolls {} m in {} s (ground speed {} m/s)",
                        t + 1,
                        g(d),
                        g(dt),
                        g(lim.ground_speed)
                    )
                });
            }
        }
    }
}

pub(crate) fn goal(ctx: &Ctx, acc: &mut Acc) {
    let Some(step) = ctx.steps().last() else {
        return;
    };
    let t = ctx.steps().len() - 1;
    for (b, (bs, spec)) in step.boxes.iter().zip(&ctx.s.boxes).enumerate() {
        if spec.goal.required {
            if let Some(poly) = ctx.goals.get(b).and_then(|p| p.as_ref()) {
                let cs = corners(spec.size, bs.position);
                let v = cs.iter().map(|c| outside(poly, *c)).fold(0.0, f64::max);
                acc.add(v, || {
                    format!(
                        "knot {t}, box {b} at {}: a corner is {} m outside the goal",
                        gv(bs.position),
                        g(v)
                    )
                });
            }
        }
        if spec.goal.mode == GoalMode::Stable {
            acc.rule(bs.mode != BoxMode::Stable, || {
                format!(
                    "knot {t}, box {b}: mode {} at the end (goal requires stable)",
                    box_mode_name(bs.mode)
                )
            });
        }
    }
}
