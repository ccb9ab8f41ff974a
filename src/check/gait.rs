//! Independent check of a refined gait (`gait.json`) against its plan.
//!
//! Recomputed from the gait's numbers, the plan and its embedded scenario
//! only (nothing from the refinement's own bookkeeping: the recorded `com`
//! and `margin` are not trusted). Families, in report order:
//!
//! | family | what is verified | violation |
//! |---|---|---|
//! | `structure` | version 1, the plan's scenario; each segment's knots in range and, at each of them, its box in `quadruped_body` on its four legs (the listed end on the listed face); sub-step times strictly increasing from the first knot's time to the last's, every knot of the segment a sub-step at its time; 4 legs per sub-step in segment order, 8 points each, every number finite; `order` the four leg units | ∞, or the time error (s) |
//! | `knots` | at a knot sub-step, body = the plan's box centre, the foot = the plan's (at the segment's first knot, every point = the plan's frame origin: the gait starts from the plan's configuration; later, a leg may reach the same face in another configuration), a foot in stance exactly when the plan's unit has ground contact | m; 1 for a phase |
//! | `stance` | a foot in stance at two consecutive sub-steps does not move: ‖Δp_f‖ ≤ 1e-9 m (this family's tolerance is min(tolerance, 1e-9)) | m |
//! | `clearance` | a foot in stance stands on a floor (\|z − floor\|); a foot in `swing` is ≥ h − tol above the floor below it (h = `settings.clearance`); in `lift` / `land` it is not below the floor; every frame point of every leg lies in some scenario region (no link through the floor) | m |
//! | `schedule` | at most one foot off the ground per sub-step (and it is `swing_unit`); each swing (a maximal run of non-stance sub-steps of one leg) runs lift* swing* land*; each swing is by the successor, in the cyclic `order`, of the leg that swung before | 1 per broken rule |
//! | `stability` | the centre of mass c of the box (`mass`, at `body`) and the four legs (each link's mass at the midpoint of its two points) projects into the support polygon of the stance feet: margin = signed distance to its edges ≥ 0 (fewer than 3 stance feet: ∞) | m (−margin) |
//! | `kinematics` | forward kinematics of (`points[0]`, `base_rotation`, `angles`) reproduces `points`; `base_rotation` orthonormal; `foot` is the free end (point 0, or 7 for a base-latched leg); the latched end (point 7, or 0) at the box face anchor p_B + o[s] with its link pointing into the face (x₆ = −n_s, or x₀ = n_s) | m; unitless for directions |
//!
//! Joint speeds |Δθ|/Δt between sub-steps are reported against
//! `robot.joint_speed`, not counted.

use serde::Serialize;

use super::v3::{add, dist, g, gv, orthonormality_error, scale, V3};
use super::Acc;
use crate::formulation::{BoxMode, ContactKind, EndName, Target};
use crate::gait::{FootPhase, Gait, GaitLeg, GaitSegment, GAIT_VERSION};
use crate::model::{face_offset, Polytope, FACE_NORMALS, FRAMES, LINKS};
use crate::motion::rotation::{axis_of, slerp_rotation, Axis};
use crate::motion::{forward_kinematics, Pose, JOINTS};
use crate::output::plan::{FamilyCheck, Plan};
use crate::scenario::{RegionKind, Robot};

/// Names of the gait families, in report order.
pub const GAIT_FAMILIES: [&str; 7] = [
    "structure",
    "knots",
    "stance",
    "clearance",
    "schedule",
    "stability",
    "kinematics",
];

/// A stance foot may move by at most this between sub-steps, m.
pub const STANCE_TOLERANCE: f64 = 1e-9;

/// The verdict on a gait.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GaitCheckReport {
    /// Every family passed.
    pub passed: bool,
    /// Largest violation over the families.
    pub max_violation: f64,
    /// Tolerance used, SI units.
    pub tolerance: f64,
    /// One per family, in [`GAIT_FAMILIES`] order.
    pub families: Vec<FamilyCheck>,
    /// Smallest stability margin over all sub-steps, m (recomputed).
    pub min_margin: f64,
    /// Largest |Δθ|/Δt of any leg joint between sub-steps, rad/s (reported).
    pub max_joint_speed: f64,
    /// `robot.joint_speed`, rad/s.
    pub joint_speed_limit: f64,
    /// Largest |Δθ| of any leg joint between consecutive sub-steps, rad
    /// (reported): how far apart the sub-steps are in joint space.
    pub max_joint_step: f64,
    /// Largest drift of a leg's far end (point 7) when a leg is blended
    /// half-way between consecutive sub-steps as a joint trajectory is
    /// (base position and θ averaged, R₀ slerped), from the average of its
    /// two positions, m (reported): how well a trajectory through the
    /// sub-steps keeps a stance foot or a latch in place between them.
    pub max_blend_drift: f64,
}

