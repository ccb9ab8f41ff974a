//! Mid-step sub-knots: the latched end follows the box between knots.
//!
//! A unit whose end is latched to the same box face at knots t and t+1
//! holds the face for the whole step, while the box's centre follows its
//! constant-acceleration path (a quadratic Bézier curve,
//! `check::box_path_point`). The plan's frames exist at the knots only, so
//! for every such step this adds a sub-knot at the step's middle: the
//! frames of those units, and of every unit chained to one (their frames
//! move with it), with the latched end on the face at the box's mid-step
//! position. It is the per-knot NLP of polish (`polish::solve_sub_knot`)
//! with the latches that hold over the step (wall anchors, box faces,
//! chained units; feet that stand at both knots stay on a floor), the boxes
//! held at their mid-step positions, and no contact forces. It is warm
//! started from, and tracks, the mean of the two knots' frames,
//! re-orthonormalised. The units it does not place take no part.
//!
//! [`add_sub_knots`] works on any well-formed plan: the planner runs it on
//! every plan it assembles, and `limms sub-knots` on a plan written before.

use std::collections::BTreeMap;

use rayon::prelude::*;

use crate::formulation::nlp::KnotState;
use crate::formulation::{Chain, ContactKind, StepModes, Target, UnitMode};
use crate::model::{corner_offsets, End, World, FRAMES, LINKS};
use crate::motion::trajectory::PlanCurves;
use crate::output::plan::{held_connections, Frame, Plan, SubKnot, SubKnotUnit};
use crate::scenario::Scenario;
use crate::solve::NlpSettings;
use crate::Result;

/// Where a sub-knot's NLP starts.
#[derive(Clone, Copy)]
enum Start {
    /// The export's interpolation of the knots at the step's middle.
    Interpolated,
    /// The mean of the two knots' frames.
    Mean,
    /// Knot k's own frames.
    Knot(usize),
}

/// What [`add_sub_knots`] did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SubKnotReport {
    /// Steps that got a sub-knot.
    pub added: Vec<usize>,
    /// Steps that needed one but whose NLP did not reach the polish
    /// tolerance (1e-7), with its largest violation: they keep none, so the
    /// checker interpolates their knots (and reports the stray).
    pub failed: Vec<(usize, f64)>,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// The units of step t → t+1 that a sub-knot places: every unit with an
/// end latched to the same box face at both knots, and, through the
/// unit-unit latches that hold over the step, every unit chained to one.
/// Increasing unit order.
pub fn followers(plan: &Plan, t: usize) -> Vec<usize> {
    let (Some(now), Some(next)) = (plan.steps.get(t), plan.steps.get(t + 1)) else {
        return Vec::new();
    };
    let held = |l: usize| -> Vec<Target> {
        match (now.units.get(l), next.units.get(l)) {
            (Some(a), Some(b)) => held_connections(a, b).iter().map(|c| c.to).collect(),
            _ => Vec::new(),
        }
    };
    let count = now.units.len();
    let mut placed: Vec<bool> = (0..count)
        .map(|l| {
            held(l)
                .iter()
                .any(|to| matches!(to, Target::BoxAnchor { .. }))
        })
        .collect();
    // The chains, as far as they hold over the step.
    let mut grew = true;
    while grew {
        grew = false;
        for l in 0..count {
            if !placed[l] {
                continue;
            }
            for to in held(l) {
                if let Target::Unit { unit: m, .. } = to {
                    if m < count && !placed[m] {
                        placed[m] = true;
                        grew = true;
                    }
                }
            }
        }
    }
    (0..count).filter(|&l| placed[l]).collect()
}

