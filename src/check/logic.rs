//! `logic`: the paper's logic rules 1–12 with DESIGN.md's readings, read off
//! the listed modes and connections, plus the continuity (minimum dwell) of
//! every connection, and the user rules (`[[require]]` / `[[forbid]]`) of
//! the scenario. Every broken rule counts 1.

use std::collections::BTreeMap;

use super::{box_mode_name, mode_name, Acc, Ctx};
use crate::formulation::{BoxMode, ContactKind, EndName, Target, UnitMode};
use crate::model::{End, BOX_FACES, FACE_NAMES};
use crate::output::plan::{Connection, Step, UnitState};
use crate::scenario::{
    Counted, LatchPattern, LatchTo, ResolvedRule, RuleKind, RuleSubject, RuleTarget,
};

/// A unit end latched to a box face: (unit, end, contact kind).
type Holder = (usize, EndName, ContactKind);

fn end_name(e: EndName) -> &'static str {
    End::from(e).name()
}

fn describe(t: &Target) -> String {
    match *t {
        Target::WallAnchor { anchor } => format!("wall anchor {anchor}"),
        Target::BoxAnchor {
            box_index,
            face,
            contact,
        } => format!(
            "box {box_index} face {} ({})",
            FACE_NAMES.get(face).copied().unwrap_or("?"),
            contact.name()
        ),
        Target::Unit { unit, end } => format!("unit {unit} {}", end_name(end)),
    }
}

fn is_arm_family(m: UnitMode) -> bool {
    matches!(m, UnitMode::Arm | UnitMode::AddArm)
}

fn is_leg_family(m: UnitMode) -> bool {
    matches!(m, UnitMode::Leg | UnitMode::AddLeg)
}

/// The unit-unit neighbours of `l` (other unit index) at one knot.
fn unit_links(u: &UnitState) -> impl Iterator<Item = (EndName, usize, EndName)> + '_ {
    u.connections.iter().filter_map(|c| match c.to {
        Target::Unit { unit, end } => Some((c.end, unit, end)),
        _ => None,
    })
}

/// Whether box `b` is released at knot `t`: stable or free there after
/// `carried` (manipulated or quadruped_body) at t − 1. Its latches of that
/// carrying kind may stay closed at t, carrying no force, since the force of
/// knot t − 1 acts until t.
fn released_from(ctx: &Ctx, t: usize, b: usize, carried: BoxMode) -> bool {
    let now = ctx.box_state(t, b).map(|s| s.mode);
    let before = t
        .checked_sub(1)
        .and_then(|p| ctx.box_state(p, b))
        .map(|s| s.mode);
    matches!(now, Some(BoxMode::Stable | BoxMode::Free)) && before == Some(carried)
}