/// Signed distance of `c` to the edges of the convex hull of `points`:
/// positive inside, negative outside (the largest edge-line violation), −∞
/// for fewer than 3 points or a hull without area.
pub fn support_margin(points: &[[f64; 2]], c: [f64; 2]) -> f64 {
    let hull = convex_hull(points);
    if hull.len() < 3 {
        return f64::NEG_INFINITY;
    }
    let mut m = f64::INFINITY;
    for i in 0..hull.len() {
        let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let len = ex.hypot(ey);
        // Counter-clockwise hull: the inside is to the left of every edge.
        m = m.min((ex * (c[1] - a[1]) - ey * (c[0] - a[0])) / len);
    }
    m
}

/// Convex hull, counter-clockwise, without collinear points (Andrew's
/// monotone chain).
fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|q| q.iter().all(|x| x.is_finite()))
        .collect();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 1e-15
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// The height of the highest floor (bottom face of a ground region) at or
/// below `p` whose floor polygon contains p's ground projection.
pub fn floor_below<'a>(
    ground: impl IntoIterator<Item = (&'a Polytope, f64)>,
    p: V3,
) -> Option<f64> {
    ground
        .into_iter()
        .filter(|(r, z)| *z <= p[2] + 1e-6 && r.contains([p[0], p[1], *z], 1e-9))
        .map(|(_, z)| z)
        .reduce(f64::max)
}

/// The gait check's view of the scene.
struct Scene<'a> {
    plan: &'a Plan,
    regions: Vec<Polytope>,
    ground: Vec<(Polytope, f64)>,
}

impl Scene<'_> {
    fn floor(&self, p: V3) -> Option<f64> {
        floor_below(self.ground.iter().map(|(r, z)| (r, *z)), p)
    }

    /// max(0, violation of the region that contains `p` best).
    fn outside(&self, p: V3) -> f64 {
        self.regions
            .iter()
            .map(|r| r.violation(p))
            .fold(f64::INFINITY, f64::min)
            .max(0.0)
    }

    /// Whether `leg`'s unit at knot `t` stands on box `b`'s face by its
    /// latched end.
    fn leg_on(&self, t: usize, leg: &GaitLeg, b: usize) -> bool {
        self.plan
            .steps
            .get(t)
            .and_then(|s| s.units.get(leg.unit))
            .is_some_and(|u| {
                u.connections.iter().any(|c| {
                    c.end == leg.latch
                        && c.to
                            == Target::BoxAnchor {
                                box_index: b,
                                face: leg.face,
                                contact: ContactKind::Leg,
                            }
                })
            })
    }
}

