//! Physical families: `forces` (bounds, latch moments, friction cones),
//! `moments` (rotational balance of every loaded box), `dynamics` (the
//! trapezoidal integration of every box), `landing` (every landing stopped
//! inside the friction cone), `path` (box paths between knots in free space
//! and apart) and `rest` (every box at rest at the last knot).

use std::collections::BTreeSet;

use super::v3::{add, cross, dist, g, gv, norm, scale, sub, V3};
use super::{box_mode_name, Acc, Ctx};
use crate::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use crate::model::{face_offset, End, FACE_NAMES};
use crate::output::plan::{BoxState, ContactForce, UnitState};

/// The end of `units[l]` latched to the anchor a force entry names.
fn box_end(units: &[UnitState], f: &ContactForce) -> Option<End> {
    let want = Target::BoxAnchor {
        box_index: f.box_index,
        face: f.face,
        contact: f.kind,
    };
    let u = units.get(f.unit)?;
    u.connections
        .iter()
        .find(|c| c.to == want)
        .map(|c| End::from(c.end))
}

/// The foot of a leg: its non-box end, or, through add_leg units chained there,
/// the free end of the last one.
pub(crate) fn foot(units: &[UnitState], leg: usize, on_box: End) -> (usize, End) {
    let mut cur = (leg, on_box.other());
    let mut visited = vec![leg];
    while let Some(u) = units.get(cur.0) {
        let next = u.connections.iter().find_map(|c| match c.to {
            Target::Unit { unit, end } if End::from(c.end) == cur.1 => Some((unit, End::from(end))),
            _ => None,
        });
        match next {
            Some((m, e))
                if !visited.contains(&m)
                    && units.get(m).is_some_and(|x| x.mode == UnitMode::AddLeg) =>
            {
                visited.push(m);
                cur = (m, e.other());
            }
            _ => break,
        }
    }
    cur
}

fn indices_ok(ctx: &Ctx, f: &ContactForce) -> bool {
    f.box_index < ctx.box_count() && Ctx::face_ok(f.face) && f.unit < ctx.unit_count()
}

pub(crate) fn forces(ctx: &Ctx, acc: &mut Acc) {
    let lim = &ctx.s.limits;
    for (t, step) in ctx.steps().iter().enumerate() {
        let mut seen = BTreeSet::new();
        for (k, f) in step.forces.iter().enumerate() {
            if !indices_ok(ctx, f) {
                continue; // reported by `structure`
            }
            let at = |what: String| {
                format!(
                    "knot {t}, force {k} ({} of unit {} on box {} face {}): {what}",
                    f.kind.name(),
                    f.unit,
                    f.box_index,
                    FACE_NAMES[f.face]
                )
            };
            acc.rule_inf(!seen.insert((f.box_index, f.face)), || {
                at("a second force entry for this face".into())
            });
            let end = box_end(&step.units, f);
            acc.rule_inf(end.is_none(), || {
                at("no matching box_anchor connection of that unit".into())
            });
            let carried = ctx
                .box_state(t, f.box_index)
                .is_some_and(|b| b.mode.is_carried());
            acc.add(if carried { 0.0 } else { norm(f.force) }, || {
                at(format!(
                    "f = {} N on a box that is not carried (stable or free boxes take no contact force)",
                    gv(f.force)
                ))
            });
            // The force acts over the step [t, t+1], so its latch is still
            // closed at t+1.
            if let (Some(e), Some(next)) = (end, ctx.steps().get(t + 1)) {
                let kept = next.units.get(f.unit).is_some_and(|u| {
                    u.connections.iter().any(|c| {
                        End::from(c.end) == e
                            && matches!(c.to, Target::BoxAnchor { box_index, face, contact }
                                if box_index == f.box_index && face == f.face && contact.carries_force())
                    })
                });
                acc.add(if kept { 0.0 } else { norm(f.force) }, || {
                    at(format!(
                        "f = {} N acts over step {t}→{} but the latch is open at knot {}",
                        gv(f.force),
                        t + 1,
                        t + 1
                    ))
                });
            }
            let n = norm(f.force);
            acc.add(n - lim.force_max, || {
                at(format!("‖f‖ = {} N > f_max {} N", g(n), g(lim.force_max)))
            });
            match (f.kind, f.latch_moment) {
                (ContactKind::Arm, None) => {
                    acc.add(f64::INFINITY, || at("latch_moment missing".into()))
                }
                (ContactKind::Arm, Some(tau)) => {
                    let n = norm(tau);
                    acc.add(n - lim.latch_moment_max, || {
                        at(format!(
                            "‖τ‖ = {} N·m > τ_max {} N·m",
                            g(n),
                            g(lim.latch_moment_max)
                        ))
                    });
                }
                (ContactKind::Mount, _) => acc.add(f64::INFINITY, || {
                    at("a mount carries no force (no force entry allowed)".into())
                }),
                (ContactKind::Leg, tau) => {
                    let n = tau.map_or(0.0, norm);
                    acc.add(n, || {
                        at(format!(
                            "a leg transmits no latch moment, τ = {}",
                            gv(tau.unwrap_or([0.0; 3]))
                        ))
                    });
                    if let Some(e) = end {
                        let (fu, fe) = foot(&step.units, f.unit, e);
                        let standing = step
                            .units
                            .get(fu)
                            .is_some_and(|u| u.ground_contact.contains(&EndName::from(fe)));
                        let fv = f.force;
                        if standing {
                            let tangential = (fv[0] * fv[0] + fv[1] * fv[1]).sqrt();
                            let v = (-fv[2]).max(tangential - lim.friction * fv[2]);
                            acc.add(v, || {
                                at(format!(
                                    "foot (unit {fu} {} end) outside the friction cone: f = {} N, μ = {}",
                                    fe.name(),
                                    gv(fv),
                                    g(lim.friction)
                                ))
                            });
                        } else {
                            acc.add(norm(fv), || {
                                at(format!(
                                    "foot (unit {fu} {} end) is not on the ground but the leg pushes f = {} N",
                                    fe.name(),
                                    gv(fv)
                                ))
                            });
                        }
                    }
                }
            }
        }
    }
}

