//! Physics pre-checks run before any solver: they catch scenarios that no
//! plan can satisfy and say why, with numbers.

use crate::error::{Error, Infeasibility};
use crate::formulation::BoxMode;
use crate::model::{chain_length, dot, sub, World, BOX_FACES};
use crate::scenario::{GoalMode, RegionKind, Scenario};
use crate::Result;

/// Fails with an [`Error::Infeasible`] when a scenario is certainly infeasible.
pub fn precheck(s: &Scenario) -> Result<()> {
    let world = World::new(s);
    load(s, &world)?;
    rise(s, &world)?;
    goal_fit(s, &world)?;
    goal_reach(s, &world)?;
    box_travel(s, &world)?;
    Ok(())
}

/// The smallest number of units for which [`precheck`] finds nothing (at
/// least 1; the whole team when even that fails).
pub fn smallest_team(s: &Scenario) -> usize {
    (1..=s.units.count)
        .find(|&k| {
            let mut t = s.clone();
            t.units.count = k;
            // Rules about units the smaller team lacks do not apply to it.
            t.require.retain(|r| r.fits_team(k));
            t.forbid.retain(|r| r.fits_team(k));
            precheck(&t).is_ok()
        })
        .unwrap_or(s.units.count)
}

/// The team the first-solution search starts with (the MIP seeded with the
/// other units parked): [`smallest_team`], raised to [`lifting_team`]. A
/// heuristic for speed only: a team too small for any plan costs one seed
/// solve to its time limit, and the search then tries a larger one.
pub fn seed_team(s: &Scenario) -> usize {
    let world = World::new(s);
    smallest_team(s)
        .max(lifting_team(s, &world))
        .min(s.units.count)
}

/// A lower estimate of the units that can first move a box off its start,
/// over every box whose goal lies elsewhere (0 when none must move).
///
/// A stable box gets no force, so the first knot at which it moves finds it
/// at its start, held by the side-face contacts alone. Carried as a
/// quadruped it needs 4 legs (one per side face). Held by arms, each arm is
/// a chain of units from an environment anchor to a face centre, so it needs
/// ⌈d / chain length⌉ units for the shortest anchor-to-face distance d; and
/// one chain on a side face, which holds at least the box's weight at a
/// lever of half the box's width, balances that moment through its latch
/// only if half-width × weight ≤ `latch_moment_max`, else two chains on
/// opposite faces are needed.
pub fn lifting_team(s: &Scenario, world: &World) -> usize {
    let chain = chain_length(&s.robot);
    let mut team = 0;
    for (i, b) in s.boxes.iter().enumerate() {
        if world.goals[i].contains(b.start, 1e-9) {
            continue;
        }
        let mut options = Vec::new();
        if s.forbidding_throughout(i, BoxMode::QuadrupedBody).is_none() {
            options.push(BOX_FACES);
        }
        if s.forbidding_throughout(i, BoxMode::Manipulated).is_none() && !s.anchors.is_empty() {
            let mut nearest = f64::INFINITY;
            let mut lever = f64::INFINITY;
            for face in 0..BOX_FACES {
                let o = crate::model::face_offset(b.size, face);
                let centre: [f64; 3] = std::array::from_fn(|k| b.start[k] + o[k]);
                lever = lever.min(dot(o, o).sqrt());
                for a in &s.anchors {
                    let d = sub(a.position, centre);
                    nearest = nearest.min(dot(d, d).sqrt());
                }
            }
            let per_chain = ((nearest - 1e-9) / chain).ceil().max(1.0) as usize;
            let weight = b.mass * s.limits.gravity;
            let chains = if lever * weight > s.limits.latch_moment_max + 1e-9 {
                2
            } else {
                1
            };
            options.push(per_chain * chains);
        }
        // Neither mode allowed: the precheck or the solver explains why.
        team = team.max(options.into_iter().min().unwrap_or(0));
    }
    team
}