/// The segment's structure problems (an empty list when it is readable).
fn structure_problems(sc: &Scene, seg: &GaitSegment, k: usize) -> Vec<(f64, String)> {
    let plan = sc.plan;
    let mut bad = Vec::new();
    let mut push = |v: f64, msg: String| bad.push((v, format!("segment {k}: {msg}")));
    let knots = plan.steps.len();
    if seg.first_knot >= seg.last_knot || seg.last_knot >= knots {
        push(
            f64::INFINITY,
            format!(
                "knots {}–{} outside the plan's 0–{}",
                seg.first_knot,
                seg.last_knot,
                knots.saturating_sub(1)
            ),
        );
        return bad;
    }
    if seg.box_index >= plan.scenario.boxes.len() {
        push(
            f64::INFINITY,
            format!("box {} does not exist", seg.box_index),
        );
        return bad;
    }
    let mut faces: Vec<usize> = seg.legs.iter().map(|l| l.face).collect();
    faces.sort_unstable();
    let mut units: Vec<usize> = seg.legs.iter().map(|l| l.unit).collect();
    units.sort_unstable();
    units.dedup();
    if faces != [0, 1, 2, 3] || units.len() != 4 {
        push(
            f64::INFINITY,
            "the legs must be four units on the four faces".into(),
        );
        return bad;
    }
    let mut order = seg.order.clone();
    order.sort_unstable();
    if order != units {
        push(
            f64::INFINITY,
            format!("order {:?} is not the leg units {units:?}", seg.order),
        );
    }
    for t in seg.first_knot..=seg.last_knot {
        if plan.steps[t].boxes.get(seg.box_index).map(|b| b.mode) != Some(BoxMode::QuadrupedBody) {
            push(
                f64::INFINITY,
                format!("the box is not in quadruped_body mode at knot {t}"),
            );
        }
        for leg in &seg.legs {
            if !sc.leg_on(t, leg, seg.box_index) {
                push(
                    f64::INFINITY,
                    format!(
                        "unit {} is not a leg on face {} by its {:?} at knot {t}",
                        leg.unit, leg.face, leg.latch
                    ),
                );
            }
        }
    }
    let (Some(first), Some(last)) = (seg.substeps.first(), seg.substeps.last()) else {
        push(f64::INFINITY, "no sub-steps".into());
        return bad;
    };
    for (which, s, t) in [
        ("first", first, seg.first_knot),
        ("last", last, seg.last_knot),
    ] {
        push(
            (s.time - plan.steps[t].time).abs(),
            format!(
                "{which} sub-step at {} s, knot {t} at {} s",
                g(s.time),
                g(plan.steps[t].time)
            ),
        );
    }
    for (i, w) in seg.substeps.windows(2).enumerate() {
        if w[1].time.partial_cmp(&w[0].time) != Some(std::cmp::Ordering::Greater) {
            push(
                f64::INFINITY,
                format!(
                    "sub-step {} at {} s does not follow {} s",
                    i + 1,
                    g(w[1].time),
                    g(w[0].time)
                ),
            );
        }
    }
    for t in seg.first_knot..=seg.last_knot {
        match seg.substeps.iter().find(|s| s.knot == Some(t)) {
            Some(s) => push(
                (s.time - plan.steps[t].time).abs(),
                format!(
                    "knot {t}'s sub-step at {} s, the knot at {} s",
                    g(s.time),
                    g(plan.steps[t].time)
                ),
            ),
            None => push(f64::INFINITY, format!("knot {t} has no sub-step")),
        }
    }
    for (i, s) in seg.substeps.iter().enumerate() {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let ok = s.time.is_finite()
            && finite(&s.body)
            && s.knot
                .is_none_or(|t| t >= seg.first_knot && t <= seg.last_knot)
            && s.legs.len() == 4
            && s.legs.iter().zip(&seg.legs).all(|(l, g)| {
                l.unit == g.unit
                    && l.points.len() == FRAMES
                    && finite(&l.foot)
                    && finite(&l.angles)
                    && l.base_rotation.iter().all(|r| finite(r))
                    && l.points.iter().all(|p| finite(p))
            });
        if !ok {
            push(f64::INFINITY, format!("sub-step {i} (t = {} s) is malformed: 4 legs in segment order, 8 points each, finite numbers", g(s.time)));
        }
    }
    bad
}

/// c: centre of mass of the box and the legs at a sub-step.
fn centre_of_mass(plan: &Plan, seg: &GaitSegment, body: V3, legs: &[crate::gait::LegSample]) -> V3 {
    let robot = &plan.scenario.robot;
    let mb = plan.scenario.boxes[seg.box_index].mass;
    let (mut m, mut c) = (mb, scale(body, mb));
    for leg in legs {
        for j in 0..LINKS {
            let mj = robot.link_mass(j);
            c = add(c, scale(add(leg.points[j], leg.points[j + 1]), 0.5 * mj));
            m += mj;
        }
    }
    scale(c, 1.0 / m)
}