pub(crate) fn logic(ctx: &Ctx, acc: &mut Acc) {
    let s = ctx.s;
    for (t, step) in ctx.steps().iter().enumerate() {
        let units = &step.units;
        let boxes = &step.boxes;
        let mode_of = |l: usize| units.get(l).map(|u| u.mode);
        // Holders of every box face and wall anchor.
        let mut face_holders: BTreeMap<(usize, usize), Vec<Holder>> = BTreeMap::new();
        let mut anchor_holders: BTreeMap<usize, Vec<(usize, EndName)>> = BTreeMap::new();
        for (l, u) in units.iter().enumerate() {
            let at = |what: String| format!("knot {t}, unit {l} ({}): {what}", mode_name(u.mode));
            for e in [EndName::Base, EndName::Tip] {
                let n = u.connections.iter().filter(|c| c.end == e).count();
                acc.rule(n > 1, || {
                    at(format!("{} end holds {n} connections", end_name(e)))
                });
            }
            let walls = u
                .connections
                .iter()
                .filter(|c| matches!(c.to, Target::WallAnchor { .. }))
                .count();
            let box_conns: Vec<&Connection> = u
                .connections
                .iter()
                .filter(|c| matches!(c.to, Target::BoxAnchor { .. }))
                .collect();
            let of_kind = |kind: ContactKind| {
                box_conns
                    .iter()
                    .filter(
                        |c| matches!(c.to, Target::BoxAnchor { contact, .. } if contact == kind),
                    )
                    .count()
            };
            let legs = of_kind(ContactKind::Leg);
            let mounts = of_kind(ContactKind::Mount);
            acc.rule(box_conns.len() > 1, || {
                at(format!("holds {} box anchors (at most 1)", box_conns.len()))
            });
            match u.mode {
                UnitMode::Free => acc.rule(!u.connections.is_empty(), || {
                    at(format!(
                        "a free unit has {} connections (none allowed)",
                        u.connections.len()
                    ))
                }),
                UnitMode::Arm => acc.rule(walls != 1, || {
                    at(format!(
                        "an arm has {walls} wall-anchor connections (exactly 1)"
                    ))
                }),
                UnitMode::Leg => acc.rule(legs != 1, || {
                    at(format!(
                        "a leg has {legs} leg connections to a box (exactly 1)"
                    ))
                }),
                UnitMode::Mounted => acc.rule(mounts != 1 || u.connections.len() != 1, || {
                    at(format!(
                        "a mounted unit has {mounts} mount connections and {} in all (exactly 1 of each)",
                        u.connections.len()
                    ))
                }),
                UnitMode::AddArm | UnitMode::AddLeg => {}
            }
            for c in &u.connections {
                let conn = || format!("{} end → {}", end_name(c.end), describe(&c.to));
                match c.to {
                    Target::WallAnchor { anchor } => {
                        anchor_holders.entry(anchor).or_default().push((l, c.end));
                        acc.rule(u.mode != UnitMode::Arm, || {
                            at(format!("{}: only an arm latches to a wall anchor", conn()))
                        });
                    }
                    Target::BoxAnchor {
                        box_index,
                        face,
                        contact,
                    } => {
                        face_holders
                            .entry((box_index, face))
                            .or_default()
                            .push((l, c.end, contact));
                        let bm = boxes.get(box_index).map(|b| b.mode);
                        // The box mode and unit mode each contact kind needs.
                        let (needs_box, box_rule, unit_ok, unit_rule) = match contact {
                            ContactKind::Leg => (
                                BoxMode::QuadrupedBody,
                                "a leg connection needs a quadruped_body box",
                                u.mode == UnitMode::Leg,
                                "a leg connection needs a unit in leg mode",
                            ),
                            ContactKind::Arm => (
                                BoxMode::Manipulated,
                                "an arm connection needs a manipulated box",
                                is_arm_family(u.mode),
                                "an arm connection needs a unit in arm or add_arm mode",
                            ),
                            ContactKind::Mount => (
                                BoxMode::Stable,
                                "a mount needs a stable box",
                                u.mode == UnitMode::Mounted,
                                "a mount needs a unit in mounted mode",
                            ),
                        };
                        let released =
                            contact.carries_force() && released_from(ctx, t, box_index, needs_box);
                        acc.rule(bm.is_some() && bm != Some(needs_box) && !released, || {
                            at(format!(
                                "{}: {box_rule}, or one it has just released (box is {})",
                                conn(),
                                bm.map(box_mode_name).unwrap_or("?")
                            ))
                        });
                        acc.rule(!unit_ok, || at(format!("{}: {unit_rule}", conn())));
                    }
                    Target::Unit { unit: m, end: f } => {
                        acc.rule(m == l, || at(format!("{}: latched to itself", conn())));
                        if m == l {
                            continue;
                        }
                        if let Some(other) = units.get(m) {
                            let back = other.connections.iter().any(|k| {
                                k.end == f
                                    && k.to
                                        == Target::Unit {
                                            unit: l,
                                            end: c.end,
                                        }
                            });
                            acc.rule(!back, || {
                                at(format!(
                                    "{}: unit {m} does not list the connection back",
                                    conn()
                                ))
                            });
                            let (a, b) = (u.mode, other.mode);
                            let ok = (is_arm_family(a)
                                && is_arm_family(b)
                                && (a == UnitMode::AddArm || b == UnitMode::AddArm))
                                || (is_leg_family(a)
                                    && is_leg_family(b)
                                    && (a == UnitMode::AddLeg || b == UnitMode::AddLeg));
                            acc.rule(!ok, || {
                                at(format!(
                                    "{}: a unit-unit connection chains add_arm to arm/add_arm or add_leg to leg/add_leg, not {} to {}",
                                    conn(),
                                    mode_name(a),
                                    mode_name(b)
                                ))
                            });
                        }
                    }
                }
            }
        }
        for (&(b, face), holders) in &face_holders {
            acc.rule(holders.len() > 1, || {
                format!(
                    "knot {t}: box {b} face {} held by {} unit ends (at most 1)",
                    FACE_NAMES.get(face).copied().unwrap_or("?"),
                    holders.len()
                )
            });
        }
        for (&w, holders) in &anchor_holders {
            acc.rule(holders.len() > 1, || {
                format!(
                    "knot {t}: wall anchor {w} held by {} unit ends (at most 1)",
                    holders.len()
                )
            });
        }
        for (b, bs) in boxes.iter().enumerate() {
            let on_box: Vec<(usize, ContactKind)> = face_holders
                .iter()
                .filter(|((bb, _), _)| *bb == b)
                .flat_map(|((_, f), h)| h.iter().map(move |&(_, _, k)| (*f, k)))
                .collect();
            let at =
                |what: String| format!("knot {t}, box {b} ({}): {what}", box_mode_name(bs.mode));
            // At the knot of a release the releasing latches may stay closed.
            let released = released_from(ctx, t, b, BoxMode::Manipulated)
                || released_from(ctx, t, b, BoxMode::QuadrupedBody);
            match bs.mode {
                // Rule 12 with mounted mode: only mounts on a stable box.
                BoxMode::Stable => {
                    let held = on_box
                        .iter()
                        .filter(|&&(_, k)| k != ContactKind::Mount)
                        .count();
                    acc.rule(held > 0 && !released, || {
                        at(format!(
                            "{held} arm/leg unit ends latched (only mounts allowed, but at the knot it is released)"
                        ))
                    })
                }
                BoxMode::Free => {
                    let held = on_box
                        .iter()
                        .filter(|&&(_, k)| k != ContactKind::Mount && released)
                        .count();
                    acc.rule(on_box.len() > held, || {
                        at(format!(
                            "{} unit ends latched (none allowed, but the releasing ones at the knot it is released)",
                            on_box.len()
                        ))
                    })
                }
                BoxMode::Manipulated => acc
                    .rule(!on_box.iter().any(|&(_, k)| k == ContactKind::Arm), || {
                        at("no arm holds it".into())
                    }),
                BoxMode::QuadrupedBody => {
                    for face in 0..BOX_FACES {
                        let leg = on_box
                            .iter()
                            .any(|&(f, k)| f == face && k == ContactKind::Leg);
                        acc.rule(!leg, || {
                            at(format!(
                                "face {} holds no leg (all 4 must)",
                                FACE_NAMES[face]
                            ))
                        });
                    }
                }
            }
        }
        // Chains: every component of add-units must hang from exactly one root.
        for (family, root, add) in [
            ("arm", UnitMode::Arm, UnitMode::AddArm),
            ("leg", UnitMode::Leg, UnitMode::AddLeg),
        ] {
            let member = |l: usize| mode_of(l).is_some_and(|m| m == root || m == add);
            let neighbours = |l: usize| -> Vec<usize> {
                units
                    .get(l)
                    .map(|u| {
                        unit_links(u)
                            .map(|(_, m, _)| m)
                            .filter(|&m| m != l && member(m))
                            .collect()
                    })
                    .unwrap_or_default()
            };
            let mut seen = vec![false; units.len()];
            for start in 0..units.len() {
                if seen[start] || mode_of(start) != Some(add) {
                    continue;
                }
                // Component of `start` among units of this family.
                let mut comp = vec![start];
                seen[start] = true;
                let mut i = 0;
                while i < comp.len() {
                    for m in neighbours(comp[i]) {
                        if m < seen.len() && !seen[m] {
                            seen[m] = true;
                            comp.push(m);
                        }
                    }
                    i += 1;
                }
                comp.sort_unstable();
                let roots: Vec<usize> = comp
                    .iter()
                    .copied()
                    .filter(|&l| mode_of(l) == Some(root))
                    .collect();
                acc.rule(roots.len() != 1, || {
                    format!(
                        "knot {t}: {family} chain of units {comp:?} has {} units in {} mode at its root (exactly 1)",
                        roots.len(),
                        mode_name(root)
                    )
                });
                if family == "arm" && roots.len() == 1 {
                    // Rule 11: a unit with a follower attached holds no box.
                    let mut depth = BTreeMap::new();
                    depth.insert(roots[0], 0usize);
                    let mut queue = vec![roots[0]];
                    let mut q = 0;
                    while q < queue.len() {
                        let l = queue[q];
                        q += 1;
                        for m in neighbours(l) {
                            if !depth.contains_key(&m) {
                                depth.insert(m, depth[&l] + 1);
                                queue.push(m);
                            }
                        }
                    }
                    for &l in &comp {
                        let Some(&dl) = depth.get(&l) else { continue };
                        let has_follower = neighbours(l)
                            .iter()
                            .any(|m| depth.get(m) == Some(&(dl + 1)));
                        let holds_box = units[l]
                            .connections
                            .iter()
                            .any(|c| matches!(c.to, Target::BoxAnchor { .. }));
                        acc.rule(has_follower && holds_box, || {
                            format!("knot {t}, unit {l}: has an add_arm attached and holds a box (rule 11)")
                        });
                    }
                }
            }
        }
    }
    // Continuity: a connection made at knot t is kept for n knots; a mount
    // is kept as long as the same latch stays, as a mount or as an arm.
    let n = s.limits.continuity.max(1);
    let steps = ctx.steps();
    for (t, step) in steps.iter().enumerate() {
        for (l, u) in step.units.iter().enumerate() {
            for c in &u.connections {
                let present = |k: usize| {
                    steps
                        .get(k)
                        .and_then(|st| st.units.get(l))
                        .is_some_and(|uu| uu.connections.iter().any(|d| continues(c, d)))
                };
                if t > 0 && present(t - 1) {
                    continue;
                }
                let until = t.saturating_add(n).min(steps.len());
                if let Some(k) = (t + 1..until).find(|&k| !present(k)) {
                    acc.add(1.0, || {
                        format!(
                            "knot {k}, unit {l}: {} end → {} made at knot {t} is gone before {n} knots (continuity)",
                            end_name(c.end),
                            describe(&c.to)
                        )
                    });
                }
            }
        }
    }
}