fn load(s: &Scenario, world: &World) -> Result<()> {
    let fmax = s.limits.force_max;
    let units = s.units.count;
    for (i, b) in s.boxes.iter().enumerate() {
        let weight = b.mass * s.limits.gravity;
        let available = units.min(BOX_FACES) as f64 * fmax;
        let start = world
            .regions
            .iter()
            .any(|r| r.contains(b.start, 1e-9) && r.contains(world.goals[i].centroid(), 1e-9));
        // A box that must leave its start needs to be lifted or carried at some point.
        if weight > available && !start {
            return Err(Error::Infeasible(Infeasibility {
                family: "load vs f_max".into(),
                detail: format!(
                    "box `{}` weighs {:.1} N ({} kg × {} m/s²) but {} unit(s) on at most 4 anchors provide at most {:.1} N ({} × f_max = {} N)",
                    b.name, weight, b.mass, s.limits.gravity, units, available,
                    units.min(BOX_FACES), fmax
                ),
            }));
        }
    }
    Ok(())
}

/// Axis-aligned bounds of a polytope: a superset of it, so a distance or an
/// overlap computed on bounds errs on the side of feasibility.
type Aabb = ([f64; 3], [f64; 3]);

/// Extent of the overlap of two boxes along each axis (negative when apart).
fn overlap(a: &Aabb, b: &Aabb) -> [f64; 3] {
    std::array::from_fn(|k| a.1[k].min(b.1[k]) - a.0[k].max(b.0[k]))
}

/// A required goal must hold the whole box inside one environment region at
/// the final knot (and, for `mode = "stable"`, resting on that region's
/// floor). Tested on bounding boxes, which only over-estimate the room.
pub fn goal_fit(s: &Scenario, world: &World) -> Result<()> {
    for (i, b) in s.boxes.iter().enumerate() {
        if !b.goal.required {
            continue;
        }
        let goal = world.goals[i].bounds();
        let stable = b.goal.mode == GoalMode::Stable;
        let mut best: Option<(f64, String)> = None;
        let fits = s.regions.iter().zip(&world.regions).zip(&world.floors).any(
            |((reg, p), floor)| {
                let room = overlap(&goal, &p.bounds());
                let mut short = (0..3)
                    .map(|k| b.size[k] - room[k])
                    .fold(f64::NEG_INFINITY, f64::max);
                let mut why = format!(
                    "goal ∩ region `{}` spans {:.3} × {:.3} × {:.3} m",
                    reg.name, room[0], room[1], room[2]
                );
                if stable {
                    match (reg.kind, floor) {
                        (RegionKind::Ground, Some(z)) => {
                            // The resting box occupies [z, z + h] vertically.
                            let below = goal.0[2] - z;
                            let above = z + b.size[2] - goal.1[2];
                            short = short.max(below).max(above);
                            why.push_str(&format!(
                                ", and a box resting on its floor (z = {z:.3}) spans z ∈ [{z:.3}, {:.3}] against the goal's [{:.3}, {:.3}]",
                                z + b.size[2],
                                goal.0[2],
                                goal.1[2]
                            ));
                        }
                        _ => short = f64::INFINITY,
                    }
                }
                if short > 1e-9 && best.as_ref().is_none_or(|(v, _)| short < *v) {
                    best = Some((short, why));
                }
                short <= 1e-9
            },
        );
        if !fits {
            let why = best.map(|(_, w)| w).unwrap_or_default();
            return Err(Error::Infeasible(Infeasibility {
                family: "goal region vs box size".into(),
                detail: format!(
                    "box `{}` ({:.3} × {:.3} × {:.3} m) must end {}inside its goal and one region, but no region leaves room: closest: {why}",
                    b.name,
                    b.size[0],
                    b.size[1],
                    b.size[2],
                    if stable { "resting on a ground floor " } else { "" }
                ),
            }));
        }
    }
    Ok(())
}

/// How far a box can get from a support: a chain of every unit, plus the
/// boxes it may push through, then one free flight.
struct Reach {
    /// Chain of all units plus every box's diagonal, m.
    held: f64,
    /// Sideways flight, m: launched at a speed ≤ a·t after t seconds of push
    /// at a horizontal acceleration ≤ a, it flies T − t more: ≤ a·T²/4.
    /// And it must land in the friction cone: its sideways speed, constant
    /// in flight, is ≤ μ·v_down. Falling h_d ≤ H (the vertical room of the
    /// box centre) after rising h_u ≤ H, it flies t_u + t_d with
    /// t = √(2h/g) and lands at v_down = g·t_d, so sideways ≤ μ·g·t_d·(t_u +
    /// t_d) ≤ 4·μ·H (a downward launch gives ≤ 2·μ·H). The smaller bound
    /// holds.
    flight_horizontal: f64,
    /// Climb of a flight, m: v_z²/2g with v_z ≤ (net upward acceleration)·T.
    flight_up: f64,
}