/// Checks one readable segment into the families.
fn check_segment(
    sc: &Scene,
    gait: &Gait,
    seg: &GaitSegment,
    k: usize,
    acc: &mut [Acc],
    report: &mut GaitCheckReport,
) {
    let plan = sc.plan;
    let robot = &plan.scenario.robot;
    let size = plan.scenario.boxes[seg.box_index].size;
    let h = gait.settings.clearance;
    let [_, knots, stance, clearance, schedule, stability, kinematics] = acc else {
        return;
    };
    let at = |i: usize, t: f64| format!("segment {k}, sub-step {i} (t = {} s)", g(t));
    for (i, s) in seg.substeps.iter().enumerate() {
        // knots
        if let Some(t) = s.knot {
            let step = &plan.steps[t];
            knots.add(dist(s.body, step.boxes[seg.box_index].position), || {
                format!(
                    "{}: body {} vs the plan's box {}",
                    at(i, s.time),
                    gv(s.body),
                    gv(step.boxes[seg.box_index].position)
                )
            });
            for (leg, g_leg) in s.legs.iter().zip(&seg.legs) {
                let u = &step.units[leg.unit];
                // The first knot hands the plan's configuration to the gait;
                // at the later ones, the foot (the legs may take another of
                // the configurations that reach the same face).
                let points: Vec<usize> = if t == seg.first_knot {
                    (0..FRAMES).collect()
                } else {
                    vec![g_leg.foot_frame()]
                };
                for j in points {
                    let (Some(p), Some(f)) = (leg.points.get(j), u.frames.get(j)) else {
                        continue;
                    };
                    knots.add(dist(*p, f.position), || {
                        format!(
                            "{}: unit {} point {j} {} vs the plan's {}",
                            at(i, s.time),
                            leg.unit,
                            gv(*p),
                            gv(f.position)
                        )
                    });
                }
                let grounded = !u.ground_contact.is_empty();
                knots.rule(grounded != (leg.phase == FootPhase::Stance), || {
                    format!(
                        "{}: unit {} is {:?} but the plan's foot {} on the ground",
                        at(i, s.time),
                        leg.unit,
                        leg.phase,
                        if grounded { "is" } else { "is not" }
                    )
                });
            }
        }
        // stance, clearance, kinematics per leg
        for (n, leg) in s.legs.iter().enumerate() {
            let floor = sc.floor(leg.foot);
            match leg.phase {
                FootPhase::Stance => {
                    clearance.add(
                        floor.map_or(f64::INFINITY, |z| (leg.foot[2] - z).abs()),
                        || {
                            format!(
                                "{}: unit {}'s stance foot {} is not on a floor",
                                at(i, s.time),
                                leg.unit,
                                gv(leg.foot)
                            )
                        },
                    );
                    if let Some(prev) = i.checked_sub(1).map(|p| &seg.substeps[p].legs[n]) {
                        if prev.phase == FootPhase::Stance {
                            let moved = dist(prev.foot, leg.foot);
                            stance.add(moved, || {
                                format!(
                                    "{}: unit {}'s stance foot moved {} m, from {} to {}",
                                    at(i, s.time),
                                    leg.unit,
                                    g(moved),
                                    gv(prev.foot),
                                    gv(leg.foot)
                                )
                            });
                        }
                    }
                }
                FootPhase::Swing => {
                    let lift = floor.map_or(f64::NEG_INFINITY, |z| leg.foot[2] - z);
                    clearance.add(h - lift, || format!("{}: unit {}'s swinging foot {} is {} m above the floor, clearance {} m", at(i, s.time), leg.unit, gv(leg.foot), g(lift), g(h)));
                }
                FootPhase::Lift | FootPhase::Land => {
                    let lift = floor.map_or(f64::NEG_INFINITY, |z| leg.foot[2] - z);
                    clearance.add(-lift, || {
                        format!(
                            "{}: unit {}'s foot {} is {} m below the floor",
                            at(i, s.time),
                            leg.unit,
                            gv(leg.foot),
                            g(-lift)
                        )
                    });
                }
            }
            for (j, p) in leg.points.iter().enumerate() {
                clearance.add(sc.outside(*p), || {
                    format!(
                        "{}: unit {} point {j} {} lies in no region (below the floor?)",
                        at(i, s.time),
                        leg.unit,
                        gv(*p)
                    )
                });
            }
            let gleg = seg.legs[n];
            let base = Pose {
                position: leg.points.first().copied().unwrap_or(leg.foot),
                rotation: leg.base_rotation,
            };
            let fk = forward_kinematics(robot, &base, &leg.angles);
            kinematics.add(orthonormality_error(&leg.base_rotation), || {
                format!(
                    "{}: unit {}'s base rotation is not orthonormal",
                    at(i, s.time),
                    leg.unit
                )
            });
            for (j, (f, p)) in fk.iter().zip(&leg.points).enumerate() {
                kinematics.add(dist(f.position, *p), || {
                    format!(
                        "{}: unit {} point {j} {} but forward kinematics gives {}",
                        at(i, s.time),
                        leg.unit,
                        gv(*p),
                        gv(f.position)
                    )
                });
            }
            let foot = fk[gleg.foot_frame()].position;
            kinematics.add(dist(foot, leg.foot), || {
                format!(
                    "{}: unit {}'s foot {} is not its free end {}",
                    at(i, s.time),
                    leg.unit,
                    gv(leg.foot),
                    gv(foot)
                )
            });
            // The latched end, and its link axis pointing out of the unit.
            let face = gleg.face;
            let (latch, dir) = match gleg.latch {
                EndName::Tip => (
                    fk[FRAMES - 1].position,
                    axis_of(&fk[FRAMES - 2].rotation, Axis::X),
                ),
                EndName::Base => (
                    fk[0].position,
                    axis_of(&fk[0].rotation, Axis::X).map(|x| -x),
                ),
            };
            let anchor = add(s.body, face_offset(size, face));
            kinematics.add(dist(latch, anchor), || {
                format!(
                    "{}: unit {}'s latched {:?} {} is off its box face anchor {}",
                    at(i, s.time),
                    leg.unit,
                    gleg.latch,
                    gv(latch),
                    gv(anchor)
                )
            });
            let want = FACE_NORMALS[face].map(|x| -x);
            kinematics.add(dist(dir, want), || {
                format!(
                    "{}: unit {}'s latched end points along {}, not into face {face}",
                    at(i, s.time),
                    leg.unit,
                    gv(dir)
                )
            });
        }
        // schedule: one foot up at a time
        let up: Vec<usize> = s
            .legs
            .iter()
            .filter(|l| l.phase != FootPhase::Stance)
            .map(|l| l.unit)
            .collect();
        schedule.rule(up.len() > 1, || {
            format!("{}: units {up:?} are all off the ground", at(i, s.time))
        });
        schedule.rule(up.first().copied() != s.swing_unit, || {
            format!(
                "{}: swing_unit {:?} but the foot off the ground is {:?}",
                at(i, s.time),
                s.swing_unit,
                up.first()
            )
        });
        // stability
        let com = centre_of_mass(plan, seg, s.body, &s.legs);
        let feet: Vec<[f64; 2]> = s
            .legs
            .iter()
            .filter(|l| l.phase == FootPhase::Stance)
            .map(|l| [l.foot[0], l.foot[1]])
            .collect();
        let margin = support_margin(&feet, [com[0], com[1]]);
        report.min_margin = report.min_margin.min(margin);
        stability.add(-margin, || {
            format!(
                "{}: centre of mass {} is {} m outside the support polygon of {} stance feet",
                at(i, s.time),
                gv(com),
                g(-margin),
                feet.len()
            )
        });
    }
    // schedule: the phase sequence of each swing and the crawl order
    let mut previous: Option<usize> = None;
    let mut i = 0;
    while i < seg.substeps.len() {
        let Some(unit) = seg.substeps[i].swing_unit else {
            i += 1;
            continue;
        };
        let n = seg.legs.iter().position(|l| l.unit == unit).unwrap_or(0);
        let start = i;
        let mut rank = 0;
        while i < seg.substeps.len()
            && seg.substeps[i]
                .legs
                .get(n)
                .is_some_and(|l| l.phase != FootPhase::Stance)
        {
            let r = match seg.substeps[i].legs[n].phase {
                FootPhase::Lift => 0,
                FootPhase::Swing => 1,
                _ => 2,
            };
            schedule.rule(r < rank, || {
                format!(
                    "{}: unit {unit}'s foot goes back to {:?} within one swing",
                    at(i, seg.substeps[i].time),
                    seg.substeps[i].legs[n].phase
                )
            });
            rank = rank.max(r);
            i += 1;
        }
        if i == start {
            i += 1;
        }
        if let Some(p) = previous {
            let pos = seg.order.iter().position(|&u| u == p);
            let next = pos.map(|q| seg.order[(q + 1) % seg.order.len()]);
            schedule.rule(next != Some(unit), || {
                format!(
                    "{}: unit {unit} swings after unit {p}; the crawl order {:?} has {next:?} next",
                    at(start, seg.substeps[start].time),
                    seg.order
                )
            });
        }
        previous = Some(unit);
    }
}