/// The net contact wrench on box `b` at knot `t`: the sum of its force
/// entries and their moment about the box centre (an arm: o × f + τ, with o
/// the face-centre offset; a leg: (p_foot − p_B) × f; a mount: nothing).
/// `None` when the box has no force entry there.
pub(crate) fn box_wrench(ctx: &Ctx, t: usize, b: usize) -> Option<(V3, V3)> {
    let step = ctx.steps().get(t)?;
    let bs = step.boxes.get(b)?;
    let spec = ctx.s.boxes.get(b)?;
    let mut any = false;
    let (mut total, mut m): (V3, V3) = ([0.0; 3], [0.0; 3]);
    for f in step
        .forces
        .iter()
        .filter(|f| f.box_index == b && indices_ok(ctx, f))
    {
        any = true;
        total = add(total, f.force);
        match f.kind {
            ContactKind::Arm => {
                let o = face_offset(spec.size, f.face);
                m = add(
                    m,
                    add(cross(o, f.force), f.latch_moment.unwrap_or([0.0; 3])),
                );
            }
            ContactKind::Mount => {}
            ContactKind::Leg => {
                let Some(e) = box_end(&step.units, f) else {
                    continue;
                };
                let (fu, fe) = foot(&step.units, f.unit, e);
                let Some(fr) = ctx.frames(t, fu) else {
                    continue;
                };
                let arm = sub(fr[fe.frame()].position, bs.position);
                m = add(m, cross(arm, f.force));
            }
        }
    }
    any.then_some((total, m))
}

pub(crate) fn moments(ctx: &Ctx, acc: &mut Acc) {
    for t in 0..ctx.steps().len() {
        for b in 0..ctx.s.boxes.len() {
            if let Some((_, m)) = box_wrench(ctx, t, b) {
                let n = norm(m);
                acc.add(n, || {
                    format!("knot {t}, box {b}: net moment {} N·m (must be 0)", gv(m))
                });
            }
        }
    }
}

/// Σ f: the net contact force on box `b` at knot `t`.
fn total_force(ctx: &Ctx, t: usize, b: usize) -> V3 {
    ctx.steps()[t]
        .forces
        .iter()
        .filter(|f| f.box_index == b)
        .fold([0.0; 3], |acc, f| add(acc, f.force))
}

/// v⁻[t+1] = v[t] + a[t]·Δt: the velocity box `b` (state `now` at knot `t`)
/// arrives with at knot t + 1, from its contact forces and, unless it rests,
/// gravity.
fn arrival_velocity(ctx: &Ctx, t: usize, b: usize, now: &BoxState) -> [f64; 3] {
    let spec = &ctx.s.boxes[b];
    let mut a = scale(total_force(ctx, t, b), 1.0 / spec.mass);
    if now.mode != BoxMode::Stable {
        a[2] -= ctx.s.limits.gravity;
    }
    add(now.velocity, scale(a, ctx.dt(t)))
}