/// The mean of two knots' frames of one unit as an NLP warm start: points
/// averaged; link axes x averaged and normalised (along the mean link
/// vector when they cancel); bend axes z averaged after turning the second
/// knot's to the first one's side (z and −z describe the same bend axis,
/// and the NLP may pick either at a knot), made orthogonal to x and
/// normalised.
fn mean_pose(a: &[Frame], b: &[Frame]) -> Pose {
    use crate::check::v3::{add, cross, dot, norm, scale, sub, unit};
    let col = |r: &[[f64; 3]; 3], c: usize| [r[0][c], r[1][c], r[2][c]];
    let points: [[f64; 3]; FRAMES] =
        std::array::from_fn(|j| scale(add(a[j].position, b[j].position), 0.5));
    let axes: [[f64; 3]; LINKS] = std::array::from_fn(|k| {
        let x = add(col(&a[k].rotation, 0), col(&b[k].rotation, 0));
        if norm(x) > 1e-6 {
            unit(x)
        } else {
            unit(sub(points[k + 1], points[k]))
        }
    });
    let bends = std::array::from_fn(|k| {
        let (za, zb) = (col(&a[k].rotation, 2), col(&b[k].rotation, 2));
        let zb = if dot(za, zb) < 0.0 {
            scale(zb, -1.0)
        } else {
            zb
        };
        let x = axes[k];
        let z = add(za, zb);
        let z = sub(z, scale(x, dot(z, x)));
        if norm(z) > 1e-6 {
            unit(z)
        } else {
            // Any axis across the link.
            let other = if x[2].abs() < 0.9 {
                [0.0, 0.0, 1.0]
            } else {
                [1.0, 0.0, 0.0]
            };
            unit(cross(cross(x, other), x))
        }
    });
    (points, axes, bends)
}

/// A unit's joint points, link axes x and bend axes z (an NLP state).
type Pose = ([[f64; 3]; FRAMES], [[f64; 3]; LINKS], [[f64; 3]; LINKS]);

/// One set of frames of a unit as an NLP state.
fn frames_pose(frames: &[Frame]) -> Pose {
    mean_pose(frames, frames)
}

/// The region (index) that holds `p` best: the smallest violation.
fn region_of(world: &World, p: [f64; 3]) -> usize {
    (0..world.regions.len())
        .min_by(|&a, &b| {
            world.regions[a]
                .violation(p)
                .total_cmp(&world.regions[b].violation(p))
        })
        .unwrap_or(0)
}