/// Verifies a gait against its plan (module doc). Never panics.
pub fn check_gait(plan: &Plan, gait: &Gait, tolerance: f64) -> GaitCheckReport {
    let regions: Vec<Polytope> = plan
        .scenario
        .regions
        .iter()
        .filter_map(|r| Polytope::from_shape(&r.shape).ok())
        .collect();
    let ground: Vec<(Polytope, f64)> = plan
        .scenario
        .regions
        .iter()
        .filter(|r| r.kind == RegionKind::Ground)
        .filter_map(|r| Polytope::from_shape(&r.shape).ok())
        .filter_map(|p| p.floor().map(|z| (p, z)))
        .collect();
    let sc = Scene {
        plan,
        regions,
        ground,
    };
    let mut acc: Vec<Acc> = GAIT_FAMILIES.iter().map(|n| Acc::new(n, true)).collect();
    let mut report = GaitCheckReport {
        passed: false,
        max_violation: 0.0,
        tolerance,
        families: Vec::new(),
        min_margin: f64::INFINITY,
        max_joint_speed: 0.0,
        joint_speed_limit: plan.scenario.robot.joint_speed,
        max_joint_step: 0.0,
        max_blend_drift: 0.0,
    };
    acc[0].rule(gait.version != GAIT_VERSION, || {
        format!("version {} (expected {GAIT_VERSION})", gait.version)
    });
    acc[0].rule(gait.scenario != plan.scenario.name, || {
        format!(
            "gait of scenario `{}`, plan of `{}`",
            gait.scenario, plan.scenario.name
        )
    });
    acc[0].rule(gait.segments.is_empty(), || "no segments".into());
    acc[0].rule(
        !(gait.settings.clearance.is_finite() && gait.settings.clearance > 0.0),
        || format!("clearance {}", g(gait.settings.clearance)),
    );
    let robot_ok = crate::motion::joint_angles::check_robot_shape(&plan.scenario.robot).is_ok();
    acc[0].rule(!robot_ok, || "the plan's robot is malformed".into());
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        for (k, seg) in gait.segments.iter().enumerate() {
            let problems = structure_problems(&sc, seg, k);
            let readable = robot_ok && problems.iter().all(|(v, _)| v.is_finite());
            for (v, msg) in problems {
                acc[0].add(v, || msg);
            }
            if readable {
                check_segment(&sc, gait, seg, k, &mut acc, &mut report);
                let (speed, step, drift) = joint_steps(&plan.scenario.robot, seg);
                report.max_joint_speed = report.max_joint_speed.max(speed);
                report.max_joint_step = report.max_joint_step.max(step);
                report.max_blend_drift = report.max_blend_drift.max(drift);
            }
        }
    }));
    if outcome.is_err() {
        acc[0].add(f64::INFINITY, || {
            "internal error of the gait check (please report)".into()
        });
    }
    // A stance foot is fixed to 1e-9 m whatever the tolerance.
    report.families = acc
        .into_iter()
        .map(|a| {
            let tol = if a.name == "stance" {
                tolerance.min(STANCE_TOLERANCE)
            } else {
                tolerance
            };
            a.finish(tol)
        })
        .collect();
    report.max_violation = report
        .families
        .iter()
        .map(|f| f.max_violation)
        .fold(0.0, f64::max);
    report.passed = report.families.iter().all(|f| f.passed);
    report
}