/// The `limits.box_speed` bound (part of the `speed` family): ‖v[t]‖ and the
/// arrival velocity ‖v⁻[t+1]‖ of every box stay within it.
pub(crate) fn box_speed(ctx: &Ctx, acc: &mut Acc) {
    let Some(limit) = ctx.s.limits.box_speed else {
        return;
    };
    let steps = ctx.steps();
    for b in 0..ctx.s.boxes.len() {
        for t in 0..steps.len() {
            let Some(now) = ctx.box_state(t, b) else {
                continue;
            };
            let v = norm(now.velocity);
            acc.add(v - limit, || {
                format!(
                    "knot {t}, box {b}: speed {} m/s (limits.box_speed {} m/s)",
                    g(v),
                    g(limit)
                )
            });
            if t + 1 < steps.len() {
                let v = norm(arrival_velocity(ctx, t, b, now));
                acc.add(v - limit, || {
                    format!(
                        "knots {t}→{}, box {b}: arrives with speed {} m/s (limits.box_speed {} m/s)",
                        t + 1,
                        g(v),
                        g(limit)
                    )
                });
            }
        }
    }
}

pub(crate) fn dynamics(ctx: &Ctx, acc: &mut Acc) {
    let s = ctx.s;
    let steps = ctx.steps();
    for b in 0..s.boxes.len() {
        for t in 0..steps.len() {
            let Some(now) = ctx.box_state(t, b) else {
                continue;
            };
            if now.mode == BoxMode::Stable {
                let n = norm(now.velocity);
                acc.add(n, || {
                    format!(
                        "knot {t}, box {b}: stable with velocity {} m/s",
                        gv(now.velocity)
                    )
                });
            }
            let Some(next) = ctx.box_state(t + 1, b) else {
                continue;
            };
            let dt = ctx.dt(t);
            let v_minus = arrival_velocity(ctx, t, b, now);
            let p_expect = add(now.position, scale(add(now.velocity, v_minus), 0.5 * dt));
            let e = dist(next.position, p_expect);
            acc.add(e, || {
                format!(
                    "knots {t}→{}, box {b}: position {} vs {} from p + ½(v + v⁻)Δt ({} m off)",
                    t + 1,
                    gv(next.position),
                    gv(p_expect),
                    g(e)
                )
            });
            let v_expect = if next.mode == BoxMode::Stable {
                [0.0; 3]
            } else {
                v_minus
            };
            let e = dist(next.velocity, v_expect);
            acc.add(e, || {
                format!(
                    "knots {t}→{}, box {b}: velocity {} vs {} m/s{}",
                    t + 1,
                    gv(next.velocity),
                    gv(v_expect),
                    if next.mode == BoxMode::Stable {
                        " (landed: must be 0)"
                    } else {
                        " from v + a·Δt"
                    }
                )
            });
        }
    }
}

/// Samples per step at which `path` tests a box's path between knots.
pub(crate) const PATH_SAMPLES: usize = 32;

/// The centre of box `b` at fraction `u` ∈ [0, 1] of step t → t+1: under the
/// step's constant acceleration a = (v⁻ − v)/Δt, p + v·τ + ½·a·τ² at τ = u·Δt.
pub(crate) fn path_point(ctx: &Ctx, t: usize, b: usize, now: &BoxState, u: f64) -> V3 {
    let dt = ctx.dt(t);
    let v_minus = arrival_velocity(ctx, t, b, now);
    let tau = u * dt;
    let a = scale(sub(v_minus, now.velocity), 1.0 / dt);
    add(
        now.position,
        add(scale(now.velocity, tau), scale(a, 0.5 * tau * tau)),
    )
}

/// How deep two axis-aligned boxes overlap (m; 0 when apart or touching):
/// the smallest overlap over the three axes.
fn box_overlap(c1: V3, size1: [f64; 3], c2: V3, size2: [f64; 3]) -> f64 {
    (0..3)
        .map(|k| (size1[k] + size2[k]) / 2.0 - (c1[k] - c2[k]).abs())
        .fold(f64::INFINITY, f64::min)
        .max(0.0)
}