/// The region that holds a box of `size` centred at `c` best (its worst corner).
fn box_region_of(world: &World, size: [f64; 3], c: [f64; 3]) -> usize {
    let worst = |r: usize| {
        corner_offsets(size)
            .iter()
            .map(|o| world.regions[r].violation([c[0] + o[0], c[1] + o[1], c[2] + o[2]]))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    (0..world.regions.len())
        .min_by(|&a, &b| worst(a).total_cmp(&worst(b)))
        .unwrap_or(0)
}

/// One sub-knot's NLP input: the scenario cut down to the placed units
/// (`units`, renumbered 0…), its modes and its warm start.
struct SubProblem {
    scenario: Scenario,
    modes: StepModes,
    start: KnotState,
}

/// The sub-knot problem of step t → t+1 for the units `units`
/// ([`followers`]); `None` when a box has no mid-step point.
fn sub_problem(plan: &Plan, world: &World, t: usize, units: &[usize]) -> Option<SubProblem> {
    let s = &plan.scenario;
    let (now, next) = (&plan.steps[t], &plan.steps[t + 1]);
    let index: BTreeMap<usize, usize> = units.iter().enumerate().map(|(i, &l)| (l, i)).collect();
    let mut scenario = s.clone();
    scenario.units.count = units.len();
    scenario.require.clear();
    scenario.forbid.clear();
    let box_position: Vec<[f64; 3]> = (0..s.boxes.len())
        .map(|b| crate::check::box_path_point(plan, t, b, 0.5))
        .collect::<Option<_>>()?;
    let mut start = KnotState {
        box_velocity: vec![[0.0; 3]; s.boxes.len()],
        box_position: box_position.clone(),
        ..KnotState::default()
    };
    let mut modes = StepModes {
        box_modes: now.boxes.iter().map(|b| b.mode).collect(),
        // A box at rest stays in (and on the floor of) its knot's region.
        box_regions: s
            .boxes
            .iter()
            .zip(&box_position)
            .zip(&now.boxes)
            .map(|((spec, &c), st)| {
                let named = s.regions.iter().position(|r| r.name == st.region);
                match named {
                    Some(r) if st.mode == crate::formulation::BoxMode::Stable => r,
                    _ => box_region_of(world, spec.size, c),
                }
            })
            .collect(),
        box_path_regions: vec![None; s.boxes.len()],
        box_pair_sides: Vec::new(),
        unit_modes: Vec::new(),
        point_regions: Vec::new(),
        ground_contact: Vec::new(),
        wall: Vec::new(),
        box_anchor: Vec::new(),
        opening: Vec::new(),
        chains: Vec::new(),
    };
    // Chain roots first: an arm or leg leads the add-arm / add-leg units
    // chained to it, and each of those the next one.
    let mut depth: BTreeMap<usize, usize> = BTreeMap::new();
    for &l in units {
        if matches!(now.units[l].mode, UnitMode::Arm | UnitMode::Leg) {
            depth.insert(l, 0);
        }
    }
    for d in 0..units.len() {
        for &l in units {
            if depth.get(&l) != Some(&d) {
                continue;
            }
            for c in held_connections(&now.units[l], &next.units[l]) {
                if let Target::Unit { unit: m, .. } = c.to {
                    depth.entry(m).or_insert(d + 1);
                }
            }
        }
    }
    for (i, &l) in units.iter().enumerate() {
        let (a, b) = (&now.units[l], &next.units[l]);
        let (points, axes, bends) = mean_pose(&a.frames, &b.frames);
        start.points.push(points);
        start.axes.push(axes);
        start.bends.push(bends);
        modes.unit_modes.push(a.mode);
        modes
            .point_regions
            .push(std::array::from_fn(|j| region_of(world, points[j])));
        modes.ground_contact.push(End::BOTH.map(|e| {
            let e = e.into();
            a.ground_contact.contains(&e) && b.ground_contact.contains(&e)
        }));
        for c in held_connections(a, b) {
            let e = End::from(c.end);
            match c.to {
                Target::WallAnchor { anchor } => modes.wall.push((i, e, anchor)),
                Target::BoxAnchor {
                    box_index,
                    face,
                    contact,
                } => {
                    modes.box_anchor.push((i, e, box_index, face, contact));
                    modes.opening.push((i, e, box_index, face));
                }
                Target::Unit { unit: m, end: f } => {
                    let Some(&j) = index.get(&m) else { continue };
                    let (dl, dm) = (depth.get(&l), depth.get(&m));
                    // Each chain once, from its leader (the unit nearer the
                    // root; the lower index when neither is known).
                    let leads = match (dl, dm) {
                        (Some(x), Some(y)) if x != y => x < y,
                        (Some(_), None) => true,
                        (None, Some(_)) => false,
                        _ => l < m,
                    };
                    if !leads {
                        continue;
                    }
                    let legs = [a.mode, now.units[m].mode]
                        .iter()
                        .any(|m| matches!(m, UnitMode::Leg | UnitMode::AddLeg));
                    modes.chains.push(Chain {
                        leader: i,
                        leader_end: e,
                        follower: j,
                        follower_end: End::from(f),
                        kind: if legs {
                            ContactKind::Leg
                        } else {
                            ContactKind::Arm
                        },
                    });
                }
            }
        }
    }
    Some(SubProblem {
        scenario,
        modes,
        start,
    })
}

/// Computes the sub-knot of every step of a plan in which an end stays
/// latched to a box face ([`followers`]), replacing any the plan had; a
/// step whose NLP does not reach the polish tolerance keeps none (listed in
/// [`SubKnotReport::failed`]). The steps are solved in parallel. Errors
/// when the plan is not well formed (`check::require_well_formed`) or its
/// scenario does not validate. `plan.check` is left as it was: re-run the
/// checker to judge the plan with its sub-knots.
pub fn add_sub_knots(plan: &mut Plan, settings: &NlpSettings) -> Result<SubKnotReport> {
    let clock = std::time::Instant::now();
    crate::check::require_well_formed(plan, "plan")?;
    plan.scenario.validate("plan scenario")?;
    let world = World::new(&plan.scenario);
    let backend = crate::solve::ripopt::Ripopt;
    let steps = plan.steps.len();
    let view: &Plan = plan;
    // The export's interpolation of the knots alone (any sub-knots the plan
    // had are replaced).
    let mut bare = plan.clone();
    for step in &mut bare.steps {
        step.sub_knot = None;
    }
    let knots_only = PlanCurves::new(&bare).ok();
    // Knot 0 has no latches (every unit starts free), and the NLP of knot
    // 0 would pin the boxes to their start.
    let solved: Vec<(usize, Option<(SubKnot, f64)>)> = (1..steps.saturating_sub(1))
        .into_par_iter()
        .map(|t| {
            let units = followers(view, t);
            if units.is_empty() {
                return (t, None);
            }
            let Some(p) = sub_problem(view, &world, t, &units) else {
                return (t, None);
            };
            // From, and tracking, the pose the export's interpolation of the
            // knots alone gives at the step's middle (so the sub-knot moves
            // it no more than the face needs); failing that, the mean of the
            // two knots, and either knot's own pose.
            let time = crate::motion::sub_knot_time(view, t);
            let interpolated: Vec<Option<Vec<Frame>>> = units
                .iter()
                .map(|&l| {
                    let (traj, time) = (knots_only.as_ref()?, time?);
                    traj.frames_at(&view.scenario.robot, l, time)
                })
                .collect();
            // `p.start` with the followers in these poses (in `units` order).
            let posed = |poses: Vec<Pose>| {
                let mut st = p.start.clone();
                for (i, pose) in poses.into_iter().enumerate() {
                    (st.points[i], st.axes[i], st.bends[i]) = pose;
                }
                st
            };
            let at_knot = |k: usize| {
                posed(
                    units
                        .iter()
                        .map(|&l| frames_pose(&view.steps[k].units[l].frames))
                        .collect(),
                )
            };
            // Under `--joint-speed enforce` the sub-knot keeps the limit
            // from both knots of its step, as polish keeps it between them.
            let speed = view
                .polish
                .joint_speed_enforced
                .then(|| crate::polish::SubKnotSpeed {
                    knots: [at_knot(t), at_knot(t + 1)],
                    dt: view.scenario.step_durations()[t],
                });
            let mut best: Option<(KnotState, f64)> = None;
            for from in [
                Start::Interpolated,
                Start::Mean,
                Start::Knot(t),
                Start::Knot(t + 1),
            ] {
                let start = match from {
                    Start::Mean => p.start.clone(),
                    Start::Knot(k) => at_knot(k),
                    Start::Interpolated => {
                        let poses = interpolated.iter().map(|f| f.as_deref().map(frames_pose));
                        match poses.collect::<Option<Vec<Pose>>>() {
                            Some(poses) => posed(poses),
                            None => continue,
                        }
                    }
                };
                let (st, worst) = crate::polish::solve_sub_knot(
                    &p.scenario,
                    &world,
                    t,
                    &p.modes,
                    &start,
                    speed.as_ref(),
                    &backend,
                    settings,
                );
                if best.as_ref().is_none_or(|b| worst < b.1) {
                    best = Some((st, worst));
                }
                if worst <= crate::polish::TOLERANCE {
                    break;
                }
            }
            let (st, worst) = best.expect("at least one attempt");
            let sub = SubKnot {
                units: units
                    .iter()
                    .enumerate()
                    .map(|(i, &l)| SubKnotUnit {
                        unit: l,
                        frames: crate::planner::frames_of(&st, i),
                    })
                    .collect(),
            };
            (t, Some((sub, worst)))
        })
        .collect();
    let mut report = SubKnotReport::default();
    for step in &mut plan.steps {
        step.sub_knot = None;
    }
    for (t, outcome) in solved {
        match outcome {
            Some((sub, worst)) if worst <= crate::polish::TOLERANCE => {
                plan.steps[t].sub_knot = Some(sub);
                report.added.push(t);
            }
            Some((_, worst)) => report.failed.push((t, worst)),
            None => {}
        }
    }
    report.seconds = clock.elapsed().as_secs_f64();
    Ok(report)
}