/// Between consecutive sub-steps of a segment: the largest |Δθ_k|/Δt
/// (rad/s), the largest |Δθ_k| (rad), and the largest blend drift (m, see
/// [`GaitCheckReport::max_blend_drift`]).
fn joint_steps(robot: &Robot, seg: &GaitSegment) -> (f64, f64, f64) {
    let (mut speed, mut step, mut drift): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for pair in seg.substeps.windows(2) {
        let dt = pair[1].time - pair[0].time;
        for (a, b) in pair[0].legs.iter().zip(&pair[1].legs) {
            for k in 0..JOINTS {
                let d = (b.angles[k] - a.angles[k]).abs();
                speed = speed.max(d / dt);
                step = step.max(d);
            }
            let base = Pose {
                position: scale(add(a.points[0], b.points[0]), 0.5),
                rotation: slerp_rotation(&a.base_rotation, &b.base_rotation, 0.5),
            };
            let angles = std::array::from_fn(|k| 0.5 * (a.angles[k] + b.angles[k]));
            let end = forward_kinematics(robot, &base, &angles)[FRAMES - 1].position;
            drift = drift.max(dist(
                end,
                scale(add(a.points[FRAMES - 1], b.points[FRAMES - 1]), 0.5),
            ));
        }
    }
    (speed, step, drift)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margin_is_the_signed_distance_to_the_hull() {
        let tri = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        assert!((support_margin(&tri, [0.25, 0.25]) - 0.25).abs() < 1e-15);
        assert!((support_margin(&tri, [0.5, -0.1]) + 0.1).abs() < 1e-15);
        assert_eq!(support_margin(&tri[..2], [0.0, 0.0]), f64::NEG_INFINITY);
        // A point inside the hull of four points does not change it.
        let quad = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
        assert!((support_margin(&quad, [1.0, 0.5]) - 0.5).abs() < 1e-15);
    }
}