/// Horizontal distance between two boxes, and how far `goal` starts above `s`.
fn separation(goal: &Aabb, s: &Aabb) -> (f64, f64) {
    let gap = |k: usize| (goal.0[k] - s.1[k]).max(s.0[k] - goal.1[k]).max(0.0);
    (
        (gap(0).powi(2) + gap(1).powi(2)).sqrt(),
        (goal.0[2] - s.1[2]).max(0.0),
    )
}

/// A required goal must be within reach of something a unit can stand on or
/// latch to: a wall or ground anchor, the floor of a ground region, or the
/// start region. Any box position is within `held` of such a support while
/// a unit touches the box (units latch to anchors, stand on floors, start in
/// the start region and chain to each other). Free, a box flies on from its
/// launch speed, which only the contact forces (≤ f_max on each of at most
/// four faces) can have built up since knot 0 — the speed limits bind the
/// units' knots, not the box's velocity — until it lands on a floor, itself
/// a support. Distances use bounding boxes, which only under-estimate them.
pub fn goal_reach(s: &Scenario, world: &World) -> Result<()> {
    let total: f64 = s.step_durations().iter().sum();
    let g = s.limits.gravity;
    let push = s.units.count.min(crate::model::BOX_FACES) as f64 * s.limits.force_max;
    let diagonals: f64 = s
        .boxes
        .iter()
        .map(|b| (b.size[0].powi(2) + b.size[1].powi(2) + b.size[2].powi(2)).sqrt())
        .sum();
    let units = s.units.count;
    let chain = chain_length(&s.robot);
    let held = units as f64 * chain + diagonals;
    // What can hold a box: wall and ground anchors (the root of every arm
    // chain) and, with at least four units (a quadruped body's legs stand on
    // floors), every floor and the start region.
    let mut supports: Vec<(String, Aabb)> = s
        .anchors
        .iter()
        .map(|a| (format!("anchor `{}`", a.name), (a.position, a.position)))
        .collect();
    if units >= crate::model::BOX_FACES {
        for ((reg, p), floor) in s.regions.iter().zip(&world.regions).zip(&world.floors) {
            if let (RegionKind::Ground, Some(z)) = (reg.kind, floor) {
                let (lo, hi) = p.bounds();
                supports.push((
                    format!("the floor of region `{}`", reg.name),
                    ([lo[0], lo[1], *z], [hi[0], hi[1], *z]),
                ));
            }
        }
        supports.push(("the start region".into(), world.start_region.bounds()));
    }
    for (i, b) in s.boxes.iter().enumerate() {
        if !b.goal.required {
            continue;
        }
        let goal = world.goals[i].bounds();
        // A box that starts in its goal needs no holding.
        if separation(&goal, &(b.start, b.start)) == (0.0, 0.0) {
            continue;
        }
        let room = (world.bounds.1[2] - world.bounds.0[2] - b.size[2]).max(0.0);
        let side = push / b.mass;
        let lift = (push / b.mass - g).max(0.0);
        let pushed = side * total * total / 4.0;
        let landed = 4.0 * s.limits.friction * room;
        let reach = Reach {
            held,
            flight_horizontal: pushed.min(landed),
            flight_up: (lift * total).powi(2) / (2.0 * g),
        };
        let excess = |(h, up): (f64, f64)| {
            (h - reach.held - reach.flight_horizontal).max(up - reach.held - reach.flight_up)
        };
        let nearest = supports
            .iter()
            .map(|(name, aabb)| (name, separation(&goal, aabb)))
            .min_by(|a, b| excess(a.1).total_cmp(&excess(b.1)));
        if let Some((name, (h, up))) = nearest {
            if excess((h, up)) > 1e-9 {
                return Err(Error::Infeasible(Infeasibility {
                    family: "goal reach".into(),
                    detail: format!(
                        "the goal of box `{}` lies {h:.3} m sideways and {up:.3} m above the nearest support ({name}), but {units} unit(s) of {chain:.3} m plus {diagonals:.3} m of box diagonals reach {:.3} m, and a throw adds at most {:.3} m sideways (the smaller of a·T²/4 = {pushed:.3} m, a = {push} N / {} kg, T = {total:.3} s, and, to land in the friction cone with sideways speed ≤ μ·(down speed), 4·μ·H = {landed:.3} m, μ = {}, H = {room:.3} m of vertical room) and {:.3} m up (launch v_z ≤ {:.3} m/s after pushing against gravity, v_z²/2g)",
                        b.name,
                        reach.held,
                        reach.flight_horizontal,
                        b.mass,
                        s.limits.friction,
                        reach.flight_up,
                        lift * total
                    ),
                }));
            }
        }
    }
    Ok(())
}