/// Whether connection `d` at a later knot continues connection `c`: the
/// same, or a mount become the arm of the same latch.
fn continues(c: &Connection, d: &Connection) -> bool {
    if c == d {
        return true;
    }
    match (c.to, d.to) {
        (
            Target::BoxAnchor {
                box_index,
                face,
                contact: ContactKind::Mount,
            },
            Target::BoxAnchor {
                box_index: b,
                face: f,
                contact: ContactKind::Arm,
            },
        ) => c.end == d.end && box_index == b && face == f,
        _ => false,
    }
}

/// Whether connection `c` of unit `l` is one a latch pattern matches.
fn latch_matches(p: &LatchPattern, l: usize, c: &Connection) -> bool {
    let end_ok = |want: Option<End>, e: EndName| want.is_none_or(|w| w == End::from(e));
    if p.unit.is_some_and(|u| u != l) || !end_ok(p.end, c.end) {
        return false;
    }
    match (p.to, c.to) {
        (LatchTo::Anchor(w), Target::WallAnchor { anchor }) => w == anchor,
        (
            LatchTo::Box {
                box_index,
                face,
                contact,
            },
            Target::BoxAnchor {
                box_index: b,
                face: f,
                contact: k,
            },
        ) => box_index == b && face.is_none_or(|x| x == f) && contact.is_none_or(|x| x == k),
        (LatchTo::Unit { unit, end }, Target::Unit { unit: m, end: e }) => {
            unit == m && end_ok(end, e)
        }
        _ => false,
    }
}