/// `path`: between knots every box follows its constant-acceleration path
/// (the knots' velocities and forces give it), which must keep the whole box
/// in some region and clear of every other box, tested at
/// [`PATH_SAMPLES`] points per step (both knots included).
pub(crate) fn path(ctx: &Ctx, acc: &mut Acc) {
    let s = ctx.s;
    let steps = ctx.steps();
    for t in 0..steps.len().saturating_sub(1) {
        let states: Vec<Option<&BoxState>> =
            (0..s.boxes.len()).map(|b| ctx.box_state(t, b)).collect();
        for k in 0..=PATH_SAMPLES {
            let u = k as f64 / PATH_SAMPLES as f64;
            let centres: Vec<Option<V3>> = states
                .iter()
                .enumerate()
                .map(|(b, st)| st.map(|st| path_point(ctx, t, b, st, u)))
                .collect();
            for (b, c) in centres.iter().enumerate() {
                let Some(c) = *c else { continue };
                let e = super::geometry::box_outside_every_region(ctx, s.boxes[b].size, c);
                acc.add(e, || {
                    format!(
                        "knots {t}→{}, box {b}: at {:.0} % of the step its path is at {}, {} m outside every region",
                        t + 1,
                        100.0 * u,
                        gv(c),
                        g(e)
                    )
                });
                for (b2, c2) in centres.iter().enumerate().skip(b + 1) {
                    let Some(c2) = *c2 else { continue };
                    let e = box_overlap(c, s.boxes[b].size, c2, s.boxes[b2].size);
                    acc.add(e, || {
                        format!(
                            "knots {t}→{}, boxes {b} and {b2}: at {:.0} % of the step they overlap by {} m ({} and {})",
                            t + 1,
                            100.0 * u,
                            g(e),
                            gv(c),
                            gv(c2)
                        )
                    });
                }
            }
        }
    }
}

/// `landing`: a box that becomes stable at knot t+1 arrives with v⁻ that
/// the floor stops by an impulse in its Coulomb cone, with no restitution:
/// v⁻_z ≤ 0 and ‖v⁻_xy‖ ≤ μ·(−v⁻_z) (m/s). A faster sideways arrival slides.
pub(crate) fn landing(ctx: &Ctx, acc: &mut Acc) {
    let mu = ctx.s.limits.friction;
    for b in 0..ctx.s.boxes.len() {
        for t in 0..ctx.steps().len().saturating_sub(1) {
            let (Some(now), Some(next)) = (ctx.box_state(t, b), ctx.box_state(t + 1, b)) else {
                continue;
            };
            if next.mode != BoxMode::Stable {
                continue;
            }
            let v = arrival_velocity(ctx, t, b, now);
            let tangential = (v[0] * v[0] + v[1] * v[1]).sqrt();
            let down = -v[2];
            let e = v[2].max(tangential - mu * down);
            acc.add(e, || {
                format!(
                    "knot {}, box {b}: lands with v⁻ = {} m/s, {} m/s sideways and {} m/s down, but the floor stops at most μ·(down speed) = {} × {} = {} m/s sideways",
                    t + 1,
                    gv(v),
                    g(tangential),
                    g(down),
                    g(mu),
                    g(down.max(0.0)),
                    g(mu * down.max(0.0))
                )
            });
        }
    }
}

/// `rest`: at the last knot every box is still (‖v‖, m/s) and one that is
/// not stable on a floor is held in static equilibrium by that knot's
/// forces, ‖Σ f − m g ẑ‖ = 0 (N; its moment balance is `moments`).
pub(crate) fn rest(ctx: &Ctx, acc: &mut Acc) {
    let Some(t) = ctx.steps().len().checked_sub(1) else {
        return;
    };
    for (b, spec) in ctx.s.boxes.iter().enumerate() {
        let Some(st) = ctx.box_state(t, b) else {
            continue;
        };
        let n = norm(st.velocity);
        acc.add(n, || {
            format!(
                "last knot {t}, box {b}: moving at {} m/s ({} m/s); a plan ends at rest",
                g(n),
                gv(st.velocity)
            )
        });
        if st.mode == BoxMode::Stable {
            continue;
        }
        let total = total_force(ctx, t, b);
        let weight = [0.0, 0.0, spec.mass * ctx.s.limits.gravity];
        let e = dist(total, weight);
        acc.add(e, || {
            format!(
                "last knot {t}, box {b} ({}): contact forces sum to {} N but its weight needs {} N to hold it",
                box_mode_name(st.mode),
                gv(total),
                gv(weight)
            )
        });
    }
}