/// With `limits.box_speed` set, a box moves at most v_box·Δt per step
/// (p[t+1] − p[t] = ½(v + v⁻)Δt and both speeds are bounded), so a required
/// goal must lie within v_box·(total time) of the box's start.
fn box_travel(s: &Scenario, world: &World) -> Result<()> {
    let Some(vb) = s.limits.box_speed else {
        return Ok(());
    };
    let total: f64 = s.step_durations().iter().sum();
    for (i, b) in s.boxes.iter().enumerate() {
        if !b.goal.required {
            continue;
        }
        let (lo, hi) = world.goals[i].bounds();
        let gap: f64 = (0..3)
            .map(|k| {
                (lo[k] - b.start[k])
                    .max(b.start[k] - hi[k])
                    .max(0.0)
                    .powi(2)
            })
            .sum::<f64>()
            .sqrt();
        if gap > vb * total + 1e-9 {
            return Err(Error::Infeasible(Infeasibility {
                family: "box speed".into(),
                detail: format!(
                    "box `{}` starts {gap:.3} m from its goal, but at limits.box_speed = {vb} m/s it moves at most {:.3} m in the {total:.3} s of the horizon; raise limits.box_speed above {:.3} m/s or lengthen the horizon",
                    b.name,
                    vb * total,
                    gap / total
                ),
            }));
        }
    }
    Ok(())
}

/// A box whose goal lies higher than its start must accelerate upwards at
/// some knot (it starts at rest, and only an upward velocity raises it), so
/// the contact forces must exceed its weight then. Arms need an environment
/// anchor each (add-arms extend a chain, they do not add one), so at most
/// min(units, anchors, 4) of them hold a box; a quadruped has exactly 4 legs.
fn rise(s: &Scenario, world: &World) -> Result<()> {
    let fmax = s.limits.force_max;
    let units = s.units.count;
    for (i, b) in s.boxes.iter().enumerate() {
        if !b.goal.required {
            continue;
        }
        let (goal_lo, _) = world.goals[i].bounds();
        let lowest_goal_centre = goal_lo[2] + b.size[2] / 2.0;
        if lowest_goal_centre <= b.start[2] + 1e-9 {
            continue;
        }
        let weight = b.mass * s.limits.gravity;
        let arms = units.min(s.anchors.len()).min(BOX_FACES);
        let arms_forbidden = s.forbidding_throughout(i, BoxMode::Manipulated);
        let quad_forbidden = s.forbidding_throughout(i, BoxMode::QuadrupedBody);
        let arm_force = if arms_forbidden.is_some() {
            0.0
        } else {
            arms as f64 * fmax
        };
        let quad_possible = quad_forbidden.is_none() && units >= BOX_FACES;
        let quad_force = if quad_possible {
            BOX_FACES as f64 * fmax
        } else {
            0.0
        };
        if arm_force.max(quad_force) > weight {
            continue;
        }
        let arms_text = match &arms_forbidden {
            Some(rule) => format!("manipulation is forbidden ({rule})"),
            None => format!(
                "at most {arms} arm(s) can hold it (one per environment anchor: {} anchor(s), {} unit(s)), {arms} × {fmax} N = {arm_force:.1} N",
                s.anchors.len(),
                units
            ),
        };
        let quad_text = match (&quad_forbidden, units >= BOX_FACES) {
            (Some(rule), _) => format!("quadruped_body is forbidden ({rule})"),
            (None, false) => format!("a quadruped needs 4 units, the scenario has {units}"),
            (None, true) => format!("4 legs give 4 × {fmax} N = {quad_force:.1} N"),
        };
        return Err(Error::Infeasible(Infeasibility {
            family: "load vs f_max".into(),
            detail: format!(
                "box `{}` must rise from z = {:.2} m to at least {:.2} m (its goal), which needs an upward force above its weight {:.1} N ({} kg × {} m/s²) at some knot; {arms_text}; {quad_text}",
                b.name, b.start[2], lowest_goal_centre, weight, b.mass, s.limits.gravity
            ),
        }));
    }
    Ok(())
}