/// A swinging unit: in leg mode, no end in ground contact, and no unit
/// latched to it (an add-leg under its foot would carry it).
fn swinging(u: &UnitState) -> bool {
    u.mode == UnitMode::Leg && u.ground_contact.is_empty() && unit_links(u).next().is_none()
}

/// Whether a `when` condition holds at a knot (`None`: the plan lacks the entity).
fn condition_holds(c: RuleTarget, step: &Step) -> Option<bool> {
    match c {
        RuleTarget::Unit(l, m) => step.units.get(l).map(|u| u.mode == m),
        RuleTarget::Box(b, m) => step.boxes.get(b).map(|x| x.mode == m),
    }
}

/// The value a rule constrains at one knot and whether it is broken (`None`:
/// the plan lacks an entity the rule names).
fn rule_at(r: &ResolvedRule, step: &Step) -> Option<(bool, String)> {
    let require = r.kind == RuleKind::Require;
    Some(match &r.subject {
        RuleSubject::UnitModes(l, ms) => {
            let m = step.units.get(*l)?.mode;
            (
                ms.contains(&m) != require,
                format!("unit {l} is {}", mode_name(m)),
            )
        }
        RuleSubject::BoxModes(b, ms) => {
            let m = step.boxes.get(*b)?.mode;
            (
                ms.contains(&m) != require,
                format!("box {b} is {}", box_mode_name(m)),
            )
        }
        RuleSubject::Latch(p) => {
            let found: Vec<String> = step
                .units
                .iter()
                .enumerate()
                .flat_map(|(l, u)| {
                    u.connections
                        .iter()
                        .filter(move |c| latch_matches(p, l, c))
                        .map(move |c| {
                            format!("unit {l} {} end → {}", end_name(c.end), describe(&c.to))
                        })
                })
                .collect();
            let what = match (found.is_empty(), p.unit.and_then(|l| step.units.get(l))) {
                (false, _) => found.join(", "),
                (true, Some(u)) => {
                    let has: Vec<String> = u
                        .connections
                        .iter()
                        .map(|c| format!("{} end → {}", end_name(c.end), describe(&c.to)))
                        .collect();
                    format!(
                        "no matching connection; unit {} has {}",
                        p.unit.unwrap_or_default(),
                        if has.is_empty() {
                            "none".to_string()
                        } else {
                            has.join(", ")
                        }
                    )
                }
                (true, None) => "no matching connection".to_string(),
            };
            (found.is_empty() == require, what)
        }
        RuleSubject::Count {
            counted,
            at_least,
            at_most,
        } => {
            let n = step
                .units
                .iter()
                .filter(|u| match counted {
                    Counted::Mode(m) => u.mode == *m,
                    Counted::Swinging => swinging(u),
                })
                .count();
            let broken = n < *at_least || at_most.is_some_and(|hi| n > hi);
            (broken, format!("{n} counted"))
        }
        RuleSubject::Gait(_) => (false, String::new()),
    })
}

/// A gait rule: at most one of its units swings per knot, and the swings
/// (maximal runs of knots) follow the cyclic order.
fn gait(r: &ResolvedRule, steps: &[Step], acc: &mut Acc, order: &[usize]) {
    let mut previous: Option<usize> = None; // position in `order` of the last swing
    let mut current: Option<usize> = None;
    for t in r.first..=r.last {
        let Some(step) = steps.get(t) else {
            acc.add(f64::INFINITY, || format!("{}: knot {t} missing", r.label()));
            return;
        };
        let now: Vec<usize> = (0..order.len())
            .filter(|&i| step.units.get(order[i]).is_some_and(swinging))
            .collect();
        acc.rule(now.len() > 1, || {
            format!(
                "knot {t}: {} (gait) — units {:?} swing at once",
                r.label(),
                now.iter().map(|&i| order[i]).collect::<Vec<_>>()
            )
        });
        let Some(&i) = now.first() else {
            if current.is_some() {
                previous = current.take();
            }
            continue;
        };
        if current == Some(i) {
            continue;
        }
        if let Some(c) = current {
            previous = Some(c);
        }
        if let Some(p) = previous {
            let next = (p + 1) % order.len();
            acc.rule(i != next, || {
                format!(
                    "knot {t}: {} (gait) — unit {} swings after unit {}; the order says unit {} is next",
                    r.label(),
                    order[i],
                    order[p],
                    order[next]
                )
            });
        }
        current = Some(i);
    }
}

/// User rules (`[[require]]` / `[[forbid]]` of the embedded scenario, file
/// and flag rules alike): at each knot of its range where its `when`
/// condition holds, a rule's modes, latches or count hold (require) or do
/// not (forbid); a gait rule's swings follow its order.
pub(crate) fn user_rules(ctx: &Ctx, acc: &mut Acc) {
    let rules = match ctx.s.mode_rules("plan.json") {
        Ok(r) => r,
        Err(e) => {
            acc.add(f64::INFINITY, || format!("user rules: {e}"));
            return;
        }
    };
    let steps = ctx.steps();
    for r in rules {
        if let RuleSubject::Gait(order) = &r.subject {
            gait(&r, steps, acc, order);
            continue;
        }
        for t in r.first..=r.last {
            let Some(step) = steps.get(t) else {
                acc.add(f64::INFINITY, || format!("{}: knot {t} missing", r.label()));
                continue;
            };
            let applies = match r.when {
                None => Some(true),
                Some(c) => condition_holds(c, step),
            };
            let Some((broken, what)) = applies.and_then(|a| {
                if a {
                    rule_at(&r, step)
                } else {
                    Some((false, String::new()))
                }
            }) else {
                acc.add(f64::INFINITY, || {
                    format!("{}: knot {t} lacks the entity", r.label())
                });
                continue;
            };
            acc.rule(broken, || {
                format!(
                    "knot {t}: {} ({} {}) — {what}",
                    r.label(),
                    r.kind.section(),
                    r.describe(ctx.s)
                )
            });
        }
    }
}
